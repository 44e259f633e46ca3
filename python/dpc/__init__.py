"""dpc: the delay-compensating predictive controller from Python.

Over the C API (float, what firmware links): Config, paper_config, Controller, delay_steps.
Over the study engine (double, host side): load_study, study_from_dict, paper_study, simulate;
over the design engine: design, margins; the Monte Carlo campaign: campaign.
Float inputs: a float32 array is taken as is; float64, integer arrays and lists only when every
value is exactly a float32 (else ValueError naming the argument). See docs/python.md.
"""

import json
import os

from . import _dpc
from ._errors import *  # noqa: F401,F403  the per-status classes
from ._errors import DesignError, Error, StudyError

Config = _dpc.Config
Controller = _dpc.Controller
Study = _dpc.Study
paper_config = _dpc.paper_config
delay_steps = _dpc.delay_steps
status_str = _dpc.status_str
paper_study = _dpc.paper_study
NX, NU, MAX_DELAY, MAX_ORDER = _dpc.NX, _dpc.NU, _dpc.MAX_DELAY, _dpc.MAX_ORDER


def load_study(path):
    """Reads a study file (JSON) as dpc_sim --config does; StudyError with its message if refused."""
    return _dpc.load_study(os.fspath(path))


def study_from_dict(study, base_dir=".", source="study"):
    """A study from a dict of the study-file schema (docs/studies.md); CSV paths relative to base_dir.

    Refusals are dpc_sim --config's messages with `source` in place of the file name.
    """
    text = json.dumps(study, allow_nan=False)
    return _dpc.study_from_json(text, source, os.fspath(base_dir))


class Simulation:
    """One closed-loop run: numpy arrays row k = sample k, as dpc_sim's CSV files.

    k (N,), t (N,) [s]; x, x_d, chi, xp (N, 6); u, d, dhat, dpred (N, 3); and controller,
    precision, delay_steps, stop_status (0 if none), stopped_at (-1 if none), stop_reason,
    dropout_rejections.
    """

    def __init__(self, fields):
        self.__dict__.update(fields)

    def __repr__(self):
        return (f"Simulation({self.controller}, {self.precision}, {len(self.t)} samples"
                + (f", stopped at {self.stopped_at}: {self.stop_reason})" if self.stopped_at >= 0 else ")"))


def simulate(study, controller=None, precision="float"):
    """Runs the study; controller overrides its mode (None: the study's own), precision is
    "float" (libdpc, the C API) or "double" (the C++ core). The GIL is released while it runs.
    A configuration the controller rejects raises the status's Error with dpc_sim's message."""
    return Simulation(_dpc.simulate(study, controller, precision))


def design(path):
    """The design file's made design (gains by LQR and observer placement where it asks) as a
    Study: what dpc_design --study writes. DesignError with dpc_design's message if refused."""
    return _dpc.design(os.fspath(path))


def margins(path):
    """The exact margins and flying qualities of a design file's design, in every mode: the dict
    of dpc_design --report (keys "margins" and its modes). Releases the GIL while it computes."""
    return json.loads(_dpc.margins_json(os.fspath(path)))


def campaign(study, runs=1000, seed=1, threads=0, precision="float", shard=None):
    """The Monte Carlo campaign of dpc_campaign over `study` (its steps as they are): a dict of
    numpy arrays, one row per run and mode in runs.csv's order and columns (run, mode, the draws,
    bounded, rms_deg (N, 3) for rms_phi/theta/psi_deg), and "header", runs.csv's first line.
    shard=(I, N) flies only slice I of N, the runs dpc_campaign --shard I/N flies.
    threads=0: every core. The GIL is released while it flies."""
    index, count = (0, 1) if shard is None else _shard_pair(shard)
    return _dpc.campaign(study, runs, seed, threads, precision, index, count)


def _shard_pair(shard):
    try:
        index, count = shard
        if int(index) != index or int(count) != count:
            raise TypeError
    except (TypeError, ValueError):
        raise ValueError(f"shard: expected (I, N) with 0 <= I < N, got {shard!r}") from None
    return int(index), int(count)
