#!/usr/bin/env bash
# Installs what is missing, builds in Release, and runs KinectFusion on the embedded synthetic
# room sequence (the ICL-NUIM living-room-2 camera path). Extra arguments go to `hlsfusion run`.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
scripts/build.sh
build/bin/hlsfusion run --synthetic --out out/synthetic "$@"
