"""Controller.switch (dpc_switch_config): another design from the next step on, keeping the
histories; a refused switch raises its own error and leaves the controller running as it was;
a scenario's controller.schedule switches inside simulate()."""

import numpy as np
import pytest

import dpc
from conftest import SCENARIOS, f32

ZERO6 = f32(np.zeros(6))


def run(ctl, first, n):
    return [ctl.step(f32(0.05 * np.sin(0.1 * (k + np.arange(6)))), ZERO6) for k in range(first, first + n)]


def test_a_switch_keeps_the_steps_and_runs_the_new_design():
    paper = dpc.paper_config()
    heavier = dpc.paper_config()
    heavier.K = heavier.K * f32(1.2)
    heavier.filter_pole = 0.5
    ctl = dpc.Controller(paper)
    run(ctl, 0, 100)
    ctl.switch(heavier)
    assert ctl.telemetry()["steps"] == 100
    assert ctl.config.filter_pole == pytest.approx(0.5)
    after = run(ctl, 100, 5)
    twin = dpc.Controller(paper)
    run(twin, 0, 100)
    assert not np.array_equal(after[0], run(twin, 100, 1)[0])  # the new gains act at once


@pytest.mark.parametrize("status, error, field, value", [
    (-23, dpc.SwitchModeError, "mode", "corrected"),
    (-24, dpc.SwitchDelayError, "delay_steps", 20),
    (-25, dpc.SwitchSamplePeriodError, "T", np.float32(0.02)),
    (-11, dpc.ClosedLoopUnstableError, "K", np.zeros((3, 6))),
])
def test_a_refused_switch_raises_and_changes_nothing(status, error, field, value):
    ctl, twin = dpc.Controller(dpc.paper_config()), dpc.Controller(dpc.paper_config())
    run(ctl, 0, 50)
    run(twin, 0, 50)
    bad = dpc.paper_config()
    setattr(bad, field, value)
    with pytest.raises(error) as caught:
        ctl.switch(bad)
    assert caught.value.status == status
    assert str(caught.value) == f"Controller.switch: {dpc.status_str(status)}"
    assert np.array_equal(run(ctl, 50, 3), run(twin, 50, 3))


def test_a_scheduled_study_switches_inside_simulate():
    study = dpc.load_study(SCENARIOS / "design_switch.json")
    r = dpc.simulate(study)
    u = r.u
    assert u.shape[0] == study.steps and r.stopped_at == -1
    assert np.max(np.abs(np.diff(u[3990:4010], axis=0))) < 0.01  # no bump at the switch at 40 s
