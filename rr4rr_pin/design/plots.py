"""Figures of the spring designer: data in, matplotlib figure out (the edge; no physics here)."""

from __future__ import annotations

import sys
from collections.abc import Sequence
from typing import Any

import matplotlib

matplotlib.use("Agg")  # no screen needed; figures are written to files

import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from ..balancing.registry import DEVICES  # noqa: E402
from .pareto import ParetoFront  # noqa: E402
from .robustness import Robustness  # noqa: E402
from .scenarios import COLUMNS, ScenarioRow  # noqa: E402


def _new_figure(**kwargs: Any) -> Figure:
    """A new figure: pyplot's where pyplot is in use (a notebook, a script), else a plain one.

    As :func:`rr4rr_pin.paper.plots.new_figure`: the report does not import ``matplotlib.pyplot``.
    """
    pyplot = sys.modules.get("matplotlib.pyplot")
    return pyplot.figure(**kwargs) if pyplot is not None else Figure(**kwargs)


def _margins(
    fig: Figure, left: float = 0.85, bottom: float = 0.55, right: float = 0.2, top: float = 0.4
) -> None:
    """Fixed margins [in] of a one-panel figure, in place of ``tight_layout`` (which lays out every text).

    As :func:`rr4rr_pin.paper.plots.fixed_layout`, without importing the report's plotting module.
    """
    width, height = fig.get_size_inches()
    fig.subplots_adjust(
        left=left / width, bottom=bottom / height, right=1 - right / width, top=1 - top / height
    )


def _color(column: str) -> str:
    return DEVICES[column.split()[0]].color


def pareto_figure(front: ParetoFront, title: str = "TS: ICE vs tau3,max") -> Figure:
    """The front of the optimal torsional springs, the grid's non-dominated points, WB and EB."""
    fig = _new_figure(figsize=(6, 4.2))
    ax = fig.subplots()
    ax.plot(front.grid_tau3_max, front.grid_ice, "s", color="0.7", ms=4, label="grid, non-dominated")
    ax.plot(front.tau3_max, front.ice, "o-", color=DEVICES["TS"].color, label="optimal TS (weighted sums)")
    for w, x, y in zip(front.weights, front.tau3_max, front.ice, strict=True):
        ax.annotate(f"{w:.2g}", (x, y), textcoords="offset points", xytext=(4, 4), fontsize=7)
    eb_ice, eb_peak = front.references["EB"]
    ax.plot([eb_peak], [eb_ice], "D", color=DEVICES["EB"].color, label="EB")
    ax.set(xlabel="tau3,max [N m]", ylabel="ICE [N² m² s]")
    ax.set_title(title, y=1.0)  # fixed: matplotlib otherwise lays the tick labels out twice to place it
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    _margins(fig)
    return fig


def robustness_figure(r: Robustness, title: str = "over the payload distribution") -> Figure:
    """The spring's and EB's objective against the payload samples."""
    fig = _new_figure(figsize=(6, 4))
    ax = fig.subplots()
    order = np.argsort(r.payloads)
    ax.plot(
        r.payloads[order], r.spring[order], ".-", label=f"spring (beats EB in {100 * r.p_beats_eb:.0f} %)"
    )
    ax.plot(r.payloads[order], r.eb[order], ".-", color=DEVICES["EB"].color, label="EB")
    ax.set(xlabel="payload [kg]", ylabel="objective")
    ax.set_title(title, y=1.0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    _margins(fig)
    return fig


def scenarios_figure(rows: Sequence[ScenarioRow]) -> Figure:
    """Beyond the paper: each device's objective as % of WB, scenario by scenario (grouped bars).

    A tuned spring outside its designer's box (``ScenarioRow.breaks``) is marked with a cross: the
    optimal spring obeys that box, so it may be worse than such a reference.
    """
    columns = [c for c in COLUMNS if c != "WB"]
    fig = _new_figure(figsize=(12, 4.5))
    ax = fig.subplots()
    width = 0.8 / len(columns)
    x = np.arange(len(rows))
    outside = False
    for j, column in enumerate(columns):
        values = [100 * r.values[column] / r.values["WB"] for r in rows]
        hatch = "//" if column.endswith("optimal") else None
        at = x + (j - (len(columns) - 1) / 2) * width
        ax.bar(at, values, width, color=_color(column), hatch=hatch, label=column)
        out = [i for i, r in enumerate(rows) if r.breaks.get(column)]  # a reference outside the box
        if out:
            outside = True
            ax.plot(at[out], [values[i] for i in out], "kx", ms=7, mew=1.5, ls="none")
    if outside:
        ax.plot([], [], "kx", ms=7, mew=1.5, ls="none", label="outside the design box")
    ax.set_xticks(x, [f"{r.trajectory} {r.stop_ratio:g}\n{r.T_vert:g} s" for r in rows], fontsize=8)
    objective = rows[0].objective if rows else ""
    ax.set(ylabel=f"{objective} [% of WB]")
    ax.set_title(f"EB vs tuned vs optimal springs ({objective})", y=1.0)
    ax.grid(alpha=0.3, axis="y")
    ax.legend(fontsize=8, ncol=5)
    _margins(fig, right=0.15, bottom=0.7)  # two lines of tick labels
    return fig
