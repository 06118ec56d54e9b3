"""Known-answer tests of the RNEA + loop-closure projection on a model nobody here wrote.

The double pendulum of ``example-robot-data`` (``double_pendulum_simple.urdf``)
swings about x with its links along +z at q = 0, gravity along -z. Its
textbook dynamics, with c_i the COM distances, l1 the elbow distance and I_i
the moments about x through the COMs, is

    tau1 = M11 a1 + M12 a2 - h (2 v1 v2 + v2^2) - g ((m1 c1 + m2 l1) sin q1 + m2 c2 sin(q1 + q2))
    tau2 = M12 a1 + M22 a2 + h v1^2 - g m2 c2 sin(q1 + q2)

with M11 = I1 + I2 + m1 c1^2 + m2 (l1^2 + c2^2 + 2 l1 c2 cos q2), M12 = I2 + m2 (c2^2 + l1 c2 cos q2),
M22 = I2 + m2 c2^2 and h = m2 l1 c2 sin q2. The parameters are read from the URDF
with yourdfpy, a parser independent of Pinocchio's.
"""

from importlib.metadata import files

import numpy as np
import pinocchio as pin
import pytest
import yourdfpy

from rr4rr_pin.chain.closure import LoopClosure
from rr4rr_pin.chain.loops import LoopConstraint

ALPHA = 0.6  # rad, elbow angle at which the loop closure welds the pendulum


@pytest.fixture(scope="module")
def urdf_path():
    matches = [f for f in files("example-robot-data") if str(f).endswith("double_pendulum_simple.urdf")]
    assert matches, "example-robot-data ships double_pendulum_simple.urdf"
    return str(matches[0].locate())


@pytest.fixture(scope="module")
def textbook(urdf_path):
    urdf = yourdfpy.URDF.load(urdf_path, load_meshes=False)
    l1, l2 = urdf.link_map["link1"].inertial, urdf.link_map["link2"].inertial
    elbow = urdf.joint_map["joint2"].origin[:3, 3]
    return {
        "m1": l1.mass,
        "c1": l1.origin[2, 3],
        "I1": l1.inertia[0, 0],
        "m2": l2.mass,
        "c2": l2.origin[2, 3],
        "I2": l2.inertia[0, 0],
        "l1": elbow[2],
        "g": 9.81,
    }


def textbook_torques(p, q, v, a):
    m1, c1, i1, m2, c2, i2, l1, g = (p[k] for k in ("m1", "c1", "I1", "m2", "c2", "I2", "l1", "g"))
    m11 = i1 + i2 + m1 * c1**2 + m2 * (l1**2 + c2**2 + 2 * l1 * c2 * np.cos(q[1]))
    m12 = i2 + m2 * (c2**2 + l1 * c2 * np.cos(q[1]))
    m22 = i2 + m2 * c2**2
    h = m2 * l1 * c2 * np.sin(q[1])
    grav2 = g * m2 * c2 * np.sin(q[0] + q[1])
    tau1 = (
        m11 * a[0]
        + m12 * a[1]
        - h * (2 * v[0] * v[1] + v[1] ** 2)
        - g * (m1 * c1 + m2 * l1) * np.sin(q[0])
        - grav2
    )
    tau2 = m12 * a[0] + m22 * a[1] + h * v[0] ** 2 - grav2
    return np.array([tau1, tau2])


def test_rnea_matches_the_textbook(urdf_path, textbook):
    model = pin.buildModelFromUrdf(urdf_path)
    data = model.createData()
    rng = np.random.default_rng(0)
    for _ in range(200):
        q, v, a = rng.uniform(-3, 3, 2), rng.normal(size=2), rng.normal(size=2)
        assert np.abs(pin.rnea(model, data, q, v, a) - textbook_torques(textbook, q, v, a)).max() < 1e-12


@pytest.fixture(scope="module")
def welded(urdf_path):
    """The pendulum with its tip welded (point closure) to link 1 at elbow angle ALPHA."""
    model = pin.buildModelFromUrdf(urdf_path)
    data = model.createData()
    j1, j2 = model.getJointId("joint1"), model.getJointId("joint2")
    q = np.array([0.0, ALPHA])
    pin.framesForwardKinematics(model, data, q)
    tip = model.getFrameId("link3")
    where = data.oMi[j1].actInv(data.oMf[tip])  # the tip's placement seen from link 1
    model.addFrame(pin.Frame("tip_on_link1", j1, model.getFrameId("link1"), where, pin.FrameType.OP_FRAME))
    data = model.createData()
    assert model.idx_qs[j2] == 1
    return model, data, LoopClosure(model, [LoopConstraint("tip", "link3", "tip_on_link1")], data)


def test_loop_closure_solves_the_weld_and_projects_to_the_textbook(welded, textbook):
    model, data, loop = welded
    actuated, passive = np.array([0]), np.array([1])
    rng = np.random.default_rng(1)
    for _ in range(50):
        q1, v1, a1 = rng.uniform(-3, 3), rng.normal(), rng.normal()
        guess = np.array([q1, ALPHA + rng.uniform(-0.5, 0.5)])
        q, residual = loop.solve_passive(guess, passive)
        assert residual < 1e-13 and q[1] == pytest.approx(ALPHA, abs=1e-12)
        s = np.zeros((2, 1))
        s[actuated, 0] = 1.0
        s[passive] = loop.passive_velocity_map(q, actuated, passive)
        v = s @ [v1]
        a = np.array([a1, 0.0])
        a[passive] = loop.passive_acceleration(q, v, a, actuated, passive)
        assert np.abs(v[1]) < 1e-14 and np.abs(a[1]) < 1e-12
        tau = s.T @ pin.rnea(model, data, q, v, a)
        # textbook: the elbow is rigid, so tau1 is the first row with q2 = ALPHA and v2 = a2 = 0
        expected = textbook_torques(textbook, q, np.array([v1, 0.0]), np.array([a1, 0.0]))[0]
        assert tau[0] == pytest.approx(expected, abs=1e-12)
