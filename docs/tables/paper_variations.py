#!/usr/bin/python3
"""The paper study's variations: the proposed controller's last-60 % RMS error per axis
under each set of extra dpc_sim flags, as a markdown table.

    docs/tables/paper_variations.py BUILD_DIR OUT_DIR
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "sim_host", "robustness"))
from robustness_study import Study, cell  # noqa: E402  (the one home of a compare run's figures)

VARIATIONS = [
    ([], "the paper study"),
    (["--precision", "double"], "the C++ core in double instead of libdpc in float"),
    (["--plant", "continuous"], "eq. (1) by RK4 with the exact delay, instead of the Euler model"),
    (["--feedforward"], "reference feedforward B^+(x_d(k+1) - A x_d(k))"),
    (["--mass", "8.2"], "model and plant both 8.2 kg"),
    (["--mass", "15"], "model and plant both 15 kg"),
]


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    build, out = sys.argv[1:]
    study = Study(build, out, 10000)
    print("| flags | proposed, last-60 % RMS phi / theta / psi [deg] | what changes |")
    print("|---|---|---|")
    for i, (flags, note) in enumerate(VARIATIONS):
        _, result = study.compare("variation_%d" % i, flags)
        print("| %s | %s | %s |" % (" ".join("`%s`" % f for f in [" ".join(flags)] if f) or "(none)",
                                    cell(result["proposed"]), note))


if __name__ == "__main__":
    main()
