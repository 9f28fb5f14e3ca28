#!/usr/bin/python3
"""Figure of a `pecm compare` run: rho, u, p, e against x at the final time, the exact
solution as a line and each method that completed as thin lines with markers, with a second
row zoomed on the interface region (10 % of the domain's half width about the largest jump of
the exact density, or about the centre if it has none).

usage: plot_compare.py DIR/<scene>-compare.csv  ->  DIR/<scene>-compare.png
Reads DIR/<scene>-<method>.h5 (last snapshot) and DIR/<scene>-exact.csv next to the CSV.
"""
import csv
import os
import sys
import tomllib

from script_usage import check_usage

check_usage(__doc__, 1)

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

FIELDS = [("rho", "density [kg/m$^3$]"), ("u", "velocity [m/s]"), ("p", "pressure [Pa]"),
          ("e", "specific energy [J/kg]")]


def last_snapshot(path):
    with h5py.File(path, "r") as f:
        names = sorted(f["snapshots"].keys())
        s = f["snapshots"][names[-1]]
        x = s["x"][:, 0]
        # The domain's particles only: a buffer's (region 1) continue the outer states beyond
        # the domain and would stretch the axes.
        keep = s["region"][:] == 0 if "region" in s else np.ones(len(x), dtype=bool)
        order = np.argsort(x)
        order = order[keep[order]]
        data = {"x": x[order], "rho": s["rho"][:][order], "u": s["v"][:, 0][order],
                "p": s["p"][:][order], "e": s["e"][:][order]}
        return float(s.attrs["time"]), data


def figure_title(directory, stem, rows):
    """The scene, its final time and resolution, the methods and the overrides."""
    methods = [r["method"] for r in rows]
    time, dx = None, None
    for m in methods:
        path = os.path.join(directory, stem + "-" + m + ".h5")
        if not os.path.exists(path):
            continue
        with h5py.File(path, "r") as f:
            names = sorted(f["snapshots"].keys())
            time = float(f["snapshots"][names[-1]].attrs["time"]) if names else None
            effective = f.attrs.get("scene_effective", "")
            if isinstance(effective, bytes):
                effective = effective.decode()
            if effective:
                dx = tomllib.loads(effective).get("discretization", {}).get("dx")
        break
    title = stem
    if time is not None:
        title += " at t = %.4g s" % time
    if dx is not None:
        title += ", dx = %.4g m" % dx
    title += "; " + ", ".join(methods)
    overrides = rows[0].get("overrides", "") if rows else ""
    if overrides:
        title += "\n" + overrides
    return title


def main():
    table = sys.argv[1]
    directory = os.path.dirname(os.path.abspath(table))
    stem = os.path.basename(table)[: -len("-compare.csv")]
    with open(table) as f:
        rows = list(csv.DictReader(f))
    exact_path = os.path.join(directory, stem + "-exact.csv")
    exact = np.genfromtxt(exact_path, delimiter=",", names=True) if os.path.exists(exact_path) else None

    fig, axes = plt.subplots(2, 4, figsize=(17, 7.5))
    lo, hi = (exact["x"][0], exact["x"][-1]) if exact is not None else (-1.0, 1.0)
    centre, width = 0.5 * (lo + hi), 0.1 * 0.5 * (hi - lo)
    if exact is not None:  # zoom on the largest jump of the exact density (the contact), if any
        jumps = np.abs(np.diff(exact["rho"]))
        if jumps.max() > 0.1 * np.ptp(exact["rho"]):
            centre = exact["x"][np.argmax(jumps)]
    stopped = []
    window = {q: [] for q, _ in FIELDS}  # values inside the zoom window, for its y range

    def keep(q, x, y):
        inside = (x >= centre - width) & (x <= centre + width)
        window[q].extend(y[inside].tolist())

    for row in rows:
        h5 = os.path.join(directory, stem + "-" + row["method"] + ".h5")
        if row["status"] != "completed" or not os.path.exists(h5):
            stopped.append(row["method"])
            continue
        t, d = last_snapshot(h5)
        for k, (q, _) in enumerate(FIELDS):
            keep(q, d["x"], d[q])
            for ax in (axes[0, k], axes[1, k]):
                ax.plot(d["x"], d[q], ".-", lw=0.6, ms=2.0, label=row["method"])
    for k, (q, label) in enumerate(FIELDS):
        for ax in (axes[0, k], axes[1, k]):
            if exact is not None:
                ax.plot(exact["x"], exact[q], "k-", lw=1.2, label="exact")
                keep(q, exact["x"], exact[q]) if ax is axes[1, k] else None
            ax.set_xlabel("x [m]")
            ax.set_ylabel(label)
            ax.grid(alpha=0.3)
        axes[0, k].set_xlim(lo, hi)
        axes[1, k].set_xlim(centre - width, centre + width)
        if window[q]:
            a, b = min(window[q]), max(window[q])
            pad = 0.05 * (b - a) if b > a else 1.0
            axes[1, k].set_ylim(a - pad, b + pad)
        axes[1, k].set_title("interface region", fontsize=9)
    axes[0, 0].legend(fontsize=8)
    title = figure_title(directory, stem, rows)
    if stopped:
        title += "; stopped before t_end, not shown: " + ", ".join(stopped)
    fig.suptitle(title)
    fig.tight_layout()
    out = os.path.join(directory, stem + "-compare.png")
    fig.savefig(out, dpi=80)
    print("  wrote " + out)


if __name__ == "__main__":
    main()
