#!/usr/bin/python3
"""Work-precision figure and tables of `pecm bench`: reads DIR/<scene>-bench.csv, writes
DIR/<scene>-bench.png (error against median wall time, log-log, one line per method and
integrator; mean_rho where the scene reports it, else L1 rho) and DIR/<scene>-bench.md (the
rows and, for sod-1d, the first rung of each method and integrator that reaches each target
error in TARGETS, with its time; for Noh and Sedov, whose rows carry the shock radius, the
particle updates, shock radius error, peak density and energy drift, and the time to each
shock radius error in SHOCK_TARGETS). A table of several rank counts (pecm bench --ranks) has one
line per rank count and a strong-scaling table: each rung's median wall time on each count, the
speed-up over the first count and the parallel efficiency.

usage: plot_bench.py DIR/<scene>-bench.csv
"""
import csv
import math
import os
import sys

from script_usage import check_usage

check_usage(__doc__, 1)

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

TARGETS = [2.3e-3, 6.1e-4, 2.3e-4]  # the peers' mean_rho on sod-1d (docs/benchmarks.md)
SHOCK_TARGETS = [0.08, 0.04, 0.02]  # |shock radius error|; 4 %: issue 24's 3D Sedov target


def number(text):
    return float(text) if text not in ("", None) else math.nan


def main(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return
    metric = "mean_rho" if any(r["mean_rho"] for r in rows) else "L1_rho"
    radial = any(r.get("shock_radius_err") for r in rows)
    scaled = len({r.get("ranks") or "1" for r in rows}) > 1
    lines = {}
    for r in rows:
        if r["status"] != "completed":
            continue
        integrator = r["integrator"] + (f", {r['ranks']} ranks" if scaled else "")
        lines.setdefault((r["method"], integrator), []).append(
            (number(r["wall_median_s"]), number(r[metric]), r))
    stem = os.path.splitext(path)[0]
    fig, ax = plt.subplots(figsize=(7, 5))
    variants = rows[0]["ladder_key"] == "variant"  # named override sets: points, not a line
    for (method, integrator), points in sorted(lines.items()):
        points.sort(key=lambda p: p[0])
        ax.loglog([p[0] for p in points], [p[1] for p in points], "o" if variants else "o-",
                  label=f"{method}, {integrator}")
        if variants:
            for wall, error, r in points:
                ax.annotate(r["ladder_value"], (wall, error), fontsize=7)
    if metric == "mean_rho":
        for t in TARGETS:
            ax.axhline(t, color="grey", lw=0.6, ls=":")
    ax.set_xlabel("wall time per run [s] (median, whole process)")
    ax.set_ylabel(metric)
    ax.set_title(os.path.basename(stem))
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(stem + ".png", dpi=110)
    print(f"  wrote {stem}.png")

    if radial:
        write_radial(stem, rows, lines)
        if scaled:
            write_scaling(stem, rows)
        print(f"  wrote {stem}.md")
        return
    with open(stem + ".md", "w") as out:
        out.write(f"| method | integrator | {rows[0]['ladder_key'] or 'rung'} | particles | steps | "
                  f"rhs evals | wall median [s] | peak RSS [MB] | L1 rho | mean_rho |\n")
        out.write("|---|---|---|---|---|---|---|---|---|---|\n")
        for r in rows:
            if r["status"] != "completed":
                out.write(f"| {r['method']} | {r['integrator']} | {r['ladder_value']} | "
                          f"stopped: {r['message']} | | | | | | |\n")
                continue
            out.write(f"| {r['method']} | {r['integrator']} | {r['ladder_value']} | "
                      f"{r['particles']} | {r['steps']} | {r['rhs_evals']} | "
                      f"{number(r['wall_median_s']):.4g} | {number(r['peak_rss_mb']):.1f} | "
                      f"{number(r['L1_rho']):.3e} | {number(r['mean_rho']):.3e} |\n")
        if os.path.basename(stem).startswith("sod-1d"):  # the peers' targets are sod-1d's
            out.write("\nTime to reach mean_rho <= target (first rung that does; '-': none):\n\n")
            out.write("| method | integrator | " + " | ".join(f"<= {t:g}" for t in TARGETS) + " |\n")
            out.write("|---|---|" + "---|" * len(TARGETS) + "\n")
            for (method, integrator), points in sorted(lines.items()):
                cells = []
                for t in TARGETS:
                    hit = [p for p in sorted(points, key=lambda p: p[0]) if p[1] <= t]
                    cells.append(f"{hit[0][0]:.3g} s ({hit[0][2]['ladder_value']})" if hit else "-")
                out.write(f"| {method} | {integrator} | " + " | ".join(cells) + " |\n")
    if scaled:
        write_scaling(stem, rows)
    print(f"  wrote {stem}.md")


def write_scaling(stem, rows):
    """Strong scaling: each rung's median wall time per rank count, against the first count."""
    with open(stem + ".md", "a") as out:
        out.write("\nStrong scaling (the same rung on each rank count; speed-up and efficiency "
                  "against the first count's median):\n\n")
        out.write(f"| method | integrator | {rows[0]['ladder_key'] or 'rung'} | particles | ranks | "
                  "wall median [s] | speed-up | efficiency |\n")
        out.write("|---|---|---|---|---|---|---|---|\n")
        first = {}
        for r in rows:
            key = (r["method"], r["integrator"], r["ladder_value"])
            if r["status"] != "completed":
                out.write(f"| {key[0]} | {key[1]} | {key[2]} | | {r['ranks']} | "
                          f"stopped: {r['message']} | | |\n")
                continue
            wall, ranks = number(r["wall_median_s"]), int(r["ranks"])
            base = first.setdefault(key, (wall, ranks))
            speedup = base[0] / wall
            out.write(f"| {key[0]} | {key[1]} | {key[2]} | {r['particles']} | {ranks} | "
                      f"{wall:.4g} | {speedup:.2f} | {speedup * base[1] / ranks:.2f} |\n")


def write_radial(stem, rows, lines):
    """The table of a Noh or Sedov ladder, and the time to each shock radius error."""
    with open(stem + ".md", "w") as out:
        out.write(f"| method | integrator | {rows[0]['ladder_key'] or 'rung'} | particles | "
                  f"rhs evals | particle updates | wall median [s] | updates per s | L1 rho | "
                  f"shock radius | peak rho | dE_rel |\n")
        out.write("|---|---|---|---|---|---|---|---|---|---|---|---|\n")
        for r in rows:
            if r["status"] != "completed":
                out.write(f"| {r['method']} | {r['integrator']} | {r['ladder_value']} | "
                          f"stopped: {r['message']} |" + " |" * 8 + "\n")
                continue
            wall, updates = number(r["wall_median_s"]), number(r["updates"])
            out.write(f"| {r['method']} | {r['integrator']} | {r['ladder_value']} | "
                      f"{r['particles']} | {r['rhs_evals']} | {updates:.3g} | {wall:.3g} | "
                      f"{updates / wall:.3g} | {number(r['L1_rho']):.3e} | "
                      f"{percent(number(r['shock_radius_err']))} | "
                      f"{number(r['peak_rho']):.3g} | {number(r['dE_rel']):.2e} |\n")
        out.write("\nTime to reach |shock radius error| <= target (first rung that does, by time; "
                  "'-': none):\n\n")
        out.write("| method | integrator | " + " | ".join(f"<= {100 * t:g} %" for t in SHOCK_TARGETS)
                  + " |\n")
        out.write("|---|---|" + "---|" * len(SHOCK_TARGETS) + "\n")
        for (method, integrator), points in sorted(lines.items()):
            cells = []
            for t in SHOCK_TARGETS:
                hit = [p for p in sorted(points, key=lambda p: p[0])
                       if abs(number(p[2]["shock_radius_err"])) <= t]
                cells.append(f"{hit[0][0]:.3g} s ({hit[0][2]['ladder_value'] or 'the scene'})"
                             if hit else "-")
            out.write(f"| {method} | {integrator} | " + " | ".join(cells) + " |\n")


def percent(value):
    return "-" if math.isnan(value) else f"{100 * value:+.2f} %"


if __name__ == "__main__":
    main(sys.argv[1])
