"""pecm from Python (docs/python.md).

The compiled part (pecm._pecm) runs scenes through the code path of `pecm run`:

    sim = pecm.Simulation("scenes/sod.toml", set=["discretization.dx=1e-3"], method="sph")
    sim.run()                      # to run.t_end; run(out="DIR") writes DIR/<stem>.h5 as well
    sim.fields()["rho"], sim.metrics()["L1_rho"], sim.time, sim.steps

The pure-Python part reads output files: pecm.read("results/sod.h5") (h5py), every dataset and
attribute of docs/output-format.md.
"""

from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional

from ._pecm import (  # noqa: F401  (the package's API)
    InputError,
    Simulation,
    UnstableError,
    build_flags,
    set_threads,
    threads,
    version,
)

__version__ = version()

# The datasets of a snapshot group and of /history (docs/output-format.md, "Layout").
SNAPSHOT_DATASETS = ("x", "v", "rho", "e", "p", "c", "h", "m", "matter", "id", "region")
HISTORY_DATASETS = ("time", "mass", "momentum", "kinetic", "internal", "total", "external")


@dataclass
class Output:
    """The content of one NAME.h5 file as numpy arrays and Python scalars.

    attrs      the root attributes: pecm_version, method, dimension, units, scene, status,
               status_reason
    matters    {name: {"id", "class", "eos"}}
    snapshots  in output order, each a dict of the SNAPSHOT_DATASETS arrays (x and v N x D)
               and its group's attributes: "time", "step", "status" (and "reason" on an
               aborted or interrupted one), plus "name" (the group's name, "000000", ...)
    history    {dataset: array} of HISTORY_DATASETS, cut to the shortest length (a killed
               writer can leave them a row apart); "external" zeros in files that lack it
    errors     the /errors attributes (float64, and the string exact_solution) and, where
               present, the arrays "gap_time" and "gap"; None in a file without /errors (a
               run that did not finish)
    xdmf_zeros the /xdmf/zeros column (1-D runs with an XDMF index), else None
    """

    attrs: Dict[str, Any]
    matters: Dict[str, Dict[str, Any]] = field(default_factory=dict)
    snapshots: List[Dict[str, Any]] = field(default_factory=list)
    history: Dict[str, Any] = field(default_factory=dict)
    errors: Optional[Dict[str, Any]] = None
    xdmf_zeros: Optional[Any] = None


def _scalar(value):
    """An HDF5 attribute as a plain Python value (numpy scalars to int/float, bytes to str)."""
    if isinstance(value, bytes):
        return value.decode("utf-8")
    if hasattr(value, "item") and getattr(value, "shape", None) == ():
        return value.item()
    return value


def _attributes(obj):
    return {key: _scalar(obj.attrs[key]) for key in obj.attrs}


def read(path) -> Output:
    """Reads a pecm output file (NAME.h5) with h5py; see Output for what it returns.

    A leftover "/snapshots/.partial" group (a process that died while writing it) is skipped,
    as docs/output-format.md asks of readers.
    """
    import h5py  # only needed here: the module itself runs without it

    with h5py.File(path, "r") as f:
        out = Output(attrs=_attributes(f))
        for name, group in f.get("matters", {}).items():
            out.matters[name] = _attributes(group)
        snapshots = f.get("snapshots", {})
        for name in sorted(k for k in snapshots if not k.startswith(".")):
            group = snapshots[name]
            snapshot = {"name": name}
            snapshot.update(_attributes(group))
            for dataset in SNAPSHOT_DATASETS:
                if dataset in group:  # region: not in files written before pecm recorded it
                    snapshot[dataset] = group[dataset][()]
            out.snapshots.append(snapshot)
        if "history" in f:
            h = f["history"]
            history = {k: h[k][()] for k in HISTORY_DATASETS if k in h}
            rows = min(len(v) for v in history.values())
            history = {k: v[:rows] for k, v in history.items()}
            if "external" not in history:
                history["external"] = history["time"] * 0.0
            out.history = history
        if "errors" in f:
            g = f["errors"]
            out.errors = _attributes(g)
            for dataset in ("gap_time", "gap"):
                if dataset in g:
                    out.errors[dataset] = g[dataset][()]
        if "xdmf" in f and "zeros" in f["xdmf"]:
            out.xdmf_zeros = f["xdmf/zeros"][()]
    return out


__all__ = [
    "InputError",
    "Output",
    "Simulation",
    "UnstableError",
    "build_flags",
    "read",
    "set_threads",
    "threads",
    "version",
]
