#!/usr/bin/env bash
# The project's whole test suite: host Release build (-Werror) with every test, the same
# under ASan/UBSan, and the Cortex-M7 and Cortex-M4 cross builds with their emulated
# tests under QEMU. Usage: tests/run-all.sh [preset ...]  (default: all four)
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
done
echo "=== all test presets passed: ${presets[*]} ==="
