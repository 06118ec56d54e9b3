r"""The energy of a cycle through the drives, in joules, and its balance.

At every sample the electrical power of axis :math:`i` at the motor's terminals
splits exactly into

.. math::

    P_{e} = \tau_m\omega_m + \frac{R}{k_t^2}\tau_m^2
        = \underbrace{(\tau_j - J_r\ddot q)\dot q}_{\text{links}}
        + \underbrace{J_m n\ddot q\,\omega_m}_{\text{rotor}}
        + \underbrace{\tau_f\dot q}_{\text{friction}}
        + \underbrace{(\tau_m - J_m n\ddot q)\omega_m - \tau_L\dot q}_{\text{gear}}
        + \underbrace{\frac{R}{k_t^2}\tau_m^2}_{\text{copper}}

(:mod:`rr4rr_pin.drives.drive` for the symbols). Integrated over the cycle with
one rule (:mod:`rr4rr_pin.drives.integrals`), and with the driver's
regeneration (:mod:`rr4rr_pin.drives.driver`), the supply's energy closes:

.. math::

    E_{supply} = W_{links} + \Delta T_{rotor} + E_{cu} + E_{f} + E_{gear} + E_{dumped}

where :math:`E_{supply}` is drawn minus regenerated, :math:`W_{links}` the
work on the links (the change of their kinetic and potential energy, springs
included: zero over a closed cycle) and :math:`E_{dumped}` the braking energy
not returned (brake resistor and regeneration losses).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ..checks import array, shown
from ..errors import ParameterError, ShapeError
from ..samples import as_samples, same_shape
from .drive import Drive
from .driver import Driver
from .drivetrain import Drivetrain
from .integrals import negative_part, positive_part, trapezoid


@dataclass(frozen=True)
class CycleEnergy:
    """The energies of a cycle [J]; per-axis arrays have shape (na,): (4,) for J1..J4 of the RR-4R-R.

    Attributes:
        electrical: net electrical energy at each motor's terminals, ``int P_e``.
        motoring: electrical energy each motor draws, ``int P_e^+``.
        braking: electrical energy each motor returns, ``int P_e^-``.
        copper: copper loss ``int R/k_t^2 tau_m^2``.
        friction: friction loss ``int tau_f q_dot``.
        gear: gear loss.
        rotor: change of the rotors' kinetic energy ``int J_m n q_ddot omega_m``.
        links: work on the links ``int (tau_j - J_r q_ddot) q_dot`` (their change of energy).
        positive_work: positive mechanical work on the links ``int ((tau_j - J_r q_ddot) q_dot)^+``.
        supply: energy from the supply, drawn minus regenerated (total of the axes).
        regenerated: energy returned to the supply (total).
        dumped: braking energy not returned (total).

    """

    electrical: np.ndarray
    motoring: np.ndarray
    braking: np.ndarray
    copper: np.ndarray
    friction: np.ndarray
    gear: np.ndarray
    rotor: np.ndarray
    links: np.ndarray
    positive_work: np.ndarray
    supply: float
    regenerated: float
    dumped: float

    @property
    def losses(self) -> float:
        """Copper, friction and gear losses of all axes [J]."""
        return float((self.copper + self.friction + self.gear).sum())

    @property
    def balance_residual(self) -> float:
        """``E_supply - (W_links + dT_rotor + losses + E_dumped)`` [J]: zero to rounding."""
        return self.supply - (float((self.links + self.rotor).sum()) + self.losses + self.dumped)


@dataclass(frozen=True)
class DriveCycle:
    """A cycle through the drives: time series (N, na) ((N, 4) for the RR-4R-R) and the energies.

    Attributes:
        t: sample times [s], (N,).
        motor_torque: ``tau_m`` [N m].
        motor_speed: ``omega_m`` [rad/s].
        electrical_power: ``P_e`` [W].
        energy: the :class:`CycleEnergy`.

    """

    t: np.ndarray
    motor_torque: np.ndarray
    motor_speed: np.ndarray
    electrical_power: np.ndarray
    energy: CycleEnergy

    @property
    def duration(self) -> float:
        """Length of the cycle [s]."""
        return float(self.t[-1] - self.t[0])

    @property
    def rms_torque(self) -> np.ndarray:
        """RMS motor torque of each axis over the cycle, ``sqrt(int tau_m^2 / T)`` [N m], (4,)."""
        return np.sqrt(trapezoid(self.t, self.motor_torque**2) / self.duration)

    @property
    def peak_torque(self) -> np.ndarray:
        """Peak |tau_m| of each axis [N m], (4,)."""
        return np.abs(self.motor_torque).max(axis=0)

    @property
    def peak_speed(self) -> np.ndarray:
        """Peak |omega_m| of each axis [rad/s], (4,)."""
        return np.abs(self.motor_speed).max(axis=0)


def drive_cycle(
    t: ArrayLike, theta_d: ArrayLike, theta_dd: ArrayLike, tau: ArrayLike, drivetrain: Drivetrain
) -> DriveCycle:
    """Motor torques, electrical powers and energies of a sampled cycle of J1..J4 (module docstring).

    Args:
        t: sample times [s], (N,), non-decreasing (an instant may repeat: a jump).
        theta_d: joint speeds [rad/s], (N, 4).
        theta_dd: joint accelerations [rad/s^2], (N, 4).
        tau: joint torques [N m], (N, 4), of the robot carrying the drives' rotors
            (:func:`~rr4rr_pin.drives.with_drives`); friction is added here.
        drivetrain: the drives and the driver.

    """
    if not isinstance(drivetrain, Drivetrain):
        raise ParameterError(f"drivetrain must be a Drivetrain, got {shown(drivetrain)}")
    return axes_cycle(t, theta_d, theta_dd, tau, drivetrain.drives, drivetrain.driver)


def axes_cycle(
    t: ArrayLike,
    theta_d: ArrayLike,
    theta_dd: ArrayLike,
    tau: ArrayLike,
    drives: Sequence[Drive],
    driver: Driver,
) -> DriveCycle:
    """:func:`drive_cycle` for any number of axes, one drive each (a closed chain's actuators).

    Args:
        t: sample times [s], (N,).
        theta_d: joint speeds [rad/s or m/s], (N, na).
        theta_dd: joint accelerations, (N, na).
        tau: joint torques [N m or N], (N, na), with the rotors' reflected inertia (armature) in.
        drives: one :class:`~rr4rr_pin.drives.Drive` per axis, in the columns' order.
        driver: the driver (regeneration, a shared DC bus or not).
    """
    if not isinstance(drives, (list, tuple)) or not drives or not all(isinstance(d, Drive) for d in drives):
        raise ParameterError(f"drives must be Drive objects, one per axis, got {shown(drives)}")
    if not isinstance(driver, Driver):
        raise ParameterError(f"driver must be a Driver, got {shown(driver)}")
    width = len(drives)
    qd, _ = as_samples(theta_d, "theta_d", width)
    qdd = same_shape(theta_dd, "theta_dd", qd)
    tj = same_shape(tau, "tau", qd)
    time = array(t, "t", "s")
    if time.shape != (len(qd),):
        raise ShapeError(f"t must have one time per sample, shape ({len(qd)},), got {time.shape}")
    cols = range(width)
    tau_m = np.column_stack([drives[i].motor_torque(tj[:, i], qd[:, i], qdd[:, i]) for i in cols])
    load = np.column_stack([drives[i].load_torque(tj[:, i], qd[:, i], qdd[:, i]) for i in cols])
    fric = np.column_stack([drives[i].friction.torque(qd[:, i]) for i in cols])
    n = np.array([d.gear_ratio for d in drives])
    j_m = np.array([d.rotating_inertia for d in drives])
    j_r = np.array([d.reflected_inertia for d in drives])
    c_cu = np.array([d.motor.copper_coefficient for d in drives])
    omega = qd * n
    rotor_torque = j_m * n * qdd
    p_links = (tj - j_r * qdd) * qd
    p_copper = c_cu * tau_m**2
    p_gear = (tau_m - rotor_torque) * omega - load * qd
    p_e = tau_m * omega + p_copper
    braking = negative_part(time, p_e)
    if driver.mode == "dc_bus":
        bus = p_e.sum(axis=1)
        drawn, returned = float(positive_part(time, bus)), float(negative_part(time, bus))
    else:
        drawn, returned = float(positive_part(time, p_e).sum()), float(braking.sum())
    regenerated = driver.regeneration * returned
    energy = CycleEnergy(
        electrical=trapezoid(time, p_e),
        motoring=positive_part(time, p_e),
        braking=braking,
        copper=trapezoid(time, p_copper),
        friction=trapezoid(time, fric * qd),
        gear=trapezoid(time, p_gear),
        rotor=trapezoid(time, rotor_torque * omega),
        links=trapezoid(time, p_links),
        positive_work=positive_part(time, p_links),
        supply=drawn - regenerated,
        regenerated=regenerated,
        dumped=returned - regenerated,
    )
    return DriveCycle(time, tau_m, omega, p_e, energy)
