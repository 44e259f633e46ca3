"""Every C API status reachable from Python raises its own dpc.Error subclass with the code,
dpc_status_str's sentence and the argument; a rejected call leaves the controller as the C API
leaves it; studies are refused with dpc_sim's own messages."""

import json

import numpy as np
import pytest

import dpc
from conftest import SCENARIOS, f32, run_tool

ZERO6 = f32(np.zeros(6))
MAX = np.finfo(np.float32).max


def diagonal_model(cfg, a, b, k, l, h):
    """A = diag(a I, 0.5 I), B = [b I; 0], K = [k I 0], L = [l I 0]: Schur loops, chosen growth."""
    for name, shape in (("A", (6, 6)), ("B", (6, 3)), ("K", (3, 6)), ("L", (3, 6))):
        setattr(cfg, name, np.zeros(shape, np.float32))
    for i in range(3):
        cfg.A[i, i], cfg.A[i + 3, i + 3], cfg.B[i, i], cfg.K[i, i], cfg.L[i, i] = a, 0.5, b, k, l
    cfg.delay_steps = h


def edited(edit):
    cfg = dpc.paper_config()
    edit(cfg)
    return cfg


def set_(name, value):
    return lambda c: setattr(c, name, value)


def set_entry(name, index, value):
    def edit(c):
        getattr(c, name)[index] = value
    return edit


def growth(a, h):
    def edit(c):
        diagonal_model(c, f32(a), 1, f32(a), 1, h)
        c.Md = np.zeros(3)
    return edit


INIT_REJECTIONS = [
    (-3, dpc.SamplePeriodError, set_("T", 0.0)),
    (-4, dpc.DelayRangeError, set_("delay_steps", 0)),
    (-4, dpc.DelayRangeError, set_("delay_steps", dpc.MAX_DELAY + 1)),
    (-6, dpc.OrderRangeError, set_("predictor_order", dpc.MAX_ORDER + 1)),
    (-7, dpc.Omega0Error, set_("omega0", 0.0)),
    (-20, dpc.FilterPoleError, set_("filter_pole", 1.0)),
    (-9, dpc.NonfiniteConfigError, set_entry("A", (0, 0), np.nan)),
    (-10, dpc.InputLimitsError, lambda c: (setattr(c, "u_min", [1, 1, 1]), setattr(c, "u_max", [0, 0, 0]))),
    (-11, dpc.ClosedLoopUnstableError, set_("K", np.zeros((3, 6)))),
    (-12, dpc.ObserverUnstableError, set_("L", np.zeros((3, 6)))),
    (-14, dpc.PrecomputeOverflowError, lambda c: diagonal_model(c, 5, 1, 5, 1, dpc.MAX_DELAY)),
    (-21, dpc.HorizonAmplificationError, growth(1.12, 61)),
]


@pytest.mark.parametrize("status, error, edit", INIT_REJECTIONS)
def test_a_rejected_configuration_raises_its_status(status, error, edit):
    with pytest.raises(error) as caught:
        dpc.Controller(edited(edit))
    e = caught.value
    assert isinstance(e, dpc.Error)
    assert e.status == status and e.sentence == dpc.status_str(status)
    assert str(e) == f"Controller: {dpc.status_str(status)}"


def test_the_growth_fixture_is_accepted_one_sample_shorter():
    dpc.Controller(edited(growth(1.12, 60)))  # so that h = 61 is rejected for the horizon, not the fixture


@pytest.mark.parametrize("status, error, argument, x, x_ref, u_ff", [
    (-15, dpc.NonfiniteStateError, "x", [0, np.nan, 0, 0, 0, 0], ZERO6, None),
    (-15, dpc.NonfiniteStateError, "x", [0, 0, 0, 0, 0, np.inf], ZERO6, None),
    (-16, dpc.NonfiniteReferenceError, "x_ref", ZERO6, [np.nan] * 6, None),
    (-17, dpc.NonfiniteFeedforwardError, "u_ff", ZERO6, ZERO6, [0, -np.inf, 0]),
    (-18, dpc.StepOverflowError, None, [MAX] * 6, ZERO6, None),
])
def test_a_rejected_step_raises_and_changes_nothing(status, error, argument, x, x_ref, u_ff):
    ctl, twin = dpc.Controller(dpc.paper_config()), dpc.Controller(dpc.paper_config())
    for c in (ctl, twin):
        c.step(f32([0.01, 0, 0, 0, 0, 0]), ZERO6)
    before = ctl.telemetry()
    with pytest.raises(error) as caught:
        ctl.step(x, x_ref, u_ff)
    e = caught.value
    where = "Controller.step" + (f": {argument}" if argument else "")
    assert (e.status, str(e)) == (status, f"{where}: {dpc.status_str(status)}")
    assert np.array_equal(e.u, ctl.safe_command()) and e.u.dtype == np.float32
    after = ctl.telemetry()
    assert all(np.array_equal(before[k], after[k]) for k in before)
    x_next = f32([0.02, 0.01, 0, 0, 0, 0])
    assert np.array_equal(ctl.step(x_next, ZERO6), twin.step(x_next, ZERO6))


def test_the_safe_command_is_the_trim_hold():
    cfg = dpc.paper_config()
    assert np.array_equal(dpc.Controller(cfg).safe_command(), -cfg.Md)


def test_a_dropout_before_any_measurement_raises_dropout_limit():
    ctl = dpc.Controller(dpc.paper_config())
    with pytest.raises(dpc.DropoutLimitError) as caught:
        ctl.step_dropout(ZERO6)
    assert caught.value.status == -22
    assert str(caught.value) == f"Controller.step_dropout: {dpc.status_str(-22)}"
    assert ctl.telemetry()["steps"] == 0
    ctl.step(ZERO6, ZERO6)
    ctl.step_dropout(ZERO6)
    assert (ctl.telemetry()["steps"], ctl.telemetry()["dropouts"]) == (2, 1)
    with pytest.raises(dpc.NonfiniteReferenceError, match="^Controller.step_dropout: x_ref: "):
        ctl.step_dropout([np.nan] * 6)


def test_reset_returns_to_sample_zero():
    ctl = dpc.Controller(dpc.paper_config())
    first = ctl.step(f32([0.1, 0, 0, 0, 0, 0]), ZERO6)
    ctl.step(ZERO6, ZERO6)
    ctl.reset()
    assert ctl.telemetry()["steps"] == 0
    assert np.array_equal(ctl.step(f32([0.1, 0, 0, 0, 0, 0]), ZERO6), first)


@pytest.mark.parametrize("status, error, delay_s", [
    (-5, dpc.DelayNotWholeError, f32(0.305)),
    (-4, dpc.DelayRangeError, 0.0),
])
def test_delay_steps_raises_its_status(status, error, delay_s):
    with pytest.raises(error) as caught:
        dpc.delay_steps(delay_s, f32(0.01))
    assert (caught.value.status, str(caught.value)) == (status, f"delay_steps: {dpc.status_str(status)}")
    assert dpc.delay_steps(f32(0.3), f32(0.01)) == 30


def test_a_study_file_is_refused_with_dpc_sims_message(dpc_sim, tmp_path):
    path = tmp_path / "bad.json"
    path.write_text(json.dumps({"controller": {"omega0": 0.35}}))
    rc, _, err = run_tool(dpc_sim, "--config", str(path), "--out", str(tmp_path / "out"))
    assert rc == 2
    with pytest.raises(dpc.StudyError) as caught:
        dpc.load_study(path)
    assert f"dpc_sim: error: {caught.value}\n" == err
    assert "controller.omega0" in str(caught.value)


def test_a_study_dict_is_refused_with_the_same_message_naming_the_source():
    with pytest.raises(dpc.StudyError) as caught:
        dpc.study_from_dict({"controller": {"omega0": 0.35}}, source="my study")
    assert str(caught.value).startswith("my study: controller.omega0")
    with pytest.raises(dpc.StudyError, match="^study: steps: "):
        dpc.study_from_dict({"steps": "many"})


def test_a_study_the_controller_rejects_raises_with_dpc_sims_message(dpc_sim, tmp_path):
    study = json.loads(dpc.load_study(SCENARIOS / "paper.json").to_json())
    study["controller"]["K"] = [[0.0] * 6] * 3
    path = tmp_path / "unstable.json"
    path.write_text(json.dumps(study))
    rc, _, err = run_tool(dpc_sim, "--config", str(path), "--out", str(tmp_path / "out"))
    assert rc == 2
    with pytest.raises(dpc.ClosedLoopUnstableError) as caught:
        dpc.simulate(dpc.load_study(path))
    assert f"dpc_sim: error: {caught.value}\n" == err
    with pytest.raises(dpc.ClosedLoopUnstableError, match="^Controller: "):
        dpc.Controller(dpc.load_study(path).config())  # a study's config is checked where dpc_init checks it


def test_a_study_whose_delay_is_no_whole_number_of_samples_is_refused_at_reading():
    with pytest.raises(dpc.StudyError) as caught:
        dpc.study_from_dict({"delay_s": 0.305})
    assert str(caught.value) == ("study: delay_s: expected a whole number of samples of sample_period_s "
                                 f"({dpc.status_str(-5)})")


def test_a_study_s_config_is_what_its_float_run_uses():
    cfg = dpc.load_study(SCENARIOS / "paper.json").config()
    paper = dpc.paper_config()
    for name in ("A", "B", "K", "L", "Md", "u_min", "u_max"):
        assert np.array_equal(getattr(cfg, name), getattr(paper, name)), name
    assert (cfg.T, cfg.delay_steps, cfg.predictor_order, cfg.omega0, cfg.mode) == \
        (paper.T, paper.delay_steps, paper.predictor_order, paper.omega0, paper.mode)


def test_bad_controller_and_precision_names_are_refused():
    with pytest.raises(ValueError, match="^controller: expected proposed, dob-hold, corrected, classic or none, got 'pid'$"):
        dpc.simulate(dpc.paper_study(), controller="pid")
    with pytest.raises(ValueError, match="^precision: expected float or double, got 'half'$"):
        dpc.simulate(dpc.paper_study(), precision="half")
