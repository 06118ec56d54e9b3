"""The springs of any closed chain: element bases, the exact inner problem, the RR-4R-R through the generic path.

* the bases ``tau_0 + B c`` equal the chain's own inverse dynamics with the element (Pinocchio's
  RNEA with the spring as external forces) to 1e-12, and on the RR-4R-R the closed forms of its TS
  and LS (``moment_basis``);
* the inner problem (coefficients at a fixed attachment) against a generic bounded optimizer
  (Nelder-Mead from many starts in (k, l0));
* the RR-4R-R's TS designer and the generic designer reach the same optimum (1e-9);
* the errors name the parameter and the value.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import differential_evolution

from rr4rr_pin import Robot
from rr4rr_pin.balancing import LinearSpring, TorsionalSpring
from rr4rr_pin.chain import ClosedChain, JointSpring, PointToPointSpring, joint_spring
from rr4rr_pin.chain.examples import four_bar
from rr4rr_pin.chain.motion import ChainMotion
from rr4rr_pin.design import optimize_element, optimize_ts
from rr4rr_pin.design.element_terms import motion_terms
from rr4rr_pin.design.elements import _Problem, slot
from rr4rr_pin.design.mix import as_mix
from rr4rr_pin.design.torsional import TSBounds
from rr4rr_pin.errors import ParameterError, ShapeError
from rr4rr_pin.tasks.spec import TaskSpec

SPRING = PointToPointSpring(
    "spring_ground", "spring_coupler", 300.0, 0.15, (0.01, 0.0, 0.02), (0.0, 0.0, 0.01)
)
BOX = {
    "stiffness": (1.0, 2000.0),
    "free_length": (0.0, 0.3),
    "offset_a": ((-0.05, 0, -0.05), (0.05, 0, 0.05)),
}


@pytest.fixture(scope="module")
def chain():
    return four_bar()


@pytest.fixture(scope="module")
def motion():
    """A pick-and-place-like crank motion: out, stop, back, stop (cycloidal, 2 s)."""
    return ChainMotion.from_waypoints(
        [[-0.5], [1.5], [1.5], [-0.5], [-0.5]], [0, 0.8, 1.0, 1.8, 2.0], dt=2e-3
    )


@pytest.fixture(scope="module")
def rr4rr():
    robot = Robot()
    specs = [TaskSpec("S", 0.8, 0.1, name="S", weight=2.0), TaskSpec("R", 1.0, 0.0, name="R")]
    trs = [s.sample(robot.params, 1e-3) for s in specs]
    assert all(len(np.unique(t.payload)) == 1 for t in trs)  # one payload: the robot's own
    motions = [ChainMotion(t.t, t.theta, t.theta_d, t.theta_dd, weight=s.weight) for t, s in zip(trs, specs)]
    return robot, specs, motions


def _relative(a, b):
    return np.abs(a - b).max() / np.abs(b).max()


@pytest.mark.parametrize("element", [SPRING, joint_spring("coupler_pin", 2.0, 0.3)], ids=["spring", "joint"])
def test_the_basis_is_the_chains_inverse_dynamics_with_the_element(chain, motion, element):
    s = slot(chain, element, {}, "element 0")
    terms = motion_terms(chain, motion, s.joints)
    alone = ClosedChain.inverse_dynamics(chain, motion.theta, motion.theta_d, motion.theta_dd)
    assert _relative(terms.tau, alone) < 1e-13
    with_it = ClosedChain.inverse_dynamics(
        chain, motion.theta, motion.theta_d, motion.theta_dd, elements=[element]
    )
    k, p = (
        element.stiffness,
        element.free_length if isinstance(element, PointToPointSpring) else element.rest,
    )
    predicted = terms.tau + s.basis(terms, np.zeros(0)) @ np.array([k, k * p])
    assert _relative(predicted, with_it) < 1e-12


def test_the_rr4rr_ts_and_ls_are_elements_whose_bases_are_their_closed_forms(rr4rr):
    """The fast closed-form path of the RR-4R-R designer is a checked specialization of the generic one."""
    robot, _, motions = rr4rr
    m = motions[0]
    theta3 = m.theta[:, 2]
    for device in (TorsionalSpring(50.0, -0.3), LinearSpring.tuned(robot.params, 0.8)):
        (element,) = device.elements(robot.params)
        s = slot(robot, element, {}, "element 0")
        basis = s.basis(motion_terms(robot, m, s.joints), np.zeros(0))
        closed = device.moment_basis(robot.params, theta3) @ device.moment_coefficients(robot.params)
        assert np.abs(basis[:, [0, 1, 3], :]).max() < 1e-15  # a balancing spring moves only the crank
        k = element.stiffness
        p = element.rest if isinstance(element, JointSpring) else element.free_length
        assert _relative(basis[:, 2, :] @ np.array([k, k * p]), closed) < 1e-12, type(device).__name__


@pytest.mark.parametrize("goal", ["ice", "tau3_max"])
def test_the_rr4rr_torsional_designer_and_the_generic_one_reach_the_same_optimum(rr4rr, goal):
    robot, specs, motions = rr4rr
    ts = optimize_ts(specs, goal, robot)
    low, high = TSBounds().box(as_mix(specs).dynamics(robot)[0])
    free = {"stiffness": (low[0], high[0]), "rest": (low[1], high[1])}
    generic = optimize_element(
        robot,
        motions,
        joint_spring("J3", 100.0, 0.0),
        free,
        objective="ice" if goal == "ice" else "tau_max",
        actuators=None if goal == "ice" else ["J3"],
    )
    assert generic.value == pytest.approx(ts.value, rel=1e-9)
    assert isinstance(generic.element, JointSpring) and generic.element.joint == "J3"
    if goal == "ice":  # a smooth optimum: one point (the peak's is flat: many springs reach it)
        assert generic.element.stiffness == pytest.approx(ts.parameters["k_ts"], rel=1e-5)
        assert generic.element.rest == pytest.approx(ts.parameters["theta3n"], rel=1e-5)
    assert generic.certificate["grid_gap"] >= 0.0
    assert generic.references["without"] == pytest.approx(ts.references["WB"], rel=1e-12)


@pytest.mark.parametrize("goal", ["ice", "tau_max"])
def test_the_inner_problem_is_the_minimum_a_generic_bounded_optimizer_finds(chain, motion, goal):
    """At a fixed attachment: the convex inner solve against differential evolution in the (k, l0) box."""
    s = slot(chain, SPRING, {"stiffness": BOX["stiffness"], "free_length": BOX["free_length"]}, "element 0")
    problem = _Problem([motion_terms(chain, motion, s.joints)], [s], goal, np.arange(1))
    value, c, inner = problem.inner(np.zeros(0))
    bases = inner.bases
    (k_lo, k_hi), (l_lo, l_hi) = s.linear_box()

    def f(x):
        return float(problem.values(bases, np.array([x[0], x[0] * x[1]]))[0])

    found = differential_evolution(f, [(k_lo, k_hi), (l_lo, l_hi)], tol=1e-12, seed=1, maxiter=300)
    assert found.fun >= value * (1 - 1e-12)  # a generic optimizer never beats the exact inner solve
    assert found.fun <= value * (1 + 1e-4)  # and gets close to it: the same problem
    k = c[0]
    assert k_lo <= k <= k_hi and l_lo * k - 1e-9 <= c[1] <= l_hi * k + 1e-9


def test_a_design_returns_an_element_of_its_class_that_beats_the_given_one(chain, motion):
    d = optimize_element(chain, motion, SPRING, BOX)
    assert isinstance(d.element, PointToPointSpring)
    assert (d.element.frame_a, d.element.frame_b) == (SPRING.frame_a, SPRING.frame_b)
    assert d.element.offset_b == SPRING.offset_b  # not free: the element's own
    assert d.value <= d.references["given"] and d.value <= d.references["without"]
    assert d.certificate["grid_gap"] >= 0.0 and d.certificate["grid_points"] == 256
    tau = ClosedChain.inverse_dynamics(
        chain, motion.theta, motion.theta_d, motion.theta_dd, elements=[d.element]
    )
    from rr4rr_pin.chain.indexes import ice_per_actuator

    assert ice_per_actuator(motion, tau).sum() == pytest.approx(d.value, rel=1e-12)
    assert d.to_dict()["units"]["value"] == "N^2 m^2 s"
    assert d.to_dict()["units"]["element 0.stiffness"] == "N/m"


def test_two_elements_designed_together_cannot_be_improved_one_at_a_time(chain, motion):
    """The joint optimum of a spring and a joint spring: optimizing either with the other fixed gains nothing."""
    couple = joint_spring("coupler_pin", 2.0, 0.3)
    free_joint = {"stiffness": (0.01, 50.0), "rest": (-3.0, 3.0)}
    free_spring = {"stiffness": BOX["stiffness"], "free_length": BOX["free_length"]}
    both = optimize_element(chain, motion, [SPRING, couple], [free_spring, free_joint])
    assert len(both.elements) == 2 and both.value < both.references["without"]
    spring, joint = both.elements
    joint_only = optimize_element(chain, motion, couple, free_joint, others=[spring])
    spring_only = optimize_element(chain, motion, SPRING, free_spring, others=[joint])
    assert both.value <= min(joint_only.value, spring_only.value) * (1 + 1e-9)


@pytest.mark.parametrize(
    ("element", "free", "error", "message"),
    [
        (
            SPRING,
            {"damping": (0, 1)},
            ParameterError,
            r"element 0 \(PointToPointSpring\) has no parameter 'damping'",
        ),
        (
            SPRING,
            {"stiffness": (0.0, 10.0)},
            ParameterError,
            "stiffness: the lower bound must be > 0 N/m, got 0.0",
        ),
        (
            SPRING,
            {"free_length": (-0.1, 0.2)},
            ParameterError,
            r"element 0 free_length\[0\] must be a finite number in \[0, 100\] m, got -0.1",
        ),
        (SPRING, {"offset_a": ((0, 0, 0), (1, 1))}, ParameterError, "offset_a must be two finite 3-vectors"),
        (SPRING, {"offset_a": ((0.1, 0, 0), (0.0, 0, 0))}, ParameterError, "low 0.1 > high 0.0 m on axis x"),
        (
            PointToPointSpring("spring_ground", "nowhere", 1.0, 0.1),
            {},
            ParameterError,
            "nowhere",
        ),
        (TorsionalSpring(1.0, 0.0), {}, ParameterError, "element must be one of"),
    ],
)
def test_bad_designs_are_refused_with_the_parameter_named(chain, motion, element, free, error, message):
    with pytest.raises(error, match=message):
        optimize_element(chain, motion, element, free)


def test_bad_calls_are_refused(chain, motion):
    with pytest.raises(ParameterError, match="objective must be one of"):
        optimize_element(chain, motion, SPRING, {}, objective="energy")
    with pytest.raises(
        ParameterError, match=r"actuators must name actuated joints of the chain among \['crank'\]"
    ):
        optimize_element(chain, motion, SPRING, {}, actuators=["J3"])
    with pytest.raises(ShapeError, match="moves 2 actuated joints, the chain has 1"):
        two = ChainMotion.from_waypoints([[0.0, 0.0], [1.0, 1.0]], [0, 1], dt=1e-2)
        optimize_element(chain, two, SPRING, {})
    with pytest.raises(ParameterError, match="free must give one mapping per element"):
        optimize_element(chain, motion, [SPRING, SPRING], [{}])
    with pytest.raises(
        ParameterError, match="element 0: both ends ride on the ground: the spring does no work"
    ):
        optimize_element(chain, motion, PointToPointSpring("spring_ground", "base", 1.0, 0.1), {})


def test_the_four_bars_spring_reaches_the_brute_force_optimum_of_an_independent_model():
    """A crank motion of the shipped four-bar; the optimum against a brute-force grid on the Lagrange model.

    The independent side (``tests/lagrange.py``: yourdfpy and sympy, no Pinocchio) gives the torques
    without a spring and with a unit spring at each attachment of a grid over the ground end's box,
    then ICE (Eq. 48) on a (k, l0) grid of every attachment, refined by zooming around the best
    cell four times. No grid point may beat the design, and the best must be within 0.5 % of it.
    """
    from lagrange import LagrangeModel

    from rr4rr_pin.chain.examples import EXAMPLES
    from rr4rr_pin.tasks.indexes import ice_integral

    chain = four_bar()
    motion = ChainMotion.from_waypoints(
        [[-0.5], [1.5], [1.5], [-0.5], [-0.5]], [0, 1.6, 2.0, 3.6, 4.0], dt=8e-3
    )
    k_box, l_box, half = (1.0, 400.0), (0.0, 0.4), 0.2
    free = {"stiffness": k_box, "free_length": l_box, "offset_a": ((-half, 0, -half), (half, 0, half))}
    design = optimize_element(chain, motion, SPRING, free)
    assert design.value < 0.2 * design.references["without"]  # the spring takes most of the effort away

    lag = LagrangeModel.from_sidecar(EXAMPLES / "four_bar.loop.toml")
    base = lag.torques(motion.theta, motion.theta_d, motion.theta_dd)[:, 0]
    ks, ls = np.linspace(*k_box, 80), np.linspace(*l_box, 81)
    kk, ll = (x.ravel() for x in np.meshgrid(ks, ls, indexing="ij"))

    def best_at(x, z, kk=kk, ll=ll):
        spring = ("spring_ground", (x, 0.0, z), "spring_coupler", SPRING.offset_b, 1.0, 0.0)
        unit = lag.torques(motion.theta, motion.theta_d, motion.theta_dd, springs=[spring])[:, 0] - base
        rate = unit / lag.spring_length(motion.theta, spring)  # k (d - l0) dd/dtheta = k unit - k l0 rate
        tau = base[:, None] + unit[:, None] * kk - rate[:, None] * (kk * ll)
        values = ice_integral(motion.t, tau, motion.theta_d[:, :1])
        return float(values.min())

    coarse = np.linspace(-half, half, 5)
    scores = {(x, z): best_at(x, z) for x in coarse for z in coarse}
    (x0, z0), brute = min(scores.items(), key=lambda kv: kv[1])
    step = coarse[1] - coarse[0]
    for _ in range(4):  # zoom: a 3 x 3 grid around the best point, the step halved each time
        step /= 2
        for x in np.clip(x0 + step * np.array([-1, 0, 1]), -half, half):
            for z in np.clip(z0 + step * np.array([-1, 0, 1]), -half, half):
                if (x, z) not in scores:
                    scores[(x, z)] = best_at(x, z)
        (x0, z0), brute = min(scores.items(), key=lambda kv: kv[1])
    fine_k, fine_l = np.meshgrid(np.linspace(*k_box, 800), np.linspace(*l_box, 81), indexing="ij")
    brute = min(brute, best_at(x0, z0, fine_k.ravel(), fine_l.ravel()))  # (k, l0) finer at the best point
    assert brute >= design.value * (1 - 1e-9)  # no brute-force point beats the design
    assert brute <= design.value * 1.005  # and the brute force reaches it within 0.5 %

    e = design.element
    spring = ("spring_ground", e.offset_a, "spring_coupler", e.offset_b, e.stiffness, e.free_length)
    tau = lag.torques(motion.theta, motion.theta_d, motion.theta_dd, springs=[spring])
    assert ice_integral(motion.t, tau, motion.theta_d).sum() == pytest.approx(design.value, rel=1e-9)


def test_a_pinned_axis_of_an_offset_box_takes_its_value(chain, motion):
    """A box of zero width on an axis pins that coordinate (not the element's own value)."""
    free = {
        "stiffness": BOX["stiffness"],
        "free_length": BOX["free_length"],
        "offset_a": ((-0.2, 0, -0.2), (-0.2, 0, 0.2)),
    }
    d = optimize_element(chain, motion, SPRING, free, grid_points=16)
    assert d.element.offset_a[0] == -0.2 and d.element.offset_a[1] == 0.0
    assert -0.2 <= d.element.offset_a[2] <= 0.2


@pytest.mark.parametrize("force", ["tension", "compression"])
def test_a_spring_that_may_only_pull_or_push_never_does_the_other(chain, motion, force):
    free = dict(BOX, free_length=(0.0, 0.6), force=force)
    d = optimize_element(chain, motion, SPRING, free, grid_points=16)
    e = d.element
    length = e.length(chain.model, chain.data, chain.tree_state(motion.theta)[0])
    tension = e.stiffness * (length - e.free_length)
    assert (tension >= -1e-9).all() if force == "tension" else (tension <= 1e-9).all()
    assert d.value <= d.references["without"]
    free_any = dict(BOX, free_length=(0.0, 0.6))
    assert optimize_element(chain, motion, SPRING, free_any, grid_points=16).value <= d.value * (1 + 1e-9)


def test_a_spring_that_cannot_pull_anywhere_in_its_box_is_refused(chain, motion):
    free = {"stiffness": BOX["stiffness"], "free_length": (0.9, 1.0), "force": "tension"}
    with pytest.raises(ParameterError, match="no feasible design"):
        optimize_element(chain, motion, SPRING, free)
    with pytest.raises(ParameterError, match="force must be one of"):
        optimize_element(chain, motion, SPRING, dict(free, force="pull"))


def test_the_convexity_bound_is_below_the_inner_minimum(chain, motion):
    """ICE lies above its tangent plane: the bound from any feasible point is <= the minimum."""
    s = slot(chain, SPRING, {"stiffness": BOX["stiffness"], "free_length": BOX["free_length"]}, "element 0")
    problem = _Problem([motion_terms(chain, motion, s.joints)], [s], "ice", np.arange(1))
    value, c, inner = problem.inner(np.zeros(0))
    rng = np.random.default_rng(0)
    for _ in range(20):
        k, l0 = rng.uniform(*BOX["stiffness"]), rng.uniform(*BOX["free_length"])
        y = np.array([k, k * l0]) / problem.scale
        assert problem.bound(inner, y) <= value * (1 + 1e-12)
    # tight at the optimum: its gradient is exact, the gap what the inner solve leaves
    assert problem.bound(inner, c / problem.scale) >= value * (1 - 1e-8)


def test_the_five_bars_two_springs_reach_the_brute_force_optimum_of_an_independent_model():
    """Two springs of the 2-DoF five-bar, (k, l0) of each free: the design against a 4-D brute force.

    The Lagrange model (``tests/lagrange.py``) gives the torques of both shoulders without springs and
    with each unit spring; ICE over both actuators on a grid of (k1, l1, k2, l2), zoomed three times
    around its best point. No grid point may beat the design; the best is within 0.5 % of it.
    """
    from lagrange import LagrangeModel

    from rr4rr_pin.chain.examples import EXAMPLES, five_bar
    from rr4rr_pin.tasks.indexes import ice_integral

    chain = five_bar()
    motion = ChainMotion.from_waypoints(
        [[-0.4, 0.3], [0.4, -0.3], [0.4, -0.3], [-0.4, 0.3], [-0.4, 0.3]], [0, 0.8, 1.0, 1.8, 2.0], dt=5e-3
    )
    springs = [
        PointToPointSpring("spring_ground_1", "spring_distal_1", 50.0, 0.10),
        PointToPointSpring("spring_ground_2", "spring_distal_2", 50.0, 0.10),
    ]
    k_box, l_box = (1.0, 200.0), (0.0, 0.4)
    design = optimize_element(chain, motion, springs, [{"stiffness": k_box, "free_length": l_box}] * 2)
    assert design.value < design.references["without"]

    lag = LagrangeModel.from_sidecar(EXAMPLES / "five_bar.loop.toml")
    args = (motion.theta, motion.theta_d, motion.theta_dd)
    base = lag.torques(*args)
    columns = []
    for e in springs:
        spring = (e.frame_a, e.offset_a, e.frame_b, e.offset_b, 1.0, 0.0)
        unit = lag.torques(*args, springs=[spring]) - base  # d dd/dtheta (N, 2)
        columns.append((unit, unit / lag.spring_length(motion.theta, spring)[:, None]))

    def best_on(axes):
        grid = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 4)
        best, where = np.inf, None
        for chunk in np.array_split(grid, max(1, len(grid) // 4000)):
            total = np.zeros(len(chunk))
            for a in range(2):
                tau = np.repeat(base[:, a : a + 1], len(chunk), axis=1)
                for s, (unit, rate) in enumerate(columns):
                    k, l0 = chunk[:, 2 * s], chunk[:, 2 * s + 1]
                    tau += unit[:, a : a + 1] * k - rate[:, a : a + 1] * (k * l0)
                total += ice_integral(motion.t, tau, motion.theta_d[:, a : a + 1])
            i = int(np.argmin(total))
            if total[i] < best:
                best, where = float(total[i]), chunk[i]
        return best, where

    spans = [k_box, l_box, k_box, l_box]
    axes = [np.linspace(lo, hi, 15) for lo, hi in spans]
    brute, point = best_on(axes)
    for _ in range(3):  # zoom: 11 points over +-2 steps of the last grid around its best point
        steps = [ax[1] - ax[0] for ax in axes]
        axes = [
            np.clip(p + np.linspace(-2, 2, 11) * h, lo, hi) for p, h, (lo, hi) in zip(point, steps, spans)
        ]
        value, point = best_on(axes)
        brute = min(brute, value)
    assert brute >= design.value * (1 - 1e-9)
    assert brute <= design.value * 1.005
    lag_springs = [
        (e.frame_a, e.offset_a, e.frame_b, e.offset_b, e.stiffness, e.free_length) for e in design.elements
    ]
    tau = lag.torques(*args, springs=lag_springs)
    assert ice_integral(motion.t, tau, motion.theta_d).sum() == pytest.approx(design.value, rel=1e-9)


CHAINS = Path(__file__).resolve().parent / "chains"  # a user's own linkage: an inline slider-crank


def test_a_joint_spring_on_a_prismatic_joint_is_refused_before_the_design():
    chain = ClosedChain.from_files(loops=CHAINS / "slider_crank.loop.toml")
    motion = ChainMotion.from_waypoints([[-0.8], [1.2], [-0.8]], [0, 0.8, 1.6], dt=5e-3)
    with pytest.raises(ParameterError, match="element 0: couple joint 'slide' .* is not revolute"):
        optimize_element(chain, motion, joint_spring("slide", 1.0, 0.0), {"stiffness": (0.01, 100.0)})
    with pytest.raises(ParameterError, match="element 0: spring end frame_a 'anchr_top'"):
        optimize_element(chain, motion, PointToPointSpring("anchr_top", "spring_slider", 1.0, 0.1), {})


def test_a_prismatic_actuator_reports_newtons_and_the_largest_peak_of_the_motions():
    """A slider-driven slider-crank: ICE in N^2 s, peaks in N; two motions: the mean and the largest peak."""
    chain = ClosedChain.from_files(loops=CHAINS / "slider_driven.loop.toml")
    slow = ChainMotion.from_waypoints([[0.0], [0.05], [0.0]], [0, 1.0, 2.0], dt=5e-3, weight=3.0)
    fast = ChainMotion.from_waypoints([[0.0], [0.05], [0.0]], [0, 0.3, 0.6], dt=2e-3)
    spring = PointToPointSpring("anchor_top", "spring_slider", 100.0, 0.3)
    d = optimize_element(
        chain,
        [slow, fast],
        spring,
        {"stiffness": (10.0, 1000.0), "free_length": (0.0, 0.6)},
        objective="TAU_MAX",
    )
    units = d.to_dict()["units"]
    assert d.unit == units["value"] == "N" and units["ICE"] == "N^2 s" and units["tau_peak"] == "N"
    peaks = []
    for m in (slow, fast):
        tau = ClosedChain.inverse_dynamics(chain, m.theta, m.theta_d, m.theta_dd, elements=[d.element])
        peaks.append(float(np.abs(tau).max()))
    assert d.metrics["tau_peak"][0] == pytest.approx(max(peaks), rel=1e-12)
    assert d.metrics["tau_max"][0] == pytest.approx(0.75 * peaks[0] + 0.25 * peaks[1], rel=1e-12)
    assert d.value == pytest.approx(d.metrics["tau_max"][0], rel=1e-12)
    assert any("mean of the motions' peaks" in n for n in d.notes)
    assert d.to_dict()["elements"] == [
        {"class": "PointToPointSpring", "frame_a": "anchor_top", "frame_b": "spring_slider"}
    ]


def test_a_fixed_stiffness_box_and_a_forced_useless_spring_are_said_so(chain, motion):
    fixed = optimize_element(chain, motion, SPRING, {"stiffness": (50.0, 50.0), "free_length": (0.0, 0.3)})
    assert fixed.element.stiffness == 50.0
    worse = optimize_element(chain, motion, SPRING, {"stiffness": (1500.0, 2000.0)})
    assert worse.value > worse.references["without"]
    assert any("against no element" in n for n in worse.notes)


def test_the_certificate_of_a_joint_spring_is_its_convexity_bound_and_a_log_grid(chain, motion):
    d = optimize_element(
        chain, motion, joint_spring("crank", 1.0, 0.0), {"stiffness": (0.01, 100.0), "rest": (-3, 3)}
    )
    cert = d.certificate
    assert cert["bound"] <= d.value and cert["bound_gap"] < 1e-4  # tight: the optimum of a convex problem
    assert cert["grid_gap"] >= 0.0 and cert["grid_gap"] < 0.5  # the log-spaced grid comes near it
    assert d.active == () or all(a.startswith("element 0.") for a in d.active)


def test_the_envelope_gradient_of_the_inner_minimum_is_its_derivative():
    """d/dz of the inner minimum (the attachment search's gradient) against central differences of it."""
    from rr4rr_pin.chain.examples import five_bar

    chain = five_bar()
    motion = ChainMotion.from_waypoints(
        [[-0.4, 0.3], [0.4, -0.3], [0.4, -0.3], [-0.4, 0.3]], [0, 0.8, 1.0, 1.8], dt=2e-3
    )
    springs = [
        PointToPointSpring("spring_ground_1", "spring_distal_1", 50.0, 0.1),
        PointToPointSpring("spring_ground_2", "spring_distal_2", 50.0, 0.1),
    ]
    box = {"stiffness": (1.0, 500.0), "free_length": (0.0, 0.3), "offset_a": ((-0.1, 0, -0.1), (0.1, 0, 0.1))}
    slots = [slot(chain, s, box, f"element {i}") for i, s in enumerate(springs)]
    problem = _Problem(
        [motion_terms(chain, motion, {j for s in slots for j in s.joints})], slots, "ice", np.arange(2)
    )
    assert problem.smooth
    z = np.array([0.03, -0.02, -0.05, 0.04])
    _, c, inner = problem.inner(z)
    grad = problem.outer_gradient(z, c, inner.bases)
    h = 1e-5
    for i in range(4):
        e = np.zeros(4)
        e[i] = h
        fd = (problem.inner(z + e)[0] - problem.inner(z - e)[0]) / (2 * h)
        assert grad[i] == pytest.approx(fd, rel=1e-5, abs=1e-9)
