#!/usr/bin/python3
"""Writes the tables of `make bench` into docs/benchmarks.md and copies its figures to
docs/figures/: every block between a line `<!-- bench:NAME -->` and the next `<!-- /bench -->`
is replaced by the table NAME built from results/bench/ (NAME: sod-1d, ex4, optional, memory,
sedov-3d, sedov-3d-box, noh-3d).
The text around the blocks is left as it is.

usage: bench_doc.py RESULTS_DIR DOC.md FIGURES_DIR
"""
import csv
import os
import shutil
import sys

from doc_blocks import fill_blocks
from script_usage import check_usage


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def table_md(results, stem):
    with open(os.path.join(results, stem + "-bench.md")) as f:
        return f.read().strip()


def optional_table(results):
    d = os.path.join(results, "optional")
    lines = ["| variant | particles | steps | rhs evals | wall [s] (median) | ns per particle and rhs | "
             "L1 rho |", "|---|---|---|---|---|---|---|"]
    for r in rows(os.path.join(d, "ex4-bench.csv")) + rows(os.path.join(d, "ex4-metal-only-bench.csv")):
        if r["status"] != "completed":
            lines.append(f"| {r['ladder_value']} | stopped: {r['message']} | | | | | |")
            continue
        wall, n, e = float(r["wall_median_s"]), int(r["particles"]), int(r["rhs_evals"])
        lines.append(f"| {r['ladder_value']} | {n} | {r['steps']} | {e} | {wall:.2f} | "
                     f"{wall / (n * e) * 1e9:.0f} | {r['L1_rho'] or '-'} |")
    return "\n".join(lines)


def memory_table(results):
    d = os.path.join(results, "memory")
    lines = ["| scene | method | particles | peak RSS [MB] | bytes per particle | target |",
             "|---|---|---|---|---|---|"]
    for stem, target in (("memory-1d", 400), ("memory-3d", 2048)):
        for r in rows(os.path.join(d, stem + "-bench.csv")):
            if r["status"] != "completed":
                lines.append(f"| {stem} | {r['method']} | stopped: {r['message']} | | | {target} |")
                continue
            mb, n = float(r["peak_rss_mb"]), int(r["particles"])
            lines.append(f"| {stem} | {r['method']} | {n} | {mb:.0f} | {mb * 2**20 / n:.0f} | "
                         f"{target} |")
    return "\n".join(lines)


def main(results, doc, figures):
    tables = {
        "sod-1d": lambda: table_md(results, "sod-1d"),
        "ex4": lambda: table_md(results, "ex4"),
        "optional": lambda: optional_table(results),
        "memory": lambda: memory_table(results),
        "sedov-3d": lambda: table_md(results, "sedov-3d"),
        "sedov-3d-box": lambda: table_md(results, "sedov-3d-box"),
        "noh-3d": lambda: table_md(os.path.join(results, "3d"), "noh"),
    }
    fill_blocks(doc, "bench", tables)
    for stem in ("sod-1d", "ex4", "sedov-3d"):
        figure = os.path.join(results, stem + "-bench.png")
        if os.path.exists(figure):
            shutil.copy(figure, os.path.join(figures, stem + "-bench.png"))
    print(f"  wrote {doc} and its figures")


if __name__ == "__main__":
    check_usage(__doc__, 3)
    main(*sys.argv[1:4])
