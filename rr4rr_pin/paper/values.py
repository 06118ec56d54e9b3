"""Every number the paper prints as a result, with a stable id.

These are the *printed* values, the targets the reproduction is compared
with (``rr4rr reproduce`` writes them next to the computed ones); nothing in
the package computes with them. Where the paper is wrong, the printed value
stays here and ``docs/errata.md`` explains the difference.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class PaperValue:
    """One printed result.

    Attributes:
        id: stable identifier, e.g. ``table1.ls.peak_deg.20``.
        quantity: what it is, in words.
        unit: its unit as printed.
        value: the printed number.
        where: the place in the paper.
    """

    id: str
    quantity: str
    unit: str
    value: float
    where: str


_VALUES = [
    # Section 6: centre of the square trajectory
    PaperValue("sec6.theta1C_deg", "theta1 at the square centre C", "deg", -45.0, "Sec. 6"),
    PaperValue("sec6.theta2C_deg", "theta2 at the square centre C", "deg", 90.0, "Sec. 6"),
    PaperValue("sec6.theta3C_deg", "theta3 at the square centre C", "deg", 11.537, "Sec. 6"),
    # Section 5.3: spring tuning with l_und / l_o = 0.6
    PaperValue("sec5.k_ls", "linear spring stiffness, l_und/l_o = 0.6", "N/m", 799.7, "Sec. 5.3"),
    PaperValue("sec5.k_ts", "equivalent torsional stiffness", "N m/rad", 54.16, "Sec. 5.3"),
    PaperValue("sec5.theta3n_deg", "torsional spring preload angle", "deg", -41.51, "Sec. 5.3"),
    PaperValue("sec5.T_n", "linearized natural period", "s", 1.1561, "Sec. 5.3"),
    # Table 1: free vibration
    *(
        PaperValue(
            f"table1.{s}.peak_deg.{a}", f"|min theta3|, {s.upper()}, theta3_0 = {a} deg", "deg", v, "Table 1"
        )
        for s, a, v in (
            ("ts", 1, 1.0042),
            ("ts", 5, 5.108),
            ("ts", 20, 21.843),
            ("ls", 1, 1.0038),
            ("ls", 5, 4.884),
            ("ls", 20, 18.249),
        )
    ),
    *(
        PaperValue(
            f"table1.{s}.peak_pct.{a}", f"|min theta3| vs linear, {s.upper()}, {a} deg", "%", v, "Table 1"
        )
        for s, a, v in (
            ("ts", 1, 0.33),
            ("ts", 5, 2.16),
            ("ts", 20, 9.22),
            ("ls", 1, 0.38),
            ("ls", 5, -2.32),
            ("ls", 20, -8.75),
        )
    ),
    *(
        PaperValue(
            f"table1.{s}.period_s.{a}", f"natural period, {s.upper()}, theta3_0 = {a} deg", "s", v, "Table 1"
        )
        for s, a, v in (
            ("ts", 1, 1.1561),
            ("ts", 5, 1.1565),
            ("ts", 20, 1.1646),
            ("ls", 1, 1.1561),
            ("ls", 5, 1.1571),
            ("ls", 20, 1.1710),
        )
    ),
    *(
        PaperValue(f"table1.{s}.period_pct.{a}", f"period vs linear, {s.upper()}, {a} deg", "%", v, "Table 1")
        for s, a, v in (("ts", 5, 0.03), ("ts", 20, 0.74), ("ls", 5, 0.09), ("ls", 20, 1.29))
    ),
    # Fig. 6: natural period versus payload, m_p in [0, 2] kg, relative to m_p = 0.5 kg
    PaperValue("fig6.T_n_min_pct", "T_n change at m_p = 0 vs 0.5 kg", "%", -3.5, "Sec. 5.3, Fig. 6"),
    PaperValue("fig6.T_n_max_pct", "T_n change at m_p = 2 kg vs 0.5 kg", "%", 27.0, "Sec. 5.3, Fig. 6"),
    # Section 9 / Fig. 19, at T_vert = 0.4 s and resonance
    PaperValue(
        "fig19.ice.R.nostop.0.4", "ICE natural - EB, R, no stops, T_vert = 0.4 s", "% of WB", -51.0, "Sec. 9"
    ),
    PaperValue(
        "fig19.ice.S.stop.0.4", "ICE natural - EB, S, stops, T_vert = 0.4 s", "% of WB", -3.0, "Sec. 9"
    ),
    PaperValue(
        "fig19.tau3_max.ls.nostop.0.4",
        "tau3,max LS - EB, no stops, T_vert = 0.4 s",
        "% of WB",
        -37.0,
        "Sec. 9",
    ),
    PaperValue(
        "fig19.tau3_max.R.stop.0.4",
        "tau3,max natural - EB, R, stops, T_vert = 0.4 s",
        "% of WB",
        -0.5,
        "Sec. 9",
    ),
    # Section 10: variable payload
    PaperValue("sec10.k_ts", "torsional stiffness for T_n = 1 s, m_p = 1 kg", "N m/rad", 77.31, "Sec. 10"),
    PaperValue("sec10.theta3n", "preload angle for T_n = 1 s, m_p = 1 kg", "rad", -0.5393, "Sec. 10"),
    PaperValue("sec10.k_ls", "linear spring stiffness for T_n = 1 s, m_p = 1 kg", "N/m", 1081.4, "Sec. 10"),
    PaperValue("sec10.l_und", "undeformed spring length for T_n = 1 s, m_p = 1 kg", "m", 0.2880, "Sec. 10"),
    PaperValue("sec10.T_n0", "natural period without payload", "s", 0.9340, "Sec. 10"),
    PaperValue("fig20a.T_vert", "average vertical period", "s", 0.9670, "Sec. 10"),
    PaperValue("fig20a.cycle", "cycle time", "s", 3.868, "Sec. 10"),
    PaperValue("fig20a.ts_vs_eb_pct", "peak tau3 TS vs EB, constant T_vert", "%", -49.3, "Sec. 10, Fig. 20a"),
    PaperValue("fig20a.ls_vs_eb_pct", "peak tau3 LS vs EB, constant T_vert", "%", -62.7, "Sec. 10, Fig. 20a"),
    PaperValue("fig20b.ts_vs_eb_pct", "peak tau3 TS vs EB, T_vert by phase", "%", -52.6, "Sec. 10, Fig. 20b"),
    PaperValue("fig20b.ls_vs_eb_pct", "peak tau3 LS vs EB, T_vert by phase", "%", -66.6, "Sec. 10, Fig. 20b"),
]

#: The printed values by id.
PAPER: dict[str, PaperValue] = {v.id: v for v in _VALUES}


def paper_value(key: str) -> float:
    """The printed number with id ``key`` (raises ``KeyError`` with the known ids)."""
    try:
        return PAPER[key].value
    except KeyError:
        raise KeyError(f"no printed value {key!r}; known: {sorted(PAPER)}") from None
