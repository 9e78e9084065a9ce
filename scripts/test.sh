#!/usr/bin/env bash
# Installs what is missing, builds in Release and runs the whole test suite (unit and e2e labels).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
scripts/build.sh
cd build
ctest --output-on-failure -j"$(nproc)" --timeout 900 -LE bench
