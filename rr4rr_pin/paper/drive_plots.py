"""Figures of the drive models: energy thresholds (Fig. 18), SCARA vs RR-4R-R, screw, operating points.

Nothing here computes physics: the data come from :func:`rr4rr_pin.maps.sweep`
with the drive metrics of :mod:`rr4rr_pin.drives.metrics`.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import xarray as xr
from matplotlib.figure import Figure

from ..drives.drivetrain import Drivetrain
from ..drives.energy import DriveCycle
from ..scara.compare import Comparison
from .plots import COLORS, IDENTITY_LABEL, fixed_layout, new_figure, plain_log_labels, styled, sub

_STYLES = {0.0: "-", 0.2: "--"}


@styled
def energy_thresholds(ds: xr.Dataset, indexes: Sequence[str] = ("E_cu", "E_bus")) -> Figure:
    """Fig. 18 for energy metrics: the T_n [s] where TS/LS equal EB, versus T_vert [s], per index."""
    fig = new_figure(figsize=(5.5 * len(indexes), 4.6))
    axes = fig.subplots(1, len(indexes), sharey=True, squeeze=False)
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
        ax.plot(tv, tv, color="0.6", lw=0.8, label=IDENTITY_LABEL)
        ax.set(xlabel=f"T{sub('vert')} [s]", title=f"threshold of convenience, {index} [J]")
    axes[0][0].set(ylabel=f"T{sub('n')} [s]")
    axes[0][-1].legend(fontsize=6, ncol=2)
    fixed_layout(fig, right=0.15, wspace=0.25)
    return fig


_ROBOT_STYLES = {"SCARA": "k-", "SCARA CB": "k--", "SCARA NB": "k:"}


@styled
def energy_vs_t_vert(comparison: Comparison, title: str = "SCARA vs RR-4R-R, illustrative drives") -> Figure:
    """Energy per cycle [J] vs T_vert [s]: SCARA (three springs), RR-4R-R (EB, TS, LS, optimal TS)."""
    fig = new_figure(figsize=(6.4, 4.6))
    ax = fig.subplots()
    for label, values in comparison.supply.items():
        style = _ROBOT_STYLES.get(label)
        if style is None:
            device, _, variant = label.partition(" ")  # "TS opt": the task-optimal TS, dashed
            line = "o--" if variant else "o-"
            ax.plot(comparison.T_vert, values, line, color=COLORS[device], label=f"RR-4R-R {label}")
        else:
            ax.plot(comparison.T_vert, values, style, marker="s", label=label)
    ax.set(xlabel=f"T{sub('vert')} [s]", ylabel="energy from the supply per cycle [J]", yscale="log")
    plain_log_labels(ax.yaxis, subs=(1.0, 2.0, 3.0, 4.0, 6.0))  # the labels matplotlib shows on a decade
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fixed_layout(fig)
    return fig


@styled
def screw_sensitivity(leads: Sequence[float], efficiencies: Sequence[float], energy: np.ndarray) -> Figure:
    """The SCARA's energy per cycle [J] versus screw lead [mm], one curve per efficiency."""
    fig = new_figure(figsize=(6.0, 4.4))
    ax = fig.subplots()
    for j, eff in enumerate(efficiencies):
        ax.plot(1e3 * np.asarray(leads), energy[:, j], "o-", label=f"η = {eff:g}")
    ax.set(xlabel="screw lead [mm]", ylabel="energy from the supply per cycle [J]")
    ax.set_title("SCARA: sensitivity to the ball screw", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fixed_layout(fig, right=0.15)
    return fig


@styled
def assumptions_table(rows: Sequence[tuple[str, str, str]]) -> Figure:
    """The assumptions of the SCARA comparison as a table: quantity, value, source."""
    fig = new_figure(figsize=(12, 0.32 * len(rows) + 0.8))
    ax = fig.subplots()
    ax.axis("off")
    table = ax.table(
        cellText=[list(r) for r in rows],
        colLabels=["quantity", "value", "source"],
        loc="center",
        cellLoc="left",
    )
    table.auto_set_font_size(False)
    table.set_fontsize(8)
    table.auto_set_column_width([0, 1, 2])
    ax.set_title("SCARA vs RR-4R-R: assumptions", fontsize=10)
    fixed_layout(fig, left=0.15, bottom=0.15, right=0.15, top=0.35)
    return fig


@styled
def operating_points(cycles: dict[str, DriveCycle], drivetrain: Drivetrain, axis: int) -> Figure:
    """Speed-torque operating points of one axis [rad/s, N m] against its motor's envelope and ratings."""
    motor = drivetrain.drives[axis].motor
    fig = new_figure(figsize=(6.0, 4.4))
    ax = fig.subplots()
    for label, cycle in cycles.items():
        ax.plot(
            np.abs(cycle.motor_speed[:, axis]), np.abs(cycle.motor_torque[:, axis]), ".", ms=2, label=label
        )
    top = max(motor.speed_max, max(float(np.abs(c.motor_speed[:, axis]).max()) for c in cycles.values()))
    w = np.linspace(0.0, 1.05 * top, 400)
    ax.plot(w, motor.max_torque_at(w), "k-", label=f"{motor.name} envelope")
    ax.axhline(motor.tau_cont, color="k", ls="--", lw=0.8, label="continuous torque")
    ax.set(xlabel="|motor speed| [rad/s]", ylabel="|motor torque| [N m]")
    ax.set_title(f"J{axis + 1} operating points", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fixed_layout(fig, right=0.15)
    return fig
