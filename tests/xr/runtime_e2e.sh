#!/usr/bin/env bash
# The end-to-end test against a real OpenXR runtime (ctest: xr_runtime_e2e, label xr).
#   tests/xr/runtime_e2e.sh BUILD_DIR
# Sets up (or reuses) the Monado chroot, runs polyvox in XR mode for a bounded number of frames while
# polyvox_xr_remote_client streams assets/input/xr-e2e.json into Monado's remote driver, then checks
# the run with polyvox_xr_e2e_check: FOCUSED reached, the scripted values in the input log, both eye
# images non-blank, a clean exit through STOPPING and EXITING. Fails, saying why, when it cannot set up.
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="$(cd "${1:?usage: runtime_e2e.sh BUILD_DIR}" && pwd)"
frames="${POLYVOX_XR_E2E_FRAMES:-160}"   # the null compositor paces 20 frames a second: about 8 s, a loop of the 5.5 s script and more
timeline="$root/assets/input/xr-e2e.json"
out="$build/tests/xr/e2e"
rootfs="${POLYVOX_XR_RUNTIME_DIR:-$root/build/xr-runtime}/rootfs"
fail() { echo "xr_runtime_e2e: FAIL: $*" >&2; exit 1; }

[[ $(id -u) -eq 0 ]] || fail "needs root (debootstrap, chroot, mount); CI runs as root. Not skipped: run as root."
for bin in "$build/src/app/polyvox" "$build/tests/xr/polyvox_xr_remote_client" "$build/tests/xr/polyvox_xr_e2e_check"; do
    [[ -x "$bin" ]] || fail "$bin is not built"
done
case "$build" in "$root"/*) ;; *) fail "the build folder must be inside the repository (it is bind-mounted into the chroot)";; esac

t0=$SECONDS
"$root/scripts/xr-runtime" setup || fail "could not set up the Monado chroot (see the messages above; it needs Debian's mirrors the first time)"
t_setup=$((SECONDS - t0))

rm -rf "$out"
mkdir -p "$out"
t1=$SECONDS
"$root/scripts/xr-runtime" run --logs "$out" \
    --client "'$build/tests/xr/polyvox_xr_remote_client' '$timeline' --seconds 120" -- \
    "$build/src/app/polyvox" --xr --frames "$frames" --eye-width 320 --scene "$root/assets/strokes/sphere.json" \
    --input-log "$out/input.jsonl" --eye-shots "$out/eye" --voxels "$out/voxels.csv" >"$out/polyvox.log" 2>&1
rc=$?
t_run=$((SECONDS - t1))
grep -v '^\s*$' "$out/polyvox.log" | grep -E '^\[xr\]|^polyvox' | sed 's/^/  | /'
((rc == 0)) || fail "polyvox exited with $rc; its log: $out/polyvox.log; runtime log: $out/monado.log; client: $out/client.log"

# Nothing of the run may be left behind.
if grep -q " $rootfs" /proc/self/mountinfo; then fail "mounts under the chroot were left behind"; fi
left=""
for p in /proc/[0-9]*; do
    [[ "$(readlink "$p/root" 2>/dev/null)" == "$rootfs" ]] && left+=" ${p#/proc/}"
done
[[ -z "$left" ]] || fail "processes still running in the chroot after the run (PIDs$left)"

"$build/tests/xr/polyvox_xr_e2e_check" --timeline "$timeline" --input-log "$out/input.jsonl" \
    --app-log "$out/polyvox.log" --eye-shots "$out/eye" || fail "the run did not show what it should (above)"
# The painting: what the right controller painted lies along its path.
/usr/bin/python3 "$root/tests/xr/e2e_paint_check.py" "$out/input.jsonl" "$out/voxels.csv" "$out/polyvox.log" ||
    fail "the painting did not follow the scripted controller (above)"
echo "xr_runtime_e2e: set-up ${t_setup} s, run ${t_run} s ($frames frames)"
