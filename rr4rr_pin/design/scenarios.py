"""Beyond the paper: EB vs springs tuned to T_n = T_vert vs task-optimal springs, scenario by scenario.

For the paper's scenarios (trajectories S and R, stops 0 and 0.2 T_vert) at
several vertical periods, each spring of the registry is evaluated tuned to
resonance (Eqs. 41, 46, 47; the paper's attachment for LS) and optimized for
the scenario's own objective (:func:`~rr4rr_pin.design.torsional.optimize_ts`,
:func:`~rr4rr_pin.design.linear.optimize_ls` with the default packaging
bounds). The searches are cheapened for the report (a 21 x 41 TS grid; the LS
from the paper's attachment and the box centre only): every optimum is still
refined on the true objective. The tuned LS is not held to the packaging
bounds, the optimal one is: each row names the bounds the tuned LS breaks.
"""

from __future__ import annotations

from collections.abc import Sequence
from concurrent.futures import Executor
from dataclasses import dataclass, field
from typing import Literal

from ..robot.model import Robot, shared_robot
from ..robot.params import RobotParams
from ..tasks.registry import NAMED
from ..workers import dispatch
from .linear import optimize_ls
from .mix import TaskMix, TaskSpec
from .torsional import optimize_ts

#: The scenarios of the study: (trajectory, stop ratio, T_vert [s]): the registry's named tasks (S, R).
SCENARIOS = tuple((t, s, v) for t in NAMED for s in (0.0, 0.2) for v in (0.4, 0.7, 1.0))
#: Time step of the study [s]: half the cost of 1 ms; ICE moves by < 1e-4 relative (3e-5 measured,
#: S at 0.4 s).
STUDY_DT = 2e-3
#: The columns of a row, in order.
COLUMNS = ("WB", "EB", "TS tuned", "LS tuned", "TS optimal", "LS optimal")


@dataclass(frozen=True)
class ScenarioRow:
    """One scenario: the objective of every device, and the optimal springs' parameters.

    Attributes:
        trajectory, stop_ratio, T_vert: the scenario (``T_stop = stop_ratio * T_vert``) [-, -, s].
        objective: the objective's name.
        values: the objective of each column of :data:`COLUMNS`.
        parameters: ``{"TS": {...}, "LS": {...}}`` of the optimal springs, SI units.
        breaks: for each tuned column (``"TS tuned"``, ``"LS tuned"``) outside its designer's
            default box, each constraint it violates and its slack (< 0,
            :func:`~rr4rr_pin.design.result.breaks_text`): the optimal spring obeys them all, so it
            can be worse than the tuned one.
    """

    trajectory: str
    stop_ratio: float
    T_vert: float
    objective: str
    values: dict[str, float]
    parameters: dict[str, dict[str, float]]
    breaks: dict[str, dict[str, float]] = field(default_factory=dict)

    @property
    def tuned_ls_breaks(self) -> tuple[str, ...]:
        """The names of the constraints the tuned LS violates."""
        return tuple(self.breaks.get("LS tuned", {}))

    @property
    def label(self) -> str:
        """``S, stops 0.2 T_vert, T_vert 0.7 s``."""
        return f"{self.trajectory}, stops {self.stop_ratio:g} T_vert, T_vert {self.T_vert:g} s"


def scenario_row(
    params: RobotParams,
    scenario: tuple[str, float, float],
    goal: str = "ice",
    ts_grid: tuple[int, int] = (21, 41),
    ls_starts: int = 0,
    dt: float = STUDY_DT,
) -> ScenarioRow:
    """One scenario's row (module docstring); the robot is built once per worker."""
    robot = shared_robot(params)
    trajectory, ratio, t_vert = scenario
    mix = TaskMix((TaskSpec(trajectory, t_vert, ratio * t_vert),), dt)
    ts = optimize_ts(mix, goal, robot=robot, grid=ts_grid)
    ls = optimize_ls(mix, goal, robot=robot, starts=ls_starts, refined=1)
    columns = (ts.references["WB"], ts.references["EB"], ts.references["tuned"], ls.references["tuned"])
    values = dict(zip(COLUMNS, (*columns, ts.value, ls.value), strict=True))
    breaks = {
        f"{label} tuned": design.reference_breaks["tuned"]
        for label, design in (("TS", ts), ("LS", ls))
        if design.reference_breaks.get("tuned")
    }
    return ScenarioRow(
        trajectory, ratio, t_vert, ts.objective, values, {"TS": ts.parameters, "LS": ls.parameters}, breaks
    )


def compare_scenarios(
    robot: Robot | None = None,
    scenarios: Sequence[tuple[str, float, float]] = SCENARIOS,
    goal: str = "ice",
    executor: Executor | Literal["process", "serial"] = "serial",
) -> list[ScenarioRow]:
    """Every scenario's row, on an executor (``"serial"``, ``"process"``, any executor: ``dispatch``)."""
    params = (robot if robot is not None else Robot()).params
    return dispatch(scenario_row, [(params, s, goal) for s in scenarios], executor, unit="scenario")
