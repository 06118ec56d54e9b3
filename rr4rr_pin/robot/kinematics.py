"""Closed-form position and velocity kinematics of the RR-4R-R (paper Section 2).

Internal coordinates ``theta = [theta1, theta2, theta3, theta4]`` [rad];
external coordinates ``x = [x, y, z, theta]`` ([m, m, m, rad]) of the
end-effector point E and its rotation about the vertical.

All functions take one sample (shape (4,)) or N samples (shape (N, 4)) and
return the same layout. :class:`rr4rr_pin.Robot` checks them against
Pinocchio's frame placements and frame Jacobians.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
from numpy.typing import ArrayLike

from ..checks import expects
from ..errors import JointLimitError, ParameterError, UnreachableError
from ..samples import as_samples, unbatch
from .params import RobotParams

#: |sin(theta2)| below which the arm counts as extended (singular, Eq. 3).
SINGULAR_SIN = 1e-6
#: Rounding slack [-] on cos(theta2) and sin(theta3) at the workspace boundary.
BOUNDARY_SLACK = 1e-12
#: Slack [rad] allowed beyond a joint limit by :func:`check_joint_limits`.
LIMIT_TOL = 1e-12


class NearSingularWarning(UserWarning):
    """IK was asked for a point where the arm is (nearly) extended, theta2 ~ 0."""


@expects(params=RobotParams)
def fk(params: RobotParams, theta: ArrayLike) -> np.ndarray:
    r"""Direct position analysis, Eq. (1).

    .. math::

        x = l_1 c_1 + l_3 c_3 c_{12},\; y = l_1 s_1 + l_3 c_3 s_{12},\;
        z = l_0 - l_3 s_3 - l_5,\; \theta = \theta_1 + \theta_2 + \theta_4

    Args:
        params: robot parameters.
        theta: joint angles [rad], shape (4,) or (N, 4).

    Returns:
        ``[x, y, z, theta]`` [m, m, m, rad], same shape as ``theta``.

    """
    q, single = as_samples(theta, "theta")
    t1, t2, t3, t4 = q.T
    rho = params.l3 * np.cos(t3)
    out = np.column_stack(
        (
            params.l1 * np.cos(t1) + rho * np.cos(t1 + t2),
            params.l1 * np.sin(t1) + rho * np.sin(t1 + t2),
            params.l0 - params.l3 * np.sin(t3) - params.l5,
            t1 + t2 + t4,
        )
    )
    return unbatch(out, single)


@expects(params=RobotParams)
def jacobian(params: RobotParams, theta: ArrayLike) -> np.ndarray:
    """Analytic Jacobian ``d x / d theta`` of Eq. (3).

    Args:
        params: robot parameters.
        theta: joint angles [rad], shape (4,) or (N, 4).

    Returns:
        Jacobian [m/rad for the first three rows, - for the last], shape
        (4, 4) or (N, 4, 4).

    """
    q, single = as_samples(theta, "theta")
    t1, t2, t3, _ = q.T
    l1, l3 = params.l1, params.l3
    s1, c1, s12, c12 = np.sin(t1), np.cos(t1), np.sin(t1 + t2), np.cos(t1 + t2)
    s3, c3 = np.sin(t3), np.cos(t3)
    jac = np.zeros((q.shape[0], 4, 4))
    jac[:, 0, 0] = -l1 * s1 - l3 * c3 * s12
    jac[:, 0, 1] = -l3 * c3 * s12
    jac[:, 0, 2] = -l3 * s3 * c12
    jac[:, 1, 0] = l1 * c1 + l3 * c3 * c12
    jac[:, 1, 1] = l3 * c3 * c12
    jac[:, 1, 2] = -l3 * s3 * s12
    jac[:, 2, 2] = -l3 * c3
    jac[:, 3, [0, 1, 3]] = 1.0
    return unbatch(jac, single)


@expects(params=RobotParams)
def solve_jacobian(params: RobotParams, theta: ArrayLike, xdot: ArrayLike) -> np.ndarray:
    """Solve ``J(theta) v = xdot`` for the joint rates ``v`` in closed form (Eq. 3).

    The J3 row decouples (``zd = -l3 c3 v3``), the planar 2x2 block has the
    determinant ``l1 l3 c3 sin(theta2)`` and ``v4 = thetad - v1 - v2``; this is
    exact, and several times faster than a batched ``numpy.linalg.solve``.

    Args:
        params: robot parameters.
        theta: joint angles [rad], (N, 4).
        xdot: right-hand sides ``[x, y, z, theta]`` rates (or accelerations), (N, 4).

    Returns:
        Joint rates [rad/s] (or accelerations), (N, 4).
    """
    q, single = as_samples(theta, "theta")
    b, _ = as_samples(xdot, "xdot")
    t1, t2, t3, _ = q.T
    l1, rho = params.l1, params.l3 * np.cos(t3)
    s1, c1, s12, c12 = np.sin(t1), np.cos(t1), np.sin(t1 + t2), np.cos(t1 + t2)
    s3 = np.sin(t3)
    v3 = -b[:, 2] / rho
    rx = b[:, 0] + params.l3 * s3 * c12 * v3  # move the J3 column to the right-hand side
    ry = b[:, 1] + params.l3 * s3 * s12 * v3
    det = l1 * rho * np.sin(t2)
    j11, j12 = -l1 * s1 - rho * s12, -rho * s12
    j21, j22 = l1 * c1 + rho * c12, rho * c12
    v1 = (j22 * rx - j12 * ry) / det
    v2 = (j11 * ry - j21 * rx) / det
    out = np.column_stack((v1, v2, v3, b[:, 3] - v1 - v2))
    return unbatch(out, single)


@expects(params=RobotParams)
def jacobian_derivative(params: RobotParams, theta: ArrayLike, theta_d: ArrayLike) -> np.ndarray:
    """Time derivative of the Jacobian of Eq. (3) along a motion, for ``xdd = J qdd + Jd qd``.

    Args:
        params: robot parameters.
        theta: joint angles [rad], shape (4,) or (N, 4).
        theta_d: joint velocities [rad/s], same shape.

    Returns:
        ``dJ/dt`` [m/(rad s) for the first three rows, 0 for the last], (4, 4) or (N, 4, 4).
    """
    q, single = as_samples(theta, "theta")
    qd, _ = as_samples(theta_d, "theta_d")
    t1, t2, t3, _ = q.T
    d1, d2, d3, _ = qd.T
    d12 = d1 + d2
    l1, l3 = params.l1, params.l3
    s1, c1, s12, c12 = np.sin(t1), np.cos(t1), np.sin(t1 + t2), np.cos(t1 + t2)
    s3, c3 = np.sin(t3), np.cos(t3)
    jd = np.zeros((q.shape[0], 4, 4))
    common_x = -l3 * (-s3 * d3 * s12 + c3 * c12 * d12)
    common_y = l3 * (-s3 * d3 * c12 - c3 * s12 * d12)
    jd[:, 0, 0] = -l1 * c1 * d1 + common_x
    jd[:, 0, 1] = common_x
    jd[:, 0, 2] = -l3 * (c3 * d3 * c12 - s3 * s12 * d12)
    jd[:, 1, 0] = -l1 * s1 * d1 + common_y
    jd[:, 1, 1] = common_y
    jd[:, 1, 2] = -l3 * (c3 * d3 * s12 + s3 * c12 * d12)
    jd[:, 2, 2] = l3 * s3 * d3
    return unbatch(jd, single)


def check_joint_limits(params: RobotParams, theta: ArrayLike, tol: float = LIMIT_TOL) -> None:
    """Raise :class:`JointLimitError` if a joint angle leaves its range.

    Args:
        params: robot parameters.
        theta: joint angles [rad], shape (4,) or (N, 4).
        tol: slack [rad] allowed beyond each limit.

    """
    q, _ = as_samples(theta, "theta")
    for j, (lo, hi) in enumerate(params.joint_ranges):
        below, above = lo - q[:, j], q[:, j] - hi
        excess = np.maximum(below, above)
        if np.any(excess > tol):
            i = int(np.argmax(excess))
            value = q[i, j]
            raise JointLimitError(
                f"theta{j + 1} = {math.degrees(value):.6g} deg (sample {i}) is outside its range "
                f"[{math.degrees(lo):.6g}, {math.degrees(hi):.6g}] deg by {math.degrees(excess[i]):.6g} deg"
            )


@expects(params=RobotParams)
def vertical_range(params: RobotParams) -> tuple[float, float]:
    """Lowest and highest reachable z of E [m] over the J3 range (Eq. 1)."""
    lo, hi = params.theta3_range
    top = params.l0 - params.l5 - params.l3 * math.sin(lo)
    bottom = params.l0 - params.l5 - params.l3 * math.sin(hi)
    return bottom, top


def check_elbow(elbow: object) -> None:
    """Refuse an IK branch other than ``+1`` or ``-1``.

    Raises:
        ParameterError: naming the value.
    """
    if isinstance(elbow, bool) or elbow not in (1, -1):
        raise ParameterError(f"elbow must be +1 or -1, got {elbow!r}")


@expects(params=RobotParams)
def ik(params: RobotParams, x: ArrayLike, elbow: int = 1, check_limits: bool = True) -> np.ndarray:
    r"""Inverse position analysis, Eq. (2).

    .. math::

        \theta_3 = \arcsin\frac{l_0 - l_5 - z}{l_3},\quad
        c_2 = \frac{x^2 + y^2 - l_1^2 - l_3^2 c_3^2}{2 l_1 l_3 c_3},\quad
        \theta_2 = \pm\operatorname{atan2}(\sqrt{1 - c_2^2}, c_2),

        \theta_1 = \operatorname{atan2}(y, x) - \operatorname{atan2}(l_3 c_3 s_2, l_1 + l_3 c_3 c_2),
        \quad \theta_4 = \theta - \theta_1 - \theta_2

    ``theta4`` is wrapped by whole turns into its range when possible.

    Args:
        params: robot parameters.
        x: ``[x, y, z, theta]`` [m, m, m, rad], shape (4,) or (N, 4).
        elbow: ``+1`` for ``theta2 >= 0``, ``-1`` for ``theta2 <= 0``.
        check_limits: raise if a solution leaves the joint ranges.

    Returns:
        Joint angles [rad], same shape as ``x``.

    Raises:
        UnreachableError: the point is out of the vertical or horizontal reach.
        JointLimitError: the solution leaves a joint range (``check_limits``).

    Warns:
        NearSingularWarning: a point lies at the extended-arm singularity
            (``|sin(theta2)| < 1e-6``); the angles returned are finite.

    """
    check_elbow(elbow)
    pts, single = as_samples(x, "x")
    px, py, pz, orient = pts.T
    l1, l3 = params.l1, params.l3
    s3 = (params.l0 - params.l5 - pz) / l3
    z_mid = params.l0 - params.l5
    _raise_if_out(np.abs(s3) - 1.0, pz, "z", "vertical reach of the bars", (z_mid - l3, z_mid + l3), "m")
    t3 = np.arcsin(np.clip(s3, -1.0, 1.0))
    rho = l3 * np.cos(t3)
    r2 = px**2 + py**2
    c2 = (r2 - l1**2 - rho**2) / (2.0 * l1 * rho)
    r = np.sqrt(r2)
    if np.any(np.abs(c2) > 1.0 + BOUNDARY_SLACK):
        i = int(np.argmax(np.abs(c2)))
        lo, hi = abs(l1 - rho[i]), l1 + rho[i]
        by = r[i] - hi if r[i] > hi else lo - r[i]
        raise UnreachableError(
            f"point {pts[i, :3].tolist()} (sample {i}) is at horizontal distance {r[i]:.6g} m from J1, "
            f"outside the annulus [{lo:.6g}, {hi:.6g}] m reachable at z = {pz[i]:.6g} m by {by:.6g} m"
        )
    c2 = np.clip(c2, -1.0, 1.0)
    s2 = elbow * np.sqrt(1.0 - c2**2)
    if np.any(np.abs(s2) < SINGULAR_SIN):
        i = int(np.argmin(np.abs(s2)))
        warnings.warn(
            f"sample {i} is at the extended-arm singularity (|sin(theta2)| = {abs(s2[i]):.3g}); "
            "the Jacobian of Eq. (3) is singular there",
            NearSingularWarning,
            stacklevel=2,
        )
    t2 = np.arctan2(s2, c2)
    t1 = np.arctan2(py, px) - np.arctan2(rho * s2, l1 + rho * c2)
    t1 = (t1 + np.pi) % (2.0 * np.pi) - np.pi
    t4 = _wrap_into(orient - t1 - t2, params.theta4_range)
    theta = np.column_stack((t1, t2, t3, t4))
    if check_limits:
        check_joint_limits(params, theta)
    return unbatch(theta, single)


def _wrap_into(angle: np.ndarray, bounds: tuple[float, float]) -> np.ndarray:
    """Shift angles by whole turns into ``bounds`` where a turn fits."""
    lo, hi = bounds
    turns = np.ceil((lo - angle) / (2.0 * np.pi))
    shifted = angle + 2.0 * np.pi * np.maximum(turns, 0.0)
    turns_down = np.ceil((shifted - hi) / (2.0 * np.pi))
    return shifted - 2.0 * np.pi * np.maximum(turns_down, 0.0)


def _raise_if_out(
    excess: np.ndarray, value: np.ndarray, name: str, what: str, bounds: tuple[float, float], unit: str
) -> None:
    if np.any(excess > BOUNDARY_SLACK):
        i = int(np.argmax(excess))
        lo, hi = bounds
        by = max(lo - value[i], value[i] - hi)
        raise UnreachableError(
            f"{name} = {value[i]:.6g} {unit} (sample {i}) is outside the {what} "
            f"[{lo:.6g}, {hi:.6g}] {unit} by {by:.6g} {unit}"
        )
