#!/usr/bin/python3
"""Whether two pecm output files hold the same results, read with h5py: every group, dataset and
attribute of A is in B with the same shape, type and values (bit for bit; NaN equals NaN), and B
has no other object. Prints each difference and exits 1 if there is one, else prints "same" and
exits 0. For example a run on several ranks against the one-rank run (docs/distributed.md).

usage: compare_outputs.py A.h5 B.h5
"""
import sys

from script_usage import check_usage

check_usage(__doc__, 2)

import h5py  # noqa: E402
import numpy as np  # noqa: E402


def same(a, b):
    a, b = np.asarray(a), np.asarray(b)
    if a.shape != b.shape or a.dtype != b.dtype:
        return False
    if a.dtype.kind == "f":
        return np.array_equal(a, b, equal_nan=True)
    return np.array_equal(a, b)


def differences(path_a, path_b):
    out = []
    with h5py.File(path_a, "r") as a, h5py.File(path_b, "r") as b:
        names_a, names_b = [], []
        a.visit(names_a.append)
        b.visit(names_b.append)
        for name in sorted(set(names_a) ^ set(names_b)):
            out.append(f"{name}: only in {path_a if name in names_a else path_b}")
        for name in [""] + sorted(set(names_a) & set(names_b)):
            x, y = (a, b) if name == "" else (a[name], b[name])
            if isinstance(x, h5py.Dataset) != isinstance(y, h5py.Dataset):
                out.append(f"{name}: a dataset in one file, a group in the other")
                continue
            if isinstance(x, h5py.Dataset) and not same(x[()], y[()]):
                out.append(f"{name}: the values differ")
            for key in sorted(set(x.attrs) | set(y.attrs)):
                if key not in x.attrs or key not in y.attrs:
                    out.append(f"{name or '/'} attribute {key}: only in one file")
                elif not same(x.attrs[key], y.attrs[key]):
                    out.append(f"{name or '/'} attribute {key}: the values differ")
    return out


if __name__ == "__main__":
    found = differences(sys.argv[1], sys.argv[2])
    for line in found:
        print(line)
    print("same" if not found else f"{len(found)} differences")
    sys.exit(1 if found else 0)
