"""The four balancing cases of the paper: WB, EB, TS, LS (Sections 4.1, 4.2, 5, 6).

One import point for the balancing devices, each in its own module:
:mod:`rr4rr_pin.balancing` (the interface, WB, EB and the shared tuning
relations), :mod:`rr4rr_pin.torsional_spring` (TS) and
:mod:`rr4rr_pin.linear_spring` (LS). Tuning for a wanted natural period is the
``tuned`` class method of TS and LS.
"""

from .balancing import (
    LABELS,
    Balancing,
    ExactBalancing,
    WithoutBalancing,
    gravity_moment,
    period_for_stiffness,
    stiffness_for_period,
)
from .linear_spring import LinearSpring
from .torsional_spring import TorsionalSpring

__all__ = [
    "LABELS",
    "Balancing",
    "ExactBalancing",
    "LinearSpring",
    "TorsionalSpring",
    "WithoutBalancing",
    "gravity_moment",
    "period_for_stiffness",
    "stiffness_for_period",
]
