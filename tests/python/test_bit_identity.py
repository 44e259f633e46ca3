"""dpc.simulate returns exactly the numbers dpc_sim writes for the same study."""

import numpy as np
import pytest

import dpc
from conftest import SCENARIOS, read_csv_exact, run_tool

TRAJECTORY = {"x": 2, "x_d": 8, "u": 14, "d": 17, "dhat": 20, "dpred": 23}  # first column of each
PREDICTION = {"chi": 2, "xp": 8}


def assert_columns_equal(run, values, columns):
    for name, first in columns.items():
        ours = getattr(run, name)
        theirs = values[:, first:first + ours.shape[1]]
        # Equal as float64 bit patterns (NaN-safe): %.17g round-trips every double.
        assert np.array_equal(ours.view(np.int64), theirs.view(np.int64)), name


@pytest.mark.parametrize("study_file, controller, precision", [
    ("paper.json", "proposed", "float"),
    ("paper.json", "classic", "float"),
    ("paper.json", "dob-hold", "double"),
    ("heavy_helicopter.json", "proposed", "float"),
    ("step_sequence.json", "corrected", "double"),
])
def test_simulate_matches_dpc_sim_csv(dpc_sim, tmp_path, study_file, controller, precision):
    path = SCENARIOS / study_file
    rc, _, err = run_tool(dpc_sim, "--config", str(path), "--controller", controller, "--precision", precision,
                             "--out", str(tmp_path))
    assert rc == 0, err
    run = dpc.simulate(dpc.load_study(path), controller=controller, precision=precision)
    header, trajectory = read_csv_exact(tmp_path / "trajectory.csv")
    assert header[:2] == ["k", "t"] and header[TRAJECTORY["dpred"]] == "dpred1"
    assert len(run.t) == len(trajectory) > 1000
    assert np.array_equal(run.k, trajectory[:, 0].astype(np.int64))
    assert np.array_equal(run.t.view(np.int64), trajectory[:, 1].view(np.int64))
    assert_columns_equal(run, trajectory, TRAJECTORY)
    _, prediction = read_csv_exact(tmp_path / "prediction.csv")
    assert_columns_equal(run, prediction, PREDICTION)
    assert (run.controller, run.precision, run.stopped_at) == (controller, precision, -1)


def test_the_default_controller_is_the_studys_own():
    study = dpc.load_study(SCENARIOS / "paper.json")
    assert study.controller == "proposed"
    assert np.array_equal(dpc.simulate(study).u, dpc.simulate(study, controller="proposed").u)
    assert not np.array_equal(dpc.simulate(study).u, dpc.simulate(study, controller="classic").u)


def test_the_paper_study_is_dpc_sims_default(dpc_sim, tmp_path):
    rc, _, err = run_tool(dpc_sim, "--out", str(tmp_path))
    assert rc == 0, err
    _, trajectory = read_csv_exact(tmp_path / "trajectory.csv")
    run = dpc.simulate(dpc.paper_study())
    assert_columns_equal(run, trajectory, TRAJECTORY)


def test_a_study_from_a_dict_is_the_file_it_writes(tmp_path):
    study = dpc.load_study(SCENARIOS / "step_sequence.json")
    import json
    again = dpc.study_from_dict(json.loads(study.to_json()), base_dir=SCENARIOS)
    assert again.to_json() == study.to_json()
    assert np.array_equal(dpc.simulate(again).x, dpc.simulate(study).x)
