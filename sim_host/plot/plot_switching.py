#!/usr/bin/env python3
"""The figure of docs/switching.md: a scenario with a design schedule (dpc_sim --config
sim_host/scenarios/design_switch.json) against the same scenario without it, the roll and
pitch tracking errors over the whole run and the commands around each switch. Angles in
degrees, commands in their input units.

    plot_switching.py SWITCHED_DIR UNSWITCHED_DIR OUT.png

Each DIR is what `dpc_sim --out DIR` wrote (trajectory.csv, study.json).
"""
import csv
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

DEG = 180.0 / math.pi


def columns(directory):
    with open(f"{directory}/trajectory.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    return {key: [float(r[key]) for r in rows] for key in rows[0]}


def switch_times(directory):
    with open(f"{directory}/study.json") as f:
        study = json.load(f)
    return [entry["time_s"] for entry in study["controller"].get("schedule", [])]


def main(switched_dir, unswitched_dir, out_png):
    sw, base = columns(switched_dir), columns(unswitched_dir)
    times = switch_times(switched_dir)
    fig = plt.figure(figsize=(10, 7.5))
    grid = fig.add_gridspec(3, len(times), height_ratios=[1, 1, 1.1])
    for row, (angle, label) in enumerate((("phi", r"$\phi - \phi_d$ [deg]"), ("theta", r"$\theta - \theta_d$ [deg]"))):
        ax = fig.add_subplot(grid[row, :])
        for data, name, style in ((base, "paper design throughout", dict(color="tab:gray", lw=0.9)),
                                  (sw, "scheduled: paper, robust from 40 s, paper from 70 s",
                                   dict(color="tab:red", lw=1.1))):
            ax.plot(data["t"], [(a - d) * DEG for a, d in zip(data[angle], data[angle + "_d"])], label=name, **style)
        for t in times:
            ax.axvline(t, color="k", lw=0.6, ls="--")
        ax.set_ylabel(label)
        ax.grid(True, lw=0.3)
        if row == 0:
            ax.legend(loc="upper left", fontsize=8)
    ax.set_xlabel("t [s]")
    for col, t in enumerate(times):
        ax = fig.add_subplot(grid[2, col])
        window = [i for i, s in enumerate(sw["t"]) if t - 1.0 <= s <= t + 1.0]
        for key, color in (("u1", "tab:blue"), ("u2", "tab:orange")):
            ax.plot([sw["t"][i] for i in window], [sw[key][i] for i in window], color=color, lw=1.1,
                    label=f"{key} (scheduled)")
            ax.plot([base["t"][i] for i in window], [base[key][i] for i in window], color=color, lw=0.8, ls=":",
                    label=f"{key} (paper throughout)")
        ax.axvline(t, color="k", lw=0.6, ls="--")
        ax.set_title(f"commands around the switch at {t:g} s", fontsize=9)
        ax.set_xlabel("t [s]")
        ax.set_ylabel("cyclic [rad]")
        ax.grid(True, lw=0.3)
        if col == 0:
            ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    fig.savefig(out_png, dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(*sys.argv[1:])
