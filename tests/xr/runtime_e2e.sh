#!/usr/bin/env bash
# The end-to-end test against a real OpenXR runtime (ctest: xr_runtime_e2e, label xr).
#   tests/xr/runtime_e2e.sh BUILD_DIR [PHASE...]      (phases: main lost sigterm; default all three)
# Sets up (or reuses) the Monado chroot, runs polyvox in XR mode for a bounded number of frames while
# polyvox_xr_remote_client streams assets/input/xr-e2e.json into Monado's remote driver, then checks
# the run with polyvox_xr_e2e_check: FOCUSED reached, the scripted values in the input log, both eye
# images non-blank, a clean exit through STOPPING and EXITING. Fails, saying why, when it cannot set up.
# Then two fault phases in the same chroot (issue 14; tests/xr/e2e_fault_client.sh sends the fault
# once polyvox's input log shows the right controller 10 frames into its stroke):
#   runtime lost: monado-service is killed mid-stroke. polyvox must save the recovery file at once
#     and say so, try 10 times to build a new session, then exit with status 3 having written
#     --voxels; the recovery file opens and holds that same painting, which follows the controller.
#   SIGTERM: polyvox itself gets SIGTERM mid-stroke; it must end the session with the runtime, save
#     the recovery file, write --voxels and exit with 143; the recovery file holds that painting.
# ctest runs `main` as xr_runtime_e2e and `lost sigterm` as xr_runtime_faults.
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="$(cd "${1:?usage: runtime_e2e.sh BUILD_DIR}" && pwd)"
frames="${POLYVOX_XR_E2E_FRAMES:-180}"   # the null compositor paces 20 frames a second: about 9 s, a loop of the 6.75 s script and more
timeline="$root/assets/input/xr-e2e.json"
out="$build/tests/xr/e2e"
rootfs="${POLYVOX_XR_RUNTIME_DIR:-$root/build/xr-runtime}/rootfs"
shift
phases="${*:-main lost sigterm}"
for p in $phases; do
    case "$p" in main | lost | sigterm) ;; *) echo "xr_runtime_e2e: FAIL: unknown phase $p (main, lost, sigterm)" >&2; exit 1 ;; esac
done
fail() { echo "xr_runtime_e2e: FAIL: $*" >&2; exit 1; }

[[ $(id -u) -eq 0 ]] || fail "needs root (debootstrap, chroot, mount); CI runs as root. Not skipped: run as root."
for bin in "$build/src/app/polyvox" "$build/tests/xr/polyvox_xr_remote_client" "$build/tests/xr/polyvox_xr_e2e_check"; do
    [[ -x "$bin" ]] || fail "$bin is not built"
done
case "$build" in "$root"/*) ;; *) fail "the build folder must be inside the repository (it is bind-mounted into the chroot)";; esac

t0=$SECONDS
"$root/scripts/xr-runtime" setup || fail "could not set up the Monado chroot (see the messages above; it needs Debian's mirrors the first time)"
t_setup=$((SECONDS - t0))

# Nothing of a run may be left behind.
check_left_behind() {
    if grep -q " $rootfs" /proc/self/mountinfo; then fail "$1: mounts under the chroot were left behind"; fi
    local left="" p
    for p in /proc/[0-9]*; do
        [[ "$(readlink "$p/root" 2>/dev/null)" == "$rootfs" ]] && left+=" ${p#/proc/}"
    done
    [[ -z "$left" ]] || fail "$1: processes still running in the chroot after the run (PIDs$left)"
}
show_log() { grep -v '^\s*$' "$1" | grep -E '^\[xr\]|^polyvox|^fault' | sed 's/^/  | /'; }
need_line() {  # need_line PHASE LOG TEXT: a line of LOG contains TEXT (fixed string)
    grep -qF -- "$3" "$2" || fail "$1: polyvox's log ($2) has no line with: $3"
}
# The painting in a scene file, as polyvox opens it (headless, on the host), sorted, against a CSV.
same_painting() {  # same_painting PHASE SCENE CSV DIR
    local got="$4/reopened.csv"
    POCL_CACHE_DIR="${POCL_CACHE_DIR:-$root/build/pocl-cache}" "$build/src/app/polyvox" replay \
        "$root/tests/crash/empty-timeline.json" --scene "$2" --documents "$4/reopen-documents" --voxels "$got" \
        --size 64x48 >"$4/reopen.log" 2>&1 || fail "$1: polyvox could not open the recovery file $2 (see $4/reopen.log)"
    cmp -s <(sort "$3") <(sort "$got") ||
        fail "$1: the recovery file $2 does not hold the painting of $3 ($(wc -l <"$got") vs $(wc -l <"$3") lines)"
    echo "xr_runtime_e2e: $1: the recovery file opens and holds the painting ($(($(wc -l <"$got") - 1)) voxels)"
}
remote_client="'$build/tests/xr/polyvox_xr_remote_client' '$timeline' --seconds 120"
polyvox_xr=("$build/src/app/polyvox" --xr --eye-width 320 --scene "$root/assets/strokes/sphere-mirror.json")

if [[ " $phases " == *" main "* ]]; then
    rm -rf "$out"
    mkdir -p "$out"
    t1=$SECONDS
    "$root/scripts/xr-runtime" run --logs "$out" --client "$remote_client" -- \
        "${polyvox_xr[@]}" --frames "$frames" --documents "$out/documents" \
        --input-log "$out/input.jsonl" --eye-shots "$out/eye" --voxels "$out/voxels.csv" >"$out/polyvox.log" 2>&1
    rc=$?
    t_run=$((SECONDS - t1))
    show_log "$out/polyvox.log"
    ((rc == 0)) || fail "polyvox exited with $rc; its log: $out/polyvox.log; runtime log: $out/monado.log; client: $out/client.log"
    check_left_behind "main"
    "$build/tests/xr/polyvox_xr_e2e_check" --timeline "$timeline" --input-log "$out/input.jsonl" \
        --app-log "$out/polyvox.log" --eye-shots "$out/eye" || fail "the run did not show what it should (above)"
    # The painting: what the right controller painted lies along its path.
    /usr/bin/python3 "$root/tests/xr/e2e_paint_check.py" --expect-undo "$out/input.jsonl" "$out/voxels.csv" "$out/polyvox.log" ||
        fail "the painting did not follow the scripted controller (above)"
    echo "xr_runtime_e2e: set-up ${t_setup} s, run ${t_run} s ($frames frames)"
fi

# A fault phase: polyvox in XR (at most 400 frames, should the fault never come) while the fault
# client streams the timeline and, 10 frames into the stroke, sends SIGNAL to TARGET.
fault_run() {  # fault_run DIR TARGET SIGNAL
    local dir="$1"
    rm -rf "$dir"
    mkdir -p "$dir"
    "$root/scripts/xr-runtime" run --logs "$dir" \
        --client "bash '$root/tests/xr/e2e_fault_client.sh' '$rootfs' '$dir/input.jsonl' 10 $2 $3 -- $remote_client" -- \
        "${polyvox_xr[@]}" --frames 400 --documents "$dir/documents" --input-log "$dir/input.jsonl" \
        --eye-shots "$dir/eye" --voxels "$dir/voxels.csv" >"$dir/polyvox.log" 2>&1
}

if [[ " $phases " == *" lost "* ]]; then
    dir="$build/tests/xr/e2e-lost"
    t1=$SECONDS
    fault_run "$dir" monado-service KILL
    rc=$?
    show_log "$dir/polyvox.log"
    grep '^fault' "$dir/client.log" | sed 's/^/  | /'
    check_left_behind "runtime lost"
    grep -q '^fault: .*sending SIGKILL to monado-service' "$dir/client.log" ||
        fail "runtime lost: the runtime was never killed (see $dir/client.log)"
    ((rc == 3)) || fail "runtime lost: polyvox exited with $rc, not 3 (the runtime was lost and did not come back); its log: $dir/polyvox.log"
    need_line "runtime lost" "$dir/polyvox.log" "polyvox: the OpenXR session was lost after"
    need_line "runtime lost" "$dir/polyvox.log" "polyvox: saved the painting to the recovery file $dir/documents/recovery.pvox"
    need_line "runtime lost" "$dir/polyvox.log" "building a new OpenXR session once a second, at most 10 tries"
    need_line "runtime lost" "$dir/polyvox.log" "polyvox: try 10 of 10 to build a new OpenXR session failed"
    need_line "runtime lost" "$dir/polyvox.log" "polyvox: wrote $dir/voxels.csv"
    need_line "runtime lost" "$dir/polyvox.log" "exit status 3"
    # Saved at once: the recovery line comes before the first try.
    [[ $(grep -n 'saved the painting to the recovery file' "$dir/polyvox.log" | head -1 | cut -d: -f1) -lt \
        $(grep -n 'try 1 of 10' "$dir/polyvox.log" | head -1 | cut -d: -f1) ]] ||
        fail "runtime lost: the recovery file was not saved before the first try to rebuild"
    same_painting "runtime lost" "$dir/documents/recovery.pvox" "$dir/voxels.csv" "$dir"
    /usr/bin/python3 "$root/tests/xr/e2e_paint_check.py" "$dir/input.jsonl" "$dir/voxels.csv" "$dir/polyvox.log" ||
        fail "runtime lost: the painting did not follow the scripted controller (above)"
    echo "xr_runtime_e2e: runtime lost: run $((SECONDS - t1)) s"
fi

if [[ " $phases " == *" sigterm "* ]]; then
    dir="$build/tests/xr/e2e-sigterm"
    t1=$SECONDS
    fault_run "$dir" polyvox TERM
    rc=$?
    show_log "$dir/polyvox.log"
    grep '^fault' "$dir/client.log" | sed 's/^/  | /'
    check_left_behind "SIGTERM"
    grep -q '^fault: .*sending SIGTERM to polyvox' "$dir/client.log" ||
        fail "SIGTERM: polyvox never got the signal (see $dir/client.log)"
    ((rc == 143)) || fail "SIGTERM: polyvox exited with $rc, not 143; its log: $dir/polyvox.log"
    need_line "SIGTERM" "$dir/polyvox.log" "polyvox: SIGTERM received; stopping after"
    need_line "SIGTERM" "$dir/polyvox.log" "-> EXITING"
    need_line "SIGTERM" "$dir/polyvox.log" "polyvox: saved the painting to the recovery file $dir/documents/recovery.pvox"
    need_line "SIGTERM" "$dir/polyvox.log" "polyvox: wrote $dir/voxels.csv"
    need_line "SIGTERM" "$dir/polyvox.log" "polyvox: wrote $dir/eye-left.png"
    need_line "SIGTERM" "$dir/polyvox.log" "polyvox: stopped by SIGTERM; exit status 143"
    same_painting "SIGTERM" "$dir/documents/recovery.pvox" "$dir/voxels.csv" "$dir"
    echo "xr_runtime_e2e: SIGTERM: run $((SECONDS - t1)) s"
fi
echo "xr_runtime_e2e: PASS ($phases) in $((SECONDS - t0)) s"
