"""Fixtures of the Python module's tests: the gaitlab executable (the C++
results the module must equal bit for bit) and a plan solved once."""

import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

EXECUTABLE = os.environ.get("GAITLAB_EXECUTABLE", "build/gaitlab")
SOURCE_DIR = Path(os.environ.get("GAITLAB_SOURCE_DIR", Path(__file__).parents[2]))


def run_gaitlab(*args, check=True):
    """`gaitlab ARGS`: its exit status, stdout and stderr."""
    r = subprocess.run([EXECUTABLE, *map(str, args)], capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError(f"gaitlab {' '.join(map(str, args))}: {r.returncode}: {r.stderr}")
    return r


def read_csv(path):
    """A gaitlab CSV as {column: float64 array}. Python's float() reads the
    shortest round-trip text back to the very double that was written."""
    with open(path) as f:
        names = f.readline().strip().split(",")
        rows = [line.strip().split(",") for line in f if line.strip()]
    return {n: np.array([float(r[i]) if r[i] else np.nan for r in rows]) for i, n in enumerate(names)}


@pytest.fixture(scope="session")
def plan_dir(tmp_path_factory):
    """`gaitlab optimize --starts 2` at the default reading (2.3 m/s)."""
    out = tmp_path_factory.mktemp("plan") / "first_step"
    run_gaitlab("optimize", "--starts", 2, "--out", out)
    return out
