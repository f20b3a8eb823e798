#!/usr/bin/env bash
# Configures and builds one flavour of omnitopo: bash ci/build.sh checked|release|fuzz [BUILD_DIR]
#   checked  invariants checked after every mutation, warnings are errors (the tests' build; default build/checked)
#   release  optimised, no invariant checks, no tests (the main job and the benchmarks; default build/release)
#   fuzz     clang with libFuzzer + ASan + UBSan, invariants checked (the fuzz targets; default build/fuzz)
# Environment: OMNITOPO_DATA_DIR (default: the repository's data/), JOBS (default 2), OMNITOPO_DEBUG_INFO
# (lines or full; default lines).
set -euo pipefail
cd "$(dirname "$0")/.."

flavour="${1:-}"
dir="${2:-build/${flavour}}"
data="${OMNITOPO_DATA_DIR:-$(pwd)/data}"
jobs="${JOBS:-2}"

# Debug info as line tables only (file:line in backtraces and sanitizer reports, no variables): with full -g,
# planner/optimised_motion.cpp compiled 1.3x slower to a 9x larger object (2.96 MB against 0.32 MB), and CI
# links 34 test programs from such objects. OMNITOPO_DEBUG_INFO=full restores -g for a debugger.
lines_only="-g1"
clang_lines_only="-gline-tables-only"
[[ "${OMNITOPO_DEBUG_INFO:-lines}" == full ]] && lines_only="-g" && clang_lines_only="-g"

case "$flavour" in
  checked) args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=${lines_only} -O2 -DNDEBUG"
                 -DOMNITOPO_CHECKED=ON -DOMNITOPO_WERROR=ON) ;;
  release) args=(-DCMAKE_BUILD_TYPE=Release -DOMNITOPO_CHECKED=OFF -DOMNITOPO_TESTS=OFF) ;;
  fuzz) args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=${clang_lines_only} -O2 -DNDEBUG"
              -DOMNITOPO_FUZZ=ON -DOMNITOPO_CHECKED=ON -DCMAKE_CXX_COMPILER=clang++) ;;
  *)
    echo "usage: bash ci/build.sh checked|release|fuzz [BUILD_DIR]" >&2
    exit 2
    ;;
esac

echo "build: ${flavour} in ${dir} (data: ${data})"
mkdir -p "$dir"
# Quiet when it works, the whole log when it does not.
cmake -S . -B "$dir" "${args[@]}" -DOMNITOPO_DATA_DIR="$data" >"$dir/configure.log" 2>&1 || {
  cat "$dir/configure.log" >&2
  exit 1
}
cmake --build "$dir" -j "$jobs"
