"""The conventional SCARA (RRPR) with the RR-4R-R's links, a ball-screw vertical axis and its drives."""

from .ballscrew import BallScrew
from .model import Scara
from .params import ScaraParams, with_drives
from .spring import VerticalSpring
from .task import ScaraRun, ScaraTask, scara_run

__all__ = [
    "BallScrew",
    "Scara",
    "ScaraParams",
    "ScaraRun",
    "ScaraTask",
    "VerticalSpring",
    "scara_run",
    "with_drives",
]
