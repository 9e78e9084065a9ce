#!/usr/bin/env bash
# Installs the Debian packages hlsfusion builds with, only those that are missing. clang: the
# C++14 check of what Vitis's clang front end sees (scripts/check_cxx14.sh).
set -euo pipefail
packages=(build-essential cmake ninja-build libeigen3-dev libpng-dev libcli11-dev nlohmann-json3-dev
          libgtest-dev libbenchmark-dev libomp-dev libsystemc-dev
          clang libclang-rt-dev)  # clang: the C++14 check (scripts/check_cxx14.sh) and the libFuzzer targets (scripts/fuzz.sh)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all packages present"
  exit 0
fi
echo "install_deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
