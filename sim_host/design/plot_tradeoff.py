#!/usr/bin/python3
"""Trade-off of the robust design search: delay margin against tracking, one dot per design
the search visited (CSV of dpc_design_bench robust / visited_csv), with the paper design
and the chosen one marked.

    plot_tradeoff.py VISITED.csv OUT.png [--paper MARGIN SCORE] [--best MARGIN SCORE]

The delay margin is the largest d on the search's check grid with every true delay in
h - d .. h + d stable (the grid's resolution, 0.5 sample by default; designs whose margin
the search did not establish are left out); the score is the worst
axis of the last-60 % RMS tracking error relative to the paper design (1 = as good).
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    rows = list(csv.DictReader(open(argv[1])))
    marks = {}
    for flag in ("--paper", "--best"):
        if flag in argv:
            i = argv.index(flag)
            marks[flag[2:]] = (float(argv[i + 1]), float(argv[i + 2]))
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for feasible, colour, label in ((False, "0.7", "visited"), (True, "tab:green", "meets every target")):
        pts = [(float(r["delay_margin_samples"]), float(r["score"])) for r in rows
               if (r["meets_margins"] == "1" and r["beats_comparison"] == "1") == feasible
               and r["score"] not in ("inf", "nan") and r["delay_margin_samples"] != "nan"]
        if pts:
            ax.scatter([p[0] for p in pts], [p[1] for p in pts], s=10, c=colour, label=label)
    if "paper" in marks:
        ax.scatter(*marks["paper"], marker="*", s=160, c="tab:red", label="paper design (Table II)")
    if "best" in marks:
        ax.scatter(*marks["best"], marker="D", s=70, c="tab:blue", label="robust design")
    ax.set_yscale("log")
    ax.set_xlabel("delay margin [samples]: stable for h - d .. h + d")
    ax.set_ylabel("worst-axis tracking RMS / paper design's")
    ax.axhline(2, ls=":", c="k", lw=0.8)
    ax.grid(True, which="both", lw=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(argv[2], dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
