r"""Design maps over (T_n, T_vert): ICE and tau3,max of WB, EB, TS, LS (Section 9, Figs. 14-19).

Speed by design: a balancing device changes only the crank torque, through an
elastic moment that depends on :math:`\theta_3` alone:

.. math::

    \tau_3^{X}(t) = \tau_3^{WB}(t) + \tau_{3el}^{X}(\theta_3(t))

So for each scenario (trajectory, stop ratio) and each :math:`T_{vert}` the
robot dynamics is computed once and every :math:`T_n` is a vectorized
evaluation (:class:`rr4rr_pin.separated.BaseDynamics`; Pinocchio by default,
the closed form as cross-check).

Thresholds of convenience (Fig. 18) are the roots in :math:`T_n` of
``index_X(T_n) - index_EB``, bracketed on the grid and refined by Brent's
method on the continuous function; resonance sections (Fig. 19) are evaluated
exactly at :math:`T_n = T_{vert}`.

The (scenario, :math:`T_{vert}`) tasks run on any
``concurrent.futures.Executor``: by default a local process pool over the
available cores; a ``dask.distributed`` client's ``client.get_executor()``
runs the same sweep on a cluster.
"""

from __future__ import annotations

import json
import math
import os
import threading
from collections.abc import Sequence
from concurrent.futures import Executor, ProcessPoolExecutor, as_completed
from pathlib import Path
from typing import Any, Literal

import numpy as np
import xarray as xr
from tqdm.auto import tqdm

from .errors import ParameterError
from .model import Robot
from .params import RobotParams
from .separated import (
    BALANCING,
    INDEXES,
    SPRINGS,
    THRESHOLD_XTOL,
    TRAJECTORIES,
    BaseDynamics,
    Method,
    base_dynamics,
    task_trajectory,
    thresholds,
)

#: The default grid of T_n and T_vert [s] (Figs. 14-17): 0.4 to 2.2 s by 0.05 s.
DEFAULT_GRID = np.round(np.arange(0.4, 2.2 + 1e-9, 0.05), 10)
STOP_RATIOS = (0.0, 0.2)

__all__ = [
    "BALANCING",
    "DEFAULT_GRID",
    "INDEXES",
    "SPRINGS",
    "STOP_RATIOS",
    "THRESHOLD_XTOL",
    "TRAJECTORIES",
    "BaseDynamics",
    "base_dynamics",
    "grid_from_step",
    "load",
    "robot_params",
    "save",
    "sweep",
    "task_trajectory",
    "thresholds",
]

_LOCAL = threading.local()


def _robot(params: RobotParams) -> Robot:
    """One Robot per parameter set and thread: a worker builds its own once.

    Per thread, because a Pinocchio ``Data`` is scratch memory that two threads
    must not share (thread executors such as dask's run cells concurrently).
    """
    robots: dict[RobotParams, Robot] = _LOCAL.__dict__.setdefault("robots", {})
    if params not in robots:
        robots[params] = Robot(params)
    return robots[params]


def _task(
    params: RobotParams,
    trajectory: str,
    stop_ratio: float,
    T_vert: float,
    T_n: np.ndarray,
    dt: float,
    method: Method,
) -> dict[str, Any]:
    """Every device and T_n of one (scenario, T_vert) cell, its thresholds and resonance values.

    No BLAS call is on this path (the products are thin, N x 2 by 2 x K, and
    written out): results are bitwise the same on any executor, and threads of
    BLAS do not fight the pool's processes for the cores.
    """
    base = base_dynamics(_robot(params), trajectory, stop_ratio, T_vert, dt, method)
    values = np.empty((len(BALANCING), len(INDEXES), len(T_n)))
    for b, label in enumerate(BALANCING):
        found = base.indexes(label, T_n if label in SPRINGS else [T_vert])  # WB, EB: one column
        for i, index in enumerate(INDEXES):
            values[b, i] = found[index]
    wb, eb = values[0, :, 0], values[1, :, 0]
    threshold = np.full((len(SPRINGS), len(INDEXES)), np.nan)
    count = np.zeros((len(SPRINGS), len(INDEXES)), dtype=int)
    resonance = np.empty((len(SPRINGS), len(INDEXES)))
    for s, spring in enumerate(SPRINGS):
        at_resonance = base.indexes(spring, [T_vert])
        for i, index in enumerate(INDEXES):
            roots = thresholds(base, spring, index, T_n, values[BALANCING.index(spring), i])
            count[s, i] = len(roots)
            if roots:
                threshold[s, i] = min(roots, key=lambda r: abs(r - T_vert))
            resonance[s, i] = 100.0 * (at_resonance[index][0] - eb[i]) / wb[i]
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


def sweep(
    params: RobotParams | None = None,
    T_n: Sequence[float] | np.ndarray = DEFAULT_GRID,
    T_vert: Sequence[float] | np.ndarray = DEFAULT_GRID,
    trajectories: Sequence[str] = TRAJECTORIES,
    stop_ratios: Sequence[float] = STOP_RATIOS,
    dt: float = 1e-3,
    method: Method = "pinocchio",
    executor: Executor | Literal["process", "serial"] = "process",
    progress: bool | None = None,
) -> xr.Dataset:
    """The (T_n, T_vert) maps of ICE and tau3,max for WB, EB, TS, LS (Figs. 14-19).

    Args:
        params: robot parameters; ``None`` is the paper robot.
        T_n: natural periods of the tuned springs [s] (Eqs. 41, 34, 46, 47).
        T_vert: vertical motion periods [s].
        trajectories: any of ``"S"``, ``"R"``.
        stop_ratios: stop phases as fractions of ``T_vert`` (the paper: 0 and 0.2).
        dt: time step of the trajectories [s].
        method: robot dynamics through ``"pinocchio"`` or the ``"closed_form"``.
        executor: ``"process"`` (a local process pool over the available cores),
            ``"serial"`` (this process), or any ``concurrent.futures.Executor``
            (e.g. ``dask.distributed.Client(...).get_executor()``).
        progress: progress bar; ``None`` shows it only on a terminal.

    Returns:
        A labelled data set: ``value`` and ``pct_of_wb`` over (trajectory,
        stop_ratio, balancing, index, T_vert, T_n); ``threshold``,
        ``threshold_count`` and ``resonance`` (percentage points of WB, spring
        minus EB at T_n = T_vert) over (trajectory, stop_ratio, spring, index,
        T_vert); the robot parameters and package version in ``attrs``.
    """
    from . import __version__

    p = params if params is not None else RobotParams()
    tn = np.asarray(T_n, dtype=float)
    tv = np.asarray(T_vert, dtype=float)
    for name, grid in (("T_n", tn), ("T_vert", tv)):
        if grid.ndim != 1 or len(grid) < 2 or np.any(~np.isfinite(grid)) or np.any(grid <= 0):
            raise ParameterError(f"{name} must be at least two finite periods > 0 s, got {grid!r}")
        if np.any(np.diff(grid) <= 0):
            raise ParameterError(f"{name} must be increasing, got {grid!r}")
    for tr in trajectories:
        if tr not in TRAJECTORIES:
            raise ParameterError(f"trajectory must be one of {TRAJECTORIES}, got {tr!r}")
    jobs = [(tr, float(sr), float(t)) for tr in trajectories for sr in stop_ratios for t in tv]
    jobs.sort(key=lambda j: -(j[2] * (1 + j[1]) * (12 if j[0] == "R" else 2)))  # longest first

    own_pool = executor == "process"
    pool: Executor | None
    if executor == "serial":
        pool = None
    elif own_pool:
        pool = ProcessPoolExecutor(max_workers=os.cpu_count() or 1)
    else:
        pool = executor  # type: ignore[assignment]
    results = []
    bar = tqdm(
        total=len(jobs),
        desc="rr4rr sweep",
        unit="map cell",
        disable=None if progress is None else not progress,
    )
    try:
        if pool is None:
            for job in jobs:
                results.append(_task(p, *job, tn, dt, method))
                bar.update()
        else:
            futures = [pool.submit(_task, p, *job, tn, dt, method) for job in jobs]
            for future in as_completed(futures):
                results.append(future.result())
                bar.update()
    finally:
        bar.close()
        if own_pool and pool is not None:
            pool.shutdown()
    return _assemble(
        results, p, list(trajectories), [float(s) for s in stop_ratios], tv, tn, dt, method, __version__
    )


def _assemble(
    results: list[dict[str, Any]],
    params: RobotParams,
    trajectories: list[str],
    stop_ratios: list[float],
    tv: np.ndarray,
    tn: np.ndarray,
    dt: float,
    method: str,
    version: str,
) -> xr.Dataset:
    shape = (len(trajectories), len(stop_ratios))
    value = np.empty((*shape, len(BALANCING), len(INDEXES), len(tv), len(tn)))
    threshold = np.empty((*shape, len(SPRINGS), len(INDEXES), len(tv)))
    count = np.empty_like(threshold, dtype=int)
    resonance = np.empty_like(threshold)
    samples = np.empty((*shape, len(tv)), dtype=int)
    for r in results:
        a, b = trajectories.index(r["trajectory"]), stop_ratios.index(r["stop_ratio"])
        c = int(np.argmin(np.abs(tv - r["T_vert"])))
        value[a, b, :, :, c] = r["value"]
        threshold[a, b, :, :, c] = r["threshold"]
        count[a, b, :, :, c] = r["threshold_count"]
        resonance[a, b, :, :, c] = r["resonance"]
        samples[a, b, c] = r["samples"]
    wb = value[:, :, :1, :, :, :1]
    coords = {
        "trajectory": trajectories,
        "stop_ratio": stop_ratios,
        "balancing": list(BALANCING),
        "spring": list(SPRINGS),
        "index": list(INDEXES),
        "T_vert": tv,
        "T_n": tn,
    }
    main = ("trajectory", "stop_ratio", "balancing", "index", "T_vert", "T_n")
    side = ("trajectory", "stop_ratio", "spring", "index", "T_vert")
    ds = xr.Dataset(
        {
            "value": (main, value, {"long_name": "index value", "units": "ICE: N^2 m^2 s; tau3max: N m"}),
            "pct_of_wb": (
                main,
                100.0 * value / wb,
                {"long_name": "index as a percentage of WB", "units": "%"},
            ),
            "threshold": (side, threshold, {"long_name": "T_n where the spring equals EB", "units": "s"}),
            "threshold_count": (side, count, {"long_name": "number of thresholds found on the T_n range"}),
            "resonance": (side, resonance, {"long_name": "spring - EB at T_n = T_vert", "units": "% of WB"}),
            "samples": (("trajectory", "stop_ratio", "T_vert"), samples, {"long_name": "trajectory samples"}),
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


def save(ds: xr.Dataset, path: str | Path) -> Path:
    """Write a sweep to NetCDF (``.nc``) [path]; readable by any NetCDF tool."""
    path = Path(path)
    ds.to_netcdf(path, engine="scipy")
    return path


def load(path: str | Path) -> xr.Dataset:
    """Read a sweep written by :func:`save`."""
    with xr.open_dataset(Path(path), engine="scipy") as ds:
        return ds.load()


def robot_params(ds: xr.Dataset) -> RobotParams:
    """The robot parameters a sweep was computed with."""
    return RobotParams.from_dict(json.loads(ds.attrs["robot_params"]))


def grid_from_step(step: float, low: float = 0.4, high: float = 2.2) -> np.ndarray:
    """A grid ``low, low + step, ..., high`` [s] (the ends included)."""
    if not (math.isfinite(step) and step > 0):
        raise ParameterError(f"step must be > 0 s, got {step!r}")
    n = int(round((high - low) / step))
    return np.round(np.linspace(low, high, n + 1), 12)
