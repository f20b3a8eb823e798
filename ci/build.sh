#!/usr/bin/env bash
# Configures and builds one flavour of omnitopo: bash ci/build.sh checked|release|fuzz [BUILD_DIR]
#   checked  invariants checked after every mutation, warnings are errors (the tests' build; default build/checked)
#   release  optimised, no invariant checks, no tests (the main job and the benchmarks; default build/release)
#   fuzz     clang with libFuzzer + ASan + UBSan, invariants checked (the fuzz targets; default build/fuzz)
# Environment: OMNITOPO_DATA_DIR (default: the repository's data/), JOBS (default 2).
set -euo pipefail
cd "$(dirname "$0")/.."

flavour="${1:-}"
dir="${2:-build/${flavour}}"
data="${OMNITOPO_DATA_DIR:-$(pwd)/data}"
jobs="${JOBS:-2}"

case "$flavour" in
  checked) args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DOMNITOPO_CHECKED=ON -DOMNITOPO_WERROR=ON) ;;
  release) args=(-DCMAKE_BUILD_TYPE=Release -DOMNITOPO_CHECKED=OFF -DOMNITOPO_TESTS=OFF) ;;
  fuzz) args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DOMNITOPO_FUZZ=ON -DOMNITOPO_CHECKED=ON -DCMAKE_CXX_COMPILER=clang++) ;;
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
