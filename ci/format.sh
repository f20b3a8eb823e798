#!/usr/bin/env bash
# clang-format check (ci/.clang-format: Google style, 120 columns) over the C++ sources of core/ planner/
# solvers/ perception/ sim/ baselines/ harness/ app/ property_tests/ fuzz/ bench/. A file that is not formatted
# fails, unless its path starts with a prefix listed in ci/format_pending.txt (work in progress): those are
# listed, not enforced.
# `bash ci/format.sh --fix` formats every enforced file in place instead.
set -euo pipefail
cd "$(dirname "$0")/.."

style="--style=file:ci/.clang-format"
mapfile -t pending < <(grep -vE '^\s*(#|$)' ci/format_pending.txt)
is_pending() {
  local p
  for p in "${pending[@]}"; do [[ "$1" == "$p"* ]] && return 0; done
  return 1
}

enforced=() skipped=()
while IFS= read -r f; do
  if is_pending "$f"; then skipped+=("$f"); else enforced+=("$f"); fi
done < <(git ls-files -- core planner solvers perception sim baselines harness app property_tests fuzz bench | grep -E '\.(h|hpp|cpp|cc)$')

if [[ "${1:-}" == "--fix" ]]; then
  clang-format "$style" -i "${enforced[@]}"
  echo "format: formatted ${#enforced[@]} files"
  exit 0
fi

unformatted=()
for f in "${skipped[@]}"; do
  clang-format "$style" --dry-run -Werror "$f" >/dev/null 2>&1 || unformatted+=("$f")
done
if ((${#unformatted[@]})); then
  echo "format: not enforced yet (ci/format_pending.txt), ${#unformatted[@]} file(s) differ: ${unformatted[*]}"
fi
if clang-format "$style" --dry-run -Werror "${enforced[@]}"; then
  echo "format: ${#enforced[@]} files formatted as ci/.clang-format says"
else
  echo "format: FAILED; fix with: bash ci/format.sh --fix" >&2
  exit 1
fi
