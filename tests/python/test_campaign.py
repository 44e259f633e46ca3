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


def test_campaign_shards_cover_the_campaign_once(dpc_campaign, tmp_path):
    study = dpc.study_from_dict({"steps": 400})
    whole = dpc.campaign(study, runs=5, seed=7, threads=1)
    parts = [dpc.campaign(study, runs=5, seed=7, threads=1, shard=(i, 3)) for i in range(3)]
    for key in ["run", "mode", "noise_seed", "bounded"] + COLUMNS:
        assert np.array_equal(np.concatenate([p[key] for p in parts]), whole[key]), key
    assert np.array_equal(np.concatenate([p["rms_deg"] for p in parts]), whole["rms_deg"])
    rc, _, err = run_tool(dpc_campaign, "--runs", "5", "--seed", "7", "--steps", "400", "--threads", "1",
                          "--shard", "1/3", "--no-plots", "--out", str(tmp_path))
    assert rc == 0, err
    rows = (tmp_path / "runs.csv").read_text().splitlines()[2:]
    assert parts[1]["run"].tolist() == [int(row.split(",")[0]) for row in rows]


@pytest.mark.parametrize("shard", [(3, 3), (-1, 2), (0, 0), (0.5, 2), "1/2", 3])
def test_campaign_refuses_a_shard_outside_its_campaign(shard):
    with pytest.raises(ValueError, match=r"^shard: expected \(I, N\) with 0 <= I < N"):
        dpc.campaign(dpc.study_from_dict({"steps": 400}), runs=5, shard=shard)
