#!/usr/bin/python3
"""Do particles cross in a 1D run? For each HDF5 file: the smallest distance, over all
snapshots, between particles adjacent by id (ids are assigned in x order at t = 0, so a
negative value means two particles passed each other).

usage: particle_order.py FILE.h5 [FILE.h5 ...]
"""
import sys

from script_usage import check_usage

check_usage(__doc__, 1)

import h5py
import numpy as np

for path in sys.argv[1:]:
    with h5py.File(path, "r") as f:
        smallest = np.inf
        for name in f["snapshots"]:
            s = f["snapshots"][name]
            order = np.argsort(s["id"][:])
            smallest = min(smallest, float(np.diff(s["x"][:, 0][order]).min()))
    print("%s: smallest spacing in id order %.3e m%s" % (path, smallest, " (crossed)" if smallest < 0 else ""))
