"""The task mix of a spring design: the tasks, their dynamics once, and one robot per worker.

The mix itself (:class:`~rr4rr_pin.tasks.mix.TaskMix`, its file, the shares of
its tasks) and the dynamics of a task (:class:`~rr4rr_pin.tasks.dynamics.TaskDynamics`)
belong to :mod:`rr4rr_pin.tasks`; this module re-exports them for the designer
and keeps what only the designer needs.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from ..balancing.registry import entry
from ..errors import ParameterError
from ..robot.params import RobotParams
from ..tasks.dynamics import TaskDynamics, task_dynamics
from ..tasks.mix import TaskMix, as_mix, load_mix, resonant_period, single
from ..tasks.spec import TaskSpec

__all__ = [
    "TaskDynamics",
    "TaskMix",
    "TaskSpec",
    "as_mix",
    "load_mix",
    "mean_T_vert",
    "single",
    "task_dynamics",
    "tuned_spring",
]


def mean_T_vert(dynamics: Sequence[TaskDynamics]) -> float:
    """The weighted mean ``T_vert`` of a mix [s]: the tuning ``T_n = T_vert`` of the reference springs."""
    return resonant_period([d.spec for d in dynamics])


def tuned_spring(label: str, params: RobotParams, dynamics: Sequence[TaskDynamics], **options: Any) -> Any:
    """The reference spring ``label`` tuned to resonance for a mix, or ``None`` where none exists.

    Tuned to the tasks' weighted mean ``T_vert`` (:func:`mean_T_vert`) on the robot ``params``
    (its own ``m_p`` and rotors): the same device as
    :meth:`rr4rr_pin.design_file.DesignFile.device` gives for ``label`` (``simulate --design FILE
    --balancing TS`` reports the design's "tuned" reference).
    """
    try:
        return entry(label).make(params, mean_T_vert(dynamics), **options)
    except ParameterError:  # no spring of this kind has T_n = T_vert here
        return None
