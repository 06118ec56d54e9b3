"""Shared fixtures: the paper robot, random valid robots and random joint states."""

from __future__ import annotations

import numpy as np
import pytest

from rr4rr_pin import Robot, RobotParams


def random_params(seed: int) -> RobotParams:
    """A random but physically valid robot, scaled around the paper's."""
    rng = np.random.default_rng(seed)
    base = RobotParams()
    scale = lambda lo, hi: float(rng.uniform(lo, hi))  # noqa: E731
    l1, l3 = base.l1 * scale(0.5, 2), base.l3 * scale(0.5, 2)
    iyy, jyy = scale(1e-3, 1e-1), scale(1e-3, 1e-1)
    ixx, jxx = iyy * scale(0.01, 0.5), jyy * scale(0.01, 0.5)  # bars: small moment about their axis
    return base.replace(
        l0=base.l0 * scale(0.8, 1.5),
        l1=l1,
        lG1=l1 * scale(0, 1),
        l2=base.l2 * scale(0.5, 1.5),
        l3=l3,
        lG3=l3 * scale(0, 1),
        lG4=l3 * scale(0, 1),
        l5=base.l5 * scale(0.5, 1.5),
        m1=scale(1, 10),
        IG1=scale(0.01, 0.5),
        m2=scale(1, 10),
        IG2=scale(1e-4, 1e-2),
        m3=scale(0.5, 5),
        m4=scale(0.5, 5),
        IP3xx=ixx,
        IP3yy=iyy,
        IP3zz=iyy + ixx * scale(-1, 1),
        IP4xx=jxx,
        IP4yy=jyy,
        IP4zz=jyy + jxx * scale(-1, 1),
        m5=scale(1, 8),
        IG5=scale(1e-4, 1e-2),
        IG6=scale(1e-5, 1e-3),
        m_ee=scale(0.5, 3),
        m_p=scale(0, 2),
    )


def random_states(params: RobotParams, n: int, seed: int = 0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """n random (q, qd, qdd) with q inside the joint ranges, |qd| ~ 2 rad/s, |qdd| ~ 10 rad/s^2."""
    rng = np.random.default_rng(seed)
    lo, hi = np.array(params.joint_ranges).T
    q = rng.uniform(lo, hi, size=(n, 4))
    return q, rng.normal(scale=2.0, size=(n, 4)), rng.normal(scale=10.0, size=(n, 4))


@pytest.fixture(scope="session")
def robot() -> Robot:
    return Robot()


@pytest.fixture(scope="session", params=[11, 12, 13, 14])
def random_robot(request: pytest.FixtureRequest) -> Robot:
    return Robot(random_params(request.param))
