#!/usr/bin/env python3
"""What one dpc_step executes on an emulated board, instruction by instruction, by class.

    firmware/tools/step_profile.py [--board m7|m4] [--call N] [--listing FILE]

Runs the smoke image (build-<board>/firmware/smoke.elf: the paper's controller on a fixed
state) under QEMU with one instruction per translation block and the execution log on,
cuts out the N-th call of dpc_step (from its first instruction to its return into the
caller), and counts its instructions by class: floating-point arithmetic, floating-point
loads and stores (single and block), core-register loads and stores, and the rest
(addressing, compares, branches, the call). --listing writes the executed instructions
with their disassembly. A developer's tool, for finding where a step's instructions go:
the benchmark (sim_host/bench/run_bench.sh) is where the figures come from.
"""
import argparse
import collections
import os
import re
import subprocess
import sys
import tempfile

BOARDS = {"m7": ("mps2-an500", "cortex-m7"), "m4": ("mps2-an386", "cortex-m4")}
CLASSES = [
    ("fp arithmetic", re.compile(r"^v(fma|fms|fnma|fnms|mul|nmul|add|sub|div|neg|abs|sqrt|cmp|cmpe|sel|max|min|mla|mls)")),
    ("fp load", re.compile(r"^vld|^vpop")),
    ("fp store", re.compile(r"^vst|^vpush")),
    ("fp move", re.compile(r"^vmov|^vmrs|^vmsr|^vcvt")),
    ("core load", re.compile(r"^ldr|^ldm|^pop")),
    ("core store", re.compile(r"^str|^stm|^push")),
]


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--board", choices=sorted(BOARDS), default="m7")
    ap.add_argument("--call", type=int, default=500, help="which call of dpc_step (1-based; default 500)")
    ap.add_argument("--listing", help="write the executed instructions here")
    args = ap.parse_args(argv[1:])
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    elf = os.path.join(root, "build-%s" % args.board, "firmware", "smoke.elf")
    if not os.path.exists(elf):
        sys.exit("step_profile: %s not found: cmake --build --preset cortex-%s --target smoke" % (elf, args.board))
    machine, cpu = BOARDS[args.board]
    disassembly = {}
    for line in subprocess.run(["arm-none-eabi-objdump", "-d", "--no-show-raw-insn", elf], capture_output=True,
                               text=True, check=True).stdout.splitlines():
        m = re.match(r"\s+([0-9a-f]+):\s+(\S+)\s*(.*)", line)
        if m:
            disassembly[int(m.group(1), 16)] = (m.group(2), m.group(3))
    entry = None
    for line in subprocess.run(["arm-none-eabi-nm", elf], capture_output=True, text=True, check=True).stdout.splitlines():
        w = line.split()
        if len(w) == 3 and w[2] == "dpc_step":
            entry = int(w[0], 16) & ~1
    if entry is None:
        sys.exit("step_profile: no dpc_step in %s" % elf)
    with tempfile.TemporaryDirectory() as tmp:
        log = os.path.join(tmp, "exec.log")
        subprocess.run(["qemu-system-arm", "-M", machine, "-cpu", cpu, "-nographic", "-monitor", "none", "-serial", "null",
                        "-semihosting-config", "enable=on,target=native", "-icount", "shift=0", "-singlestep",
                        "-d", "exec,nochain", "-D", log, "-kernel", elf], capture_output=True, timeout=600, check=False)
        pcs, calls, previous, caller_return = [], 0, None, None
        with open(log) as f:
            for line in f:
                m = re.search(r"\[[0-9a-f]+/([0-9a-f]+)/", line)
                if not m:
                    continue
                pc = int(m.group(1), 16)
                if pc == entry:
                    calls += 1
                    if calls == args.call:
                        caller_return = previous + 4  # after the caller's BL, a 32-bit instruction
                if caller_return is not None:
                    if pc == caller_return:
                        break
                    pcs.append(pc)
                previous = pc
    if calls < args.call:
        sys.exit("step_profile: the smoke image made %d calls of dpc_step, fewer than %d" % (calls, args.call))
    counts = collections.Counter()
    for pc in pcs:
        mnemonic = disassembly.get(pc, ("?", ""))[0]
        counts[next((name for name, rx in CLASSES if rx.match(mnemonic)), "other")] += 1
    print("dpc_step call %d on %s: %d instructions" % (args.call, cpu, len(pcs)))
    for name, _ in CLASSES + [("other", None)]:
        print("  %-14s %5d" % (name, counts[name]))
    if args.listing:
        with open(args.listing, "w") as out:
            for i, pc in enumerate(pcs):
                mnemonic, operands = disassembly.get(pc, ("?", ""))
                out.write("%5d %8x  %-10s %s\n" % (i, pc, mnemonic, operands))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
