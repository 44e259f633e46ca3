#!/usr/bin/env bash
# Installs the Debian 12 packages this project builds, tests and plots with. Idempotent:
# only what is missing is installed. Runs apt-get through sudo unless already root.
set -euo pipefail

packages=(
  cmake g++ make libeigen3-dev doctest-dev nlohmann-json3-dev  # host build and tests
  python3 python3-numpy python3-matplotlib             # figures
  python3-dev pybind11-dev python3-pybind11 python3-pytest  # the dpc Python package and its tests (python/)
  gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib  # Cortex-M builds
  qemu-system-arm                                      # firmware-in-the-loop on emulated M7/M4
  valgrind                                             # host instruction counts (benchmarks)
  doxygen                                              # the API reference (cmake --build build --target docs)
  mkdocs                                               # the documentation site (docs/build-site.sh)
  gcovr                                                # coverage of core/ (tests/coverage.sh)
  clang-14 libclang-rt-14-dev                          # libFuzzer, ASan, UBSan (tests/fuzz/run_fuzz.sh)
  clang-tidy-14 cppcheck                               # static analysis (tests/static_analysis.sh)
  slurm-wlm munge                                      # a campaign on a one-node Slurm cluster (sim_host/campaign/slurm/)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

as_root=()
[ "$(id -u)" -eq 0 ] || as_root=(sudo)
echo "install-deps: installing ${missing[*]}"
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
