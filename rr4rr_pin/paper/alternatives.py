r"""The indexes and normalizations a reading of Section 9 may stand for ICE and Fig. 19's percentage.

Eq. (48) is :func:`eq48`; the others are what the paper might have computed instead (no gating,
a strict gating, one gating for a shared DC bus, J3 only, positive work, a root, a weighting of
the J1/J2 shares), and the normalizations of a difference ``spring - EB`` (of WB as Section 9
says, of EB as Fig. 20 does, of WB + EB). Each takes the samples of a task and returns a number;
:class:`~rr4rr_pin.paper.readings.Setting` holds the one in use.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from ..tasks.indexes import ice_integral

#: An index of a task: ``(t [s], tau [N m] (N, 4), theta_d [rad/s] (N, 4)) -> value``.
Index = Callable[[np.ndarray, np.ndarray, np.ndarray], float]
#: A normalization: ``(spring, EB, WB) -> percentage`` [%].
Normalization = Callable[[float, float, float], float]


def eq48(t: np.ndarray, tau: np.ndarray, theta_d: np.ndarray) -> float:
    """ICE of Eq. (48) [N^2 m^2 s]: every actuator, ``sigma_i = 1`` where ``P_i >= 0``."""
    return float(ice_integral(t, tau, theta_d).sum())


def j3_only(t: np.ndarray, tau: np.ndarray, theta_d: np.ndarray) -> float:
    """Eq. (48) over the crank actuator J3 only [N^2 m^2 s]."""
    return float(ice_integral(t, tau[:, 2], theta_d[:, 2]))


def strict_power(t: np.ndarray, tau: np.ndarray, theta_d: np.ndarray) -> float:
    """Eq. (48) with ``sigma_i = 1`` only where ``P_i > 0`` [N^2 m^2 s]: holding a torque at rest is free.

    The two differ on the steps of zero power at both ends (the stops, ``theta_d = 0``): Eq. (48)
    minus their trapezoids. A move's last step keeps its share (the power is positive on the open
    step).
    """
    rest = tau * theta_d == 0.0
    held = rest[:-1] & rest[1:]
    trapezoids = 0.5 * np.diff(t)[:, None] * (tau[:-1] ** 2 + tau[1:] ** 2)
    return eq48(t, tau, theta_d) - float(trapezoids[held].sum())


def ungated(t: np.ndarray, tau: np.ndarray, theta_d: np.ndarray) -> float:
    """``sum_i int tau_i^2 dt`` [N^2 m^2 s]: no gating (braking costs as much as driving)."""
    return float(np.trapezoid(tau * tau, t, axis=0).sum())


def bus_gated(t: np.ndarray, tau: np.ndarray, theta_d: np.ndarray) -> float:
    """``int sigma sum_i tau_i^2 dt`` with one ``sigma = [sum_i P_i >= 0]`` [N^2 m^2 s]: a shared DC bus.

    A braking joint feeds the others through the bus; the effort counts while the bus draws power.
    Computed by :func:`~rr4rr_pin.tasks.indexes.ice_integral` on the one column
    ``|tau| = sqrt(sum tau_i^2)`` with the power ``sum P_i``.
    """
    magnitude = np.sqrt(np.sum(tau * tau, axis=1))
    power = np.sum(tau * theta_d, axis=1)
    rate = np.divide(power, magnitude, out=np.zeros_like(power), where=magnitude > 0)
    return float(ice_integral(t, magnitude, rate))


def positive_work(t: np.ndarray, tau: np.ndarray, theta_d: np.ndarray) -> float:
    """``sum_i int max(P_i, 0) dt`` [J]: the positive mechanical work instead of ICE."""
    return float(np.trapezoid(np.maximum(tau * theta_d, 0.0), t, axis=0).sum())


def root_of_eq48(t: np.ndarray, tau: np.ndarray, theta_d: np.ndarray) -> float:
    """``sqrt(ICE)`` [N m s^0.5]: an RMS-like torque instead of its square."""
    return math.sqrt(eq48(t, tau, theta_d))


def weighted_eq48(weight: float) -> Index:
    """Eq. (48) with the J1 and J2 shares times ``weight`` [-] (the J3, J4 shares kept)."""

    def index(t: np.ndarray, tau: np.ndarray, theta_d: np.ndarray) -> float:
        shares = ice_integral(t, tau, theta_d)
        return float(weight * (shares[0] + shares[1]) + shares[2] + shares[3])

    index.__doc__ = f"Eq. (48) with the J1, J2 shares times {weight:.4g}."
    return index


def of_wb(spring: float, eb: float, wb: float) -> float:
    """``100 (spring - EB) / WB`` [% of WB]: Fig. 19 as Section 9 describes it."""
    return 100.0 * (spring - eb) / wb


def of_eb(spring: float, eb: float, wb: float) -> float:
    """``100 (spring - EB) / EB`` [% of EB]: as Fig. 20 compares peaks."""
    return 100.0 * (spring - eb) / eb


def of_wb_plus_eb(spring: float, eb: float, wb: float) -> float:
    """``100 (spring - EB) / (WB + EB)`` [%]."""
    return 100.0 * (spring - eb) / (wb + eb)
