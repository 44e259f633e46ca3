#!/usr/bin/env bash
# The project's whole test suite: host Release build (-Werror) with every test, the same
# under ASan/UBSan, and the Cortex-M7 and Cortex-M4 cross builds with their emulated
# tests under QEMU; then a short run of the benchmark suite, so that it cannot rot.
# Usage: tests/run-all.sh [preset ...]  (default: all four presets and the short benchmark)
set -euo pipefail
cd "$(dirname "$0")/.."

presets=("$@")
[ ${#presets[@]} -gt 0 ] || presets=(host host-sanitize cortex-m7 cortex-m4)
jobs=$(nproc 2>/dev/null || echo 2)

for preset in "${presets[@]}"; do
  echo "=== ${preset} ==="
  cmake --preset "${preset}" >/dev/null
  cmake --build --preset "${preset}" -j "${jobs}"
  ctest --preset "${preset}" -j "${jobs}"
  if [ "${preset}" = host ]; then
    echo "=== API reference (Doxygen; an undocumented public item fails) ==="
    cmake --build --preset host --target docs
  fi
done
if [ $# -eq 0 ]; then
  echo "=== benchmarks, short run (figures into out/bench/) ==="
  sim_host/bench/run_bench.sh --quick > /dev/null
  grep -A12 "^## Targets" out/bench/bench.md
fi
echo "=== all test presets passed: ${presets[*]} ==="
