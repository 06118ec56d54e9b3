"""One function per paper figure: data in, matplotlib figure out.

Nothing here computes physics; the callers (``report``, notebooks) pass the
data the science modules produced. Every axis is labelled with its unit.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import matplotlib

matplotlib.use("Agg")  # no screen needed; figures are written to files

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from .workspace import Workspace  # noqa: E402

COLORS = {"WB": "0.4", "EB": "tab:green", "TS": "tab:red", "LS": "tab:blue", "lin": "k"}


def fig3_workspace(plan: Sequence[Workspace], section: Sequence[Workspace]) -> Figure:
    """Fig. 3: plan view and vertical section of the RR-4R-R and SCARA workspaces."""
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.8))
    styles = [dict(color="tab:green", ls="-"), dict(color="tab:blue", ls="--")]
    for ws, style in zip(plan, styles, strict=False):
        for i, curve in enumerate(ws.boundaries()):
            ax1.plot(*curve.T, **style, label=f"{ws.label} ({ws.area:.3f} m$^2$)" if i == 0 else None)
    for ws, style in zip(section, styles, strict=False):
        for i, curve in enumerate(ws.boundaries()):
            ax2.plot(*curve.T, **style, label=f"{ws.label} ({ws.area:.4f} m$^2$)" if i == 0 else None)
    ax1.set(xlabel="x [m]", ylabel="y [m]", title="Plan view")
    ax2.set(xlabel="horizontal distance from J1 [m]", ylabel="z [m]", title="Vertical section")
    for ax in (ax1, ax2):
        ax.set_aspect("equal")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    return fig


def validation_residuals(residuals: Mapping[str, np.ndarray]) -> Figure:
    """Histogram of |closed form - Pinocchio| per actuator [N m] (log scale)."""
    fig, ax = plt.subplots(figsize=(6, 3.6))
    floor = 1e-17
    bins = list(np.logspace(-17, -9, 41))
    for name, r in residuals.items():
        ax.hist(np.maximum(np.abs(r), floor), bins=bins, histtype="step", label=name)
    ax.set_xscale("log")
    ax.axvline(1e-9, color="k", ls=":", label="tolerance 1e-9 N m")
    ax.set(
        xlabel="|tau closed form - tau Pinocchio| [N m]", ylabel="samples", title="Closed form vs Pinocchio"
    )
    ax.legend(fontsize=8)
    fig.tight_layout()
    return fig
