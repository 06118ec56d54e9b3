"""Figures of the drive models: thresholds of convenience for energy metrics (Fig. 18 redrawn).

Nothing here computes physics: the data come from :func:`rr4rr_pin.maps.sweep`
with the drive metrics of :mod:`rr4rr_pin.drives.metrics`.
"""

from __future__ import annotations

from collections.abc import Sequence

import xarray as xr
from matplotlib.figure import Figure

from .plots import COLORS, plt

_STYLES = {0.0: "-", 0.2: "--"}


def energy_thresholds(ds: xr.Dataset, indexes: Sequence[str] = ("E_cu", "E_bus")) -> Figure:
    """Fig. 18 for energy metrics: the T_n [s] where TS/LS equal EB, versus T_vert [s], per index."""
    fig, axes = plt.subplots(1, len(indexes), figsize=(5.5 * len(indexes), 4.6), sharey=True, squeeze=False)
    tv = ds["T_vert"].values
    for ax, index in zip(axes[0], indexes, strict=True):
        for traj in ds["trajectory"].values:
            for stop in ds["stop_ratio"].values:
                for spring in ds["spring"].values:
                    curve = ds["threshold"].sel(trajectory=traj, stop_ratio=stop, spring=spring, index=index)
                    style = _STYLES.get(float(stop), ":")
                    label = f"{spring}, {traj}, stop {float(stop):g} T_vert"
                    ax.plot(tv, curve, style, color=COLORS[str(spring)], label=label)
        ax.grid(alpha=0.3)
        ax.plot(tv, tv, color="0.6", lw=0.8, label="$T_n = T_{vert}$")
        ax.set(xlabel="$T_{vert}$ [s]", title=f"threshold of convenience, {index} [J]")
    axes[0][0].set(ylabel="$T_n$ [s]")
    axes[0][-1].legend(fontsize=6, ncol=2)
    fig.tight_layout()
    return fig
