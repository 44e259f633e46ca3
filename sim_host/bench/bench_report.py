#!/usr/bin/env python3
"""Collects the raw outputs of run_bench.sh into out/bench/bench.json, bench.md and
scaling.png, and states each performance target against what was measured. The exact
figures and the targets' verdicts also go to out/bench/figures.json, and with --baseline
they are gated against that file (bench_gate.py): the exit status is 1 on a regression.

    bench_report.py OUT_DIR [--quick] [--baseline FILE | --write-baseline FILE]
"""
import json
import math
import os
import re
import sys

import bench_gate
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

BOARDS = {"m7": "Cortex-M7 (mps2-an500)", "m4": "Cortex-M4 (mps2-an386)"}
NX, NU = 6, 3


# ---------------------------------------------------------------------------- parsing
def parse_target(path):
    """The bench image's lines: mode, baseline, scale, stack, sizeof."""
    result = {"modes": {}, "baselines": {}, "scale": [], "sizeof": {}, "stack": None, "selfcheck": False}
    if not os.path.exists(path):
        return None
    for line in open(path):
        w = line.split()
        if not w:
            continue
        kv = {w[i]: w[i + 1] for i in range(len(w) - 1)}
        if w[0] == "selfcheck":
            result["selfcheck"] = w[1] == "ok"
        elif w[0] == "bench" and len(w) > 1 and w[1] == "board":
            result["sizeof_dpc_t"] = int(kv["sizeof_dpc_t"])
            result["opt"] = kv["opt"]
        elif w[0] == "mode":
            result["modes"][w[1]] = {k: float(kv[k]) for k in ("steps", "accepted", "rejected", "min", "median", "max",
                                                                "mean")}
        elif w[0] == "baseline":
            result["baselines"][w[1]] = {k: float(kv[k]) for k in ("steps", "min", "median", "max", "mean")}
        elif w[0] == "scale":
            entry = {"mode": w[1], "r": int(kv["r"]), "h": int(kv["h"]), "horizon": kv.get("horizon")}
            if "invalid" in w:
                entry["valid"] = False
            else:
                entry.update(valid=True, min=int(kv["min"]), max=int(kv["max"]), ok=w[-1] == "ok")
            result["scale"].append(entry)
        elif w[0] == "stack":
            result["stack"] = int(kv["bytes"])
        elif w[0] == "sizeof":
            m = re.match(r"sizeof capacity\s+(\d+) order4_bytes (\d+) order2_bytes (\d+)", line.strip())
            result["sizeof"][int(m.group(1))] = {"order4": int(m.group(2)), "order2": int(m.group(3))}
    return result


def parse_size(path):
    """arm-none-eabi-size -t: the TOTALS line (text, data, bss) of an archive."""
    if not os.path.exists(path):
        return None
    for line in open(path):
        if "(TOTALS)" in line:
            text, data, bss = (int(v) for v in line.split()[:3])
            return {"text": text, "data": data, "bss": bss}
    return None


def parse_step_symbols(path):
    """nm -S sizes of dpc_step and Controller::step_state (the step body) in the -O2 and -Os archives (in order)."""
    if not os.path.exists(path):
        return []
    sizes = []
    for line in open(path):
        w = line.split()
        name = " ".join(w[3:])
        symbol = ("Controller::step_state" if "::step_state<" in name else
                  "step_once" if "::step_once(" in name else name[:60])
        sizes.append({"size": int(w[1], 16), "symbol": symbol})
    return sizes


def stack_from_callgraph(ci_path, su_path, root="dpc_step"):
    """Worst-case stack from root along GCC's call graph (.ci, VCG) with frame sizes."""
    if not os.path.exists(ci_path):
        return None
    text = open(ci_path).read()
    frames, edges = {}, {}
    for m in re.finditer(r'node: \{ title: "([^"]+)" label: "([^"]*)"', text):
        title, label = m.group(1), m.group(2)
        b = re.search(r"(\d+) bytes \((static|dynamic[^)]*)\)", label)
        frames[title] = int(b.group(1)) if b else 0
    for m in re.finditer(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"', text):
        edges.setdefault(m.group(1), []).append(m.group(2))

    def worst(node, seen):
        if node in seen:
            return frames.get(node, 0)
        seen = seen | {node}
        return frames.get(node, 0) + max([worst(c, seen) for c in edges.get(node, [])] + [0])

    path = [root]
    node = root
    while edges.get(node):
        node = max(edges[node], key=lambda c: worst(c, {root}))
        path.append(node)
    return {"bytes": worst(root, set()), "path": path, "frames": [frames.get(n, 0) for n in path]}


# ------------------------------------------------------------------------------ FLOPs
def flops_per_step(h, r, max_order, mode="proposed", horizon="constant-time"):
    """Floating-point operations of one step as implemented: a multiply-add counts 2,
    a multiply or an add 1. 'algorithm': the arithmetic of docs/model.md section 3 at order r
    with the given horizon form (the predictor runs at its configured order, whatever
    max_order); 'checks': the finiteness probes."""
    mac = lambda n: 2 * n  # noqa: E731
    dob = mac(NU * NX) * 2 + mac(NU) + NU + NU + mac(NU * NU) + 2 * NU
    terms = lambda n: NU * (1 + n * 4 + (n - 1) * 2)  # noqa: E731  innovation, per term, T*xihat
    predictor = terms(r + 1) if mode == "proposed" else 0
    if horizon == "direct":  # A^h x and the h table products
        horizon = mac(NX * NX) + h * mac(NX * NU)
    else:  # A^h x + (P + R); then A P and A R, the 0/1 weight, B w(k) and A^h B w(k-h)
        horizon = mac(NX * NX) + 2 * NX + 2 * mac(NX * NX) + NX + 2 * mac(NX * NU)
    chi = 3 * NX if mode in ("proposed", "corrected") else 0
    law = NX + mac(NU * NX) + 2 * NU + NU + (NU if mode == "proposed" else 0)
    law += NU * (mac(1) + 1 + 1)  # the switch's handover: start law + n, - n, its decay
    checks = mac(2 * NX + NU + NX + NX + NU + NU + (NU * (r + 1) if mode == "proposed" else 0))
    algorithm = dob + predictor + horizon + chi + law
    return {"algorithm": algorithm, "checks": checks}


def step_floor(r):
    """The floor of one proposed step (constant-time horizon, robustness filter off, no
    feedforward) in instructions on a single-issue FPU with fused multiply-add: every
    floating-point operation of docs/model.md section 3 and of the finiteness probes is one
    instruction ('fp', the saturation's comparisons included), and every word the step must
    read ('loads': the configuration's coefficients and the state's values) and write
    ('stores') moves once. Word by word that is fp + loads + stores instructions; block
    transfers (VLDM/VSTM) move up to a column per instruction, so the count can go below it,
    but never below fp."""
    t = r + 1  # predictor terms
    observer = 2 * NU * NX + NU * NU + 5 * NU  # L x, L (A - I) x, L B (...), z, dhat, the sums
    predictor = NU * 4 * t  # per term: a_j T innovation, + T xihat_{j+1} (not the last), + C_p delta, xihat + delta
    horizon = NX * NX + 2 * NX + 2 * NX * NX + NX + 2 * NX * NU  # A^h x + (P + R); A P, A R, keep, A^h B, B
    correction = 2 * NX  # x - xp(k-h), xp + that
    law = NX + NU * NX + 2 * NU + NU + NU + 2 * NU  # chi - x_d, K (.), - Dhat - M_d, + M_d, + Dhat, the clamps
    handover = 3 * NU  # the switch's handover: start law + n, - n, its decay
    probes = 2 * NX + NX + NX + NU + NU + NU * t + 2 * NX + NU  # x, x_ref, xp, chi, w, z, xihat', P + R, u
    fp = observer + predictor + horizon + correction + law + handover + probes
    coefficients = (NX * NX + 2 * NU * NX + NU * NU + 2 * t + 1 + NU * NX + 3 * NU + NX * NX + 2 * NX * NU + 4
                    + 1)  # the handover's decay
    state_read = (2 * NX + 2 * NX + NU + 1 + NU * t + NU + NX + NU + 5  # x, x_ref, P, R, z, xihat, inputs, xp(k-h), words
                  + NU + 1)  # the handover: n, start
    stores = NX + 2 * NU + NX + 2 * NU + 2 * NU + NU + 1 + NU * t + 2 * NX + 2 + NX + 4 + NU + 1  # ..., n, start
    return {"fp": fp, "loads": coefficients + state_read, "stores": stores}


# ----------------------------------------------------------------------------- report
def slope(points):
    """Least-squares slope and intercept of (h, instructions)."""
    n = len(points)
    mx = sum(p[0] for p in points) / n
    my = sum(p[1] for p in points) / n
    sxx = sum((p[0] - mx) ** 2 for p in points)
    b = sum((p[0] - mx) * (p[1] - my) for p in points) / sxx
    return b, my - b * mx


def verdict(ok):
    return "**met**" if ok else "**missed**"


def gated_figures(report, opts):
    """The exact figures of the run, by name "<board>/<kind>/...": instruction counts of
    dpc's own step (the naive and dynamic baselines are the targets' business), stack and
    sizes. Where the scaling table repeats a point (the build's form, named), the worst."""
    figures = {}

    def put(name, value):
        figures[name] = max(int(value), figures.get(name, 0))

    for board, b in report["boards"].items():
        for opt in opts:
            t = b.get(opt)
            if not t:
                continue
            o = opt.replace("-quick", "")
            for mode, s in t["modes"].items():
                for stat in ("median", "max"):
                    put("%s/count/%s/mode/%s/%s" % (board, o, mode, stat), s[stat])
            for impl in ("dpc-c-api", "core-order2"):
                if impl in t["baselines"]:
                    put("%s/count/%s/harness/%s/median" % (board, o, impl), t["baselines"][impl]["median"])
            for e in t["scale"]:
                if e["valid"]:
                    put("%s/count/%s/scale/%s/r%d/%s/h%d/max" % (board, o, e["mode"], e["r"], e["horizon"], e["h"]),
                        e["max"])
            if t["stack"] is not None:
                put("%s/stack/%s/dpc_step/painted" % (board, o), t["stack"])
            put("%s/size/sizeof_dpc_t" % board, t["sizeof_dpc_t"])
            for capacity, v in t["sizeof"].items():
                for order in ("order4", "order2"):
                    put("%s/size/controller/capacity%d/%s" % (board, capacity, order), v[order])
        if b["stack_static"]:
            put("%s/stack/O2/dpc_step/static" % board, b["stack_static"]["bytes"])
        for opt in ("O2", "Os"):
            if b["size_" + opt]:
                for section in ("text", "data", "bss"):
                    put("%s/size/libdpc.a/%s/%s" % (board, opt, section), b["size_" + opt][section])
    return figures


def option(argv, flag):
    return argv[argv.index(flag) + 1] if flag in argv else None


def main(argv):
    out = argv[1]
    quick = "--quick" in argv
    baseline_path = option(argv, "--baseline")
    write_baseline_path = option(argv, "--write-baseline")
    raw = os.path.join(out, "raw")
    report = {"quick": quick, "targets": {}, "host": {}, "boards": {}}

    timing_path = os.path.join(raw, "host_timing.json")
    if os.path.exists(timing_path):
        report["host"]["timing"] = json.load(open(timing_path))
    cg = {}
    cg_path = os.path.join(raw, "host_callgrind.txt")
    if os.path.exists(cg_path):
        for line in open(cg_path):
            impl, n, ir = line.split()
            cg.setdefault(impl, {})[int(n)] = int(ir)
    report["host"]["callgrind_instructions_per_step"] = {
        impl: (v[2000] - v[1000]) / 1000.0 for impl, v in cg.items() if 1000 in v and 2000 in v}

    images = ["bench_quick"] if quick else ["bench_O2", "bench_Os"]
    for board in BOARDS:
        b = {}
        for image in images:
            parsed = parse_target(os.path.join(raw, "%s_%s.txt" % (board, image)))
            if parsed:
                b[parsed["opt"] if not quick else "O2-quick"] = parsed
        b["size_O2"] = parse_size(os.path.join(raw, "%s_size_O2.txt" % board))
        b["size_Os"] = parse_size(os.path.join(raw, "%s_size_Os.txt" % board))
        b["step_symbols"] = parse_step_symbols(os.path.join(raw, "%s_step_symbols.txt" % board))
        b["stack_static"] = stack_from_callgraph(os.path.join(raw, "%s_dpc.ci" % board), os.path.join(raw, "%s_dpc.su" % board))
        report["boards"][board] = b

    m7_main = report["boards"]["m7"].get("O2-quick" if quick else "O2") or {}
    # The rows of the scaling table without a form of their own run the build's horizon form.
    build_horizon = next((e["horizon"] for e in m7_main.get("scale", []) if e["mode"] == "classic" and e.get("horizon")),
                         "constant-time")
    report["build_horizon"] = build_horizon
    flops = flops_per_step(30, 2, 4, horizon=build_horizon)
    report["flops_h30_r2"] = flops

    md = []
    md.append("# dpc performance figures\n")
    md.append("Produced by `sim_host/bench/run_bench.sh%s`. Instruction counts on the targets are exact"
              " (QEMU `-icount shift=0`, SysTick, 40 phase-shifted repetitions per step, see"
              " `firmware/bench/exact_count.h`); they count instructions, not cycles.\n" % (" --quick" if quick else ""))

    main_opt = "O2-quick" if quick else "O2"
    for board, name in BOARDS.items():
        b = report["boards"][board]
        for opt in ([main_opt] if quick else ["O2", "Os"]):
            t = b.get(opt)
            if not t:
                continue
            md.append("## %s, -%s: instructions per dpc_step over the paper scenario\n" % (name, opt.replace("-quick", " (quick)")))
            md.append("Self-check of the exact counter: %s. sizeof(dpc_t) = %d B.\n" % ("passed" if t["selfcheck"] else "FAILED", t["sizeof_dpc_t"]))
            md.append("| mode | steps | min | median | max | mean | max/min |")
            md.append("|---|---:|---:|---:|---:|---:|---:|")
            for m, s in t["modes"].items():  # the modes the image measured, in its order
                if s:
                    note = " (%d rejected: float overflow)" % s["rejected"] if s["rejected"] else ""
                    md.append("| %s%s | %d | %d | %d | %d | %.1f | %.4f |" % (m, note, s["accepted"], s["min"], s["median"],
                                                                         s["max"], s["mean"], s["max"] / s["min"]))
            md.append("")
            bl = t["baselines"]
            if bl:
                ref = bl["dpc-c-api"]["median"]
                md.append("Baselines, proposed mode, h = 30, same harness (median instructions per step):\n")
                md.append("| implementation | median | ratio to dpc |")
                md.append("|---|---:|---:|")
                for k in ("dpc-c-api", "core-order2", "naive", "dynamic-double", "dynamic-float"):
                    if k in bl:
                        md.append("| %s | %d | %.2f |" % (k, bl[k]["median"], bl[k]["median"] / ref))
                md.append("")

    # Scaling (M7, main opt).
    m7 = report["boards"]["m7"].get(main_opt)
    if m7 and m7["scale"]:
        md.append("## Scaling with the delay h and the predictor order r (Cortex-M7 -O2, proposed mode)\n")
        hs = sorted({e["h"] for e in m7["scale"]})
        md.append("| r \\ h | " + " | ".join(str(h) for h in hs) + " | slope per delay step |")
        md.append("|---|" + "---:|" * (len(hs) + 1))
        fits = {}
        for label, mode, r, horizon in [("0", "proposed", 0, None), ("1", "proposed", 1, None),
                                        ("2", "proposed", 2, None), ("4", "proposed", 4, None),
                                        ("classic (no predictor)", "classic", 0, None),
                                        ("2, constant-time horizon", "proposed", 2, "constant-time"),
                                        ("2, direct horizon", "proposed", 2, "direct"),
                                        ("classic, constant-time horizon", "classic", 0, "constant-time"),
                                        ("classic, direct horizon", "classic", 0, "direct")]:
            row, pts = [], []
            for h in hs:
                e = next((x for x in m7["scale"] if x["mode"] == mode and x["r"] == r and x["h"] == h and
                          (horizon is None or x.get("horizon") == horizon)), None)
                if e and e.get("valid"):
                    row.append("%d" % e["max"] if e["min"] == e["max"] else "%d-%d" % (e["min"], e["max"]))
                    pts.append((h, e["max"]))
                else:
                    row.append("n/a")
            b, a = slope(pts) if len(pts) >= 2 else (float("nan"), float("nan"))
            fits[label] = {"slope": b, "intercept": a, "points": pts}
            md.append("| %s | %s | %.2f |" % (label, " | ".join(row), b))
        md.append("\nn/a: r <= h - 2 is required (docs/model.md 3b). Each cell is the exact count at k = 0, h-1, h and"
                  " 2h+2 (min-max when they differ). Slope: least squares over the valid points. Rows 0-4 and"
                  " classic use the build's horizon form; the last four rows run both forms in the same image.\n")
        report["scaling_fits_m7"] = fits
        plt.figure(figsize=(8, 5))
        for label, f in fits.items():
            if f["points"]:
                xs, ys = zip(*f["points"])
                plt.plot(xs, ys, "o-", label="r = %s" % label if label[0].isdigit() else label)
        # Log axes: h spans 1 to 1000, and the direct sum's count 1 000 to 23 000.
        plt.xscale("log")
        plt.yscale("log")
        plt.xlabel("delay h [samples] (log)")
        plt.ylabel("instructions per dpc_step (Cortex-M7, -O2; log)")
        plt.title("dpc_step cost against the delay h (build's horizon: %s)" % build_horizon)
        plt.grid(alpha=0.3)
        plt.legend()
        plt.tight_layout()
        plt.savefig(os.path.join(out, "scaling.png"), dpi=120)
        plt.close()

    # Host.
    timing = report["host"].get("timing", {}).get("implementations", {})
    cgi = report["host"]["callgrind_instructions_per_step"]
    if timing or cgi:
        md.append("## Host (x86-64, g++ -O3, Release): ns per step and instructions per step\n")
        md.append("| implementation | ns p50 | ns p99 | callgrind instructions per step | ratio (instructions) | ratio (ns p50) |")
        md.append("|---|---:|---:|---:|---:|---:|")
        ref_ns = timing.get("dpc-proposed", {}).get("ns_p50")
        ref_ir = cgi.get("dpc-proposed")
        # dpc in every mode the bench measured ("dpc-<mode>", in its order), then the baselines
        measured = list(dict.fromkeys(list(timing) + list(cgi)))
        for k in [k for k in measured if k.startswith("dpc-")] + ["naive", "dynamic-double", "dynamic-float"]:
            t = timing.get(k, {})
            ir = cgi.get(k)
            md.append("| %s | %s | %s | %s | %s | %s |" % (
                k, "%.1f" % t["ns_p50"] if t else "-", "%.1f" % t["ns_p99"] if t else "-", "%.0f" % ir if ir else "-",
                "%.2f" % (ir / ref_ir) if ir and ref_ir else "-",
                "%.2f" % (t["ns_p50"] / ref_ns) if t and ref_ns else "-"))
        md.append("\nns: medians over %s rounds of batched runs (%s steps per batch), all implementations interleaved in one"
                  " process; the baselines agree with dpc to %s (max relative u difference in closed loop)." % (
                      report["host"].get("timing", {}).get("implementations", {}) and 5, report["host"].get("timing", {}).get("batch"),
                      ", ".join("%.1e" % timing[k]["max_rel_u_difference_vs_dpc"] for k in ("naive", "dynamic-double", "dynamic-float") if k in timing)))
        md.append("")

    # Host, both horizon forms.
    horizons_path = os.path.join(raw, "host_horizons.json")
    horizons = json.load(open(horizons_path))["implementations"] if os.path.exists(horizons_path) else {}
    report["host"]["horizons"] = horizons
    if horizons or any(k.startswith(("constant-time-h", "direct-h")) for k in cgi):
        md.append("## Host: both horizon forms side by side (core, proposed, r = 2, capacity 1000)\n")
        md.append("| h | constant-time: callgrind instr. | direct: callgrind instr. | direct / constant-time |"
                  " constant-time: ns p50 / p99 | direct: ns p50 / p99 | direct / constant-time (ns p50) |")
        md.append("|---:|---:|---:|---:|---:|---:|---:|")
        for h in (30, 300, 1000):
            ct, di = "constant-time-h%d" % h, "direct-h%d" % h
            ir_ct, ir_di = cgi.get(ct), cgi.get(di)
            t_ct, t_di = horizons.get(ct), horizons.get(di)
            md.append("| %d | %s | %s | %s | %s | %s | %s |" % (
                h, "%.0f" % ir_ct if ir_ct else "-", "%.0f" % ir_di if ir_di else "-",
                "%.2f" % (ir_di / ir_ct) if ir_ct and ir_di else "-",
                "%.1f / %.1f" % (t_ct["ns_p50"], t_ct["ns_p99"]) if t_ct else "-",
                "%.1f / %.1f" % (t_di["ns_p50"], t_di["ns_p99"]) if t_di else "-",
                "%.2f" % (t_di["ns_p50"] / t_ct["ns_p50"]) if t_ct and t_di else "-"))
        md.append("\nns: medians over 5 rounds, the six runs interleaved in one process (`dpc_bench horizons`);"
                  " instructions: callgrind replays of 2000 and 1000 steps, differenced.\n")

    # Memory.
    md.append("## Memory\n")
    if m7 and m7["sizeof"]:
        md.append("sizeof(dpc::Controller<float, 6, 3, capacity, MaxOrder>) on the target; dpc_t wraps it with a"
                  " 4-byte magic word, rounded up by the DPC_STORAGE_BYTES formula (%d B at the default 64, 4).\n"
                  % m7["sizeof_dpc_t"])
        md.append("| capacity (max delay) | sizeof, MaxOrder 4 [B] | sizeof, MaxOrder 2 [B] |")
        md.append("|---:|---:|---:|")
        for c, v in sorted(m7["sizeof"].items()):
            md.append("| %d | %d | %d |" % (c, v["order4"], v["order2"]))
        md.append("")
    for board, name in BOARDS.items():
        b = report["boards"][board]
        if b["size_O2"]:
            md.append("%s libdpc.a: -O2 text %d B, data %d, bss %d; -Os text %s B." % (
                name, b["size_O2"]["text"], b["size_O2"]["data"], b["size_O2"]["bss"],
                b["size_Os"]["text"] if b["size_Os"] else "?"))
        if b["step_symbols"]:
            md.append("  Code of the step (nm): " + "; ".join("%s %d B" % (s["symbol"].split("(")[0], s["size"]) for s in b["step_symbols"]) + ".")
        t = b.get(main_opt)
        st = b["stack_static"]
        md.append("  Stack of dpc_step: painted %s B in QEMU; static (GCC -fstack-usage call graph) %s B along %s.\n" % (
            t["stack"] if t else "?", st["bytes"] if st else "?", " -> ".join(st["path"]) if st else "?"))

    # FLOPs.
    if m7:
        prop = m7["modes"].get("proposed")
        md.append("## Arithmetic per step (proposed, h = 30, r = 2, C API MaxOrder 4, %s horizon)\n" % build_horizon)
        md.append("FLOPs of docs/model.md section 3: %d (multiply-add = 2), the predictor at its configured order;"
                  " finiteness checks: %d more." % (flops["algorithm"], flops["checks"]))
        if prop:
            md.append(" Cortex-M7 -O2: %d instructions, i.e. %.2f instructions per algorithm FLOP, %.2f per FLOP"
                      " (checks included).%s\n" % (
                          prop["median"], prop["median"] / flops["algorithm"],
                          prop["median"] / (flops["algorithm"] + flops["checks"]),
                          " The direct sum's loop: 22 instructions for 36 FLOPs per delay step." if build_horizon == "direct" else
                          " The direct sum would do %d FLOPs more at this h." % (
                              flops_per_step(30, 2, 4, horizon="direct")["algorithm"] - flops["algorithm"])))
            floor = step_floor(2)
            md.append("The floor of that step in instructions (sim_host/bench/bench_report.py, step_floor): %d"
                      " floating-point instructions (a fused multiply-add is one; probes and clamps included), %d words"
                      " loaded (the configuration's coefficients and the state), %d stored. Word by word that is %d"
                      " instructions; the M7's %d are %.2fx the floating-point floor and %.2fx the word-by-word one"
                      " (the horizon's block loads move a column per instruction; the rest is addressing, mode"
                      " and argument tests and the call).\n" % (
                          floor["fp"], floor["loads"], floor["stores"], floor["fp"] + floor["loads"] + floor["stores"],
                          prop["median"], prop["median"] / floor["fp"],
                          prop["median"] / (floor["fp"] + floor["loads"] + floor["stores"])))

    # Targets.
    md.append("## Targets\n")
    rows = []
    stretch = {}  # a target of its own for the gate, shown within its row
    if m7:
        prop = m7["modes"]["proposed"]["median"]
        rows.append(("M7 -O2 proposed h=30 r=2 <= 2000 instructions (stretch 1500)", "%d" % prop,
                     verdict(prop <= 2000) + (" (stretch met)" if prop <= 1500 else " (stretch missed)")))
        stretch["M7 -O2 proposed h=30 r=2 <= 1500 instructions (stretch)"] = prop <= 1500
        fit = report.get("scaling_fits_m7", {}).get("2")
        if fit:
            rows.append(("growth <= 45 instructions per extra delay step (M7)", "%.2f" % fit["slope"], verdict(fit["slope"] <= 45)))
        worst = max(s["max"] / s["min"] for s in m7["modes"].values() if s["accepted"])
        rows.append(("max/min over a scenario <= 1.01 (every mode, M7)", "%.4f" % worst, verdict(worst <= 1.01)))
        bl = m7["baselines"]
        if bl:
            rn = bl["naive"]["median"] / bl["dpc-c-api"]["median"]
            rd = bl["dynamic-double"]["median"] / bl["dpc-c-api"]["median"]
            rows.append((">= 5x fewer instructions than naive (M7, h=30)", "%.1fx" % rn, verdict(rn >= 5)))
            rows.append((">= 3x fewer instructions than dynamic Eigen MatrixXd (M7, h=30)", "%.1fx" % rd, verdict(rd >= 3)))
        if m7["stack"] is not None:
            rows.append(("stack of dpc_step <= 256 B (M7)", "%d B painted" % m7["stack"], verdict(m7["stack"] <= 256)))
        if 32 in m7["sizeof"]:
            # The controller as measured on the target; dpc_t adds its 4 B word and rounds to 16.
            s32 = m7["sizeof"][32]["order4"]
            rows.append(("controller at capacity 32 <= 3 KiB (constant-time horizon)",
                         "%d B (MaxOrder 4), %d B (MaxOrder 2)" % (s32, m7["sizeof"][32]["order2"]),
                         verdict(s32 <= 3072)))
        for h in (30, 300):
            e = next((x for x in m7["scale"] if x["mode"] == "proposed" and x["r"] == 2 and x["h"] == h and
                      x.get("horizon") == "constant-time" and x.get("valid")), None)
            if e:
                rows.append(("M7 proposed r = 2, constant-time, h = %d: <= 1000 instructions" % h, "%d" % e["max"],
                             verdict(e["max"] <= 1000)))
        ct = {x["h"]: x["max"] for x in m7["scale"] if x["mode"] == "proposed" and x["r"] == 2 and
              x.get("horizon") == "constant-time" and x.get("valid")}
        if 30 in ct and 1000 in ct:
            rows.append(("M7 constant-time h = 1000 within 10 % of h = 30", "%.4f" % (ct[1000] / ct[30]),
                         verdict(ct[1000] <= 1.1 * ct[30])))
    m4 = report["boards"].get("m4", {}).get(main_opt)
    if m4:
        prop4 = m4["modes"]["proposed"]["median"]
        rows.append(("M4 -O2 proposed h=30 r=2 <= 1000 instructions", "%d" % prop4, verdict(prop4 <= 1000)))
        if m4["stack"] is not None:
            rows.append(("stack of dpc_step <= 256 B (M4)", "%d B painted" % m4["stack"], verdict(m4["stack"] <= 256)))
    for board in ("m7", "m4"):
        size = report["boards"].get(board, {}).get("size_O2")
        if size:
            rows.append(("libdpc.a -O2 text <= 24 KB (%s)" % board.upper(), "%d B" % size["text"],
                         verdict(size["text"] <= 24000)))
    if cgi.get("naive") and cgi.get("dpc-proposed"):
        rows.append(("host: naive / dpc instructions", "%.1fx" % (cgi["naive"] / cgi["dpc-proposed"]), verdict(cgi["naive"] / cgi["dpc-proposed"] >= 5)))
        rows.append(("host: dynamic-double / dpc instructions", "%.1fx" % (cgi["dynamic-double"] / cgi["dpc-proposed"]),
                     verdict(cgi["dynamic-double"] / cgi["dpc-proposed"] >= 3)))
    md.append("| target | measured | |")
    md.append("|---|---|---|")
    for r in rows:
        md.append("| %s | %s | %s |" % r)
    report["targets"] = [{"target": r[0], "measured": r[1], "verdict": r[2]} for r in rows]
    met = {r[0]: r[2].startswith(verdict(True)) for r in rows}
    met.update(stretch)
    run = {"run": "quick" if quick else "full", "figures": gated_figures(report, [main_opt] if quick else ["O2", "Os"]),
           "targets": {k: "met" if v else "missed" for k, v in met.items()}}
    figures_path = os.path.join(out, "figures.json")
    with open(figures_path, "w") as f:
        json.dump(run, f, indent=1, sort_keys=True)

    passed = True
    if baseline_path:
        md.append("\n## Baseline gate\n")
        gate, passed = bench_gate.report_lines(baseline_path, bench_gate.load(baseline_path), run)
        md += gate

    with open(os.path.join(out, "bench.json"), "w") as f:
        json.dump(report, f, indent=2, default=lambda o: None if isinstance(o, float) and math.isnan(o) else o)
    with open(os.path.join(out, "bench.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    print("\n".join(md))
    if write_baseline_path:
        return bench_gate.main(["bench_gate.py", "write", write_baseline_path, figures_path])
    if not passed:
        sys.stderr.write("bench gate FAILED against %s: see '## Baseline gate' in %s\n" % (
            baseline_path, os.path.join(out, "bench.md")))
    return 0 if passed else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
