r"""A motion of the actuated joints of any closed chain: samples, or waypoints with a motion law.

A :class:`ChainMotion` holds the time ``t`` (N,) [s] and the actuated
positions, velocities and accelerations (N, na) [rad or m, per s, per s^2] of
a chain (:class:`~rr4rr_pin.chain.ClosedChain`, in the order of its
``description.actuated``), with a weight in a mix of motions. An instant may
appear twice (a jump of the acceleration between two segments), as in the
tasks of the RR-4R-R; the indexes (:mod:`~rr4rr_pin.chain.indexes`) integrate
nothing over it.

:meth:`ChainMotion.from_waypoints` samples rest-to-rest segments between
waypoints of the actuated joints at given times, each with a motion law of
:data:`LAWS` on the normalized time :math:`\tau = (t - t_i)/T_i`:

.. math::

    \theta(t) = \theta_i + (\theta_{i+1} - \theta_i)\, s(\tau), \quad
    \dot\theta = \Delta\theta\, s'(\tau)/T_i, \quad \ddot\theta = \Delta\theta\, s''(\tau)/T_i^2,

with :math:`s(0) = 0`, :math:`s(1) = 1` and :math:`s'(0) = s'(1) = 0` (the
joints rest at every waypoint; a waypoint repeated at a later time is a stop).
:meth:`ChainMotion.from_csv` reads the samples from a CSV file with the
columns ``t`` and, for every actuated joint ``j``, ``j``, ``j_d`` and ``j_dd``.
"""

from __future__ import annotations

import csv
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike

from ..checks import real, text
from ..errors import ParameterError, ShapeError

#: ``s(tau) -> (s, s', s'')`` of a rest-to-rest law on tau in [0, 1] [-].
Law = Callable[[np.ndarray], tuple[np.ndarray, np.ndarray, np.ndarray]]


def cycloidal(tau: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    r"""The cycloidal law :math:`s = \tau - \sin(2\pi\tau)/(2\pi)`: rest to rest, smooth ends."""
    w = 2.0 * math.pi
    return tau - np.sin(w * tau) / w, 1.0 - np.cos(w * tau), w * np.sin(w * tau)


def harmonic(tau: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    r"""The harmonic law :math:`s = (1 - \cos\pi\tau)/2` of the paper's horizontal moves (Section 6)."""
    w = math.pi
    return 0.5 * (1.0 - np.cos(w * tau)), 0.5 * w * np.sin(w * tau), 0.5 * w * w * np.cos(w * tau)


def quintic(tau: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    r"""The quintic :math:`s = 10\tau^3 - 15\tau^4 + 6\tau^5`: rest to rest, smooth ends."""
    return (
        tau**3 * (10.0 - 15.0 * tau + 6.0 * tau**2),
        30.0 * tau**2 * (1.0 - tau) ** 2,
        60.0 * tau * (1.0 - tau) * (1.0 - 2.0 * tau),
    )


#: The motion laws of :meth:`ChainMotion.from_waypoints`, by name.
LAWS: dict[str, Law] = {"cycloidal": cycloidal, "harmonic": harmonic, "quintic": quintic}
#: Most samples of a motion built from waypoints unless the caller raises the limit.
MAX_SAMPLES = 1_000_000
#: Largest weight of a motion in a mix [-].
MAX_WEIGHT = 1e9


def law(name: str) -> Law:
    """The motion law ``name`` of :data:`LAWS`; a :class:`ParameterError` listing the valid names."""
    try:
        return LAWS[name]
    except (KeyError, TypeError):
        raise ParameterError(f"law must be one of {list(LAWS)}, got {name!r}") from None


def _samples(value: ArrayLike, name: str, n: int | None, na: int | None) -> np.ndarray:
    """``value`` as a finite float array (N, na); (N,) is one actuated joint."""
    try:
        arr = np.array(value, dtype=float)
    except (TypeError, ValueError):
        raise ShapeError(f"{name} must be an array of numbers, got {type(value).__name__}") from None
    if arr.ndim == 1:
        arr = arr[:, None]
    if arr.ndim != 2 or (n is not None and arr.shape[0] != n) or (na is not None and arr.shape[1] != na):
        want = f"({n if n is not None else 'N'}, {na if na is not None else 'na'})"
        raise ShapeError(f"{name} must be of shape {want} (or (N,) for one joint), got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ShapeError(f"{name} must be finite")
    arr.setflags(write=False)
    return arr


@dataclass(frozen=True, eq=False)
class ChainMotion:
    """A sampled motion of a chain's actuated joints, with its weight in a mix.

    Attributes:
        t: sample times [s], (N,), N >= 2, non-decreasing (an instant may appear twice: a jump).
        theta: actuated positions [rad or m], (N, na) ((N,) for one joint).
        theta_d: actuated velocities [rad/s or m/s], (N, na).
        theta_dd: actuated accelerations [rad/s^2 or m/s^2], (N, na).
        weight: the motion's weight in a mix [-], > 0 (a mix's objective is the mean weighted by
            the weights normalized to a sum of 1).
        name: a label for tables and files.
    """

    t: np.ndarray
    theta: np.ndarray
    theta_d: np.ndarray
    theta_dd: np.ndarray
    weight: float = 1.0
    name: str = ""

    def __post_init__(self) -> None:
        try:
            t = np.array(self.t, dtype=float)
        except (TypeError, ValueError):
            raise ShapeError(f"t must be an array of times [s], got {type(self.t).__name__}") from None
        if t.ndim != 1 or len(t) < 2:
            raise ShapeError(f"t must be a 1-D array of at least 2 times [s], got shape {np.shape(t)}")
        if not np.all(np.isfinite(t)):
            raise ShapeError("t must be finite")
        if np.any(np.diff(t) < 0):
            i = int(np.flatnonzero(np.diff(t) < 0)[0])
            raise ParameterError(
                f"t must not decrease: t[{i + 1}] = {float(t[i + 1])!r} s < t[{i}] = {float(t[i])!r} s"
            )
        if t[-1] <= t[0]:
            raise ParameterError(
                f"t must span a positive duration, got {float(t[0])!r} to {float(t[-1])!r} s"
            )
        t.setflags(write=False)
        object.__setattr__(self, "t", t)
        theta = _samples(self.theta, "theta", len(t), None)
        object.__setattr__(self, "theta", theta)
        for name in ("theta_d", "theta_dd"):
            object.__setattr__(self, name, _samples(getattr(self, name), name, len(t), theta.shape[1]))
        real(self.weight, "weight", 0.0, MAX_WEIGHT, low_open=True)
        object.__setattr__(self, "weight", float(self.weight))
        if not isinstance(self.name, str):
            raise ParameterError(f"name must be a string, got {self.name!r}")

    @property
    def n_actuated(self) -> int:
        """Number of actuated coordinates ``na``."""
        return int(self.theta.shape[1])

    @property
    def duration(self) -> float:
        """``t[-1] - t[0]`` [s]."""
        return float(self.t[-1] - self.t[0])

    def check(self, n_actuated: int, what: str = "the chain") -> None:
        """Raise :class:`ShapeError` unless the motion has ``n_actuated`` actuated coordinates."""
        if self.n_actuated != n_actuated:
            label = f"motion {self.name!r}" if self.name else "a motion"
            raise ShapeError(f"{label} moves {self.n_actuated} actuated joints, {what} has {n_actuated}")

    @classmethod
    def from_waypoints(
        cls,
        waypoints: ArrayLike,
        times: ArrayLike,
        law_name: str = "cycloidal",
        dt: float = 1e-3,
        weight: float = 1.0,
        name: str = "",
        max_samples: int = MAX_SAMPLES,
    ) -> ChainMotion:
        """Rest-to-rest segments through ``waypoints`` (M, na) at ``times`` (M,) [s] (module docstring).

        Each segment is sampled with a step of at most ``dt`` [s], both its ends
        included (the instant between two segments appears twice, so a law whose
        acceleration does not vanish at the ends, ``harmonic``, jumps there).

        Raises:
            ParameterError: fewer than 2 waypoints, times that do not increase, an
                unknown law, a step out of (0, 1] s or more samples than ``max_samples``.
            ShapeError: waypoints that are not (M, na), or times not (M,).
        """
        shape = law(law_name)
        points = _samples(waypoints, "waypoints", None, None)
        at = np.asarray(times, dtype=float)
        if at.shape != (len(points),):
            raise ShapeError(f"times must be of shape ({len(points)},) like the waypoints, got {at.shape}")
        if len(points) < 2:
            raise ParameterError(f"a motion needs at least 2 waypoints, got {len(points)}")
        if not np.all(np.isfinite(at)) or np.any(np.diff(at) <= 0):
            raise ParameterError(f"times must be finite and increasing [s], got {at.tolist()}")
        real(dt, "dt", 0.0, 1.0, low_open=True, unit="s")
        steps = [max(1, math.ceil(round((b - a) / dt, 9))) for a, b in zip(at[:-1], at[1:], strict=True)]
        if sum(s + 1 for s in steps) > max_samples:
            raise ParameterError(
                f"dt {dt!r} s over {at[-1] - at[0]:g} s gives {sum(s + 1 for s in steps)} samples, "
                f"more than max_samples {max_samples}"
            )
        t, q, qd, qdd = [], [], [], []
        for i, n in enumerate(steps):
            period = at[i + 1] - at[i]
            tau = np.linspace(0.0, 1.0, n + 1)
            s, s1, s2 = shape(tau)
            delta = points[i + 1] - points[i]
            t.append(at[i] + period * tau)
            q.append(points[i] + np.outer(s, delta))
            qd.append(np.outer(s1 / period, delta))
            qdd.append(np.outer(s2 / period**2, delta))
        return cls(np.concatenate(t), np.vstack(q), np.vstack(qd), np.vstack(qdd), weight, name)

    @classmethod
    def from_csv(
        cls, path: str | Path, actuated: Sequence[str], weight: float = 1.0, name: str | None = None
    ) -> ChainMotion:
        """Read a motion from a CSV file: columns ``t`` and ``j``, ``j_d``, ``j_dd`` per actuated joint ``j``.

        Args:
            path: the file (a header row, then one row per sample; other columns are ignored).
            actuated: the chain's actuated joint names, in its order.
            weight: the motion's weight in a mix [-].
            name: its label (default the file's stem).

        Raises:
            ParameterError: a missing file or column, or a cell that is not a number (the message
                names the file, the column and the row).
        """
        file = Path(path)
        if not file.is_file():
            raise ParameterError(f"motion file not found: {file}")
        for joint in actuated:
            text(joint, "actuated joint")
        with file.open(newline="") as handle:
            rows = list(csv.reader(handle))
        if not rows:
            raise ParameterError(
                f"{file}: empty motion file (a header row 't, joint, joint_d, joint_dd' needed)"
            )
        header = [h.strip() for h in rows[0]]
        wanted = ["t"] + [f"{j}{s}" for j in actuated for s in ("", "_d", "_dd")]
        missing = [w for w in wanted if w not in header]
        if missing:
            raise ParameterError(f"{file}: missing columns {missing}; the header has {header}")
        columns = {w: header.index(w) for w in wanted}
        numbered = [(r, row) for r, row in enumerate(rows[1:], start=2) if any(c.strip() for c in row)]
        if len(numbered) < 2:
            raise ParameterError(
                f"{file}: a motion needs at least 2 samples (rows after the header), got {len(numbered)}"
            )
        data = np.empty((len(numbered), len(wanted)))
        for i, (r, row) in enumerate(numbered):  # r: the row of the file (the header is row 1)
            for c, w in enumerate(wanted):
                cell = row[columns[w]].strip() if columns[w] < len(row) else ""
                try:
                    data[i, c] = float(cell)
                except ValueError:
                    raise ParameterError(f"{file}, row {r}, column {w!r}: {cell!r} is not a number") from None
                if not math.isfinite(data[i, c]):
                    raise ParameterError(f"{file}, row {r}, column {w!r}: {cell!r} is not a finite number")
        back = np.flatnonzero(np.diff(data[:, 0]) < 0)
        if len(back):
            i = int(back[0]) + 1
            raise ParameterError(
                f"{file}, row {numbered[i][0]}, column 't': {float(data[i, 0])!r} s is before the sample "
                f"above ({float(data[i - 1, 0])!r} s)"
            )
        na = len(actuated)
        pick = np.arange(na) * 3 + 1
        return cls(
            data[:, 0],
            data[:, pick],
            data[:, pick + 1],
            data[:, pick + 2],
            weight,
            file.stem if name is None else name,
        )

    def to_csv(self, path: str | Path, actuated: Sequence[str]) -> None:
        """Write the motion in the format :meth:`from_csv` reads (floats in their shortest exact form)."""
        self.check(len(actuated), f"the {len(actuated)} names")
        header = ["t"] + [f"{j}{s}" for j in actuated for s in ("", "_d", "_dd")]
        with Path(path).open("w", newline="") as handle:
            writer = csv.writer(handle)
            writer.writerow(header)
            for i in range(len(self.t)):
                row = [self.t[i]]
                for a in range(self.n_actuated):
                    row += [self.theta[i, a], self.theta_d[i, a], self.theta_dd[i, a]]
                writer.writerow([repr(float(x)) for x in row])
