#!/usr/bin/env python3
"""Writes the seed corpus of fuzz_c_api.cpp into tests/fuzz/corpus/: short programs in its
input format (see the harness's header) that reach every operation, every configuration
kind, every target and the overflow path, for libFuzzer to mutate from."""
import os
import struct

INIT, STEP, BURST, RESET, TELEMETRY, SAFE, DROPOUT, SWITCH = range(8)
SLOT0, SLOT1, NULL = b"\x00", b"\x0c", b"\x0d"
SPECIALS = {"0": 0, "-0": 1, "1": 2, "-1": 3, "nan": 4, "-nan": 5, "inf": 6, "-inf": 7, "max": 8,
            "-max": 9, "min": 10, "denorm": 11, "-denorm": 12, "1e-30": 13, "1e19": 14, "1e30": 15}


def misaligned(offset):
    return bytes([14, (offset - 1) % 15])


def special(name):
    return bytes([0, SPECIALS[name]])


def moderate(value):  # int16 / 1e4
    return bytes([5]) + struct.pack("<h", int(round(value * 1e4)))


def op(code, target, payload=b""):
    return bytes([code]) + target + payload


def init_paper(target=SLOT0):
    return op(INIT, target, b"\x00")


def init_variant(delay, mode, order, gain_byte, limits, target=SLOT0, filter_byte=0, max_dropouts=5, code=INIT):
    return op(code, target, bytes([2, delay - 1, mode, order, filter_byte, max_dropouts, gain_byte, 1 if limits else 0]))


def step(x, x_ref, u_ff=None, flags=0, target=SLOT0):
    payload = b"".join(x) + b"".join(x_ref) + (b"".join(u_ff) if u_ff else b"")
    return op(STEP, target, bytes([flags | (4 if u_ff else 0)]) + payload)


def dropout(x_ref, u_ff=None, flags=0, target=SLOT0):
    payload = b"".join(x_ref) + (b"".join(u_ff) if u_ff else b"")
    return op(DROPOUT, target, bytes([flags | (4 if u_ff else 0)]) + payload)


def burst(n, target=SLOT0):  # as bursts of at most 64 steps
    out = b""
    while n > 0:
        out += op(BURST, target, bytes([min(n, 64) - 1]) + moderate(0.5))
        n -= 64
    return out


small = [moderate(0.01 * i) for i in range(6)]
seeds = {
    "paper_run": b"\x00" + init_paper() + burst(200) + op(TELEMETRY, SLOT0, b"\x00") + op(SAFE, SLOT0, b"\x00")
    + op(RESET, SLOT0) + op(TELEMETRY, SLOT0, b"\x00") + step(small, small),
    "limits_and_overflow": b"\x11" + init_variant(10, 0, 2, 200, True) + burst(60)
    + step([special("1e30")] * 6, small) + step(small, small) + step([special("max")] * 6, small, [special("1e30")] * 3),
    "nonfinite_arguments": b"\x22" + init_paper() + burst(40) + step([special("nan")] + small[1:], small)
    + step(small, [special("inf")] + small[1:]) + step(small, small, [special("-inf")] * 3)
    + step(small, small, flags=1) + step(small, small, flags=2) + step(small, small, flags=8),
    "garbage_and_null_configs": b"\x33" + op(INIT, SLOT0, b"\x03" + bytes(range(256)) * 2) + op(INIT, SLOT0, b"\x04")
    + init_paper(NULL) + init_paper(misaligned(3)) + step(small, small) + init_paper() + op(INIT, SLOT0, b"\x04"),
    "mutated_config": b"\x44" + op(INIT, SLOT0, b"\x01\x03" + struct.pack("<H", 0) + special("nan")
                                   + struct.pack("<H", 60) + special("1e30") + struct.pack("<H", 122) + b"\x09\x00\x00\x00")
    + op(INIT, SLOT0, b"\x01\x01" + struct.pack("<H", 105) + struct.pack("<H", 3)) + burst(10),
    "targets": b"\x55" + step(small, small, target=SLOT1) + op(RESET, SLOT1) + op(TELEMETRY, NULL, b"\x00")
    + op(SAFE, misaligned(8), b"\x00") + init_paper(SLOT1) + burst(35, SLOT1) + op(RESET, misaligned(1))
    + op(TELEMETRY, SLOT1, b"\x01") + op(SAFE, SLOT1, b"\x01"),
    # T = 1e30 with omega0 T = 0.1: the predictor's C_p = T^j C(h, j+1) overflows float.
    "precompute_overflow": b"\x88" + op(INIT, SLOT0, b"\x01\x01" + struct.pack("<H", 0) + bytes([2]) + struct.pack("<f", 1e30)
                                         + struct.pack("<H", 1) + bytes([2]) + struct.pack("<f", 1e-31)) + burst(3),
    "every_mode": b"\x66" + b"".join(init_variant(30, mode, 2, 128, mode % 2 == 0) + burst(70) for mode in range(5)),
    # Before any measurement, within the paper's 50-sample limit, past it, and back; then a
    # filtered variant with a limit of 5.
    "dropout_gaps": b"\x99" + dropout(small) + init_paper() + dropout(small) + burst(40)
    + b"".join(dropout(small) for _ in range(52)) + step(small, small) + dropout([special("nan")] + small[1:])
    + dropout(small, [special("inf")] * 3) + dropout(small, flags=2) + dropout(small, flags=8) + dropout(small, target=NULL)
    + init_variant(30, 0, 2, 128, False, filter_byte=60, max_dropouts=5) + burst(40)
    + b"".join(dropout(small) for _ in range(7)) + burst(3),
    # Switches that run (the paper's mode and delay, other gains, filter, order and limits) and
    # those refused (another delay, another mode, garbage, NULL, no controller), then a reset.
    "design_switch": b"\xaa" + op(SWITCH, SLOT0, b"\x00") + init_paper() + burst(100)
    + init_variant(30, 0, 1, 200, True, filter_byte=50, code=SWITCH) + burst(40)
    + init_variant(10, 0, 1, 128, False, code=SWITCH) + init_variant(30, 2, 1, 128, False, code=SWITCH)
    + op(SWITCH, SLOT0, b"\x03" + bytes(range(256)) * 2) + op(SWITCH, SLOT0, b"\x04") + op(SWITCH, SLOT0, b"\x00")
    + burst(20) + op(RESET, SLOT0) + op(RESET, SLOT0) + burst(5) + op(SWITCH, NULL, b"\x00"),
    "short_delays": b"\x77" + init_variant(1, 1, 0, 100, False) + burst(5) + init_variant(2, 0, 0, 100, True)
    + burst(9) + init_variant(64, 0, 4, 130, False) + burst(140),
}

here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus")
os.makedirs(here, exist_ok=True)
for name, data in seeds.items():
    with open(os.path.join(here, name), "wb") as f:
        f.write(data)
print(f"{len(seeds)} seeds in {here}")
