"""The grid and the scenarios of a design map, checked before any cell runs (Section 9).

The periods of a map (:data:`DEFAULT_GRID`, :func:`grid_from_step`, :func:`map_grid`), its
scenarios (:func:`check_scenarios`, :func:`check_map_step`) and their limits, apart from the sweep
(:mod:`rr4rr_pin.maps.sweep`): the command line reads them to build its options without importing
xarray (~0.3 s) or the kernels.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from ..checks import real
from ..errors import ParameterError
from ..tasks.registry import check_named
from .cell import scenario

#: The default grid of T_n and T_vert [s] (Figs. 14-17): 0.4 to 2.2 s by 0.05 s.
DEFAULT_GRID = np.round(np.arange(0.4, 2.2 + 1e-9, 0.05), 10)
STOP_RATIOS = (0.0, 0.2)
#: The indexes of the paper's maps (names of :data:`rr4rr_pin.tasks.METRICS`).
INDEXES = ("ICE", "tau3_max")
#: Most map cells (T_n x T_vert x trajectories x stop ratios) unless the caller raises ``max_cells``.
MAX_CELLS = 200_000
#: Most points of a grid made by :func:`grid_from_step`.
MAX_GRID_POINTS = 10_000
#: Largest period of a map's grid [s].
MAX_PERIOD = 100.0
#: Largest stop of a map scenario, as a fraction of T_vert [-].
MAX_STOP_RATIO = 10.0


def check_scenarios(
    trajectories: Sequence[str], stop_ratios: Sequence[float], names: Mapping[str, str] | None = None
) -> None:
    """Refuse unknown or repeated trajectories and stop ratios that are not finite, >= 0 and distinct.

    Args:
        trajectories: kinds of the task registry's :data:`~rr4rr_pin.tasks.registry.NAMED`.
        stop_ratios: stops as fractions of ``T_vert`` [-].
        names: what to call the two arguments in a message (the command line's options).

    Raises:
        ParameterError: naming the argument and the value.
    """
    n = {k: dict(names or {}).get(k, k) for k in ("trajectories", "stop_ratios")}
    try:
        check_named(trajectories)
    except ParameterError as err:
        raise ParameterError(f"{n['trajectories']}: {err}") from None
    if isinstance(stop_ratios, str) or not len(stop_ratios):
        raise ParameterError(f"{n['stop_ratios']} must hold at least one ratio")
    for sr in stop_ratios:
        real(sr, f"{n['stop_ratios']}: a stop ratio", 0.0, MAX_STOP_RATIO)
    if len(set(stop_ratios)) != len(stop_ratios):
        raise ParameterError(f"{n['stop_ratios']}: stop ratios must be distinct, got {list(stop_ratios)}")


def check_map_step(
    trajectories: Sequence[str], stop_ratios: Sequence[float], T_vert: np.ndarray, dt: float
) -> None:
    """Refuse, before any cell runs, a step that does not resolve the fastest move or gives too many samples.

    Raises:
        ParameterError: see :func:`rr4rr_pin.tasks.trajectories.check_step`.
    """
    from ..tasks.trajectories import check_step

    fastest, slowest = float(np.min(T_vert)), float(np.max(T_vert))
    for tr in trajectories:  # the step and the count depend on the periods only, not on the geometry
        check_step(scenario(tr, 0.0, fastest).moves(), dt)
        check_step(scenario(tr, max(stop_ratios), slowest).moves(), dt)


def grid_from_step(
    step: float, low: float = 0.4, high: float = 2.2, max_points: int = MAX_GRID_POINTS
) -> np.ndarray:
    """A grid ``low, low + step, ..., high`` [s] (the ends included), at most ``max_points`` long.

    Raises:
        ParameterError: a step, low or high that is not finite and > 0, ``low >= high``,
            or more than ``max_points`` points.
    """
    for name, value in (("step", step), ("low", low), ("high", high)):
        real(value, name, 0.0, MAX_PERIOD, low_open=True, unit="s")
    if low >= high:
        raise ParameterError(f"low must be below high, got low = {low!r} s, high = {high!r} s")
    count = (high - low) / step + 1
    if count > max_points:
        raise ParameterError(
            f"step = {step!r} s from {low!r} to {high!r} s gives {count:.3g} points, "
            f"above max_points = {max_points}"
        )
    n = max(int(round((high - low) / step)), 1)
    return np.round(np.linspace(low, high, n + 1), 12)


def map_grid(
    step: float,
    low: float,
    high: float,
    scenarios: int = 1,
    max_cells: int = MAX_CELLS,
    names: Mapping[str, str] | None = None,
) -> np.ndarray:
    """The grid of a square map (T_n = T_vert axes) from a step, its size checked before any work.

    Args:
        step: the grid step [s].
        low: the smallest period [s].
        high: the largest period [s].
        scenarios: trajectories x stop ratios of the map.
        max_cells: the most cells, ``points^2 * scenarios``.
        names: what to call the arguments in a message (the command line's options).

    Raises:
        ParameterError: ``low >= high``, or more points than :data:`MAX_GRID_POINTS` or cells than
            ``max_cells`` (the message gives both counts).
    """
    n = {k: dict(names or {}).get(k, k) for k in ("step", "low", "high", "max_cells")}
    for key, value in (("step", step), ("low", low), ("high", high)):
        real(value, n[key], 0.0, MAX_PERIOD, low_open=True, unit="s")
    if low >= high:
        raise ParameterError(f"{n['low']} {low:g} must be below {n['high']} {high:g}")
    points = (high - low) / step + 1
    cells = points**2 * scenarios
    if points > MAX_GRID_POINTS or cells > max_cells:
        raise ParameterError(
            f"{n['step']} {step:g} from {n['low']} {low:g} to {n['high']} {high:g} gives {points:.3g} "
            f"periods per axis, {cells:.3g} map cells, above {n['max_cells']} {max_cells}"
            + (f" (and above {MAX_GRID_POINTS} points per axis)" if points > MAX_GRID_POINTS else "")
        )
    return grid_from_step(step, low, high)
