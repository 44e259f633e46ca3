#!/usr/bin/env python3
"""The benchmark gate's rules on figures fabricated from the committed baseline: each case
moves one figure or target and runs bench_gate.py check as CI does (exit status and the
message naming the figure, the baseline, the new value and the percentage).

    test_bench_gate.py SOURCE_DIR
"""
import copy
import json
import os
import subprocess
import sys
import tempfile
import unittest

SOURCE_DIR = sys.argv.pop(1) if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "..")
GATE = os.path.join(SOURCE_DIR, "sim_host", "bench", "bench_gate.py")
BASELINE = os.path.join(SOURCE_DIR, "sim_host", "bench", "baseline.json")
COUNT = "m7/count/O2/mode/proposed/median"
STACK = "m7/stack/O2/dpc_step/painted"
SIZE = "m4/size/libdpc.a/O2/text"
TARGET = "max/min over a scenario <= 1.01 (every mode, M7)"


class BenchGate(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        with open(BASELINE) as f:
            cls.baseline = json.load(f)

    def run_gate(self, edit):
        """bench_gate.py check on the baseline's own figures as edited by edit(run)."""
        run = {k: copy.deepcopy(self.baseline[k]) for k in ("run", "figures", "targets")}
        edit(run)
        with tempfile.TemporaryDirectory() as work:
            path = os.path.join(work, "figures.json")
            with open(path, "w") as f:
                json.dump(run, f)
            p = subprocess.run([sys.executable, GATE, "check", BASELINE, path], capture_output=True, text=True)
        return p.returncode, p.stdout + p.stderr

    def scaled(self, name, factor):
        def edit(run):
            run["figures"][name] = round(self.baseline["figures"][name] * factor)
        return edit

    def regressed_line(self, out, name):
        lines = [l for l in out.splitlines() if l.startswith("- REGRESSED %s:" % name)]
        self.assertEqual(len(lines), 1, out)
        return lines[0]

    def test_fixture_counts_are_large_enough_to_resolve_half_a_percent(self):
        # Each case below needs its 0.5 % and 1.5 % steps to be whole, distinct instructions.
        self.assertGreaterEqual(self.baseline["figures"][COUNT], 400)
        self.assertGreaterEqual(self.baseline["figures"][SIZE], 400)

    def test_the_baseline_holds_every_mode_and_both_horizon_forms_on_both_boards(self):
        names = self.baseline["figures"]
        for board in ("m7", "m4"):
            for mode in ("proposed", "dob-hold", "corrected", "classic", "none"):
                self.assertIn("%s/count/O2/mode/%s/median" % (board, mode), names)
            for form in ("constant-time", "direct"):
                self.assertIn("%s/count/O2/scale/proposed/r2/%s/h30/max" % (board, form), names)
            for name in ("stack/O2/dpc_step/painted", "size/sizeof_dpc_t", "size/libdpc.a/O2/text"):
                self.assertIn("%s/%s" % (board, name), names)

    def test_the_baseline_passes_against_itself(self):
        rc, out = self.run_gate(lambda run: None)
        self.assertEqual(rc, 0, out)
        self.assertIn("Gate passed", out)
        self.assertNotIn("REGRESSED", out)

    def test_a_count_grown_by_1_5_percent_fails_naming_figure_baseline_new_value_and_percentage(self):
        base = self.baseline["figures"][COUNT]
        rc, out = self.run_gate(self.scaled(COUNT, 1.015))
        self.assertEqual(rc, 1, out)
        line = self.regressed_line(out, COUNT)
        new = round(base * 1.015)
        self.assertIn("baseline %d, now %d (+%.2f %%)" % (base, new, 100.0 * (new - base) / base), line)
        self.assertIn("at most 1 %", line)
        self.assertIn("Gate FAILED: 1 regression", out)

    def test_a_count_grown_by_0_5_percent_passes(self):
        rc, out = self.run_gate(self.scaled(COUNT, 1.005))
        self.assertEqual(rc, 0, out)
        self.assertNotIn("REGRESSED", out)

    def test_a_count_that_shrinks_passes_and_says_the_baseline_can_be_tightened(self):
        rc, out = self.run_gate(self.scaled(COUNT, 0.9))
        self.assertEqual(rc, 0, out)
        self.assertIn("- improved %s:" % COUNT, out)
        self.assertIn("the baseline can be tightened", out)

    def test_a_stack_grown_by_one_word_fails(self):
        base = self.baseline["figures"][STACK]

        def edit(run):
            run["figures"][STACK] = base + 4
        rc, out = self.run_gate(edit)
        self.assertEqual(rc, 1, out)
        self.assertIn("baseline %d, now %d" % (base, base + 4), self.regressed_line(out, STACK))

    def test_a_size_grown_by_1_5_percent_fails_and_by_0_5_percent_passes(self):
        rc, out = self.run_gate(self.scaled(SIZE, 1.015))
        self.assertEqual(rc, 1, out)
        self.assertIn("a size may grow by at most 1 %", self.regressed_line(out, SIZE))
        rc, out = self.run_gate(self.scaled(SIZE, 1.005))
        self.assertEqual(rc, 0, out)

    def test_a_target_met_in_the_baseline_and_now_missed_fails_naming_it(self):
        self.assertEqual(self.baseline["targets"][TARGET], "met")

        def edit(run):
            run["targets"][TARGET] = "missed"
        rc, out = self.run_gate(edit)
        self.assertEqual(rc, 1, out)
        self.assertIn("- REGRESSED target '%s': met in the baseline, now missed" % TARGET, out)

    def test_a_figure_the_run_no_longer_measures_fails(self):
        rc, out = self.run_gate(lambda run: run["figures"].pop(COUNT))
        self.assertEqual(rc, 1, out)
        self.assertIn("not measured by this run", self.regressed_line(out, COUNT))

    def test_figures_of_another_kind_of_run_are_not_compared(self):
        def edit(run):
            run["run"] = "full"
        rc, out = self.run_gate(edit)
        self.assertEqual(rc, 1, out)
        self.assertIn("the baseline holds the 'quick' run's figures, this is a 'full' run", out)


if __name__ == "__main__":
    unittest.main(verbosity=2)
