r"""The fused sampling kernel of :func:`~rr4rr_pin.tasks.trajectories.sample`: Eqs. (2) and (3) in one pass.

The reference path samples the cycloidal law of every move, then calls
:func:`~rr4rr_pin.robot.kinematics.ik`, twice
:func:`~rr4rr_pin.robot.kinematics.solve_jacobian` and
:func:`~rr4rr_pin.robot.kinematics.jacobian_derivative`, which recompute the
same sines and cosines and build an (N, 4, 4) array. The fused path is the
same computation with three savings:

* the law of a move depends on its time grid only, so :func:`profile` runs
  once per distinct grid (the moves of tasks S and R share one) and every
  sample reads its row;
* the angles of Eq. (2) are the reference's (the same ``arcsin``, ``cos`` and
  ``arctan2`` on the same arguments, so ``theta`` is the reference's bit for bit), and
  the sines and cosines of the Jacobian follow from the IK's own quantities:
  with :math:`\phi = \operatorname{atan2}(y, x)` and
  :math:`\beta = \operatorname{atan2}(\rho s_2, l_1 + \rho c_2)`, :math:`\rho = l_3 c_3`,

  .. math::

      \cos\theta_1 = \frac{x (l_1 + \rho c_2) + y \rho s_2}{r R},\quad
      \sin\theta_1 = \frac{y (l_1 + \rho c_2) - x \rho s_2}{r R},\quad
      \sin\theta_3 = \frac{l_0 - l_5 - z}{l_3},

  with :math:`r^2 = x^2 + y^2`, :math:`R^2 = (l_1 + \rho c_2)^2 + (\rho s_2)^2`, and
  :math:`\theta_1 + \theta_2` by the addition formulas; they differ from
  ``sin``/``cos`` of the rounded angles by a few ulps;
* :math:`\dot\theta = J^{-1}\dot x` and
  :math:`\ddot\theta = J^{-1}(\ddot x - \dot J\dot\theta)` (Eq. 3) are solved in
  closed form with these sines and cosines (:func:`solve_terms`,
  :func:`jdot_terms`), with no (N, 4, 4) temporary.

The arithmetic stages are :func:`cartesian_stage`, :func:`elbow_stage` and
:func:`joints_stage`, run on chunks of :data:`CHUNK` samples; between them numpy
evaluates the transcendental functions (the reference's calls: ``arcsin``,
``cos``, ``arctan2``) into buffers reused from chunk to chunk. With numba
(:mod:`rr4rr_pin.jit`) the stages are compiled loops
(``tasks/_compiled_sampling.py``, the terms compiled as they are written here).
A stage that meets a sample the reference would refuse or warn about (out of
reach, at the singularity, beyond a joint limit, not finite) returns ``False``,
:func:`joint_motion` returns ``None`` and
:func:`~rr4rr_pin.tasks.trajectories.sample` runs the reference path, which
raises or warns with its own message. ``tests/test_sampling.py`` checks both
paths against the reference to 1e-12 relative (``x``, ``xd``, ``xdd`` and
``theta`` bit for bit).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ..jit import kernel
from ..robot.kinematics import BOUNDARY_SLACK, LIMIT_TOL, SINGULAR_SIN
from ..robot.params import RobotParams

_MODULE = "rr4rr_pin.tasks._compiled_sampling"
_EZ = np.array([0.0, 0.0, 1.0, 0.0])
#: Samples per chunk of the stages (their intermediates, 8 x 8 bytes per sample, stay in cache).
CHUNK = 4096

Profile = tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]
Motion = tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]


def profile(s: np.ndarray, period: np.ndarray, moving: np.ndarray) -> Profile:
    r"""The laws ``u, w`` of the module :mod:`~rr4rr_pin.tasks.trajectories` and their time derivatives.

    .. math::

        u = \tfrac12(1 - \cos\pi s),\quad w = \tfrac12(1 - \cos 2\pi s),\quad s = \tau / T

    Args:
        s: normalised time in the move [-], 1 during its stop, (N,).
        period: the move's duration ``T`` [s], (N,).
        moving: whether the sample is inside the move (the rates vanish in a stop), (N,).

    Returns:
        ``(u, ud, udd, w, wd, wdd)`` [-, 1/s, 1/s^2, -, 1/s, 1/s^2], each (N,).
    """
    pi = math.pi
    u = 0.5 * (1 - np.cos(pi * s))
    ud = np.where(moving, 0.5 * pi / period * np.sin(pi * s), 0.0)
    udd = np.where(moving, 0.5 * (pi / period) ** 2 * np.cos(pi * s), 0.0)
    w = 0.5 * (1 - np.cos(2 * pi * s))
    wd = np.where(moving, pi / period * np.sin(2 * pi * s), 0.0)
    wdd = np.where(moving, 2 * (pi / period) ** 2 * np.cos(2 * pi * s), 0.0)
    return u, ud, udd, w, wd, wdd


def cartesian(
    a: np.ndarray, delta: np.ndarray, rise: np.ndarray, law: Profile
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``x, xd, xdd`` (N, 4) of moves from ``a`` by ``delta`` (N, 4) rising by ``rise`` (N,) [m, rad].

    ``x = a + delta u + rise w e_z`` (module :mod:`~rr4rr_pin.tasks.trajectories`), ``law`` from
    :func:`profile`.
    """
    u, ud, udd, w, wd, wdd = law
    x = a + delta * u[:, None] + (rise * w)[:, None] * _EZ
    xd = delta * ud[:, None] + (rise * wd)[:, None] * _EZ
    xdd = delta * udd[:, None] + (rise * wdd)[:, None] * _EZ
    return x, xd, xdd


def angle_terms(px: Any, py: Any, xb: Any, yb: Any, c2: Any, s2: Any) -> tuple[Any, Any, Any, Any]:
    """``cos, sin`` of ``theta1`` and of ``theta1 + theta2`` from the IK's quantities (module docstring).

    Plain arithmetic on scalars or arrays alike (the compiled kernel runs it on one sample).

    Args:
        px: x of E [m].
        py: y of E [m].
        xb: ``l1 + rho c2`` [m].
        yb: ``rho s2`` [m].
        c2: cos(theta2) [-].
        s2: sin(theta2) [-].

    Returns:
        ``(c1, s1, c12, s12)`` [-].
    """
    inv = 1.0 / np.sqrt((px * px + py * py) * (xb * xb + yb * yb))
    c1 = (px * xb + py * yb) * inv
    s1 = (py * xb - px * yb) * inv
    return c1, s1, c1 * c2 - s1 * s2, s1 * c2 + c1 * s2


def inverse_terms(
    l1: float, l3: float, c1: Any, s1: Any, c12: Any, s12: Any, s2: Any, s3: Any, c3: Any
) -> tuple[Any, ...]:
    """The closed-form inverse of the Jacobian of Eq. (3), as in ``solve_jacobian``.

    The J3 row decouples (``zd = -l3 c3 v3``), the planar 2x2 block has the
    determinant ``l1 l3 c3 s2`` and ``v4 = thetad - v1 - v2``. Plain arithmetic on
    scalars or arrays alike (the compiled kernel runs it on one sample).

    Args:
        l1: length of L1 [m].
        l3: length of the bars [m].
        c1: cos(theta1) [-].
        s1: sin(theta1) [-].
        c12: cos(theta1 + theta2) [-].
        s12: sin(theta1 + theta2) [-].
        s2: sin(theta2) [-].
        s3: sin(theta3) [-].
        c3: cos(theta3) [-].

    Returns:
        ``(k3, kx, ky, a11, a12, a21, a22)`` for :func:`solve_terms` [1/m, m, m, 1/m ...].
    """
    rho = l3 * c3
    inv = 1.0 / (l1 * rho * s2)
    j11, j12 = -l1 * s1 - rho * s12, -rho * s12
    j21, j22 = l1 * c1 + rho * c12, rho * c12
    return -1.0 / rho, l3 * s3 * c12, l3 * s3 * s12, j22 * inv, -j12 * inv, -j21 * inv, j11 * inv


def solve_terms(inverse: tuple[Any, ...], b: tuple[Any, ...]) -> tuple[Any, Any, Any, Any]:
    """Solve ``J v = b`` (Eq. 3) with :func:`inverse_terms`.

    Args:
        inverse: :func:`inverse_terms`.
        b: the right-hand side ``(bx, by, bz, btheta)`` [m/s, m/s, m/s, rad/s] (or per second squared).

    Returns:
        ``(v1, v2, v3, v4)`` [rad/s] (or [rad/s^2]).
    """
    k3, kx, ky, a11, a12, a21, a22 = inverse
    v3 = k3 * b[2]
    rx = b[0] + kx * v3  # move the J3 column to the right-hand side
    ry = b[1] + ky * v3
    v1 = a11 * rx + a12 * ry
    v2 = a21 * rx + a22 * ry
    return v1, v2, v3, b[3] - v1 - v2


def jdot_terms(
    l1: float, l3: float, c1: Any, s1: Any, c12: Any, s12: Any, s3: Any, c3: Any, d1: Any, d2: Any, d3: Any
) -> tuple[Any, Any, Any]:
    """``dJ/dt theta_d`` of :func:`~rr4rr_pin.robot.kinematics.jacobian_derivative` (its last row is 0).

    Args:
        l1: length of L1 [m].
        l3: length of the bars [m].
        c1: cos(theta1) [-].
        s1: sin(theta1) [-].
        c12: cos(theta1 + theta2) [-].
        s12: sin(theta1 + theta2) [-].
        s3: sin(theta3) [-].
        c3: cos(theta3) [-].
        d1: theta1_d [rad/s].
        d2: theta2_d [rad/s].
        d3: theta3_d [rad/s].

    Returns:
        The x, y and z components [m/s^2].
    """
    d12 = d1 + d2
    common_x = -l3 * (-s3 * d3 * s12 + c3 * c12 * d12)
    common_y = l3 * (-s3 * d3 * c12 - c3 * s12 * d12)
    jx = (-l1 * c1 * d1 + common_x) * d1 + common_x * d2 + -l3 * (c3 * d3 * c12 - s3 * s12 * d12) * d3
    jy = (-l1 * s1 * d1 + common_y) * d1 + common_y * d2 + -l3 * (c3 * d3 * s12 + s3 * c12 * d12) * d3
    return jx, jy, l3 * s3 * d3 * d3


def wrap_terms(t1: Any, t2: Any, orient: Any, lo: float, hi: float) -> tuple[Any, Any]:
    """``theta1`` into ``[-pi, pi)``, ``theta4 = theta - theta1 - theta2`` by whole turns into ``[lo, hi]``.

    :func:`~rr4rr_pin.robot.kinematics.ik`'s wrapping, on scalars or arrays [rad].
    """
    t1 = (t1 + np.pi) % (2.0 * np.pi) - np.pi
    angle = orient - t1 - t2
    turns = np.ceil((lo - angle) / (2.0 * np.pi))
    shifted = angle + 2.0 * np.pi * np.maximum(turns, 0.0)
    turns_down = np.ceil((shifted - hi) / (2.0 * np.pi))
    return t1, shifted - 2.0 * np.pi * np.maximum(turns_down, 0.0)


def sample_rows(segments: np.ndarray, use_numba: bool | None = None) -> tuple[np.ndarray, np.ndarray]:
    """The row of the law and the row of the heights of every sample, from a table of segments.

    Args:
        segments: one row ``(samples, law row, height row, moving)`` per segment (S, 4); a moving
            segment reads consecutive rows from its first, a stop its one row throughout.
        use_numba: as in :func:`joint_motion`.

    Returns:
        ``(rows, heights)``, each (N,).
    """
    compiled = kernel(_MODULE, "rows", use_numba)
    if compiled is not None:
        return compiled(np.ascontiguousarray(segments, dtype=np.int64))  # type: ignore[no-any-return]
    n, law, height, step = segments.T
    local = (np.arange(n.sum()) - np.repeat(np.cumsum(n) - n, n)) * np.repeat(step, n)
    return np.repeat(law, n) + local, np.repeat(height, n) + local


def _constants(params: RobotParams, elbow: int) -> np.ndarray:
    """``[l1, l3, l1^2, l0 - l5, elbow, lo_1, hi_1, ..., lo_4, hi_4]`` for the stages (13,)."""
    ranges = [bound for pair in params.joint_ranges for bound in pair]
    return np.array([params.l1, params.l3, params.l1**2, params.l0 - params.l5, float(elbow), *ranges])


def joint_motion(
    params: RobotParams,
    start: np.ndarray,
    delta: np.ndarray,
    rise: np.ndarray,
    law: Profile,
    rows: np.ndarray,
    phase: np.ndarray,
    heights: tuple[np.ndarray, np.ndarray, np.ndarray],
    elbow: int,
    use_numba: bool | None = None,
) -> Motion | None:
    """``x, xd, xdd, theta, theta_d, theta_dd`` (N, 4) of sampled moves, ``None`` to run the reference.

    ``theta3`` depends on the height only: it is computed once per distinct
    height (``heights``, the samples of tasks S and R share them) and read by
    every sample. The other stages run on chunks of :data:`CHUNK` samples, their
    intermediates in buffers reused from chunk to chunk (in cache, no fresh
    pages per task).

    Args:
        params: robot parameters.
        start: each move's start ``[x, y, z, theta]`` [m, m, m, rad], (K, 4).
        delta: each move's end minus its start, (K, 4).
        rise: each move's rise [m], (K,).
        law: :func:`profile` on the distinct time grids, each (R,).
        rows: the row of ``law`` of each sample, (N,).
        phase: the move of each sample, (N,).
        heights: the distinct heights, as the row of ``law`` and the move of each (H,), and the height
            of each sample (N,).
        elbow: IK branch, +1 or -1 (Eq. 2).
        use_numba: the compiled stages (``True``), numpy (``False``) or either (``None``, see
            :func:`rr4rr_pin.jit.kernel`).

    Returns:
        The motion, or ``None`` if a sample is out of reach, at the singularity, beyond a joint limit or
        not finite (the reference path then raises or warns).

    Raises:
        ImportError: ``use_numba=True`` without numba.
    """
    c = _constants(params, elbow)
    table = np.ascontiguousarray(np.stack(law, axis=1))  # (R, 6): the law of a sample in one cache line
    start, delta, rise = (np.ascontiguousarray(a, dtype=float) for a in (start, delta, rise))
    rows, phase = np.ascontiguousarray(rows, dtype=np.int64), np.ascontiguousarray(phase, dtype=np.int64)
    at_law, at_move, height = (np.ascontiguousarray(a, dtype=np.int64) for a in heights)
    z = start[at_move, 2] + delta[at_move, 2] * law[0][at_law] + rise[at_move] * law[3][at_law]
    s3 = (c[3] - z) / c[1]  # Eq. (2), as ik computes it from each sample's z
    if np.any(np.abs(s3) - 1.0 > BOUNDARY_SLACK):
        return None
    s3 = np.clip(s3, -1.0, 1.0)
    t3 = np.arcsin(s3)
    c3 = np.cos(t3)
    stage_cartesian = kernel(_MODULE, "cartesian", use_numba) or cartesian_stage
    stage_elbow = kernel(_MODULE, "elbow", use_numba) or elbow_stage
    stage_joints = kernel(_MODULE, "joints", use_numba) or joints_stage
    n = len(rows)
    motion = tuple(np.empty((n, 4)) for _ in range(6))
    buffers = np.empty((8, min(n, CHUNK)))
    for lo in range(0, n, CHUNK):
        hi = min(lo + CHUNK, n)
        x, xd, xdd, theta, theta_d, theta_dd = (a[lo:hi] for a in motion)
        at = height[lo:hi]
        c2, s2, yb, xb, t1, t2, phi, beta = buffers[:, : hi - lo]
        if not stage_cartesian(c, start, delta, rise, table, rows[lo:hi], phase[lo:hi], x, xd, xdd):
            return None
        if not stage_elbow(c, x, at, c3, c2, s2, yb, xb):
            return None
        np.arctan2(s2, c2, out=t2)
        np.subtract(np.arctan2(x[:, 1], x[:, 0], out=phi), np.arctan2(yb, xb, out=beta), out=t1)
        if not stage_joints(c, x, xd, xdd, at, s3, t3, c3, c2, s2, yb, xb, t1, t2, theta, theta_d, theta_dd):
            return None
    return motion  # type: ignore[return-value]


def cartesian_stage(
    c: np.ndarray,
    start: np.ndarray,
    delta: np.ndarray,
    rise: np.ndarray,
    table: np.ndarray,
    rows: np.ndarray,
    phase: np.ndarray,
    x: np.ndarray,
    xd: np.ndarray,
    xdd: np.ndarray,
) -> bool:
    """Into ``x, xd, xdd`` (:func:`cartesian`); whether they are finite."""
    law: Profile = tuple(column[rows] for column in table.T)  # type: ignore[assignment]
    x[...], xd[...], xdd[...] = cartesian(start[phase], delta[phase], rise[phase], law)
    return bool(np.all(np.isfinite(x)) and np.all(np.isfinite(xd)) and np.all(np.isfinite(xdd)))


def elbow_stage(
    c: np.ndarray,
    x: np.ndarray,
    at: np.ndarray,
    c3: np.ndarray,
    c2: np.ndarray,
    s2: np.ndarray,
    yb: np.ndarray,
    xb: np.ndarray,
) -> bool:
    """Into ``c2, s2``: ``cos, sin`` of ``theta2``, and the legs ``yb = rho s2, xb = l1 + rho c2`` (Eq. 2).

    ``c3`` is read at each sample's height ``at``; returns whether the point is in reach, off the singularity.
    """
    l1, rho, elbow = c[0], c[1] * c3[at], c[4]
    c2[...] = (x[:, 0] ** 2 + x[:, 1] ** 2 - c[2] - rho**2) / (2.0 * l1 * rho)
    ok = not np.any(np.abs(c2) > 1.0 + BOUNDARY_SLACK)
    np.clip(c2, -1.0, 1.0, out=c2)
    s2[...] = elbow * np.sqrt(1.0 - c2**2)
    yb[...], xb[...] = rho * s2, l1 + rho * c2
    return ok and not np.any(np.abs(s2) < SINGULAR_SIN)


def joints_stage(
    c: np.ndarray,
    x: np.ndarray,
    xd: np.ndarray,
    xdd: np.ndarray,
    at: np.ndarray,
    s3: np.ndarray,
    t3: np.ndarray,
    c3: np.ndarray,
    c2: np.ndarray,
    s2: np.ndarray,
    yb: np.ndarray,
    xb: np.ndarray,
    t1: np.ndarray,
    t2: np.ndarray,
    theta: np.ndarray,
    theta_d: np.ndarray,
    theta_dd: np.ndarray,
) -> bool:
    """Into ``theta`` (wrapped), ``theta_d``, ``theta_dd`` (Eq. 3); whether finite and in the joint limits.

    ``s3, t3, c3`` are read at each sample's height ``at``.
    """
    l1, l3 = c[0], c[1]
    s3, t3, c3 = s3[at], t3[at], c3[at]
    q1, q4 = wrap_terms(t1, t2, x[:, 3], c[11], c[12])
    theta[:, 0], theta[:, 1], theta[:, 2], theta[:, 3] = q1, t2, t3, q4
    limits = c[5:].reshape(4, 2)
    ok = not np.any(np.maximum(limits[:, 0] - theta, theta - limits[:, 1]) > LIMIT_TOL)
    c1, s1, c12, s12 = angle_terms(x[:, 0], x[:, 1], xb, yb, c2, s2)
    inverse = inverse_terms(l1, l3, c1, s1, c12, s12, s2, s3, c3)
    d1, d2, d3, d4 = solve_terms(inverse, tuple(xd.T))
    theta_d[:, 0], theta_d[:, 1], theta_d[:, 2], theta_d[:, 3] = d1, d2, d3, d4
    jx, jy, jz = jdot_terms(l1, l3, c1, s1, c12, s12, s3, c3, d1, d2, d3)
    rhs = (xdd[:, 0] - jx, xdd[:, 1] - jy, xdd[:, 2] - jz, xdd[:, 3])
    theta_dd[:, 0], theta_dd[:, 1], theta_dd[:, 2], theta_dd[:, 3] = solve_terms(inverse, rhs)
    return ok and bool(np.all(np.isfinite(theta_d)) and np.all(np.isfinite(theta_dd)))
