"""The balancing devices, declared once: every choice list, coordinate and style reads this registry.

``DEVICES`` maps a device's label to its :class:`DeviceEntry`. The CLI's
``--balancing`` choices, the design maps' ``balancing`` coordinate, the
plots' colours and the studies iterate over it. Adding a device is one module
(a :class:`~rr4rr_pin.balancing.base.Balancing` subclass) plus one entry here;
``docs/design.md`` shows how.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from ..checks import lookup
from ..errors import ParameterError
from ..robot.params import RobotParams
from .base import Balancing
from .exact import ExactBalancing
from .linear import LinearSpring
from .torsional import TorsionalSpring
from .without import WithoutBalancing

if TYPE_CHECKING:
    import numpy as np


@dataclass(frozen=True)
class DeviceEntry:
    """One balancing device of the registry.

    Attributes:
        label: the paper's label (``"TS"``); the key of :data:`DEVICES`.
        title: what it is, in words.
        cls: its class.
        tuned: whether it is tuned to a natural period ``T_n`` (TS, LS) or
            fixed by the robot (WB, EB).
        color: its colour in every plot.
        factory: ``(params, T_n, **options) -> device``; ``T_n`` is ignored
            by devices that are not tuned.
        parameters: the device's own numbers (its class's fields), with their units: what a
            ``[spring]`` table gives instead of a natural period.
        attached: whether the device takes an attachment (LS: the points S2, S4 of Fig. 4).
        tuner: for a tuned device, ``(params, **options) -> (T_n -> coefficients (m, 1) or None)``:
            ``make(params, T_n, **options).moment_coefficients(params)`` without making the device
            (the same bits), ``None`` where the full tuning is needed (a root search's many periods,
            :meth:`~rr4rr_pin.tasks.dynamics.BaseDynamics.index_of_period`); optional.
    """

    label: str
    title: str
    cls: type[Balancing]
    tuned: bool
    color: str
    factory: Callable[..., Balancing]
    parameters: tuple[tuple[str, str], ...] = ()
    attached: bool = False
    tuner: Callable[..., Callable[[float], np.ndarray | None]] | None = None

    def make(self, params: RobotParams, T_n: float | None = None, **options: Any) -> Balancing:
        """The device for a robot, tuned to ``T_n`` [s] when it is a tuned device.

        Raises:
            ParameterError: a tuned device without ``T_n``, or a tuning that does not exist.
        """
        if self.tuned and T_n is None:
            raise ParameterError(f"{self.label} ({self.title}) is tuned to a natural period: T_n is required")
        return self.factory(params, T_n, **options)


DEVICES: dict[str, DeviceEntry] = {
    e.label: e
    for e in (
        DeviceEntry(
            "WB", "without balancing", WithoutBalancing, False, "0.4", lambda p, t: WithoutBalancing()
        ),
        DeviceEntry(
            "EB", "exact balancing", ExactBalancing, False, "tab:green", lambda p, t: ExactBalancing()
        ),
        DeviceEntry(
            "TS",
            "torsional spring",
            TorsionalSpring,
            True,
            "tab:red",
            TorsionalSpring.tuned,
            (("k_ts", "N m/rad"), ("theta3n", "rad")),
            tuner=TorsionalSpring.tuner,
        ),
        DeviceEntry(
            "LS",
            "linear coil spring",
            LinearSpring,
            True,
            "tab:blue",
            LinearSpring.tuned,
            (("k_ls", "N/m"), ("l_und", "m")),
            attached=True,
            tuner=LinearSpring.tuner,
        ),
    )
}

#: The labels of the registered devices, in order.
LABELS = tuple(DEVICES)
#: The labels of the tuned devices (the springs).
SPRINGS = tuple(label for label, e in DEVICES.items() if e.tuned)


def entry(label: str) -> DeviceEntry:
    """The registry entry of ``label``; a :class:`ParameterError` listing the valid labels."""
    return lookup(DEVICES, label, "balancing")


def make_device(label: str, params: RobotParams, T_n: float | None = None, **options: Any) -> Balancing:
    """``entry(label).make(params, T_n, **options)``: a device by its label."""
    return entry(label).make(params, T_n, **options)
