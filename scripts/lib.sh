# shellcheck shell=bash disable=SC2034  # variables are used by the scripts that source this
# Shared helpers for scripts/*; sourced, not run.

# The repository root, whatever the caller's cwd.
PV_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
PV_PRESET="${POLYVOX_PRESET:-release}"
PV_BUILD_DIR="$PV_ROOT/build/$PV_PRESET"
PV_JOBS="${POLYVOX_JOBS:-$(nproc)}"

pv_log() {
    if [[ -t 2 ]]; then
        printf '\033[1m[%s]\033[0m %s\n' "$(basename "$0")" "$*" >&2
    else
        printf '[%s] %s\n' "$(basename "$0")" "$*" >&2
    fi
}
pv_die() { pv_log "error: $*"; exit 1; }

# Package names from scripts/packages.txt, comments and blank lines dropped.
# The packages every build needs, plus those of any extra lists named in $POLYVOX_PACKAGE_LISTS
# (scripts/bench adds scripts/packages-bench.txt).
pv_packages() {
    local lists=("$PV_ROOT/scripts/packages.txt")
    local extra
    for extra in ${POLYVOX_PACKAGE_LISTS:-}; do lists+=("$PV_ROOT/$extra"); done
    sed -e 's/#.*//' -e 's/[[:space:]]//g' -e '/^$/d' "${lists[@]}"
}

pv_as_root() {
    if [[ $(id -u) -eq 0 ]]; then
        "$@"
    elif command -v sudo >/dev/null; then
        sudo "$@"
    else
        pv_die "need root or sudo to run: $*"
    fi
}

pv_build() {
    cmake --build --preset "$PV_PRESET" -j"$PV_JOBS"
}

# PoCL compiles kernels to native code on first use; a shared cache makes later runs fast.
pv_export_pocl_cache() {
    export POCL_CACHE_DIR="$PV_ROOT/build/pocl-cache"
    mkdir -p "$POCL_CACHE_DIR"
}
