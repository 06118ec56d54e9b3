r"""Helical spring formulas (Shigley's Mechanical Engineering Design, 10th ed., Sections 10-2 to 10-12).

Every function takes consistent units (SI in the package; the tests use the
textbook's inches and pounds too) and numpy arrays as well as floats.

.. math::

    C = \frac{D}{d}, \quad K_B = \frac{4C + 2}{4C - 3}, \quad
    K_W = \frac{4C - 1}{4C - 4} + \frac{0.615}{C}, \quad
    \tau = K \frac{8 F D}{\pi d^3}, \quad k = \frac{d^4 G}{8 D^3 N_a}

Extension springs with full-loop hooks (Section 10-11): active coils
:math:`N_a = N_b + G/E`, free length inside the hooks
:math:`L_0 = 2(D - d) + (N_b + 1) d`, hook bending at A
:math:`\sigma_A = F\left[(K)_A \frac{16 D}{\pi d^3} + \frac{4}{\pi d^2}\right]`,
:math:`(K)_A = \frac{4C_1^2 - C_1 - 1}{4 C_1 (C_1 - 1)}`, :math:`C_1 = 2 r_1 / d`,
hook torsion at B :math:`(K)_B = \frac{4 C_2 - 1}{4 C_2 - 4}`, :math:`C_2 = 2 r_2 / d`,
and the preferred initial stress (MPa)
:math:`\tau_i = \frac{231}{e^{0.105 C}} \pm 6.9\left(4 - \frac{C - 3}{6.5}\right)`.

Compression springs with squared ends (Table 10-1): :math:`N_t = N_a + 2`,
solid length :math:`L_s = d N_t` ground, :math:`d (N_t + 1)` not ground; absolute stability
:math:`L_0 < \frac{\pi D}{\alpha}\sqrt{\frac{2(E - G)}{2G + E}}`.

Fatigue, Goodman line in torsion (Section 10-9, with Zimmerli's data):
:math:`S_{se} = S_{sa} / (1 - S_{sm}/S_{su})`, :math:`n_f = 1 / (\tau_a / S_{se} + \tau_m / S_{su})`.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike


def bergstrasser(C: ArrayLike) -> np.ndarray:
    """Bergstraesser factor ``K_B = (4C + 2) / (4C - 3)`` [-]."""
    c = np.asarray(C, dtype=float)
    return (4 * c + 2) / (4 * c - 3)


def wahl(C: ArrayLike) -> np.ndarray:
    """Wahl factor ``K_W = (4C - 1) / (4C - 4) + 0.615 / C`` [-]."""
    c = np.asarray(C, dtype=float)
    return (4 * c - 1) / (4 * c - 4) + 0.615 / c


def shear_stress(F: ArrayLike, D: ArrayLike, d: ArrayLike, K: ArrayLike) -> np.ndarray:
    """Corrected shear stress ``K 8 F D / (pi d^3)`` [Pa with N, m]."""
    return np.asarray(K) * 8 * np.asarray(F) * np.asarray(D) / (math.pi * np.asarray(d) ** 3)


def rate(d: ArrayLike, D: ArrayLike, N_a: ArrayLike, G: float) -> np.ndarray:
    """Spring rate ``d^4 G / (8 D^3 N_a)`` [N/m with m, Pa]."""
    return np.asarray(d) ** 4 * G / (8 * np.asarray(D) ** 3 * np.asarray(N_a))


def active_coils(k: float, d: ArrayLike, D: ArrayLike, G: float) -> np.ndarray:
    """Active coils giving the rate ``k``: ``d^4 G / (8 D^3 k)`` [-]."""
    return np.asarray(d) ** 4 * G / (8 * np.asarray(D) ** 3 * k)


def hook_bending_factor(C1: ArrayLike) -> np.ndarray:
    """``(K)_A = (4 C1^2 - C1 - 1) / (4 C1 (C1 - 1))`` [-]."""
    c = np.asarray(C1, dtype=float)
    return (4 * c**2 - c - 1) / (4 * c * (c - 1))


def hook_torsion_factor(C2: ArrayLike) -> np.ndarray:
    """``(K)_B = (4 C2 - 1) / (4 C2 - 4)`` [-]."""
    c = np.asarray(C2, dtype=float)
    return (4 * c - 1) / (4 * c - 4)


def hook_bending_stress(F: ArrayLike, D: ArrayLike, d: ArrayLike, C1: ArrayLike) -> np.ndarray:
    """Bending plus axial stress at hook point A [Pa with N, m]."""
    d_ = np.asarray(d)
    return np.asarray(F) * (
        hook_bending_factor(C1) * 16 * np.asarray(D) / (math.pi * d_**3) + 4 / (math.pi * d_**2)
    )


def extension_active_coils(N_b: ArrayLike, E: float, G: float) -> np.ndarray:
    """Active coils of an extension spring ``N_b + G / E`` [-]."""
    return np.asarray(N_b) + G / E


def extension_free_length(D: ArrayLike, d: ArrayLike, N_b: ArrayLike) -> np.ndarray:
    """Free length inside full-loop hooks ``2 (D - d) + (N_b + 1) d`` [m]."""
    d_ = np.asarray(d)
    return 2 * (np.asarray(D) - d_) + (np.asarray(N_b) + 1) * d_


def preferred_initial_stress(C: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """The preferred range of uncorrected initial stress (low, high) [Pa]."""
    c = np.asarray(C, dtype=float)
    middle = 231.0 / np.exp(0.105 * c)
    half = 6.9 * (4 - (c - 3) / 6.5)
    return (middle - half) * 1e6, (middle + half) * 1e6


def compression_solid_length(d: ArrayLike, N_a: ArrayLike, ground: bool = True) -> np.ndarray:
    """Solid length of squared ends, ``N_t = N_a + 2``: ``d N_t`` ground, else ``d (N_t + 1)`` [m].

    Shigley Table 10-1.
    """
    return np.asarray(d) * (np.asarray(N_a) + (2 if ground else 3))


def critical_free_length(D: ArrayLike, E: float, G: float, alpha: float = 0.5) -> np.ndarray:
    """Longest free length of absolute stability against buckling [m].

    ``alpha``: end condition constant (0.5: squared and ground ends between flat parallel plates).
    """
    return math.pi * np.asarray(D) / alpha * math.sqrt(2 * (E - G) / (2 * G + E))


def goodman_factor(
    tau_a: ArrayLike, tau_m: ArrayLike, S_su: ArrayLike, S_sa: float, S_sm: float
) -> np.ndarray:
    """Fatigue safety factor on the Goodman line in torsion [-]."""
    S_se = S_sa / (1 - S_sm / np.asarray(S_su))
    return 1.0 / (np.asarray(tau_a) / S_se + np.asarray(tau_m) / np.asarray(S_su))


def wire_mass(d: ArrayLike, D: ArrayLike, coils: ArrayLike, density: float) -> np.ndarray:
    """Mass of ``coils`` turns of wire ``rho (pi d^2 / 4) (pi D coils)`` [kg]."""
    return density * math.pi**2 * np.asarray(d) ** 2 * np.asarray(D) * np.asarray(coils) / 4
