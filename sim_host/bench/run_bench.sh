#!/usr/bin/env bash
# The whole benchmark suite: host (ns per step, callgrind instructions per step, both
# horizon forms side by side) and the
# emulated Cortex-M7 and Cortex-M4 (exact instructions per dpc_step at -O2 and -Os, the
# baselines, scaling in h and r, stack, sizes). Writes out/bench/: bench.json, bench.md,
# scaling.png, figures.json and the raw outputs.
#
# The short run is also CI's gate: it measures every figure of sim_host/bench/baseline.json
# (exact QEMU counts on both boards, stack, sizes; see bench_gate.py for the rules) and
# exits 1 when one regresses or a target met in the baseline is missed.
#
#   sim_host/bench/run_bench.sh           the full suite (8 to 10 minutes on 2 cores), no gate
#   sim_host/bench/run_bench.sh --quick   short runs (CI): 200 scenario steps per mode, gated
#   sim_host/bench/run_bench.sh --quick --write-baseline
#                                         the short run's figures become the baseline; commit
#                                         baseline.json on its own, saying why they moved
set -euo pipefail
cd "$(dirname "$0")/../.."
quick=0
write_baseline=0
for arg in "$@"; do
  case "$arg" in
    --quick) quick=1 ;;
    --write-baseline) write_baseline=1 ;;
    *) echo "run_bench.sh: unknown option '$arg' (--quick, --write-baseline)" >&2; exit 2 ;;
  esac
done
if [ $write_baseline = 1 ] && [ $quick = 0 ]; then
  echo "run_bench.sh: --write-baseline needs --quick (the baseline holds the short run's figures)" >&2
  exit 2
fi
baseline=sim_host/bench/baseline.json
out=out/bench
mkdir -p "$out/raw"
rm -f "$out/bench.md" "$out/bench.json" "$out/figures.json"  # a failed run leaves no stale verdict
jobs=$(nproc 2>/dev/null || echo 2)

echo "== building host, cortex-m7, cortex-m4"
for preset in host cortex-m7 cortex-m4; do
  cmake --preset "$preset" >/dev/null
done
cmake --build --preset host -j "$jobs" --target dpc_bench
images="bench_O2 bench_Os"
[ $quick = 1 ] && images="bench_quick"
for preset in cortex-m7 cortex-m4; do
  cmake --build --preset "$preset" -j "$jobs" --target $images dpc dpc_Os dpc_stack_usage
done

echo "== host: ns per step"
if [ $quick = 1 ]; then
  build/sim_host/dpc_bench timing --steps 1000 --passes 1 > "$out/raw/host_timing.json"
else
  build/sim_host/dpc_bench timing --steps 10000 --passes 4 > "$out/raw/host_timing.json"
fi

echo "== host: ns per step of both horizon forms (core, proposed, r = 2, h = 30, 300, 1000)"
if [ $quick = 1 ]; then
  build/sim_host/dpc_bench horizons --steps 1000 --passes 1 > "$out/raw/host_horizons.json"
else
  build/sim_host/dpc_bench horizons --steps 10000 --passes 4 > "$out/raw/host_horizons.json"
fi

echo "== host: callgrind instructions per step (replays of 1000 and 2000 steps, differenced)"
: > "$out/raw/host_callgrind.txt"
horizon_impls=""
for h in 30 300 1000; do horizon_impls="$horizon_impls constant-time-h$h direct-h$h"; done
for impl in $(build/sim_host/dpc_bench list) $horizon_impls; do
  for n in 1000 2000; do
    ir=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null build/sim_host/dpc_bench replay "$impl" "$n" 2>&1 |
         sed -n 's/.*Collected : \([0-9]*\).*/\1/p')
    echo "$impl $n $ir" >> "$out/raw/host_callgrind.txt"
  done
done

echo "== targets: exact instruction counts under QEMU"
for board in m7 m4; do
  if [ $board = m7 ]; then machine=mps2-an500; cpu=cortex-m7; else machine=mps2-an386; cpu=cortex-m4; fi
  for image in $images; do
    echo "   $board $image"
    qemu-system-arm -M $machine -cpu $cpu -nographic -monitor none -serial null \
      -semihosting-config enable=on,target=native -icount shift=0 \
      -kernel "build-$board/firmware/$image.elf" 2> "$out/raw/${board}_${image}.txt" >/dev/null
  done
  arm-none-eabi-size -t "build-$board/core/libdpc.a" > "$out/raw/${board}_size_O2.txt"
  arm-none-eabi-size -t "build-$board/firmware/libdpc_Os.a" > "$out/raw/${board}_size_Os.txt"
  for lib in "build-$board/core/libdpc.a" "build-$board/firmware/libdpc_Os.a"; do
    arm-none-eabi-nm --size-sort -S -C "$lib" | grep -E " dpc_step$| \(anonymous namespace\)::step_once\(| dpc::Controller<.*>::step_state<" || true
  done > "$out/raw/${board}_step_symbols.txt"
  find "build-$board/firmware/CMakeFiles/dpc_stack_usage.dir" \( -name '*.su' -o -name '*.ci' \) -exec cp {} "$out/raw/" \;
  for ext in su ci; do
    f=$(find "$out/raw" -maxdepth 1 -name "dpc_step.cpp*.$ext" | head -1)
    [ -n "$f" ] && mv "$f" "$out/raw/${board}_dpc.$ext"
  done
done

echo "== report"
gate=()
if [ $write_baseline = 1 ]; then
  gate=(--write-baseline "$baseline")
elif [ $quick = 1 ]; then
  gate=(--baseline "$baseline")
fi
/usr/bin/python3 sim_host/bench/bench_report.py "$out" $([ $quick = 1 ] && echo --quick) "${gate[@]}"
