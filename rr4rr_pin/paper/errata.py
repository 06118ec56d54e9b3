"""Errata of the paper: printed equations and values that the Pinocchio model corrects.

This list is the single source of ``docs/errata.md`` (regenerate it with
``python -m rr4rr_pin.paper.errata > docs/errata.md``; a test runs that command and fails when it is
stale) and of the errata section of ``report.html``. Each entry names the test
that proves the correction.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Erratum:
    """One correction.

    Attributes:
        where: equation, table or section of the paper.
        printed: what the paper prints.
        corrected: what the code uses instead.
        evidence: how the correction was found and checked.
        test: the test that fails if the correction is undone.
    """

    where: str
    printed: str
    corrected: str
    evidence: str
    test: str


ERRATA: list[Erratum] = [
    Erratum(
        where="Eq. (29), tau1",
        printed="... - (c2 s3 dth2 + s2 c3 dth3) dth3 - s2 s3 dth3^2 )",
        corrected="... - (c2 s3 dth2 + s2 c3 dth3) dth3 ) - (kT7/2) s2 s3 ddth3",
        evidence=(
            "Lagrange's equation (4) applied to the kinetic energy (13) gives the inertial coupling "
            "-(kT7/2) s2 s3 on the acceleration of theta3 (the same coefficient as the -(kT7/2) s2 s3 ddth1 "
            "term of Eq. 24, by symmetry of the mass matrix); the printed velocity-squared term does not "
            "exist. Pinocchio's RNEA projected on the closed loop agrees with the corrected form to "
            "3e-14 N m and differs from the printed one by exactly (kT7/2) s2 s3 (ddth3 - dth3^2)."
        ),
        test="tests/test_closed_form.py::test_printed_eq29_disagrees_with_pinocchio_by_the_erratum_term",
    ),
    Erratum(
        where="Eq. (28), tau3 with the linear spring",
        printed="k_ls (sqrt(A + B c3 + C s3) - l_und) / (2 sqrt(A + B c3 + C s3)) (C c3 - B s3 theta3)",
        corrected="k_ls (sqrt(A + B c3 + C s3) - l_und) / (2 sqrt(A + B c3 + C s3)) (C c3 - B s3)",
        evidence=(
            "d/dtheta3 (A + B c3 + C s3) = C c3 - B s3; the stray factor theta3 is absent from the "
            "simplified Eq. (37). The corrected moment equals the derivative of the potential (25) and the "
            "Pinocchio torque with the spring applied as a two-point force between S2 and S4."
        ),
        test="tests/test_springs.py::test_linear_spring_torque_is_the_derivative_of_its_potential",
    ),
    Erratum(
        where="Eq. (38), static balance of the linear spring",
        printed="l_o - l_und = 2 m_eq g l3 / (C k_ls)",
        corrected="l_o - l_und = 2 m_eq g l3 l_o / (C k_ls)",
        evidence=(
            "Setting theta3 = 0 in Eq. (37) gives k_ls (l_o - l_und) C / (2 l_o) = m_eq g l3: the factor "
            "l_o is missing in print (the printed form is not even dimensionally consistent). With "
            "l_und / l_o = 0.6 the corrected form gives k_ls = 799.74 N/m, the paper's own 799.7 N/m; the "
            "printed form would give 1904.4 N/m. Eq. (47) is consistent with the corrected form."
        ),
        test="tests/test_springs.py::test_printed_eq38_does_not_give_the_papers_stiffness",
    ),
    Erratum(
        where="Eq. (44), natural period of the linear spring",
        printed="T_n = 2 pi / sqrt(k_ls / (2 l_eq) (...))",
        corrected="T_n = 2 pi / sqrt(k_ls / (2 I_eq) (...)) = 2 pi sqrt(I_eq / k_ls,eq) with Eq. (45)",
        evidence="l_eq is the equivalent inertia I_eq (a typesetting slip); Eqs. (41), (45) give the same.",
        test="tests/test_natural_motion.py::test_linear_period_is_eq41_with_the_eq45_stiffness",
    ),
    Erratum(
        where="Section 5.3, k_ts and T_n",
        printed="k_ts = 54.16 N m/rad, T_n = 1.1561 s",
        corrected="k_ts = 54.166 N m/rad (Eq. 45), T_n = 1.15597 s (Eq. 41 with I_eq = 1.8334 kg m^2)",
        evidence=(
            "k_ls = 799.74 N/m and theta3n = -41.508 deg agree with print to its digits; k_ts = 54.1657 "
            "is printed truncated. T_n from Eq. (41) with the printed parameters is 1.15597 s, 0.011 % "
            "below the printed 1.1561 s; the printed value needs I_eq / k larger by 0.022 %, more than "
            "rounding k_ts explains. The same offset appears in every period of Table 1 (ours are 0.003 "
            "to 0.02 % below print), so the printed periods are trusted to 2e-4 s."
        ),
        test="tests/test_studies.py::test_section5_tuning",
    ),
    Erratum(
        where="Table 1, theta3,0 = 1 deg",
        printed="|min theta3,ts| = 1.0042 (+0.33 %), |min theta3,ls| = 1.0038 (+0.38 %)",
        corrected="|min theta3,ts| = 1.0042 (+0.42 %), |min theta3,ls| = 0.9953 (-0.47 %)",
        evidence=(
            "1.0042 is +0.42 % of 1 deg, not +0.33 %. For LS, the Pinocchio model (locked J1, J2, J4, "
            "spring as body forces) and the closed-form Eq. (39) agree to 1e-12 deg on 0.9953 deg, and "
            "every other LS entry of the table is reproduced to its printed digits (4.884, 18.249). The "
            "LS peak shift is nearly linear in the amplitude (-0.47, -2.31, -8.76 % at 1, 5, 20 deg), so "
            "the printed +0.38 % (a peak above the linear one) contradicts the softening LS spring."
        ),
        test="tests/test_studies.py::test_table1",
    ),
    Erratum(
        where="Section 5.3 and Fig. 6, payload range",
        printed="T_n variations of -3.5 % to +27.0 % for m_p from 0 kg to 2 kg",
        corrected="-3.47 % at m_p = 0 kg and +9.75 % at 2 kg; +27.0 % is reached at m_p = 4.99 kg",
        evidence=(
            "Eq. (41) with I_eq = k_T4 of Eq. (17) and the spring tuned at m_p = 0.5 kg: I_eq grows by "
            "l3^2 = 0.25 kg m^2 per kg of payload, so T_n(2 kg) / T_n(0.5 kg) = sqrt(2.2084 / 1.8334) = "
            "1.0975. The quoted +27.0 % needs m_p = 4.99 kg: the figure most likely spans 0-5 kg."
        ),
        test="tests/test_studies.py::test_fig6_payload_range",
    ),
    Erratum(
        where="Section 9 and Fig. 19, benefits at T_vert = 0.4 s (investigated)",
        printed=(
            "ICE: about -51 % (R, no stops, TS and LS) to about -3 % (S, stops); "
            "tau3,max: about -37 % (LS, no stops) to about -0.5 % (R, stops)"
        ),
        corrected=(
            "computed at T_n = T_vert = 0.4 s: ICE R no stops -61.2 % (TS), -60.7 % (LS); S stops "
            "-5.3 % (TS), -12.9 % (LS); tau3,max LS no stops -60.2 % (S), -61.6 % (R); R stops -0.9 % (TS), "
            "-9.1 % (LS). No single reading of the paper gives the four printed values: on the resonance "
            "diagonal T_n = T_vert they are met at T_vert = 0.467, 0.550, 0.721 and 0.497 s"
        ),
        evidence=(
            "The study 'Fig. 19 at the fastest motion' of rr4rr reproduce (rr4rr_pin.paper.resonance_study; "
            "tables fig19_crossings and fig19_readings of results.json) computes where the model meets "
            "each printed value, one change at a time. On the resonance diagonal: T_vert = 0.467 s (ICE, R, "
            "no stops, -51 %), 0.550 s (ICE, S, stops, -3 %), 0.721 s (tau3,max, LS, no stops, -37 %), "
            "0.497 s (tau3,max, R, stops, -0.5 %). At T_vert = 0.4 s the rise h_t would have to be 0.158, "
            "0.116, 0.056 and 0.217 m (not 0.2 m), or g 13.34, 18.52, 31.84 and 15.17 m/s^2: four settings "
            "for four values. It evaluates 20 other readings on the four values and on what each moves "
            "elsewhere (Sections 5.3 and 10, Fig. 20, Section 9's statements on Fig. 18): springs tuned "
            "without payload or with 1 kg (-11.7 and +2.4 % on S with stops; they break Section 5.3's "
            "k_ls = 799.7 N/m), the nonlinear period (breaks Section 10's k_ls and Fig. 20), ICE over J3 "
            "only (-72.3 % on R), sigma = 1 only for P > 0 (-44.2 % on S with stops; breaks Fig. 18's "
            "statements), no gating, one gating for a shared bus, positive work, percent of EB, T_stop = "
            "0.2 s (+44.7 %), R out and back within one T_vert (-35.0 and -22.4 %), a square of half side "
            "0.1 m or centred at x = 0.6 m and a sinusoidal theta3(t) (each moves Fig. 20 out of "
            "tolerance), the other elbow, Eq. (29) as printed (-58.3 % on R): none meets any of the four. "
            "Readings that touch only the normalization, and so break no other printed number, meet "
            "some: the J1/J2 share of ICE weighted by 2.29 (fitted to -51 %) gives -3.6 % on S with stops; "
            "sqrt(ICE) gives -48.2 and -3.0 %; dividing by WB + EB gives -2.97 and -0.53 % for the two "
            "with stops but -34.6 and -35.1 % for the two without. An LS that can only pull (at T_n = 0.4 "
            "s it pushes over part of the stroke) gives -34.1 % for tau3,max, near the printed -37 %, and "
            "changes nothing else. The dynamics is Pinocchio's and matches the closed form to 1e-12 N m; "
            "every qualitative statement of Section 9 holds (tests/test_sweep.py). Also found: with stop "
            "phases the minima over T_n move from T_n = T_vert to softer springs (up to +0.65 s), because "
            "the stops reward a smaller static spring torque."
        ),
        test="tests/test_resonance_study.py::test_the_account_in_the_errata_is_the_computed_one",
    ),
    Erratum(
        where="Section 10 and Fig. 20b, peak tau3 of LS vs EB",
        printed="-66.6 % for LS (T_vert by phase)",
        corrected=(
            "-66.47 % with the tuned l_und = 0.287954 m; the printed -66.6 % is the model's -66.55 % "
            "with the printed, rounded l_und = 0.2880 m (and k_ls = 1081.4 N/m)"
        ),
        evidence=(
            "The LS peak is the torque at rest at the end of a move, which the residual static moment of "
            "the spring sets: rounding l_und up by 0.05 mm lowers it. With the springs at their printed "
            "digits (k_ts 77.31 N m/rad, theta3n -0.5393 rad, k_ls 1081.4 N/m, l_und 0.2880 m) the "
            "model gives -66.554 %, which prints -66.6 %; l_und alone gives -66.561 %, k_ls alone -66.466 "
            "%. The other readings do not: the printed T_n0 = 0.9340 s gives -66.471 %, a 0.1 ms step the "
            "same -66.473 % (the peak is a sample at a move's end), an LS that can only pull the same (it "
            "never pushes here); printing -66.6 % from the exact springs would need T_n0 = 0.93368 s, "
            "0.3 ms shorter than computed and printed. The same printed springs give -62.75 % for Fig. "
            "20a LS and -52.59 % for Fig. 20b TS, both printing the paper's -62.7 and -52.6 %."
        ),
        test="tests/test_section10.py::test_fig20b_ls_is_the_value_of_the_printed_springs",
    ),
    Erratum(
        where="Table 1 and Fig. 20a, last digits of percentages",
        printed=(
            "Table 1: +2.16, -2.32, -8.75 % (peaks), 0.03, 0.09, 0.74 % (periods); Fig. 20a: -49.3 % (TS)"
        ),
        corrected=(
            "from the unrounded values: +2.153, -2.312, -8.755, 0.043, 0.085, 0.725 %; Fig. 20a TS "
            "-49.37 % (within the 0.1-point tolerance, all of them)"
        ),
        evidence=(
            "The printed Table 1 percentages are those of the printed, rounded peaks and periods: "
            "100 (5.108 / 5 - 1) = 2.160, 100 (1.1565 / 1.1561 - 1) = 0.035, and so on "
            "(rr4rr_pin.paper.roundings; each entry's note shows it). Fig. 20a's -49.3 % for TS is not "
            "reached by rounding the springs (-49.38 %) or T_n0; it needs T_vert = 0.96708 s, 0.03 ms "
            "above what the printed 0.9670 s allows."
        ),
        test="tests/test_roundings.py::test_every_percentage_within_tolerance_that_prints_otherwise_has_an_account",
    ),
    Erratum(
        where="Section 6, joint angles of the square centre C",
        printed="theta1C = -45 deg, theta2C = 90 deg, theta3C = 11.537 deg for C = (0.707, 0, 0.300) m",
        corrected=(
            "at z_C = 0.300 m: theta1C = -43.851 deg, theta2C = 88.848 deg (theta3C = 11.537 deg as printed)"
        ),
        evidence=(
            "Eq. (2) at z = 0.300 m gives theta3 = asin(0.2) = 11.537 deg and a shorter horizontal forearm "
            "l3 cos(theta3) = 0.490 m, hence theta2 = 88.85 deg. The printed -45 / 90 deg are the angles "
            "(-45.009, 90.017 deg) of C at the mid-stroke height z = l0 - l5 = 0.4 m (theta3 = 0), "
            "around which the trajectory oscillates."
        ),
        test="tests/test_studies.py::test_square_centre_angles",
    ),
]


def markdown() -> str:
    """The errata as the Markdown of ``docs/errata.md``."""
    lines = [
        "# Errata of the paper",
        "",
        "Bruzzone, Verotti, Fanghella, *Dynamic model and performance assessment of the natural motion "
        "of a SCARA-like manipulator in pick-and-place tasks*.",
        "",
        "Pinocchio is the referee: where a printed equation or value disagrees with the Pinocchio model "
        "of the robot, the corrected form below is what `rr4rr_pin` uses. Generated from "
        "`rr4rr_pin/paper/errata.py` (`python -m rr4rr_pin.paper.errata > docs/errata.md`).",
        "",
    ]
    for i, e in enumerate(ERRATA, 1):
        lines += [
            f"## {i}. {e.where}",
            "",
            f"- **Printed:** `{e.printed}`",
            f"- **Corrected:** `{e.corrected}`",
            f"- **Evidence:** {e.evidence}",
            f"- **Test:** `{e.test}`",
            "",
        ]
    return "\n".join(lines)


if __name__ == "__main__":
    print(markdown(), end="")
