"""The report about a design file (``rr4rr reproduce --design FILE``): its spring against the references.

For every task of the design, the design's own spring (if it has one) is set
beside no balancing (WB), exact balancing (EB) and the springs of the
registry tuned to resonance on the same robot (``T_n`` the tasks' weighted
mean ``T_vert``, the LS at the design's attachment): ICE (Eq. 48) and
tau3,max per task and weighted over the mix, the same numbers as ``rr4rr
simulate --design FILE [--balancing X]``. The paper prints none of them, so
they are reference entries, not comparisons.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..balancing.registry import DEVICES, entry
from ..design_file import DesignFile
from ..errors import ParameterError
from ..robot.model import Robot
from ..tasks.metrics import METRICS
from ..tasks.runs import MixRun, simulate_mix
from .design_plots import design_figure
from .results import Entry, StudyResult

#: The label of the design's own spring among the columns.
OWN = "design"


@dataclass(frozen=True)
class DesignStudy:
    """The study of one design file (module docstring); a picklable callable of the robot.

    Attributes:
        design: the design.
        name: what to call it (its file name).
    """

    design: DesignFile
    name: str = "the design"

    def columns(self, robot: Robot) -> dict[str, MixRun]:
        """``{column: run}``: the design's spring (when it has one), then every registered device."""
        mix = self.design.mix
        runs: dict[str, MixRun] = {}
        if self.design.spring.kind is not None:
            runs[OWN] = simulate_mix(robot, mix, self.design.device())
        for label in DEVICES:
            try:
                device = self.design.device(label)
            except ParameterError:  # no spring of this kind is tuned to this T_n here
                continue
            runs[label] = simulate_mix(robot, mix, device)
        return runs

    def __call__(self, robot: Robot) -> StudyResult:
        """The entries (ICE and tau3,max per task, column and over the mix) and the figure."""
        runs = self.columns(robot)
        out = StudyResult()
        for column, run in runs.items():
            title = _title(column, run)
            for i, task in enumerate(run.runs):
                for index, value in task.summary.indexes.items():
                    unit = METRICS[index].unit
                    out.entries.append(
                        Entry(
                            f"design.task{i}.{column}.{index}",
                            f"{index}, {task.spec.label}, {title}",
                            unit,
                            value,
                        )
                    )
            for index, value in run.indexes.items():
                unit = METRICS[index].unit
                out.entries.append(
                    Entry(
                        f"design.mean.{column}.{index}",
                        f"{index}, weighted mean over the tasks, {title}",
                        unit,
                        value,
                    )
                )
        out.figures["design_vs_references"] = design_figure(runs, self.name)
        return out


def _title(column: str, run: MixRun) -> str:
    """A column in words: the design's spring with its parameters, or a reference device."""
    if column == OWN:
        return f"the design's {run.device.name}"
    e = entry(column)
    return f"{column} ({e.title}{', tuned to T_n = T_vert' if e.tuned else ''})"
