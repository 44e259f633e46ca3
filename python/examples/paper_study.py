#!/usr/bin/env python3
"""The paper study from Python: load it, simulate two controllers, plot their tracking error;
then the delay margins of a design whose gains the design engine makes.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/paper_study.py docs/figures/python/paper_tracking_error.png
"""

import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import dpc  # noqa: E402

SOURCE_DIR = pathlib.Path(__file__).resolve().parents[2]
AXES = ("phi", "theta", "psi")


def main(figure_path):
    study = dpc.load_study(SOURCE_DIR / "sim_host" / "scenarios" / "paper.json")
    runs = {name: dpc.simulate(study, controller=name) for name in ("proposed", "classic")}

    fig, axes = plt.subplots(3, 1, sharex=True, figsize=(8, 6.5))
    for name, run in runs.items():
        error_deg = np.degrees(run.x[:, :3] - run.x_d[:, :3])
        rms = np.sqrt(np.mean(error_deg ** 2, axis=0))
        print(f"{name:9s} rms tracking error [deg] " + " ".join(f"{a} {v:.4g}" for a, v in zip(AXES, rms)))
        for i, ax in enumerate(axes):
            ax.plot(run.t, error_deg[:, i], label=name, linewidth=1)
    for ax, axis in zip(axes, AXES):
        ax.set_ylabel(f"{axis} error [deg]")
        ax.grid(True, alpha=0.3)
    axes[0].legend(loc="upper right")
    axes[-1].set_xlabel("t [s]")
    fig.suptitle(f"Paper study (h = {runs['proposed'].delay_steps} samples): attitude tracking error")
    fig.tight_layout()
    figure_path = pathlib.Path(figure_path)
    figure_path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(figure_path, dpi=90)
    print(f"wrote {figure_path}")

    report = dpc.margins(SOURCE_DIR / "sim_host" / "design" / "designs" / "lqr.json")
    lo, hi = report["margins"]["proposed"]["delay_samples"]
    print(f"lqr design, proposed: stable for a true delay of h{lo:+.3g} .. h{hi:+.3g} samples")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "paper_tracking_error.png")
