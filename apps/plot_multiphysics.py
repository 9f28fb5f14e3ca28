#!/usr/bin/python3
"""Figures and numbers of the coupled scenes of docs/multiphysics.md, from `pecm compare` runs:

  explosive-plate: pressure and velocity against x at t_end for each method that finished, and
      the plate's speed (momentum / mass of matter 'metal') against time, with Gurney's
      open-faced sandwich speed for the scene's charge and plate;
  beam-ablation: pressure and specific energy against x at the end of the pulse (1 us) and at
      t_end, and the position of the metal's front face against time.

usage: plot_multiphysics.py DIR SCENE   (DIR/SCENE-<method>.h5 from `pecm compare`)
       -> DIR/SCENE.png, and a Markdown table on stdout.
"""
import glob
import os
import sys

from script_usage import check_usage

check_usage(__doc__, 2)

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

METHODS = ["sph", "rkpm", "cspm", "msph", "pecm", "crksph"]


def matter_ids(f):
    return {name: int(g.attrs["id"]) for name, g in f["matters"].items()}


def snapshots(f):
    for name in sorted(f["snapshots"].keys()):
        s = f["snapshots"][name]
        x = s["x"][:, 0]
        order = np.argsort(x)
        yield float(s.attrs["time"]), {
            "x": x[order], "u": s["v"][:, 0][order], "p": s["p"][:][order],
            "e": s["e"][:][order], "m": s["m"][:][order], "matter": s["matter"][:][order]}


def gurney_open_sandwich(sqrt2e, plate, charge):
    """Gurney's open-faced sandwich: V / sqrt(2E) = [((1 + 2r)^3 + 1) / (6 (1 + r)) + r]^-1/2."""
    r = plate / charge
    return sqrt2e * (((1 + 2 * r) ** 3 + 1) / (6 * (1 + r)) + r) ** -0.5


def main():
    directory, scene = sys.argv[1], sys.argv[2]
    runs = {}
    for method in METHODS:
        path = os.path.join(directory, f"{scene}-{method}.h5")
        if not os.path.exists(path):
            continue
        with h5py.File(path, "r") as f:
            status = f.attrs["status"]
            status = status.decode() if isinstance(status, bytes) else str(status)
            runs[method] = (status, matter_ids(f), list(snapshots(f)))
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.2))
    print(f"| method | status | {'plate speed at t_end [m/s]' if scene == 'explosive-plate' else 'metal front at t_end [mm]'} |")
    print("|---|---|---|")
    for method, (status, ids, snaps) in runs.items():
        t_end, last = snaps[-1]
        label = method if status == "complete" else f"{method} (stopped at {t_end:.3g} s)"
        if scene == "explosive-plate":
            metal = ids["metal"]
            times, speed = [], []
            for t, s in snaps:
                k = s["matter"] == metal
                times.append(t * 1e6)
                speed.append(np.sum(s["m"][k] * s["u"][k]) / np.sum(s["m"][k]))
            axes[0].plot(last["x"], last["p"] * 1e-9, ".-", ms=2, lw=0.7, label=label)
            axes[1].plot(last["x"], last["u"], ".-", ms=2, lw=0.7, label=label)
            axes[2].plot(times, speed, "o-", ms=3, lw=1, label=label)
            print(f"| {method} | {status} | {speed[-1]:.0f} |")
        else:
            metal = ids["aluminium"]
            pulse = min(snaps, key=lambda ts: abs(ts[0] - 1e-6))[1]
            times, face = [], []
            for t, s in snaps:
                times.append(t * 1e6)
                face.append(np.max(s["x"][s["matter"] == metal]) * 1e3)
            axes[0].plot(pulse["x"] * 1e3, pulse["p"] * 1e-9, ".-", ms=2, lw=0.7, label=label)
            axes[1].plot(last["x"] * 1e3, last["e"] * 1e-6, ".-", ms=2, lw=0.7, label=label)
            axes[2].plot(times, face, "o-", ms=3, lw=1, label=label)
            print(f"| {method} | {status} | {face[-1]:.3f} |")
    if scene == "explosive-plate":
        charge, plate = 1630.0 * 0.05, 15750.0 * 0.01
        v = gurney_open_sandwich(2440.0, plate, charge)
        axes[2].axhline(v, color="k", ls="--", lw=0.8, label=f"Gurney {v:.0f} m/s")
        titles = [("x [m]", "p [GPa] at t_end"), ("x [m]", "u [m/s] at t_end"),
                  ("t [us]", "plate speed [m/s]")]
    else:
        titles = [("x [mm]", "p [GPa] at 1 us (end of pulse)"), ("x [mm]", "e [MJ/kg] at t_end"),
                  ("t [us]", "metal front face x [mm]")]
    for ax, (xl, yl) in zip(axes, titles):
        ax.set_xlabel(xl)
        ax.set_ylabel(yl)
        ax.grid(alpha=0.3)
    axes[2].legend(fontsize=7)
    fig.suptitle(scene)
    fig.tight_layout()
    out = os.path.join(directory, f"{scene}.png")
    fig.savefig(out, dpi=110)
    print(f"\nwrote {out}", file=sys.stderr)


if __name__ == "__main__":
    main()
