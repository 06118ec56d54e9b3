r"""Index kernels for K candidate crank torques given as a basis product, in O(N + K) memory.

A balancing device adds to the WB crank torque an elastic moment that is a
fixed basis of time series times the device's coefficients
(:meth:`~rr4rr_pin.balancing.base.Balancing.moment_basis`), so K candidates are

.. math::

    \tau_3^{(k)}(t_i) = \tau_3^{WB}(t_i) + \sum_j B_{ij} c_{jk}.

:func:`crank_columns` gives both indexes of every candidate in one pass:
:func:`~rr4rr_pin.tasks.indexes.ice_integral` (Eq. 48: trapezoids, jumps,
the sign-change correction) and the peak :math:`\max_i |\tau_3^{(k)}|`,
without the N x K matrix of torques (:func:`ice_columns` and
:func:`peak_columns` give one each). With numba (see :mod:`rr4rr_pin.jit`)
the kernels are compiled loops over the samples with the candidates in a
vector loop inside. The numpy path runs the reference on chunks of at most
:data:`CHUNK` candidate columns. ``tests/test_kernels.py`` checks both paths
against the reference to 1e-12 relative.
"""

from __future__ import annotations

import weakref

import numpy as np

from ..jit import kernel
from .indexes import ice_integral

_MODULE = "rr4rr_pin.tasks._compiled"
#: Largest number of samples x candidates the numpy path holds at once (about 8 MB per temporary).
CHUNK = 1 << 20
#: From this many candidates :class:`CrankColumns` computes both indexes in one pass and keeps
#: them for the other metric; fewer (a root search's single period) get only the index asked for.
SHARED_MIN = 4


def _chunks(n: int, k: int) -> list[slice]:
    width = max(1, CHUNK // max(n, 1))
    return [slice(s, min(s + width, k)) for s in range(0, k, width)]


def _candidates(tau3_wb: np.ndarray, basis: np.ndarray, coefficients: np.ndarray) -> np.ndarray:
    """``tau3_wb + basis @ coefficients`` (N, K) written out (no BLAS: the same bits on any thread count)."""
    moment = np.zeros((len(tau3_wb), coefficients.shape[1]))
    for j in range(basis.shape[1]):
        moment += basis[:, j : j + 1] * coefficients[j]
    return tau3_wb[:, None] + moment


def _prepare(
    t: np.ndarray, tau3_wb: np.ndarray, basis: np.ndarray, coefficients: np.ndarray
) -> tuple[np.ndarray, ...]:
    return (
        np.ascontiguousarray(t, dtype=float),
        np.ascontiguousarray(tau3_wb, dtype=float),
        np.ascontiguousarray(basis, dtype=float),
        np.ascontiguousarray(coefficients, dtype=float),
    )


def crank_columns(
    t: np.ndarray,
    tau3_wb: np.ndarray,
    theta_d3: np.ndarray,
    basis: np.ndarray,
    coefficients: np.ndarray,
    use_numba: bool | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """ICE [N^2 m^2 s] (:func:`ice_integral`) and peak [N m] of each candidate crank torque, (K,) each.

    Args:
        t: sample times [s], (N,); an instant may appear twice (a jump).
        tau3_wb: crank torque without balancing [N m], (N,).
        theta_d3: crank velocity [rad/s], (N,).
        basis: the elastic moment's basis [N m per coefficient unit], (N, m).
        coefficients: one column of coefficients per candidate, (m, K).
        use_numba: force the compiled (``True``) or numpy (``False``) path; ``None`` picks
            (see :func:`rr4rr_pin.jit.kernel`).

    Raises:
        ImportError: ``use_numba=True`` without numba.
    """
    t, tau3_wb, basis, coefficients = _prepare(t, tau3_wb, basis, coefficients)
    thd = np.ascontiguousarray(theta_d3, dtype=float)
    compiled = kernel(_MODULE, "crank", use_numba)
    if compiled is not None:
        ice, peak = compiled(t, tau3_wb, thd, basis, coefficients)
        return np.asarray(ice), np.asarray(peak)
    k = coefficients.shape[1]
    ice, peak = np.empty(k), np.empty(k)
    for s in _chunks(len(t), k):
        tau3 = _candidates(tau3_wb, basis, coefficients[:, s])
        ice[s] = ice_integral(t, tau3, thd[:, None])
        peak[s] = np.maximum(tau3.max(axis=0), -tau3.min(axis=0))
    return ice, peak


def ice_columns(
    t: np.ndarray,
    tau3_wb: np.ndarray,
    theta_d3: np.ndarray,
    basis: np.ndarray,
    coefficients: np.ndarray,
    use_numba: bool | None = None,
) -> np.ndarray:
    """The ICE integral of each candidate crank torque (K,) [N^2 m^2 s]; as :func:`crank_columns`."""
    t, tau3_wb, basis, coefficients = _prepare(t, tau3_wb, basis, coefficients)
    thd = np.ascontiguousarray(theta_d3, dtype=float)
    compiled = kernel(_MODULE, "ice", use_numba)
    if compiled is not None:
        return np.asarray(compiled(t, tau3_wb, thd, basis, coefficients))
    k = coefficients.shape[1]
    out = np.empty(k)
    for s in _chunks(len(t), k):
        out[s] = ice_integral(t, _candidates(tau3_wb, basis, coefficients[:, s]), thd[:, None])
    return out


def peak_columns(
    tau3_wb: np.ndarray, basis: np.ndarray, coefficients: np.ndarray, use_numba: bool | None = None
) -> np.ndarray:
    """``max_i |tau3^(k)(t_i)|`` of each candidate (K,) [N m]; arguments as :func:`ice_columns`."""
    _, tau3_wb, basis, coefficients = _prepare(np.zeros(0), tau3_wb, basis, coefficients)
    compiled = kernel(_MODULE, "peak", use_numba)
    if compiled is not None:
        return np.asarray(compiled(tau3_wb, basis, coefficients))
    k = coefficients.shape[1]
    out = np.empty(k)
    for s in _chunks(len(tau3_wb), k):
        tau3 = _candidates(tau3_wb, basis, coefficients[:, s])
        out[s] = np.maximum(tau3.max(axis=0), -tau3.min(axis=0))
    return out


class CrankColumns:
    """One task's crank: :func:`crank_columns` of the candidates last asked for, kept for the next metric.

    The ICE and tau3,max metrics of a task share one (:func:`crank_of`): asked
    for an equal basis and equal coefficients (compared by value: O(N m) against
    the pass's O(N m K)), the second metric reads what the first computed, so a
    map cell has both indexes of its candidates from one pass over the samples.
    Each call returns new arrays: nothing a caller does to them reaches the memo.

    Args:
        t: sample times [s], (N,), as :func:`crank_columns`.
        tau3_wb: crank torque without balancing [N m], (N,).
        theta_d3: crank velocity [rad/s], (N,).
    """

    def __init__(self, t: np.ndarray, tau3_wb: np.ndarray, theta_d3: np.ndarray):
        self.t = np.array(t, dtype=float)
        self.tau3_wb = np.array(tau3_wb, dtype=float)
        self.theta_d3 = np.array(theta_d3, dtype=float)
        self._last: tuple[np.ndarray, np.ndarray, tuple[np.ndarray, np.ndarray]] | None = None

    def holds(self, t: np.ndarray, tau3_wb: np.ndarray, theta_d3: np.ndarray) -> bool:
        """Whether this is the crank of these samples (equal values, not only the same arrays)."""
        return all(
            np.shape(a) == b.shape and np.array_equal(a, b)
            for a, b in ((t, self.t), (tau3_wb, self.tau3_wb), (theta_d3, self.theta_d3))
        )

    def __call__(self, basis: np.ndarray, coefficients: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``(ice, peak)`` (K,) each of ``tau3_wb + basis @ coefficients``."""
        last = self._last
        if (
            last is None
            or np.shape(basis) != last[0].shape
            or not np.array_equal(basis, last[0])
            or not np.array_equal(coefficients, last[1])
        ):
            result = crank_columns(self.t, self.tau3_wb, self.theta_d3, basis, coefficients)
            last = self._last = (np.array(basis, dtype=float), np.array(coefficients, dtype=float), result)
        return last[2][0].copy(), last[2][1].copy()

    def ice(self, basis: np.ndarray, coefficients: np.ndarray) -> np.ndarray:
        """ICE (K,): from the shared pass for many candidates, alone for a few (a root search's one)."""
        if np.shape(coefficients)[1] >= SHARED_MIN:
            return self(basis, coefficients)[0]
        return ice_columns(self.t, self.tau3_wb, self.theta_d3, basis, coefficients)

    def peak(self, basis: np.ndarray, coefficients: np.ndarray) -> np.ndarray:
        """tau3,max (K,), as :meth:`ice`."""
        if np.shape(coefficients)[1] >= SHARED_MIN:
            return self(basis, coefficients)[1]
        return peak_columns(self.tau3_wb, basis, coefficients)


_CRANKS: weakref.WeakValueDictionary[int, CrankColumns] = weakref.WeakValueDictionary()


def crank_of(t: np.ndarray, tau: np.ndarray, theta_d: np.ndarray) -> CrankColumns:
    """The :class:`CrankColumns` of a task (``tau``, ``theta_d`` (N, 4)), shared by the metrics asking.

    Looked up by the identity of ``tau`` and kept only while a metric's state holds it; an entry is
    reused only if it holds the same samples (:meth:`CrankColumns.holds`), so new or changed arrays
    get a new one.
    """
    tau3, speed = np.asarray(tau)[:, 2], np.asarray(theta_d)[:, 2]
    found = _CRANKS.get(id(tau))
    if found is None or not found.holds(t, tau3, speed):
        found = CrankColumns(t, tau3, speed)
        _CRANKS[id(tau)] = found
    return found
