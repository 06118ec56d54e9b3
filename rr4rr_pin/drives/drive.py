r"""A drive: a motor, a gear (ratio and efficiency) and the joint's friction.

The motor turns :math:`n` times faster than the joint, :math:`\omega_m = n\dot q`
(:math:`n = 1`: direct drive). The torque the gear must deliver to the joint
is the joint torque of the links (the robot's inverse dynamics) plus the
joint friction. The gear transmits it with efficiency :math:`\eta_g` in the
direction of the power flow (:math:`\eta_b`, the back-drive efficiency,
equals :math:`\eta_g` unless given), and the rotor adds its own inertia on the motor
side:

.. math::

    \tau_L = \tau_{links} + \tau_f(\dot q), \qquad
    \tau_m = J_m n \ddot q + \begin{cases}
        \tau_L / (n\eta_g) & \tau_L \dot q \ge 0 \ \text{(motoring)} \\
        \tau_L\,\eta_b / n & \tau_L \dot q < 0 \ \text{(back-driven)}
    \end{cases}

(:math:`J_m` includes any inertia turning with the motor, ``input_inertia``).
The rotor inertia reflected to the joint, :math:`J_r = n^2 J_m`, enters the
robot's dynamics as Pinocchio's armature (:func:`rr4rr_pin.drives.with_drives`)
so that the natural period and the spring tuning see it; the joint torque of
such a robot is :math:`\tau_j = \tau_{links} + J_r\ddot q`, from which
:meth:`Drive.motor_torque` takes the rotor's part back to the motor side.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from ..checks import real, shown
from ..errors import ParameterError
from .catalogue import Catalogue, lookup_motor
from .files import build
from .friction import Friction
from .motor import Motor

#: The range of a gear ratio [-]: a speed-up of 1000 to a reduction of 1e5 (harmonic drives reach ~200).
GEAR_RATIO = (1e-3, 1e5)
#: The lowest gear efficiency [-] (a self-locking worm is ~0.3; below 1 % is not a gear).
MIN_EFFICIENCY = 1e-2
#: The largest inertia at a gear input [kg m^2].
MAX_INERTIA = 1e2


@dataclass(frozen=True)
class Drive:
    """The drive of one joint.

    Attributes:
        motor: the motor.
        gear_ratio: ``n = omega_m / q_dot`` (1 = direct drive).
        gear_efficiency: ``eta_g`` in (0, 1] (1 for a direct drive).
        friction: the joint friction (at the joint side).
        input_inertia: inertia turning with the motor besides its rotor (coupling,
            pulley, ball screw) [kg m^2], on the motor side of the gear.
        backdrive_efficiency: efficiency when the load drives the motor; ``None``:
            ``gear_efficiency`` (a ball screw's is lower, about ``2 - 1 / eta``).

    A prismatic joint works the same way in its units: force [N], speed [m/s],
    ``gear_ratio`` in [rad/m] (a ball screw of lead ``p``: ``2 pi / p``).

    The numbers are stored as Python floats.

    Raises:
        ParameterError: a gear ratio that is not > 0, a gear efficiency outside (0, 1], a
            back-drive efficiency outside [0, 1], a negative input inertia, or a motor or
            friction of another type.

    """

    motor: Motor
    gear_ratio: float = 1.0
    gear_efficiency: float = 1.0
    friction: Friction = field(default_factory=Friction)
    input_inertia: float = 0.0
    backdrive_efficiency: float | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.motor, Motor):
            raise ParameterError(f"motor must be a Motor, got {shown(self.motor)}")
        if not isinstance(self.friction, Friction):
            raise ParameterError(f"friction must be a Friction, got {shown(self.friction)}")
        checked = {
            "gear_ratio": real(self.gear_ratio, "gear_ratio", *GEAR_RATIO),
            "gear_efficiency": real(self.gear_efficiency, "gear_efficiency", MIN_EFFICIENCY, 1.0),
            "input_inertia": real(self.input_inertia, "input_inertia", 0.0, MAX_INERTIA, unit="kg m^2"),
        }
        if self.backdrive_efficiency is not None:
            back = self.backdrive_efficiency
            checked["backdrive_efficiency"] = real(back, "backdrive_efficiency", 0.0, 1.0)
        for name, value in checked.items():
            object.__setattr__(self, name, value)

    @property
    def rotating_inertia(self) -> float:
        """Inertia turning at motor speed, ``J_m`` + the input inertia [kg m^2]."""
        return self.motor.J_m + self.input_inertia

    @property
    def reflected_inertia(self) -> float:
        """Rotor inertia seen at the joint, ``J_r = n^2 J_m`` [kg m^2] (the robot's armature)."""
        return self.gear_ratio**2 * self.rotating_inertia

    def motor_speed(self, q_dot: ArrayLike) -> np.ndarray:
        """Motor speed ``omega_m = n q_dot`` [rad/s] of joint speeds [rad/s]."""
        return self.gear_ratio * np.asarray(q_dot, dtype=float)

    def load_torque(self, tau_joint: ArrayLike, q_dot: ArrayLike, q_ddot: ArrayLike) -> np.ndarray:
        """Torque the gear delivers to the joint, ``tau_L = tau_j - J_r q_ddot + tau_f`` [N m].

        Args:
            tau_joint: joint torque of the robot with this drive's rotor (armature) [N m].
            q_dot: joint speed [rad/s].
            q_ddot: joint acceleration [rad/s^2].

        """
        qd = np.asarray(q_dot, dtype=float)
        rotor = self.reflected_inertia * np.asarray(q_ddot, dtype=float)
        return np.asarray(tau_joint, dtype=float) - rotor + self.friction.torque(qd)

    def motor_torque(self, tau_joint: ArrayLike, q_dot: ArrayLike, q_ddot: ArrayLike) -> np.ndarray:
        """Motor torque ``tau_m`` [N m] (module docstring); arguments as :meth:`load_torque`."""
        qd = np.asarray(q_dot, dtype=float)
        load = self.load_torque(tau_joint, qd, q_ddot)
        n, eta = self.gear_ratio, self.gear_efficiency
        back = eta if self.backdrive_efficiency is None else self.backdrive_efficiency
        through = np.where(load * qd >= 0.0, load / (n * eta), load * back / n)
        return self.rotating_inertia * n * np.asarray(q_ddot, dtype=float) + through

    def with_motor(self, motor: Motor) -> Drive:
        """The same gear and friction with another motor."""
        return dataclasses.replace(self, motor=motor)

    @classmethod
    def from_dict(cls, data: Any, catalogue: Catalogue | None = None, where: str = "drive") -> Drive:
        """A drive from its table, as :meth:`to_dict` gives or a drivetrain file's ``[[axis]]`` holds.

        Args:
            data: ``motor`` (required: a name in ``catalogue`` or a table of :class:`Motor`
                fields), ``friction`` (a table of :class:`Friction` fields) and the other fields.
            catalogue: where a motor given by name is looked up (default: the example
                catalogue, ILLUSTRATIVE values).
            where: what the table is, for the messages (``"d.toml: axis J2"``).

        Raises:
            ParameterError: not a table, an unknown or missing field, or an invalid value
                (named with ``where`` and the key).
        """

        def motor(value: Any, at: str) -> Motor:
            return lookup_motor(value, catalogue, at)

        return build(cls, data, where, {"motor": motor, "friction": Friction.from_dict})

    def to_dict(self) -> dict[str, Any]:
        """The drive as plain data (TOML, YAML, JSON): the motor and friction as full tables.

        ``backdrive_efficiency`` is left out when ``None``; :meth:`from_dict` rebuilds an equal drive.
        """
        out: dict[str, Any] = {
            "motor": self.motor.to_dict(),
            "gear_ratio": self.gear_ratio,
            "gear_efficiency": self.gear_efficiency,
            "friction": self.friction.to_dict(),
            "input_inertia": self.input_inertia,
        }
        if self.backdrive_efficiency is not None:
            out["backdrive_efficiency"] = self.backdrive_efficiency
        return out
