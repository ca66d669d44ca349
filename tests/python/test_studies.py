"""study from Python: the CLI's trials and summary bit for bit, from a file or
a dict, independent of threads; Ctrl-C stops it and leaves no files."""

import _thread
import csv
import os
import tempfile
import threading

import numpy as np
import pytest

import gaitlab
from conftest import run_gaitlab


def study_sections(plan_dir, trials=4):
    return {
        "study": {"name": "small", "plan": str(plan_dir), "levels": [0.001, 0.01],
                  "trials": trials, "seed": 3, "fs": 100, "input": "sampled", "interp": "cubic"},
        "arm.white": {"side": "direct", "torque-noise": 1},
        "arm.spline": {"side": "inverse", "differentiate": "spline"},
    }


def write_ini(path, sections):
    lines = []
    for name, keys in sections.items():
        lines.append(f"[{name}]")
        for k, v in keys.items():
            v = ", ".join(map(repr, v)) if isinstance(v, list) else v
            lines.append(f"{k} = {v}")
    path.write_text("\n".join(lines) + "\n")


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def assert_same_as_csv(array, rows):
    """Each cell of the structured array is the CSV's cell: text as text,
    numbers as the double its shortest text reads back to."""
    assert len(array) == len(rows)
    for name in array.dtype.names:
        for value, row in zip(array[name], rows):
            cell = row[name]
            if array.dtype[name].kind == "U":
                assert value == cell, name
            elif cell == "":
                assert np.isnan(value), name
            else:
                assert value == float(cell), name


def assert_same(a, b):
    assert a.dtype == b.dtype
    for name in a.dtype.names:
        nan = a.dtype[name].kind == "f"
        assert np.array_equal(a[name], b[name], equal_nan=nan), name


def test_study_equals_the_cli_bit_for_bit(tmp_path, plan_dir):
    ini = tmp_path / "small.ini"
    write_ini(ini, study_sections(plan_dir))
    run_gaitlab("study", ini, "--out", tmp_path / "cli", "--threads", 2)
    s = gaitlab.study(ini, threads=2)
    assert_same_as_csv(s.trials, read_rows(tmp_path / "cli" / "trials.csv"))
    assert_same_as_csv(s.summary, read_rows(tmp_path / "cli" / "summary.csv"))
    assert s.trials.dtype["trial"] == np.int64 and s.trials.dtype["max_deviation_deg"] == np.float64


def test_a_dict_and_one_thread_give_the_same_study(tmp_path, plan_dir):
    sections = study_sections(plan_dir)
    ini = tmp_path / "small.ini"
    write_ini(ini, sections)
    from_file = gaitlab.study(ini, threads=2)
    from_dict = gaitlab.study(sections, threads=1)
    assert_same(from_file.summary, from_dict.summary)
    assert_same(from_file.trials, from_dict.trials)
    trials, summary = from_dict.to_pandas()
    assert len(trials) == 16 and set(summary["arm"]) == {"white", "spline"}


def test_a_plan_object_and_an_output_directory(tmp_path, plan_dir):
    plan = gaitlab.Plan.load(plan_dir)
    sections = study_sections(plan_dir, trials=2)
    del sections["study"]["plan"]
    s = gaitlab.study(sections, plan=plan, out=tmp_path / "out")
    for f in ["trials.csv", "deviation_curves.csv", "summary.csv", "study.json"]:
        assert (tmp_path / "out" / f).exists(), f
    assert_same_as_csv(s.summary, read_rows(tmp_path / "out" / "summary.csv"))


def test_study_errors_name_the_dict_or_file(tmp_path, plan_dir):
    sections = study_sections(plan_dir)
    sections["arm.white"]["torque-nosie"] = 1
    with pytest.raises(gaitlab.FileError, match=r"^gaitlab study: study dict: .*torque-nosie"):
        gaitlab.study(sections)
    # The dict's sections are read as a file's are: an unknown one is named.
    misnamed = study_sections(plan_dir)
    misnamed["arms.extra"] = misnamed["arm.white"]
    with pytest.raises(gaitlab.FileError,
                       match=r"^gaitlab study: study dict: \[arms.extra\]: not a section"):
        gaitlab.study(misnamed)
    with pytest.raises(ValueError, match="gaitlab study: --trials must be at least 1"):
        gaitlab.study(study_sections(plan_dir), trials=0)
    with pytest.raises(gaitlab.FileError, match="missing.ini"):
        gaitlab.study(tmp_path / "missing.ini")


def test_keyboard_interrupt_stops_a_study_and_leaves_no_files(tmp_path, plan_dir):
    # A study far longer than the interrupt's delay, written to out: Ctrl-C
    # (simulated) stops it between trials, and neither out nor a temporary
    # of it nor a scratch directory remains.
    sections = study_sections(plan_dir, trials=100000)
    del sections["arm.spline"]
    out = tmp_path / "out"
    before = set(os.listdir(tempfile.gettempdir()))
    timer = threading.Timer(0.5, _thread.interrupt_main)
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            gaitlab.study(sections, out=out, threads=2)
    finally:
        timer.cancel()
    assert not out.exists()
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".out.tmp")] == []
    after = set(os.listdir(tempfile.gettempdir()))
    assert [n for n in after - before if n.startswith("gaitlab-python-")] == []


def test_the_example_script_draws_its_figure(tmp_path, plan_dir):
    import subprocess
    import sys

    from conftest import SOURCE_DIR

    out = tmp_path / "paired.png"
    r = subprocess.run([sys.executable, str(SOURCE_DIR / "experiments" / "paired_study.py"),
                        "--plan", str(plan_dir), "--trials", "3", "--out", str(out)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "direct: rate > 1 deg" in r.stdout


def test_issue35_d11_bad_arguments_are_named():
    # pybind's "Unable to cast Python instance" named no argument.
    with pytest.raises(TypeError, match="gaitlab.study: config must be a study file's path"):
        gaitlab.study(5)
    with pytest.raises(ValueError, match="parameter 'M1' = 'abc' is not a number"):
        gaitlab.Model({"M1": "abc"})
