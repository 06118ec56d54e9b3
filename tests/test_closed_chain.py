"""The generic closed-chain layer on inputs the RR-4R-R never gives it: nq != nv joints, bad sidecars."""

import dataclasses
import re
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from rr4rr_pin import ClosedChain, LoopDescription, ParameterError, PointToPointSpring, ShapeError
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
        (
            'actuated = ["crank"]\nreference = "zero"\n[[loop]]\nframe_a = "a"\nframe_b = "b"\n',
            "reference must be a list of nq numbers [rad or m] (the tree configuration in Pinocchio's q order)",
        ),
        (
            'actuated = ["crank"]\nreference = [0, nan, 0]\n[[loop]]\nframe_a = "a"\nframe_b = "b"\n',
            "reference[1] must be a finite number rad or m, got nan",
        ),
    ],
)
def test_bad_sidecars_name_what_is_wrong(tmp_path, text, message):
    path = tmp_path / "bad.loop.toml"
    path.write_text(text)
    with pytest.raises(ParameterError) as err:
        LoopDescription.load(path)
    assert message in str(err.value)


def test_a_reference_inside_a_loop_table_is_refused_with_where_it_goes(tmp_path):
    path = tmp_path / "late.loop.toml"
    path.write_text((EXAMPLES / "four_bar.loop.toml").read_text() + "reference = [0.0, 0.0, 0.0]\n")
    with pytest.raises(ParameterError) as err:
        LoopDescription.load(path)
    assert str(err.value).endswith(
        "loop 0 has unknown key(s) ['reference']; valid keys: ['name', 'frame_a', 'frame_b', 'type']; "
        "reference is a top-level key: put it before the first [[loop]]"
    )


def test_a_sidecar_round_trips_through_its_text(tmp_path):
    description = LoopDescription.load(EXAMPLES / "four_bar.loop.toml")
    path = tmp_path / "copy.loop.toml"
    path.write_text(description.to_toml())
    again = LoopDescription.load(path)
    assert again.actuated == description.actuated and again.loops == description.loops
    with_reference = dataclasses.replace(description, reference=(0.0, 0.1, -2.5e-7))
    path.write_text(with_reference.to_toml())
    assert LoopDescription.load(path).reference == (0.0, 0.1, -2.5e-7)  # repr of a float is TOML


def test_a_mechanism_that_cannot_close_is_refused():
    """Ground pivots 2 m apart, links 0.7 m long in all: no configuration closes the loop."""
    text = (EXAMPLES / "four_bar.urdf").read_text().replace('<origin xyz="0.30 0 0"', '<origin xyz="2.0 0 0"')
    model = pin.buildModelFromXML(text)
    with pytest.raises(ParameterError, match="does not assemble at its zero configuration pin.neutral"):
        ClosedChain(model, LoopDescription.load(EXAMPLES / "four_bar.loop.toml"))


def test_affine_map_memo_is_keyed_by_kinematics_only():
    """Robots that differ in inertia, payload or armature share the verified map; other geometry does not."""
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


# ------------------------------------------------------------- a URDF whose zero is not closed
#: Link angles [rad] of the example's open branch at crank = 0: coupler theta3_0, rocker theta4_0
#: (the rpy pitches of four_bar.urdf, see its comment).
THETA3_0, THETA4_0 = 0.7751933733103613, 1.369438406004566
OPEN = [0.0, THETA3_0, THETA4_0]  # q of the open branch when the joint origins carry no angle
CROSSED = [0.0, -THETA3_0, -THETA4_0]  # its mirror image about the ground line
ORDER = "crank q[0], coupler_pin q[1], rocker_pivot q[2]"


def open_zero_files(tmp_path: Path, reference: str = "") -> Path:
    """The example four-bar with its joint origins at zero angle, and a sidecar (with ``reference``).

    At q = 0 all four links lie along the ground line: the coupler ends at x = a + b = 0.45 m, the
    rocker at d + c = 0.55 m, a gap of 0.1 m that Newton cannot close (both passive joints move
    the pin B across the line, not along it: the passive Jacobian is singular there).
    """
    text = (EXAMPLES / "four_bar.urdf").read_text()
    for pitch in (THETA3_0, THETA4_0):
        origin = f'rpy="0 -{pitch!r} 0"'
        assert origin in text
        text = text.replace(origin, 'rpy="0 0 0"')
    (tmp_path / "zero.urdf").write_text(text)
    sidecar = (EXAMPLES / "four_bar.loop.toml").read_text().replace("four_bar.urdf", "zero.urdf")
    path = tmp_path / "zero.loop.toml"
    path.write_text(sidecar.replace("[[loop]]", reference + "[[loop]]", 1))  # a top-level key
    return path


def test_an_open_zero_configuration_is_refused_with_how_to_give_a_reference(tmp_path):
    with pytest.raises(ParameterError) as err:
        ClosedChain.from_files(loops=open_zero_files(tmp_path))
    message = str(err.value)
    assert message.startswith(
        "model 'four_bar' does not assemble at its zero configuration pin.neutral: Newton from it "
        "stops at a closure residual of 0.1 [m, rad]."  # the 0.1 m gap: d + c - a - b
    )
    assert "reference = [" in message and "from_files(" in message
    assert "ClosedChain(model, description, reference=q)" in message
    assert f"nq = 3 values [rad or m] in Pinocchio's q order ({ORDER})" in message


def test_a_reference_given_in_python_or_in_the_sidecar_gives_the_same_chain(tmp_path):
    """Both load the open branch; it is the shipped four-bar's mechanism, so its torques too."""
    gravity = (0.0, 0.0, -9.81)
    in_python = ClosedChain.from_files(loops=open_zero_files(tmp_path), gravity=gravity, reference=OPEN)
    sidecar = open_zero_files(tmp_path, f"reference = {OPEN!r}\n")
    in_file = ClosedChain.from_files(loops=sidecar, gravity=gravity)
    assert in_file.description.reference == tuple(OPEN)
    rng = np.random.default_rng(5)
    theta = np.sort(rng.uniform(-3, 3, 20))[:, None]
    theta_d, theta_dd = rng.normal(size=(20, 1)), rng.normal(size=(20, 1))
    a = in_python.inverse_dynamics(theta, theta_d, theta_dd, elements=[SPRING])
    b = in_file.inverse_dynamics(theta, theta_d, theta_dd, elements=[SPRING])
    assert np.abs(a - b).max() < 1e-12  # one computation from one reference: equal to rounding
    shipped = four_bar().inverse_dynamics(theta, theta_d, theta_dd, elements=[SPRING])
    assert np.abs(a - shipped).max() < 1e-10  # two Newton solves to 1e-12 m, torques ~10 N m
    offset = in_file.closed_configuration(theta) - four_bar().closed_configuration(theta)
    assert np.abs(offset - OPEN).max() < 1e-10  # the same link angles, counted from other zeros


def test_a_reference_argument_overrides_the_sidecar(tmp_path):
    """The sidecar says the open branch, the argument the crossed one: the argument wins."""
    sidecar = open_zero_files(tmp_path, f"reference = {OPEN!r}\n")
    crossed = ClosedChain.from_files(loops=sidecar, reference=CROSSED)
    assert np.abs(crossed.reference - CROSSED).max() < 1e-12
    assert np.abs(ClosedChain.from_files(loops=sidecar).reference - OPEN).max() < 1e-12


def test_a_given_reference_that_does_not_assemble_is_named_as_given(tmp_path):
    sidecar = open_zero_files(tmp_path, "reference = [0.0, 0.0, 0.0]\n")
    with pytest.raises(ParameterError) as err:
        ClosedChain.from_files(loops=sidecar)
    message = str(err.value)
    assert "does not assemble at the given reference (the loop file's reference)" in message
    assert "reference = [" in message and "from_files(" in message
    with pytest.raises(ParameterError, match=re.escape("at the given reference (reference= argument)")):
        ClosedChain.from_files(loops=sidecar, reference=[0.0, 0.0, 0.0])


def test_a_reference_of_the_wrong_length_is_refused_naming_nq(tmp_path):
    with pytest.raises(ShapeError) as err:
        ClosedChain.from_files(loops=open_zero_files(tmp_path), reference=OPEN[:2])
    assert str(err.value) == (
        f"reference must have shape (nq,) = (3,) for model 'four_bar', got (2,); Pinocchio's q order: {ORDER}"
    )
    with pytest.raises(ParameterError) as err:
        ClosedChain.from_files(loops=open_zero_files(tmp_path, f"reference = {OPEN + [0.0]!r}\n"))
    assert str(err.value) == (
        "the loop description's reference has 4 values, but model 'four_bar' has nq = 3; "
        f"Pinocchio's q order: {ORDER}"
    )


def test_energy_total_is_the_sum_of_its_parts():
    chain = four_bar()
    theta, theta_d = np.array([[0.3], [1.7], [-2.0]]), np.array([[2.0], [0.0], [-1.0]])
    energy = chain.energy(theta, theta_d, [SPRING])
    assert sorted(energy) == ["elastic", "gravity", "kinetic", "total"]
    assert all(e.shape == (3,) for e in energy.values())
    parts = energy["kinetic"] + energy["gravity"] + energy["elastic"]
    assert np.abs(energy["total"] - parts).max() < 1e-12  # a sum of three terms of ~1 J
    assert energy["kinetic"][1] == 0.0 and energy["kinetic"][0] > 0  # at rest / moving
    one = chain.energy(theta[0], theta_d[0], [SPRING])
    assert isinstance(one["total"], float) and abs(one["total"] - energy["total"][0]) < 1e-12


def test_the_chains_page_example_runs():
    page = (Path(__file__).resolve().parent.parent / "docs" / "chains.md").read_text()
    blocks = re.findall(r"^```python\n(.*?)^```$", page, re.M | re.S)
    assert len(blocks) == 2
    for block in blocks:
        exec(compile(block, "docs/chains.md", "exec"), {})  # noqa: S102 - our own documentation
