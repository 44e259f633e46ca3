"""dpc.design and dpc.margins give what dpc_design --study and --report write for the same file."""

import json

import pytest

import dpc
from conftest import SOURCE_DIR, call_while_ticking, run_tool

DESIGNS = SOURCE_DIR / "sim_host" / "design" / "designs"


def test_design_and_margins_are_dpc_designs(dpc_design, tmp_path):
    path = DESIGNS / "lqr.json"  # K by LQR, L by placement: gains the engine makes (each run ~10 s)
    study_path, report_path = tmp_path / "study.json", tmp_path / "report.json"
    rc, _, err = run_tool(dpc_design, str(path), "--study", str(study_path), "--report", str(report_path))
    assert rc == 0, err
    made = dpc.design(path)
    assert made.to_json() == study_path.read_text()
    assert made.config().K.tolist() != dpc.paper_config().K.tolist()  # the gains were made, not the paper's
    report, gap, seconds = call_while_ticking(lambda: dpc.margins(path))
    assert gap < seconds / 2, (gap, seconds)  # the GIL released while the margins are computed
    assert report == json.loads(report_path.read_text())
    assert list(report) == list(json.loads(report_path.read_text()))
    assert list(report["margins"]) == ["proposed", "dob-hold", "corrected", "classic", "none"]
    # The made design runs as dpc_sim runs the study file dpc_design wrote.
    assert (dpc.simulate(made).u == dpc.simulate(dpc.load_study(study_path)).u).all()


def test_a_bad_design_file_is_refused_with_dpc_designs_message(dpc_design, tmp_path):
    path = tmp_path / "bad.json"
    path.write_text(json.dumps({"design": {"lqr": {"Q": [1, 1, 1]}}}))
    rc, _, err = run_tool(dpc_design, str(path))
    assert rc == 3
    for call in (dpc.design, dpc.margins):
        with pytest.raises(dpc.DesignError) as caught:
            call(path)
        assert f"{caught.value}\n" == err
        assert "design.lqr" in str(caught.value)
