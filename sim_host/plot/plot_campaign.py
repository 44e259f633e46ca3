"""Box plots of a dpc_campaign run: the last-60 % RMS tracking error per controller and
axis over the bounded runs, with each controller's bounded fraction.

    plot_campaign.py DIR      reads DIR/runs.csv, writes DIR/campaign.png
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

AXES = [("rms_phi_deg", r"$\phi$"), ("rms_theta_deg", r"$\theta$"), ("rms_psi_deg", r"$\psi$")]


def main(out):
    with open(os.path.join(out, "runs.csv")) as f:
        title = f.readline().strip().lstrip("# ")
        rows = list(csv.DictReader(f))
    controllers = []
    for r in rows:
        if r["mode"] not in controllers:
            controllers.append(r["mode"])
    fig, axes = plt.subplots(1, 3, figsize=(13, 4.8), sharey=True)
    for ax, (key, label) in zip(axes, AXES):
        data, names = [], []
        for c in controllers:
            runs = [r for r in rows if r["mode"] == c]
            bounded = [float(r[key]) for r in runs if r["bounded"] == "1" and math.isfinite(float(r[key]))]
            names.append("%s\n%.0f %%" % (c, 100.0 * len(bounded) / max(1, len(runs))))
            data.append(bounded if bounded else [float("nan")])
        ax.boxplot(data, whis=(5, 95), showfliers=True, flierprops={"markersize": 2})
        ax.set_xticks(range(1, len(names) + 1))
        ax.set_xticklabels(names, fontsize=8)
        ax.set_yscale("log")
        ax.set_title("last-60 %% RMS error %s [deg]" % label)
        ax.set_xlabel("controller, bounded fraction", fontsize=8)
        ax.grid(alpha=0.3, which="both")
    settings = dict(item.split("=", 1) for item in title.split()[1:] if "=" in item)
    fig.suptitle("Monte Carlo campaign, %s runs, seed %s: bounded runs only (boxes 25-75 %%, whiskers 5-95 %%)"
                 % (settings.get("runs", "?"), settings.get("seed", "?")), fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "campaign.png"), dpi=110, metadata={"Software": None})
    plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.stderr.write("usage: plot_campaign.py DIR\n")
        sys.exit(2)
    main(sys.argv[1])
