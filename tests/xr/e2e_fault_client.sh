#!/usr/bin/env bash
# The client side of the end-to-end test's fault phases (tests/xr/runtime_e2e.sh): streams the
# timeline into Monado's remote driver like polyvox_xr_remote_client alone, and once polyvox's input
# log shows the right controller MIN_FRAMES frames into a stroke, sends SIGNAL to the chroot's
# process named TARGET (monado-service: the runtime is lost mid-stroke; polyvox: a stop signal).
#   e2e_fault_client.sh ROOTFS INPUT_LOG MIN_FRAMES TARGET SIGNAL -- CLIENT COMMAND...
# Writes "fault: ..." lines (to the client's log). Stops its client when stopped itself.
set -uo pipefail
rootfs="$1" input_log="$2" min_frames="$3" target="$4" sig="$5"
shift 5
[[ "${1:-}" == "--" ]] && shift

"$@" &
client=$!
trap 'kill -TERM "$client" 2>/dev/null; wait "$client" 2>/dev/null; exit 0' TERM INT EXIT

deadline=$((SECONDS + 90))
while ((SECONDS < deadline)); do
    n=$(grep -c '"stroke":"continue"' "$input_log" 2>/dev/null || true)
    ((${n:-0} >= min_frames)) && break
    sleep 0.05
done
if ((SECONDS >= deadline)); then
    echo "fault: no stroke in $input_log within 90 s; nothing sent"
    wait "$client"
    exit 0
fi
pids=""
for p in /proc/[0-9]*; do
    [[ "$(readlink "$p/root" 2>/dev/null)" == "$rootfs" && "$(cat "$p/comm" 2>/dev/null)" == "$target" ]] &&
        pids+=" ${p#/proc/}"
done
if [[ -z "$pids" ]]; then
    echo "fault: no $target is running in $rootfs"
else
    # Only the chroot's process of that name, which this test's run started.
    echo "fault: $n frames into the stroke; sending SIG$sig to $target (PID$pids)"
    # shellcheck disable=SC2086
    kill -s "$sig" $pids
fi
wait "$client"
