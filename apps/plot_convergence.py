#!/usr/bin/python3
"""Convergence of L1 rho with resolution from `make convergence`: reads
DIR/<scene>-<dx>/<stem>-compare.csv, writes DIR/convergence.md (L1 rho per method and
resolution, and the observed order: the least-squares slope of log L1 against log dx over the
runs that completed) and DIR/convergence.png (log-log, one panel per scene).

usage: plot_convergence.py DIR
"""
import csv
import glob
import math
import os
import sys

from script_usage import check_usage

check_usage(__doc__, 1)

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def collect(directory):
    data = {}  # scene -> method -> [(dx, L1 rho)]
    for path in sorted(glob.glob(os.path.join(directory, "*-*", "*-compare.csv"))):
        run = os.path.basename(os.path.dirname(path))
        scene, dx = run.split("-", 1)
        with open(path) as f:
            for row in csv.DictReader(f):
                l1 = float(row["L1_rho"]) if row["status"] == "completed" and row["L1_rho"] else math.nan
                data.setdefault(scene, {}).setdefault(row["method"], []).append((float(dx), l1))
    return data


def order(points):
    ok = [(dx, e) for dx, e in points if math.isfinite(e) and e > 0]
    if len(ok) < 2:
        return math.nan
    x = np.log([p[0] for p in ok])
    y = np.log([p[1] for p in ok])
    return float(np.polyfit(x, y, 1)[0])


def main():
    directory = sys.argv[1]
    data = collect(directory)
    lines = []
    fig, axes = plt.subplots(1, len(data), figsize=(6.5 * len(data), 5), squeeze=False)
    for ax, (scene, methods) in zip(axes[0], sorted(data.items())):
        dxs = sorted({dx for pts in methods.values() for dx, _ in pts}, reverse=True)
        lines.append("### %s: L1 rho against dx\n" % scene)
        lines.append("| method | " + " | ".join("dx = %g" % d for d in dxs) + " | observed order |")
        lines.append("|---" * (len(dxs) + 2) + "|")
        for method, pts in sorted(methods.items()):
            by = dict(pts)
            cells = ["not run" if d not in by else ("%.3g" % by[d] if math.isfinite(by[d]) else "stopped")
                     for d in dxs]
            p = order(pts)
            lines.append("| %s | %s | %s |" % (method, " | ".join(cells), "%.2f" % p if math.isfinite(p) else "-"))
            ok = sorted((d, e) for d, e in pts if math.isfinite(e))
            if ok:
                ax.loglog([d for d, _ in ok], [e for _, e in ok], "o-", label="%s (%.2f)" % (method, p))
        lines.append("")
        ax.set_xlabel("dx [m]")
        ax.set_ylabel("L1 rho [kg/m$^3$]")
        ax.set_title(scene + " (observed order)")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "convergence.png"), dpi=80)
    with open(os.path.join(directory, "convergence.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("wrote %s/convergence.md and convergence.png" % directory)


if __name__ == "__main__":
    main()
