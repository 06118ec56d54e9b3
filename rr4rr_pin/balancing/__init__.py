"""Balancing devices of the four-bar (WB, EB, TS, LS), their registry and the natural motion.

* :mod:`~rr4rr_pin.balancing.base`: the :class:`Balancing` interface and the tuning relations;
* :mod:`~rr4rr_pin.balancing.without`, :mod:`~rr4rr_pin.balancing.exact`,
  :mod:`~rr4rr_pin.balancing.torsional`, :mod:`~rr4rr_pin.balancing.linear`: one device each;
* :mod:`~rr4rr_pin.balancing.registry`: ``DEVICES``, declared once;
* :mod:`~rr4rr_pin.balancing.natural_motion`: free vibration and natural period (Section 5).
"""

from .base import Balancing, gravity_moment, period_for_stiffness, stiffness_for_period
from .exact import ExactBalancing
from .linear import PAPER_ATTACHMENT, Attachment, LinearSpring
from .registry import DEVICES, LABELS, SPRINGS, DeviceEntry, entry, make_device
from .torsional import TorsionalSpring
from .without import WithoutBalancing

__all__ = [
    "DEVICES",
    "LABELS",
    "PAPER_ATTACHMENT",
    "SPRINGS",
    "Attachment",
    "Balancing",
    "DeviceEntry",
    "ExactBalancing",
    "LinearSpring",
    "TorsionalSpring",
    "WithoutBalancing",
    "entry",
    "gravity_moment",
    "make_device",
    "period_for_stiffness",
    "stiffness_for_period",
]
