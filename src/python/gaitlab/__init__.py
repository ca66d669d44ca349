"""gaitlab: the five-link walking lab's library in Python (docs/python.md).

The functions are the library the ``gaitlab`` executable runs, not a wrapper
around it: ``optimize`` takes the options of ``gaitlab optimize`` as keywords
(underscores for dashes), ``replay`` those of ``gaitlab replay``, ``study`` a
study file or a dict of its sections. Angles are the spec's absolute angles
(th1, th2, th3, th4, th6) in rad, torques (T1, T2, T3, T4, T6) in N m; arrays
are numpy arrays of shape (n, 5).
"""

import json as _json

import numpy as _np

from ._gaitlab import (  # noqa: F401  (the public names)
    FileError,
    Model,
    Plan,
    Replay,
    __version__,
    default_parameters,
    optimize,
    parameter_units,
    replay,
)
from ._gaitlab import _study

__all__ = [
    "FileError", "Model", "Plan", "Replay", "Study", "default_parameters",
    "optimize", "parameter_units", "replay", "study",
]


def _plan_summary(self):
    """summary.json of the plan as a dict (the CLI's file, parsed)."""
    return _json.loads(self.summary_json)


def _plan_feasible(self):
    """Whether the optimizer's best point meets every constraint."""
    return bool(self.summary["result"]["feasible"])


Plan.summary = property(_plan_summary)
Plan.feasible = property(_plan_feasible)


def _structured(columns):
    """A numpy structured array from {name: (kind, [cell text])}: the cells of
    the CLI's CSV, so each number is the file's, bit for bit (shortest
    round-trip text); an empty number cell is NaN."""
    names = list(columns)
    if not names:
        return _np.zeros(0)
    count = len(columns[names[0]][1])
    fields, data = [], []
    for name in names:
        kind, cells = columns[name]
        if kind == "integer":
            values = _np.array([int(c) for c in cells], dtype=_np.int64)
        elif kind == "number":
            values = _np.array([float(c) if c else _np.nan for c in cells], dtype=_np.float64)
        else:
            width = max([len(c) for c in cells] + [1])
            values = _np.array(cells, dtype=f"U{width}")
        fields.append((name, values.dtype))
        data.append(values)
    out = _np.empty(count, dtype=fields)
    for name, values in zip(names, data):
        out[name] = values
    return out


class Study:
    """A study's result: ``trials`` (one row per trial, the columns of
    trials.csv) and ``summary`` (one row per arm, level and metric, the
    columns of summary.csv) as numpy structured arrays."""

    def __init__(self, result):
        self.name = result["name"]
        self.seconds = result["seconds"]
        self.plan_tf = result["plan_tf"]
        self.trials = _structured(result["trials"])
        self.summary = _structured(result["summary"])

    def to_pandas(self):
        """(trials, summary) as pandas DataFrames; needs pandas."""
        import pandas as pd

        return pd.DataFrame(self.trials), pd.DataFrame(self.summary)

    def __repr__(self):
        return (f"<gaitlab.Study {self.name!r}: {len(self.trials)} trials, "
                f"{len(self.summary)} summary rows, {self.seconds:.2f} s>")


def study(config, trials=None, threads=0, plan=None, out=None):
    """Runs a sensitivity study, as ``gaitlab study``.

    config: a study file's path, or a dict of its sections, e.g.
        {"study": {"plan": "results/first_step", "levels": [0, 0.01],
                   "trials": 50, "input": "sampled", "fs": 100},
         "arm.white": {"side": "direct", "torque-noise": 1}}
    trials: trials per arm and level (overrides the file's).
    threads: 0 for all cores. The records do not depend on it.
    plan: a Plan, or a plan directory (overrides the file's plan or speed).
    out: if given, the study's directory is written there as one set
        (trials.csv, deviation_curves.csv, summary.csv, study.json).

    Releases the GIL; Ctrl-C (KeyboardInterrupt) stops it between trials
    and writes nothing. Returns a Study.
    """
    return Study(_study(config, trials=trials, threads=threads, plan=plan,
                        out=None if out is None else str(out)))
