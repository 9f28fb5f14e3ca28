#!/usr/bin/python3
"""Particles of a 2D run coloured by a field, one panel per snapshot.

usage: plot_particles.py RUN.h5 [--field matter|rho|p|e|v|h] [--snapshots all|last|spread|0,3,5]
                         [--out FIG.png] [--mirror-y] [--title TEXT]
Writes FIG.png (default: RUN-FIELD.png next to the file). `matter` colours by material (its
names from /matters); the other fields use a colour scale shared by the panels (v: speed).
--mirror-y also draws the mirror image across y = 0 (a scene whose y = 0 wall is a symmetry
plane). Reads the output format of docs/output-format.md.
"""
import argparse
import os

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

COLOURS = ["#3b6fb6", "#d9822b", "#4c9a2a", "#a23b72", "#7f7f7f", "#c4a000"]
# The colour bar's label of each field, with its SI unit (docs/output-format.md).
LABELS = {"rho": "density rho [kg/m^3]", "p": "pressure p [Pa]", "e": "specific energy e [J/kg]",
          "v": "speed |v| [m/s]", "h": "smoothing length h [m]"}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("file")
    ap.add_argument("--field", default="matter")
    ap.add_argument("--snapshots", default="all")
    ap.add_argument("--out")
    ap.add_argument("--mirror-y", action="store_true")
    ap.add_argument("--title", default="")
    a = ap.parse_args()
    with h5py.File(a.file, "r") as f:
        if int(f.attrs.get("dimension", 0)) != 2:
            raise SystemExit(f"{a.file}: plot_particles.py draws 2D runs (dimension = "
                             f"{f.attrs.get('dimension')})")
        names = sorted(f["snapshots"].keys())
        if a.snapshots == "last":
            names = names[-1:]
        elif a.snapshots == "spread":  # the first, the middle and the last
            names = [names[k] for k in sorted({0, len(names) // 2, len(names) - 1})]
        elif a.snapshots != "all":
            try:
                names = [names[int(k)] for k in a.snapshots.split(",")]
            except (ValueError, IndexError):
                raise SystemExit(f"{a.file}: --snapshots {a.snapshots}: the file has snapshots "
                                 f"0 to {len(names) - 1}")
        matters = {}
        if "matters" in f:
            for key in f["matters"]:
                g = f["matters"][key]
                matters[int(g.attrs.get("id", len(matters)))] = key
        snaps = []
        for n in names:
            s = f["snapshots"][n]
            x = s["x"][:]
            if a.field == "matter":
                q = s["matter"][:]
            elif a.field == "v":
                q = np.linalg.norm(s["v"][:], axis=1)
            else:
                q = s[a.field][:]
            snaps.append((float(s.attrs["time"]), x, q))
    if a.field != "matter":
        lo = min(float(np.min(q)) for _, _, q in snaps)
        hi = max(float(np.max(q)) for _, _, q in snaps)
    xs = np.concatenate([x[:, 0] for _, x, _ in snaps])
    ys = np.concatenate([x[:, 1] for _, x, _ in snaps])
    ylo = -ys.max() if a.mirror_y else ys.min()
    aspect = (ys.max() - ylo) / max(xs.max() - xs.min(), 1e-300)
    cols = min(len(snaps), 3 if aspect < 1.5 else 4)
    rows = (len(snaps) + cols - 1) // cols
    width = 3.6
    fig, axes = plt.subplots(rows, cols, squeeze=False, constrained_layout=True,
                             figsize=(width * cols + (1.0 if a.field != "matter" else 0.0),
                                      (min(max(width * aspect, 2.0), 7.0) + 0.5) * rows))
    n = max(len(x) for _, x, _ in snaps)
    size = max(0.3, min(8.0, 2.0e4 / n))
    for k, (t, x, q) in enumerate(snaps):
        ax = axes[k // cols][k % cols]
        ys_k = [x[:, 1], -x[:, 1]] if a.mirror_y else [x[:, 1]]
        for y in ys_k:
            if a.field == "matter":
                for m in np.unique(q):
                    sel = q == m
                    ax.scatter(x[sel, 0], y[sel], s=size, c=COLOURS[int(m) % len(COLOURS)],
                               linewidths=0, label=matters.get(int(m), str(m)) if y is ys_k[0] else None)
            else:
                sc = ax.scatter(x[:, 0], y, s=size, c=q, vmin=lo, vmax=hi, cmap="viridis",
                                linewidths=0)
        ax.set_title(f"t = {t:.3g} s")
        ax.set_xlim(xs.min(), xs.max())
        ax.set_ylim(ylo, ys.max())
        ax.set_aspect("equal")
        ax.tick_params(labelsize=7)
        ax.set_xlabel("x [m]", fontsize=8)
        ax.set_ylabel("y [m]", fontsize=8)
        if k == 0 and a.field == "matter":
            ax.legend(loc="upper right", fontsize=7, markerscale=4)
    for k in range(len(snaps), rows * cols):
        axes[k // cols][k % cols].axis("off")
    if a.field != "matter":
        fig.colorbar(sc, ax=axes.ravel().tolist(), shrink=0.8, label=LABELS.get(a.field, a.field))
    if a.title:
        fig.suptitle(a.title)
    out = a.out or os.path.splitext(a.file)[0] + f"-{a.field}.png"
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
