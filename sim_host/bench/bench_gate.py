#!/usr/bin/env python3
"""The benchmark gate: a run's exact figures against the committed baseline
(sim_host/bench/baseline.json). CI fails when a figure grows beyond its rule, when a
baseline figure is no longer measured, or when a target met in the baseline is missed.

    bench_gate.py check BASELINE FIGURES   exit 1 on a regression, 0 otherwise
    bench_gate.py write BASELINE FIGURES   show what changes, then make FIGURES the baseline

FIGURES is the figures.json that bench_report.py writes: {"run", "figures", "targets"}.
A figure's name is "<board>/<kind>/...", and its kind picks the rule of RULES. Only exact
figures belong here (QEMU -icount instruction counts, sizes, stack), never host times.
"""
import json
import math
import re
import sys

# Allowed growth over the baseline in percent, per kind of figure. Instruction counts and
# sizes may move a little with an honest change elsewhere; a step's stack may not grow.
RULES = {"count": 1.0, "size": 1.0, "stack": 0.0}
RULE_TEXT = {"count": "an instruction count may grow by at most 1 %",
             "size": "a size may grow by at most 1 %",
             "stack": "a stack may not grow at all"}
UPDATE_COMMAND = "sim_host/bench/run_bench.sh --quick --write-baseline"
UPDATE_TEXT = ("To change the baseline on purpose: %s, then commit sim_host/bench/baseline.json on its own,"
               " with a message that says why the figures moved." % UPDATE_COMMAND)


def kind_of(name):
    kind = name.split("/")[1] if name.count("/") >= 1 else ""
    if kind not in RULES:
        raise ValueError("figure '%s': its kind '%s' is none of %s" % (name, kind, ", ".join(sorted(RULES))))
    return kind


def percent(base, new):
    if base == 0:
        return 0.0 if new == 0 else math.copysign(math.inf, new)
    return 100.0 * (new - base) / base


def compare(baseline, run):
    """(failures, improvements, notes): lists of one-line messages."""
    failures, improvements, notes = [], [], []
    if baseline.get("run") != run.get("run"):
        failures.append("run kind: the baseline holds the '%s' run's figures, this is a '%s' run" % (
            baseline.get("run"), run.get("run")))
        return failures, improvements, notes
    figures = run["figures"]
    for name, base in baseline["figures"].items():
        kind = kind_of(name)
        if name not in figures:
            failures.append("%s: baseline %d, not measured by this run (a lost figure)" % (name, base))
            continue
        new = figures[name]
        change = percent(base, new)
        text = "%s: baseline %d, now %d (%+.2f %%)" % (name, base, new, change)
        if change > RULES[kind]:
            failures.append("%s; %s" % (text, RULE_TEXT[kind]))
        elif new < base:
            improvements.append("%s: the baseline can be tightened" % text)
    for name in sorted(set(figures) - set(baseline["figures"])):
        kind_of(name)
        notes.append("%s: %d, new, not in the baseline" % (name, figures[name]))
    targets = run["targets"]
    for name, was in baseline["targets"].items():
        now = targets.get(name)
        if now is None:
            failures.append("target '%s': %s in the baseline, not evaluated by this run (a lost target)" % (name, was))
        elif was == "met" and now != "met":
            failures.append("target '%s': met in the baseline, now %s" % (name, now))
        elif was != "met" and now == "met":
            improvements.append("target '%s': %s in the baseline, now met: the baseline can be tightened" % (name, was))
    for name in sorted(set(targets) - set(baseline["targets"])):
        notes.append("target '%s': %s, new, not in the baseline" % (name, targets[name]))
    return failures, improvements, notes


def change_lines(failures, improvements, notes):
    return (["- REGRESSED %s" % m for m in failures] + ["- improved %s" % m for m in improvements] +
            ["- %s" % m for m in notes])


def report_lines(baseline_path, baseline, run):
    """The gate's verdict as text lines, and whether it passed."""
    failures, improvements, notes = compare(baseline, run)
    lines = ["Baseline: %s. Rules: %s; a target met in the baseline must stay met; every baseline"
             " figure and target must still be measured." % (baseline_path, "; ".join(RULE_TEXT[k] for k in RULES)), ""]
    changes = change_lines(failures, improvements, notes)
    lines += changes + ([""] if changes else [])
    checked = "%d figures and %d targets" % (len(baseline["figures"]), len(baseline["targets"]))
    if failures:
        lines += ["Gate FAILED: %d regression(s) over %s." % (len(failures), checked)]
    else:
        lines += ["Gate passed: %s within their rules%s." % (
            checked, "; %d improved, the baseline can be tightened" % len(improvements) if improvements else "")]
    lines.append(UPDATE_TEXT)
    return lines, not failures


def about():
    """The baseline file's header: what it is, how it is written, how it may change."""
    return [
        "The exact benchmark figures CI holds the code to: the bench stage of tests/run-all.sh"
        " (sim_host/bench/run_bench.sh --quick) fails when a figure regresses against this file.",
        "Written by: %s (QEMU -icount instruction counts on Cortex-M7 mps2-an500 and Cortex-M4"
        " mps2-an386, painted and static stack, sizes; no host times)." % UPDATE_COMMAND,
        "Rules (sim_host/bench/bench_gate.py): %s; a target met here must stay met; a figure or"
        " target listed here that a run no longer measures fails." % "; ".join(RULE_TEXT[k] for k in RULES),
        "Updating: never by hand, and only as a deliberate commit of this file on its own whose"
        " message says why the figures moved (a faster step: tighten; an accepted cost: say what it buys).",
    ]


def natural(name):
    """Sort key that puts h2 before h10."""
    return [int(p) if p.isdigit() else p for p in re.split(r"(\d+)", name)]


def dumps_baseline(run):
    """The baseline as JSON, one figure per line so that a change reads as a one-line diff."""
    def block(d):
        return "{\n" + ",\n".join("    %s: %s" % (json.dumps(k), json.dumps(d[k])) for k in sorted(d, key=natural)) + "\n  }"
    return ("{\n  \"about\": [\n%s\n  ],\n  \"run\": %s,\n  \"figures\": %s,\n  \"targets\": %s\n}\n" % (
        ",\n".join("    " + json.dumps(a) for a in about()), json.dumps(run["run"]),
        block(run["figures"]), block(run["targets"])))


def load(path):
    with open(path) as f:
        return json.load(f)


def main(argv):
    if len(argv) != 4 or argv[1] not in ("check", "write"):
        sys.stderr.write(__doc__)
        return 2
    command, baseline_path, figures_path = argv[1:]
    run = load(figures_path)
    if command == "write":
        try:
            changes = change_lines(*compare(load(baseline_path), run))
            print("\n".join(["Changes against the old baseline:"] + (changes or ["- none"])))
        except FileNotFoundError:
            print("No baseline yet at %s." % baseline_path)
        with open(baseline_path, "w") as f:
            f.write(dumps_baseline(run))
        print("Wrote %s (%d figures, %d targets). Commit it on its own with a message that says why." % (
            baseline_path, len(run["figures"]), len(run["targets"])))
        return 0
    lines, passed = report_lines(baseline_path, load(baseline_path), run)
    print("\n".join(lines))
    return 0 if passed else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
