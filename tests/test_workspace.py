import math
import warnings

import numpy as np
import pytest
import shapely

from rr4rr_pin import (
    JointLimitError,
    RobotParams,
    UnreachableError,
    ik,
    rr4rr_workspace,
    scara_workspace,
    vertical_section,
    workspace_volume,
)

P = RobotParams()


def test_full_turn_j1_gives_the_textbook_annulus():
    p = P.replace(theta1_range=(-math.pi, math.pi))
    r_min2 = p.l1**2 + p.l3**2 + 2 * p.l1 * p.l3 * math.cos(math.radians(145))
    exact = math.pi * ((p.l1 + p.l3) ** 2 - r_min2)
    assert scara_workspace(p).area == pytest.approx(exact, rel=1e-4)  # chords of 600-point arcs: ~2e-5


def test_plane_workspace_agrees_with_inverse_kinematics():
    z = 0.33
    ws = rr4rr_workspace(P, z=z)
    rng = np.random.default_rng(0)
    pts = rng.uniform(-1.05, 1.05, size=(3000, 2))
    inside = ws.contains(pts)
    reachable = np.zeros(len(pts), dtype=bool)
    for i, (x, y) in enumerate(pts):
        for elbow in (1, -1):
            try:
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore")
                    ik(P, [x, y, z, 0.0], elbow=elbow)
                reachable[i] = True
            except (UnreachableError, JointLimitError):
                pass
    # disagreements only within the boundary's polygonal approximation (~1e-3 m)
    boundary = ws.region.boundary
    dist = shapely.distance(boundary, shapely.points(pts))
    assert np.all((inside == reachable) | (dist < 2e-3))
    assert inside.sum() > 1000


def test_rr4rr_is_slightly_smaller_than_the_scara():
    """Section 3: 'the two workspaces are quite similar, but the RR-4R-R one is slightly smaller'."""
    ratio = workspace_volume(P, "rr4rr") / workspace_volume(P, "scara")
    assert 0.9 < ratio < 1.0
    sec_ratio = vertical_section(P, "rr4rr").area / vertical_section(P, "scara").area
    assert 0.95 < sec_ratio < 1.0
    assert scara_workspace(P).region.covers(rr4rr_workspace(P).region.buffer(-1e-9))


def test_mid_stroke_plane_is_the_scara_plane():
    assert rr4rr_workspace(P, z=P.l0 - P.l5).area == pytest.approx(scara_workspace(P).area, rel=1e-12)


def test_full_stroke_is_the_extreme_plane_when_it_is_smallest():
    z_low = P.l0 - P.l5 - P.l3 * math.sin(P.theta3_range[1])
    full, low = rr4rr_workspace(P), rr4rr_workspace(P, z=z_low)
    assert full.area <= low.area * (1 + 1e-9)
    assert len(full.boundaries()) == 1 + len(full.region.interiors)


def test_plane_outside_the_stroke():
    with pytest.raises(
        UnreachableError, match=r"z = 0.1 m is outside the vertical stroke \[0.113212, 0.686788\] m"
    ):
        rr4rr_workspace(P, z=0.1)
