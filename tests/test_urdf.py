import io
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
import yourdfpy

from rr4rr_pin import RobotParams, urdf_text
from rr4rr_pin.robot.closed_form import constants

CHECKED_IN = Path(__file__).resolve().parent.parent / "urdf" / "rr4rr.urdf"


def test_checked_in_urdf_is_the_generated_one():
    assert CHECKED_IN.read_text() == urdf_text(RobotParams()), "regenerate with rr4rr_pin.write_urdf"


def test_loads_in_yourdfpy_and_validates():
    robot = yourdfpy.URDF.load(io.StringIO(urdf_text()))
    assert robot.validate()
    assert robot.actuated_joint_names == ["J1", "J2", "J3", "P35", "J4", "P24"]


def test_inertias_and_coms_as_in_the_paper():
    p = RobotParams()
    model = pin.buildModelFromXML(urdf_text(p))
    body = {model.names[i]: model.inertias[i] for i in range(1, model.njoints)}
    assert body["J3"].mass == p.m3 and np.allclose(body["J3"].lever, [p.lG3, 0, 0], atol=1e-15)
    assert np.allclose(body["J3"].inertia, np.diag([p.IP3xx, p.IP3yy, p.IP3zz]), atol=1e-15)
    assert body["P24"].mass == p.m4 and np.allclose(body["P24"].lever, [p.lG4, 0, 0], atol=1e-15)
    assert np.allclose(body["P24"].inertia, np.diag([p.IP4xx, p.IP4yy, p.IP4zz]), atol=1e-15)
    # L5 and L6 have their COM on the J4 axis (x = y = 0 in frames parallel to it)
    assert np.allclose(body["P35"].lever[:2], 0, atol=1e-15)
    assert np.allclose(body["J4"].lever, 0, atol=1e-15) and body["J4"].mass == p.m6
    # total moving mass, and the gravity constant m_eq of Eq. (21) from Pinocchio's COMs
    assert sum(i.mass for i in body.values()) == p.m1 + p.m2 + p.m3 + p.m4 + p.m5 + p.m6
    data = model.createData()
    q = np.zeros(model.nv)
    z0 = pin.centerOfMass(model, data, q)[2]
    q[[2, 5]], q[3] = 0.3, -0.3  # bars down by 0.3 rad, coupler kept vertical
    total = sum(i.mass for i in body.values())
    drop = (pin.centerOfMass(model, data, q)[2] - z0) * total  # [kg m]
    assert drop == pytest.approx(-constants(p).m_eq * p.l3 * np.sin(0.3), abs=1e-13)


def test_every_link_has_visual_geometry():
    robot = yourdfpy.URDF.load(io.StringIO(urdf_text()))
    for name in ("base_link", "L1", "L2", "L3", "L4", "L5", "L6"):
        assert robot.link_map[name].visuals, name


def test_urdf_follows_the_parameters():
    p = RobotParams().replace(l3=0.7, m5=3.0)
    model = pin.buildModelFromXML(urdf_text(p))
    assert np.allclose(model.jointPlacements[model.getJointId("P35")].translation, [0.7, 0, 0])
    assert model.inertias[model.getJointId("P35")].mass == 3.0
