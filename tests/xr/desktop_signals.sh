#!/usr/bin/env bash
# The desktop simulator stops cleanly on SIGTERM, SIGINT and SIGHUP (ctest desktop_stops_on_signals,
# label xr; issue 14). Run under a display (ctest wraps it in xvfb-run):
#   desktop_signals.sh POLYVOX OUT_DIR
# For each signal: polyvox --desktop (no --frames: it would run until closed) from the sphere
# script; once it has run frames, the signal. It must say it is stopping, name the recovery file,
# write --voxels and --eye-shots, and exit with 128 + the signal's number; the voxels are the
# sphere's (nothing was painted).
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
polyvox="${1:?usage: desktop_signals.sh POLYVOX OUT_DIR}"
out="${2:?usage: desktop_signals.sh POLYVOX OUT_DIR}"
fail() { echo "desktop_stops_on_signals: FAIL: $*" >&2; exit 1; }
[[ -x "$polyvox" ]] || fail "$polyvox is not built"
[[ -n "${DISPLAY:-}" ]] || fail "no DISPLAY (run it under xvfb-run, as ctest does)"
mkdir -p "$out"
out="$(mktemp -d "$out/run-XXXXXX")"  # this run's own: two at once must not share files

for sig in TERM INT HUP; do
    dir="$out/$sig"
    mkdir -p "$dir"
    "$polyvox" --desktop --scene "$root/assets/strokes/sphere.json" --documents "$dir/documents" \
        --input-log "$dir/input.jsonl" --voxels "$dir/voxels.csv" --eye-shots "$dir/shot" >"$dir/polyvox.log" 2>&1 &
    pid=$!
    # Running frames: the input log has lines (one a frame).
    for _ in $(seq 600); do
        [[ -s "$dir/input.jsonl" && $(wc -l <"$dir/input.jsonl") -ge 5 ]] && break
        kill -0 "$pid" 2>/dev/null || break
        sleep 0.1
    done
    [[ -s "$dir/input.jsonl" ]] || { kill -KILL "$pid" 2>/dev/null; fail "SIG$sig: polyvox ran no frames; its log: $(tail -n 5 "$dir/polyvox.log")"; }
    kill -s "$sig" "$pid"  # the polyvox this script started
    rc=0
    wait "$pid" || rc=$?
    want=$((128 + $(kill -l "$sig")))
    sed 's/^/  | /' "$dir/polyvox.log" | grep -v '^  | \[' | tail -n 8
    ((rc == want)) || fail "SIG$sig: exit status $rc, not $want"
    for line in "polyvox: SIG$sig received; stopping after" "recovery file" "$dir/documents/recovery.pvox" \
        "polyvox: wrote $dir/voxels.csv" "polyvox: wrote $dir/shot-desktop.png" \
        "polyvox: desktop session ended after" "polyvox: stopped by SIG$sig; exit status $want"; do
        grep -qF -- "$line" "$dir/polyvox.log" || fail "SIG$sig: no line with \"$line\" in $dir/polyvox.log"
    done
    n=$(($(wc -l <"$dir/voxels.csv") - 1))
    ((n > 1000)) || fail "SIG$sig: $dir/voxels.csv holds $n voxels, not the sphere"
    echo "desktop_stops_on_signals: SIG$sig: exit $rc, $n voxels written"
done
rm -rf "$out"
echo "desktop_stops_on_signals: PASS"
