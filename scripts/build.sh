#!/usr/bin/env bash
# Configures and builds hlsfusion in Release into build/ (the CLI lands at build/bin/hlsfusion).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/generator.sh
cmake -S . -B build $(cmake_generator build) -DCMAKE_BUILD_TYPE=Release > build.log 2>&1 || { cat build.log; exit 1; }
cmake --build build -j"$(nproc)" >> build.log 2>&1 || { tail -50 build.log; exit 1; }
echo "build: ok (build/bin/hlsfusion; log in build.log)"
