r"""Joint friction: Coulomb, viscous and (optionally) Stribeck.

.. math::

    \tau_f(\dot q) = \left(F_c + F_s e^{-(\dot q / v_s)^2}\right)\operatorname{sign}(\dot q)
        + b\,\dot q

at the joint [N m]. At rest (:math:`\dot q = 0`) the friction torque is
taken as zero: static friction holding a load costs no power, and the model
adds nothing to a holding torque (an assumption on the safe side for energy,
not for holding).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from ..checks import real
from .files import build, plain

#: The unit of each field, for the messages.
UNITS = {"coulomb": "N m", "viscous": "N m s/rad", "stribeck": "N m", "stribeck_speed": "rad/s"}


#: The largest friction coefficient of a joint (N m, N m s/rad): beyond any machine's joint.
MAX_FRICTION = 1e5
#: The range of the Stribeck speed [rad/s]: a breakaway below a microradian per second is not friction.
STRIBECK_SPEED = (1e-6, 1e4)


@dataclass(frozen=True)
class Friction:
    """Friction of a joint, at the joint side of the gear.

    Attributes:
        coulomb: Coulomb torque ``F_c`` [N m].
        viscous: viscous coefficient ``b`` [N m s/rad].
        stribeck: Stribeck excess of the breakaway torque over ``F_c``, ``F_s`` [N m].
        stribeck_speed: Stribeck speed ``v_s`` [rad/s].

    The numbers are stored as Python floats.

    Raises:
        ParameterError: a torque or coefficient that is not a finite number >= 0, or a
            Stribeck speed that is not > 0.

    """

    coulomb: float = 0.0
    viscous: float = 0.0
    stribeck: float = 0.0
    stribeck_speed: float = 0.1

    def __post_init__(self) -> None:
        for field in ("coulomb", "viscous", "stribeck"):
            value = real(getattr(self, field), field, 0.0, MAX_FRICTION, unit=UNITS[field])
            object.__setattr__(self, field, value)
        speed = real(self.stribeck_speed, "stribeck_speed", *STRIBECK_SPEED, unit=UNITS["stribeck_speed"])
        object.__setattr__(self, "stribeck_speed", speed)

    @classmethod
    def from_dict(cls, data: Any, where: str = "friction") -> Friction:
        """Friction from a table of its fields (every one optional), as :meth:`to_dict` gives.

        Raises:
            ParameterError: not a table, an unknown field (the valid ones listed), or an invalid value.
        """
        return build(cls, data, where)

    def to_dict(self) -> dict[str, Any]:
        """The friction as a table of its four fields [N m, N m s/rad, N m, rad/s]."""
        return plain(self)

    def torque(self, speed: ArrayLike) -> np.ndarray:
        """Friction torque ``tau_f`` [N m] opposing the joint speed ``speed`` [rad/s], any shape."""
        return self.moving(speed, np.sign(np.asarray(speed, dtype=float)))

    def moving(self, speed: ArrayLike, direction: ArrayLike) -> np.ndarray:
        """``tau_f`` [N m] with ``sign(speed)`` given as ``direction`` (+1, -1): smooth within a stroke."""
        w = np.asarray(speed, dtype=float)
        level = self.coulomb + self.stribeck * np.exp(-((w / self.stribeck_speed) ** 2))
        return level * np.asarray(direction, dtype=float) + self.viscous * w

    @property
    def breakaway(self) -> float:
        """Largest static friction torque ``F_c + F_s`` [N m]: a joint at rest below it sticks."""
        return self.coulomb + self.stribeck
