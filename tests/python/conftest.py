"""Fixtures of the dpc package's tests. ctest sets PYTHONPATH (the build's python/) and
DPC_SIM, DPC_DESIGN, DPC_CAMPAIGN (the commands of the same build); by hand from the source
tree, where the commands default to build/'s:
    PYTHONPATH=build/python /usr/bin/python3 -m pytest tests/python
"""

import os
import pathlib
import subprocess
import threading
import time

import numpy as np
import pytest

SOURCE_DIR = pathlib.Path(__file__).resolve().parents[2]
SCENARIOS = SOURCE_DIR / "sim_host" / "scenarios"


def tool_path(variable, build_relative):
    """The command named by the environment variable, else the one in the source tree's build/."""
    path = os.environ.get(variable, str(SOURCE_DIR / "build" / build_relative))
    assert os.access(path, os.X_OK), f"no such command {path} (set {variable})"
    return path


@pytest.fixture(scope="session")
def dpc_sim():
    return tool_path("DPC_SIM", "sim_host/dpc_sim")


@pytest.fixture(scope="session")
def dpc_design():
    return tool_path("DPC_DESIGN", "sim_host/design/dpc_design")


def run_tool(tool, *args):
    """A command's exit status, stdout and stderr."""
    p = subprocess.run([tool, *args], capture_output=True, text=True, check=False)
    return p.returncode, p.stdout, p.stderr


def read_csv_exact(path):
    """The header and the values of a dpc_sim CSV, each parsed as an exact float64."""
    lines = pathlib.Path(path).read_text().splitlines()
    header = lines[0].split(",")
    values = np.array([[float(v) for v in line.split(",")] for line in lines[1:]], dtype=np.float64)
    return header, values


def f32(values):
    return np.asarray(values, dtype=np.float32)


def call_while_ticking(call):
    """Runs call() in a thread while this one runs Python, and returns (result, largest_gap,
    seconds): the longest time inside the call in which this thread did not run. A call that
    holds the GIL from start to end stops this thread for all of it, bar a switch interval
    (5 ms) at either end; one that releases it, for no longer than the OS deschedules it."""
    window, ticks, done = [], [], threading.Event()

    def run():
        start = time.perf_counter()
        window.append(call())
        window.extend((start, time.perf_counter()))
        done.set()

    worker = threading.Thread(target=run)
    worker.start()
    while not done.is_set():
        ticks.append(time.perf_counter())
    worker.join()
    result, start, end = window
    inside = [start] + [t for t in ticks if start < t < end] + [end]
    return result, max(b - a for a, b in zip(inside, inside[1:])), end - start
