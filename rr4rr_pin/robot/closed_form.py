r"""Closed-form Lagrangian dynamics of the RR-4R-R (paper Section 4).

The kinetic energy (13) is written with the constants ``k_T1 .. k_T7``
(Eqs. 14-20) and the gravity potential (21) with the equivalent mass
``m_eq``. With :math:`w = \dot\theta_1 + \dot\theta_2`, the Lagrange
equations (4) give the actuator torques

.. math::

    \tau_1 &= (k_{T1} + k_{T2} + k_{T3} + k_{T5} c_3^2 + k_{T6} s_3^2 + k_{T7} c_2 c_3)\ddot\theta_1
        + (k_{T2} + k_{T3} + k_{T5} c_3^2 + k_{T6} s_3^2 + \tfrac12 k_{T7} c_2 c_3)\ddot\theta_2
        + k_{T3}\ddot\theta_4 - \tfrac12 k_{T7} s_2 s_3 \ddot\theta_3 \\
        &\quad + 2 (k_{T6} - k_{T5}) s_3 c_3 \dot\theta_3 w
        - \tfrac12 k_{T7}\big[s_2 c_3 \dot\theta_2 (2\dot\theta_1 + \dot\theta_2)
        + 2 c_2 s_3 \dot\theta_3 w + s_2 c_3 \dot\theta_3^2\big] \\
    \tau_2 &= (k_{T2} + k_{T3} + k_{T5} c_3^2 + k_{T6} s_3^2 + \tfrac12 k_{T7} c_2 c_3)\ddot\theta_1
        + (k_{T2} + k_{T3} + k_{T5} c_3^2 + k_{T6} s_3^2)\ddot\theta_2 + k_{T3}\ddot\theta_4 \\
        &\quad + 2 (k_{T6} - k_{T5}) s_3 c_3 \dot\theta_3 w + \tfrac12 k_{T7} s_2 c_3 \dot\theta_1^2 \\
    \tau_3 &= I_{eq}\ddot\theta_3 - m_{eq} g l_3 c_3 + \tau_{3el}(\theta_3)
        - \tfrac12 k_{T7} s_2 s_3 \ddot\theta_1 + \tfrac12 k_{T7} c_2 s_3 \dot\theta_1^2
        + (k_{T5} - k_{T6}) s_3 c_3 w^2 \\
    \tau_4 &= k_{T3} (\ddot\theta_1 + \ddot\theta_2 + \ddot\theta_4)

plus ``armature_i * theta_i_dd``, the reflected rotor inertia of each drive
(zero in the paper; ``I_eq = k_T4 + armature_3``),
i.e. Eqs. (29), (30), (24)/(28) and (31), with the typo of the printed
Eq. (29) corrected (see ``docs/errata.md``). ``tau_3el`` is the elastic torque
of the balancing device, a function of ``theta3`` only (zero without
balancing).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from ..checks import array, expects, finite_result
from ..jit import kernel
from ..samples import as_samples, same_shape, unbatch
from .params import RobotParams

_MODULE = "rr4rr_pin.robot._compiled"
#: Fewer samples than this take the numpy path by default (the compiled call's fixed cost).
COMPILED_MIN = 64


@dataclass(frozen=True)
class DynamicConstants:
    """The constants of the kinetic and potential energy, Eqs. (14)-(21).

    Attributes:
        kT1 .. kT6: inertia constants [kg m^2]; ``kT7`` [kg m^2] too.
        m_eq: equivalent mass of the four-bar, Eq. (21) [kg].
        I_eq: equivalent inertia of the four-bar, ``I_eq = k_T4 + J_r3`` [kg m^2].
        J_r3: reflected rotor inertia of the J3 drive, ``params.armature[2]`` [kg m^2]
            (zero in the paper).

    """

    kT1: float
    kT2: float
    kT3: float
    kT4: float
    kT5: float
    kT6: float
    kT7: float
    m_eq: float
    J_r3: float = 0.0

    @property
    def I_eq(self) -> float:  # noqa: N802 - the paper's symbol
        """Equivalent inertia of the four-bar with J1, J2 still, ``k_T4 + J_r3`` [kg m^2]."""
        return self.kT4 + self.J_r3


@expects(params=RobotParams)
def constants(params: RobotParams) -> DynamicConstants:
    r"""Compute ``k_T1 .. k_T7`` (Eqs. 14-20) and ``m_eq`` (Eq. 21).

    .. math::

        k_{T1} &= I_{G1} + m_1 l_{G1}^2 + (m_2 + m_3 + m_4 + m_5 + m_6) l_1^2,\quad
        k_{T2} = I_{G2} + I_{G5},\quad k_{T3} = I_{G6} \\
        k_{T4} &= m_3 l_{G3}^2 + m_4 l_{G4}^2 + (m_5 + m_6) l_3^2 + I_{P3yy} + I_{P4yy} \\
        k_{T5} &= m_3 l_{G3}^2 + m_4 l_{G4}^2 + (m_5 + m_6) l_3^2 + I_{P3zz} + I_{P4zz},\quad
        k_{T6} = I_{P3xx} + I_{P4xx} \\
        k_{T7} &= 2 l_1 (m_3 l_{G3} + m_4 l_{G4} + (m_5 + m_6) l_3),\quad
        m_{eq} = m_5 + m_6 + m_3 l_{G3}/l_3 + m_4 l_{G4}/l_3
    """
    p = params
    m56 = p.m5 + p.m6
    arm = p.m3 * p.lG3**2 + p.m4 * p.lG4**2 + m56 * p.l3**2
    return DynamicConstants(
        kT1=p.IG1 + p.m1 * p.lG1**2 + (p.m2 + p.m3 + p.m4 + m56) * p.l1**2,
        kT2=p.IG2 + p.IG5,
        kT3=p.IG6,
        kT4=arm + p.IP3yy + p.IP4yy,
        kT5=arm + p.IP3zz + p.IP4zz,
        kT6=p.IP3xx + p.IP4xx,
        kT7=2.0 * p.l1 * (p.m3 * p.lG3 + p.m4 * p.lG4 + m56 * p.l3),
        m_eq=m56 + (p.m3 * p.lG3 + p.m4 * p.lG4) / p.l3,
        J_r3=p.armature[2],
    )


@expects(params=RobotParams)
def gravity_torque(params: RobotParams, theta3: ArrayLike) -> np.ndarray:
    """Gravitational moment on J3, ``tau_3g = m_eq g l3 cos(theta3)`` [N m] (Eq. 33).

    Args:
        params: robot parameters.
        theta3: crank angle [rad], any shape.

    """
    return constants(params).m_eq * params.g * params.l3 * np.cos(array(theta3, "theta3", "rad"))


@expects(params=RobotParams)
def constants_vector(params: RobotParams) -> np.ndarray:
    """``[k_T1 .. k_T7, m_eq, g l3]`` as one array (9,) [kg m^2, kg, m^2/s^2], for the compiled kernel."""
    k = constants(params)
    return np.array([k.kT1, k.kT2, k.kT3, k.kT4, k.kT5, k.kT6, k.kT7, k.m_eq, params.g * params.l3])


def torque_terms(
    c: Any, t2: Any, t3: Any, d1: Any, d2: Any, d3: Any, a1: Any, a2: Any, a3: Any, a4: Any, el: Any
) -> tuple[Any, Any, Any, Any]:
    """The four torques of the module docstring from the joint state, written once.

    Plain arithmetic on scalars or arrays alike: :func:`torques` runs it on
    numpy arrays of samples, the compiled kernel (``robot/_compiled.py``) on
    one sample at a time; the same expressions in the same order.

    Args:
        c: :func:`constants_vector`.
        t2: theta2 [rad].
        t3: theta3 [rad].
        d1: theta1_d [rad/s].
        d2: theta2_d [rad/s].
        d3: theta3_d [rad/s].
        a1: theta1_dd [rad/s^2].
        a2: theta2_dd [rad/s^2].
        a3: theta3_dd [rad/s^2].
        a4: theta4_dd [rad/s^2].
        el: elastic moment on J3 [N m].

    Returns:
        ``(tau1, tau2, tau3, tau4)`` [N m].
    """
    kT1, kT2, kT3, kT4, kT5, kT6, kT7, m_eq, gl3 = c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], c[8]
    s2, c2, s3, c3 = np.sin(t2), np.cos(t2), np.sin(t3), np.cos(t3)
    w = d1 + d2
    horiz = kT5 * c3**2 + kT6 * s3**2
    cross = 0.5 * kT7 * c2 * c3
    coupling = 2.0 * (kT6 - kT5) * s3 * c3 * d3 * w
    tau1 = (
        (kT1 + kT2 + kT3 + horiz + 2.0 * cross) * a1
        + (kT2 + kT3 + horiz + cross) * a2
        + kT3 * a4
        - 0.5 * kT7 * s2 * s3 * a3
        + coupling
        - 0.5 * kT7 * (s2 * c3 * d2 * (2.0 * d1 + d2) + 2.0 * c2 * s3 * d3 * w + s2 * c3 * d3**2)
    )
    tau2 = (
        (kT2 + kT3 + horiz + cross) * a1
        + (kT2 + kT3 + horiz) * a2
        + kT3 * a4
        + coupling
        + 0.5 * kT7 * s2 * c3 * d1**2
    )
    tau3 = (
        kT4 * a3
        - m_eq * gl3 * c3
        + el
        - 0.5 * kT7 * s2 * s3 * a1
        + 0.5 * kT7 * c2 * s3 * d1**2
        + (kT5 - kT6) * s3 * c3 * w**2
    )
    tau4 = kT3 * (a1 + a2 + a4)
    return tau1, tau2, tau3, tau4


@expects(params=RobotParams)
def torques(
    params: RobotParams,
    theta: ArrayLike,
    theta_d: ArrayLike,
    theta_dd: ArrayLike,
    tau3_elastic: ArrayLike | float = 0.0,
    use_numba: bool | None = None,
) -> np.ndarray:
    """Actuator torques tau1..tau4 of Eqs. (29), (30), (24)/(28), (31) (module docstring).

    Args:
        params: robot parameters.
        theta: joint angles [rad], shape (4,) or (N, 4).
        theta_d: joint velocities [rad/s], same shape.
        theta_dd: joint accelerations [rad/s^2], same shape.
        tau3_elastic: elastic moment of the balancing device on J3 [N m],
            scalar or shape (N,); it enters ``tau3`` with a plus sign.
        use_numba: the compiled kernel (``True``), numpy (``False``), or
            either (``None``: compiled for at least :data:`COMPILED_MIN` samples
            when numba is available, see :mod:`rr4rr_pin.jit`).

    Returns:
        Torques [N m], same shape as ``q``.

    Raises:
        ImportError: ``use_numba=True`` without numba.
    """
    qs, single = as_samples(theta, "theta")
    qds = same_shape(theta_d, "theta_d", qs)
    qdds = same_shape(theta_dd, "theta_dd", qs)
    c = constants_vector(params)
    compiled = None if use_numba is None and len(qs) < COMPILED_MIN else kernel(_MODULE, "torques", use_numba)
    if compiled is not None:
        el = np.ascontiguousarray(np.broadcast_to(np.asarray(tau3_elastic, dtype=float), (len(qs),)))
        tau = compiled(c, qs, qds, qdds, el)
    else:
        _, t2, t3, _ = qs.T
        d1, d2, d3, _ = qds.T
        a1, a2, a3, a4 = qdds.T
        tau = np.empty_like(qs)
        with np.errstate(over="ignore", invalid="ignore"):  # an overflow is refused below, not warned of
            tau[:, 0], tau[:, 1], tau[:, 2], tau[:, 3] = torque_terms(
                c, t2, t3, d1, d2, d3, a1, a2, a3, a4, tau3_elastic
            )
    if any(params.armature):  # the drives' rotors: k_T4 + armature_3 = I_eq on J3 (Eq. 17 plus the rotor)
        tau = tau + qdds * np.asarray(params.armature)
    return unbatch(finite_result(tau, "the closed-form torques"), single)


@expects(params=RobotParams)
def tau3_simplified(
    params: RobotParams, theta3: ArrayLike, theta3_dd: ArrayLike, tau3_elastic: ArrayLike | float = 0.0
) -> np.ndarray:
    """tau3 with J1 and J2 at rest, Eqs. (33)/(37): ``I_eq theta3_dd - tau_3g + tau_3el`` [N m].

    Args:
        params: robot parameters.
        theta3: crank angle [rad].
        theta3_dd: crank acceleration [rad/s^2], same shape.
        tau3_elastic: elastic moment on J3 [N m], broadcastable.

    """
    k = constants(params)
    accel = array(theta3_dd, "theta3_dd", "rad/s^2")
    return k.I_eq * accel - gravity_torque(params, theta3) + array(tau3_elastic, "tau3_elastic", "N m")
