"""optimize, plans and replays from Python against the CLI, bit for bit."""

import json

import numpy as np
import pytest

import gaitlab
from conftest import read_csv, run_gaitlab

JOINTS = ["1", "2", "3", "4", "6"]


def columns(table, prefix):
    return np.column_stack([table[prefix + j] for j in JOINTS])


def without_record(summary):
    s = dict(summary)
    s.pop("record")
    s["result"] = {k: v for k, v in s["result"].items() if k != "wall_time_s"}
    s["starts"] = [{k: v for k, v in start.items() if k != "seconds"} for start in s["starts"]]
    return s


def test_optimize_equals_the_cli_bit_for_bit(plan_dir):
    plan = gaitlab.optimize(starts=2)
    assert plan.feasible
    # The same files the CLI writes, byte for byte (but for the record).
    assert plan.trajectory_csv == (plan_dir / "trajectory.csv").read_text()
    cli = json.loads((plan_dir / "summary.json").read_text())
    assert without_record(plan.summary) == without_record(cli)
    assert plan.summary["record"]["command_line"][:3] == ["python", "gaitlab.optimize", "--starts=2"]
    # Its trajectory, evaluated in the library, is the CSV's.
    t = plan.trajectory(201)
    csv = read_csv(plan_dir / "trajectory.csv")
    assert np.array_equal(t["t"], csv["t"])
    for key, prefix in [("q", "th"), ("qd", "thd"), ("qdd", "thdd"), ("T", "T")]:
        assert np.array_equal(t[key], columns(csv, prefix)), key
    assert np.array_equal(t["Y1"], csv["Y1"])


def test_options_and_their_errors_are_the_clis(tmp_path):
    cli = run_gaitlab("optimize", "--starts", 0, "--out", tmp_path / "x", check=False)
    with pytest.raises(ValueError) as e:
        gaitlab.optimize(starts=0)
    assert str(e.value) == cli.stderr.strip() == "gaitlab optimize: --starts must be in 1 .. 10000"
    with pytest.raises(ValueError, match="gaitlab optimize: unrecognised option '--bogus=1'"):
        gaitlab.optimize(bogus=1)
    with pytest.raises(ValueError, match="gaitlab optimize: .*problem"):
        gaitlab.optimize(problem="no_such_reading")
    # Underscores are dashes; a preset and an explicit option as on the CLI.
    plan = gaitlab.optimize(problem="spec", starts=1, max_evals=50)
    settings = plan.summary["record"]["settings"]
    assert settings["solver"]["max_evaluations"] == 50


def test_save_and_load_round_trip(tmp_path, plan_dir):
    plan = gaitlab.Plan.load(plan_dir)
    plan.save(tmp_path / "copy")
    again = gaitlab.Plan.load(tmp_path / "copy")
    assert again.summary_json == plan.summary_json and again.trajectory_csv == plan.trajectory_csv
    assert again.duration == plan.duration == plan.summary["step"]["tf"]
    with pytest.raises(gaitlab.FileError, match="nowhere"):
        gaitlab.Plan.load(tmp_path / "nowhere")


def test_replay_equals_the_cli_bit_for_bit(tmp_path, plan_dir):
    run_gaitlab("replay", "--plan", plan_dir, "--input", "sampled", "--out", tmp_path / "r")
    r = gaitlab.replay(gaitlab.Plan.load(plan_dir), input="sampled")
    csv = read_csv(tmp_path / "r" / "replay.csv")
    traj = r.trajectory
    assert np.array_equal(traj["t"], csv["t"])
    for key, prefix in [("q", "th"), ("qd", "thd"), ("qdd", "thdd"), ("T", "T")]:
        assert np.array_equal(traj[key], columns(csv, prefix)), key
    dev = read_csv(tmp_path / "r" / "deviation.csv")
    assert np.array_equal(r.deviation["dth_deg"], columns(dev, "dth"))
    assert np.array_equal(r.deviation["max_dth_deg"], dev["max_dth"])
    cli = json.loads((tmp_path / "r" / "replay.json").read_text())
    assert r.status == cli["simulation"]["status"]
    assert [e["event"] for e in r.events] == [e["event"] for e in cli["simulation"]["events"]]
    # The deviation beside its floor, as the CLI reports it.
    assert r.floor["final_deviation_deg"] == pytest.approx(
        cli["numerical_floor"]["at_settings"]["final_deg"], rel=0, abs=0)


def test_closed_loop_replay_equals_the_cli_bit_for_bit(tmp_path, plan_dir):
    args = dict(input="sampled", feedback="computed_torque", omega=15, delay=0.02,
                sensor_noise=0.05)
    run_gaitlab("replay", "--plan", plan_dir, "--input", "sampled", "--feedback",
                "computed_torque", "--omega", 15, "--delay", 0.02, "--sensor-noise", 0.05,
                "--out", tmp_path / "r")
    r = gaitlab.replay(gaitlab.Plan.load(plan_dir), **args)
    csv = read_csv(tmp_path / "r" / "replay.csv")
    assert np.array_equal(r.trajectory["T"], columns(csv, "T"))
    cli = json.loads((tmp_path / "r" / "replay.json").read_text())
    assert r.feedback["torque_share"] == cli["feedback"]["torque_share"]
    assert r.feedback["law"] == "computed_torque"
    assert gaitlab.replay(gaitlab.Plan.load(plan_dir), floor=False).feedback is None
    with pytest.raises(ValueError, match="gaitlab replay: .*feedback"):
        gaitlab.replay(gaitlab.Plan.load(plan_dir), feedback="pid")


def test_replay_option_errors(plan_dir):
    with pytest.raises(ValueError, match="gaitlab replay: .*rtol"):
        gaitlab.replay(gaitlab.Plan.load(plan_dir), rtol=-1)
