#!/usr/bin/env bash
# API documentation of the public headers with Doxygen (Debian's doxygen): every warning (an undocumented
# public class, function or member, a broken doc command) fails the check. Output: build/docs/html/index.html.
set -euo pipefail
cd "$(dirname "$0")/.."

mkdir -p build/docs
rm -f build/docs/warnings.log
if ! doxygen docs/Doxyfile >build/docs/doxygen.log 2>&1; then
  echo "docs: doxygen failed" >&2
  cat build/docs/warnings.log build/docs/doxygen.log >&2 2>/dev/null || true
  exit 1
fi
if [[ -s build/docs/warnings.log ]]; then
  echo "docs: $(wc -l <build/docs/warnings.log) doxygen warning(s) in the public headers:" >&2
  cat build/docs/warnings.log >&2
  exit 1
fi
echo "docs: API documentation in build/docs/html/index.html, no warnings"
