#!/usr/bin/env bash
# The project's whole test suite: host Release build (-Werror) with every test and the API
# reference, the same under ASan/UBSan, and the Cortex-M7 and Cortex-M4 cross builds with
# their emulated tests under QEMU; then the design walkthrough of docs/design.md, coverage
# of core/, 60 s of fuzzing, the static analysis, the documentation site and its generated
# tables, short runs of the robustness study, of a campaign on a one-node Slurm cluster and
# of the benchmark suite, so that none of them can rot; the benchmarks' exact figures must
# also hold against their committed baseline (sim_host/bench/baseline.json).
# Usage: tests/run-all.sh [preset ...]  (default: all four presets and everything after them)
set -euo pipefail
cd "$(dirname "$0")/.."

presets=("$@")
[ ${#presets[@]} -gt 0 ] || presets=(host host-sanitize cortex-m7 cortex-m4)
jobs=$(nproc 2>/dev/null || echo 2)
# Each stage's heading carries the seconds since the start, so a slow stage shows in CI's log.
phase() { echo "=== $* (t = ${SECONDS} s) ==="; }

for preset in "${presets[@]}"; do
  phase "${preset}"
  cmake --preset "${preset}" >/dev/null
  cmake --build --preset "${preset}" -j "${jobs}"
  ctest --preset "${preset}" -j "${jobs}"
  if [ "${preset}" = host ]; then
    phase "API reference (Doxygen; an undocumented public item fails)"
    cmake --build --preset host --target docs
  fi
done
if [ $# -eq 0 ]; then
  phase "design walkthrough, Your own helicopter in docs/design.md (tests/walkthrough.sh)"
  tests/walkthrough.sh
  phase "coverage of core/ (>= 95 % lines, >= 90 % branches)"
  tests/coverage.sh
  phase "fuzzing the C API, 60 s (ASan + UBSan)"
  tests/fuzz/run_fuzz.sh 60
  phase "static analysis: clang-tidy and cppcheck over core/, hal/, firmware/ (a finding fails)"
  tests/static_analysis.sh
  phase "documentation: the site strictly, its links, the generated tables (tests/docs_check.sh)"
  tests/docs_check.sh
  phase "robustness study, short run (out/robustness-quick/)"
  /usr/bin/python3 sim_host/robustness/robustness_study.py build out/robustness-quick --quick
  phase "campaign on a one-node Slurm cluster: 4 array tasks, merged, equal to one machine's run (out/slurm-campaign/)"
  sim_host/campaign/slurm/run-local-cluster.sh build out/slurm-campaign --runs 100 --shards 4 --timeout 300
  phase "benchmarks, short run, gated against sim_host/bench/baseline.json (figures into out/bench/)"
  bench_status=0
  sim_host/bench/run_bench.sh --quick > /dev/null || bench_status=$?
  [ -f out/bench/bench.md ] && sed -n '/^## Targets/,$p' out/bench/bench.md
  [ "${bench_status}" = 0 ] || { echo "benchmark stage failed (exit ${bench_status})" >&2; exit "${bench_status}"; }
fi
phase "all test presets passed: ${presets[*]}"
