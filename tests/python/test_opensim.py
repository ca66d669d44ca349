"""The OpenSim export read back by an XML parser: the model's data are the
lab's parameters, and its joints, driven by the .mot's joint angles, put the
body where the lab's kinematics do."""

import xml.etree.ElementTree as ET

import numpy as np

import gaitlab
from conftest import run_gaitlab


def read_storage(path):
    with open(path) as f:
        header = []
        for line in f:
            if line.strip() == "endheader":
                break
            header.append(line.strip())
        names = f.readline().split()
        rows = np.array([[float(c) for c in line.split()] for line in f if line.strip()])
    return header, names, rows


def vec(text):
    return np.array([float(v) for v in text.split()])


def test_exported_model_and_motion_match_the_lab(tmp_path, plan_dir):
    run_gaitlab("export-opensim", "--plan", plan_dir, "--out", tmp_path / "osim")
    model = ET.parse(tmp_path / "osim" / "model.osim").getroot().find("Model")
    p = gaitlab.Model().parameters
    bodies = {b.get("name"): b for b in model.find("BodySet/objects")}
    expected = {"shank_stance": ("M1", "D1", "I1", 1), "thigh_stance": ("M2", "D2", "I2", 1),
                "hat": ("M6", "D6", "I6", 1), "thigh_swing": ("M3", "D3", "I3", -1),
                "shank_swing": ("M4", "D4", "I4", -1)}
    for name, (mass, com, inertia, side) in expected.items():
        b = bodies[name]
        assert float(b.find("mass").text) == p[mass]
        assert np.array_equal(vec(b.find("mass_center").text), [0, side * p[com], 0])
        assert vec(b.find("inertia").text)[2] == p[inertia]
    assert np.array_equal(vec(model.find("gravity").text), [0, -p["g"], 0])
    assert list(bodies) == ["shank_stance", "thigh_stance", "hat", "thigh_swing", "shank_swing"]

    # Forward kinematics of the parsed chain: each joint rotates its child
    # by its coordinate about z at the parent frame's offset.
    joints = list(model.find("JointSet/objects"))
    header, names, rows = read_storage(tmp_path / "osim" / "motion.mot")
    assert "inDegrees=yes" in header
    plan = gaitlab.Plan.load(plan_dir)
    t = plan.trajectory(201)
    kin = gaitlab.Model().kinematics(t["q"])
    for i in range(0, 201, 20):
        angle, origin, frames = 0.0, np.zeros(2), {"ground": (0.0, np.zeros(2))}
        for joint in joints:
            coordinate = joint.find("coordinates/Coordinate").get("name")
            offsets = {f.get("name"): f for f in joint.find("frames")}
            parent_offset = offsets[joint.find("socket_parent_frame").text]
            parent = parent_offset.find("socket_parent").text.split("/")[-1]
            child = offsets[joint.find("socket_child_frame").text].find("socket_parent").text
            pa, po = frames[parent]
            location = vec(parent_offset.find("translation").text)[:2]
            c, s = np.cos(pa), np.sin(pa)
            at = po + np.array([c * location[0] - s * location[1], s * location[0] + c * location[1]])
            frames[child.split("/")[-1]] = (pa + np.radians(rows[i, names.index(coordinate)]), at)
        # The hip is the HAT's origin; the swing ankle (0, -L4) on the shank.
        assert np.allclose(frames["hat"][1], kin["hip"][i], atol=1e-12)
        a, o = frames["shank_swing"]
        ankle = o + np.array([np.sin(a) * p["L4"], -np.cos(a) * p["L4"]])
        assert np.allclose(ankle, kin["swing_ankle"][i], atol=1e-12)

    # The moments are the plan's torques in chain order, unchanged.
    _, names, moments = read_storage(tmp_path / "osim" / "inverse_dynamics.sto")
    assert names[1:] == [c + "_moment" for c in ["ankle_angle_stance", "knee_angle_stance",
                                                 "hip_angle_stance", "hip_angle_swing",
                                                 "knee_angle_swing"]]
    assert np.array_equal(moments[:, 1:], t["T"][:, [0, 1, 4, 2, 3]])
