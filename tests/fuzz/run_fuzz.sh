#!/usr/bin/env bash
# Builds the C API fuzzer (fuzz_c_api.cpp with libdpc's source compiled in) with clang 14,
# libFuzzer, AddressSanitizer and UndefinedBehaviorSanitizer, and runs it for a bounded
# time from the committed seed corpus. Prints the executions and every finding.
#   tests/fuzz/run_fuzz.sh [SECONDS] [libFuzzer option ...]     default 60 s, one process
# The growing corpus lives in build-fuzz/corpus; a finding is written to
# build-fuzz/artifacts/ (commit it under tests/fuzz/crashes/ as a reproducer, and replay it
# with build-fuzz/fuzz_c_api FILE). Exit status: 0 without a finding, 1 with one.
set -euo pipefail
cd "$(dirname "$0")/../.."

seconds=${1:-60}
shift || true
out=build-fuzz
cmake --preset host >/dev/null  # generates dpc/dpc_build_config.h (the capacities)
mkdir -p "$out/corpus" "$out/artifacts"

# UBSan's "undefined" group includes float-cast-overflow (an out-of-range float-to-int
# conversion); -fno-sanitize-recover turns every report into a finding.
# -O2 and the coverage ignore list (coverage_ignore.txt says why) make it about 4x faster
# than -O1 with Eigen traced; the sanitizers' checks are the same.
clang++-14 -std=c++17 -g -O2 -fno-omit-frame-pointer \
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
  -fsanitize-coverage-ignorelist=tests/fuzz/coverage_ignore.txt \
  -I core/include -I build/core/generated -isystem /usr/include/eigen3 \
  tests/fuzz/fuzz_c_api.cpp core/src/dpc.cpp -o "$out/fuzz_c_api"

set +e
"$out/fuzz_c_api" -max_total_time="$seconds" -max_len=1024 -print_final_stats=1 \
  -artifact_prefix="$out/artifacts/" "$@" "$out/corpus" tests/fuzz/corpus 2>&1 | tee "$out/fuzz.log" \
  | grep -E '^(#[0-9]+ +(INITED|DONE|pulse)|==[0-9]+==|SUMMARY|dpc fuzz|artifact_prefix|Test unit written|stat::number_of_executed_units|stat::peak_rss_mb)'
rc=${PIPESTATUS[0]}
set -e
executions=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$out/fuzz.log" | grep -o '[0-9]*$' || echo 0)
if [ "$rc" -eq 0 ]; then
  echo "fuzz: ${executions} executions in ${seconds} s, no finding"
else
  echo "fuzz: finding after ${executions} executions (exit ${rc}); see $out/fuzz.log and $out/artifacts/" >&2
  exit 1
fi
