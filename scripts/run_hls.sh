#!/usr/bin/env bash
# Runs every hls/<kernel>/run_hls.tcl (C-simulation, synthesis, co-simulation for xc7z020clg484-1
# at 10 ns) with Vitis HLS, or Vivado HLS, when one is on PATH; otherwise says clearly that it was
# skipped. Usage: scripts/run_hls.sh [kernel ...]   (default: all kernels under hls/)
# Reports land in hls/<kernel>/hls_<kernel>/ (Vitis's project folder, git-ignored).
set -euo pipefail
cd "$(dirname "$0")/.."
tool=""
if command -v vitis_hls >/dev/null 2>&1; then tool=vitis_hls
elif command -v vivado_hls >/dev/null 2>&1; then tool=vivado_hls
fi
kernels=("$@")
if [ ${#kernels[@]} -eq 0 ]; then
  for d in hls/*/; do [ -f "$d/run_hls.tcl" ] && kernels+=("$(basename "$d")"); done
fi
if [ -z "$tool" ]; then
  echo "run_hls: SKIPPED: neither vitis_hls nor vivado_hls is on PATH; synthesis was not run" \
       "(${#kernels[@]} kernel scripts: ${kernels[*]})"
  exit 0
fi
for k in "${kernels[@]}"; do
  [ -f "hls/$k/run_hls.tcl" ] || { echo "run_hls: no hls/$k/run_hls.tcl" >&2; exit 1; }
  echo "run_hls: $tool -f hls/$k/run_hls.tcl"
  (cd "hls/$k" && "$tool" -f run_hls.tcl)
done
