"""The figure of the Fig. 19 account: every reading of Section 9 against the four printed values.

Nothing here computes physics: the rows come from :mod:`rr4rr_pin.paper.resonance_study`.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from matplotlib.figure import Figure

from .plots import fixed_layout, new_figure, styled

#: The colour of each kind of reading.
KIND_COLORS = {
    "package": "k",
    "tuning": "tab:green",
    "task": "tab:blue",
    "model": "tab:purple",
    "index": "tab:orange",
    "normalization": "tab:red",
}


@styled
def fig19_readings(rows: Sequence[dict[str, Any]], printed: Sequence[tuple[str, float]]) -> Figure:
    """One panel per quoted value: each reading's value [% of WB] as a dot, the print as a band.

    The band is half the printed value's last digit either way ("about -51 %": -51.5 to -50.5).
    """
    from .roundings import half_digit

    fig = new_figure(figsize=(11, 6.2))
    axes = fig.subplots(1, len(printed), sharey=True)
    y = np.arange(len(rows))[::-1]
    for ax, (key, value) in zip(np.atleast_1d(axes), printed, strict=True):
        half = half_digit(value)
        ax.axvspan(value - half, value + half, color="0.85")
        ax.axvline(value, color="0.4", lw=0.8)
        values = np.array([row["values"][key] for row in rows], dtype=float)
        met = np.array([key in row["met"] for row in rows])
        colors = [KIND_COLORS.get(row["kind"], "0.5") for row in rows]
        ax.scatter(values, y, s=np.where(met, 40.0, 10.0), c=colors, zorder=3)
        ax.set(title=f"{key}\nprinted {value:g}", xlabel="spring - EB [% of WB]")
        ax.title.set_fontsize(7)
        ax.grid(alpha=0.3, axis="x")
    first = np.atleast_1d(axes)[0]
    first.set_yticks(y, [row["reading"] for row in rows], fontsize=7)
    fixed_layout(fig, left=1.6, wspace=0.25)
    return fig
