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

# POLYVOX_BUILD_TARGET builds only these targets (space-separated, e.g. "polyvox_unit_tests
# polyvox") instead of everything; one build, so ninja keeps both cores busy across them.
pv_build() {
    local targets=()
    read -r -a targets <<<"${POLYVOX_BUILD_TARGET:-}"
    cmake --build --preset "$PV_PRESET" -j"$PV_JOBS" ${targets[@]:+--target "${targets[@]}"}
}

# PoCL compiles kernels to native code on first use; a shared cache makes later runs fast.
pv_export_pocl_cache() {
    export POCL_CACHE_DIR="$PV_ROOT/build/pocl-cache"
    mkdir -p "$POCL_CACHE_DIR"
}

# ---- formatting (scripts/check-format, scripts/format) ------------------------------------------
# Debian 12's clang-format 14 with the repository's .clang-format: other versions format differently.
PV_CLANG_FORMAT_MAJOR=14
pv_clang_format_check() {
    command -v clang-format >/dev/null ||
        pv_die "clang-format is missing: install Debian's clang-format (version $PV_CLANG_FORMAT_MAJOR, package clang-format)"
    local version
    version="$(clang-format --version)"
    [[ "$version" =~ version\ $PV_CLANG_FORMAT_MAJOR\. ]] ||
        pv_die "clang-format $PV_CLANG_FORMAT_MAJOR is needed (Debian 12's), but clang-format on PATH is: $version"
    [[ -f "$PV_ROOT/.clang-format" ]] || pv_die "no .clang-format in $PV_ROOT"
    clang-format --style="file:$PV_ROOT/.clang-format" --dump-config >/dev/null ||
        pv_die "clang-format cannot read $PV_ROOT/.clang-format"
}

# The tracked C, C++ and OpenCL C files (NUL-separated, relative to PV_ROOT) that are formatted:
# those under src, include, kernels and tests, less the layering checker's fixtures. .cl and .clh
# files are formatted as C++ (clang-format's default language), which leaves OpenCL C's tokens alone.
pv_format_files() {
    local f
    git -C "$PV_ROOT" ls-files -z -- src include kernels tests |
        while IFS= read -r -d '' f; do
            [[ "$f" =~ \.(h|hpp|cpp|cc|c|cl|clh)$ && "$f" != tests/layering/fixtures/* && -f "$PV_ROOT/$f" ]] &&
                printf '%s\0' "$f"
        done
}
