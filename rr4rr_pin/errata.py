"""Errata of the paper: printed equations and values that the Pinocchio model corrects.

This list is the single source of ``docs/errata.md`` (regenerate it with
``python -m rr4rr_pin.errata > docs/errata.md``; a test fails when it is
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
        "`rr4rr_pin/errata.py` (`python -m rr4rr_pin.errata > docs/errata.md`).",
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
