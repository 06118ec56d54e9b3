"""Per-call cost of the constrained forward dynamics: the general path beside ChainDynamics, and the ratio.

The general path (``rr4rr_pin.chain.dynamics.reference_accelerations``, what
``ClosedChain.forward_dynamics`` ran before) checks the elements, builds the
batched numpy placements and a ``pin.Force`` vector on every call; the fast
path binds the elements once, reads Pinocchio's ``data.oMi`` and fills one
force vector in place. Both give the same accelerations (tests/test_dynamics.py,
1e-12 per call). Measured side by side in one run (minimum of interleaved
repeats). The free vibration (Section 5, 7 runs: Table 1 and the 10-period LS
run) is timed with its right-hand side through either path; the integration is
the same (DOP853, rtol 1e-10, atol 1e-12, events). Run:
python benchmarks/bench_forward_dynamics.py
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable

import numpy as np
import pinocchio as pin

from rr4rr_pin import Robot
from rr4rr_pin.balancing import natural_motion
from rr4rr_pin.balancing.base import Balancing
from rr4rr_pin.balancing.natural_motion import LockedFourBar, free_vibration
from rr4rr_pin.chain.dynamics import reference_accelerations
from rr4rr_pin.paper.studies import TABLE1_ANGLES, section5_springs


def per_call(fn: Callable[[], object], calls: int) -> float:
    t0 = time.perf_counter()
    for _ in range(calls):
        fn()
    return (time.perf_counter() - t0) / calls


def side_by_side(label: str, old: Callable[[], object], new: Callable[[], object], calls: int) -> None:
    t_old, t_new = np.inf, np.inf
    for _ in range(5):  # interleaved, so that a change of load hits both
        t_old = min(t_old, per_call(old, calls))
        t_new = min(t_new, per_call(new, calls))
    print(f"  {label:44s} {1e6 * t_old:9.1f} us {1e6 * t_new:9.1f} us {t_old / t_new:7.1f}x")


def old_rhs(bar: LockedFourBar) -> Callable[[float, float], float]:
    """The general path on one state, as ``LockedFourBar.acceleration`` ran it (without its input checks)."""
    chain, constrained = bar.chain, bar.dynamics.constrained

    def rhs(theta3: float, rate: float) -> float:
        q, v, _ = chain.tree_state([[theta3]], [[rate]])
        return float(
            reference_accelerations(chain, constrained, q, v, np.zeros((1, 1)), None, bar.elements)[0, 0]
        )

    return rhs


def old_energy(bar: LockedFourBar) -> Callable[[float, float], float]:
    """One state's energy as ``ClosedChain.energy`` computed it: Pinocchio from q and v, the numpy placements."""
    chain = bar.chain

    def energy(theta3: float, rate: float) -> float:
        q, v, _ = chain.tree_state([[theta3]], [[rate]])
        model, data = chain.model, chain.data
        kinetic = pin.computeKineticEnergy(model, data, q[0], v[0])
        gravity = pin.computePotentialEnergy(model, data, q[0])
        return kinetic + gravity + sum(float(e.potential(model, data, q)[0]) for e in bar.elements)

    return energy


def free_runs(robot: Robot) -> float:
    ts, ls = section5_springs(robot.params)
    t0 = time.perf_counter()
    for angle in TABLE1_ANGLES:
        for spring in (ts, ls):
            free_vibration(robot, spring, math.radians(angle))
    free_vibration(robot, ls, math.radians(20.0), periods=10)
    return time.perf_counter() - t0


def bench_bar(robot: Robot, spring: Balancing) -> None:
    bar = LockedFourBar(robot, spring)
    rhs, energy = old_rhs(bar), old_energy(bar)
    side_by_side(
        f"{spring.label}: acceleration", lambda: rhs(0.1, 0.2), lambda: bar.acceleration(0.1, 0.2), 1000
    )
    side_by_side(f"{spring.label}: energy", lambda: energy(0.1, 0.2), lambda: bar.energy(0.1, 0.2), 1000)


def bench_robot(robot: Robot, spring: Balancing, n: int) -> None:
    rng = np.random.default_rng(0)
    lo, hi = robot.joint_ranges().T
    theta = rng.uniform(0.8 * lo, 0.8 * hi, (n, 4))
    theta_d, tau = rng.normal(0, 1, (n, 4)), rng.normal(0, 5, (n, 4))
    fext = rng.normal(0, 3, (n, robot.model.njoints, 6))
    elements = robot.balancing_elements(spring)
    dynamics = robot.dynamics(elements)
    q, v, _ = robot.tree_state(theta, theta_d)

    def old() -> object:
        return reference_accelerations(robot, dynamics.constrained, q, v, tau, fext, elements)

    if n == 1:
        new = lambda: dynamics.acceleration(theta[0], theta_d[0], tau[0], fext[0])  # noqa: E731
        side_by_side("one sample (ChainDynamics.acceleration)", old, new, 500)
    else:
        new = lambda: dynamics.accelerations(q, v, tau, fext)  # noqa: E731
        side_by_side(f"{n} samples in one call (.accelerations)", old, new, 5)


def main() -> None:
    robot = Robot()
    ts, ls = section5_springs(robot.params)
    print(f"{'':46s} {'general':>12s} {'fast':>12s} {'ratio':>8s}")
    print("Locked four-bar (J1, J2, J4 held), per call:")
    for spring in (ts, ls):
        bench_bar(robot, spring)
    print("Robot (4 actuated joints), LS spring and external forces on every body, per call:")
    for n in (1, 200):
        bench_robot(robot, ls, n)

    print("Free vibration, 7 runs (Table 1 and the 10-period LS run), right-hand side through:")
    fast_rhs = LockedFourBar.acceleration
    t_old, t_new = np.inf, np.inf
    for _ in range(2):
        natural_motion.LockedFourBar.acceleration = lambda self, a, b: old_rhs(self)(a, b)  # type: ignore[method-assign]
        t_old = min(t_old, free_runs(robot))
        natural_motion.LockedFourBar.acceleration = fast_rhs  # type: ignore[method-assign]
        t_new = min(t_new, free_runs(robot))
    print(f"  {'general path / fast path':44s} {t_old:9.3f} s  {t_new:9.3f} s  {t_old / t_new:7.1f}x")


if __name__ == "__main__":
    main()
