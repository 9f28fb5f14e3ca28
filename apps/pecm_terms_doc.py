#!/usr/bin/python3
"""PECM term by term (`make pecm-terms`): reads DIR/<variant>/<scene>-<dx>.log, the `pecm run`
logs of each reading or switched-off factor on Sod's ladder and ex4, and writes the tables into
the <!-- pecm-terms:sod --> and <!-- pecm-terms:ex4 --> blocks of DOC (docs/methods.md) and
into DIR/pecm-terms.md. The order is the least-squares slope of log L1 rho against log dx over
the completed rungs of N = 200 to 3200.

usage: pecm_terms_doc.py DIR DOC
"""
import glob
import math
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from doc_blocks import fill_blocks  # noqa: E402

# The variants in the order of the table, with what each changes (Makefile: PECM_TERMS).
VARIANTS = [
    ("literal", "the paper's equations (pecm-literal)"),
    ("no-phi", "velocity adjustment off (delta = 0)"),
    ("no-heat", "heat flux off (g1 = g2 = 0)"),
    ("no-phi-no-heat", "both off"),
    ("no-viscosity", "viscous pressure off (alpha = beta = 0)"),
    ("difference", "pressure p_j - p_i in momentum"),
    ("difference-no-phi-no-heat", "p_j - p_i, Phi and H off"),
    ("full-gradient", "grad W^PECM with the coefficients differentiated"),
    ("order-1", "reproducing kernels of order 1"),
    ("viscous-work-kernel", "viscous work on grad W"),
    ("heat-rkpm", "heat flux on grad W^RKPM (as printed)"),
    ("riemann", "acoustic Riemann pair state for Pi and Phi"),
    ("compatible", "antisymmetric momentum, compatible energy"),
    ("compatible-full", "the same, full gradient"),
    ("compatible-order-1", "the same, order 1"),
    ("compatible-order-1-full", "the same, order 1, full gradient"),
    ("compatible-within-no-g1", "compatible, full gradient within a matter, H only in compression (g1 = 0)"),
    ("compatible-within-no-g1-weighted", "the same, energy-weighted work split"),
    ("compatible-within-no-g1-no-phi-weighted", "the same, Phi off (delta = 0)"),
    ("per-step", "the corrections once per step, kept through its stages"),
    ("default", "pecm's default: compatible, full within, Phi on approach, H in convergence"),
    ("default-phi-always", "the default, Phi on every pair"),
    ("default-phi-interface", "the default, Phi between two matters only"),
    ("default-no-phi", "the default, Phi off (delta = 0)"),
    ("default-limited", "the default, viscosity from the limited reconstruction"),
    ("default-heat-approach", "the default, H (g1 and g2) on approaching pairs only"),
    ("default-per-step", "the default, corrections once per step"),
    ("sph", "reference: sph"),
    ("crksph", "reference: crksph"),
]


def parse(path):
    """The result line's key=value pairs, or {'status': reason} for a run that stopped."""
    with open(path) as f:
        text = f.read()
    for line in text.splitlines():
        if line.startswith("result:"):
            values = dict(re.findall(r"(\w+)=(\S+)", line))
            values["status"] = "completed"
            return values
    stopped = re.search(r"t = ([0-9.eE+-]+)", text)
    return {"status": "stopped" + (f" at t = {float(stopped.group(1)):.3g}" if stopped else "")}


def runs(directory, variant, scene):
    out = {}
    for path in glob.glob(os.path.join(directory, variant, f"{scene}-*.log")):
        dx = float(os.path.basename(path)[len(scene) + 1 : -len(".log")])
        out[dx] = parse(path)
    return out


def value(run, key):
    try:
        return float(run[key]) if run.get("status") == "completed" else math.nan
    except (KeyError, ValueError):
        return math.nan


def order(points):
    ok = [(dx, e) for dx, e in points if math.isfinite(e) and e > 0]
    if len(ok) < 2:
        return math.nan
    return float(np.polyfit(np.log([p[0] for p in ok]), np.log([p[1] for p in ok]), 1)[0])


def cell(x, fmt="%.3g"):
    return "-" if not math.isfinite(x) else fmt % x


def sod_table(directory):
    ladder = sorted({dx for v, _ in VARIANTS for dx in runs(directory, v, "sod")}, reverse=True)
    if not ladder:
        return "(no runs: `make pecm-terms`)"
    head = " | ".join(f"N = {round(1.0 / dx)}" for dx in ladder)
    lines = [
        f"| variant | what it changes | L1 rho: {head} | order (200-3200) | dE_rel at the finest |",
        "|---|---|" + "---|" * len(ladder) + "---|---|",
    ]
    for variant, what in VARIANTS:
        r = runs(directory, variant, "sod")
        if not r:
            continue
        l1 = []
        for dx in ladder:
            run = r.get(dx, {"status": "-"})
            e = value(run, "L1_rho")
            l1.append(cell(e, "%.3e") if math.isfinite(e) else run["status"].replace("stopped", "stops"))
        fine = r.get(ladder[-1], {})
        slope = order([(dx, value(r[dx], "L1_rho")) for dx in r if 1.0 / dx >= 199.0])
        lines.append(
            f"| {variant} | {what} | " + " | ".join(l1) + f" | {cell(slope, '%.2f')} | "
            f"{cell(value(fine, 'dE_rel'), '%.2e')} |"
        )
    return "\n".join(lines)


def ex4_table(directory):
    ladder = sorted({dx for v, _ in VARIANTS for dx in runs(directory, v, "ex4")}, reverse=True)
    if not ladder:
        return "(no runs: `make pecm-terms`)"
    lines = [
        "| variant | dx [mm] | L1 rho | gap_max | dE_rel | wall [s] |",
        "|---|---|---|---|---|---|",
    ]
    for variant, _ in VARIANTS:
        r = runs(directory, variant, "ex4")
        for dx in ladder:
            if dx not in r:
                continue
            run = r[dx]
            if run["status"] != "completed":
                lines.append(f"| {variant} | {dx * 1e3:g} | {run['status']} | | | |")
                continue
            lines.append(
                f"| {variant} | {dx * 1e3:g} | {cell(value(run, 'L1_rho'), '%.4g')} | "
                f"{cell(value(run, 'gap_max'), '%.3f')} | {cell(value(run, 'dE_rel'), '%.2e')} | "
                f"{cell(value(run, 'wall_s'), '%.2f')} |"
            )
    return "\n".join(lines)


def main(directory, doc):
    blocks = {"sod": sod_table(directory), "ex4": ex4_table(directory)}
    with open(os.path.join(directory, "pecm-terms.md"), "w") as f:
        f.write("Sod (scenes/sod.toml, t = 0.2):\n\n" + blocks["sod"] + "\n\nex4 (t_end):\n\n")
        f.write(blocks["ex4"] + "\n")
    fill_blocks(doc, "pecm-terms", blocks)
    print(f"wrote {os.path.join(directory, 'pecm-terms.md')} and the tables of {doc}")


if __name__ == "__main__":
    if len(sys.argv) != 3 or sys.argv[1] in ("-h", "--help"):
        print(__doc__)
        sys.exit(0 if len(sys.argv) == 2 else 2)
    main(sys.argv[1], sys.argv[2])
