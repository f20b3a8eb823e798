#!/usr/bin/env bash
# clang-tidy (ci/.clang-tidy) over core/*.cpp with the checked build's compile_commands.json; headers under
# core/ are checked through them. Any warning fails. Configures build/checked first if it is not there.
# Environment: OMNITOPO_DATA_DIR (see ci/build.sh), JOBS (default 2).
set -euo pipefail
cd "$(dirname "$0")/.."

db=build/checked
if [[ ! -f "$db/compile_commands.json" ]]; then
  mkdir -p "$db"
  cmake -S . -B "$db" -DOMNITOPO_CHECKED=ON -DOMNITOPO_WERROR=ON \
    -DOMNITOPO_DATA_DIR="${OMNITOPO_DATA_DIR:-$(pwd)/data}" >"$db/configure.log"
fi
files=(core/*.cpp)
echo "tidy: ${#files[@]} files in core/ with ${db}/compile_commands.json"
printf '%s\n' "${files[@]}" | xargs -P "${JOBS:-2}" -n 1 clang-tidy --quiet -p "$db" --config-file=ci/.clang-tidy \
  --warnings-as-errors='*' 2>/dev/null
echo "tidy: no findings in core/"
