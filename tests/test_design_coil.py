"""Helical spring formulas against Shigley's worked examples, and the sizing of a spring to order."""

import math

import numpy as np
import pytest

from rr4rr_pin import ParameterError
from rr4rr_pin.design import coil
from rr4rr_pin.design.materials import MATERIALS
from rr4rr_pin.design.sizing import Requirements, size_spring

INCH, LBF, KPSI, MPSI = 0.0254, 4.4482216152605, 6.894757e6, 6.894757e9


def test_shigley_example_10_1_compression_spring():
    """Shigley (10th ed.) Ex. 10-1: No. 16 music wire d = 0.037 in, OD 7/16 in, squared ends, 12.5 turns.

    By hand: S_ut = 201 / 0.037^0.145 = 324.2 kpsi, S_sy = 0.45 S_ut = 145.9 kpsi; D = 0.400 in (rounded),
    C = 10.81, K_B = 45.24 / 40.24 = 1.1242; F = pi d^3 S_sy / (8 K_B D) = 6.45 lbf;
    N_a = 12.5 - 2 = 10.5, k = d^4 G / (8 D^3 N_a) = 4.13 lbf/in (G = 11.85 Mpsi);
    L_s = d (N_t + 1) = 0.500 in; (L0)cr = 2.63 D / alpha = 2.10 in (alpha = 0.5).
    """
    d, D = 0.037, 0.400  # D = OD - d = 0.4005 in, which the book rounds to 0.400 in
    C = D / d
    assert C == pytest.approx(10.81, abs=0.005)
    K_B = float(coil.bergstrasser(C))
    assert K_B == pytest.approx(1.1242, abs=5e-5)
    s_sy = 0.45 * 201.0 / d**0.145 * 1e3  # [psi]: Table 10-4 in the textbook's units
    assert s_sy == pytest.approx(145.9e3, rel=5e-4)
    F = math.pi * d**3 * s_sy / (8 * K_B * D)
    assert F == pytest.approx(6.45, abs=0.005)
    assert float(coil.shear_stress(F, D, d, K_B)) == pytest.approx(s_sy, rel=1e-12)  # the inverse, exact
    k = float(coil.rate(d, D, 12.5 - 2, 11.85e6))
    assert k == pytest.approx(4.13, abs=0.005)
    assert float(coil.compression_solid_length(d, 10.5, ground=False)) == pytest.approx(0.4995, rel=1e-12)
    # the book's 2.63 is pi sqrt(2 (E - G) / (2G + E)) for a generic steel, E = 30, G = 11.5 Mpsi: 2.625
    assert float(coil.critical_free_length(D, 30e6, 11.5e6)) == pytest.approx(2.63 * D / 0.5, rel=2e-3)


def test_the_si_strength_table_matches_the_textbook_units():
    """Table 10-4 in SI (A = 2211 MPa mm^m) vs its inch form (201 kpsi in^m) for the wire of Ex. 10-1.

    Shigley rounds the SI constant (201 kpsi in^0.145 is 2215 MPa mm^0.145): 0.2 % apart.
    """
    sut = MATERIALS["music_wire"].ultimate(0.037 * INCH)
    assert sut == pytest.approx(201.0 / 0.037**0.145 * KPSI, rel=3e-3)


def test_shigley_example_10_6_extension_spring():
    """Shigley (10th ed.) Ex. 10-6: hard-drawn d = 0.035 in, OD 0.248 in, r1 = 0.106, r2 = 0.089 in,
    F_i = 1.19 lbf, N_b = 12.17, static load 5.25 lbf.

    By hand: D = 0.213 in, C = 6.086, K_B = 1.234; N_a = 12.17 + 11.6/28.7 = 12.57;
    k = 0.035^4 11.6e6 / (8 0.213^3 12.57) = 17.91 lbf/in (the book: 17.91);
    L0 = 2 (0.213 - 0.035) + 13.17 (0.035) = 0.817 in; S_ut = 140 / 0.035^0.190 = 264.7 kpsi;
    tau_i = 8 F_i D / (pi d^3) = 15.1 kpsi, preferred range 14.2 to 21.2 kpsi;
    body: tau = 82.0 kpsi, n = 0.45 S_ut / tau = 1.45; hook A: C1 = 6.057, (K)A = 1.14,
    sigma_A = 156.9 kpsi, n = 0.75 S_ut / sigma_A = 1.27; hook B: C2 = 5.086, (K)B = 1.18,
    tau_B = 78.4 kpsi, n = 0.40 S_ut / tau_B = 1.35.
    """
    d, D, F = 0.035, 0.248 - 0.035, 5.25
    C = D / d
    assert float(coil.bergstrasser(C)) == pytest.approx(1.234, abs=5e-4)
    N_a = float(coil.extension_active_coils(12.17, 28.7e6, 11.6e6))
    assert N_a == pytest.approx(12.57, abs=0.005)
    assert float(coil.rate(d, D, N_a, 11.6e6)) == pytest.approx(17.91, abs=0.01)
    assert float(coil.extension_free_length(D, d, 12.17)) == pytest.approx(0.817, abs=0.0005)
    sut = 140.0 / d**0.190 * 1e3
    assert sut == pytest.approx(264.7e3, rel=5e-4)
    assert float(coil.shear_stress(1.19, D, d, 1.0)) == pytest.approx(15.1e3, rel=5e-3)
    lo, hi = coil.preferred_initial_stress(C)  # [Pa] from the SI form of the same law
    assert (lo / KPSI * 1e3, hi / KPSI * 1e3) == pytest.approx(
        (14.2e3, 21.2e3), rel=1e-2
    )  # SI constants 231, 6.9
    tau = float(coil.shear_stress(F, D, d, coil.bergstrasser(C)))
    assert tau == pytest.approx(82.0e3, rel=2e-3) and 0.45 * sut / tau == pytest.approx(1.45, abs=0.005)
    C1 = 2 * 0.106 / d
    assert float(coil.hook_bending_factor(C1)) == pytest.approx(1.14, abs=0.005)
    sigma_a = float(coil.hook_bending_stress(F, D, d, C1))
    assert sigma_a == pytest.approx(156.9e3, rel=3e-3) and 0.75 * sut / sigma_a == pytest.approx(
        1.27, abs=0.005
    )
    C2 = 2 * 0.089 / d
    tau_b = float(coil.shear_stress(F, D, d, coil.hook_torsion_factor(C2)))
    assert float(coil.hook_torsion_factor(C2)) == pytest.approx(1.18, abs=0.005)
    assert tau_b == pytest.approx(78.4e3, rel=3e-3) and 0.40 * sut / tau_b == pytest.approx(1.35, abs=0.005)


def test_goodman_factor_by_hand():
    """tau_a = 100 MPa, tau_m = 300 MPa, S_su = 1000 MPa: S_se = 241 / (1 - 0.379) = 388.1 MPa,
    n_f = 1 / (100 / 388.1 + 300 / 1000) = 1.7923."""
    n = float(coil.goodman_factor(100e6, 300e6, 1000e6, 241e6, 379e6))
    assert n == pytest.approx(1 / (100 / (241 / (1 - 0.379)) + 0.3), rel=1e-12)


REQ = Requirements(k=800.0, l_und=0.25, length_range=(0.30, 0.45), task_length_range=(0.31, 0.43))


def test_a_sized_extension_spring_meets_every_check_and_the_model():
    sizing = size_spring(REQ, "extension", "music_wire")
    s = sizing.spring
    assert sizing.feasible and s.feasible and sizing.nearest is None
    assert float(coil.rate(s.d, s.D, s.N_a, MATERIALS["music_wire"].G)) == pytest.approx(REQ.k, rel=1e-12)
    assert s.free_length == pytest.approx(REQ.l_und + s.initial_tension / REQ.k, rel=1e-12)  # the LS model
    assert REQ.l_und <= s.free_length <= REQ.length_range[0]
    assert (
        s.values["static_factor_body"] >= REQ.static_factor
        and s.values["fatigue_factor"] >= REQ.fatigue_factor
    )
    assert 4.0 <= s.C <= 12.0 and s.N_b >= 3.0
    from rr4rr_pin.design.materials import WIRE_SERIES

    assert s.d in WIRE_SERIES
    assert sizing.negligible == (s.mass < 0.05 * REQ.reference_mass)


def test_the_lightest_feasible_spring_is_chosen():
    """Brute force over the same candidates: no feasible spring of any wire and index is lighter."""
    chosen = size_spring(REQ, "extension", "chrome_silicon").spring
    from rr4rr_pin.design.materials import WIRE_SERIES
    from rr4rr_pin.design.sizing import _extension

    for w in WIRE_SERIES:
        if MATERIALS["chrome_silicon"].covers(w):
            best_of_wire = _extension(REQ, MATERIALS["chrome_silicon"], (w,))
            assert not best_of_wire.feasible or best_of_wire.mass >= chosen.mass


def test_an_impossible_spring_gives_reasons_and_the_nearest_feasible_one():
    """A 4 kN/m spring, never slack from 0.15 m to 0.30 m (600 N): no room for its coils and hooks."""
    req = Requirements(k=3994.5, l_und=0.1502, length_range=(0.1502, 0.3004), task_length_range=(0.16, 0.29))
    sizing = size_spring(req, "extension", "music_wire")
    assert not sizing.feasible
    assert sizing.spring.reasons and all("x the allowed" in r for r in sizing.spring.reasons)
    assert any(r.startswith("free length within the shortest working length") for r in sizing.spring.reasons)
    assert sizing.nearest is not None and sizing.nearest.feasible and sizing.force_change > 0.0
    near = sizing.nearest_requirements
    assert sizing.force_change == pytest.approx(req.distance(near), rel=1e-15)  # the same computation


def test_a_compression_spring_checks_buckling_and_solid_length():
    req = Requirements(k=2000.0, l_und=0.12, length_range=(0.07, 0.10), task_length_range=(0.07, 0.10))
    sizing = size_spring(req, "compression", "chrome_silicon")
    s = sizing.spring
    assert s.feasible
    assert "buckling (free length, ends on parallel plates)" in s.ratios
    assert 1.15 * s.solid_length <= req.length_range[0]


def test_unknown_material_and_kind():
    with pytest.raises(
        ParameterError,
        match=r"material must be one of \['music_wire', 'hard_drawn', 'stainless_302', 'chrome_silicon'\]",
    ):
        size_spring(REQ, "extension", "unobtainium")
    with pytest.raises(ParameterError, match="kind must be 'extension' or 'compression'"):
        size_spring(REQ, "torsion")
    with pytest.raises(ParameterError, match="outside the data of music wire ASTM A228"):
        MATERIALS["music_wire"].ultimate(8e-3)
    assert np.isfinite(MATERIALS["stainless_302"].ultimate(6e-3))


def test_an_ls_spring_to_order_reads_the_spring_and_the_tasks(robot):
    """The paper's LS tuned to 1 s on trajectory S: rate, lengths and forces come from the spring."""
    from rr4rr_pin import LinearSpring
    from rr4rr_pin.design import TaskSpec
    from rr4rr_pin.design.order import order_spring, requirements

    spring = LinearSpring.tuned(robot.params, 1.0)
    task = TaskSpec("S", 1.0, 0.2)
    req = requirements(spring, task, robot)
    theta3 = task.sample(robot.params).theta[:, 2]
    assert req.k == spring.k_ls and req.l_und == spring.l_und
    assert req.task_length_range == (spring.length(theta3).min(), spring.length(theta3).max())
    stroke = spring.length(np.linspace(*robot.params.theta3_range, 100001))
    assert req.length_range == pytest.approx((stroke.min(), stroke.max()), rel=1e-9)  # dense grid vs exact
    sizing = order_spring(spring, task, robot, "chrome_silicon")
    assert sizing.requested == req
    with pytest.raises(ParameterError, match="a coil spring is sized for an LS design, got TS"):
        from rr4rr_pin import TorsionalSpring

        order_spring(TorsionalSpring.tuned(robot.params, 1.0), task, robot)
