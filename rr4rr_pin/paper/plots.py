"""One function per paper figure: data in, matplotlib figure out.

Nothing here computes physics; the callers (``report``, notebooks) pass the
data the science modules produced. Every axis is labelled with its unit.
"""

from __future__ import annotations

import functools
import re
import sys
from collections.abc import Callable, Mapping, Sequence
from typing import TYPE_CHECKING, Any, Literal, ParamSpec

import matplotlib

matplotlib.use("Agg")  # no screen needed; figures are written to files

import numpy as np  # noqa: E402
import xarray as xr  # noqa: E402
from matplotlib.axes import Axes  # noqa: E402
from matplotlib.axis import Axis  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402
from matplotlib.ticker import (  # noqa: E402
    AutoLocator,
    LogFormatterSciNotation,
    LogLocator,
    MaxNLocator,
    NullLocator,
)

from ..balancing.natural_motion import FreeResponse  # noqa: E402
from ..balancing.registry import DEVICES  # noqa: E402
from ..robot.workspace import Workspace  # noqa: E402
from ..tasks.simulate import TaskResult  # noqa: E402
from ..tasks.trajectories import Trajectory  # noqa: E402

if TYPE_CHECKING:
    from matplotlib.typing import RcKeyType

#: Colours by device label, from the registry, plus the linear model of Fig. 5.
COLORS = {label: e.color for label, e in DEVICES.items()} | {"lin": "k"}

#: A legend's fixed corner (never ``"best"``: its search costs more than drawing the figure).
LegendLoc = Literal[
    "upper right",
    "upper left",
    "lower left",
    "lower right",
    "center left",
    "center right",
    "lower center",
    "upper center",
    "center",
]

#: The settings every figure is built with: titles at their fixed height above their panel (by
#: default matplotlib lays out the tick labels of every titled panel once more at each draw, to see
#: whether the title must move up out of their way; no figure here has ticks on top).
STYLE: dict[RcKeyType, Any] = {"axes.titley": 1.0}

P = ParamSpec("P")


def styled(func: Callable[P, Figure]) -> Callable[P, Figure]:
    """A figure function that builds its figure with :data:`STYLE`, then trims it by :func:`lean_ticks`."""

    @functools.wraps(func)
    def build(*args: P.args, **kwargs: P.kwargs) -> Figure:
        with matplotlib.rc_context(STYLE):
            fig = func(*args, **kwargs)
        lean_ticks(fig)
        return fig

    return build


def new_figure(**kwargs: Any) -> Figure:
    """A new figure (``figsize``, ``layout``...): pyplot's where pyplot is in use, else a plain one.

    The report never imports ``matplotlib.pyplot`` (~0.7 s) and needs no figure manager: it saves
    its figures and drops them (``Figure.savefig`` picks the Agg canvas for a PNG). Where pyplot is
    imported already (a notebook, a script), the figure is pyplot's as before: it shows inline and
    ``plt.close`` closes it.
    """
    pyplot = sys.modules.get("matplotlib.pyplot")
    if pyplot is not None:
        return pyplot.figure(**kwargs)
    return Figure(**kwargs)


def close_figure(fig: Figure) -> None:
    """Release ``fig`` from pyplot if pyplot holds it; a plain :class:`Figure` holds nothing to release."""
    pyplot = sys.modules.get("matplotlib.pyplot")
    if pyplot is not None:
        pyplot.close(fig)


class InViewLocator(MaxNLocator):
    """matplotlib's default ticks of a linear axis (its ``AutoLocator``), minus those outside the view.

    The default also places a tick beyond each end of the axis, which matplotlib makes (a
    :class:`matplotlib.axis.Tick`: two tick lines, a grid line and two labels, ~2 ms) and then does
    not draw. ``nbins`` caps the number of intervals, as for :class:`MaxNLocator`.
    """

    def __init__(self, nbins: int | Literal["auto"] = "auto") -> None:
        super().__init__(nbins=nbins, steps=[1, 2, 2.5, 5, 10])

    def __call__(self) -> Any:
        """The tick locations inside the view interval."""
        assert self.axis is not None
        vmin, vmax = self.axis.get_view_interval()
        return _in_view(self.tick_values(vmin, vmax), vmin, vmax)


class InViewLogLocator(LogLocator):
    """:class:`LogLocator`, minus the ticks outside the view (matplotlib's adds a decade at each end)."""

    def __call__(self) -> Any:
        """The tick locations inside the view interval."""
        assert self.axis is not None
        vmin, vmax = self.axis.get_view_interval()
        return _in_view(self.tick_values(vmin, vmax), vmin, vmax)


def _in_view(locs: Any, vmin: float, vmax: float) -> np.ndarray:
    """The ``locs`` within ``[vmin, vmax]`` (either order), up to a relative 1e-9 (matplotlib's is 1e-10)."""
    locs = np.asarray(locs)
    lo, hi = min(vmin, vmax), max(vmin, vmax)
    if not (np.isfinite(lo) and np.isfinite(hi) and lo < hi):
        return locs
    if lo > 0 and locs.size and locs.min() > 0:  # a log axis, or a positive one: relative to each end
        keep = (locs >= lo * (1 - 1e-9)) & (locs <= hi * (1 + 1e-9))
    else:
        margin = 1e-9 * (hi - lo)
        keep = (locs >= lo - margin) & (locs <= hi + margin)
    return locs[keep]


#: The most intervals between ticks on a 3-D axis: its labels are slanted, and close together.
TICKS_3D = 6


def lean_ticks(fig: Figure) -> None:
    """Fewer tick objects in ``fig``: none made outside the view, fewer on 3-D axes.

    Each :class:`matplotlib.axis.Tick` costs ~2 ms to make, the largest part of a figure's cost.
    Every axis with matplotlib's default linear ticks gets :class:`InViewLocator`: the same ticks,
    minus the two beyond its ends that are made and never drawn; at most :data:`TICKS_3D`
    intervals on a 3-D axis (matplotlib's are up to nine, their slanted labels touching).
    """
    for ax in fig.axes:
        axes_3d = ax.name == "3d"
        for axis in (ax.xaxis, ax.yaxis, *([ax.zaxis] if axes_3d else [])):  # type: ignore[attr-defined]
            if type(axis.get_major_locator()) is AutoLocator:
                axis.set_major_locator(InViewLocator(TICKS_3D if axes_3d else "auto"))


def fixed_layout(
    fig: Figure,
    left: float = 0.85,
    bottom: float = 0.55,
    right: float = 0.2,
    top: float = 0.4,
    wspace: float = 0.0,
    hspace: float = 0.0,
) -> None:
    """Place the panels of ``fig`` at fixed margins and gaps [in], in place of ``tight_layout``.

    ``tight_layout`` (and ``layout="constrained"``) lays out every tick label and text of the
    figure to find the margins, on top of the drawing that lays them out again: most of the cost
    of a figure. The margins here are in inches, so they hold at any figure size; the defaults
    leave room for a title, tick labels of up to six characters and one line of axis label.

    Args:
        fig: a figure whose panels are on one grid (``plt.subplots`` or ``add_subplot``).
        left: the margin left of the panels [in].
        bottom: the margin below them [in].
        right: the margin right of them [in].
        top: the margin above them [in].
        wspace: the gap between columns of panels [in].
        hspace: the gap between rows of panels [in].
    """
    width, height = fig.get_size_inches()
    spec = fig.axes[0].get_subplotspec()
    nrows, ncols = spec.get_gridspec().get_geometry() if spec is not None else (1, 1)
    panel_w = (width - left - right - (ncols - 1) * wspace) / ncols
    panel_h = (height - bottom - top - (nrows - 1) * hspace) / nrows
    fig.subplots_adjust(
        left=left / width,
        bottom=bottom / height,
        right=1 - right / width,
        top=1 - top / height,
        wspace=wspace / panel_w,
        hspace=hspace / panel_h,
    )


def sub(text: str) -> str:
    """``text`` in unicode subscript characters (``sub("3,max")`` is ``"₃,ₘₐₓ"``): no mathtext to parse.

    Characters without a subscript form in the figures' font (DejaVu Sans), such as ``g``, are left
    as they are.
    """
    return text.translate(_SUBSCRIPTS)


_SUBSCRIPTS = str.maketrans("0123456789+-=()aehijklmnoprstuvx", "₀₁₂₃₄₅₆₇₈₉₊₋₌₍₎ₐₑₕᵢⱼₖₗₘₙₒₚᵣₛₜᵤᵥₓ")
_SUPERSCRIPTS = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")


class PlainLogFormatter(LogFormatterSciNotation):
    """matplotlib's labels of a log axis (``10⁻¹⁷``, ``2×10¹``) in plain unicode text, not mathtext."""

    def __call__(self, x: float, pos: int | None = None) -> str:
        """The label of tick ``x``, as :class:`LogFormatterSciNotation` chooses it."""
        label = super().__call__(x, pos)
        match = re.fullmatch(r"\$\\mathdefault\{(.*)\}\$", label)
        if match is None:
            return label
        body = match.group(1).replace(r"\times", "×")
        body = re.sub(r"\^\{([^}]*)\}", lambda m: m.group(1).translate(_SUPERSCRIPTS), body)
        return body.replace("-", "\N{MINUS SIGN}")


def plain_log_labels(axis: Axis, subs: Sequence[float] = (1.0,)) -> None:
    """Major ticks only on the log-scaled ``axis``, at ``subs`` of each decade, labelled in plain text.

    No minor ticks: matplotlib's are eight per decade, each a tick object to make (~2 ms), most of
    them marks without a label. ``subs=(1.0,)`` ticks and labels the decades, as matplotlib's major
    ticks do; more subs (``(1.0, 2.0, 3.0, 4.0, 6.0)``, the minor ticks matplotlib labels on an axis
    of a decade or so) for a short axis, every one of them labelled.
    """
    axis.set_major_locator(InViewLogLocator(subs=subs))
    if tuple(subs) == (1.0,):
        axis.set_major_formatter(PlainLogFormatter())
    else:
        axis.set_major_formatter(PlainLogFormatter(labelOnlyBase=False, minor_thresholds=(np.inf, np.inf)))
    axis.set_minor_locator(NullLocator())


@styled
def fig3_workspace(plan: Sequence[Workspace], section: Sequence[Workspace]) -> Figure:
    """Fig. 3: plan view and vertical section of the RR-4R-R and SCARA workspaces."""
    fig = new_figure(figsize=(11, 4.8))
    ax1, ax2 = fig.subplots(1, 2)
    styles = [dict(color="tab:green", ls="-"), dict(color="tab:blue", ls="--")]
    for ws, style in zip(plan, styles, strict=False):
        for i, curve in enumerate(ws.boundaries()):
            ax1.plot(*curve.T, **style, label=f"{ws.label} ({ws.area:.3f} m²)" if i == 0 else None)
    for ws, style in zip(section, styles, strict=False):
        for i, curve in enumerate(ws.boundaries()):
            ax2.plot(*curve.T, **style, label=f"{ws.label} ({ws.area:.4f} m²)" if i == 0 else None)
    ax1.set(xlabel="x [m]", ylabel="y [m]", title="Plan view")
    ax2.set(xlabel="horizontal distance from J1 [m]", ylabel="z [m]", title="Vertical section")
    for ax in (ax1, ax2):
        ax.set_aspect("equal")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="lower left")
    fixed_layout(fig, right=0.15, wspace=0.9)
    return fig


@styled
def validation_residuals(residuals: Mapping[str, np.ndarray]) -> Figure:
    """Histogram of |closed form - Pinocchio| per actuator [N m] (log scale)."""
    fig = new_figure(figsize=(6, 3.6))
    ax = fig.subplots()
    floor = 1e-17
    bins = list(np.logspace(-17, -9, 41))
    for name, r in residuals.items():
        ax.hist(np.maximum(np.abs(r), floor), bins=bins, histtype="step", label=name)
    ax.set_xscale("log")
    plain_log_labels(ax.xaxis)
    ax.axvline(1e-9, color="k", ls=":", label="tolerance 1e-9 N m")
    ax.set(
        xlabel="|tau closed form - tau Pinocchio| [N m]", ylabel="samples", title="Closed form vs Pinocchio"
    )
    ax.legend(fontsize=8, loc="upper center")
    fixed_layout(fig, right=0.25)
    return fig


@styled
def validation_energy(run: FreeResponse, title: str) -> Figure:
    """Relative energy drift [-] of a Pinocchio free vibration over time."""
    fig = new_figure(figsize=(6, 3.6))
    ax = fig.subplots()
    if run.energy is None or run.kinetic_peak is None:
        raise ValueError("the energy is recorded by the 'pinocchio' model only")
    ax.plot(run.t, (run.energy - run.energy[0]) / run.kinetic_peak, color="k")
    ax.set(xlabel="t [s]", ylabel="(E - E0) / max T [-]")
    ax.set_title(title, pad=18)  # above the y axis's offset (1e-10), not on it
    ax.grid(alpha=0.3)
    fixed_layout(fig, top=0.55, right=0.25)
    return fig


@styled
def fig5_free_vibration(responses: Mapping[float, Mapping[str, FreeResponse]]) -> Figure:
    """Fig. 5: free responses theta3(t) [deg] of TS, LS and the linear model, one panel per release angle.

    Args:
        responses: ``{theta3_0_deg: {"TS": FreeResponse, "LS": ..., "lin": ...}}``.
    """
    fig = new_figure(figsize=(4.2 * len(responses), 3.6))
    axes = fig.subplots(1, len(responses))
    for ax, (angle, runs) in zip(np.atleast_1d(axes), responses.items(), strict=True):
        for name, style in (("TS", "-"), ("LS", "--"), ("lin", ":")):
            r = runs[name]
            ax.plot(
                r.t, np.degrees(r.theta3), style, color=COLORS[name], label=f"θ{sub('3,' + name.lower())}"
            )
        ax.set(xlabel="t [s]", ylabel=f"θ{sub('3')} [deg]", title=f"θ{sub('3,0')} = {angle:g} deg")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="lower center")
    fixed_layout(fig, right=0.15, wspace=0.85)
    return fig


@styled
def fig6_period_vs_payload(payload: np.ndarray, period: np.ndarray, reference: float) -> Figure:
    """Fig. 6: natural period T_n [s] versus payload mass m_p [kg]."""
    fig = new_figure(figsize=(5.5, 3.6))
    ax = fig.subplots()
    ax.plot(payload, period, color="k")
    ax.axvline(reference, color="0.6", ls=":", label=f"tuning payload {reference:g} kg")
    ax.set(xlabel=f"m{sub('p')} [kg]", ylabel=f"T{sub('n')} [s]", title="Natural period vs payload (Eq. 41)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="lower right")
    fixed_layout(fig)
    return fig


@styled
def fig12_elastic_moments(
    theta3: np.ndarray, gravity: np.ndarray, moments: Mapping[float, Mapping[str, np.ndarray]]
) -> Figure:
    """Fig. 12: elastic moments of TS and LS and the gravity moment [N m] versus theta3 [deg].

    Args:
        theta3: crank angles [rad].
        gravity: gravity moment ``tau_3g`` [N m].
        moments: ``{T_n: {"TS": tau_3el_ts, "LS": tau_3el_ls}}``.
    """
    fig = new_figure(figsize=(6.5, 4.2))
    ax = fig.subplots()
    deg = np.degrees(theta3)
    ax.plot(deg, gravity, color="k", lw=2, label=f"τ{sub('3')}g (gravity)")
    for (tn, m), ls in zip(moments.items(), ("--", "-", "-."), strict=False):
        ax.plot(deg, m["TS"], ls, color=COLORS["TS"], label=f"τ{sub('3el,ts')}, T{sub('n')} = {tn:g} s")
        ax.plot(deg, m["LS"], ls, color=COLORS["LS"], label=f"τ{sub('3el,ls')}, T{sub('n')} = {tn:g} s")
    ax.set(xlabel=f"θ{sub('3')} [deg]", ylabel="moment [N m]", title="Elastic and gravity moments on J3")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2, loc="upper left")
    fixed_layout(fig)
    return fig


@styled
def trajectory_figure(
    tr: Trajectory, title: str, legend_locs: tuple[LegendLoc, LegendLoc] = ("lower left", "upper right")
) -> Figure:
    """Figs. 7 and 13: the path in 3-D and plan view, external and internal coordinates versus time.

    Args:
        tr: the sampled trajectory.
        title: the figure title.
        legend_locs: the corners of the legends of the external and internal coordinates (fixed:
            matplotlib's ``"best"`` search costs more than the rest of the figure).
    """
    fig = new_figure(figsize=(11, 8))  # 2 x 2: the 3-D panel's labels need room
    ax3 = fig.add_subplot(2, 2, 1, projection="3d")
    ax3.plot(tr.x[:, 0], tr.x[:, 1], tr.x[:, 2], color="k")
    ax3.set(xlabel="x [m]", ylabel="y [m]", zlabel="z [m]", title="path")
    ax2 = fig.add_subplot(2, 2, 2)
    ax2.plot(tr.x[:, 0], tr.x[:, 1], color="k")
    ax2.set(xlabel="x [m]", ylabel="y [m]", title="plan view", aspect="equal")
    axx = fig.add_subplot(2, 2, 3)
    for j, name in enumerate(("x [m]", "y [m]", "z [m]")):
        axx.plot(tr.t, tr.x[:, j], label=name)
    axx.set(xlabel="t [s]", ylabel="external coordinates [m]", title="external coordinates")
    axx.legend(fontsize=8, loc=legend_locs[0])
    axq = fig.add_subplot(2, 2, 4)
    for j in range(4):
        axq.plot(tr.t, np.degrees(tr.theta[:, j]), label=f"θ{sub(str(j + 1))}")
    axq.set(xlabel="t [s]", ylabel="joint angles [deg]", title="internal coordinates")
    axq.legend(fontsize=8, loc=legend_locs[1])
    for ax in (ax2, axx, axq):
        ax.grid(alpha=0.3)
    fig.suptitle(title)
    fixed_layout(fig, top=0.7, right=0.15, wspace=0.9, hspace=0.9)
    return fig


@styled
def fig8_torques(results: Mapping[str, TaskResult], title: str) -> Figure:
    """Fig. 8: tau1..tau4 [N m] over the cycle; tau3 for every balancing case."""
    fig = new_figure(figsize=(11, 6))
    axes = fig.subplots(2, 2, sharex=True)
    any_result = next(iter(results.values()))
    t = any_result.trajectory.t
    for j, ax in enumerate(axes.flat):
        if j == 2:
            for label, r in results.items():
                ax.plot(t, r.tau[:, 2], color=COLORS[label], label=label)
            ax.legend(fontsize=8, loc="lower right")
        else:
            ax.plot(t, any_result.tau[:, j], color="k")
        ax.set(ylabel=f"τ{sub(str(j + 1))} [N m]")
        ax.grid(alpha=0.3)
    for ax in axes[1]:
        ax.set(xlabel="t [s]")
    fig.suptitle(title)
    fixed_layout(fig, top=0.45, right=0.15, wspace=0.9, hspace=0.2)
    return fig


@styled
def tau3_comparison(
    curves: Mapping[str, tuple[np.ndarray, np.ndarray, str, str]],
    title: str,
    legend_loc: LegendLoc = "upper left",
) -> Figure:
    """Figs. 9, 10, 11, 20: tau3 [N m] versus time, one curve per entry.

    Args:
        curves: ``{legend: (t, tau3, color, linestyle)}``.
        title: the figure title.
        legend_loc: the legend's corner (fixed: the ``"best"`` search over thousands of samples is slow).
    """
    fig = new_figure(figsize=(9, 4))
    ax = fig.subplots()
    for legend, (t, tau3, color, style) in curves.items():
        ax.plot(t, tau3, style, color=color, label=legend, lw=1.3)
    ax.set(xlabel="t [s]", ylabel=f"τ{sub('3')} [N m]", title=title)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=3, loc=legend_loc)
    fixed_layout(fig)
    return fig


@styled
def design_map(ds: xr.Dataset, trajectory: str, stop_ratio: float) -> Figure:
    """Figs. 14-17: ICE and tau3,max [% of WB] over (T_n, T_vert) for TS (red), LS (blue), EB (green)."""
    fig = new_figure(figsize=(12, 5))
    tn, tv = np.meshgrid(ds["T_n"].values, ds["T_vert"].values)
    for k, index in enumerate(ds["index"].values[:2]):
        ax = fig.add_subplot(1, 2, k + 1, projection="3d")
        handles = []  # a surface in a legend is projected for its colour, once more than drawn
        for label in [d for d in ds["balancing"].values if d != "WB"]:
            z = ds["pct_of_wb"].sel(
                trajectory=trajectory, stop_ratio=stop_ratio, balancing=label, index=index
            )
            ax.plot_surface(tn, tv, z.values, color=COLORS[label], alpha=0.55, linewidth=0, label=label)
            handles.append(Patch(color=COLORS[label], alpha=0.55, label=label))
        name = "ICE" if index == "ICE" else f"τ{sub('3,max')}"
        ax.set(
            xlabel=f"T{sub('n')} [s]", ylabel=f"T{sub('vert')} [s]", zlabel=f"{name} [% of WB]", title=name
        )
        ax.view_init(elev=25, azim=-130)
        ax.legend(handles=handles, fontsize=8, loc="upper right")
    stops = "0 s" if stop_ratio == 0 else f"{stop_ratio:g} T_vert"
    fig.suptitle(f"Trajectory {trajectory}, T_stop = {stops} (TS red, LS blue, EB green)")
    fixed_layout(fig, left=0.3, bottom=0.1, right=0.3, top=0.6, wspace=0.6)
    return fig


_SCENARIO_STYLES = {("S", 0.0): "-", ("S", 0.2): "--", ("R", 0.0): "-.", ("R", 0.2): ":"}

#: The label of the line T_n = T_vert of the thresholds of convenience (Fig. 18).
IDENTITY_LABEL = f"T{sub('n')} = T{sub('vert')}"


def _scenario_curves(ax: Axes, data: xr.DataArray, index: str, legend: str) -> None:
    """One curve over T_vert per scenario and spring of ``data`` (a threshold or resonance array)."""
    tv = data["T_vert"].values
    for (traj, stop), style in _SCENARIO_STYLES.items():
        for spring in data["spring"].values:
            curve = data.sel(trajectory=traj, stop_ratio=stop, spring=spring, index=index)
            ax.plot(
                tv,
                curve,
                style,
                color=COLORS[spring],
                label=legend.format(spring=spring, traj=traj, stop=stop),
            )
    ax.grid(alpha=0.3)


@styled
def fig18_thresholds(ds: xr.Dataset) -> Figure:
    """Fig. 18: thresholds of convenience T_n(T_vert) between TS/LS and EB, for ICE and tau3,max."""
    fig = new_figure(figsize=(11, 4.6))
    axes = fig.subplots(1, 2, sharey=True)
    tv = ds["T_vert"].values
    for ax, index in zip(axes, ("ICE", "tau3_max"), strict=True):
        _scenario_curves(ax, ds["threshold"], index, "{spring}, {traj}, stop {stop:g} T_vert")
        ax.plot(tv, tv, color="0.6", lw=0.8, label=IDENTITY_LABEL)
        ax.set(xlabel=f"T{sub('vert')} [s]", title=f"threshold of convenience, {index}")
    axes[0].set(ylabel=f"T{sub('n')} [s]")
    axes[1].legend(fontsize=6, ncol=2, loc="upper left")
    fixed_layout(fig, right=0.15, wspace=0.25)
    return fig


@styled
def fig19_resonance(ds: xr.Dataset, printed: Sequence[tuple[str, float, str, str, float]] = ()) -> Figure:
    """Fig. 19: (TS - EB) and (LS - EB) at T_n = T_vert [percentage points of WB] versus T_vert.

    ``printed``: the values Section 9 quotes, ``(trajectory, stop ratio, spring, index, value)``
    at the fastest motion, drawn as hollow diamonds on the curve they belong to.
    """
    fig = new_figure(figsize=(11, 4.6))
    axes = fig.subplots(1, 2)
    fastest = float(ds["T_vert"].values[0])
    for ax, index in zip(axes, ("ICE", "tau3_max"), strict=True):
        _scenario_curves(ax, ds["resonance"], index, "{spring} - EB, {traj}, stop {stop:g} T_vert")
        for traj, stop, spring, quoted, value in printed:
            if quoted == index:
                ax.plot([fastest], [value], "D", mfc="none", color=COLORS[spring], ms=7, ls="none")
                ax.annotate(
                    f"printed {value:g} ({traj}, stop {stop:g})",
                    (fastest, value),
                    fontsize=6,
                    xytext=(6, 0),
                    textcoords="offset points",
                    va="center",
                )
        ax.axhline(0, color="k", lw=0.8)
        ax.set(xlabel=f"T{sub('vert')} [s]", ylabel="difference [% of WB]", title=f"{index} at resonance")
    axes[1].legend(fontsize=6, ncol=2, loc="lower right")
    fixed_layout(fig, right=0.15, wspace=0.9)
    return fig
