#!/usr/bin/env python3
"""The Pareto front of the robust design: best tracking against the required input gain.

    pareto_front.py BUILD_DIR OUT_DIR [--quick] [--rungs 2.5,2.2,...] [--series plain,ff_not_worse,...]

For each upper input-gain requirement g (the rungs, default 2.5 2.2 2.0 1.9 1.7 1.5 1.3),
writes OUT_DIR/<series>/g<g>/design.json (sim_host/design/designs/paper.json with
design.required_margins: delay h-2 .. h+2 fractional included, mass 8 .. 15 kg, input gain
0.5 .. g, slowest spectral radius 0.998 at every check point) and runs

    dpc_design OUT_DIR/<series>/g<g>/design.json --robust --visited visited.csv --study study.json

for the series `plain` (the requirements above) and `ff_not_worse` (also: with feedforward
no axis tracks worse than without); `--series` may add `no_cancellation` (also: on every
axis the error is at least each of its parts from the reference and from the disturbance). The last two rule
out designs whose reference and disturbance errors cancel in the paper scenario, where the
pitch reference and the disturbance share one frequency. A rung whose design file is
unchanged and whose visited.csv exists is read back instead of searched again. The rungs run from the strictest down, each seeded with
the best designs of the stricter ones (feasible for it too), so that a front cannot rise as
the requirement loosens. Then draws OUT_DIR/front.png (the best worst-axis tracking of the
paper scenario relative to the paper design, against g) and writes OUT_DIR/front.csv and
OUT_DIR/front.md (the same as a table). A rung
without a feasible design is drawn as such. --quick runs a small search (the pipeline, not
the front). The shipped recommended design is drawn too, from dpc_design's report of it.
Progress (series, rung, elapsed) goes to stderr.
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


SERIES = {"plain": {}, "ff_not_worse": {"feedforward_not_worse": True},
          "no_cancellation": {"feedforward_not_worse": True, "no_cancellation": True}}
LABELS = {"plain": "paper scenario, no feedforward", "ff_not_worse": "and feedforward not worse",
          "no_cancellation": "and no cancellation of reference and disturbance errors"}
AXES = ["roll", "pitch", "yaw"]


def design_file(g, extra, seeds, quick):
    with open(PAPER) as f:
        d = json.load(f)
    d["description"] = f"Pareto front rung: input gain 0.5 .. {g}, damping {DAMPING} at every check point."
    d["design"]["required_margins"] = {
        "delay_samples": [-2, 2], "plant_mass_kg": [8, 15], "input_gain": [0.5, g],
        "slowest_spectral_radius": DAMPING, **extra}
    d["design"]["search"] = ({"latin_hypercube_samples": 12, "compass_max_evaluations": 20, "seed": 1} if quick else
                             {"latin_hypercube_samples": 300, "compass_max_evaluations": 600, "seed": 1})
    d["design"]["search"]["seeds"] = seeds
    return d


def best_feasible(visited_csv):
    with open(visited_csv, newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["meets_margins"] == "1" and r["beats_comparison"] == "1"]
    return min(rows, key=lambda r: float(r["score"])) if rows else None


def choice_of(row):
    """A visited design's choice, as the design file's search.seeds take it."""
    return {"angle_gain_scale": [float(row[f"angle_gain_{a}"]) for a in AXES],
            "rate_gain_scale": [float(row[f"rate_gain_{a}"]) for a in AXES],
            "observer_eigenvalues": [float(row[f"mu_{a}"]) for a in AXES],
            "omega0_rad_s": float(row["omega0_rad_s"]), "predictor_order": int(row["order"]),
            "filter_pole": float(row["filter_pole"])}


def run_rung(exe, out, g, extra, seeds, quick):
    folder = os.path.join(out, f"g{g:g}")
    os.makedirs(folder, exist_ok=True)
    path = os.path.join(folder, "design.json")
    text = json.dumps(design_file(g, extra, seeds, quick), indent=1)
    visited = os.path.join(folder, "visited.csv")
    if os.path.exists(visited) and os.path.exists(path) and open(path).read() == text:
        return best_feasible(visited)  # this very search ran before: its designs are on disk
    with open(path, "w") as f:
        f.write(text)
    with open(os.path.join(folder, "dpc_design.txt"), "w") as log:
        rc = subprocess.run([exe, path, "--robust", "--visited", os.path.join(folder, "visited.csv"), "--study",
                             os.path.join(folder, "study.json")], stdout=log, stderr=subprocess.DEVNULL).returncode
    if rc not in (0, 6):  # 6: no design met the requirement, which the front shows
        sys.exit(f"pareto_front: dpc_design exited {rc} on {path} (see {folder}/dpc_design.txt)")
    return best_feasible(os.path.join(folder, "visited.csv"))


def recommended_point(exe, out):
    """The shipped recommended design (input gain up to 1.7): its paper-scenario score, from
    the split that dpc_design reports for it and for the paper design (double, as the search's)."""
    both = {}
    for name in ("paper", "recommended"):
        folder = os.path.join(out, name)
        os.makedirs(folder, exist_ok=True)
        report = os.path.join(folder, "report.json")
        with open(os.path.join(folder, "dpc_design.txt"), "w") as log:
            subprocess.run([exe, os.path.join(HERE, "designs", f"{name}.json"), "--report", report], stdout=log,
                           stderr=subprocess.STDOUT, check=True)
        with open(report) as f:
            both[name] = json.load(f)["margins"]["proposed"]["tracking_split"]["both"]
    with open(os.path.join(HERE, "designs", "recommended.json")) as f:
        g = json.load(f)["design"]["required_margins"]["input_gain"][1]
    return g, max(r / p for r, p in zip(both["recommended"], both["paper"]))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("build")
    parser.add_argument("out")
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--rungs", default="2.5,2.2,2.0,1.9,1.7,1.5,1.3")
    parser.add_argument("--series", default="plain,ff_not_worse")
    args = parser.parse_args()
    exe = os.path.join(args.build, "sim_host", "design", "dpc_design")
    rungs = sorted((float(g) for g in args.rungs.split(",")), reverse=True)
    os.makedirs(args.out, exist_ok=True)
    start = time.time()
    results = {}
    for name in args.series.split(","):
        extra = SERIES[name]
        results[name], seeds = [], []
        for i, g in enumerate(rungs):
            best = run_rung(exe, os.path.join(args.out, name), g, extra, seeds, args.quick)
            results[name].append((g, best))
            if best:
                seeds.append(choice_of(best))
            print(f"pareto front: {name} rung {i + 1}/{len(rungs)} (input gain up to {g:g}): "
                  + (f"best {float(best['score']):.3f}x the paper design" if best else "no feasible design")
                  + f", {time.time() - start:.0f} s", file=sys.stderr)
    with open(os.path.join(args.out, "front.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["series", "input_gain_hi", "feasible", "score", "rms_phi_deg", "rms_theta_deg", "rms_psi_deg",
                    "ff_rms_phi_deg", "ff_rms_theta_deg", "ff_rms_psi_deg"])
        for name, rows in results.items():
            for g, b in sorted(rows):
                w.writerow([name, g, int(b is not None)]
                           + ([b["score"], b["rms_phi_deg"], b["rms_theta_deg"], b["rms_psi_deg"], b["ff_rms_phi_deg"],
                               b["ff_rms_theta_deg"], b["ff_rms_psi_deg"]] if b else [""] * 7))
    with open(os.path.join(args.out, "front.md"), "w") as f:
        f.write(front_table(results))
    draw(results, recommended_point(exe, args.out), os.path.join(args.out, "front.png"), args.quick)


def front_table(results):
    """front.md: a row per rung, a column per series: the best design's worst-axis score and
    its RMS per axis without and with feedforward, in deg."""
    names = list(results)
    titles = {"plain": "paper scenario, no feedforward", "ff_not_worse": "and feedforward not worse",
              "no_cancellation": "and no cancellation"}
    lines = ["| input gain up to | " + " | ".join(titles.get(n, n) for n in names) + " |",
             "|---:|" + "---|" * len(names)]
    best = {n: dict(rows) for n, rows in results.items()}
    for g in sorted({g for rows in results.values() for g, _ in rows}):
        cells = []
        for n in names:
            b = best[n].get(g)
            cells.append("none found" if not b else "%.2fx: %s (ff %s)" % (
                float(b["score"]),
                " / ".join("%.3f" % float(b[k]) for k in ("rms_phi_deg", "rms_theta_deg", "rms_psi_deg")),
                " / ".join("%.3f" % float(b[k]) for k in ("ff_rms_phi_deg", "ff_rms_theta_deg", "ff_rms_psi_deg"))))
        lines.append("| %g | %s |" % (g, " | ".join(cells)))
    return "\n".join(lines) + "\n"


def draw(results, recommended, path, quick):
    fig, ax = plt.subplots(figsize=(12, 5.2))
    ax.plot([recommended[0]], [recommended[1]], "k*", ms=12,
            label=f"recommended.json: {recommended[1]:.2f}x\n(disk margin 0.5, feedforward\nnot worse; a longer search)")
    for k, (name, rows) in enumerate(results.items()):
        found = sorted((g, float(b["score"])) for g, b in rows if b)
        if found:
            ax.plot([g for g, _ in found], [s for _, s in found], "o-", color=f"C{k}", label=LABELS[name])
            for g, s in found:
                ax.annotate(f"{s:.2f}x", (g, s), textcoords="offset points", xytext=(0, 7 if k == 0 else -13),
                            ha="center", fontsize=8, color=f"C{k}")
        missing = [g for g, b in rows if not b]
        if missing:
            ax.plot(missing, [0.03 + 0.05 * k] * len(missing), "x", color=f"C{k}", ms=9, mew=2,
                    transform=ax.get_xaxis_transform(), label=f"no feasible design found ({name})")
    ax.axhline(1, color="0.5", lw=0.8)
    ax.axhline(1.5, color="g", lw=0.8, ls="--", label="target: 1.5x")
    ax.axvline(1.148, color="k", lw=0.8, ls="--", label="paper design's own edge (1.148)")
    ax.set_xlabel("required upper input gain factor (lower 0.5; delay h-2..h+2, 8..15 kg, rho <= 0.998)")
    ax.set_ylabel("worst axis RMS / paper design's")
    ax.set_title("Robust designs: tracking against the required gain margin" + (" (quick search)" if quick else ""))
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
