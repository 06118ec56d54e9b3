"""The generic closed-chain layer on a second mechanism: the four-bar crank-rocker example.

Every check compares :class:`rr4rr_pin.chain.ClosedChain` (Pinocchio's RNEA,
constraint Jacobians and constrained ABA) with an independent textbook
computation (Norton, *Design of Machinery*): the closed-form position
analysis (Freudenstein, Ch. 4), the velocity and acceleration analysis
(Ch. 6-7) and the planar Newton-Euler matrix method (Ch. 11: nine linear
equations in the eight pin-force components and the input torque). The
textbook side gets its parameters from the URDF through ``yourdfpy``, a
parser independent of Pinocchio's, and uses Pinocchio only to find a joint's
index in ``q``.

Planar vectors are complex numbers ``X + iY`` with ``X = x`` and ``Y = z``
(the URDF's joint axes are -y, so angles are counter-clockwise in that view).
The absolute link angles of the textbook are theta2 (crank), theta3
(coupler) and theta4 (rocker), measured from the ground line O2 -> O4.

About the assembly branch: the URDF's zero configuration is assembled on the
open branch, and it is the chain's reference. ``closed_configuration``
reaches every sample by continuation from the reference (the first) or from
the previous sample, in crank steps of at most ``CONTINUATION_STEP``, so any
batch, ordered or not, and any single state, stays on the open branch with
continuous angles (the last test walks a whole turn state by state).
"""

from __future__ import annotations

import re

import numpy as np
import pytest
import yourdfpy
from scipy.integrate import solve_ivp

from rr4rr_pin.chain import ClosedChain, PointToPointSpring, joint_spring
from rr4rr_pin.chain.examples import EXAMPLES, four_bar
from rr4rr_pin.errors import ParameterError

G = 9.81  # [m/s^2], the example's default gravity, along -z (planar -Y)
# Samples per crank turn of the batched tests (steps of 2 pi / 144 = 0.044 rad).
N_TURN = 144
SPRING = {"stiffness": 300.0, "free_length": 0.15}  # [N/m], [m]: equilibrium near theta2 = -0.1 rad
COUPLE = {"stiffness": 2.0, "rest": 0.3}  # [N m/rad], [rad]: a torsional spring at the coupler pin


def wrap(angle):
    """Angles [rad] wrapped into [-pi, pi)."""
    return (np.asarray(angle) + np.pi) % (2 * np.pi) - np.pi


def pitch(origin):
    """The rotation angle about +y [rad] of a 4x4 URDF origin that rotates about y only."""
    rot = origin[:3, :3]
    assert np.allclose(rot[1], [0, 1, 0]) and np.allclose(rot[:, 1], [0, 1, 0]), "a rotation about y"
    return float(np.arctan2(rot[0, 2], rot[0, 0]))


def planar(origin):
    """The x-z position of a 4x4 URDF origin as a complex number ``x + i z`` [m]; it must lie in y = 0."""
    x, y, z = origin[:3, 3]
    assert y == 0.0, "the mechanism lies in the plane y = 0"
    return complex(x, z)


# ---------------------------------------------------------------------------------- the textbook side
@pytest.fixture(scope="module")
def textbook():
    """The four-bar's parameters, read from the URDF by yourdfpy."""
    urdf = yourdfpy.URDF.load(str(EXAMPLES / "four_bar.urdf"), load_meshes=False)
    joints, links = urdf.joint_map, urdf.link_map
    for name in ("crank", "coupler_pin", "rocker_pivot"):
        assert np.allclose(joints[name].axis, [0, -1, 0]), f"{name} turns about -y"
    p = {
        "a": planar(joints["coupler_pin"].origin).real,
        "b": planar(joints["cut_coupler_fixed"].origin).real,
        "c": planar(joints["cut_rocker_fixed"].origin).real,
        "d": planar(joints["rocker_pivot"].origin).real,
        # a pitch of -theta turns the child's x axis by +theta about -y
        "theta3_0": -pitch(joints["coupler_pin"].origin),
        "theta4_0": -pitch(joints["rocker_pivot"].origin),
        "S": planar(joints["spring_ground_fixed"].origin),  # spring end on the ground, world [m]
        "P": planar(joints["spring_coupler_fixed"].origin),  # spring end on the coupler, its frame [m]
    }
    assert planar(joints["crank"].origin) == 0 and pitch(joints["crank"].origin) == 0, "O2 at the origin"
    assert planar(joints["coupler_pin"].origin).imag == 0 and planar(joints["rocker_pivot"].origin).imag == 0
    for i, link in ((2, "crank_link"), (3, "coupler_link"), (4, "rocker_link")):
        inertial = links[link].inertial
        assert np.allclose(inertial.origin[:3, :3], np.eye(3)), "principal axes along the link frame"
        com = planar(inertial.origin)
        assert com.imag == 0, "COM on the pin line"
        p[f"m{i}"], p[f"r{i}"], p[f"I{i}"] = inertial.mass, com.real, inertial.inertia[1, 1]
    return p


def position(p, theta2):
    """Norton eq. 4.10 and 4.13, open branch: absolute coupler and rocker angles theta3, theta4 [rad]."""
    a, b, c, d = p["a"], p["b"], p["c"], p["d"]
    k1, k2, k3 = d / a, d / c, (a**2 - b**2 + c**2 + d**2) / (2 * a * c)
    k4, k5 = d / b, (c**2 - d**2 - a**2 - b**2) / (2 * a * b)
    cos2, sin2 = np.cos(theta2), np.sin(theta2)
    A, B, C = cos2 - k1 - k2 * cos2 + k3, -2 * sin2, k1 - (k2 + 1) * cos2 + k3
    D, E, F = cos2 - k1 + k4 * cos2 + k5, -2 * sin2, k1 + (k4 - 1) * cos2 + k5
    theta4 = 2 * np.arctan2(-B - np.sqrt(B**2 - 4 * A * C), 2 * A)
    theta3 = 2 * np.arctan2(-E - np.sqrt(E**2 - 4 * D * F), 2 * D)
    return theta3, theta4


def joint_angles(p, theta2):
    """The URDF's joint coordinates (N, 3) [rad] of the open branch, continuous from the zero configuration.

    Over a crank turn the coupler and the rocker swing less than pi either side of
    their zero-configuration angles (by 0.35 and 0.85 rad), so ``wrap`` unwraps
    them; the coupler pin, relative to the crank, turns once backwards per turn.
    """
    theta3, theta4 = position(p, theta2)
    return np.column_stack((theta2, wrap(theta3 - p["theta3_0"]) - theta2, wrap(theta4 - p["theta4_0"])))


def velocity(p, theta2, theta3, theta4, omega2):
    """Norton eq. 6.18: coupler and rocker angular velocities omega3, omega4 [rad/s]."""
    a, b, c = p["a"], p["b"], p["c"]
    omega3 = a * omega2 / b * np.sin(theta4 - theta2) / np.sin(theta3 - theta4)
    omega4 = a * omega2 / c * np.sin(theta2 - theta3) / np.sin(theta4 - theta3)
    return omega3, omega4


def acceleration(p, theta2, theta3, theta4, omega2, omega3, omega4, alpha2):
    """Norton eq. 7.12: coupler and rocker angular accelerations alpha3, alpha4 [rad/s^2]."""
    a, b, c = p["a"], p["b"], p["c"]
    A, B, D, E = c * np.sin(theta4), b * np.sin(theta3), c * np.cos(theta4), b * np.cos(theta3)
    C = a * alpha2 * np.sin(theta2) + a * omega2**2 * np.cos(theta2) + b * omega3**2 * np.cos(theta3)
    C -= c * omega4**2 * np.cos(theta4)
    F = a * alpha2 * np.cos(theta2) - a * omega2**2 * np.sin(theta2) - b * omega3**2 * np.sin(theta3)
    F += c * omega4**2 * np.sin(theta4)
    return (C * D - A * F) / (A * E - B * D), (C * E - B * F) / (A * E - B * D)


def kinematics(p, theta2, omega2, alpha2):
    """Absolute angles, angular velocities and accelerations of the three moving links, each (3,)."""
    theta3, theta4 = position(p, theta2)
    omega3, omega4 = velocity(p, theta2, theta3, theta4, omega2)
    alpha3, alpha4 = acceleration(p, theta2, theta3, theta4, omega2, omega3, omega4, alpha2)
    return (
        np.array([theta2, theta3, theta4]),
        np.array([omega2, omega3, omega4]),
        np.array([alpha2, alpha3, alpha4]),
    )


def cross(r, f):
    """The planar moment ``r x f`` [N m] of a force f [N] at lever r [m] (complex numbers)."""
    return r.real * f.imag - r.imag * f.real


def lever(r):
    """The coefficients of ``(f_X, f_Y)`` in ``r x f``."""
    return np.array([-r.imag, r.real])


def crank_torque(p, theta2, omega2, alpha2, spring=None, couple=None):
    """Norton Ch. 11 (eq. 11.9 with gravity and external loads): the input torque T12 [N m].

    Unknowns ``x = [F12, F32, F43, F14, T12]`` (F_ij: force of link i on link j,
    each (X, Y)); for each moving link, Newton in X and Y and Euler about its
    COM. ``spring = (k, l0)`` is a linear spring from the ground point S to the
    coupler point P; ``couple = (k, q0)`` a torsional spring
    ``M = k (q_coupler_pin - q0)`` at the coupler pin, ``-M`` on
    the coupler and ``+M`` on the crank.
    """
    (t2, t3, t4), (w2, w3, w4), (a2, a3, a4) = kinematics(p, theta2, omega2, alpha2)
    e2, e3, e4 = np.exp(1j * t2), np.exp(1j * t3), np.exp(1j * t4)
    O2, O4 = 0j, complex(p["d"], 0)
    A, B = O2 + p["a"] * e2, O4 + p["c"] * e4
    G2, G3, G4 = O2 + p["r2"] * e2, A + p["r3"] * e3, O4 + p["r4"] * e4
    acc_a = p["a"] * (1j * a2 - w2**2) * e2
    acc = {
        2: p["r2"] * (1j * a2 - w2**2) * e2,
        3: acc_a + p["r3"] * (1j * a3 - w3**2) * e3,
        4: p["r4"] * (1j * a4 - w4**2) * e4,
    }
    load = {i: complex(0, -p[f"m{i}"] * G) for i in (2, 3, 4)}  # external forces [N], gravity first
    moment = dict.fromkeys((2, 3, 4), 0.0)  # external moments [N m] about the COMs
    if spring is not None:
        k, l0 = spring
        P = A + p["P"] * e3
        length = abs(p["S"] - P)
        force = k * (length - l0) * (p["S"] - P) / length  # on the coupler, towards S in tension
        load[3] += force
        moment[3] += cross(P - G3, force)
    if couple is not None:
        k, q0 = couple
        m = k * (joint_angles(p, np.array([t2]))[0, 1] - q0)
        moment[3] -= m
        moment[2] += m
    M, rhs = np.zeros((9, 9)), np.zeros(9)
    # columns: F12 (0, 1), F32 (2, 3), F43 (4, 5), F14 (6, 7), T12 (8)
    M[0, [0, 2]] = M[1, [1, 3]] = 1.0  # crank: F12 + F32
    M[2, 0:2], M[2, 2:4], M[2, 8] = lever(O2 - G2), lever(A - G2), 1.0
    M[3, [2, 4]] = M[4, [3, 5]] = -1.0, 1.0  # coupler: F23 = -F32, F43
    M[5, 2:4], M[5, 4:6] = -lever(A - G3), lever(B - G3)
    M[6, [4, 6]] = M[7, [5, 7]] = -1.0, 1.0  # rocker: F34 = -F43, F14
    M[8, 4:6], M[8, 6:8] = -lever(B - G4), lever(O4 - G4)
    alpha = {2: a2, 3: a3, 4: a4}
    for row, i in ((0, 2), (3, 3), (6, 4)):
        inertial = p[f"m{i}"] * acc[i] - load[i]
        rhs[row : row + 3] = inertial.real, inertial.imag, p[f"I{i}"] * alpha[i] - moment[i]
    return np.linalg.solve(M, rhs)[8]


# ---------------------------------------------------------------------------------- the chain side
@pytest.fixture(scope="module")
def chain():
    return four_bar()


@pytest.fixture(scope="module")
def index(chain):
    """Indices in q (and v) of the crank, coupler pin and rocker pivot."""
    model = chain.model
    return [int(model.idx_qs[model.getJointId(name)]) for name in ("crank", "coupler_pin", "rocker_pivot")]


def crank_turn(rng, n=N_TURN):
    """Crank angles [rad] covering a turn in order, one uniform sample in each of n equal strata."""
    return 2 * np.pi * (np.arange(n) + rng.uniform(size=n)) / n


def spring_element():
    return PointToPointSpring("spring_ground", "spring_coupler", SPRING["stiffness"], SPRING["free_length"])


def couple_element():
    return joint_spring("coupler_pin", COUPLE["stiffness"], COUPLE["rest"])


# ---------------------------------------------------------------------------------- the example itself
def test_the_example_is_a_grashof_crank_rocker(textbook, chain):
    links = sorted(textbook[k] for k in "abcd")
    assert links[0] + links[-1] <= links[1] + links[2], "Grashof: s + l <= p + q"
    assert textbook["a"] == links[0], "the crank (next to the ground) is the shortest link"
    assert chain.model.name == "four_bar" and chain.model.nq == chain.model.nv == 3
    assert list(chain.description.actuated) == ["crank"]
    assert np.allclose(chain.model.gravity.linear, [0, 0, -G])
    # The zero configuration is assembled: the joint origins' angles (full double precision) give a
    # closure residual of round-off on 0.35 m sums, ~1e-16 m.
    assert np.abs(chain.closure_residual(chain.neutral())).max() < 1e-14


# ---------------------------------------------------------------------------------- position analysis
def test_textbook_position_closes_the_loop(textbook):
    p = textbook
    theta2 = np.linspace(0, 2 * np.pi, 73)
    theta3, theta4 = position(p, theta2)
    loop = p["a"] * np.exp(1j * theta2) + p["b"] * np.exp(1j * theta3) - p["c"] * np.exp(1j * theta4) - p["d"]
    assert np.abs(loop).max() < 1e-13  # round-off of 0.3 m sums: eps 2.2e-16 x a few (3e-16 measured)
    # The open branch at theta2 = 0: B above the ground line, as in the URDF's zero configuration.
    # The URDF's angles are these closed forms' to the 16 digits written: below 1e-15 rad (0 measured).
    assert abs(wrap(theta3[0] - p["theta3_0"])) < 1e-15 and abs(wrap(theta4[0] - p["theta4_0"])) < 1e-15
    assert np.sin(theta4[0]) > 0


def test_closed_configuration_matches_freudenstein(textbook, chain, index):
    p = textbook
    theta2 = crank_turn(np.random.default_rng(1))
    q = chain.closed_configuration(theta2[:, None])
    # Newton stops at a closure residual < 1e-14 m with a passive Jacobian whose smallest
    # singular value is 0.12 m over the turn: angle errors ~1e-13 rad (4e-14 measured); 1e-10
    # rad is the brief's bound. The angles are compared unwrapped: the warm-started batch must
    # not jump by 2 pi either (it would change the torque of a spring on a passive joint).
    assert np.abs(q[:, index] - joint_angles(p, theta2)).max() < 1e-10
    # The same from an explicit guess 0.1 rad off the open solution, one state at a time.
    rng = np.random.default_rng(2)
    for expected in joint_angles(p, theta2[::12]):
        guess = np.zeros(chain.model.nq)
        guess[index] = expected + (0.0, *rng.normal(scale=0.1, size=2))
        qi = chain.closed_configuration(expected[:1], guess=guess)
        assert np.abs(qi[index] - expected).max() < 1e-10  # as above


# ---------------------------------------------------------------------------------- velocity, acceleration
def test_tree_state_matches_the_velocity_and_acceleration_analysis(textbook, chain, index):
    p = textbook
    rng = np.random.default_rng(3)
    theta2 = crank_turn(rng)
    omega2, alpha2 = rng.normal(scale=5.0, size=N_TURN), rng.normal(scale=50.0, size=N_TURN)
    q, v, a = chain.tree_state(theta2[:, None], omega2[:, None], alpha2[:, None])
    for i in range(N_TURN):
        _, w, al = kinematics(p, theta2[i], omega2[i], alpha2[i])
        expected_v = (w[0], w[1] - w[0], w[2])  # coupler_pin is relative to the crank
        expected_a = (al[0], al[1] - al[0], al[2])
        # |omega| up to 12 rad/s, |alpha| up to 150 rad/s^2, through Jacobian pseudo-inverses
        # (condition ~4) on one side and closed forms on the other: round-off ~1e-14 relative
        # (6e-14 rad/s, 4e-13 rad/s^2 measured); 1e-10 absolute leaves a wide margin.
        assert np.abs(v[i, index] - expected_v).max() < 1e-10
        assert np.abs(a[i, index] - expected_a).max() < 1e-10 * 10  # accelerations are 10x larger


# ---------------------------------------------------------------------------------- inverse dynamics
LOADS = {
    "gravity": (False, False),
    "gravity+spring": (True, False),
    "gravity+spring+couple": (True, True),
}


@pytest.mark.parametrize("load", LOADS)
def test_inverse_dynamics_matches_newton_euler(textbook, chain, load):
    with_spring, with_couple = LOADS[load]
    elements = [spring_element()] * with_spring + [couple_element()] * with_couple
    spring = (SPRING["stiffness"], SPRING["free_length"]) if with_spring else None
    couple = (COUPLE["stiffness"], COUPLE["rest"]) if with_couple else None
    rng = np.random.default_rng(4)
    theta2 = crank_turn(rng)
    omega2, alpha2 = rng.normal(scale=5.0, size=N_TURN), rng.normal(scale=50.0, size=N_TURN)
    tau = chain.inverse_dynamics(theta2[:, None], omega2[:, None], alpha2[:, None], elements=elements)
    expected = [crank_torque(textbook, *s, spring=spring, couple=couple) for s in zip(theta2, omega2, alpha2)]
    # Torques up to 19 N m from sums of terms up to ~100 N x 0.3 m; both sides are exact to
    # round-off (a 9x9 solve; RNEA and a pseudo-inverse): ~1e-13 N m (2e-13 measured), and
    # 1e-9 N m is the brief's bound.
    assert np.abs(tau[:, 0] - expected).max() < 1e-9
    assert np.ptp(expected) > 1.0, "the states load the crank"


def test_forward_dynamics_matches_newton_euler(textbook, chain):
    """The textbook T12 is affine in alpha2: alpha2 = (tau - T12(0)) / (T12(1) - T12(0))."""
    p, spring = textbook, (SPRING["stiffness"], SPRING["free_length"])
    rng = np.random.default_rng(5)
    theta2 = rng.uniform(-0.7, 0.3, size=8)  # single states restart at q = 0: stay where it closes open
    omega2, tau = rng.normal(scale=5.0, size=8), rng.normal(scale=2.0, size=8)
    alpha2 = chain.forward_dynamics(
        theta2[:, None], omega2[:, None], tau[:, None], elements=[spring_element()]
    )
    for t2, w2, t, a2 in zip(theta2, omega2, tau, alpha2[:, 0]):
        t0, t1 = (crank_torque(p, t2, w2, x, spring=spring) for x in (0.0, 1.0))
        # Pinocchio's proximal constrained ABA (mu = 1e-8, converged to 1e-12) against two
        # 9x9 solves, for |alpha2| up to 260 rad/s^2: 8e-11 rad/s^2 measured (3e-13
        # relative); 1e-8 rad/s^2 (4e-11 relative) leaves room for the proximal iteration.
        assert abs(a2 - (t - t0) / (t1 - t0)) < 1e-8


# ---------------------------------------------------------------------------------- energy
def test_free_motion_with_the_spring_conserves_energy(chain):
    elements = [spring_element(), couple_element()]
    zero = np.zeros(1)

    def rhs(_t, y):
        return [y[1], chain.forward_dynamics(y[:1], y[1:], zero, elements=elements)[0]]

    # From the zero configuration at 7 rad/s the crank swings in about [-0.51, 0.15] rad around
    # its equilibrium (the well of gravity and the springs is ~0.5 J deep), where single states
    # close on the open branch.
    sol = solve_ivp(rhs, (0.0, 1.0), [0.0, 7.0], method="DOP853", rtol=1e-10, atol=1e-10)
    assert sol.success, sol.message
    theta, omega = sol.y
    assert -0.8 < theta.min() and theta.max() < 0.35 and np.ptp(theta) > 0.5, (
        "a real swing, on the open branch"
    )
    energy = chain.energy(theta[:, None], omega[:, None], elements)
    assert np.ptp(energy["elastic"]) > 0.1 and np.ptp(energy["kinetic"]) > 0.1, "energy changes form"
    # At the ~130 steps of DOP853 (rtol = atol = 1e-10) the total, ~13 J with ~0.6 J going back
    # and forth between kinetic and potential forms, moves by ~4e-11 J: local errors ~1e-10 on
    # theta and omega times dE/dtheta, dE/domega ~ 1 J/rad, 0.1 J s/rad, summed over the steps.
    # 1e-9 J leaves a factor 25; a force missing from forward_dynamics or from energy (the
    # couple alone stores up to 0.27 J) would show at 1e-3 J or more.
    assert np.ptp(energy["total"]) < 1e-9


# ---------------------------------------------------------------------------------- errors
def test_a_sidecar_naming_a_missing_frame_is_refused(tmp_path):
    sidecar = tmp_path / "bad.loop.toml"
    text = (EXAMPLES / "four_bar.loop.toml").read_text()
    text = text.replace('urdf = "four_bar.urdf"', f'urdf = "{(EXAMPLES / "four_bar.urdf").as_posix()}"')
    sidecar.write_text(text.replace('frame_b = "cut_rocker"', 'frame_b = "cut_nowhere"'))
    message = "loop 'coupler-rocker' frame_b 'cut_nowhere' is not a frame of model 'four_bar'; its frames: "
    with pytest.raises(ParameterError, match=re.escape(message)):
        ClosedChain.from_files(loops=sidecar)


def test_a_sidecar_naming_a_missing_joint_is_refused(tmp_path):
    sidecar = tmp_path / "bad.loop.toml"
    text = (EXAMPLES / "four_bar.loop.toml").read_text().replace('["crank"]', '["motor"]')
    sidecar.write_text(
        text.replace('urdf = "four_bar.urdf"', f'urdf = "{(EXAMPLES / "four_bar.urdf").as_posix()}"')
    )
    with pytest.raises(
        ParameterError, match=re.escape("actuated joint 'motor' is not a joint of model 'four_bar'")
    ):
        ClosedChain.from_files(loops=sidecar)


@pytest.mark.parametrize(
    ("element", "message"),
    [
        (
            PointToPointSpring("spring_ground", "spring_nowhere", 100.0, 0.1),
            "spring end frame_b 'spring_nowhere' is not a frame of model 'four_bar'",
        ),
        (
            PointToPointSpring("ground_nowhere", "spring_coupler", 100.0, 0.1),
            "spring end frame_a 'ground_nowhere' is not a frame of model 'four_bar'",
        ),
        (joint_spring("pin_nowhere", 1.0), "couple joint 'pin_nowhere' is not a joint of model 'four_bar'"),
    ],
)
@pytest.mark.parametrize("call", ["inverse_dynamics", "forward_dynamics", "energy"])
def test_an_element_on_a_missing_frame_is_refused(chain, element, message, call):
    one = np.zeros(1)
    args = {"inverse_dynamics": (one, one, one), "forward_dynamics": (one, one, one), "energy": (one, one)}[
        call
    ]
    with pytest.raises(ParameterError, match=re.escape(message)):
        getattr(chain, call)(*args, elements=[element])


# ---------------------------------------------------------------------------------- single states
def test_single_states_close_on_the_open_branch_over_a_turn(textbook, chain):
    p = textbook
    theta2 = np.linspace(0.0, 2 * np.pi, 13)[:-1]
    expected = [crank_torque(p, t, 1.0, 0.0) for t in theta2]
    tau = [chain.inverse_dynamics(np.array([t]), np.ones(1), np.zeros(1))[0] for t in theta2]
    assert np.abs(np.subtract(tau, expected)).max() < 1e-9  # as in the batched test


def test_an_unordered_batch_stays_on_the_open_branch_with_continuous_angles(textbook, chain):
    """Random crank angles in any order: continuation keeps the branch and no angle jumps by a turn."""
    p = textbook
    theta2 = np.random.default_rng(5).uniform(-2 * np.pi, 2 * np.pi, 40)
    expected = np.array([crank_torque(p, t, 1.0, 0.0) for t in theta2])
    tau = chain.inverse_dynamics(theta2[:, None], np.ones((40, 1)), np.zeros((40, 1)))[:, 0]
    assert np.abs(tau - expected).max() < 1e-9  # as in the batched test
    q = chain.closed_configuration(theta2[:, None])
    assert np.abs(q[:, 1:]).max() < 2 * np.pi  # passive angles near the reference, not shifted by turns
