#!/usr/bin/python3
"""The exact-margins table of a design, every mode, as markdown: the "Exact margins" part
of dpc_design's text report, one row per mode.

    docs/tables/margins_table.py BUILD_DIR DESIGN.json
"""
import re
import subprocess
import sys

COLUMNS = [("spectral radius at nominal", "rho nominal"),
           ("delay_samples  [samples - h]", "true delay, whole samples [samples - h]"),
           ("delay_fraction [samples - h]", "true delay, fractional [samples - h]"),
           ("plant_mass_kg  [kg]", "plant mass [kg]"),
           ("input_gain     [-]", "input gain"),
           ("input_gain     [dB]", "input gain [dB]")]


def cell(text):
    text = text.strip().replace(" (searched range's end)", " (searched)")
    m = re.match(r"^\[(.*), (.*)\]$", text)
    return "%s .. %s" % (m.group(1), m.group(2)) if m else text


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    build, design = sys.argv[1:]
    report = subprocess.run([build + "/sim_host/design/dpc_design", design], check=True,
                            stdout=subprocess.PIPE, universal_newlines=True).stdout.split("\n")
    start = next(i for i, l in enumerate(report) if l.startswith("Exact margins"))
    modes, mode = [], None
    for line in report[start + 1:]:
        if line and not line.startswith(" "):
            break
        if re.match(r"^  \S", line):
            mode = {"name": line.strip()}
            modes.append(mode)
            continue
        for key, _ in COLUMNS:
            if line.strip().startswith(key):
                mode[key] = cell(line.strip()[len(key):])
    print("| mode | " + " | ".join(title for _, title in COLUMNS) + " |")
    print("|---|" + "---|" * len(COLUMNS))
    for m in modes:
        print("| %s | %s |" % (m["name"], " | ".join(m.get(key, "") for key, _ in COLUMNS)))


if __name__ == "__main__":
    main()
