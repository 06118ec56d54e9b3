"""A coil spring to order: size a helical extension or compression spring for a required characteristic.

The LS model is a linear spring ``F = k_ls (L - l_und)``. A real extension
spring with initial tension ``F_i`` and free length ``L_0`` (inside the hooks)
gives ``F = F_i + k (L - L_0)`` for ``L >= L_0``: the two agree when
``k = k_ls`` and ``L_0 = l_und + F_i / k``, so the model's ``l_und`` is the
length at which the real spring's force would extrapolate to zero, and the
coil must stay extended (``L_0 <= L_min``) over the whole stroke.

:func:`size_extension_spring` scans every wire diameter of the preferred
series the material's data covers and the spring index ``C = D/d`` over
[4, 12]; each candidate's active coils follow from the rate, its body coils,
free length and initial tension from the geometry (:mod:`~rr4rr_pin.design.coil`).
A candidate is feasible when every check holds; each check is a ratio
demand / capacity (<= 1 passes). The lightest feasible candidate is chosen.
If none is feasible, the candidate with the smallest worst ratio is reported
with the failing checks, and the nearest feasible spring is searched: over
rates and zero-force lengths around the required ones, the feasible spring
whose force-length characteristic is closest (the largest force difference
over the stroke, :meth:`Requirements.distance`). Data: :mod:`~rr4rr_pin.design.materials`.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from ..checks import expects
from ..errors import ParameterError
from . import coil
from .materials import WIRE_SERIES, ZIMMERLI_UNPEENED, Material, material

#: Spring index range [-] (Shigley: 4 <= C <= 12).
INDEX_RANGE = (4.0, 12.0)
#: Index of the hook bend at B (C2 = 2 r2 / d) [-], Shigley's recommended minimum.
HOOK_C2 = 4.0
#: Rates tried for the nearest feasible spring, as multiples of the required rate.
RATE_STEPS = tuple(np.geomspace(0.1, 3, 19))
#: Zero-force lengths tried for the nearest feasible spring, as offsets in strokes (L_max - L_min).
LENGTH_STEPS = tuple(np.linspace(-1.0, 0.5, 16))


@dataclass(frozen=True)
class Requirements:
    """What a spring must do, SI units.

    Attributes:
        k: rate [N/m].
        l_und: the model's zero-force length [m] (extension), or the free length (compression).
        length_range: shortest and longest working lengths over the stroke [m].
        task_length_range: shortest and longest lengths along the tasks [m] (the force range of fatigue).
        static_factor: required static safety factor [-].
        fatigue_factor: required Goodman fatigue safety factor [-].
        min_coils: fewest active (compression) or body (extension) coils [-].
        reference_mass: the mass the spring's is compared with (the moving links) [kg].
    """

    k: float
    l_und: float
    length_range: tuple[float, float]
    task_length_range: tuple[float, float]
    static_factor: float = 1.2
    fatigue_factor: float = 1.5
    min_coils: float = 3.0
    reference_mass: float = 4.0

    def __post_init__(self) -> None:
        if not (np.isfinite(self.k) and self.k > 0):
            raise ParameterError(f"spring rate k must be > 0 N/m, got {self.k!r}")
        for name in ("length_range", "task_length_range"):
            lo, hi = getattr(self, name)
            if not (0 < lo <= hi):
                raise ParameterError(f"{name} must be 0 < shortest <= longest m, got {(lo, hi)!r}")

    @property
    def force_range(self) -> tuple[float, float]:
        """Smallest and largest force magnitude along the tasks [N]: ``k |L - l_und|``."""
        f = sorted(abs(self.k * (v - self.l_und)) for v in self.task_length_range)
        return f[0], f[1]

    def distance(self, other: Requirements) -> float:
        """Largest force difference over the stroke between two characteristics, over this one's peak [-]."""
        ends = np.array(self.length_range)
        mine, theirs = self.k * (ends - self.l_und), other.k * (ends - other.l_und)
        return float(np.abs(theirs - mine).max() / np.abs(mine).max())


#: The units of the keys of :meth:`CoilSpring.to_dict` and :meth:`Sizing.to_dict` (SI).
UNITS = {
    "d": "m",
    "D": "m",
    "C": "- (spring index D/d)",
    "N_a": "- (coils)",
    "N_b": "- (coils)",
    "free_length": "m",
    "initial_tension": "N",
    "solid_length": "m",
    "rate": "N/m",
    "mass": "kg",
    "ratios": "- (demand / capacity, <= 1 passes)",
    "S_ut": "Pa",
    "tau_body": "Pa",
    "sigma_hook_A": "Pa",
    "tau_hook_B": "Pa",
    "tau_initial": "Pa",
    "tau_max": "Pa",
    "K_B": "- (Bergstraesser factor)",
    "static_factor_body": "-",
    "fatigue_factor": "-",
    "max_force": "N",
    "nearest_k": "N/m",
    "nearest_l_und": "m",
    "nearest_force_change": "- (relative)",
}


@dataclass(frozen=True)
class CoilSpring:
    """A sized helical spring, SI units.

    Attributes:
        kind: ``"extension"`` or ``"compression"``.
        material: the material's key.
        d: wire diameter [m]; D: mean coil diameter [m]; C: index [-].
        N_a: active coils [-]; N_b: body coils (extension) or total coils (compression) [-].
        free_length: [m] (inside the hooks for an extension spring).
        initial_tension: [N] (extension).
        solid_length: solid length (compression) or body length ``d (N_b + 1)`` (extension) [m].
        rate: [N/m].
        mass: [kg].
        ratios: every check as demand / capacity [-] (<= 1 passes).
        values: the stresses [Pa], safety factors [-] and the rest behind the ratios.
    """

    kind: str
    material: str
    d: float
    D: float
    C: float
    N_a: float
    N_b: float
    free_length: float
    initial_tension: float
    solid_length: float
    rate: float
    mass: float
    ratios: dict[str, float]
    values: dict[str, float] = field(default_factory=dict)

    @property
    def feasible(self) -> bool:
        """Whether every check passes."""
        return all(r <= 1.0 for r in self.ratios.values())

    @property
    def reasons(self) -> list[str]:
        """The failing checks with their ratios."""
        return [
            f"{n}: {r:.4g} x the allowed (over by {100 * (r - 1):.2g} %)"
            for n, r in self.ratios.items()
            if r > 1.0
        ]

    def to_dict(self) -> dict[str, Any]:
        """A JSON-ready dict, SI units."""
        out = {k: getattr(self, k) for k in ("kind", "material", "d", "D", "C", "N_a", "N_b")}
        out.update(
            free_length=self.free_length,
            initial_tension=self.initial_tension,
            solid_length=self.solid_length,
            rate=self.rate,
            mass=self.mass,
            feasible=self.feasible,
            reasons=self.reasons,
            ratios=dict(self.ratios),
            **self.values,
        )
        return out


@dataclass(frozen=True)
class Sizing:
    """The result of sizing: the chosen spring, or the nearest one and why.

    Attributes:
        spring: the lightest feasible candidate, or the least infeasible one.
        nearest: if ``spring`` is infeasible, the feasible spring of the closest rate (or ``None``).
        requested: the requirements.
        nearest_requirements: the characteristic ``nearest`` was sized for (``None`` if feasible).
        negligible: whether the spring's mass is below 5 % of the reference mass.
    """

    spring: CoilSpring
    nearest: CoilSpring | None
    requested: Requirements
    nearest_requirements: Requirements | None
    negligible: bool

    @property
    def feasible(self) -> bool:
        """Whether the required spring exists."""
        return self.spring.feasible

    @property
    def force_change(self) -> float:
        """How far the nearest characteristic is: largest force change over the stroke / peak force [-]."""
        if self.nearest_requirements is None:
            return 0.0
        return self.requested.distance(self.nearest_requirements)

    def to_dict(self) -> dict[str, Any]:
        """A JSON-ready dict, SI units."""
        return {
            "feasible": self.feasible,
            "spring": self.spring.to_dict(),
            "nearest": None if self.nearest is None else self.nearest.to_dict(),
            "nearest_k": None if self.nearest_requirements is None else self.nearest_requirements.k,
            "nearest_l_und": None if self.nearest_requirements is None else self.nearest_requirements.l_und,
            "nearest_force_change": self.force_change,
            "mass_negligible": self.negligible,
        }


def _candidates(
    m: Material, wires: tuple[float, ...], n: int = 321
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    d = np.array([w for w in wires if m.covers(w)])
    if not d.size:
        raise ParameterError(f"no wire of the series lies in the data of {m.title}")
    C = np.linspace(*INDEX_RANGE, n)
    dd, cc = np.meshgrid(d, C, indexing="ij")
    sut = np.array([m.ultimate(w) for w in d])[:, None] * np.ones_like(cc)
    return dd.ravel(), cc.ravel(), sut.ravel()


def _fatigue(req: Requirements, K: np.ndarray, D: np.ndarray, d: np.ndarray, sut: np.ndarray) -> np.ndarray:
    f_lo, f_hi = req.force_range
    tau_a = coil.shear_stress(0.5 * (f_hi - f_lo), D, d, K)
    tau_m = coil.shear_stress(0.5 * (f_hi + f_lo), D, d, K)
    return coil.goodman_factor(tau_a, tau_m, 0.67 * sut, *ZIMMERLI_UNPEENED)


def _extension(req: Requirements, m: Material, wires: tuple[float, ...]) -> CoilSpring:
    d, C, sut = _candidates(m, wires)
    D = C * d
    N_a = coil.active_coils(req.k, d, D, m.G)
    N_b = N_a - m.G / m.E
    L0 = coil.extension_free_length(D, d, N_b)
    F_i = req.k * (L0 - req.l_und)
    L_min, L_max = req.length_range
    F_max = req.k * (L_max - req.l_und)
    K = coil.bergstrasser(C)
    tau_body = coil.shear_stress(F_max, D, d, K)
    sigma_a = coil.hook_bending_stress(F_max, D, d, C)
    tau_b = coil.shear_stress(F_max, D, d, coil.hook_torsion_factor(HOOK_C2))
    tau_i = coil.shear_stress(np.maximum(F_i, 0.0), D, d, 1.0)
    tau_i_high = coil.preferred_initial_stress(C)[1]
    n_f = np.minimum(
        _fatigue(req, K, D, d, sut),
        _fatigue(req, coil.hook_torsion_factor(HOOK_C2) * np.ones_like(K), D, d, sut),
    )
    s = req.static_factor
    ratios = {
        "body coils": req.min_coils / np.maximum(N_b, 1e-12),
        "free length above l_und (initial tension >= 0)": req.l_und / L0,
        "free length within the shortest working length": L0 / L_min,
        "initial tension within the preferred range": tau_i / tau_i_high,
        "body torsion": s * tau_body / (m.body_torsion * sut),
        "hook bending": s * sigma_a / (m.end_bending * sut),
        "hook torsion": s * tau_b / (m.end_torsion * sut),
        "fatigue (Goodman)": req.fatigue_factor / n_f,
    }
    mass = coil.wire_mass(d, D, N_b + 2.0, m.density)  # the body and two full-loop hooks
    values = {
        "S_ut": sut,
        "tau_body": tau_body,
        "sigma_hook_A": sigma_a,
        "tau_hook_B": tau_b,
        "tau_initial": tau_i,
        "K_B": K,
        "static_factor_body": m.body_torsion * sut / tau_body,
        "fatigue_factor": n_f,
        "max_force": F_max * np.ones_like(d),
    }
    i = _pick(ratios, mass)
    return CoilSpring(
        "extension",
        m.key,
        float(d[i]),
        float(D[i]),
        float(C[i]),
        float(N_a[i]),
        float(N_b[i]),
        float(L0[i]),
        float(F_i[i]),
        float(d[i] * (N_b[i] + 1)),
        req.k,
        float(mass[i]),
        {n: float(r[i]) for n, r in ratios.items()},
        {n: float(v[i]) for n, v in values.items()},
    )


def _compression(req: Requirements, m: Material, wires: tuple[float, ...]) -> CoilSpring:
    d, C, sut = _candidates(m, wires)
    D = C * d
    N_a = coil.active_coils(req.k, d, D, m.G)
    L0 = req.l_und
    L_s = coil.compression_solid_length(d, N_a)
    L_min, _ = req.length_range
    K = coil.bergstrasser(C)
    F_solid = req.k * np.maximum(L0 - L_s, 0.0)
    F_max = req.k * (L0 - L_min)
    tau_solid = coil.shear_stress(F_solid, D, d, K)
    tau_max = coil.shear_stress(F_max, D, d, K)
    n_f = _fatigue(req, K, D, d, sut)
    ratios = {
        "active coils": req.min_coils / N_a,
        "solid length with 15 % clash allowance": 1.15 * L_s / L_min,
        "shear at the working force": req.static_factor * tau_max / (m.compression_static * sut),
        "shear when solid": tau_solid / (m.compression_static * sut),
        "buckling (free length, ends on parallel plates)": L0 / coil.critical_free_length(D, m.E, m.G),
        "fatigue (Goodman)": req.fatigue_factor / n_f,
    }
    mass = coil.wire_mass(d, D, N_a + 2.0, m.density)
    values = {"S_ut": sut, "tau_max": tau_max, "K_B": K, "fatigue_factor": n_f}
    i = _pick(ratios, mass)
    return CoilSpring(
        "compression",
        m.key,
        float(d[i]),
        float(D[i]),
        float(C[i]),
        float(N_a[i]),
        float(N_a[i] + 2.0),
        float(L0),
        0.0,
        float(L_s[i]),
        req.k,
        float(mass[i]),
        {n: float(r[i]) for n, r in ratios.items()},
        {n: float(v[i]) for n, v in values.items()},
    )


def _pick(ratios: dict[str, np.ndarray], mass: np.ndarray) -> int:
    """The lightest feasible candidate, or the one whose worst ratio is smallest."""
    worst = np.max(np.vstack(list(ratios.values())), axis=0)
    feasible = worst <= 1.0
    if feasible.any():
        return int(np.argmin(np.where(feasible, mass, np.inf)))
    return int(np.nanargmin(worst))


@expects(req=Requirements)
def size_spring(
    req: Requirements,
    kind: str = "extension",
    material_key: str | Material = "music_wire",
    wires: tuple[float, ...] = WIRE_SERIES,
) -> Sizing:
    """The lightest spring of ``kind`` meeting ``req`` (module docstring), or the nearest and why.

    Raises:
        ParameterError: an unknown kind or material.
    """
    if kind not in ("extension", "compression"):
        raise ParameterError(f"kind must be 'extension' or 'compression', got {kind!r}")
    m = material(material_key)
    size = _extension if kind == "extension" else _compression
    spring = size(req, m, wires)
    nearest, nearest_req = None, None
    if not spring.feasible:
        stroke = req.length_range[1] - req.length_range[0]
        trials = [
            replace(req, k=req.k * a, l_und=req.l_und + b * stroke)
            for a in RATE_STEPS
            for b in LENGTH_STEPS
            if req.l_und + b * stroke > 0
        ]
        for trial in sorted(trials, key=req.distance):
            other = size(trial, m, wires)
            if other.feasible:
                nearest, nearest_req = other, trial
                break
    return Sizing(spring, nearest, req, nearest_req, spring.mass < 0.05 * req.reference_mass)
