"""Long use: a million steps without memory growth; simulate releases the GIL."""

import threading

import numpy as np

import dpc
from conftest import SCENARIOS, call_while_ticking, f32

PAGE = 4096
RSS_BOUND_BYTES = 256 * 1024  # far below a leak of even 1 byte a step (1 MB over the loop)


def rss_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * PAGE


def test_a_million_steps_do_not_grow_the_process():
    ctl = dpc.Controller(dpc.paper_config())
    x = x_ref = f32(np.zeros(6))  # hover at trim: an open loop stays finite for ever
    for _ in range(10_000):  # allocator pools and caches warm
        ctl.step(x, x_ref)
        ctl.telemetry()
    before = rss_bytes()
    for _ in range(1_000_000):
        ctl.step(x, x_ref)
    after = rss_bytes()
    assert ctl.telemetry()["steps"] == 1_010_000
    assert after - before <= RSS_BOUND_BYTES, (before, after)


def test_simulate_releases_the_gil():
    study = dpc.study_from_dict({"steps": 500_000})  # the paper study over 5000 s: about 0.2 s
    result, gap, seconds = call_while_ticking(lambda: dpc.simulate(study, controller="proposed"))
    assert gap < seconds / 2, (gap, seconds)
    assert np.array_equal(result.x, dpc.simulate(study).x)


def test_the_gil_test_tells_a_call_that_holds_it():
    ctl, zero = dpc.Controller(dpc.paper_config()), f32(np.zeros(6))
    _, gap, seconds = call_while_ticking(lambda: ctl._native_steps(zero, zero, 1_000_000))  # holds the GIL
    assert gap > seconds / 2, (gap, seconds)


def test_threads_simulate_at_once_and_agree():
    study = dpc.paper_study()
    modes = ["proposed", "dob-hold", "corrected", "classic"]
    results = {}
    threads = [threading.Thread(target=lambda m=m: results.__setitem__(m, dpc.simulate(study, controller=m)))
               for m in modes]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for m in modes:
        assert np.array_equal(results[m].u, dpc.simulate(study, controller=m).u), m
