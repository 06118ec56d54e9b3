"""ChainDynamics (the integrator's path) against the general path it replaced, and its physics."""

import numpy as np
import pinocchio as pin
import pytest

from rr4rr_pin import ShapeError
from rr4rr_pin.balancing.natural_motion import LockedFourBar
from rr4rr_pin.chain.dynamics import PLACEMENTS_BATCH_MIN, reference_accelerations
from rr4rr_pin.chain.forces import ForceElement
from rr4rr_pin.paper.studies import section5_springs

#: The fast and the general path differ only in where the joint placements come from (Pinocchio's
#: forwardKinematics vs the batched numpy recursion, both within a few eps) and in how the body forces
#: reach Pinocchio (one force vector filled in place vs a new one): 1e-12 relative per call leaves
#: three orders of magnitude above the round-off seen (~1e-15 relative).
SAME = 1e-12


def springs(robot):
    ts, ls = section5_springs(robot.params)
    return {"none": None, "TS": ts, "LS": ls}


def per_call_relative(fast, ref):
    """``max_i |fast_i - ref_i| / |ref_i|`` (inf norms over a call's accelerations)."""
    fast, ref = np.atleast_2d(fast), np.atleast_2d(ref)
    return float((np.abs(fast - ref).max(axis=1) / np.abs(ref).max(axis=1)).max())


@pytest.mark.parametrize("device", ["none", "TS", "LS"])
@pytest.mark.parametrize("with_fext", [False, True], ids=["no fext", "fext"])
def test_robot_fast_path_equals_the_general_path(robot, device, with_fext):
    rng = np.random.default_rng(12)
    n = PLACEMENTS_BATCH_MIN  # the batch takes the numpy placements, one sample Pinocchio's
    lo, hi = robot.joint_ranges().T
    theta = rng.uniform(0.8 * lo, 0.8 * hi, (n, 4))
    theta_d, tau = rng.normal(0, 1, (n, 4)), rng.normal(0, 5, (n, 4))
    fext = rng.normal(0, 3, (n, robot.model.njoints, 6)) if with_fext else None
    elements = robot.balancing_elements(springs(robot)[device])
    dynamics = robot.dynamics(elements)
    q, v, _ = robot.tree_state(theta, theta_d)
    ref = reference_accelerations(robot, dynamics.constrained, q, v, tau, fext, elements)
    one = np.array(
        [
            dynamics.acceleration(theta[i], theta_d[i], tau[i], None if fext is None else fext[i])
            for i in range(n)
        ]
    )
    assert per_call_relative(one, ref) < SAME
    batch = robot.forward_dynamics(theta, theta_d, tau, fext=fext, balancing=springs(robot)[device])
    assert per_call_relative(batch, ref) < SAME


@pytest.mark.parametrize("device", ["TS", "LS"])
def test_locked_four_bar_right_hand_side_equals_the_general_path(robot, device):
    bar = LockedFourBar(robot, springs(robot)[device])
    rng = np.random.default_rng(5)
    theta3, rate = rng.uniform(-0.6, 0.6, 40), rng.normal(0, 2, 40)
    q, v, _ = bar.chain.tree_state(theta3[:, None], rate[:, None])
    ref = reference_accelerations(
        bar.chain, bar.dynamics.constrained, q, v, np.zeros((40, 1)), None, bar.elements
    )
    fast = np.array([bar.acceleration(a, b) for a, b in zip(theta3, rate)])
    assert np.abs(ref).min() > 1e-2  # no draw at a zero of the acceleration, where relative means nothing
    assert per_call_relative(fast[:, None], ref) < SAME
    if device == "TS":  # no placements enter a joint couple: the two paths are the same operations
        assert np.array_equal(fast, ref[:, 0])


@pytest.mark.parametrize("device", ["none", "TS", "LS"])
def test_energies_equal_pinocchio_and_the_elements_potentials(robot, device):
    rng = np.random.default_rng(3)
    lo, hi = robot.joint_ranges().T
    theta, theta_d = rng.uniform(0.8 * lo, 0.8 * hi, (9, 4)), rng.normal(0, 1, (9, 4))
    elements = robot.balancing_elements(springs(robot)[device])
    q, v, _ = robot.tree_state(theta, theta_d)
    model, data = robot.model, robot.model.createData()
    kinetic = [pin.computeKineticEnergy(model, data, qi, vi) for qi, vi in zip(q, v)]
    gravity = [pin.computePotentialEnergy(model, data, qi) for qi in q]
    elastic = sum((e.potential(model, data, q) for e in elements), np.zeros(9))
    e = robot.energy(theta, theta_d, elements)
    assert np.array_equal(e["kinetic"], kinetic) and np.array_equal(e["gravity"], gravity)  # same calls
    # the elastic energy reads Pinocchio's placements instead of the numpy ones: a few eps of the total
    scale = np.abs(e["total"]).max()
    assert np.abs(e["elastic"] - elastic).max() <= SAME * scale
    one = robot.dynamics(elements).energy(theta[4], theta_d[4])
    assert np.abs(np.array(one) - [e["kinetic"][4], e["gravity"][4], e["elastic"][4]]).max() <= SAME * scale


def test_spring_wrenches_are_minus_the_gradient_of_its_potential(robot):
    """The bound spring's wrenches through Pinocchio's RNEA equal -dV/dq by central differences."""
    _, ls = section5_springs(robot.params)
    (element,) = robot.balancing_elements(ls)
    dynamics = robot.dynamics([element])
    q = robot.tree_state(np.array([0.3, -0.4, 0.25, 0.5]))[0]
    model, data = robot.model, robot.model.createData()
    w = dynamics.wrenches(q[None])[0]
    zero = np.zeros(model.nv)
    forces = pin.StdVec_Force()
    for f in w:
        forces.append(pin.Force(f))
    generalized = pin.rnea(model, data, q, zero, zero) - pin.rnea(model, data, q, zero, zero, forces)
    h = 1e-6  # truncation ~ h^2 |V'''| ~ 1e-9, round-off ~ eps |V| / h ~ 1e-9 [N m]
    grad = np.empty(model.nv)
    for k in range(model.nv):
        dq = np.zeros(model.nv)
        dq[k] = h
        ends = [pin.integrate(model, q, s * dq)[None] for s in (1, -1)]
        grad[k] = (dynamics.energies(ends[0], zero[None])[2] - dynamics.energies(ends[1], zero[None])[2])[
            0
        ] / (2 * h)
    assert np.abs(generalized).max() > 1.0  # a spring that does work on the tree
    assert np.abs(generalized + grad).max() < 1e-6 * np.abs(generalized).max()


def test_the_fast_path_builds_no_pinocchio_force(robot, monkeypatch):
    _, ls = section5_springs(robot.params)
    dynamics = robot.dynamics(robot.balancing_elements(ls))
    theta, fext = np.array([0.3, -0.4, 0.25, 0.5]), np.ones((robot.model.njoints, 6))
    before = dynamics.acceleration(theta, theta, theta, fext)

    def no_force(*args):
        raise AssertionError("a pin.Force was built on the fast path")

    monkeypatch.setattr(pin, "Force", no_force)
    monkeypatch.setattr(pin, "StdVec_Force", no_force)
    assert np.array_equal(dynamics.acceleration(theta, theta, theta, fext), before)


class Wrapped(ForceElement):
    """A force element without a bound form of its own: it delegates to a spring, per call."""

    def __init__(self, inner):
        self.inner = inner

    def wrenches(self, model, data, q):
        return self.inner.wrenches(model, data, q)

    def potential(self, model, data, q):
        return self.inner.potential(model, data, q)


def test_an_element_without_a_bound_form_is_computed_per_call(robot):
    _, ls = section5_springs(robot.params)
    (spring,) = robot.balancing_elements(ls)
    theta = np.array([[0.3, -0.4, 0.25, 0.5], [-0.2, 0.6, -0.3, 0.1]])
    bound = robot.forward_dynamics(theta, theta, theta, balancing=ls)
    wrapped = super(type(robot), robot).forward_dynamics(theta, theta, theta, elements=[Wrapped(spring)])
    assert per_call_relative(wrapped, bound) < SAME
    e_bound = robot.energy(theta, theta, [spring])["elastic"]
    e_wrapped = robot.energy(theta, theta, [Wrapped(spring)])["elastic"]
    assert np.abs(e_bound - e_wrapped).max() <= SAME * np.abs(e_bound).max()


def test_dynamics_are_kept_per_set_of_elements(robot):
    ts, ls = section5_springs(robot.params)
    elements = robot.balancing_elements(ls)
    first = robot.dynamics(elements)
    assert robot.dynamics(list(elements)) is first  # the same element objects
    assert robot.dynamics(robot.balancing_elements(ls)) is not first  # equal, but other objects
    for _ in range(5):
        robot.dynamics(robot.balancing_elements(ts))
    assert robot.dynamics(elements) is not first  # evicted: only the last few are kept


def test_the_fast_path_names_a_bad_argument(robot):
    dynamics = robot.dynamics()
    good = np.zeros(4)
    with pytest.raises(ShapeError, match=r"theta_d must have shape \(4,\), got \(3,\)"):
        dynamics.acceleration(good, np.zeros(3), good)
    with pytest.raises(ShapeError, match=r"tau must be finite, got \[nan, 0.0, 0.0, 0.0\]"):
        dynamics.acceleration(good, good, [np.nan, 0.0, 0.0, 0.0])
    with pytest.raises(ShapeError, match="theta and theta_d must be finite"):
        dynamics.energy(good, [np.inf, 0.0, 0.0, 0.0])


def test_a_chain_without_an_affine_map_takes_its_newton_state():
    """A general four-bar (passive angles not affine in the crank's): one state through tree_state's Newton."""
    from rr4rr_pin.chain import PointToPointSpring, joint_spring
    from rr4rr_pin.chain.examples import four_bar

    chain = four_bar()
    assert chain.affine_map is None
    elements = [
        PointToPointSpring("spring_ground", "spring_coupler", 300.0, 0.15),
        joint_spring("coupler_pin", 2.0, 0.3),
    ]
    dynamics = chain.dynamics(elements)
    rng = np.random.default_rng(8)
    for theta, rate, tau in zip(rng.uniform(-0.7, 0.3, 5), rng.normal(0, 5, 5), rng.normal(0, 2, 5)):
        q, v, _ = chain.tree_state([[theta]], [[rate]])
        ref = reference_accelerations(chain, dynamics.constrained, q, v, np.array([[tau]]), None, elements)
        fast = dynamics.acceleration([theta], [rate], [tau])
        assert per_call_relative(fast, ref) < SAME
