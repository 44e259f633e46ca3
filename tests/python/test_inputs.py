"""Arguments: shapes, dtypes, contiguity and float32 exactness are checked, naming the argument;
nothing is rounded silently."""

import numpy as np
import pytest

import dpc
from conftest import f32

ZERO6 = f32(np.zeros(6))


@pytest.fixture
def ctl():
    return dpc.Controller(dpc.paper_config())


@pytest.mark.parametrize("args, message", [
    ((np.zeros(5, np.float32), ZERO6), "x: expected shape (6,), got (5,)"),
    ((np.zeros((6, 1), np.float32), ZERO6), "x: expected shape (6,), got (6, 1)"),
    ((ZERO6, np.zeros((2, 3), np.float32)), "x_ref: expected shape (6,), got (2, 3)"),
    ((ZERO6, ZERO6, np.zeros(6, np.float32)), "u_ff: expected shape (3,), got (6,)"),
    ((np.zeros(12, np.float32)[::2], ZERO6),
     "x: expected a C-contiguous array of shape (6,); pass numpy.ascontiguousarray(x)"),
    ((np.full(6, 0.1), ZERO6), "x: element 0 = 0.1 is not exactly a float32; round it on purpose with numpy.float32()"),
    ((ZERO6, [0, 0, 0, 0, 0, 1e39]),
     "x_ref: element 5 = 1e+39 is not exactly a float32; round it on purpose with numpy.float32()"),
    ((ZERO6, ZERO6, np.array([0, 0, 2**24 + 1])),
     "u_ff: element 2 = 16777217 is not exactly a float32; round it on purpose with numpy.float32()"),
])
def test_a_bad_array_raises_value_error_naming_it(ctl, args, message):
    with pytest.raises(ValueError) as caught:
        ctl.step(*args)
    assert str(caught.value) == message
    assert ctl.telemetry()["steps"] == 0


@pytest.mark.parametrize("value, message", [
    (np.zeros(6, bool), "x: expected real numbers (float32, or values exactly float32), got dtype bool"),
    (np.zeros(6, complex), "x: expected real numbers (float32, or values exactly float32), got dtype complex128"),
    (["a"] * 6, "x: expected real numbers (float32, or values exactly float32), got dtype <U1"),
    (None, "x: expected real numbers (float32, or values exactly float32), got dtype object"),
])
def test_a_bad_dtype_raises_type_error_naming_it(ctl, value, message):
    with pytest.raises(TypeError) as caught:
        ctl.step(value, ZERO6)
    assert str(caught.value) == message


def test_exact_values_of_any_real_dtype_give_the_float32_result():
    x32 = f32([0.5, -0.25, 1.0, 0.125, 0.0, -2.0])
    ref = dpc.Controller(dpc.paper_config()).step(x32, ZERO6)
    for x in (x32.astype(np.float64), list(x32.astype(np.float64)), x32.astype(np.float16)):
        assert np.array_equal(dpc.Controller(dpc.paper_config()).step(x, ZERO6), ref)
    ints = dpc.Controller(dpc.paper_config()).step(np.array([1, 0, 0, 0, 0, -1]), [0] * 6)
    assert np.array_equal(ints, dpc.Controller(dpc.paper_config()).step(f32([1, 0, 0, 0, 0, -1]), ZERO6))
    assert ref.dtype == np.float32 and ref.shape == (3,)


def test_config_fields_have_the_c_shapes_and_are_views():
    cfg = dpc.paper_config()
    shapes = {"A": (6, 6), "B": (6, 3), "K": (3, 6), "L": (3, 6), "Md": (3,), "u_min": (3,), "u_max": (3,)}
    for name, shape in shapes.items():
        a = getattr(cfg, name)
        assert (a.shape, a.dtype, a.flags.c_contiguous) == (shape, np.float32, True), name
    assert cfg.K[2, 5] == f32(1.0) and cfg.L[2, 5] == f32(10.0)  # row-major: K(2, 5), the paper's yaw rate gain
    cfg.K[0, 0] = 0.25
    assert cfg.K[0, 0] == 0.25
    copy = cfg.copy()
    copy.K[0, 0] = 0.5
    assert cfg.K[0, 0] == 0.25
    cfg.A = np.eye(6)
    assert np.array_equal(cfg.A, np.eye(6, dtype=np.float32))
    assert (cfg.T, cfg.delay_steps, cfg.predictor_order, cfg.max_dropouts, cfg.mode) == (f32(0.01), 30, 2, 50, "proposed")
    assert (cfg.omega0, cfg.filter_pole) == (f32(0.35), 0.0)


@pytest.mark.parametrize("field, value, error, message", [
    ("A", np.zeros((6, 3)), ValueError, "Config.A: expected shape (6, 6), got (6, 3)"),
    ("Md", [0.1, 0, 0], ValueError,
     "Config.Md: element 0 = 0.1 is not exactly a float32; round it on purpose with numpy.float32()"),
    ("T", 0.01, ValueError,
     "Config.T: element 0 = 0.01 is not exactly a float32; round it on purpose with numpy.float32()"),
    ("T", True, TypeError, "Config.T: expected a number, got a bool"),
    ("delay_steps", 65536, ValueError, "Config.delay_steps: expected 0 <= Config.delay_steps <= 65535, got 65536"),
    ("predictor_order", -1, ValueError, "Config.predictor_order: expected 0 <= Config.predictor_order <= 255, got -1"),
    ("max_dropouts", 2.0, TypeError, "Config.max_dropouts: expected an int, got float"),
    ("mode", "pid", ValueError, "Config.mode: expected proposed, dob-hold, corrected, classic or none, got 'pid'"),
])
def test_a_bad_config_field_is_refused_and_left_unchanged(field, value, error, message):
    cfg = dpc.paper_config()
    before = np.copy(getattr(cfg, field))
    with pytest.raises(error) as caught:
        setattr(cfg, field, value)
    assert str(caught.value) == message
    assert np.array_equal(getattr(cfg, field), before)


def test_rounding_on_purpose_is_accepted():
    cfg = dpc.paper_config()
    cfg.T = np.float32(0.01)
    cfg.delay_steps = np.uint16(30)
    assert (cfg.T, cfg.delay_steps) == (f32(0.01), 30)
