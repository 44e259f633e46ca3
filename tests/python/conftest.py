"""Fixtures of the dpc package's tests. ctest sets DPC_SIM (the dpc_sim of the same build)
and PYTHONPATH (the build's python/); run by hand from the source tree:
    PYTHONPATH=build/python DPC_SIM=build/sim_host/dpc_sim /usr/bin/python3 -m pytest tests/python
"""

import os
import pathlib
import subprocess

import numpy as np
import pytest

SOURCE_DIR = pathlib.Path(__file__).resolve().parents[2]
SCENARIOS = SOURCE_DIR / "sim_host" / "scenarios"


@pytest.fixture(scope="session")
def dpc_sim():
    path = os.environ.get("DPC_SIM", str(SOURCE_DIR / "build" / "sim_host" / "dpc_sim"))
    assert os.access(path, os.X_OK), f"no dpc_sim at {path} (set DPC_SIM)"
    return path


def run_dpc_sim(dpc_sim, *args):
    """dpc_sim's exit status, stdout and stderr."""
    p = subprocess.run([dpc_sim, *args], capture_output=True, text=True, check=False)
    return p.returncode, p.stdout, p.stderr


def read_csv_exact(path):
    """The header and the values of a dpc_sim CSV, each parsed as an exact float64."""
    lines = pathlib.Path(path).read_text().splitlines()
    header = lines[0].split(",")
    values = np.array([[float(v) for v in line.split(",")] for line in lines[1:]], dtype=np.float64)
    return header, values


def f32(values):
    return np.asarray(values, dtype=np.float32)
