r"""Energy models as design-map metrics: copper loss and DC-bus energy per cycle [J].

A :class:`~rr4rr_pin.tasks.metrics.Metric` sees the joint torques and speeds
of a task, not its accelerations. With a gear efficiency of 1 the motor torque
needs none: :math:`\tau_m = J_m n\ddot q + (\tau_j - n^2 J_m\ddot q + \tau_f)/n
= (\tau_j + \tau_f)/n`, so :func:`drive_cycle` with zero accelerations gives
the exact motor torques, copper losses and supply energy (its rotor/links
split is then not meaningful, and is not used). Metrics are therefore built
only for drivetrains whose axes with a rotor have ``gear_efficiency = 1``
(lump the gear losses into the joint friction); the joint torques must come
from the robot carrying the rotors, ``sweep(with_drives(params, drivetrain), ...)``.

At import this module registers ``E_cu`` (copper loss of the four motors) and
``E_bus`` (energy from a shared DC bus with a brake chopper) for the example
drivetrain (:func:`~rr4rr_pin.drives.drivetrain.example_drivetrain`, ILLUSTRATIVE
values); :func:`register_drive_metrics` registers them for your drives. A
process pool sees the metrics registered at import (``rr4rr_pin`` imports this
module); register your own in an importable module, or sweep with
``executor="serial"``.
"""

from __future__ import annotations

import numpy as np

from ..errors import ParameterError
from ..tasks.metrics import METRICS, Metric, register_metric
from .driver import Driver
from .drivetrain import Drivetrain, example_drivetrain
from .energy import DriveCycle, drive_cycle


def _check_exact(drivetrain: Drivetrain) -> None:
    for i, d in enumerate(drivetrain.drives):
        lossy = d.gear_efficiency != 1.0 or d.backdrive_efficiency not in (None, 1.0)
        if d.rotating_inertia > 0.0 and lossy:
            raise ParameterError(
                f"a map metric needs gear_efficiency = 1 on axes with a rotor (it sees no accelerations); "
                f"J{i + 1} has gear_efficiency = {d.gear_efficiency!r} and J_m = {d.rotating_inertia!r} "
                "kg m^2: "
                "lump the gear losses into the joint friction"
            )


def _cycles(
    drivetrain: Drivetrain, t: np.ndarray, tau: np.ndarray, theta_d: np.ndarray, tau3: np.ndarray
) -> list[DriveCycle]:
    zero = np.zeros_like(theta_d)
    out = []
    for k in range(tau3.shape[1]):
        torques = tau.copy()
        torques[:, 2] = tau3[:, k]
        out.append(drive_cycle(t, theta_d, zero, torques, drivetrain))
    return out


#: What a drive metric is and is not: it reads the links' torques of a task (as a map does), not the whole
#: drive model of ``rr4rr energy`` (the rotors' inertia in the robot, a spring tuned with it).
MAP_NOTE = (
    " through the example drives (illustrative), from the links' torques without the rotors' inertia; "
    "rr4rr energy runs the whole drive model"
)


def copper_metric(drivetrain: Drivetrain, name: str = "E_cu") -> Metric:
    """The copper loss of the four motors per cycle [J], for K candidate crank torques."""
    _check_exact(drivetrain)

    def evaluate(t: np.ndarray, tau: np.ndarray, theta_d: np.ndarray, tau3: np.ndarray) -> np.ndarray:
        return np.array([c.energy.copper.sum() for c in _cycles(drivetrain, t, tau, theta_d, tau3)])

    return Metric(name, "J", f"copper loss of the motors per cycle{MAP_NOTE}", evaluate)


def supply_metric(drivetrain: Drivetrain, name: str = "E_bus") -> Metric:
    """The energy from the supply per cycle [J] with the drivetrain's driver, for K crank torques."""
    _check_exact(drivetrain)

    def evaluate(t: np.ndarray, tau: np.ndarray, theta_d: np.ndarray, tau3: np.ndarray) -> np.ndarray:
        return np.array([c.energy.supply for c in _cycles(drivetrain, t, tau, theta_d, tau3)])

    mode = drivetrain.driver.mode
    return Metric(name, "J", f"supply energy per cycle (driver {mode!r}){MAP_NOTE}", evaluate)


def register_drive_metrics(drivetrain: Drivetrain, suffix: str = "") -> tuple[Metric, Metric]:
    """Register ``E_cu<suffix>`` and ``E_bus<suffix>`` (a shared DC bus, brake chopper) for these drives.

    The DC bus is :class:`Driver` ``("dc_bus", 0.0)`` whatever the drivetrain's
    own driver; register :func:`supply_metric` for another.
    """
    bus = drivetrain.with_driver(Driver("dc_bus", 0.0))
    return (
        register_metric(copper_metric(drivetrain, f"E_cu{suffix}")),
        register_metric(supply_metric(bus, f"E_bus{suffix}")),
    )


if "E_cu" not in METRICS:  # the example drivetrain's metrics, by name in any process
    register_drive_metrics(example_drivetrain())
