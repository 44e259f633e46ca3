#!/usr/bin/env bash
# Fingerprints of every result that a refactoring must leave bit-identical: the dpc_sim
# study (all five controllers, float and double, and its variants), the design reports of
# the shipped designs (margins and flying qualities), the host flight loop of every mode,
# and, where the cross builds exist, the target scenario checksums and the
# quick benchmark's instruction counts. One line per result: "<name> <sha256 or figure>".
#
#   tests/tools/fingerprint.sh [SOURCE_DIR] > fingerprints.txt
#
# SOURCE_DIR (default: this checkout) must hold built presets: build/ (host) and
# optionally build-m7/ and build-m4/. Compare two commits by running it in two worktrees
# and diffing the outputs.
set -euo pipefail
src=$(cd "${1:-$(dirname "$0")/../..}" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sim="$src/build/sim_host/dpc_sim"
[ -x "$sim" ] || sim="$src/build/sim_host/dpc_sim/dpc_sim"
fc="$src/build/firmware"

study() {  # name, dpc_sim flags...
  local name=$1; shift
  "$sim" --compare --no-plots --out "$work/$name" "$@" > /dev/null
  (cd "$work/$name" && find . -type f \( -name '*.csv' -o -name '*.json' -o -name '*.md' \) | LC_ALL=C sort |
     while read -r f; do echo "study/$name/${f#./} $(sha256sum "$f" | cut -d' ' -f1)"; done)
}
study default
study double --precision double
study continuous --plant continuous
study continuous_double --plant continuous --precision double
study feedforward --feedforward
study zoh --discretization zoh --precision double
study mass15 --mass 15
study plant_mass12 --plant-mass 12 --precision double
study order1 --omega0 0.5 --order 1

design="$src/build/sim_host/design/dpc_design"
if [ -x "$design" ]; then
  for d in paper lqr robust recommended; do
    "$design" "$src/sim_host/design/designs/$d.json" --report "$work/design_$d.json" > "$work/design_$d.txt"
    echo "design/$d/report.json $(sha256sum "$work/design_$d.json" | cut -d' ' -f1)"
    echo "design/$d/report.txt $(sed "s|$src/||" "$work/design_$d.txt" | sha256sum | cut -d' ' -f1)"
  done
fi

for mode in $("$sim" --list-modes); do
  echo "fc_host/$mode $("$fc/fc_scenario_host" --mode "$mode" --steps 2000 --rows | grep -v "^dpc_step cost" | sed "s/ sizeof(dpc_t)=[0-9]*//" | sha256sum | cut -d' ' -f1)"
  echo "fc_host_strict/$mode $("$fc/fc_scenario_host_strict" --mode "$mode" --steps 2000 --rows | grep -v "^dpc_step cost" | sed "s/ sizeof(dpc_t)=[0-9]*//" | sha256sum | cut -d' ' -f1)"
done
echo "fc_host/continuous $("$fc/fc_scenario_host" --plant continuous --steps 2000 --rows | grep -v "^dpc_step cost" | sed "s/ sizeof(dpc_t)=[0-9]*//" | sha256sum | cut -d' ' -f1)"

for board in m7 m4; do
  dir="$src/build-$board/firmware"
  [ -d "$dir" ] || continue
  if [ $board = m7 ]; then machine=mps2-an500; cpu=cortex-m7; else machine=mps2-an386; cpu=cortex-m4; fi
  qemu() {
    timeout 300 qemu-system-arm -M $machine -cpu $cpu -nographic -monitor none -serial null \
      -semihosting-config enable=on,target=native -icount shift=0 -kernel "$1" 2>&1 >/dev/null || true
  }
  for elf in "$dir"/fc_scenario*.elf "$dir"/fc_fil*.elf "$dir"/fc_fault_nan_state.elf; do
    [ -f "$elf" ] || continue
    qemu "$elf" | grep -E "checksum|^steps" | sed "s|^|target_$board/$(basename "$elf" .elf) |"
  done
  [ -f "$dir/bench_quick.elf" ] && qemu "$dir/bench_quick.elf" | grep -E "^mode |^baseline " |
    sed "s|^|bench_quick_$board |"
done
