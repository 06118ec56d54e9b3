"""ClosedChain against an independent Lagrange model (tests/lagrange.py: yourdfpy + sympy, no Pinocchio).

Two example chains, each over a sampled motion:

* the four-bar crank-rocker (``four_bar()``), a full crank turn at a
  non-uniform speed, ``theta = w t + A sin(w t)``;
* the five-bar (``five_bar()``), a closed Lissajous path of both shoulders
  inside the working box ``|shoulder_i| <= 0.5`` rad.

Compared: the closed configurations (both reach every sample by continuation
from the URDF's zero configuration), the inverse dynamics with gravity alone,
with point-to-point springs (with offsets) and with joint springs, and the
five-bar's forward dynamics driven by the Lagrange model's torques. The
Lagrange model is itself checked on the four-bar against the Newton-Euler
matrix method of tests/test_four_bar.py.
"""

from __future__ import annotations

import re

import numpy as np
import pinocchio as pin
import pytest
from lagrange import LagrangeModel
from test_four_bar import crank_torque, textbook  # noqa: F401 - textbook is a fixture

from rr4rr_pin.chain import PointToPointSpring, joint_spring
from rr4rr_pin.chain.examples import EXAMPLES, five_bar, four_bar

N = 240  # samples of each motion
PERIOD = 1.2  # [s]


def four_bar_motion(n=N):
    """A full crank turn at a non-uniform speed: theta = w t + 0.6 sin(w t), w = 2 pi / PERIOD."""
    w = 2 * np.pi / PERIOD
    t = PERIOD * np.arange(n) / n
    theta = w * t + 0.6 * np.sin(w * t)
    theta_d = w * (1 + 0.6 * np.cos(w * t))  # from 0.4 w to 1.6 w: 2.1 to 8.4 rad/s
    theta_dd = -0.6 * w**2 * np.sin(w * t)
    return theta[:, None], theta_d[:, None], theta_dd[:, None]


def five_bar_motion(n=N):
    """A closed path of both shoulders (a 1:2 Lissajous figure) inside |shoulder_i| <= 0.5 rad."""
    w = 2 * np.pi / PERIOD
    t = PERIOD * np.arange(n) / n
    amp, freq, phase, mid = (
        np.array([0.4, 0.35]),
        np.array([1.0, 2.0]),
        np.array([0.0, 0.7]),
        np.array([0.05, -0.1]),
    )
    arg = w * freq * t[:, None] + phase
    theta = mid + amp * np.sin(arg)
    theta_d = amp * w * freq * np.cos(arg)
    theta_dd = -amp * (w * freq) ** 2 * np.sin(arg)
    return theta, theta_d, theta_dd


# Loads: (PointToPointSpring arguments, joint springs) per chain; the Lagrange model takes the same
# numbers as tuples (frame_a, offset_a, frame_b, offset_b, k, l0) and (joint, k, q0).
SPRINGS = {
    "four_bar": [("spring_ground", (0.01, 0.0, -0.02), "spring_coupler", (0.0, 0.01, 0.015), 300.0, 0.15)],
    "five_bar": [
        ("spring_ground_1", (0.01, 0.0, -0.02), "spring_distal_1", (-0.02, 0.0, 0.01), 50.0, 0.10),
        ("spring_ground_2", (0.0, 0.0, 0.0), "spring_distal_2", (0.0, 0.0, 0.0), 50.0, 0.10),
    ],
}
JOINT_SPRINGS = {
    "four_bar": [("coupler_pin", 2.0, 0.3), ("rocker_pivot", 1.5, -0.2)],
    "five_bar": [("elbow_1", 1.0, 0.2), ("shoulder_2", 0.8, -0.1)],
}
LOADS = {"gravity": (False, False), "springs": (True, False), "springs+joint_springs": (True, True)}


def elements(name, with_springs, with_joint_springs):
    """The ClosedChain elements and the Lagrange model's tuples of one load case."""
    springs = SPRINGS[name] if with_springs else []
    joints = JOINT_SPRINGS[name] if with_joint_springs else []
    pin_elements = [
        PointToPointSpring(a, b, k, l0, offset_a=oa, offset_b=ob) for a, oa, b, ob, k, l0 in springs
    ]
    pin_elements += [joint_spring(j, k, q0) for j, k, q0 in joints]
    return pin_elements, springs, joints


@pytest.fixture(scope="module")
def models():
    """Per chain: the ClosedChain, the Lagrange model from the same sidecar, and the motion."""
    return {
        "four_bar": (
            four_bar(),
            LagrangeModel.from_sidecar(EXAMPLES / "four_bar.loop.toml"),
            four_bar_motion(),
        ),
        "five_bar": (
            five_bar(),
            LagrangeModel.from_sidecar(EXAMPLES / "five_bar.loop.toml"),
            five_bar_motion(),
        ),
    }


# ---------------------------------------------------------------------------------- the models
def test_the_lagrange_model_reads_the_chain_as_pinocchio_does(models):
    for name, (chain, lagrange, _) in models.items():
        model = chain.model
        assert lagrange.joints == [model.names[j] for j in range(1, model.njoints)], name
        assert lagrange.actuated.tolist() == chain.actuated_q.tolist(), name
        assert np.abs(lagrange.reference - chain.reference).max() < 1e-15, "both close the zero configuration"
    # the explicit constructor of the API, as other tests use it
    explicit = LagrangeModel(
        EXAMPLES / "five_bar.urdf", ["shoulder_1", "shoulder_2"], [("cut_distal_1", "cut_distal_2")]
    )
    assert explicit.joints == ["shoulder_1", "elbow_1", "shoulder_2", "elbow_2"]


def test_the_motions_cover_a_turn_and_a_closed_path_in_the_working_box():
    theta, theta_d, _ = four_bar_motion()
    assert theta[0, 0] == 0.0 and 2 * np.pi - theta[-1, 0] < 0.1 and theta_d.min() > 2.0, (
        "a whole turn, forwards"
    )
    assert np.ptp(theta_d) > 6.0, "at a non-uniform speed"
    theta, _, _ = five_bar_motion()
    assert np.abs(theta).max() <= 0.5 and np.ptp(theta, axis=0).min() > 0.6


# ---------------------------------------------------------------------------------- positions
@pytest.mark.parametrize("name", ["four_bar", "five_bar"])
def test_closed_configurations_agree(models, name):
    chain, lagrange, (theta, _, _) = models[name]
    q_lagrange = lagrange.closed(theta)
    q_pin = chain.closed_configuration(theta)
    # Both Newton solves stop at a closure residual ~1e-14 m; with a passive Jacobian whose smallest
    # singular value is ~0.1 m the angles agree to ~1e-13 rad (1e-15 four-bar, 1.1e-14 five-bar measured).
    assert np.abs(q_lagrange - q_pin).max() < 1e-10
    assert np.ptp(q_pin, axis=0).min() > 0.3, "every joint moves"


@pytest.mark.parametrize("name", ["four_bar", "five_bar"])
def test_spring_lengths_agree(models, name):
    chain, lagrange, (theta, _, _) = models[name]
    q = chain.closed_configuration(theta)
    pin_elements, springs, _ = elements(name, True, False)
    for element, spring in zip(pin_elements, springs):
        expected = element.length(chain.model, chain.data, q)
        assert np.abs(lagrange.spring_length(theta, spring) - expected).max() < 1e-12
        assert np.ptp(expected) > 0.02, "the spring works over the motion"


# ---------------------------------------------------------------------------------- inverse dynamics
@pytest.mark.parametrize("load", LOADS)
@pytest.mark.parametrize("name", ["four_bar", "five_bar"])
def test_inverse_dynamics_agrees(models, name, load):
    chain, lagrange, motion = models[name]
    pin_elements, springs, joints = elements(name, *LOADS[load])
    tau_pin = chain.inverse_dynamics(*motion, elements=pin_elements)
    tau = lagrange.torques(*motion, springs=springs, joint_springs=joints)
    assert tau.shape == tau_pin.shape == motion[0].shape
    # Torques up to 19 N m, both sides exact to round-off (RNEA and a pseudo-inverse; lambdified
    # Lagrange terms and a small solve): 1e-15 to 1.1e-14 relative measured (2e-14 N m); 1e-9
    # relative is the bound.
    scale = np.abs(tau_pin).max()
    assert np.abs(tau - tau_pin).max() < 1e-9 * scale
    assert np.ptp(tau_pin, axis=0).min() > 0.5, "the motion loads every actuator"


def test_the_lagrange_model_matches_newton_euler_on_the_four_bar(textbook):  # noqa: F811 - the fixture
    lagrange = LagrangeModel.from_sidecar(EXAMPLES / "four_bar.loop.toml")
    theta, theta_d, theta_dd = four_bar_motion(72)
    spring, couple = (300.0, 0.15), (2.0, 0.3)
    for springs, joints, kwargs in (
        ((), (), {}),
        (
            [("spring_ground", (0, 0, 0), "spring_coupler", (0, 0, 0), *spring)],
            [("coupler_pin", *couple)],
            {},
        ),
    ):
        if springs:
            kwargs = {"spring": spring, "couple": couple}
        tau = lagrange.torques(theta, theta_d, theta_dd, springs=springs, joint_springs=joints)[:, 0]
        expected = [
            crank_torque(textbook, *s, **kwargs) for s in zip(theta[:, 0], theta_d[:, 0], theta_dd[:, 0])
        ]
        # A 9x9 Newton-Euler solve per sample against the reduced Lagrange equations: round-off
        # (1.6e-13 N m measured on torques up to 18 N m); 1e-9 relative is the bound.
        assert np.abs(tau - expected).max() < 1e-9 * np.abs(expected).max()


# ---------------------------------------------------------------------------------- forward dynamics
@pytest.mark.parametrize("load", ["gravity", "springs+joint_springs"])
def test_five_bar_forward_dynamics_inverts_the_lagrange_torques(models, load):
    chain, lagrange, (theta, theta_d, theta_dd) = models["five_bar"]
    pin_elements, springs, joints = elements("five_bar", *LOADS[load])
    tau = lagrange.torques(theta, theta_d, theta_dd, springs=springs, joint_springs=joints)
    back = chain.forward_dynamics(theta, theta_d, tau, elements=pin_elements)
    # Pinocchio's constrained ABA (proximal, converged to 1e-12) on accelerations up to 38 rad/s^2:
    # 4e-13 rad/s^2 measured (1e-14 relative); 1e-9 relative is the bound.
    assert np.abs(back - theta_dd).max() < 1e-9 * np.abs(theta_dd).max()


# ---------------------------------------------------------------------------------- the five-bar example
def test_the_five_bar_example_is_as_documented(models):
    chain, lagrange, _ = models["five_bar"]
    assert chain.model.name == "five_bar" and chain.model.nq == 4
    assert list(chain.description.actuated) == ["shoulder_1", "shoulder_2"]
    assert np.abs(chain.closure_residual(chain.neutral())).max() < 1e-15, "the zero configuration assembles"
    # The working box assembles everywhere, elbows out, clear of the singularities: the distal links
    # at P between 69 and 155 degrees, |det| of the passive Jacobian (elbow_1, elbow_2) >= 0.027 m^2.
    grid = np.linspace(-0.5, 0.5, 11)
    theta = np.array([(a, b) for a in grid for b in grid])
    q = lagrange.closed(theta)
    model = chain.model
    data = model.createData()
    angles, dets = [], []
    for qi in q:
        pin.framesForwardKinematics(model, data, qi)
        p = data.oMf[model.getFrameId("cut_distal_1")].translation[[0, 2]]
        b1 = data.oMi[model.getJointId("elbow_1")].translation[[0, 2]]
        b2 = data.oMi[model.getJointId("elbow_2")].translation[[0, 2]]
        u, v = b1 - p, b2 - p
        angles.append(np.degrees(np.arccos(u @ v / np.linalg.norm(u) / np.linalg.norm(v))))
        dets.append(abs(u[0] * v[1] - u[1] * v[0]))
        assert b1[0] < 0.1 < b2[0] and p[1] > max(b1[1], b2[1]), "elbows out, P above them"
    assert 68.0 < min(angles) < 70.0 and 154.0 < max(angles) < 156.0
    assert 0.026 < min(dets) < 0.028
    # The documented spring on each side (50 N/m, 0.10 m) balances much of the weight: the static
    # shoulder torques over the box drop from 2.03 to 0.84 N m at most (rms 1.52 to 0.38).
    zero = np.zeros_like(theta)
    springs = [("spring_ground_1", (0, 0, 0), "spring_distal_1", (0, 0, 0), 50.0, 0.10)]
    springs.append(("spring_ground_2", (0, 0, 0), "spring_distal_2", (0, 0, 0), 50.0, 0.10))
    weight = lagrange.torques(theta, zero, zero)
    balanced = lagrange.torques(theta, zero, zero, springs=springs)
    assert np.abs(weight).max() == pytest.approx(2.03, abs=0.005)
    assert np.abs(balanced).max() == pytest.approx(0.84, abs=0.005)
    assert np.sqrt((weight**2).mean()) == pytest.approx(1.52, abs=0.005)
    assert np.sqrt((balanced**2).mean()) == pytest.approx(0.38, abs=0.005)


# ---------------------------------------------------------------------------------- refusals
@pytest.mark.parametrize(
    ("old", "new", "message"),
    [
        ('<axis xyz="0 -1 0"/>', '<axis xyz="0 0 1"/>', "turns about [0.0, 0.0, 1.0], not +-y"),
        (
            'rpy="0 -2.356194490192345 0"',
            'rpy="0.1 -2.356194490192345 0"',
            "rotates about another axis than y",
        ),
        ('type="revolute"', 'type="prismatic"', "only revolute, continuous and fixed joints"),
    ],
)
def test_a_chain_that_is_not_planar_is_refused(tmp_path, old, new, message):
    urdf = tmp_path / "bent.urdf"
    urdf.write_text((EXAMPLES / "five_bar.urdf").read_text().replace(old, new, 1))
    with pytest.raises(ValueError, match=re.escape(message)):
        LagrangeModel(urdf, ["shoulder_1", "shoulder_2"], [("cut_distal_1", "cut_distal_2")])


def test_bad_names_and_shapes_are_refused(models):
    urdf = EXAMPLES / "five_bar.urdf"
    with pytest.raises(ValueError, match="'motor' is not a moving joint"):
        LagrangeModel(urdf, ["motor", "shoulder_2"], [("cut_distal_1", "cut_distal_2")])
    with pytest.raises(ValueError, match="'nowhere' is neither a link nor a joint"):
        LagrangeModel(urdf, ["shoulder_1", "shoulder_2"], [("cut_distal_1", "nowhere")])
    with pytest.raises(ValueError, match="2 planar equations for 3 passive joints"):
        LagrangeModel(urdf, ["shoulder_1"], [("cut_distal_1", "cut_distal_2")])
    _, lagrange, _ = models["five_bar"]
    with pytest.raises(ValueError, match=re.escape("theta must have shape (N, 2), got (2,)")):
        lagrange.closed(np.zeros(2))
