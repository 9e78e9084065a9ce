#!/usr/bin/env bash
# Installs what is missing, builds in Release and runs the whole test suite (unit and e2e labels);
# then the unit/e2e suites again under ASan + UBSan and 10 s of each fuzz target
# (scripts/sanitize.sh, docs/reliability.md).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
scripts/build.sh
(cd build && ctest --output-on-failure -j"$(nproc)" --timeout 900 -LE bench)
scripts/sanitize.sh 10
