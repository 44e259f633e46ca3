"""dpc.campaign flies what dpc_campaign flies: the same rows of runs.csv, value for value."""

import numpy as np
import pytest

import dpc
from conftest import call_while_ticking, run_tool, tool_path

COLUMNS = ["Ixx_factor", "Iyy_factor", "Izz_factor", "Ixz_factor", "S_factor", "gamma_factor", "mass_kg"]


@pytest.fixture(scope="session")
def dpc_campaign():
    return tool_path("DPC_CAMPAIGN", "sim_host/dpc_campaign")


def test_campaign_matches_dpc_campaigns_runs_csv(dpc_campaign, tmp_path):
    rc, _, err = run_tool(dpc_campaign, "--runs", "6", "--seed", "7", "--steps", "400", "--threads", "2",
                          "--no-plots", "--out", str(tmp_path))
    assert rc == 0, err
    header, columns, *rows = (tmp_path / "runs.csv").read_text().splitlines()
    rows = [row.split(",") for row in rows]
    names = columns.split(",")
    study = dpc.study_from_dict({"steps": 400})  # the paper study, as dpc_campaign's default with --steps
    got = dpc.campaign(study, runs=6, seed=7, threads=1)
    assert got["header"] == header
    assert len(got["run"]) == len(rows) == 6 * 5
    col = {name: [row[i] for row in rows] for i, name in enumerate(names)}
    assert got["run"].tolist() == [int(v) for v in col["run"]]
    assert got["mode"].tolist() == col["mode"]
    for name in COLUMNS:
        assert np.array_equal(got[name], np.array([float(v) for v in col[name]])), name
    assert got["delay_error"].tolist() == [int(v) for v in col["delay_error"]]
    assert got["noise_seed"].tolist() == [int(v) for v in col["noise_seed"]]
    assert got["bounded"].tolist() == [v == "1" for v in col["bounded"]]
    rms = np.array([[float(row[names.index(f"rms_{a}_deg")]) for a in ("phi", "theta", "psi")] for row in rows])
    assert np.array_equal(got["rms_deg"], rms)
    assert not got["bounded"].all() and got["bounded"].any()  # a fixture where the modes differ


def test_campaign_releases_the_gil():
    study = dpc.study_from_dict({"steps": 400})
    got, gap, seconds = call_while_ticking(lambda: dpc.campaign(study, runs=100, threads=1))  # about 0.2 s
    assert gap < seconds / 2, (gap, seconds)
    assert len(got["run"]) == 500


def test_a_bad_campaign_is_refused_naming_the_argument():
    with pytest.raises(ValueError, match=r"^runs: expected 1 <= runs <= 10000000, got 0$"):
        dpc.campaign(dpc.paper_study(), runs=0)
    with pytest.raises(ValueError, match=r"^precision: expected float or double, got 'half'$"):
        dpc.campaign(dpc.paper_study(), runs=1, precision="half")
