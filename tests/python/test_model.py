"""The model from Python: parameters, inverse and forward dynamics, kinematics;
equal to the C++ library bit for bit, and bad input refused."""

import numpy as np
import pytest

import gaitlab
from conftest import read_csv, run_gaitlab

JOINTS = ["1", "2", "3", "4", "6"]


def columns(table, prefix):
    return np.column_stack([table[prefix + j] for j in JOINTS])


def test_default_parameters_are_the_papers():
    p = gaitlab.default_parameters()
    assert p["M6"] == 54.2 and p["L1"] == 0.55 and p["I6"] == 3.591 and p["g"] == 9.81
    assert gaitlab.Model().parameters == p
    assert gaitlab.parameter_units()["I1"][0] == "kg m^2"


def test_parameters_override_and_validate(tmp_path):
    m = gaitlab.Model({"M6": 60.0, "D2": 0.2})
    assert m.parameters["M6"] == 60.0 and m.parameters["D2"] == 0.2
    with pytest.raises(ValueError, match=r"unknown parameter 'mass' \(L0, L1"):
        gaitlab.Model({"mass": 1.0})
    with pytest.raises(ValueError, match="gaitlab model: .*M1"):
        gaitlab.Model({"M1": -1.0})
    ini = tmp_path / "p.ini"
    ini.write_text("[model]\nM6 = 61.5\n")
    assert gaitlab.Model.from_file(ini).parameters["M6"] == 61.5
    with pytest.raises(gaitlab.FileError, match="nope.ini"):
        gaitlab.Model.from_file(tmp_path / "nope.ini")


def test_inverse_dynamics_equals_the_cli_bit_for_bit(tmp_path):
    # gaitlab sample writes the analytic motion, gaitlab inverse its torques.
    run_gaitlab("sample", "--out", tmp_path / "kin.csv")
    run_gaitlab("inverse", "--in", tmp_path / "kin.csv", "--out", tmp_path / "T.csv")
    k = read_csv(tmp_path / "T.csv")
    q, qd, qdd = columns(k, "th"), columns(k, "thd"), columns(k, "thdd")
    torques = gaitlab.Model().inverse_dynamics(q, qd, qdd)
    assert torques.shape == q.shape and torques.dtype == np.float64
    assert np.array_equal(torques, columns(k, "T"))
    # One (5,) vector gives one (5,) vector, the same row.
    assert np.array_equal(gaitlab.Model().inverse_dynamics(q[7], qd[7], qdd[7]), torques[7])


def test_forward_dynamics_equals_the_cli_bit_for_bit(tmp_path):
    # gaitlab simulate writes thdd = forward dynamics of each sample's q, qd, T.
    run_gaitlab("sample", "--out", tmp_path / "kin.csv")
    run_gaitlab("inverse", "--in", tmp_path / "kin.csv", "--out", tmp_path / "T.csv")
    run_gaitlab("simulate", "--torques", tmp_path / "T.csv", "--out", tmp_path / "sim.csv")
    s = read_csv(tmp_path / "sim.csv")
    q, qd, torques = columns(s, "th"), columns(s, "thd"), columns(s, "T")
    assert np.array_equal(gaitlab.Model().forward_dynamics(q, qd, torques), columns(s, "thdd"))


def test_forward_dynamics_inverts_inverse_dynamics():
    # M qdd = Q - c - g solved by Cholesky: the residual is a few ulps of the
    # torques times the mass matrix's condition number (< 1e3 here).
    rng = np.random.default_rng(1)
    q = np.pi / 2 + rng.uniform(-0.5, 0.5, (50, 5))
    qd, qdd = rng.normal(0, 3, (50, 5)), rng.normal(0, 30, (50, 5))
    m = gaitlab.Model()
    back = m.forward_dynamics(q, qd, m.inverse_dynamics(q, qd, qdd))
    assert np.max(np.abs(back - qdd)) < 1e3 * 1e-13 * np.max(np.abs(qdd))


def test_kinematics_of_the_upright_pose():
    k = gaitlab.Model().kinematics(np.full(5, np.pi / 2))
    assert np.allclose(k["hip"], [0, 0.95], atol=1e-15)
    assert np.allclose(k["swing_toe"], [0.2, 0], atol=1e-15)
    many = gaitlab.Model().kinematics(np.full((4, 5), np.pi / 2))
    assert many["hip"].shape == (4, 2)


@pytest.mark.parametrize(
    "q, message",
    [
        (np.zeros((3, 4)), r"q: shape \(3, 4\) is not \(n, 5\)"),
        (np.zeros(4), r"q: shape \(4,\) is not \(n, 5\)"),
        (np.zeros((3, 5), dtype=complex), "q: dtype complex128 is not a real number type"),
        (np.array([["a"] * 5]), "q: dtype <U1 is not a real number type"),
        ([[0.0] * 5], "q: expected a numpy array of shape \\(n, 5\\), got list"),
        (np.array([[0, 0, np.nan, 0, 0.0]]), "q: row 0, column 2 is nan, not a finite number"),
    ],
)
def test_bad_arrays_are_refused_with_a_value_error(q, message):
    z = np.zeros((1, 5))
    with pytest.raises(ValueError, match=message):
        gaitlab.Model().inverse_dynamics(q, z, z)


def test_mismatched_shapes_are_refused():
    with pytest.raises(ValueError, match="q, qd and qdd must have the same shape"):
        gaitlab.Model().inverse_dynamics(np.zeros((3, 5)), np.zeros((2, 5)), np.zeros((3, 5)))
    # Integer arrays are numbers: accepted as float64.
    z = np.zeros((2, 5), dtype=np.int64)
    assert gaitlab.Model().inverse_dynamics(z + 1, z, z).dtype == np.float64
