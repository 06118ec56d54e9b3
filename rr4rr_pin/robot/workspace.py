"""Workspace of the RR-4R-R and of the SCARA with the same links (paper Section 3, Fig. 3).

In a horizontal plane at height ``z`` the RR-4R-R is a planar two-link arm
whose forearm has the horizontal length ``rho = l3 cos(theta3(z))`` (Eq. 1);
the SCARA of Fig. 3 has the forearm ``l3`` at every height of its stroke.
The planar workspace of a two-link arm with joint ranges is the image of the
rectangle of (theta1, theta2) ranges, traced here elbow by elbow (on each side
of theta2 = 0 the map is one-to-one, so each image is bounded by the image of
its rectangle's edges) and united with ``shapely``.

A traced boundary crosses itself by a sliver near the corners where two
edges meet tangentially (chords of the samples), so each image is made valid
(``shapely.make_valid``: the faces of the noded ring that it winds an odd
number of times). Where the ring winds every face at most once, odd and
non-zero are the same faces, and :func:`_valid` takes GEOS's "structure"
repair (the non-zero ones), ten times cheaper; any other ring takes
``make_valid`` itself. ``tests/test_workspace.py`` holds the two equal to
1e-12 relative. :func:`planar_workspace` keeps its last results by their
exact inputs (an exact memo: the geometries are immutable).

The RR-4R-R's plan-view workspace of Fig. 3 is the region reachable over the
whole vertical stroke (``z=None``): the intersection of the planar
workspaces for every theta3 of the J3 range, which the SCARA with an equal
stroke is compared with.
"""

from __future__ import annotations

import math
import threading
from collections import OrderedDict
from dataclasses import dataclass

import numpy as np
import shapely
from shapely.geometry import Polygon
from shapely.geometry.base import BaseGeometry

from ..checks import expects
from ..errors import ParameterError, UnreachableError
from .kinematics import vertical_range
from .params import RobotParams

#: Samples per edge of the joint-range rectangle when tracing a boundary.
EDGE_SAMPLES = 600
#: theta3 values over which the full-stroke workspace is intersected.
STROKE_SAMPLES = 41
#: Planar workspaces kept per process by their exact inputs (:func:`planar_workspace`).
PLANAR_CACHE_SIZE = 64
_PLANAR_CACHE: OrderedDict[tuple[object, ...], BaseGeometry] = OrderedDict()
_PLANAR_LOCK = threading.Lock()


@dataclass(frozen=True)
class Workspace:
    """A planar workspace region (plan view, x-y plane).

    Attributes:
        region: the ``shapely`` geometry of the reachable set [m].
        label: what it is, for legends.

    """

    region: BaseGeometry
    label: str

    @property
    def area(self) -> float:
        """Area of the region [m^2]."""
        return float(self.region.area)

    def boundaries(self) -> list[np.ndarray]:
        """Closed boundary curves, each (K, 2) [m], ready for ``plt.plot(*b.T)``."""
        geoms = getattr(self.region, "geoms", [self.region])
        curves = []
        for g in geoms:
            curves.append(np.asarray(g.exterior.coords))
            curves.extend(np.asarray(r.coords) for r in g.interiors)
        return curves

    def contains(self, xy: np.ndarray) -> np.ndarray:
        """Whether points (N, 2) [m] lie inside (boundary included)."""
        pts = np.atleast_2d(np.asarray(xy, dtype=float))
        return np.asarray(shapely.covers(self.region, shapely.points(pts)))


def planar_workspace(params: RobotParams, rho: float, n: int = EDGE_SAMPLES) -> BaseGeometry:
    """Workspace of a planar arm with links ``l1`` and ``rho`` [m] and the J1, J2 ranges."""
    key = (params.l1, params.theta1_range, params.theta2_range, type(rho), rho, type(n), n)
    with _PLANAR_LOCK:
        found = _PLANAR_CACHE.get(key)
        if found is not None:
            _PLANAR_CACHE.move_to_end(key)
            return found
    found = _planar_workspace(params, rho, n)
    with _PLANAR_LOCK:
        _PLANAR_CACHE[key] = found
        if len(_PLANAR_CACHE) > PLANAR_CACHE_SIZE:
            _PLANAR_CACHE.popitem(last=False)
    return found


def _planar_workspace(params: RobotParams, rho: float, n: int) -> BaseGeometry:
    (a1, b1), (a2, b2) = params.theta1_range, params.theta2_range
    pieces = []
    for lo, hi in ((max(a2, 0.0), b2), (a2, min(b2, 0.0))):
        if hi <= lo:
            continue
        t1 = np.linspace(a1, b1, n)
        t2 = np.linspace(lo, hi, n)
        edges = [
            np.column_stack((t1, np.full(n, lo))),
            np.column_stack((np.full(n, b1), t2)),
            np.column_stack((t1[::-1], np.full(n, hi))),
            np.column_stack((np.full(n, a1), t2[::-1])),
        ]
        angles = np.vstack(edges)
        x = params.l1 * np.cos(angles[:, 0]) + rho * np.cos(angles.sum(axis=1))
        y = params.l1 * np.sin(angles[:, 0]) + rho * np.sin(angles.sum(axis=1))
        pieces.append(_valid(Polygon(np.column_stack((x, y)))))
    return shapely.union_all(pieces)


def _valid(polygon: Polygon) -> BaseGeometry:
    """``shapely.make_valid(polygon)`` of a polygon without holes, by a cheaper repair where it is the same.

    ``make_valid`` keeps the faces of the noded ring that the ring winds an odd
    number of times (and the collapsed parts as lines); GEOS's "structure"
    repair keeps the faces it winds a non-zero number of times. They are the
    same region when the ring has no collapsed part and winds every face at most
    once, which is checked on the faces of the noded ring: the winding number at
    a point inside each, and ``sum_f w_f A_f`` equal to the ring's signed area.
    """
    if polygon.is_valid:
        return polygon
    ring = polygon.exterior
    try:
        faces, cuts, dangles, invalid = shapely.polygonize_full(shapely.get_parts(shapely.node(ring)))
    except shapely.errors.GEOSException:
        return shapely.make_valid(polygon)
    if not (shapely.is_empty(cuts) and shapely.is_empty(dangles) and shapely.is_empty(invalid)):
        return shapely.make_valid(polygon)
    parts = shapely.get_parts(faces)
    xy = np.asarray(ring.coords)
    winding = _winding_numbers(xy, shapely.get_coordinates(shapely.point_on_surface(parts)))
    signed = 0.5 * float(np.dot(xy[:-1, 0], xy[1:, 1]) - np.dot(xy[1:, 0], xy[:-1, 1]))
    wound = float(np.dot(winding, shapely.area(parts)))
    if len(parts) == 0 or np.abs(winding).max() > 1 or abs(wound - signed) > 1e-12 * abs(signed):
        return shapely.make_valid(polygon)
    try:
        return shapely.make_valid(polygon, method="structure")
    except (TypeError, ValueError, shapely.errors.UnsupportedGEOSVersionError):  # shapely < 2.1, GEOS < 3.10
        return shapely.make_valid(polygon)


def _winding_numbers(ring: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Winding numbers of the closed ring (K, 2) about each point (F, 2) (crossings of a ray to +x)."""
    x0, y0, x1, y1 = ring[:-1, 0], ring[:-1, 1], ring[1:, 0], ring[1:, 1]
    px, py = points[:, :1], points[:, 1:]
    left = (x1 - x0) * (py - y0) - (px - x0) * (y1 - y0)
    up = (y0 <= py) & (y1 > py) & (left > 0.0)
    down = (y1 <= py) & (y0 > py) & (left < 0.0)
    return np.asarray(up.sum(axis=1) - down.sum(axis=1))


@expects(params=RobotParams)
def rr4rr_workspace(params: RobotParams, z: float | None = None) -> Workspace:
    """Plan-view workspace of the RR-4R-R.

    Args:
        params: robot parameters.
        z: height of the horizontal plane [m]; ``None`` gives the region
            reachable at every height of the vertical stroke (Fig. 3).

    Raises:
        UnreachableError: if ``z`` is outside the vertical stroke.

    """
    if z is None:
        lo, hi = params.theta3_range
        theta3 = np.linspace(lo, hi, STROKE_SAMPLES)
        rhos = sorted({round(params.l3 * math.cos(t), 15) for t in theta3})
        region = shapely.intersection_all([planar_workspace(params, r) for r in rhos])
        return Workspace(_drop_slivers(region), "RR-4R-R (full stroke)")
    bottom, top = vertical_range(params)
    if not bottom <= z <= top:
        raise UnreachableError(f"z = {z:.6g} m is outside the vertical stroke [{bottom:.6g}, {top:.6g}] m")
    s3 = (params.l0 - params.l5 - z) / params.l3
    rho = params.l3 * math.sqrt(1.0 - s3 * s3)
    return Workspace(planar_workspace(params, rho), f"RR-4R-R at z = {z:.3f} m")


@expects(params=RobotParams)
def scara_workspace(params: RobotParams) -> Workspace:
    """Plan-view workspace of the SCARA of Fig. 3 (forearm ``l3``, same J1, J2 ranges)."""
    return Workspace(planar_workspace(params, params.l3), "SCARA")


@expects(params=RobotParams)
def workspace_volume(params: RobotParams, robot: str = "rr4rr", n: int = STROKE_SAMPLES) -> float:
    """Volume of the 3-D workspace [m^3]: plan areas integrated over the vertical stroke.

    For the RR-4R-R, ``V = int A(rho(theta3)) l3 cos(theta3) d theta3`` over the
    J3 range (Simpson's rule on ``n`` points); for the SCARA with the same
    stroke, ``V = A(l3) (z_max - z_min)``.

    Args:
        params: robot parameters.
        robot: ``"rr4rr"`` or ``"scara"``.
        n: number of theta3 samples (made odd for Simpson's rule).
    """
    bottom, top = vertical_range(params)
    if robot == "scara":
        return scara_workspace(params).area * (top - bottom)
    if robot != "rr4rr":
        raise ParameterError(f"robot must be 'rr4rr' or 'scara', got {robot!r}")
    from scipy.integrate import simpson

    theta3 = np.linspace(*params.theta3_range, n | 1)
    areas = [planar_workspace(params, params.l3 * math.cos(t)).area for t in theta3]
    return float(simpson(np.array(areas) * params.l3 * np.cos(theta3), x=theta3))


@expects(params=RobotParams)
def vertical_section(params: RobotParams, robot: str = "rr4rr", n: int = EDGE_SAMPLES) -> Workspace:
    """Workspace in the vertical half-plane through J1 at mid J1 range, in (r, z) [m].

    At height z the reachable horizontal distances from J1 are
    ``[r_min(rho), l1 + rho]`` with ``r_min^2 = l1^2 + rho^2 + 2 l1 rho cos(theta2_lim)``,
    ``theta2_lim`` the J2 limit closest to +-pi; ``rho = l3 cos theta3(z)`` for
    the RR-4R-R and ``l3`` for the SCARA.

    Args:
        params: robot parameters.
        robot: ``"rr4rr"`` or ``"scara"``.
        n: number of points along each boundary.
    """
    if robot not in ("rr4rr", "scara"):
        raise ParameterError(f"robot must be 'rr4rr' or 'scara', got {robot!r}")
    theta3 = np.linspace(*params.theta3_range, n)
    z = params.l0 - params.l5 - params.l3 * np.sin(theta3)
    rho = params.l3 * (np.cos(theta3) if robot == "rr4rr" else np.ones_like(theta3))
    c2 = math.cos(max(abs(v) for v in params.theta2_range))
    r_min = np.sqrt(np.maximum(params.l1**2 + rho**2 + 2.0 * params.l1 * rho * c2, 0.0))
    r_max = params.l1 + rho
    outline = np.vstack((np.column_stack((r_max, z)), np.column_stack((r_min, z))[::-1]))
    label = "RR-4R-R" if robot == "rr4rr" else "SCARA"
    return Workspace(shapely.make_valid(Polygon(outline)), f"{label} (vertical section)")


def _drop_slivers(region: BaseGeometry, rel: float = 1e-6) -> BaseGeometry:
    """Remove the numerical slivers an intersection of traced polygons leaves."""
    geoms = [g for g in getattr(region, "geoms", [region]) if g.area > rel * region.area]
    return shapely.union_all(geoms)
