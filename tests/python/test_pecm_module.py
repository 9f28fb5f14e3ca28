#!/usr/bin/env python3
"""Tests of the pecm Python module (python/, docs/python.md) against the pecm program.

CTest runs it with PYTHONPATH at build/python and PECM_BIN naming the pecm program
(python/CMakeLists.txt, label "python"). A run from Python must give the numbers of
`pecm run` bit for bit: the fields of its last snapshot, its output file, its metrics.
"""

import _thread
import math
import os
import re
import subprocess
import tempfile
import threading
import unittest

import h5py
import numpy as np

import pecm

SOURCE = os.environ.get("PECM_SOURCE_DIR") or os.path.dirname(
    os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PECM_BIN = os.environ.get("PECM_BIN", "")
SOD = os.path.join(SOURCE, "scenes", "sod.toml")
# Sod at dx = 1/200: 325 particles with the buffers, 341 steps with sph, a tenth of a second.
SETS = ["discretization.dx=0.005"]


def cli(*args):
    """Runs the pecm program; returns (exit code, stdout, stderr)."""
    r = subprocess.run([PECM_BIN, *args], capture_output=True, text=True, timeout=300)
    return r.returncode, r.stdout, r.stderr


def cli_run(out, method=None, sets=SETS):
    args = ["run", SOD, "--out", out, "--quiet"]
    if method:
        args += ["--method", method]
    for s in sets:
        args += ["--set", s]
    return cli(*args)


def result_line(stdout):
    """The key=value pairs of the `result:` line as strings."""
    line = next(l for l in stdout.splitlines() if l.startswith("result: "))
    return dict(item.split("=", 1) for item in line[len("result: "):].split())


def assert_same_fields(test, fields, snapshot):
    for name in pecm.SNAPSHOT_DATASETS:
        test.assertEqual(fields[name].dtype, snapshot[name].dtype, name)
        test.assertEqual(fields[name].shape, snapshot[name].shape, name)
        test.assertTrue(np.array_equal(fields[name], snapshot[name]),
                        f"{name}: largest difference "
                        f"{np.max(np.abs(fields[name] - snapshot[name]))}")


class RunEqualsTheProgram(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        if not os.access(PECM_BIN, os.X_OK):
            raise RuntimeError(f"PECM_BIN={PECM_BIN!r} is no pecm program (set by CTest)")
        cls.tmp = tempfile.TemporaryDirectory()
        cls.cli_dir = os.path.join(cls.tmp.name, "cli")
        code, cls.stdout, stderr = cli_run(cls.cli_dir)
        if code != 0:
            raise RuntimeError(f"pecm run failed ({code}): {stderr}")
        cls.cli_file = os.path.join(cls.cli_dir, "sod.h5")
        cls.output = pecm.read(cls.cli_file)
        cls.sim = pecm.Simulation(SOD, set=SETS)
        cls.sim.run()

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_fields_are_the_last_snapshot_bitwise(self):
        last = self.output.snapshots[-1]
        self.assertEqual(last["status"], "complete")
        fields = self.sim.fields()
        assert_same_fields(self, fields, last)
        self.assertEqual(fields["x"].shape, (325, 1))
        self.assertEqual(self.sim.steps, last["step"])
        self.assertEqual(self.sim.steps, 341)
        self.assertEqual(self.sim.time, last["time"])
        self.assertEqual(self.sim.time, 0.2)
        self.assertEqual(self.sim.status, "complete")
        # Sod's exact states at t = 0.2: the left gas at rest (rho 1) up to the rarefaction's
        # head at x = 0.263, rho* = 0.2656 and u* = 0.9274 between the contact (0.685) and the
        # shock (0.850), the right gas at rest (rho 0.125) beyond it.
        x, rho, u = fields["x"][:, 0], fields["rho"], fields["v"][:, 0]
        for lo, hi, rho_exact, u_exact in ((0.1, 0.2, 1.0, 0.0), (0.72, 0.82, 0.2656, 0.9274),
                                           (0.9, 1.0, 0.125, 0.0)):
            inside = (x > lo) & (x < hi)
            self.assertGreaterEqual(inside.sum(), 20)
            self.assertLess(np.max(np.abs(rho[inside] - rho_exact)), 0.002 * max(rho_exact, 1))
            self.assertLess(np.max(np.abs(u[inside] - u_exact)), 0.01)

    def test_metrics_are_what_the_program_reports(self):
        m = self.sim.metrics()
        errors = self.output.errors
        self.assertTrue(math.isfinite(m["L1_rho"]))
        self.assertGreater(m["L1_rho"], 0.005)
        self.assertLess(m["L1_rho"], 0.012)  # 8.69e-3 at this resolution
        for key, value in errors.items():
            if isinstance(value, float):  # every float attribute of /errors, unrounded
                self.assertTrue(value == m[key] or (math.isnan(value) and math.isnan(m[key])),
                                f"{key}: {m[key]!r} != {value!r}")
        printed = result_line(self.stdout)
        self.assertEqual(f"{m['L1_rho']:.4e}", printed["L1_rho"])
        self.assertEqual(f"{m['L1_e']:.4e}", printed["L1_e"])
        self.assertEqual(f"{m['gap_max']:.4f}", printed["gap_max"])
        self.assertEqual(f"{m['mean_rho']:.4e}", printed["mean_rho"])
        self.assertEqual(f"{m['dE_rel']:.3e}", printed["dE_rel"])
        self.assertEqual(f"{m['mass_drift']:.3e}", printed["mass_drift"])
        for key in ("steps", "particles", "rhs_evals", "updates", "neighbor_builds"):
            self.assertEqual(m[key], float(printed[key]), key)
        self.assertTrue(all(isinstance(v, float) for v in m.values()))
        self.assertEqual(self.sim.exact_solution, "riemann")

    def test_run_with_out_writes_the_programs_file(self):
        # Another method, and run(out=...): the whole file is the program's, value for value.
        code, _, stderr = cli_run(os.path.join(self.tmp.name, "cli-pecm"), method="pecm")
        self.assertEqual(code, 0, stderr)
        out = os.path.join(self.tmp.name, "py-pecm")
        sim = pecm.Simulation(SOD, set=SETS, method="pecm")
        sim.run(out=out)
        self.assertEqual(sim.method, "pecm")
        with h5py.File(os.path.join(self.tmp.name, "cli-pecm", "sod.h5"), "r") as a, \
                h5py.File(os.path.join(out, "sod.h5"), "r") as b:
            names = []
            a.visit(names.append)
            other = []
            b.visit(other.append)
            self.assertEqual(sorted(names), sorted(other))
            self.assertGreater(len(names), 100)
            for name in names:
                if isinstance(a[name], h5py.Dataset):
                    self.assertTrue(np.array_equal(a[name][()], b[name][()], equal_nan=True),
                                    name)
            self.assertEqual(dict(a.attrs), dict(b.attrs))
            for key, value in a["errors"].attrs.items():
                self.assertTrue(value == b["errors"].attrs[key] or np.isnan(value), key)
        assert_same_fields(self, sim.fields(), pecm.read(os.path.join(out, "sod.h5")).snapshots[-1])

    def test_read_returns_every_dataset_of_the_contract(self):
        o = self.output
        # The contract's root attributes (a file may carry more: read returns them all).
        self.assertLessEqual({"pecm_version", "method", "dimension", "units", "scene", "status",
                              "status_reason"}, set(o.attrs))
        self.assertEqual(o.attrs["units"], "SI")
        self.assertEqual(o.attrs["dimension"], 1)
        self.assertEqual(o.attrs["status"], "complete")
        self.assertEqual(o.attrs["pecm_version"], pecm.version())
        self.assertEqual(set(o.matters), {"left", "right"})
        for attrs in o.matters.values():
            self.assertEqual(set(attrs), {"id", "class", "eos"})
        # output.every = 0.02 to t_end = 0.2: eleven snapshots, t = 0 included.
        self.assertEqual(len(o.snapshots), 11)
        self.assertEqual([s["name"] for s in o.snapshots], [f"{k:06d}" for k in range(11)])
        self.assertEqual(o.snapshots[0]["time"], 0.0)
        for s in o.snapshots:
            self.assertTrue(set(pecm.SNAPSHOT_DATASETS) <= set(s))
            self.assertTrue({"time", "step", "status"} <= set(s))
            self.assertEqual(s["x"].shape, (325, 1))
            self.assertEqual(s["v"].shape, (325, 1))
            self.assertEqual(s["matter"].dtype, np.int32)
            self.assertEqual(s["id"].dtype, np.int64)
        self.assertEqual(set(o.history), set(pecm.HISTORY_DATASETS))
        self.assertEqual(o.history["momentum"].shape, (11, 1))
        self.assertTrue(np.array_equal(o.history["time"], [s["time"] for s in o.snapshots]))
        for key in ("time", "dE_rel", "dP_rel", "L1_rho", "L1_u", "L1_p", "L1_e", "L1n_rho",
                    "L1n_u", "L1n_p", "L1n_e", "gap_max", "overheat", "exact_valid_until",
                    "exact_solution", "gap_time", "gap"):
            self.assertIn(key, o.errors)
        self.assertEqual(o.errors["exact_solution"], "riemann")
        self.assertEqual(len(o.errors["gap"]), 11)
        self.assertEqual(len(o.xdmf_zeros), 325)
        # Every dataset of the file, value for value, in what read returned.
        with h5py.File(self.cli_file, "r") as f:
            for name in f["snapshots"]:
                for dataset in f["snapshots"][name]:
                    self.assertTrue(np.array_equal(
                        f["snapshots"][name][dataset][()],
                        o.snapshots[int(name)][dataset]), f"{name}/{dataset}")
            for dataset in f["history"]:
                self.assertTrue(np.array_equal(f["history"][dataset][()], o.history[dataset]))
            for dataset in f["errors"]:
                self.assertTrue(np.array_equal(f["errors"][dataset][()], o.errors[dataset]))
            self.assertEqual(set(f), {"matters", "snapshots", "history", "errors", "xdmf"})
            self.assertEqual(set(f.attrs), set(o.attrs))
            for key in f.attrs:
                self.assertEqual(pecm._scalar(f.attrs[key]), o.attrs[key], key)

    def test_version_is_the_programs(self):
        code, stdout, _ = cli("--version")
        self.assertEqual(code, 0)
        self.assertEqual("pecm " + pecm.version(), stdout.splitlines()[0])
        self.assertRegex(pecm.version(), r"^\d+\.\d+\.\d+\+g")


class BadInputAndStops(unittest.TestCase):
    def test_bad_key_raises_value_error_naming_it(self):
        with self.assertRaises(ValueError) as caught:
            pecm.Simulation(SOD, set=["discretization.dxx=1e-3"])
        self.assertIsInstance(caught.exception, pecm.InputError)
        message = str(caught.exception)
        self.assertIn("unknown key 'discretization.dxx'", message)
        self.assertIn("did you mean 'dx'", message)
        code, _, stderr = cli("check", SOD, "--set", "discretization.dxx=1e-3")
        self.assertEqual(code, 2)
        self.assertEqual(stderr.strip(), "error: " + message)

    def test_plausibility_warnings_are_those_of_pecm_check(self):
        self.assertEqual(pecm.Simulation(SOD, set=SETS).warnings, [])
        few = ["discretization.dx=0.06"]
        warnings = pecm.Simulation(SOD, set=few).warnings
        self.assertEqual(len(warnings), 2)
        self.assertIn("matter.0.region: 8.333 particles across x", warnings[0])
        code, stdout, _ = cli("check", SOD, "--set", few[0])
        self.assertEqual(code, 0)
        self.assertEqual([l[len("warning: "):] for l in stdout.splitlines()
                          if l.startswith("warning: ")], warnings)

    def test_bad_method_and_missing_file_raise_value_error(self):
        with self.assertRaisesRegex(ValueError, "unknown method 'sphh'; did you mean 'sph'"):
            pecm.Simulation(SOD, method="sphh")
        with self.assertRaisesRegex(ValueError, "no-such-scene.toml"):
            pecm.Simulation(os.path.join(SOURCE, "no-such-scene.toml"))

    def test_before_run(self):
        sim = pecm.Simulation(SOD, set=SETS)
        self.assertEqual((sim.status, sim.time, sim.steps, sim.dimension), ("built", 0.0, 0, 1))
        f = sim.fields()
        left = f["matter"] == f["matter"][0]
        # Ideal gas, gamma = 1.4: p = 0.4 rho e, 1 on the left and 0.1 on the right.
        self.assertTrue(np.allclose(f["p"][left], 1.0, rtol=1e-14))
        self.assertTrue(np.allclose(f["p"][~left], 0.1, rtol=1e-14))
        self.assertTrue(np.allclose(f["c"][left], math.sqrt(1.4), rtol=1e-14))
        with self.assertRaisesRegex(RuntimeError, "after a complete run"):
            sim.metrics()
        sim.run()
        with self.assertRaisesRegex(RuntimeError, "has run"):
            sim.run()

    def test_unstable_run_raises_runtime_error(self):
        # cspm on Sod: the particles of the two gases pass each other at t = 0.13 (exit 3).
        with tempfile.TemporaryDirectory() as tmp:
            code, _, stderr = cli_run(tmp, method="cspm")
            self.assertEqual(code, 3)
            sim = pecm.Simulation(SOD, set=SETS, method="cspm")
            with self.assertRaises(RuntimeError) as caught:
                sim.run()
            self.assertIsInstance(caught.exception, pecm.UnstableError)
            self.assertIn("particles passed each other at t = 0.1318", str(caught.exception))
            self.assertEqual(stderr.strip(), "unstable: " + str(caught.exception))
            self.assertEqual(sim.status, "aborted")
            aborted = pecm.read(os.path.join(tmp, "sod.h5")).snapshots[-1]
            self.assertEqual(aborted["status"], "aborted")
            assert_same_fields(self, sim.fields(), aborted)
            # time and steps: the last step the guards accepted, the one before the abort.
            self.assertEqual(sim.steps, aborted["step"] - 1)
            self.assertLess(sim.time, aborted["time"])

    def test_ctrl_c_stops_the_run(self):
        # dx = 5e-4: 3600 steps, about 6 s on one core; SIGINT (as Ctrl-C) after 0.3 s.
        sim = pecm.Simulation(SOD, set=["discretization.dx=5e-4"])
        timer = threading.Timer(0.3, _thread.interrupt_main)
        timer.start()
        try:
            with self.assertRaisesRegex(KeyboardInterrupt, "stopped by signal 2"):
                sim.run()
        finally:
            timer.cancel()
        self.assertEqual(sim.status, "interrupted")
        self.assertGreater(sim.steps, 0)
        self.assertTrue(0.0 < sim.time < 0.1)
        self.assertTrue(np.all(np.isfinite(sim.fields()["rho"])))


if __name__ == "__main__":
    unittest.main(verbosity=2)
