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


def _traced(p, rho, n=600):
    """The traced boundary of each elbow's image, as planar_workspace builds it (invalid polygons)."""
    from shapely.geometry import Polygon

    (a1, b1), (a2, b2) = p.theta1_range, p.theta2_range
    out = []
    for lo, hi in ((max(a2, 0.0), b2), (a2, min(b2, 0.0))):
        if hi <= lo:
            continue
        t1, t2 = np.linspace(a1, b1, n), np.linspace(lo, hi, n)
        angles = np.vstack(
            (
                np.column_stack((t1, np.full(n, lo))),
                np.column_stack((np.full(n, b1), t2)),
                np.column_stack((t1[::-1], np.full(n, hi))),
                np.column_stack((np.full(n, a1), t2[::-1])),
            )
        )
        x = p.l1 * np.cos(angles[:, 0]) + rho * np.cos(angles.sum(axis=1))
        y = p.l1 * np.sin(angles[:, 0]) + rho * np.sin(angles.sum(axis=1))
        out.append(Polygon(np.column_stack((x, y))))
    return out


REPAIRS = [
    (P, P.l3),
    (P, P.l3 * math.cos(P.theta3_range[0])),
    (P.replace(theta1_range=(0.28, 3.1), theta2_range=(-0.0178, 2.69), l1=0.59), 0.92),
    (P.replace(theta1_range=(-2.5, 0.3), theta2_range=(-3.0, 1.0)), 0.3),
    (P.replace(l3=P.l1), P.l1),  # the elbow folds onto J1
    (P.replace(theta1_range=(-math.pi, math.pi)), P.l3),  # a full turn: a doubled edge, make_valid itself
    (P.replace(theta1_range=(-7.0, 7.0), theta2_range=(-5.0, 6.0)), 0.4),  # wound more than once
]


@pytest.mark.parametrize("p, rho", REPAIRS)
def test_the_cheaper_repair_is_make_valid(p, rho):
    from rr4rr_pin.robot.workspace import _valid

    scale = (p.l1 + rho) ** 2  # the arm's reach squared [m^2]
    for polygon in _traced(p, rho):
        ref, got = shapely.make_valid(polygon), _valid(polygon)
        assert got.geom_type == ref.geom_type
        assert got.area == pytest.approx(ref.area, rel=1e-12, abs=1e-14 * scale)
        assert shapely.symmetric_difference(got, ref).area <= 1e-12 * scale


def test_the_workspaces_are_those_of_make_valid(monkeypatch):
    from rr4rr_pin.robot import workspace

    def values():
        workspace._PLANAR_CACHE.clear()
        plan = workspace.rr4rr_workspace(P).region
        return plan, [
            plan.area,
            scara_workspace(P).area,
            workspace_volume(P, "rr4rr"),
            workspace_volume(P, "scara"),
            rr4rr_workspace(P, z=0.2).area,
        ]

    fast, got = values()
    assert values()[1] == got  # the memo cleared or not, the same numbers
    with monkeypatch.context() as m:
        m.setattr(workspace, "_valid", shapely.make_valid)
        ref_plan, ref = values()
    workspace._PLANAR_CACHE.clear()
    np.testing.assert_allclose(got, ref, rtol=1e-12, atol=0.0)
    assert shapely.symmetric_difference(fast, ref_plan).area <= 1e-12 * ref_plan.area
    # the memo returns the geometry of the same inputs, and only of them
    a = workspace.planar_workspace(P, 0.4)
    assert workspace.planar_workspace(P, 0.4) is a
    assert workspace.planar_workspace(P, 0.4, 300) is not a
    assert workspace.planar_workspace(P.replace(l1=0.45), 0.4).area != a.area
