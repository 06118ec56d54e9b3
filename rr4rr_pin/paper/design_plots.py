"""The figure of a design file's report: ICE and tau3,max per task, the design against the references.

Nothing here computes physics: the runs come from :mod:`rr4rr_pin.paper.design_study`.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
from matplotlib.figure import Figure

from ..tasks.runs import MixRun
from .plots import COLORS, new_figure, styled

#: The colour of the design's own spring.
OWN_COLOR = "tab:purple"


@styled
def design_figure(runs: Mapping[str, MixRun], name: str = "the design") -> Figure:
    """Bars of ICE and tau3,max [% of WB] per task and over the mix, one bar per column."""
    columns = list(runs)
    first = runs[columns[0]]
    labels = [r.spec.label for r in first.runs] + (["weighted mean"] if len(first.runs) > 1 else [])
    # constrained, not fixed margins: the slanted task labels are the design file's, of any length
    fig = new_figure(figsize=(11.0, 4.2), layout="constrained")
    axes = fig.subplots(1, 2)
    width = 0.8 / len(columns)
    x = np.arange(len(labels))
    wb = runs.get("WB")
    for ax, index, attr in zip(axes, ("ICE", "tau3_max"), ("ice", "tau3_max"), strict=True):
        for k, column in enumerate(columns):
            run = runs[column]
            values = [getattr(r.summary, attr) for r in run.runs] + (
                [run.mean(index)] if len(run.runs) > 1 else []
            )
            if wb is not None:
                ref = [getattr(r.summary, attr) for r in wb.runs] + (
                    [wb.mean(index)] if len(wb.runs) > 1 else []
                )
                values = [100.0 * v / r for v, r in zip(values, ref, strict=True)]
            color = OWN_COLOR if column not in COLORS else COLORS[column]
            label = _label(column, run)
            ax.bar(x + (k - (len(columns) - 1) / 2) * width, values, width, color=color, label=label)
        ax.set_xticks(x, labels, rotation=15, ha="right", fontsize=8)
        ax.set_ylabel(f"{index} [% of WB]" if wb is not None else index)
        ax.grid(alpha=0.3, axis="y")
    axes[0].set_title(f"{name}: ICE (Eq. 48)", fontsize=10)
    axes[1].set_title(f"{name}: peak |tau3|", fontsize=10)
    axes[1].legend(fontsize=8)
    return fig


def _label(column: str, run: MixRun) -> str:
    """``this design (LS)``, ``TS tuned to T_n = T_vert``, or the device's label."""
    from ..balancing.registry import DEVICES

    if column not in DEVICES:
        return f"this design ({run.device.label})"
    return f"{column} tuned to T_n = T_vert" if DEVICES[column].tuned else column
