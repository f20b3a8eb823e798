#!/usr/bin/env bash
# Every test: installs the Debian packages, builds the checked flavour (invariants after every mutation,
# warnings are errors) in build/checked, runs ctest -j2, then the spec traceability check.
# Environment: OMNITOPO_DATA_DIR (default: the repository's data/), JOBS (default 2).
set -euo pipefail
cd "$(dirname "$0")/.."

bash ci/install_deps.sh
bash ci/build.sh checked build/checked
ctest --test-dir build/checked -j "${JOBS:-2}" --output-on-failure --no-tests=error 2>&1 | tee build/checked/ctest.log
python3 ci/traceability.py
