#!/usr/bin/python3
"""`make multid`: runs every method on the 2D and 3D reference problems, measures the OpenMP
speed-up on a 2D scene of 100k particles, and writes the tables of docs/multid.md (every block
between `<!-- multid:NAME -->` and the next `<!-- /multid -->`) and its figures (docs/figures/).
Each run's `result:` line (key=value pairs, docs/metrics.md) is kept in RESULTS/runs.csv.

usage: multid_doc.py PECM RESULTS_DIR DOC.md FIGURES_DIR
environment: MULTID_TIMEOUT (s per run, default 240), MULTID_THREADS (per run, default 2),
MULTID_REUSE=1 (no runs: the tables and figures from RESULTS/runs.csv and the runs' files),
MULTID_ONLY=speedup,noh-2d,... (with MULTID_REUSE: run these problems again, reuse the rest),
MULTID_SPEEDUP_REPEATS (alternate 1- and 2-thread runs of the speed-up scene, default 5)
"""
import csv
import os
import re
import subprocess
import sys
import time

from doc_blocks import fill_blocks
from script_usage import check_usage

METHODS = ["sph", "rkpm", "cspm", "msph", "pecm", "pecm-consistent", "crksph"]
# name, scene, overrides, kind
PROBLEMS = [
    ("sod-2d", "scenes/2d/sod-planar.toml", ["discretization.dx=0.005"], "riemann"),
    ("sod-3d", "scenes/3d/sod-planar.toml", ["discretization.dx=0.01"], "riemann"),
    ("noh-2d", "scenes/2d/noh.toml", ["discretization.dx=0.02"], "radial"),
    ("noh-3d", "scenes/3d/noh.toml", ["discretization.dx=0.05"], "radial"),
    ("sedov-2d", "scenes/2d/sedov.toml", ["discretization.dx=0.02"], "radial"),
    ("sedov-3d", "scenes/3d/sedov.toml", ["discretization.dx=0.05"], "radial"),
    ("plate-2d", "scenes/2d/detonation-plate.toml", [], "interface"),
]
# Noh's quarter disc of radius 1.2 at dx = 0.0033: 103,800 particles, 0.02 s of its run.
SPEEDUP = ("scenes/2d/noh.toml", ["discretization.dx=0.0033", "run.t_end=0.02",
                                  "output.every=0.02"])


def run(pecm, scene, sets, out, threads, timeout):
    cmd = [pecm, "run", scene, "--quiet", "--threads", str(threads), "--out", out]
    for s in sets:
        cmd += ["--set", s]
    start = time.time()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return {"status": f"over {timeout:.0f} s"}
    row = {"process_s": f"{time.time() - start:.2f}"}
    for line in p.stdout.splitlines():
        if line.startswith("result: "):
            row.update(kv.split("=", 1) for kv in line[8:].split() if "=" in kv)
    if "steps" in row:
        row["status"] = "completed"
    else:
        last = [l for l in (p.stdout + p.stderr).splitlines() if l.startswith(("unstable:", "error:"))]
        msg = last[-1] if last else f"exit {p.returncode}"
        m = re.search(r"at t = ([0-9.e+-]+)", msg)
        row["status"] = f"stops at t = {float(m.group(1)):.3g}" if m else msg[:60]
        row["message"] = msg
    return row


def num(row, key, fmt):
    v = row.get(key)
    return "-" if v in (None, "", "nan") else format(float(v), fmt)


def table(rows, kind):
    if kind == "riemann":
        head = "| method | steps | time [s] | L1 rho | gap_max | dE_rel |"
        cells = lambda r: [num(r, "L1_rho", ".3e"), num(r, "gap_max", ".3f"), num(r, "dE_rel", ".1e")]
    elif kind == "radial":
        head = "| method | steps | time [s] | L1 rho | shock radius (error) | plateau / peak rho | center rho | dE_rel |"

        def cells(r):
            rs = float(r.get("shock_radius", "nan"))
            err = (rs / float(r["shock_radius_exact"]) - 1) * 100
            shock = f"{rs:.4f} ({err:+.1f} %)" if rs == rs else "none in the ball"
            return [num(r, "L1_rho", ".3e"), shock,
                    num(r, "plateau_rho", ".2f"), num(r, "center_rho", ".2f"), num(r, "dE_rel", ".1e")]
    else:
        head = "| method | steps | time [s] | interface gap max | interface gap mean (end) | dE_rel |"
        cells = lambda r: [num(r, "gap_max", ".3f"), num(r, "interface_gap_mean", ".3f"),
                           num(r, "dE_rel", ".1e")]
    width = head.count("|") - 1
    lines = [head, "|" + "---|" * width]
    for m, r in rows:
        if r.get("status") != "completed":
            lines.append(f"| {m} | {r.get('status')} |" + " |" * (width - 2))
        else:
            lines.append("| " + " | ".join([m, r["steps"], num(r, "wall_s", ".1f")] + cells(r)) + " |")
    return "\n".join(lines)


def main(pecm, results, doc, figures):
    timeout = float(os.environ.get("MULTID_TIMEOUT", "240"))
    threads = int(os.environ.get("MULTID_THREADS", "2"))
    os.makedirs(results, exist_ok=True)
    blocks, everything = {}, []
    started = time.time()
    kept = {}
    if os.environ.get("MULTID_REUSE") == "1":
        with open(os.path.join(results, "runs.csv")) as f:
            for row in csv.DictReader(f):
                kept[(row["problem"], row["method"])] = {k: v for k, v in row.items() if v != ""}

    only = set(filter(None, os.environ.get("MULTID_ONLY", "").split(",")))

    def measure(name, label, *args):
        return kept[(name, label)] if kept and name not in only else run(*args)

    for name, scene, sets, kind in PROBLEMS:
        rows = []
        for m in METHODS:
            r = measure(name, m, pecm, scene, sets + [f'run.method="{m}"'],
                        os.path.join(results, name, m), threads, timeout)
            print(f"  {name:9s} {m:16s} {r.get('status')} {r.get('wall_s', '')}", flush=True)
            rows.append((m, r))
            everything.append({**r, "problem": name, "method": m})
        blocks[name] = table(rows, kind)
    # Speed-up: the same run on 1 and on 2 threads, alternately, SPEEDUP_REPEATS times each. One
    # run's time on this kind of machine varies by up to 50 % (other load on the host), so the
    # table gives the fastest and the median of each; the speed-up is taken from the fastest.
    repeats = int(os.environ.get("MULTID_SPEEDUP_REPEATS", "5"))
    runs = {1: [], 2: []}
    for k in range(repeats):
        for t in (1, 2):
            label = f"sph/{t} threads/{k}"
            r = measure("speedup", label, pecm, SPEEDUP[0], SPEEDUP[1],
                        os.path.join(results, f"speedup-{t}"), t, 3 * timeout)
            runs[t].append(r)
            everything.append({**r, "problem": "speedup", "method": label})
    lines = ["| threads | particles | steps | rhs evals | fastest [s] | median [s] | speed-up (fastest) "
             "| speed-up (median) | particle-rhs per s per core |",
             "|---|---|---|---|---|---|---|---|---|"]
    times = {t: sorted(float(r["wall_s"]) for r in rs if r.get("status") == "completed")
             for t, rs in runs.items()}
    median = lambda v: v[len(v) // 2] if len(v) % 2 else 0.5 * (v[len(v) // 2 - 1] + v[len(v) // 2])
    for t, rs in runs.items():
        done = [r for r in rs if r.get("status") == "completed"]
        if not done or not times[1]:
            lines.append(f"| {t} | {rs[0].get('status')} |" + " |" * 7)
            continue
        r, fast, med = done[0], times[t][0], median(times[t])
        n, e = int(r["particles"]), int(r["rhs_evals"])
        lines.append(f"| {t} | {n} | {r['steps']} | {e} | {fast:.2f} | {med:.2f} | "
                     f"{times[1][0] / fast:.2f} | {median(times[1]) / med:.2f} | {n * e / fast / t:.3g} |")
    blocks["speedup"] = "\n".join(lines)
    keys = sorted({k for row in everything for k in row})
    with open(os.path.join(results, "runs.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(everything)
    # Figures: the plate's particles by matter (sph and pecm), Noh 2D's density (sph).
    plot = os.path.join(os.path.dirname(os.path.abspath(__file__)), "plot_particles.py")
    os.makedirs(figures, exist_ok=True)
    for m in ("sph", "pecm", "crksph"):
        h5 = os.path.join(results, "plate-2d", m, "detonation-plate.h5")
        if os.path.exists(h5):
            subprocess.run([sys.executable, plot, h5, "--mirror-y", "--snapshots", "spread",
                            "--title", f"detonation-driven plate, {m}",
                            "--out", os.path.join(figures, f"plate-2d-{m}.png")], check=True)
    h5 = os.path.join(results, "noh-2d", "sph", "noh.h5")
    if os.path.exists(h5):
        subprocess.run([sys.executable, plot, h5, "--field", "rho", "--snapshots", "spread",
                        "--title", "Noh 2D, sph, dx = 0.02: density",
                        "--out", os.path.join(figures, "noh-2d-sph.png")], check=True)
    fill_blocks(doc, "multid", blocks)
    print(f"  wrote {doc}, its figures and {results}/runs.csv in {time.time() - started:.0f} s")


if __name__ == "__main__":
    check_usage(__doc__, 4)
    main(*sys.argv[1:5])
