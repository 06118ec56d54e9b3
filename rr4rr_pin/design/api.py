"""One call from a task mix to a spring: ``design_spring``, and the bounds file of the command line.

A bounds file (TOML or YAML) holds a ``[ts]`` table (:class:`~rr4rr_pin.design.torsional.TSBounds`)
and/or an ``[ls]`` table (:class:`~rr4rr_pin.design.packaging.LSBounds`), SI units, angles in rad::

    [ts]
    k_ts = [20.0, 400.0]
    theta3n = [-1.5, 0.0]

    [ls]
    xS4 = [0.1, 0.45]
    pivot_clearance = 0.04
    max_force = 400.0
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path

from ..balancing.linear import PAPER_ATTACHMENT, Attachment
from ..checks import expects, table
from ..errors import ParameterError
from ..robot.model import Robot
from ..tables import read_table
from ..workers import ExecutorLike
from .linear import optimize_ls
from .materials import Material
from .mix import TaskMix, TaskSpec, as_mix
from .objectives import Objective
from .order import order_spring
from .packaging import LSBounds
from .result import SpringDesign
from .torsional import TSBounds, optimize_ts

#: The springs a design is made for, by device label (:data:`rr4rr_pin.balancing.DEVICES`).
DESIGNERS = {"TS": optimize_ts, "LS": optimize_ls}
#: Their names as ``design_spring`` and ``rr4rr design --spring`` take them.
SPRINGS = tuple(label.lower() for label in DESIGNERS)


def load_bounds(path: str | Path) -> tuple[TSBounds, LSBounds]:
    """The ``[ts]`` and ``[ls]`` bounds of a file (the defaults for a table left out).

    Read by the package's one reader (:func:`rr4rr_pin.tables.read_table`: size limit, YAML
    errors, depth); both tables are checked, whichever spring is designed.

    Raises:
        ParameterError: a missing or unreadable file, an unknown table or key, a bad value.
    """
    path = Path(path)
    data = read_table(path, "bounds")
    values = table({} if data is None else data, str(path), ("ts", "ls"))
    return (
        TSBounds.from_dict(values.get("ts", {}), f"{path}: [ts]"),
        LSBounds.from_dict(values.get("ls", {}), f"{path}: [ls]"),
    )


@expects(robot=Robot)
def design_spring(
    tasks: TaskMix | TaskSpec | Sequence[TaskSpec],
    spring: str = "ts",
    goal: str | Objective = "ice",
    robot: Robot | None = None,
    bounds: TSBounds | LSBounds | None = None,
    material: str | Material | None = "music_wire",
    progress: bool = False,
    attachment: Attachment = PAPER_ATTACHMENT,
    executor: ExecutorLike = "serial",
) -> SpringDesign:
    """The optimal spring of kind ``spring`` for a task mix.

    Args:
        tasks: a task mix, a task, or a list of tasks.
        spring: ``"ts"`` (torsional) or ``"ls"`` (linear coil spring and its attachment).
        goal: the objective (``"ice"``, ``"tau3_max"``, ``"ice+tau3_max"``, any registered metric).
        robot: the robot (default: the paper's).
        bounds: the design box (:class:`TSBounds` or :class:`LSBounds`).
        material: for an LS design, the wire of the extension spring sized for it
            (in ``extra["coil"]``); ``None`` skips the sizing.
        progress: show a progress bar on the LS search.
        attachment: where the "tuned" reference LS is attached (a design file's ``[spring]``).
        executor: where the tasks' dynamics are computed (:meth:`TaskMix.dynamics`: a large mix
            over a process pool or a cluster); the search then runs here on them.

    Raises:
        ParameterError: an unknown spring kind, or bounds of the other kind.
    """
    kind = spring.lower() if isinstance(spring, str) else spring
    if kind not in SPRINGS:
        raise ParameterError(f"spring must be one of {list(SPRINGS)}, got {spring!r}")
    robot = robot if robot is not None else Robot()
    if kind == "ts" and bounds is not None and not isinstance(bounds, TSBounds):
        raise ParameterError(f"a TS design takes TSBounds, got {type(bounds).__name__}")
    if kind == "ls" and bounds is not None and not isinstance(bounds, LSBounds):
        raise ParameterError(f"an LS design takes LSBounds, got {type(bounds).__name__}")
    tasks = as_mix(tasks)
    tasks.dynamics(robot, executor)  # once, where asked; the designers below reuse them
    if kind == "ts":
        return optimize_ts(tasks, goal, robot=robot, bounds=bounds if isinstance(bounds, TSBounds) else None)
    ls_bounds = bounds if isinstance(bounds, LSBounds) else None
    design = optimize_ls(tasks, goal, robot=robot, bounds=ls_bounds, progress=progress, attachment=attachment)
    if material is None:
        return design
    sizing = order_spring(design, tasks, robot, material)
    return replace(design, extra={**design.extra, "coil": sizing.to_dict()})
