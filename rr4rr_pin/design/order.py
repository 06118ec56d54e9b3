"""From an LS design to a coil spring to order: the requirements a task mix puts on the spring.

The LS design gives the rate ``k_ls`` and the zero-force length ``l_und``; the
robot's J3 stroke gives the working lengths (:func:`~rr4rr_pin.design.packaging.length_range`),
the tasks give the force range the spring cycles through (fatigue), and the
moving bars L3, L4 the mass the spring's is compared with.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..balancing.base import Balancing
from ..balancing.linear import LinearSpring
from ..checks import expects
from ..errors import ParameterError
from ..robot.model import Robot
from .materials import Material
from .mix import TaskMix, TaskSpec, as_mix
from .packaging import length_range
from .result import SpringDesign
from .sizing import Requirements, Sizing, size_spring


def requirements(
    spring: LinearSpring,
    tasks: TaskMix | TaskSpec | Sequence[TaskSpec],
    robot: Robot | None = None,
    static_factor: float = 1.2,
    fatigue_factor: float = 1.5,
) -> Requirements:
    """What an extension spring must do to be ``spring`` on these tasks, SI units."""
    robot = robot if robot is not None else Robot()
    dynamics = as_mix(tasks).dynamics(robot)
    a = spring.attachment
    lengths = length_range(np.array([a.xS2, a.zS2, a.xS4, a.zS4]), robot.params.theta3_range)
    along = np.concatenate([spring.length(d.base.theta3) for d in dynamics])
    p = robot.params
    return Requirements(
        k=spring.k_ls,
        l_und=spring.l_und,
        length_range=lengths,
        task_length_range=(float(along.min()), float(along.max())),
        static_factor=static_factor,
        fatigue_factor=fatigue_factor,
        reference_mass=p.m3 + p.m4,
    )


@expects(design=(SpringDesign, Balancing), robot=Robot)
def order_spring(
    design: SpringDesign | Balancing,
    tasks: TaskMix | TaskSpec | Sequence[TaskSpec],
    robot: Robot | None = None,
    material: str | Material = "music_wire",
    static_factor: float = 1.2,
    fatigue_factor: float = 1.5,
) -> Sizing:
    """The extension spring to order for an LS design (or any :class:`LinearSpring`) on a task mix.

    Raises:
        ParameterError: the design is not a linear spring.
    """
    spring = design.device if isinstance(design, SpringDesign) else design
    if not isinstance(spring, LinearSpring):
        raise ParameterError(f"a coil spring is sized for an LS design, got {spring.label}")
    return size_spring(
        requirements(spring, tasks, robot, static_factor, fatigue_factor), "extension", material
    )
