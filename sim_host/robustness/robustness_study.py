"""The robustness study of docs/robustness.md: the paper study with the world unlike the
model, every figure measured by dpc_sim and dpc_campaign runs.

    robustness_study.py BUILD_DIR OUT_DIR [--quick] [--no-campaign]

Writes OUT_DIR/robustness.md (every table, with the command of each) and leaves each run's
files in OUT_DIR/<case>/. --quick runs 2000-sample studies and a 50-run campaign (CI);
--no-campaign leaves the Monte Carlo campaign out (docs/regenerate.py --check reruns the
rest, the cheap part).
Figures are on the true state; angles in deg.
"""
import csv
import json
import math
import os
import subprocess
import sys

DEG = 180.0 / math.pi
T = 0.01
H = 30


def run(cmd):
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)


class Study:
    def __init__(self, build, out, steps):
        self.sim = os.path.join(build, "sim_host", "dpc_sim")
        self.campaign = os.path.join(build, "sim_host", "dpc_campaign")
        self.out = out
        self.steps = steps
        # every controller mode, as dpc_sim names them
        self.controllers = subprocess.run([self.sim, "--list-modes"], check=True, stdout=subprocess.PIPE,
                                          text=True).stdout.split()

    def compare(self, case, flags):
        """Every controller on one study; per controller: bounded (angles < 90 deg all
        along), last-60 % RMS per axis, or None if unbounded."""
        d = os.path.join(self.out, case)
        cmd = [self.sim, "--compare", "--no-plots", "--steps", str(self.steps), "--out", d] + flags
        run(cmd)
        result = {}
        for c in self.controllers:
            result[c] = self.controller_figures(os.path.join(d, c))
        return " ".join(["dpc_sim", "--compare"] + flags), result

    def single(self, case, flags):
        d = os.path.join(self.out, case)
        run([self.sim, "--no-plots", "--steps", str(self.steps), "--out", d] + flags)
        return d

    def controller_figures(self, d):
        with open(os.path.join(d, "summary.json")) as f:
            summary = json.load(f)
        bounded = not summary["stopped_at"] >= 0
        with open(os.path.join(d, "trajectory.csv")) as f:
            for row in csv.DictReader(f):
                if max(abs(float(row[a])) for a in ("phi", "theta", "psi")) >= math.pi / 2:
                    bounded = False
                    break
        last = summary["tracking_error_last_60_percent"]
        rms = last["rms_deg"] if bounded and last["rms_deg"] else None
        return {"bounded": bounded, "rms": rms}


def cell(fig):
    if not fig["bounded"]:
        return "unbounded"
    return " / ".join("%.3f" % v for v in fig["rms"])


def table(title, rows, note, header="case"):
    controllers = list(rows[0][2])  # the controllers of the first row's study, in their order
    lines = ["### " + title, "", note, "",
             "| %s | %s |" % (header, " | ".join(controllers)), "|---|" + "---|" * len(controllers)]
    for label, cmd, result in rows:
        lines.append("| %s | %s |" % (label, " | ".join(cell(result[c]) for c in controllers)))
    lines += ["", "Commands: " + "; ".join("`%s`" % cmd for _, cmd, _ in rows[:2]) + ("; ..." if len(rows) > 2 else ""), ""]
    return lines


def window_figures(d, start, length):
    """Peak and RMS error per axis over the gap and the 2 s after it."""
    stop = start + length + int(round(2.0 / T))
    sq, peak, n = [0.0] * 3, [0.0] * 3, 0
    with open(os.path.join(d, "trajectory.csv")) as f:
        for row in csv.DictReader(f):
            k = int(row["k"])
            if start <= k < stop:
                for i, a in enumerate(("phi", "theta", "psi")):
                    e = (float(row[a]) - float(row[a + "_d"])) * DEG
                    sq[i] += e * e
                    peak[i] = max(peak[i], abs(e))
                n += 1
    return peak, [math.sqrt(s / n) for s in sq]


def monte_carlo(s, out, runs, quick):
    mc = os.path.join(out, "campaign")
    run([s.campaign, "--runs", str(runs), "--out", mc] + (["--steps", str(s.steps)] if quick else []))
    md = ["### Monte Carlo (`dpc_campaign --runs %d`)" % runs, ""]
    with open(os.path.join(mc, "campaign.md")) as f:
        md += [line.rstrip("\n") for line in f]
    return md + ["", "Figure: `%s`." % os.path.join(mc, "campaign.png"), ""]


def main():
    if len(sys.argv) < 3:
        sys.stderr.write(__doc__)
        sys.exit(2)
    build, out = sys.argv[1], sys.argv[2]
    quick = "--quick" in sys.argv[3:]
    os.makedirs(out, exist_ok=True)
    s = Study(build, out, 2000 if quick else 10000)
    md = ["# Robustness of the paper design", "",
          "Each cell: the last-60 %% RMS tracking error phi / theta / psi in deg (true state), or "
          "'unbounded' when an angle reached 90 deg or the controller's arithmetic overflowed. "
          "%d samples per run (%s)." % (s.steps, "quick" if quick else "the paper study's 100 s"), ""]

    rows = []
    for e in range(-5, 6):
        flags = ["--plant-delay", "%.10g" % ((H + e) * T)]
        cmd, result = s.compare("delay_%+d" % e, flags)
        rows.append(("h %+d (%.2f s)" % (e, (H + e) * T), cmd, result))
    md += table("True delay against the controller's h = 30", rows,
                "The plant's true input delay differs from the 0.3 s the controller compensates.", "true delay")

    rows = []
    for m in [6, 8, 9, 10, 11, 11.5, 12, 13, 15, 20]:
        cmd, result = s.compare("mass_%g" % m, ["--plant-mass", "%g" % m])
        rows.append(("%g kg" % m, cmd, result))
    md += table("Plant mass against the 10 kg model", rows,
                "Hover thrust, and with it the flapping stiffness kappa, grow with the mass.", "plant mass")

    rows = []
    for label, flags in [("none", []), ("0.1 deg, 0.5 deg/s", ["--noise-angle", "0.1", "--noise-rate", "0.5"]),
                         ("0.5 deg, 2 deg/s", ["--noise-angle", "0.5", "--noise-rate", "2"]),
                         ("1 deg, 5 deg/s", ["--noise-angle", "1", "--noise-rate", "5"])]:
        cmd, result = s.compare("noise_" + label.split()[0], flags + ["--seed", "1"])
        rows.append((label, cmd, result))
    md += table("Measurement noise", rows, "White Gaussian noise on the measured angles and rates (seed 1); "
                "the errors are those of the true state.", "noise (std)")

    rows = []
    for label, flags in [("discrete (the model)", []), ("continuous, eq. (1) by RK4", ["--plant", "continuous"]),
                         ("nonlinear rigid body", ["--plant", "nonlinear"]),
                         ("servo lag 20 ms", ["--servo-tau", "0.02"]), ("servo lag 50 ms", ["--servo-tau", "0.05"]),
                         ("servo lag 100 ms", ["--servo-tau", "0.1"]),
                         ("nonlinear, servo 50 ms, noise 0.1 deg", ["--plant", "nonlinear", "--servo-tau", "0.05",
                                                                    "--noise-angle", "0.1", "--noise-rate", "0.5"])]:
        cmd, result = s.compare("plant_" + "_".join(label.split()[:2]).strip(",()"), flags)
        rows.append((label, cmd, result))
    md += table("The plant is not the model", rows, "The nonlinear plant: Euler's equations with the full "
                "inertia tensor, ZYX Euler kinematics, the rotor moments of MODEL.md section 1, RK4 at T/10. "
                "The servo lag: a first-order actuator the controller does not model.", "plant")

    # dropouts: proposed, gaps at k = 5000 (the quick run at 1500)
    start = 1500 if quick else 5000
    md += ["### Measurement dropouts (proposed)", "",
           "A gap of G samples from k = %d. Peak and RMS tracking error over the gap and the 2 s after it, "
           "deg, phi / theta / psi; without a gap, with the gap bridged by `dpc_step_dropout` (the model), "
           "and with the last measurement repeated to `dpc_step` (the naive way)." % start, "",
           "| gap | handling | peak | RMS |", "|---|---|---|---|"]
    base = s.single("dropout_none", ["--precision", "float"])
    for g in (5, 50):
        ref_peak, ref_rms = window_figures(base, start, g)
        md.append("| %d | no gap | %s | %s |" % (g, " / ".join("%.4f" % v for v in ref_peak),
                                                 " / ".join("%.4f" % v for v in ref_rms)))
        for handling in ("bridge", "hold"):
            d = s.single("dropout_%d_%s" % (g, handling),
                         ["--dropout", "%d:%d" % (start, g), "--dropout-handling", handling])
            peak, rms = window_figures(d, start, g)
            md.append("| %d | %s | %s | %s |" % (g, handling, " / ".join("%.4f" % v for v in peak),
                                                 " / ".join("%.4f" % v for v in rms)))
    md += ["", "Commands: `dpc_sim --dropout %d:50 --dropout-handling bridge`, `... hold`." % start, ""]

    if "--no-campaign" not in sys.argv[3:]:
        md += monte_carlo(s, out, 50 if quick else 1000, quick)

    with open(os.path.join(out, "robustness.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    print("wrote " + os.path.join(out, "robustness.md"))


if __name__ == "__main__":
    main()
