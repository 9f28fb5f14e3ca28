#!/usr/bin/python3
"""Fields of one 1D run against x: density, velocity, pressure and specific energy of a
snapshot, each matter in its colour, a buffer's particles (region 1) in grey, and the exact
solution if given (pecm exact SCENE --t T --out EXACT.csv).

usage: plot_run_1d.py RUN.h5 [--snapshot last|N] [--exact EXACT.csv] [--out FIG.png]
Writes FIG.png (default: RUN-1d.png next to the file); the title names the scene, the time,
dx and the method (docs/output-format.md).
"""
import argparse
import os
import tomllib

from script_usage import check_usage

check_usage(__doc__, 1)

import h5py  # noqa: E402
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

COLOURS = ["#3b6fb6", "#d9822b", "#4c9a2a", "#a23b72", "#7f7f7f", "#c4a000"]
FIELDS = [("rho", "density rho [kg/m$^3$]"), ("u", "velocity u [m/s]"),
          ("p", "pressure p [Pa]"), ("e", "specific energy e [J/kg]")]


def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("file")
    ap.add_argument("--snapshot", default="last")
    ap.add_argument("--exact")
    ap.add_argument("--out")
    a = ap.parse_args()
    with h5py.File(a.file, "r") as f:
        if int(f.attrs["dimension"]) != 1:
            raise SystemExit("plot_run_1d.py: %s is a %dD run (apps/plot_particles.py draws 2D)"
                             % (a.file, int(f.attrs["dimension"])))
        names = sorted(f["snapshots"].keys())
        name = names[-1] if a.snapshot == "last" else names[int(a.snapshot)]
        s = f["snapshots"][name]
        x = s["x"][:, 0]
        data = {"rho": s["rho"][:], "u": s["v"][:, 0], "p": s["p"][:], "e": s["e"][:]}
        matter = s["matter"][:]
        region = s["region"][:] if "region" in s else np.zeros(len(x), dtype=int)
        time = float(s.attrs["time"])
        matters = {int(g.attrs["id"]): n for n, g in f["matters"].items()}
        method = text(f.attrs["method"])
        effective = text(f.attrs.get("scene_effective", ""))
        scene = os.path.splitext(os.path.basename(text(f.attrs.get("scene_file", a.file))))[0]
    dx = tomllib.loads(effective).get("discretization", {}).get("dx") if effective else None
    exact = np.genfromtxt(a.exact, delimiter=",", names=True) if a.exact else None
    fig, axes = plt.subplots(1, 4, figsize=(17, 4))
    order = np.argsort(x)
    for k, (q, label) in enumerate(FIELDS):
        ax = axes[k]
        y = data[q]
        for mid, mname in sorted(matters.items()):
            pick = order[(matter[order] == mid) & (region[order] == 0)]
            ax.plot(x[pick], y[pick], ".", ms=2.5, color=COLOURS[mid % len(COLOURS)], label=mname)
        buffer = order[region[order] == 1]
        if len(buffer):
            ax.plot(x[buffer], y[buffer], ".", ms=2.0, color="0.7", label="buffer")
        if exact is not None:
            ax.plot(exact["x"], exact[q], "k-", lw=1.0, label="exact")
        ax.set_xlabel("x [m]")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    title = "%s at t = %.4g s" % (scene, time)
    if dx is not None:
        title += ", dx = %.4g m" % dx
    fig.suptitle(title + "; " + method)
    fig.tight_layout()
    out = a.out or os.path.splitext(a.file)[0] + "-1d.png"
    fig.savefig(out, dpi=80)
    print("  wrote " + out)


if __name__ == "__main__":
    main()
