r"""Natural motion of the four-bar in its vertical plane (paper Section 5).

With J1, J2 and J4 held still, the balanced four-bar is a one-degree-of-freedom
oscillator in the crank angle :math:`\theta_3`:

.. math::

    I_{eq}\ddot\theta_3 = m_{eq} g l_3 c_3 - \tau_{3el}(\theta_3)
    \qquad\text{(Eqs. 35 and 39)}

Three models of its free vibration are offered and cross-checked:

* ``"pinocchio"``: the Pinocchio tree with J1, J2, J4 *locked*
  (``buildReducedModel``), the loop closed by the point constraint, the
  accelerations from Pinocchio's constrained ABA and the spring as external
  body forces. It is integrated in the independent coordinate
  :math:`(\theta_3, \dot\theta_3)` (coordinate partitioning): the passive
  joints follow from the loop closure at every step, so the loop stays closed
  by construction, and the residual is reported.
* ``"nonlinear"``: the closed-form ODE above.
* ``"linear"``: the linearization about the static equilibrium
  :math:`\theta_{3e}`, :math:`\theta_3(t) = \theta_{3e} + (\theta_{3,0} - \theta_{3e})\cos\omega_n t`
  with :math:`\omega_n^2 = (\tau_{3el}'(\theta_{3e}) + m_{eq} g l_3 s_{3e}) / I_{eq}`
  (Eqs. 40-44 when the spring is tuned, :math:`\theta_{3e} = 0`).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from ..chain.closed_chain import ClosedChain
from ..chain.loops import LoopDescription
from ..checks import expects, is_real, real, shown
from ..errors import ParameterError
from ..robot.closed_form import constants
from ..robot.model import Robot
from ..robot.params import RobotParams
from .base import Balancing, gravity_moment
from .exact import ExactBalancing

FreeModel = Literal["pinocchio", "nonlinear", "linear"]
FREE_MODELS = ("pinocchio", "nonlinear", "linear")
#: The longest free vibration computed, in natural periods.
MAX_PERIODS = 1000


@expects(params=RobotParams, balancing=Balancing)
def static_equilibrium(params: RobotParams, balancing: Balancing) -> float:
    """Crank angle [rad] where the elastic moment holds gravity, ``tau_3el = m_eq g l3 cos(theta3)``.

    Raises:
        ParameterError: for exact balancing (every angle is an equilibrium) or
            when there is no equilibrium inside the J3 range.
    """
    if isinstance(balancing, ExactBalancing):
        raise ParameterError("exact balancing (EB) is in equilibrium at every theta3: no natural motion")
    moment = gravity_moment(params)

    def net(t: float) -> float:
        return float(balancing.torque(params, t) - moment * math.cos(t))

    lo, hi = params.theta3_range
    grid = np.linspace(lo, hi, 721)
    if lo < 0.0 < hi:  # theta3 = 0, where tuned springs balance, is always a grid point
        grid = np.union1d(grid, [0.0])
    values = np.asarray(balancing.torque(params, grid), dtype=float) - moment * np.cos(
        grid
    )  # net, on the grid
    # a grid point at round-off from zero is a root (a tuned spring at theta3 = 0, where a second
    # root within one grid cell would cancel the sign change)
    exact = np.nonzero(np.abs(values) <= 1e-12 * max(moment, 1.0))[0]
    if len(exact):
        return float(grid[exact[np.argmin(np.abs(grid[exact]))]])
    sign_change = np.nonzero(np.sign(values[:-1]) != np.sign(values[1:]))[0]
    if len(sign_change) == 0:
        raise ParameterError(
            f"{balancing.label} has no static equilibrium in the J3 range "
            f"[{math.degrees(lo):.4g}, {math.degrees(hi):.4g}] deg"
        )
    near = sign_change[np.argmin(np.abs(grid[sign_change]))]
    from scipy.optimize import brentq  # on first use: ~0.6 s to import

    return float(brentq(net, grid[near], grid[near + 1], xtol=1e-15, rtol=4 * np.finfo(float).eps))


def linear_stiffness(params: RobotParams, balancing: Balancing, theta3_eq: float | None = None) -> float:
    """Stiffness of the linearized oscillator about the equilibrium [N m/rad].

    ``tau_3el'(theta3e) + m_eq g l3 sin(theta3e)``: Eq. (40) for TS and (43)
    for LS when the spring is tuned (``theta3e = 0``).
    """
    t = static_equilibrium(params, balancing) if theta3_eq is None else theta3_eq
    return float(balancing.stiffness(params, t)) + gravity_moment(params) * math.sin(t)


@expects(params=RobotParams, balancing=Balancing)
def natural_period(params: RobotParams, balancing: Balancing) -> float:
    """Linearized natural period ``2 pi sqrt(I_eq / k)`` [s] about the static equilibrium, Eqs. (41)/(44)."""
    balancing.check_fits(params)
    k = linear_stiffness(params, balancing)
    if k <= 0:
        raise ParameterError(f"{balancing.label}: the equilibrium is unstable (stiffness {k:.6g} N m/rad)")
    return 2.0 * math.pi * math.sqrt(constants(params).I_eq / k)


@dataclass(frozen=True)
class FreeResponse:
    """A free vibration of the crank angle.

    Attributes:
        model: ``"pinocchio"``, ``"nonlinear"`` or ``"linear"``.
        t: times [s], (K,).
        theta3: crank angle [rad], (K,).
        theta3_d: crank velocity [rad/s], (K,).
        turning_times: times of the turning points (``theta3_d = 0``) after t = 0 [s].
        turning_angles: crank angles there [rad].
        energy_drift: ``max |E - E0| / max T`` over the run (pinocchio model only) [-].
        closure_residual: largest loop-closure error along the run [m] (pinocchio model only).
        energy: total energy at the output samples [J] (pinocchio model only).
        kinetic_peak: largest kinetic energy of the run [J], the scale of ``energy_drift``.
    """

    model: str
    t: np.ndarray
    theta3: np.ndarray
    theta3_d: np.ndarray
    turning_times: np.ndarray
    turning_angles: np.ndarray
    energy_drift: float | None = None
    closure_residual: float | None = None
    energy: np.ndarray | None = None
    kinetic_peak: float | None = None

    @property
    def peak(self) -> float:
        """``|min theta3|`` [rad]: the first negative peak after release (Table 1)."""
        return float(abs(self.turning_angles[0]))

    @property
    def period(self) -> float:
        """Natural period [s]: the time of the first return to the release angle (Table 1)."""
        return float(self.turning_times[1])


class LockedFourBar:
    """The four-bar with J1, J2, J4 held, as a reduced Pinocchio model closed by the loop constraint.

    ``buildReducedModel`` locks J1, J2, J4 of the robot's model; the reduced
    tree, with the robot's loop and gravity, is a
    :class:`~rr4rr_pin.chain.ClosedChain` actuated by J3 alone.

    Args:
        robot: the robot.
        balancing: the balancing device (its force elements act on the reduced model).
        held: the held angles ``(theta1, theta2, theta4)`` [rad].
    """

    @expects(robot=Robot, balancing=Balancing)
    def __init__(
        self, robot: Robot, balancing: Balancing, held: tuple[float, float, float] = (0.0, 0.0, 0.0)
    ):
        self.params, self.balancing = robot.params, balancing
        balancing.check_fits(robot.params)
        theta = np.array([held[0], held[1], 0.0, held[2]])
        q_ref = robot.tree_state(theta)[0]
        locked = [robot.model.getJointId(n) for n in ("J1", "J2", "J4")]
        reduced = pin.buildReducedModel(robot.model, locked, q_ref)
        description = LoopDescription(("J3",), robot.description.loops)
        self.chain = ClosedChain(reduced, description, gravity=robot.model.gravity.linear.copy())
        if self.chain.affine_map is None:
            raise ParameterError("the passive joints of this four-bar are not affine in theta3")
        self.elements = balancing.elements(robot.params)
        self.dynamics = self.chain.dynamics(self.elements)  # checks and binds the elements once
        self._zero = np.zeros(1)

    def acceleration(self, theta3: float, theta3_d: float) -> float:
        """Crank acceleration [rad/s^2] with zero actuator torque, by Pinocchio's constrained ABA.

        One right-hand side of the free vibration: :meth:`ChainDynamics.acceleration
        <rr4rr_pin.chain.dynamics.ChainDynamics.acceleration>`, the same computation as
        ``chain.forward_dynamics`` on one sample.
        """
        return float(self.dynamics.acceleration((theta3,), (theta3_d,), self._zero)[0])

    def energy(self, theta3: float, theta3_d: float) -> tuple[float, float]:
        """``(total, kinetic)`` energy [J]: Pinocchio kinetic + gravity potential + elastic potential."""
        kinetic, gravity, elastic = self.dynamics.energy((theta3,), (theta3_d,))
        return kinetic + gravity + elastic, kinetic

    def energies(self, theta3: ArrayLike, theta3_d: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        """:meth:`energy` of N states at once: ``(total, kinetic)`` [J], each (N,).

        Args:
            theta3: crank angles [rad], (N,).
            theta3_d: crank velocities [rad/s], (N,).
        """
        e = self.chain.energy(np.reshape(theta3, (-1, 1)), np.reshape(theta3_d, (-1, 1)), self.elements)
        return e["total"], e["kinetic"]

    def closure_residual(self, theta3: ArrayLike) -> float:
        """Largest loop-closure error [m] at the crank angle(s) ``theta3`` [rad], a number or (N,)."""
        q = np.atleast_2d(self.chain.tree_state(np.reshape(theta3, (-1, 1)))[0])
        return float(np.linalg.norm(self.chain.closure_residual(q), axis=1).max())

    def static_torque(self, theta3: float) -> float:
        """J3 torque [N m] that holds the crank at rest at ``theta3`` [rad], gravity and device, Pinocchio."""
        return float(self.chain.inverse_dynamics([theta3], [0.0], [0.0], elements=self.elements)[0])

    def inertia(self, theta3: float) -> float:
        """Inertia of the four-bar about J3 [kg m^2]: ``S^T M S`` of Pinocchio's CRBA on the closed loop."""
        q = self.chain.tree_state([theta3])[0]
        m = pin.crba(self.chain.model, self.chain.data, q)
        m = np.triu(m) + np.triu(m, 1).T
        s = self.chain.selection_matrix()
        return float((s.T @ m @ s)[0, 0])

    def natural_period(self, step: float = 2.5e-3) -> float:
        """Linearized natural period [s] from the Pinocchio model alone (compare Eqs. 41/44).

        The equilibrium is the root of :meth:`static_torque` nearest the closed
        form's (Brent, on a bracket shrunk until it holds one sign change); the
        stiffness its slope there by a 6th-order central difference of step
        ``h`` (truncation ~ h^6 |f^(7)| / 140, below 1e-12 relative for springs
        as short as 0.05 m at h = 2.5e-3 rad; round-off ~ eps |f| / h ~ 1e-13 N m/rad);
        the inertia :meth:`inertia`.

        Raises:
            ParameterError: no equilibrium near the closed form's, or an unstable one.
        """
        theta_e = self._equilibrium(static_equilibrium(self.params, self.balancing))
        h = step
        f = [self.static_torque(theta_e + k * h) for k in (-3, -2, -1, 1, 2, 3)]
        slope = (-f[0] + 9 * f[1] - 45 * f[2] + 45 * f[3] - 9 * f[4] + f[5]) / (60 * h)
        if slope <= 0:
            raise ParameterError(
                f"{self.balancing.label}: the equilibrium is unstable (stiffness {slope:.6g} N m/rad)"
            )
        return 2.0 * math.pi * math.sqrt(self.inertia(theta_e) / slope)

    def _equilibrium(self, guess: float) -> float:
        """The root of :meth:`static_torque` nearest ``guess`` [rad]."""
        if self.static_torque(guess) == 0.0:
            return guess
        lo, hi = self.params.theta3_range
        half = 0.05
        while half > 1e-9:
            a, b = max(lo, guess - half), min(hi, guess + half)
            fa, fb = self.static_torque(a), self.static_torque(b)
            if fa * fb < 0:
                from scipy.optimize import brentq  # on first use: ~0.6 s to import

                return float(brentq(self.static_torque, a, b, xtol=1e-15, rtol=4 * np.finfo(float).eps))
            half *= 0.5
        raise ParameterError(
            f"{self.balancing.label}: the Pinocchio model has no static equilibrium "
            f"near theta3 = {guess:.6g} rad"
        )


@expects(robot=(Robot, RobotParams), balancing=Balancing)
def free_vibration(
    robot: Robot | RobotParams,
    balancing: Balancing,
    theta3_0: float,
    periods: float = 2.0,
    model: FreeModel = "pinocchio",
    rtol: float = 1e-10,
    atol: float = 1e-12,
    samples: int = 400,
) -> FreeResponse:
    """Free vibration of the crank from rest at ``theta3_0`` with J1, J2, J4 held (Section 5, Fig. 5).

    Args:
        robot: the robot, or its parameters (a Pinocchio model is built from
            them for ``model="pinocchio"``).
        balancing: the balancing device (TS or LS; a tuned or any other spring).
        theta3_0: release angle [rad].
        periods: duration in linearized natural periods [-].
        model: ``"pinocchio"``, ``"nonlinear"`` (Eqs. 35/39) or ``"linear"`` (Eqs. 40-44).
        rtol: relative tolerance of ``solve_ivp`` (DOP853).
        atol: absolute tolerance [rad, rad/s].
        samples: number of output samples.

    Returns:
        The response; turning points are located by event detection.
    """
    params = robot.params if isinstance(robot, Robot) else robot
    balancing.check_fits(params)
    if model not in FREE_MODELS:
        raise ParameterError(f"model must be one of {FREE_MODELS}, got {model!r}")
    lo, hi = params.theta3_range
    if not (is_real(theta3_0) and lo <= theta3_0 <= hi):
        shown_deg = f"{math.degrees(theta3_0):.6g} deg" if is_real(theta3_0) else shown(theta3_0)
        raise ParameterError(
            f"theta3_0 = {shown_deg} is outside the J3 range "
            f"[{math.degrees(lo):.6g}, {math.degrees(hi):.6g}] deg"
        )
    real(periods, "periods", 0.0, MAX_PERIODS, low_open=True)
    t_end = periods * natural_period(params, balancing)
    t_eval = np.linspace(0.0, t_end, samples)
    if model == "linear":
        return _linear_response(params, balancing, theta3_0, t_eval)
    accel: Callable[[float, float], float]
    if model == "nonlinear":
        k = constants(params)
        moment = gravity_moment(params)

        def accel(theta: float, _rate: float) -> float:  # noqa: F811 - declared above
            return float((moment * math.cos(theta) - balancing.torque(params, theta)) / k.I_eq)

        bar = None
    elif model == "pinocchio":
        bar = LockedFourBar(robot if isinstance(robot, Robot) else Robot(params), balancing)
        accel = bar.acceleration
    else:
        raise ParameterError(f"model must be 'pinocchio', 'nonlinear' or 'linear', got {model!r}")

    def rhs(_t: float, y: np.ndarray) -> list[float]:
        return [y[1], accel(y[0], y[1])]

    def turning(_t: float, y: np.ndarray) -> float:
        return float(y[1])

    from scipy.integrate import solve_ivp  # on first use: ~0.5 s to import

    sol = solve_ivp(
        rhs,
        (0.0, t_end),
        [theta3_0, 0.0],
        method="DOP853",
        t_eval=t_eval,
        events=turning,
        rtol=rtol,
        atol=atol,
    )
    if not sol.success:
        raise RuntimeError(f"free-vibration integration failed: {sol.message}")
    times, states = sol.t_events[0], sol.y_events[0]
    keep = times > 1e-9 * t_end  # the release itself is a turning point
    drift = closure = total = peak = None
    if bar is not None:
        total, kinetic = bar.energies(sol.y[0], sol.y[1])
        peak = float(np.max(kinetic))
        drift = float(np.abs(total - total[0]).max() / peak)
        closure = bar.closure_residual(sol.y[0])
    return FreeResponse(
        model, sol.t, sol.y[0], sol.y[1], times[keep], states[keep, 0], drift, closure, total, peak
    )


def _linear_response(
    params: RobotParams, balancing: Balancing, theta3_0: float, t: np.ndarray
) -> FreeResponse:
    theta_e = static_equilibrium(params, balancing)
    omega = 2.0 * math.pi / natural_period(params, balancing)
    amplitude = theta3_0 - theta_e
    theta = theta_e + amplitude * np.cos(omega * t)
    rate = -amplitude * omega * np.sin(omega * t)
    half = math.pi / omega
    turning_times = half * np.arange(1, int(t[-1] / half) + 1)
    turning_angles = theta_e + amplitude * np.cos(omega * turning_times)
    return FreeResponse("linear", t, theta, rate, turning_times, turning_angles)


#: Gauss-Legendre nodes of :func:`nonlinear_period`'s quadrature.
PERIOD_NODES = 96


@expects(params=RobotParams, balancing=Balancing)
def nonlinear_period(params: RobotParams, balancing: Balancing, theta3_0: float) -> float:
    r"""Period [s] of the nonlinear free vibration (Eqs. 35/39) released at rest from ``theta3_0`` [rad].

    The oscillator conserves :math:`E = \tfrac12 I_{eq}\dot\theta_3^2 + U(\theta_3)` with
    :math:`U = V_{el}(\theta_3) - m_{eq} g l_3 \sin\theta_3` (the device's potential and gravity's,
    Eq. 21). It swings between the release :math:`A = \theta_{3,0}` and the other root :math:`B` of
    :math:`U(B) = U(A)` (Brent, beyond the static equilibrium), and

    .. math::

        T = 2\int_B^A \frac{d\theta}{\sqrt{2 (U(A) - U(\theta)) / I_{eq}}}
          = 2\int_{-\pi/2}^{\pi/2}
            \frac{|h| \cos\varphi\, d\varphi}{\sqrt{2 (U(A) - U(m + h\sin\varphi)) / I_{eq}}}

    with :math:`m = (A + B)/2`, :math:`h = (A - B)/2`: the substitution removes the inverse square
    roots at the turning points, and Gauss-Legendre (:data:`PERIOD_NODES` nodes) integrates the
    smooth rest. It equals the period of :func:`free_vibration` (``model="nonlinear"``, the time of
    the return to the release angle) to 1e-9 relative (``tests/test_natural_motion.py``) in
    about a third of its time (2.7-2.9 ms against 6.4-9.6 ms for TS and LS on this machine).

    Raises:
        ParameterError: a release at the equilibrium, or no turning point inside the J3 range.
    """
    balancing.check_fits(params)
    inertia = constants(params).I_eq
    moment = gravity_moment(params)
    a = float(theta3_0)

    def energy(theta: np.ndarray | float) -> np.ndarray:
        return np.asarray(balancing.potential(params, theta) - moment * np.sin(theta), dtype=float)

    e = static_equilibrium(params, balancing)
    if a == e:
        raise ParameterError(f"theta3_0 = {a!r} rad is the static equilibrium: no vibration")
    lo, hi = params.theta3_range
    top = float(energy(a))

    def gap(theta: float) -> float:
        return float(energy(theta)) - top

    step, b = (e - a) / 64.0, e
    while gap(b + step) < 0.0:
        b += step
        if not lo <= b + step <= hi:
            raise ParameterError(
                f"{balancing.label}: released at {math.degrees(a):.6g} deg the crank leaves the J3 range"
            )
    from scipy.optimize import brentq  # on first use: ~0.6 s to import

    b = float(brentq(gap, b, b + step, xtol=1e-15, rtol=4 * np.finfo(float).eps))
    nodes, weights = np.polynomial.legendre.leggauss(PERIOD_NODES)
    phi = 0.5 * math.pi * nodes
    mid, half = 0.5 * (a + b), 0.5 * (a - b)
    drop = top - energy(mid + half * np.sin(phi))
    integrand = abs(half) * np.cos(phi) / np.sqrt(2.0 * drop / inertia)
    return float(2.0 * 0.5 * math.pi * np.dot(weights, integrand))


@expects(params=RobotParams, balancing=Balancing)
def period_vs_payload(params: RobotParams, balancing: Balancing, payloads: ArrayLike) -> np.ndarray:
    """Natural period [s] of a fixed spring versus payload mass ``m_p`` [kg], by Eq. (41) (Fig. 6).

    The spring keeps its stiffness at ``theta3 = 0`` (``k_ts``, or ``k_ls,eq`` of
    Eq. 45); only ``I_eq = k_T4`` changes with ``m6 = m_ee + m_p`` (Eq. 17).
    """
    k = float(balancing.stiffness(params, 0.0))
    if k <= 0:
        raise ParameterError(f"{balancing.label} has no positive stiffness at theta3 = 0")
    inertia = np.array([constants(params.with_payload(float(m))).I_eq for m in np.atleast_1d(payloads)])
    return 2.0 * np.pi * np.sqrt(inertia / k)


@expects(params=RobotParams, balancing=Balancing)
def unloaded_period(params: RobotParams, balancing: Balancing) -> float:
    """The natural period [s] of a spring tuned on ``params`` once the payload is removed (Eq. 41, Fig. 6).

    :func:`period_vs_payload` at ``m_p = 0``: the stiffness at ``theta3 = 0`` kept, ``I_eq``
    of the robot without payload.
    """
    return float(period_vs_payload(params.with_payload(0.0), balancing, [0.0])[0])
