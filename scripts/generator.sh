# Sourced by the scripts that configure a build folder: `cmake_generator DIR` prints the -G
# argument for a new folder. Ninja when it is installed (scripts/install_deps.sh installs it):
# it starts a target's compiles while the libraries it links are still compiling, where Make
# waits for each library first. On CI's two cores that took the sanitizer build from 328 to
# 247 s (docs/reliability.md, "Cost in CI"). A folder configured before keeps its generator
# (CMake refuses to switch one), so nothing changes for an existing checkout.
cmake_generator() {
  if [ ! -f "$1/CMakeCache.txt" ] && command -v ninja > /dev/null; then echo "-GNinja"; fi
}
