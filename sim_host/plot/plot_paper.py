#!/usr/bin/env python3
"""Figures of the paper's Sec. IV study, in the spirit of its Figs. 1-4, from the files
`dpc_sim --compare --out DIR` wrote. Angles in degrees; everything else SI.

    plot_paper.py DIR      writes DIR/fig1_tracking.png ... DIR/fig4_control.png
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# Each mode's line; the modes themselves are those the comparison ran (controllers()).
STYLE = {
    "proposed": dict(color="tab:red", lw=1.4, zorder=5),
    "dob-hold": dict(color="tab:green", lw=1.0),
    "corrected": dict(color="tab:blue", lw=1.0),
    "classic": dict(color="tab:orange", lw=1.0),
    "none": dict(color="tab:gray", lw=0.8, ls=":"),
}
DEG = 180.0 / math.pi
AXES = ["phi", "theta", "psi"]
AXIS_LABEL = {"phi": r"$\phi$ [deg]", "theta": r"$\theta$ [deg]", "psi": r"$\psi$ [deg]"}


def read_columns(path):
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        cols = {name: [] for name in header}
        for row in reader:
            for name, value in zip(header, row):
                cols[name].append(float(value))
    return cols


def controllers(directory):
    """The controllers dpc_sim --compare ran, in its order: comparison.csv's rows."""
    with open(os.path.join(directory, "comparison.csv"), newline="") as f:
        return [row["controller"] for row in csv.DictReader(f)]


def load(directory, controller):
    base = os.path.join(directory, controller)
    with open(os.path.join(base, "summary.json")) as f:
        summary = json.load(f)
    return summary, read_columns(os.path.join(base, "trajectory.csv")), read_columns(os.path.join(base, "prediction.csv"))


def finite_limits(series_list, margin=0.15):
    values = [v for s in series_list for v in s if math.isfinite(v)]
    lo, hi = min(values), max(values)
    pad = margin * (hi - lo if hi > lo else 1.0)
    return lo - pad, hi + pad


def fig_tracking(runs, out):
    """Fig. 1: every controller's attitude against the reference."""
    fig, axes = plt.subplots(3, 1, figsize=(10, 8), sharex=True)
    for ax, name in zip(axes, AXES):
        ref = [v * DEG for v in runs["proposed"][1][name + "_d"]]
        t = runs["proposed"][1]["t"]
        converging = [ref]
        diverging = []
        for c in runs:
            summary, traj, _ = runs[c]
            y = [v * DEG for v in traj[name]]
            if summary["diverged"]:
                diverging.append((c, traj["t"], y))
            else:
                ax.plot(traj["t"], y, label=c, **STYLE[c])
                converging.append(y)
        ax.plot(t, ref, "k--", lw=1.0, label="reference $x_d$")
        lo, hi = finite_limits(converging)
        ax.set_ylim(lo, hi)
        for c, tc, y in diverging:  # drawn until it first leaves the plotted range
            end = next((i for i, v in enumerate(y) if not lo <= v <= hi), len(y))
            ax.plot(tc[:end], y[:end], label=c + " (diverges)", **STYLE[c])
            if end < len(y):
                ax.plot([tc[end - 1]], [y[end - 1]], "x", color=STYLE[c]["color"], ms=8)
        ax.set_ylabel(AXIS_LABEL[name])
        ax.grid(alpha=0.3)
    axes[0].legend(loc="upper right", fontsize=8, ncol=3)
    axes[-1].set_xlabel("t [s]")
    summary = runs["proposed"][0]
    delay = summary["delay_steps"] * summary["sample_period_s"]
    fig.suptitle("Tracking with a %.3g s input delay and disturbance: all controllers" % delay)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig1_tracking.png"), dpi=120)
    plt.close(fig)


def fig_proposed_state(runs, out):
    """Fig. 2: the proposed controller's state x(k), its chi(k) (a prediction of x(k+h),
    drawn at t + h_c) and the reference."""
    summary, traj, pred = runs["proposed"]
    lead = summary["delay_steps"] * summary["sample_period_s"]
    fig, axes = plt.subplots(3, 1, figsize=(10, 8), sharex=True)
    for i, (ax, name) in enumerate(zip(axes, AXES)):
        ax.plot(traj["t"], [v * DEG for v in traj[name + "_d"]], "k--", lw=1.0, label="reference $x_d(k)$")
        ax.plot(traj["t"], [v * DEG for v in traj[name]], color="tab:red", lw=1.3, label="state $x(k)$")
        ax.plot([t + lead for t in pred["t"]], [v * DEG for v in pred["chi%d" % (i + 1)]], color="tab:purple",
                lw=0.9, alpha=0.8, label=r"$\chi(k)$ at $t + h_c$")
        ax.set_ylabel(AXIS_LABEL[name])
        ax.grid(alpha=0.3)
    axes[0].legend(loc="upper right", fontsize=8)
    axes[-1].set_xlabel("t [s]")
    fig.suptitle("Proposed controller: state, predicted state and reference")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig2_proposed_state.png"), dpi=120)
    plt.close(fig)


def fig_disturbance(runs, out):
    """Fig. 3: d(k), its estimate dhat(k) and its prediction Dhat(k) = dhat(k+h|k), the
    latter drawn at t + h_c so that it lies on d where the prediction is right."""
    summary, traj, _ = runs["proposed"]
    lead = summary["delay_steps"] * summary["sample_period_s"]
    fig, axes = plt.subplots(3, 1, figsize=(10, 8), sharex=True)
    for i, ax in enumerate(axes):
        n = str(i + 1)
        ax.plot(traj["t"], traj["d" + n], "k-", lw=1.4, label="disturbance $d(k)$")
        ax.plot(traj["t"], traj["dhat" + n], color="tab:blue", lw=1.0, label=r"estimate $\hat d(k)$")
        ax.plot([t + lead for t in traj["t"]], traj["dpred" + n], color="tab:red", lw=1.0, ls="--",
                label=r"prediction $\hat d(k+h|k)$ at $t + h_c$")
        ax.set_ylabel("$d_%s$ [input units]" % n)
        ax.set_ylim(*finite_limits([traj["d" + n], traj["dhat" + n]], margin=0.4))
        ax.grid(alpha=0.3)
    axes[0].legend(loc="upper right", fontsize=8)
    axes[-1].set_xlabel("t [s]")
    fig.suptitle("Proposed controller: disturbance observer and predictor")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig3_disturbance.png"), dpi=120)
    plt.close(fig)


def fig_control(runs, out):
    """Fig. 4: the proposed controller's commands."""
    _, traj, _ = runs["proposed"]
    fig, axes = plt.subplots(3, 1, figsize=(10, 8), sharex=True)
    series = [("u1", DEG, "$u_1$ lateral cyclic [deg]"), ("u2", DEG, "$u_2$ longitudinal cyclic [deg]"),
              ("u3", 1.0, "$u_3$ tail thrust [N]")]
    for ax, (name, scale, label) in zip(axes, series):
        ax.plot(traj["t"], [v * scale for v in traj[name]], color="tab:red", lw=1.0)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("t [s]")
    fig.suptitle("Proposed controller: control input (trim included)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig4_control.png"), dpi=120)
    plt.close(fig)


def main(argv):
    if len(argv) != 2:
        sys.stderr.write("usage: plot_paper.py DIR\n")
        return 2
    directory = argv[1]
    runs = {c: load(directory, c) for c in controllers(directory)}
    for fig in (fig_tracking, fig_proposed_state, fig_disturbance, fig_control):
        fig(runs, directory)
    print("wrote %s/fig1_tracking.png .. fig4_control.png" % directory)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
