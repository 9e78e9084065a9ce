#!/usr/bin/env bash
# Runs every hls/<name>/run_hls.tcl (a kernel's or an architecture's; the part, clock and steps of
# hls/settings.tcl: csim, csynth, cosim for xc7z020clg484-1 at 10 ns) with Vitis HLS, or Vivado
# HLS, when one is on PATH; otherwise says clearly that it was skipped.
# Usage: scripts/run_hls.sh [name ...]   (default: every folder under hls/ with a run_hls.tcl)
# Reports land in hls/<name>/hls_<name>/ (Vitis's project folder, git-ignored).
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
