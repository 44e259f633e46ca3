#!/usr/bin/env python3
"""The Pareto front of the robust design: best tracking against the required input gain.

    pareto_front.py BUILD_DIR OUT_DIR [--quick] [--rungs 1.3,1.5,...] [--jobs N]

For each upper input-gain requirement g (the rungs, default 1.3 1.5 1.7 1.9 2.0 2.2 2.5),
writes OUT_DIR/g<g>/design.json (sim_host/design/designs/paper.json with
design.required_margins: delay h-2 .. h+2 fractional included, mass 8 .. 15 kg, input gain
0.5 .. g, slowest spectral radius 0.998 at every check point) and runs

    dpc_design OUT_DIR/g<g>/design.json --robust --visited visited.csv --study study.json

then draws OUT_DIR/front.png (the best worst-axis tracking of the paper scenario relative to
the paper design, against g) and writes OUT_DIR/front.csv. A rung without a feasible design
is drawn as such. --quick runs a small search (for CI: the pipeline, not the front).
Progress (rung, elapsed) goes to stderr.
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
PAPER = os.path.join(HERE, "designs", "paper.json")
DAMPING = 0.998


def design_file(g, quick):
    with open(PAPER) as f:
        d = json.load(f)
    d["description"] = f"Pareto front rung: input gain 0.5 .. {g}, damping {DAMPING} at every check point."
    d["design"]["required_margins"] = {
        "delay_samples": [-2, 2], "plant_mass_kg": [8, 15], "input_gain": [0.5, g],
        "slowest_spectral_radius": DAMPING}
    d["design"]["search"] = ({"latin_hypercube_samples": 12, "compass_max_evaluations": 20, "seed": 1} if quick else
                             {"latin_hypercube_samples": 300, "compass_max_evaluations": 600, "seed": 1})
    return d


def best_feasible(visited_csv):
    with open(visited_csv, newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["meets_margins"] == "1" and r["beats_comparison"] == "1"]
    return min(rows, key=lambda r: float(r["score"])) if rows else None


def run_rung(exe, out, g, quick):
    folder = os.path.join(out, f"g{g:g}")
    os.makedirs(folder, exist_ok=True)
    path = os.path.join(folder, "design.json")
    with open(path, "w") as f:
        json.dump(design_file(g, quick), f, indent=1)
    with open(os.path.join(folder, "dpc_design.txt"), "w") as log:
        rc = subprocess.run([exe, path, "--robust", "--visited", os.path.join(folder, "visited.csv"), "--study",
                             os.path.join(folder, "study.json")], stdout=log, stderr=subprocess.DEVNULL).returncode
    if rc not in (0, 6):  # 6: no design met the requirement, which the front shows
        sys.exit(f"pareto_front: dpc_design exited {rc} on {path} (see {folder}/dpc_design.txt)")
    return best_feasible(os.path.join(folder, "visited.csv"))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("build")
    parser.add_argument("out")
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--rungs", default="1.3,1.5,1.7,1.9,2.0,2.2,2.5")
    args = parser.parse_args()
    exe = os.path.join(args.build, "sim_host", "design", "dpc_design")
    rungs = [float(g) for g in args.rungs.split(",")]
    os.makedirs(args.out, exist_ok=True)
    start = time.time()
    results = []
    for i, g in enumerate(rungs):
        best = run_rung(exe, args.out, g, args.quick)
        results.append((g, best))
        print(f"pareto front: rung {i + 1}/{len(rungs)} (input gain up to {g:g}): "
              + (f"best {float(best['score']):.3f}x the paper design" if best else "no feasible design")
              + f", {time.time() - start:.0f} s", file=sys.stderr)
    with open(os.path.join(args.out, "front.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["input_gain_hi", "feasible", "score", "rms_phi_deg", "rms_theta_deg", "rms_psi_deg",
                    "ff_rms_phi_deg", "ff_rms_theta_deg", "ff_rms_psi_deg"])
        for g, b in results:
            w.writerow([g, int(b is not None)] + ([b["score"], b["rms_phi_deg"], b["rms_theta_deg"], b["rms_psi_deg"],
                                                    b["ff_rms_phi_deg"], b["ff_rms_theta_deg"], b["ff_rms_psi_deg"]]
                                                   if b else [""] * 7))
    draw(results, os.path.join(args.out, "front.png"), args.quick)


def draw(results, path, quick):
    fig, ax = plt.subplots(figsize=(8, 5))
    found = [(g, float(b["score"])) for g, b in results if b]
    missing = [g for g, b in results if not b]
    if found:
        ax.plot([g for g, _ in found], [s for _, s in found], "o-", label="best design found")
        for g, s in found:
            ax.annotate(f"{s:.2f}x", (g, s), textcoords="offset points", xytext=(0, 7), ha="center", fontsize=8)
    for g in missing:
        ax.axvline(g, color="r", ls=":", lw=1)
        ax.annotate("none found", (g, 0.98), xycoords=("data", "axes fraction"), rotation=90, va="top", ha="right",
                    color="r", fontsize=8)
    ax.axhline(1, color="0.5", lw=0.8)
    ax.axhline(1.5, color="g", lw=0.8, ls="--", label="target: 1.5x")
    ax.axvline(1.148, color="k", lw=0.8, ls="--", label="paper design's own edge (1.148)")
    ax.set_xlabel("required upper input gain factor (lower 0.5; delay h-2..h+2, 8..15 kg, rho <= 0.998)")
    ax.set_ylabel("worst axis RMS / paper design's")
    ax.set_title("Robust designs: tracking against the required gain margin" + (" (quick search)" if quick else ""))
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
