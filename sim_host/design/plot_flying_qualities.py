#!/usr/bin/env python3
"""Figures of a design's flying qualities, from the data dpc_design --plots writes.

    plot_flying_qualities.py DIR MODE [TITLE]

Reads DIR/loop_response.csv, DIR/steps.csv and DIR/report.json (margins.MODE) and writes
    DIR/bode.png     each channel's loop at a time, magnitude and phase, margins marked
    DIR/nyquist.png  the three loops at a time around -1, with the unit circle
    DIR/sigma.png    singular values of S and T at the input, Ms and Mt marked
    DIR/steps.png    5 deg steps of each axis at nominal and at the required corners
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

AXES = ["roll", "pitch", "yaw"]


def read_columns(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {key: [r[key] for r in rows] for key in rows[0]} if rows else {}


def floats(values):
    return [float(v) for v in values]


def loops(columns):
    w = floats(columns["omega_rad_s"])
    return w, {a: [complex(float(re), float(im)) for re, im in zip(columns[f"l_{a}_re"], columns[f"l_{a}_im"])]
               for a in AXES}


def unwrapped_phase_deg(values):
    out, offset, previous = [], 0.0, None
    for z in values:
        p = math.degrees(math.atan2(z.imag, z.real))
        if previous is not None:
            while p + offset - previous > 180:
                offset -= 360
            while p + offset - previous < -180:
                offset += 360
        out.append(p + offset)
        previous = out[-1]
    return out


def bode(w, l, margins, title, path):
    fig, grid = plt.subplots(2, 3, figsize=(15, 7.5), sharex=True)
    for i, axis in enumerate(AXES):
        m = margins["loop_at_a_time"][axis]
        mag = [20 * math.log10(max(abs(z), 1e-300)) for z in l[axis]]
        top, bottom = grid[0][i], grid[1][i]
        top.semilogx(w, mag, lw=1)
        top.axhline(0, color="k", lw=0.6)
        for k, f in zip(m["gain_margin"], m["gain_margin_rad_s"]):
            if k is not None and f is not None and k > 0:
                top.plot([f], [-20 * math.log10(k)], "rv")
                top.annotate(f"GM x{k:.3g}", (f, -20 * math.log10(k)), textcoords="offset points", xytext=(4, -12),
                             fontsize=8, color="r")
        top.set_ylim(max(min(mag), -60), min(max(mag), 80))
        top.set_title(f"{axis} (u{i + 1}): loop at a time")
        top.set_ylabel("|l| [dB]")
        bottom.semilogx(w, unwrapped_phase_deg(l[axis]), lw=1)
        for key, label, color, height in (("phase_margin_rad_s", f"PM {m['phase_margin_deg']:.1f} deg", "g", 0.05),
                                          ("delay_margin_rad_s", f"DM {m['delay_margin_ms']:.1f} ms", "m", 0.15)):
            if m[key] is not None:
                bottom.axvline(m[key], color=color, lw=0.8, ls="--")
                bottom.annotate(label, (m[key], height), xycoords=("data", "axes fraction"), xytext=(-4, 0),
                                textcoords="offset points", fontsize=8, color=color, ha="right")
        bottom.set_ylabel("phase [deg]")
        bottom.set_xlabel("frequency [rad/s]")
        for ax in (top, bottom):
            ax.grid(True, which="both", lw=0.3)
    fig.suptitle(f"{title}: Bode plots of the loop at the plant input, one channel at a time")
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


def nyquist(w, l, margins, title, path):
    fig, ax = plt.subplots(figsize=(7.5, 7.5))
    circle = [complex(math.cos(t), math.sin(t)) for t in [2 * math.pi * k / 400 for k in range(401)]]
    ax.plot([z.real for z in circle], [z.imag for z in circle], color="0.6", lw=0.6, label="|l| = 1")
    for axis in AXES:
        z = l[axis]
        line, = ax.plot([v.real for v in z], [v.imag for v in z], lw=1, label=axis)
        ax.plot([v.real for v in z], [-v.imag for v in z], lw=0.6, ls=":", color=line.get_color())
    ax.plot([-1], [0], "r+", ms=14, mew=2)
    disk = margins["disk_margin"]
    ax.set_xlim(-3, 1.5)
    ax.set_ylim(-2.25, 2.25)
    ax.set_aspect("equal")
    ax.grid(True, lw=0.3)
    ax.set_xlabel("Re l")
    ax.set_ylabel("Im l")
    ax.legend(loc="upper right")
    ax.set_title(f"{title}\nNyquist, loop at a time (dotted: negative frequencies); "
                 f"disk margin {disk['alpha']:.3f}: gain {disk['gain'][0]:.2f}..{disk['gain'][1]:.2f}, "
                 f"+-{disk['phase_deg']:.1f} deg", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


def sigma(columns, margins, title, path):
    w = floats(columns["omega_rad_s"])
    fig, ax = plt.subplots(figsize=(9, 5))
    for name, color in (("S", "C0"), ("T", "C1")):
        for i in (1, 3):
            values = [20 * math.log10(max(v, 1e-300)) for v in floats(columns[f"sigma_{name}_{i}"])]
            ax.semilogx(w, values, color=color, lw=1 if i == 1 else 0.6, ls="-" if i == 1 else "--",
                        label=f"sigma_{'max' if i == 1 else 'min'}({name})")
    s = margins["sensitivity"]
    ax.plot([s["Ms_rad_s"]], [20 * math.log10(s["Ms"])], "C0o")
    ax.annotate(f"Ms {s['Ms']:.2f}", (s["Ms_rad_s"], 20 * math.log10(s["Ms"])), xytext=(5, 5),
                textcoords="offset points", color="C0")
    ax.plot([s["Mt_rad_s"]], [20 * math.log10(s["Mt"])], "C1o")
    ax.annotate(f"Mt {s['Mt']:.2f}", (s["Mt_rad_s"], 20 * math.log10(s["Mt"])), xytext=(5, -12),
                textcoords="offset points", color="C1")
    ax.set_ylim(-60, 30)
    ax.grid(True, which="both", lw=0.3)
    ax.set_xlabel("frequency [rad/s]")
    ax.set_ylabel("singular value [dB]")
    ax.legend(loc="lower left", fontsize=8)
    ax.set_title(f"{title}: S and T at the plant input", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


def steps(path_csv, margins, title, path):
    traces = {}
    with open(path_csv, newline="") as f:
        for r in csv.DictReader(f):
            key = (r["corner"], r["axis"])
            t = traces.setdefault(key, ([], [], r["stable"] == "1"))
            t[0].append(float(r["t_s"]))
            t[1].append(float(r[{"roll": "phi_deg", "pitch": "theta_deg", "yaw": "psi_deg"}[r["axis"]]]))
    corners = list(dict.fromkeys(c for c, _ in traces))
    fig, grid = plt.subplots(1, 3, figsize=(15, 4.8), sharey=True)
    for i, axis in enumerate(AXES):
        ax = grid[i]
        for corner in corners:
            t, y, stable = traces[(corner, axis)]
            if not stable:
                continue
            nominal = corner == "nominal"
            ax.plot(t, y, lw=1.6 if nominal else 0.8, color="k" if nominal else None, label=corner)
        ax.axhspan(5 * 0.98, 5 * 1.02, color="0.85")
        ax.axvline(1.0, color="0.5", lw=0.5)
        m = margins["corners"]["nominal"]["steps"][axis]
        rise, over, settle = m["rise_time_s"], m["overshoot_pct"], m["settling_time_s"]
        ax.set_title(f"{axis}: nominal rise {rise:.2f} s, overshoot {over:.1f} %, "
                     f"settling {'-' if settle is None else f'{settle:.2f} s'}", fontsize=9)
        ax.set_xlabel("t [s]")
        ax.set_xlim(0, 20)
        ax.set_ylim(-1, 8)
        ax.grid(True, lw=0.3)
    grid[0].set_ylabel("angle [deg]")
    unstable = [c for c in corners if not traces[(c, "roll")][2]]
    grid[2].legend(loc="lower right", fontsize=8)
    fig.suptitle(f"{title}: 5 deg steps at t = 1 s (band: 2 %)"
                 + (f"; unstable, not drawn: {', '.join(unstable)}" if unstable else ""))
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    folder, mode = sys.argv[1], sys.argv[2]
    title = f"{os.path.basename(sys.argv[3]) if len(sys.argv) > 3 else 'design'} ({mode})"
    with open(f"{folder}/report.json") as f:
        margins = json.load(f)["margins"][mode]
    columns = read_columns(f"{folder}/loop_response.csv")
    w, l = loops(columns)
    bode(w, l, margins, title, f"{folder}/bode.png")
    nyquist(w, l, margins, title, f"{folder}/nyquist.png")
    sigma(columns, margins, title, f"{folder}/sigma.png")
    steps(f"{folder}/steps.csv", margins, title, f"{folder}/steps.png")


if __name__ == "__main__":
    main()
