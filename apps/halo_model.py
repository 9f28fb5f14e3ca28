#!/usr/bin/python3
"""The halo model of docs/distributed.md: remote ghosts per rank and the messages and bytes
of one right-hand side, for parts that are boxes of a uniform lattice.

  halo(a) = prod_d (a_d + 2 w) - prod_d a_d      (a part with neighbour parts on every side)
  w = floor(E / dx), E = (1 + skin) * support * h_over_dx * dx   (the planes within reach)

usage: halo_model.py [--exchanges X] [--bytes B] [--latency S] [--bandwidth BPS] [--cost S]
  X: halo exchanges per right-hand side, B: bytes sent per remote ghost per right-hand side
  (both from `pecm run` on ranks), cost: compute seconds per particle and right-hand side."""
import argparse
import math


def halo(parts, w):
    inner = math.prod(parts)
    return math.prod(a + 2 * w for a in parts) - inner


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--skin", type=float, default=0.25)
    p.add_argument("--support", type=float, default=2.0)
    p.add_argument("--eta", type=float, default=1.5)
    p.add_argument("--exchanges", type=float, default=12.0)
    p.add_argument("--bytes", type=float, default=110.0)
    p.add_argument("--latency", type=float, default=2e-6)
    p.add_argument("--bandwidth", type=float, default=1e10)
    p.add_argument("--cost", type=float, default=4.4e-6)
    a = p.parse_args()
    w = math.floor((1 + a.skin) * a.support * a.eta + 1e-12)
    print(f"reach E = {(1 + a.skin) * a.support * a.eta:.2f} dx: w = {w} lattice planes")
    print("| particles per rank | halo per rank | halo fraction | messages per exchange |"
          " comm per rhs [ms] | compute per rhs [ms] | comm / compute |")
    print("|---|---|---|---|---|---|---|")
    for n in (1e3, 1e4, 1e5, 1e6, 1e7):
        side = n ** (1.0 / 3.0)
        h = halo((side, side, side), w)
        comm = a.exchanges * 26 * a.latency + a.bytes * h / a.bandwidth
        compute = n * a.cost
        print(f"| {n:.0e} | {h:,.0f} | {h / n:.2f} | 26 | {1e3 * comm:.3f} | "
              f"{1e3 * compute:.1f} | {comm / compute:.2e} |")


if __name__ == "__main__":
    main()
