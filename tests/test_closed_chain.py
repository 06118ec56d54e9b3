"""The generic closed-chain layer on inputs the RR-4R-R never gives it: nq != nv joints, bad sidecars."""

import numpy as np
import pinocchio as pin
import pytest

from rr4rr_pin import ClosedChain, LoopDescription, ParameterError, PointToPointSpring
from rr4rr_pin.chain.examples import EXAMPLES, four_bar

SPRING = PointToPointSpring("spring_ground", "spring_coupler", stiffness=300.0, free_length=0.15)


def continuous_rocker_chain():
    """The four-bar with its passive rocker pivot made continuous: nq = 3 + 1 > nv = 3."""
    text = (EXAMPLES / "four_bar.urdf").read_text()
    text = text.replace(
        '<joint name="rocker_pivot" type="revolute">', '<joint name="rocker_pivot" type="continuous">'
    )
    model = pin.buildModelFromXML(text)
    assert (model.nq, model.nv) == (4, 3)
    return ClosedChain(model, LoopDescription.load(EXAMPLES / "four_bar.loop.toml"), gravity=(0, 0, -9.81))


def test_a_continuous_passive_joint_gives_the_same_dynamics():
    """pin.integrate and pin.neutral carry the solve: the (cos, sin) joint gives the revolute one's torques."""
    plain, continuous = four_bar(), continuous_rocker_chain()
    assert continuous.affine_map is None  # no affine shortcut where nq != nv
    rng = np.random.default_rng(3)
    theta = np.sort(rng.uniform(-3, 3, 25))[:, None]
    theta_d, theta_dd = rng.normal(size=(25, 1)), rng.normal(size=(25, 1))
    a = plain.inverse_dynamics(theta, theta_d, theta_dd, elements=[SPRING])
    b = continuous.inverse_dynamics(theta, theta_d, theta_dd, elements=[SPRING])
    assert np.abs(a - b).max() < 1e-10  # two Newton solves to 1e-14 m on one mechanism
    q = continuous.closed_configuration(theta)
    assert (
        np.abs(np.hypot(q[:, 2], q[:, 3]) - 1).max() < 1e-14
    )  # a unit complex number, as Pinocchio keeps it
    ea = plain.energy(theta[:3], theta_d[:3], [SPRING])["total"]
    eb = continuous.energy(theta[:3], theta_d[:3], [SPRING])["total"]
    assert np.abs(ea - eb).max() < 1e-12


def test_forward_dynamics_with_a_continuous_joint_inverts_the_inverse():
    chain = continuous_rocker_chain()
    theta, theta_d, theta_dd = np.array([[0.4], [1.2]]), np.array([[2.0], [-1.0]]), np.array([[3.0], [0.5]])
    tau = chain.inverse_dynamics(theta, theta_d, theta_dd, elements=[SPRING])
    assert np.abs(chain.forward_dynamics(theta, theta_d, tau, elements=[SPRING]) - theta_dd).max() < 1e-8


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ('actuated = ["crank"]\n', "needs at least one [[loop]] table"),
        (
            'actuated = "crank"\n[[loop]]\nframe_a = "a"\nframe_b = "b"\n',
            "actuated must be a list of joint names",
        ),
        ('actuated = ["crank"]\n[[loop]]\nframe_a = "a"\n', "loop 0 needs 'frame_b'"),
        (
            'actuated = ["crank"]\n[[loop]]\nframe_a = "a"\nframe_b = "b"\ntype = "hinge"\n',
            "type must be one of",
        ),
        ('actuated = ["crank"]\nloops = 3\n', "unknown key(s) ['loops']"),
        ('actuated = ["crank", "crank"]\n[[loop]]\nframe_a = "a"\nframe_b = "b"\n', "must be distinct"),
        ("actuated = [\n", "cannot parse"),
    ],
)
def test_bad_sidecars_name_what_is_wrong(tmp_path, text, message):
    path = tmp_path / "bad.loop.toml"
    path.write_text(text)
    with pytest.raises(ParameterError) as err:
        LoopDescription.load(path)
    assert message in str(err.value)


def test_a_sidecar_round_trips_through_its_text(tmp_path):
    description = LoopDescription.load(EXAMPLES / "four_bar.loop.toml")
    path = tmp_path / "copy.loop.toml"
    path.write_text(description.to_toml())
    again = LoopDescription.load(path)
    assert again.actuated == description.actuated and again.loops == description.loops


def test_a_mechanism_that_cannot_close_is_refused():
    """Ground pivots 2 m apart, links 0.7 m long in all: no configuration closes the loop."""
    text = (EXAMPLES / "four_bar.urdf").read_text().replace('<origin xyz="0.30 0 0"', '<origin xyz="2.0 0 0"')
    model = pin.buildModelFromXML(text)
    with pytest.raises(ParameterError, match="does not assemble at its reference configuration"):
        ClosedChain(model, LoopDescription.load(EXAMPLES / "four_bar.loop.toml"))


def test_affine_map_memo_is_keyed_by_kinematics_only():
    """Robots that differ in inertia, payload or armature share the verified map; other geometry does not."""
    import dataclasses

    from rr4rr_pin.chain import closed_chain as cc
    from rr4rr_pin.chain.closed_chain import kinematic_key
    from rr4rr_pin.robot.model import Robot
    from rr4rr_pin.robot.params import RobotParams

    paper = RobotParams()
    heavy = dataclasses.replace(paper.with_payload(4.0), armature=(1e-3, 2e-3, 3e-3, 4e-4))
    longer = dataclasses.replace(paper, l3=paper.l3 * 1.1)
    robots = {name: Robot(p) for name, p in (("paper", paper), ("heavy", heavy), ("longer", longer))}
    keys = {name: kinematic_key(r.model, r.description, r.reference, 6) for name, r in robots.items()}
    assert keys["paper"] == keys["heavy"] != keys["longer"]
    cc._AFFINE_CACHE.clear()  # the memo gives what a fresh check gives, bit for bit
    for name, r in robots.items():
        fresh = r._check_affine_map(6)
        assert fresh is not None
        assert all(np.array_equal(a, b) for a, b in zip(fresh, r.affine_map)), name
    assert not robots["paper"].affine_map[1].flags.writeable


def test_the_affine_memo_sees_a_joint_axis():
    """Two chains that differ only in a passive joint's axis (not in its type's name) get two keys."""
    from rr4rr_pin.chain.closed_chain import kinematic_key

    text = (EXAMPLES / "four_bar.urdf").read_text()
    description = LoopDescription.load(EXAMPLES / "four_bar.loop.toml")
    keys = set()
    for axis in ("0 -1 0", "0 -0.6 0.8", "-1 0 0"):
        rocker = '<origin xyz="0.30 0 0" rpy="0 -1.369438406004566 0"/>\n    <axis xyz="0 -1 0"/>'
        assert rocker in text
        tilted = text.replace(rocker, rocker.replace("0 -1 0", axis))
        model = pin.buildModelFromXML(tilted)
        keys.add(kinematic_key(model, description, pin.neutral(model), 6))
    assert len(keys) == 3
