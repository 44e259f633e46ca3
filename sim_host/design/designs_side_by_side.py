#!/usr/bin/env python3
"""The shipped designs side by side: every kind of margin, damping, steps, tracking, Monte Carlo.

    designs_side_by_side.py BUILD_DIR OUT_DIR [--runs N] [--designs paper,lqr,robust,recommended]

For each design file sim_host/design/designs/<name>.json runs
    dpc_design <name>.json --report OUT/<name>/report.json --study OUT/<name>/study.json --plots OUT/<name>
    dpc_sim --config OUT/<name>/study.json [--feedforward] --no-plots      (tracking, float through libdpc)
    dpc_campaign --config OUT/<name>/study.json --runs N --no-plots         (Monte Carlo, default 1000 runs)
and writes OUT/side_by_side.md: one table, a column per design, every figure read from
those outputs (the proposed mode, the mode every shipped design flies), and
OUT/observer_loop.md: per design, the upper gain edge of proposed mode and of corrected mode
with the same gains, and the disturbance observer's loop Q at -180 deg per axis with its
bound 1 + 1/|Q|, and OUT/<name>/tracking_split.md: the paper scenario's error split by
superposition (reference alone, disturbance alone, their correlation, with and without
feedforward). Progress on stderr.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
AXES = ["roll", "pitch", "yaw"]


def run(cmd, log):
    with open(log, "w") as f:
        rc = subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT).returncode
    if rc != 0:
        sys.exit(f"designs_side_by_side: {' '.join(cmd)} exited {rc} (see {log})")


def fmt(v, d=3):
    return "-" if v is None else (f"{v:.{d}f}" if math.isfinite(v) else "inf")


def interval(pair, d=2, offset=False):
    lo, hi = pair
    if lo is None:
        return "unstable at nominal"
    f = (lambda v: f"{v:+.{d}f}") if offset else (lambda v: f"{v:.{d}f}")
    return f"{f(lo)} .. {f(hi)}"


def tracking(build, study, folder, feedforward):
    out = os.path.join(folder, "sim_ff" if feedforward else "sim")
    cmd = [os.path.join(build, "sim_host", "dpc_sim"), "--config", study, "--no-plots", "--out", out]
    run(cmd + (["--feedforward"] if feedforward else []), out + ".log")
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    return None if s["diverged"] else s["tracking_error_last_60_percent"]["rms_deg"]


def monte_carlo(build, study, folder, runs):
    out = os.path.join(folder, "campaign")
    run([os.path.join(build, "sim_host", "dpc_campaign"), "--config", study, "--runs", str(runs), "--no-plots",
         "--out", out], out + ".log")
    with open(os.path.join(out, "campaign.json")) as f:
        return json.load(f)["controllers"]["proposed"]


def analyse(build, name, out, runs):
    folder = os.path.join(out, name)
    os.makedirs(folder, exist_ok=True)
    study = os.path.join(folder, "study.json")
    run([os.path.join(build, "sim_host", "design", "dpc_design"), os.path.join(HERE, "designs", f"{name}.json"),
         "--report", os.path.join(folder, "report.json"), "--study", study, "--plots", folder],
        os.path.join(folder, "dpc_design.txt"))
    with open(os.path.join(folder, "report.json")) as f:
        report = json.load(f)["margins"]
    m = report["proposed"]
    return {"margins": m, "corrected": report["corrected"], "plain": tracking(build, study, folder, False),
            "ff": tracking(build, study, folder, True),
            "mc": monte_carlo(build, study, folder, runs)}


def worst_loop(m, key, side=None, low=True):
    values = [m["loop_at_a_time"][a][key] if side is None else m["loop_at_a_time"][a][key][side] for a in AXES]
    values = [v for v in values if v is not None] or [None]
    return (min if low else max)(v for v in values) if values != [None] else None


def damping_cells(m):
    corners = m["corners"]
    unstable = [c for c, v in corners.items() if not v["stable"]]
    nominal = corners["nominal"]
    slowest = max((v for v in corners.values() if v["stable"]), key=lambda v: v["spectral_radius"], default=None)
    return (f"{fmt(nominal['time_constant_s'], 2)} s (rho {nominal['spectral_radius']:.6f})",
            ("unstable at " + ", ".join(unstable)) if unstable else
            f"{fmt(slowest['time_constant_s'], 2)} s (rho {slowest['spectral_radius']:.6f})",
            fmt(nominal["least_damping_ratio"], 3) + f" at {fmt(nominal['least_damped_rad_s'], 1)} rad/s",
            fmt(min(v["least_damping_ratio"] for v in corners.values() if v["stable"]), 3))


def rows_of(r):
    m = r["margins"]
    disk = m["disk_margin"]
    nominal_steps = m["corners"]["nominal"]["steps"]
    tau_nominal, tau_worst, zeta_nominal, zeta_worst = damping_cells(m)
    rms = (lambda v: "diverged" if v is None else " / ".join(f"{x:.3f}" for x in v))
    mc = r["mc"]
    return [
        ("rho at nominal", f"{m['spectral_radius']:.6f}"),
        ("true delay, fractional [samples - h]", interval(m["delay_fraction"], 2, True)),
        ("plant mass [kg]", interval(m["plant_mass_kg"], 2)),
        ("input gain, one factor on all channels", interval(m["input_gain"], 3)),
        ("disk margin at the input (all channels at once)",
         f"{disk['alpha']:.3f}: gain {disk['gain'][0]:.2f} .. {disk['gain'][1]:.2f}, +-{disk['phase_deg']:.1f} deg"),
        ("loop at a time: worst gain margin down / up",
         f"{fmt(worst_loop(m, 'gain_margin', 0, low=False))} / {fmt(worst_loop(m, 'gain_margin', 1))}"),
        ("loop at a time: worst phase margin [deg]", fmt(worst_loop(m, "phase_margin_deg"), 1)),
        ("loop at a time: worst delay margin [ms]", fmt(worst_loop(m, "delay_margin_ms"), 1)),
        ("Ms / Mt at the input", f"{m['sensitivity']['Ms']:.2f} / {m['sensitivity']['Mt']:.2f}"),
        ("slowest mode at nominal", tau_nominal),
        ("slowest mode over the corners", tau_worst),
        ("least damping ratio at nominal", zeta_nominal),
        ("least damping ratio over the stable corners", zeta_worst),
        ("5 deg steps at nominal: rise [s] roll / pitch / yaw",
         " / ".join(fmt(nominal_steps[a]["rise_time_s"], 2) for a in AXES)),
        ("overshoot [%]", " / ".join(fmt(nominal_steps[a]["overshoot_pct"], 1) for a in AXES)),
        ("2 % settling [s]", " / ".join(fmt(nominal_steps[a]["settling_time_s"], 2) for a in AXES)),
        ("last-60 % RMS phi / theta / psi [deg]", rms(r["plain"])),
        ("with feedforward", rms(r["ff"])),
        (f"Monte Carlo ({mc['runs']} runs): bounded", f"{100 * mc['bounded_fraction']:.1f} %"),
        ("Monte Carlo: median RMS [deg]",
         "inf (most runs unbounded)" if mc["median_rms_deg"][0] is None else
         " / ".join(f"{x:.3f}" for x in mc["median_rms_deg"])),
    ]


def split_table(m):
    t = m["tracking_split"]
    rows = [("reference alone", t["reference_alone"], 4), ("reference alone, with feedforward",
                                                            t["reference_alone_feedforward"], 4),
            ("disturbance alone", t["disturbance_alone"], 4), ("both", t["both"], 4),
            ("both, with feedforward", t["both_feedforward"], 4), ("correlation of e_ref and e_dist",
                                                                    t["correlation"], 3)]
    lines = ["| last-60 % RMS [deg] | roll | pitch | yaw |", "|---|---:|---:|---:|"]
    for label, v, d in rows:
        lines.append(f"| {label} | " + (" | ".join(f"{x:.{d}f}" for x in v) if v else "diverged | | ") + " |")
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("build")
    parser.add_argument("out")
    parser.add_argument("--runs", type=int, default=1000)
    parser.add_argument("--designs", default="paper,lqr,robust,recommended")
    args = parser.parse_args()
    names = args.designs.split(",")
    start = time.time()
    results = {}
    for i, name in enumerate(names):
        results[name] = analyse(args.build, name, args.out, args.runs)
        print(f"designs side by side: {i + 1}/{len(names)} {name}, {time.time() - start:.0f} s", file=sys.stderr)
    for name, r in results.items():
        with open(os.path.join(args.out, name, "tracking_split.md"), "w") as f:
            f.write(split_table(r["margins"]))
    table = {name: rows_of(r) for name, r in results.items()}
    lines = ["| | " + " | ".join(f"{n} (`{n}.json`)" for n in names) + " |",
             "|---|" + "---|" * len(names)]
    for k, (label, _) in enumerate(table[names[0]]):
        lines.append(f"| {label} | " + " | ".join(table[n][k][1] for n in names) + " |")
    with open(os.path.join(args.out, "side_by_side.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    loop = ["| design | `proposed` upper gain edge | `corrected`, same K and filter | "
            "observer loop \\|Q\\| at -180 deg: roll / pitch / yaw | its bound 1 + 1/\\|Q\\| |",
            "|---|---:|---:|---|---|"]
    for name, r in results.items():
        q = r["margins"]["disturbance_loop"]
        loop.append(f"| {name} | {fmt(r['margins']['uniform']['input_gain'][1])} | "
                    f"{fmt(r['corrected']['uniform']['input_gain'][1])} | "
                    + " / ".join(fmt(q[a]["magnitude"]) for a in AXES) + " | "
                    + " / ".join(fmt(q[a]["gain_bound"]) for a in AXES) + " |")
    with open(os.path.join(args.out, "observer_loop.md"), "w") as f:
        f.write("\n".join(loop) + "\n")
    print("\n".join(loop))


if __name__ == "__main__":
    main()
