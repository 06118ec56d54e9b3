r"""Friction and the natural motion of the four-bar: damped free vibration, energy to sustain it.

With J1, J2, J4 held and the J3 motor unpowered, the joint friction
:math:`\tau_f` (:mod:`rr4rr_pin.drives.friction`) damps the natural motion of
Section 5:

.. math::

    I_{eq}\ddot\theta_3 = m_{eq} g l_3 c_3 - \tau_{3el}(\theta_3) - \tau_f(\dot\theta_3)

(``I_eq`` includes the J3 rotor when the robot carries its drives). Viscous
friction alone decays the amplitude geometrically, by
:math:`e^{-\delta}` per cycle with the logarithmic decrement
:math:`\delta = 2\pi\zeta/\sqrt{1-\zeta^2}`,
:math:`\zeta = b / (2\sqrt{k I_{eq}})`; Coulomb friction alone linearly, by
:math:`4F_c/k` per cycle (linear oscillator). To sustain the natural motion
the J3 motor must cancel the friction, :math:`\tau_j = 0`, :math:`\tau_L = \tau_f`:
per cycle it draws the friction work plus the copper loss of that torque
(harmonic motion of amplitude :math:`A`, viscous friction:
:math:`\pi b\omega A^2 + \frac{R}{k_t^2}\pi b^2\omega A^2` on a direct drive).

The vibration is integrated one stroke at a time (between turning points the
friction is smooth); at a turning point where the net static torque is within
the breakaway friction the crank sticks and stays.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np

from ..balancing.base import Balancing, gravity_moment
from ..balancing.natural_motion import LockedFourBar, natural_period, static_equilibrium
from ..checks import real
from ..errors import ParameterError
from ..robot.closed_form import constants
from ..robot.model import Robot
from ..robot.params import RobotParams
from .drivetrain import Drivetrain, with_drives
from .energy import DriveCycle, drive_cycle
from .friction import Friction

DampedModel = Literal["nonlinear", "pinocchio"]
SustainModel = Literal["nonlinear", "linear"]


@dataclass(frozen=True)
class DampedResponse:
    """A damped free vibration of the crank.

    Attributes:
        t: times [s], (K,); theta3 [rad] and theta3_d [rad/s] at them.
        theta3_eq: the static equilibrium [rad].
        turning_times: times of the turning points after release [s].
        turning_angles: crank angles there [rad].
    """

    t: np.ndarray
    theta3: np.ndarray
    theta3_d: np.ndarray
    theta3_eq: float
    turning_times: np.ndarray
    turning_angles: np.ndarray

    @property
    def amplitudes(self) -> np.ndarray:
        """``|theta3 - theta3_eq|`` at the release and at each turning point [rad]."""
        first = np.array([self.theta3[0]])
        return np.abs(np.concatenate([first, self.turning_angles]) - self.theta3_eq)

    @property
    def decay_per_cycle(self) -> np.ndarray:
        """Amplitude ratio after each full cycle, ``A_{k+2} / A_k`` (same side) [-]."""
        a = self.amplitudes
        return a[2:] / a[:-2]

    @property
    def drop_per_cycle(self) -> np.ndarray:
        """Amplitude lost in each full cycle, ``A_k - A_{k+2}`` [rad]."""
        a = self.amplitudes
        return a[:-2] - a[2:]


def damped_vibration(
    params: RobotParams,
    balancing: Balancing,
    friction: Friction,
    theta3_0: float,
    cycles: float = 3.0,
    model: DampedModel = "nonlinear",
    samples: int = 600,
    rtol: float = 1e-10,
    atol: float = 1e-12,
) -> DampedResponse:
    """The free vibration from rest at ``theta3_0`` [rad] with J3 friction (module docstring).

    Args:
        params: the robot (``with_drives(params, drivetrain)`` to include the J3 rotor).
        balancing: the balancing device.
        friction: the J3 joint friction.
        theta3_0: release angle [rad], inside the J3 range.
        cycles: duration in linearized natural periods [-].
        model: ``"nonlinear"`` (the closed-form ODE) or ``"pinocchio"`` (constrained ABA of the
            four-bar with J1, J2, J4 locked, the friction as the J3 torque).
        samples: output samples.
        rtol: relative tolerance of ``solve_ivp`` (DOP853).
        atol: absolute tolerance [rad, rad/s].

    """
    lo, hi = params.theta3_range
    real(theta3_0, "theta3_0 (in the J3 range)", lo, hi, unit="rad")
    real(cycles, "cycles", 0.0, 1000.0, low_open=True)
    if model == "nonlinear":
        inertia, moment = constants(params).I_eq, gravity_moment(params)

        def accel(theta: float, rate: float, direction: float) -> float:
            static = moment * math.cos(theta) - float(balancing.torque(params, theta))
            return (static - float(friction.moving(rate, direction))) / inertia

    elif model == "pinocchio":
        bar = LockedFourBar(Robot(params), balancing)

        def accel(theta: float, rate: float, direction: float) -> float:
            tau = (-float(friction.moving(rate, direction)),)
            return float(bar.dynamics.acceleration((theta,), (rate,), tau)[0])  # forward_dynamics, one state

    else:
        raise ParameterError(f"model must be 'nonlinear' or 'pinocchio', got {model!r}")
    t_end = cycles * natural_period(params, balancing)
    t_eval = np.linspace(0.0, t_end, samples)
    theta_out, rate_out = np.full(samples, float(theta3_0)), np.zeros(samples)
    turn_t, turn_a = [], []
    t0, theta = 0.0, float(theta3_0)
    while t0 < t_end:
        static = gravity_moment(params) * math.cos(theta) - float(balancing.torque(params, theta))
        if abs(static) <= friction.breakaway:  # at rest and held by static friction: it sticks
            theta_out[t_eval >= t0] = theta
            rate_out[t_eval >= t0] = 0.0
            break
        direction = math.copysign(1.0, static)

        def stop(_t: float, y: np.ndarray, d: float = direction) -> float:
            return float(y[1] * d)

        stop.terminal, stop.direction = True, -1.0  # type: ignore[attr-defined]
        from scipy.integrate import solve_ivp  # on first use: scipy.integrate costs ~0.5 s to import

        sol = solve_ivp(
            lambda _t, y, d=direction: [y[1], accel(y[0], y[1], d)],
            (t0, t_end),
            [theta, 0.0],
            method="DOP853",
            events=stop,
            dense_output=True,
            rtol=rtol,
            atol=atol,
        )
        if not sol.success:
            raise RuntimeError(f"damped-vibration integration failed: {sol.message}")
        t1 = float(sol.t[-1])
        inside = (t_eval >= t0) & (t_eval <= t1)
        theta_out[inside], rate_out[inside] = sol.sol(t_eval[inside])
        if not sol.t_events[0].size:  # the end of the run inside a stroke
            break
        t0, theta = t1, float(sol.y_events[0][0][0])
        turn_t.append(t0)
        turn_a.append(theta)
    theta_e = static_equilibrium(params, balancing)
    return DampedResponse(t_eval, theta_out, rate_out, theta_e, np.array(turn_t), np.array(turn_a))


def sustain_natural_motion(
    params: RobotParams,
    balancing: Balancing,
    drivetrain: Drivetrain,
    amplitude: float,
    model: SustainModel = "nonlinear",
    samples: int = 2001,
) -> DriveCycle:
    """One cycle of the undamped natural motion, with the J3 drive cancelling its friction.

    The crank moves as the frictionless natural motion of amplitude ``amplitude``
    [rad] about the static equilibrium (J1, J2, J4 still); the J3 joint torque
    of the links is zero and the drive supplies the friction. The cycle's
    energy (``.energy.supply`` [J]) is what sustains the natural motion.

    Args:
        params: the robot (its rotors are taken from ``drivetrain``).
        balancing: the balancing device (tuned on ``with_drives(params, drivetrain)``).
        drivetrain: the drives (J3's friction, motor and gear are used).
        amplitude: amplitude about the equilibrium [rad] (> 0).
        model: ``"nonlinear"`` (one period of the closed-form ODE, to its return)
            or ``"linear"`` (harmonic at the linearized period).
        samples: samples over the cycle.

    """
    real(amplitude, "amplitude", 0.0, math.pi / 2, low_open=True, unit="rad")
    p = with_drives(params, drivetrain)
    theta_e = static_equilibrium(p, balancing)
    if model == "linear":
        omega = 2.0 * math.pi / natural_period(p, balancing)
        t = np.linspace(0.0, 2.0 * math.pi / omega, samples)
        theta = theta_e + amplitude * np.cos(omega * t)
        rate = -amplitude * omega * np.sin(omega * t)
        acc = -(omega**2) * amplitude * np.cos(omega * t)
    elif model == "nonlinear":
        inertia, moment = constants(p).I_eq, gravity_moment(p)

        def rhs(_t: float, y: np.ndarray) -> list[float]:
            return [y[1], (moment * math.cos(y[0]) - float(balancing.torque(p, y[0]))) / inertia]

        def back(_t: float, y: np.ndarray) -> float:
            return float(y[1])

        back.direction = -1.0  # type: ignore[attr-defined] # the rate turns from + to -: one period
        start = [theta_e + amplitude, 0.0]
        from scipy.integrate import solve_ivp  # on first use

        sol = solve_ivp(
            rhs,
            (0.0, 3 * natural_period(p, balancing)),
            start,
            "DOP853",
            events=back,
            dense_output=True,
            rtol=1e-12,
            atol=1e-14,
        )
        returns = sol.t_events[0][sol.t_events[0] > 1e-9 * sol.t[-1]]  # the release is not a return
        period = float(returns[0])
        t = np.linspace(0.0, period, samples)
        theta, rate = sol.sol(t)
        acc = np.array([rhs(0.0, np.array([a, b]))[1] for a, b in zip(theta, rate, strict=True)])
    else:
        raise ParameterError(f"model must be 'nonlinear' or 'linear', got {model!r}")
    qd, qdd = np.zeros((samples, 4)), np.zeros((samples, 4))
    qd[:, 2], qdd[:, 2] = rate, acc
    return drive_cycle(t, qd, qdd, np.zeros((samples, 4)), drivetrain)
