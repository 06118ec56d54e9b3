r"""Design maps over (T_n, T_vert): ICE and tau3,max of WB, EB, TS, LS (Section 9, Figs. 14-19).

Speed by design: a balancing device changes only the crank torque, through an
elastic moment that depends on :math:`\theta_3` alone:

.. math::

    \tau_3^{X}(t) = \tau_3^{WB}(t) + \tau_{3el}^{X}(\theta_3(t))

So for each scenario (trajectory, stop ratio) and each :math:`T_{vert}` the
robot dynamics is computed once and every :math:`T_n` is a vectorized
evaluation (:class:`rr4rr_pin.maps.cell.BaseDynamics`; the compiled closed
form by default, Pinocchio with ``method="pinocchio"``, the two held equal by
``tests/test_sweep.py``).

Thresholds of convenience (Fig. 18) are the roots in :math:`T_n` of
``index_X(T_n) - index_EB``, bracketed on the grid and refined by Brent's
method on the continuous function; resonance sections (Fig. 19) are evaluated
exactly at :math:`T_n = T_{vert}`.

The (scenario, :math:`T_{vert}`) tasks run on any
``concurrent.futures.Executor``: by default a local process pool over the
available cores; a ``dask.distributed`` client's ``client.get_executor()``
runs the same sweep on a cluster (``pip install "rr4rr_pin[cluster]"``).
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from concurrent.futures import Executor
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

import numpy as np
from threadpoolctl import threadpool_limits

from ..balancing.registry import LABELS, SPRINGS
from ..checks import expects, instance
from ..checks import path as file_path
from ..errors import ParameterError
from ..jit import preferred
from ..robot.model import shared_robot
from ..robot.params import RobotParams
from ..workers import dispatch
from .cell import METHODS, TRAJECTORIES, BaseDynamics, Method, base_dynamics, scenario, thresholds
from .grid import DEFAULT_GRID, INDEXES, MAX_CELLS, STOP_RATIOS, check_map_step, check_scenarios
from .grid import MAX_GRID_POINTS as MAX_GRID_POINTS  # the grid's names, here as before
from .grid import MAX_PERIOD as MAX_PERIOD
from .grid import MAX_STOP_RATIO as MAX_STOP_RATIO
from .grid import grid_from_step as grid_from_step
from .grid import map_grid as map_grid

if TYPE_CHECKING:
    import xarray as xr


def _task(
    params: RobotParams,
    trajectory: str,
    stop_ratio: float,
    T_vert: float,
    T_n: np.ndarray,
    dt: float,
    method: Method,
    devices: tuple[str, ...],
    indexes: tuple[str, ...],
    options: dict[str, dict[str, Any]],
) -> dict[str, Any]:
    """Every device and T_n of one (scenario, T_vert) cell, its thresholds and resonance values.

    No BLAS call is on this path (the products are thin and written out):
    results are bitwise the same on any executor, and threads of BLAS do not
    fight the pool's processes for the cores.
    """
    with preferred(None):  # a cell runs the compiled crank kernels anyway: its samples too
        base = base_dynamics(shared_robot(params), trajectory, stop_ratio, T_vert, dt, method, options)
    springs = tuple(d for d in devices if d in SPRINGS)
    values = np.full((len(devices), len(indexes), len(T_n)), np.nan)
    for b, label in enumerate(devices):
        found = base.indexes(label, T_n, indexes)
        for i, index in enumerate(indexes):
            values[b, i] = found[index]  # an untuned device's one column fills the T_n axis
    wb = base.indexes("WB", [T_vert], indexes)
    eb = base.indexes("EB", [T_vert], indexes)
    threshold = np.full((len(springs), len(indexes)), np.nan)
    count = np.zeros((len(springs), len(indexes)), dtype=int)
    resonance = np.full((len(springs), len(indexes)), np.nan)
    for s, spring in enumerate(springs):
        at_resonance = base.indexes(spring, [T_vert], indexes)
        for i, index in enumerate(indexes):
            roots = thresholds(base, spring, index, T_n, values[devices.index(spring), i])
            count[s, i] = len(roots)
            if roots:
                threshold[s, i] = min(roots, key=lambda r: abs(r - T_vert))
            resonance[s, i] = 100.0 * (at_resonance[index][0] - eb[index][0]) / wb[index][0]
    return {
        "trajectory": trajectory,
        "stop_ratio": stop_ratio,
        "T_vert": T_vert,
        "value": values,
        "threshold": threshold,
        "threshold_count": count,
        "resonance": resonance,
        "samples": len(base.t),
    }


def feasibility(
    params: RobotParams, T_n: np.ndarray, devices: Sequence[str], options: dict[str, dict[str, Any]]
) -> tuple[np.ndarray, np.ndarray]:
    """Which tunings exist, (devices, T_n) bool, and why not (the error text, '' where they do)."""
    probe = BaseDynamics(params, np.zeros(1), np.zeros((1, 4)), np.zeros((1, 4)), np.zeros(1), options)
    ok = np.ones((len(devices), len(T_n)), dtype=bool)
    why = np.full((len(devices), len(T_n)), "", dtype=object)
    for b, label in enumerate(devices):
        found, reasons = probe.devices(label, T_n)
        if len(found) == len(T_n):
            ok[b] = [d is not None for d in found]
            why[b] = reasons
        elif found[0] is None:  # an untuned device that does not fit
            ok[b], why[b] = False, reasons[0]
    return ok, why.astype(str)


@expects(params=RobotParams)
def sweep(
    params: RobotParams | None = None,
    T_n: Sequence[float] | np.ndarray = DEFAULT_GRID,
    T_vert: Sequence[float] | np.ndarray = DEFAULT_GRID,
    trajectories: Sequence[str] = TRAJECTORIES,
    stop_ratios: Sequence[float] = STOP_RATIOS,
    dt: float = 1e-3,
    method: Method = "closed_form",
    executor: Executor | Literal["process", "serial"] = "process",
    progress: bool | None = None,
    devices: Sequence[str] = LABELS,
    indexes: Sequence[str] = INDEXES,
    options: Mapping[str, Mapping[str, Any]] | None = None,
    max_cells: int = MAX_CELLS,
) -> xr.Dataset:
    """The (T_n, T_vert) maps of ICE and tau3,max for WB, EB, TS, LS (Figs. 14-19).

    An infeasible cell (a tuning that does not exist, e.g. LS needing
    ``l_und < 0``) is NaN, with its reason in ``infeasible_reason``; the rest
    of the map is computed.

    Args:
        params: robot parameters; ``None`` is the paper robot.
        T_n: natural periods of the tuned springs [s] (Eqs. 41, 34, 46, 47).
        T_vert: vertical motion periods [s].
        trajectories: any of ``"S"``, ``"R"``.
        stop_ratios: stop phases as fractions of ``T_vert`` (the paper: 0 and 0.2).
        dt: time step of the trajectories [s].
        method: robot dynamics through the ``"closed_form"`` (Eqs. 29-31, compiled; the default)
            or ``"pinocchio"`` (constrained RNEA, the referee: same values to 1e-9 relative).
        executor: ``"process"`` (a local process pool over the available cores),
            ``"serial"`` (this process), or any ``concurrent.futures.Executor``
            (e.g. ``dask.distributed.Client(...).get_executor()``).
        progress: progress bar; ``None`` shows it only on a terminal.
        devices: labels of registered devices (:data:`rr4rr_pin.balancing.DEVICES`);
            WB and EB are always included (the maps are relative to them).
        indexes: names of registered metrics (:data:`rr4rr_pin.tasks.METRICS`).
        options: per-device factory options, e.g. ``{"LS": {"attachment": a}}``.
        max_cells: the most cells (``len(T_n) * len(T_vert) * len(trajectories) *
            len(stop_ratios)``) computed; a larger map is refused before it starts.

    Returns:
        A labelled data set: ``value`` and ``pct_of_wb`` over (trajectory,
        stop_ratio, balancing, index, T_vert, T_n); ``threshold``,
        ``threshold_count`` and ``resonance`` (percentage points of WB, spring
        minus EB at T_n = T_vert) over (trajectory, stop_ratio, spring, index,
        T_vert); ``feasible`` and ``infeasible_reason`` over (balancing, T_n);
        the robot parameters and package version in ``attrs``.
    """
    from .. import __version__
    from ..balancing.registry import entry
    from ..tasks.metrics import metric

    p = params if params is not None else RobotParams()
    tn = np.asarray(T_n, dtype=float)
    tv = np.asarray(T_vert, dtype=float)
    for name, grid in (("T_n", tn), ("T_vert", tv)):
        if grid.ndim != 1 or len(grid) < 2 or np.any(~np.isfinite(grid)) or np.any(grid <= 0):
            raise ParameterError(f"{name} must be at least two finite periods > 0 s, got {grid!r}")
        if np.any(np.diff(grid) <= 0):
            raise ParameterError(f"{name} must be increasing, got {grid!r}")
    check_scenarios(trajectories, stop_ratios)
    cells = len(tn) * len(tv) * len(trajectories) * len(stop_ratios)
    if cells > max_cells:
        raise ParameterError(
            f"the map has {len(tn)} T_n x {len(tv)} T_vert x {len(trajectories)} trajectories x "
            f"{len(stop_ratios)} stop ratios = {cells} cells, above max_cells = {max_cells}"
        )
    check_map_step(trajectories, stop_ratios, tv, dt)
    if method not in METHODS:
        raise ParameterError(f"method must be one of {METHODS}, got {method!r}")
    labels = tuple(dict.fromkeys(("WB", "EB", *devices)))
    for label in labels:
        entry(label)
    names = tuple(dict.fromkeys(indexes))
    for name in names:
        metric(name)
    opts = {k: dict(v) for k, v in (options or {}).items()}
    jobs = [(tr, float(sr), float(t)) for tr in trajectories for sr in stop_ratios for t in tv]
    jobs.sort(key=lambda j: -scenario(*j).duration)  # the longest tasks first, to the pool's workers
    jobs.insert(0, jobs.pop())  # but the shortest here, before they fork: it loads the kernels they share

    calls = [(p, *job, tn, dt, method, labels, names, opts) for job in jobs]
    with threadpool_limits(1, user_api="blas"):  # the cells that run here (a worker's BLAS is already so)
        results = dispatch(
            _task, calls, executor, first_here=True, progress=progress, desc="rr4rr sweep", unit="map cell"
        )
    ok, why = feasibility(p, tn, labels, opts)
    axes = _Grid(list(trajectories), [float(s) for s in stop_ratios], tv, tn, labels, names)
    return _assemble(results, axes, ok, why, p, dt, method, __version__)


@dataclass(frozen=True)
class _Grid:
    trajectories: list[str]
    stop_ratios: list[float]
    tv: np.ndarray
    tn: np.ndarray
    devices: tuple[str, ...]
    indexes: tuple[str, ...]


def _assemble(
    results: list[dict[str, Any]],
    grid: _Grid,
    feasible: np.ndarray,
    reasons: np.ndarray,
    params: RobotParams,
    dt: float,
    method: str,
    version: str,
) -> xr.Dataset:
    springs = [d for d in grid.devices if d in SPRINGS]
    shape = (len(grid.trajectories), len(grid.stop_ratios))
    value = np.empty((*shape, len(grid.devices), len(grid.indexes), len(grid.tv), len(grid.tn)))
    threshold = np.empty((*shape, len(springs), len(grid.indexes), len(grid.tv)))
    count = np.empty_like(threshold, dtype=int)
    resonance = np.empty_like(threshold)
    samples = np.empty((*shape, len(grid.tv)), dtype=int)
    for r in results:
        a, b = grid.trajectories.index(r["trajectory"]), grid.stop_ratios.index(r["stop_ratio"])
        c = int(np.argmin(np.abs(grid.tv - r["T_vert"])))
        value[a, b, :, :, c] = r["value"]
        threshold[a, b, :, :, c] = r["threshold"]
        count[a, b, :, :, c] = r["threshold_count"]
        resonance[a, b, :, :, c] = r["resonance"]
        samples[a, b, c] = r["samples"]
    wb = value[:, :, :1, :, :, :1]
    coords = {
        "trajectory": grid.trajectories,
        "stop_ratio": grid.stop_ratios,
        "balancing": list(grid.devices),
        "spring": springs,
        "index": list(grid.indexes),
        "T_vert": grid.tv,
        "T_n": grid.tn,
    }
    main = ("trajectory", "stop_ratio", "balancing", "index", "T_vert", "T_n")
    side = ("trajectory", "stop_ratio", "spring", "index", "T_vert")
    import xarray as xr

    from ..tasks.metrics import metric

    units = "; ".join(f"{n}: {metric(n).unit}" for n in grid.indexes)
    ds = xr.Dataset(
        {
            "value": (main, value, {"long_name": "index value", "units": units}),
            "pct_of_wb": (
                main,
                100.0 * value / wb,
                {"long_name": "index as a percentage of WB", "units": "%"},
            ),
            "threshold": (side, threshold, {"long_name": "T_n where the spring equals EB", "units": "s"}),
            "threshold_count": (side, count, {"long_name": "number of thresholds found on the T_n range"}),
            "resonance": (side, resonance, {"long_name": "spring - EB at T_n = T_vert", "units": "% of WB"}),
            "samples": (("trajectory", "stop_ratio", "T_vert"), samples, {"long_name": "trajectory samples"}),
            "feasible": (("balancing", "T_n"), feasible, {"long_name": "whether the tuned device exists"}),
            "infeasible_reason": (
                ("balancing", "T_n"),
                reasons,
                {"long_name": "why the device does not exist"},
            ),
        },
        coords=coords,
    )
    ds["T_n"].attrs["units"] = ds["T_vert"].attrs["units"] = "s"
    ds.attrs.update(
        {
            "title": "RR-4R-R design maps (Bruzzone, Verotti, Fanghella, Section 9)",
            "rr4rr_pin_version": version,
            "robot_params": json.dumps(params.to_dict()),
            "dt": dt,
            "method": method,
        }
    )
    return ds


def infeasible_summary(ds: xr.Dataset) -> list[tuple[str, int, str]]:
    """``(device, number of infeasible T_n, first reason)`` for every device with infeasible cells."""
    out = []
    for label in ds["balancing"].values:
        bad = ~ds["feasible"].sel(balancing=label).values.astype(bool)
        if bad.any():
            reason = str(ds["infeasible_reason"].sel(balancing=label).values[bad][0])
            out.append((str(label), int(bad.sum()), reason))
    return out


def _dataset(ds: Any, where: str) -> xr.Dataset:
    """``ds`` if it is an ``xarray.Dataset`` (imported here, on first use); else an ``ArgumentError``."""
    import xarray as xr

    return instance(ds, xr.Dataset, "ds", where)  # type: ignore[no-any-return]


def save(ds: xr.Dataset, path: str | Path) -> Path:
    """Write a sweep to NetCDF (``.nc``) [path]; readable by any NetCDF tool."""
    _dataset(ds, "save")
    path = Path(path)
    ds.to_netcdf(path, engine="scipy")
    return path


def encode(ds: xr.Dataset) -> bytes:
    """The bytes :func:`save` writes (NetCDF 3): a worker encodes its map, the caller writes them."""
    _dataset(ds, "encode")
    return bytes(ds.to_netcdf(engine="scipy"))


def load(path: str | Path) -> xr.Dataset:
    """Read a sweep written by :func:`save`."""
    import xarray as xr

    p = file_path(path, "map file")
    if not p.is_file():
        raise ParameterError(f"map file not found: {p}")
    try:
        with xr.open_dataset(p, engine="scipy") as ds:
            return ds.load()
    except (TypeError, ValueError, OSError) as err:
        raise ParameterError(
            f"{p} is not a map written by rr4rr map (NetCDF 3): {' '.join(str(err).split())[:200]}"
        ) from None


def robot_params(ds: xr.Dataset) -> RobotParams:
    """The robot parameters a sweep was computed with."""
    return RobotParams.from_dict(json.loads(ds.attrs["robot_params"]))


def resonance_rows(ds: xr.Dataset, T_vert: float) -> list[tuple[str, float, str, str, float | None]]:
    """``(trajectory, stop ratio, spring, index, spring - EB)`` at resonance ``T_n = T_vert`` [% of WB].

    ``None`` where the tuning does not exist (NaN in the map).
    """
    res = ds["resonance"].sel(T_vert=T_vert)
    rows = []
    for tr in res["trajectory"].values:
        for sr in res["stop_ratio"].values:
            for sp in res["spring"].values:
                for ix in res["index"].values:
                    v = float(res.sel(trajectory=tr, stop_ratio=sr, spring=sp, index=ix))
                    rows.append((str(tr), float(sr), str(sp), str(ix), v if math.isfinite(v) else None))
    return rows


def resonance_dict(ds: xr.Dataset, T_vert: float) -> dict[str, Any]:
    """:func:`resonance_rows` as fractions of WB [-], nested by trajectory, stop ratio (text), spring, index.

    The JSON form: a fraction as a fraction (-0.374, not -37.4 percentage points).
    """
    nested: dict[str, Any] = {}
    for tr, sr, sp, ix, value in resonance_rows(ds, T_vert):
        fraction = None if value is None else value / 100.0
        nested.setdefault(tr, {}).setdefault(f"{sr:g}", {}).setdefault(sp, {})[ix] = fraction
    return nested
