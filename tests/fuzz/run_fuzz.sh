#!/usr/bin/env bash
# Builds the C API fuzzer (fuzz_c_api.cpp with libdpc's source compiled in) with clang 14,
# libFuzzer, AddressSanitizer and UndefinedBehaviorSanitizer, and runs it for a bounded
# time from the committed seed corpus. Prints the executions and every finding.
#   tests/fuzz/run_fuzz.sh [SECONDS] [libFuzzer option ...]     default 60 s, one process
#   FUZZ_JOBS=N tests/fuzz/run_fuzz.sh SECONDS                    N processes sharing the corpus
#                                                                   (one per core), executions summed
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
# -O2 and the two ignore lists (each says why) make it about 15x faster than -O1 with
# Eigen traced and checked by UBSan: ASan still covers every access.
clang++-14 -std=c++17 -g -O2 -fno-omit-frame-pointer \
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
  -fsanitize-coverage-ignorelist=tests/fuzz/coverage_ignore.txt -fsanitize-ignorelist=tests/fuzz/ubsan_ignore.txt \
  -I core/include -I build/core/generated -isystem /usr/include/eigen3 \
  tests/fuzz/fuzz_c_api.cpp core/src/dpc.cpp core/src/dpc_step.cpp -o "$out/fuzz_c_api"

jobs=${FUZZ_JOBS:-1}
set +e
if [ "$jobs" -le 1 ]; then
  "$out/fuzz_c_api" -max_total_time="$seconds" -max_len=1024 -print_final_stats=1 \
    -artifact_prefix="$out/artifacts/" "$@" "$out/corpus" tests/fuzz/corpus 2>&1 | tee "$out/fuzz.log" \
    | grep -E '^(#[0-9]+ +(INITED|DONE|pulse)|==[0-9]+==|SUMMARY|dpc fuzz|artifact_prefix|Test unit written|stat::number_of_executed_units|stat::peak_rss_mb)'
  rc=${PIPESTATUS[0]}
  logs=("$out/fuzz.log")
else
  # libFuzzer's -jobs: N independent processes on one corpus, each with its own log.
  rm -f "$out"/fuzz-*.log
  (cd "$out" && ./fuzz_c_api -jobs="$jobs" -workers="$jobs" -max_total_time="$seconds" -max_len=1024 \
     -print_final_stats=1 -artifact_prefix=artifacts/ "$@" corpus ../tests/fuzz/corpus > fuzz.log 2>&1)
  rc=$?
  logs=("$out"/fuzz-*.log)
  grep -hE '^(==[0-9]+==|SUMMARY|dpc fuzz|Test unit written|stat::number_of_executed_units)' "$out"/fuzz-*.log
  grep -q -E '^(==[0-9]+==ERROR|SUMMARY|dpc fuzz|Test unit written)' "$out"/fuzz-*.log && rc=1
fi
set -e
executions=$(cat "${logs[@]}" | grep -o 'stat::number_of_executed_units: [0-9]*' | grep -o '[0-9]*$' | awk '{ s += $1 } END { print s + 0 }')
if [ "$rc" -eq 0 ]; then
  echo "fuzz: ${executions} executions in ${seconds} s (${jobs} process(es)), no finding"
else
  echo "fuzz: finding after ${executions} executions (exit ${rc}); see $out/fuzz.log and $out/artifacts/" >&2
  exit 1
fi
