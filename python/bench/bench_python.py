#!/usr/bin/env python3
"""Speed of the dpc package (figures, not a test): what Python adds to Controller.step, and
dpc.simulate of the paper study against dpc_sim on the same study file.

    PYTHONPATH=build/python /usr/bin/python3 python/bench/bench_python.py build

Best of several repeats, to read the machine at its least disturbed.
"""

import pathlib
import subprocess
import sys
import tempfile
import time

import numpy as np

import dpc

SOURCE_DIR = pathlib.Path(__file__).resolve().parents[2]
STEPS = 200_000
REPEATS = 5


def best_seconds(run, repeats=REPEATS):
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        run()
        best = min(best, time.perf_counter() - start)
    return best


def step_figures():
    x = x_ref = np.zeros(6, np.float32)
    ctl = dpc.Controller(dpc.paper_config())

    def python_loop():
        step = ctl.step
        for _ in range(STEPS):
            step(x, x_ref)

    python_us = best_seconds(python_loop) / STEPS * 1e6
    native_us = best_seconds(lambda: ctl._native_steps(x, x_ref, STEPS)) / STEPS * 1e6
    x64 = np.zeros(6)
    float64_us = best_seconds(lambda: [ctl.step(x64, x64) for _ in range(STEPS)]) / STEPS * 1e6
    return python_us, native_us, float64_us


def simulate_figures(build_dir):
    study_path = SOURCE_DIR / "sim_host" / "scenarios" / "paper.json"
    study = dpc.load_study(study_path)
    simulate_s = best_seconds(lambda: dpc.simulate(study))
    dpc_sim = pathlib.Path(build_dir) / "sim_host" / "dpc_sim"
    with tempfile.TemporaryDirectory() as out:
        command = [str(dpc_sim), "--config", str(study_path), "--out", out]
        dpc_sim_s = best_seconds(lambda: subprocess.run(command, check=True, capture_output=True))
    return simulate_s, dpc_sim_s


def main(build_dir):
    python_us, native_us, float64_us = step_figures()
    print(f"Controller.step, float32 arguments: {python_us:.3f} us a call; dpc_step alone {native_us:.3f} us; "
          f"Python's overhead {python_us - native_us:.3f} us")
    print(f"Controller.step, float64 arguments (checked exact): {float64_us:.3f} us a call")
    simulate_s, dpc_sim_s = simulate_figures(build_dir)
    print(f"paper study (10000 samples, float): dpc.simulate {simulate_s * 1e3:.1f} ms; "
          f"dpc_sim --config (process, and its CSV and JSON files) {dpc_sim_s * 1e3:.1f} ms")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else SOURCE_DIR / "build")
