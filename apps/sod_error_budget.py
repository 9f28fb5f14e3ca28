#!/usr/bin/python3
"""Where sod-1d's error sits: the share of sum |rho_i - rho_exact(x_i)| over the metric window
[0.5, 1.5] that each part of the wave pattern holds, in the last snapshot of each run.

usage: sod_error_budget.py EXACT.csv RUN.h5 [RUN.h5 ...]
EXACT.csv from `pecm exact scenes/bench/sod-1d.toml --t 0.2 --n 20001 --out EXACT.csv`. The parts
are windows of +-0.01 about the exact waves at t = 0.2 (rarefaction head 0.7634, tail 0.9859,
contact 1.1855, shock 1.3504; scenes/bench/sod-1d.toml's header), as docs/benchmarks.md's table
"Where sod-1d's error sits" gives them.
"""
import sys

import h5py
import numpy as np

PARTS = [
    ("ahead of and at the rarefaction head", 0.5, 0.7734),
    ("the fan", 0.7734, 0.9759),
    ("the fan's tail and the left star state", 0.9759, 1.1755),
    ("the contact", 1.1755, 1.1955),
    ("the right star state", 1.1955, 1.3404),
    ("the shock", 1.3404, 1.3604),
    ("beyond the shock", 1.3604, 1.5),
]


def main(argv):
    if len(argv) < 3 or argv[1] in ("-h", "--help"):
        print(__doc__)
        return 0 if len(argv) > 1 and argv[1] in ("-h", "--help") else 2
    exact = np.loadtxt(argv[1], delimiter=",", skiprows=1)
    for path in argv[2:]:
        with h5py.File(path, "r") as f:
            snaps = f["snapshots"]
            g = snaps[sorted(snaps.keys())[-1]]
            x = g["x"][:, 0]
            rho = g["rho"][:]
            t = g.attrs["time"]
        inside = (x >= 0.5) & (x <= 1.5)
        x, rho = x[inside], rho[inside]
        err = np.abs(rho - np.interp(x, exact[:, 0], exact[:, 1]))
        print(f"{path}: t = {t:g}, mean_rho {err.mean():.4e} over {len(x)} particles")
        for name, lo, hi in PARTS:
            part = (x >= lo) & (x < hi)
            print(f"  {name:40s} {100.0 * err[part].sum() / err.sum():5.1f} %  ({part.sum()} particles)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
