r"""Section 9's quoted resonance values (Fig. 19): a computed account of the four this model misses.

For each quoted value (:data:`~rr4rr_pin.paper.readings.QUOTES`) the study computes where the model
meets it: the ``T_vert`` on the resonance diagonal :math:`T_n = T_{vert}` (the first crossing
above 0.4 s), and at :math:`T_{vert} = 0.4` s the rise :math:`h_t`, the gravity :math:`g` and the
natural period :math:`T_n` (off resonance, either side) that would give it. Then it evaluates
every reading of :data:`~rr4rr_pin.paper.readings.READINGS` on the four values, and on what the
same reading does elsewhere in the paper: the tunings of Sections 5.3 and 10, the four Fig. 20
percentages and the Fig. 18 thresholds at :math:`T_{vert} = 1` s (with Section 9's statements on
them). Roots are bracketed on a grid and refined by Brent's method.
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Any

import numpy as np

from ..errors import ParameterError, UnreachableError
from ..robot.model import Robot
from ..robot.params import RobotParams
from .consequences import ELSEWHERE, consequences, what_consequences_read
from .reading_plots import fig19_readings
from .readings import (
    QUOTED_T_VERT,
    QUOTES,
    READINGS,
    Quote,
    Reading,
    Setting,
    quote_value,
    quote_values,
    scenario,
)
from .results import StudyResult, Table, compared
from .roots import ROOT_XTOL, first_root, nearest_root, roots_around
from .roundings import half_digit
from .values import PAPER

#: The grids the crossings are bracketed on: ``(start, stop, step)``.
DIAGONAL_GRID = (QUOTED_T_VERT, 2.2, 0.05)
RISE_GRID = (0.02, 0.5, 0.02)
GRAVITY_GRID = (0.5, 40.0, 2.0)
PERIOD_GRID = (0.2, 1.6, 0.025)


def crossings(setting: Setting, quote: Quote) -> dict[str, Any]:
    """Where the model meets ``quote``: T_vert on the diagonal, and h, g, T_n at T_vert = 0.4 s."""
    printed = PAPER[quote.key].value
    start, stop, step = DIAGONAL_GRID

    def at(s: Setting, T_n: float | None = None) -> float:
        return quote_value(s, quote, QUOTED_T_VERT, T_n) - printed

    fixed = scenario(setting, quote.trajectory, quote.stop_ratio, QUOTED_T_VERT)
    return {
        "T_vert": first_root(
            lambda tv: quote_value(setting, quote, tv) - printed, np.arange(start, stop + 1e-12, step)
        ),
        "rise": nearest_root(lambda h: at(replace(setting, rise=h)), setting.rise, RISE_GRID, ROOT_XTOL),
        "g": nearest_root(
            lambda g: at(replace(setting, params=replace(setting.params, g=g))),
            setting.params.g,
            GRAVITY_GRID,
            ROOT_XTOL,
        ),
        "T_n": roots_around(
            lambda tn: fixed.value(quote.spring, quote.index, tn) - printed, QUOTED_T_VERT, PERIOD_GRID
        ),
    }


def evaluate(reading: Reading, params: RobotParams) -> dict[str, Any]:
    """One row of the hypothesis table: the four values, what is met, and the reading elsewhere."""
    setting, note = reading.build(params)
    both = {q.key: quote_values(setting, q) for q in QUOTES}
    values = {q.key: both[q.key][q.spring] for q in QUOTES}
    other = {q.key: both[q.key][q.other] for q in QUOTES}
    met = [k for k, v in values.items() if abs(v - PAPER[k].value) <= half_digit(PAPER[k].value)]
    other_results = consequences(what_consequences_read(setting))
    return {
        "reading": reading.key,
        "label": reading.label,
        "kind": reading.kind,
        "partial": reading.partial,
        "note": note,
        "values": values,
        "other_spring": other,
        "met": met,
        "elsewhere": other_results["values"],
        "fig18": other_results["fig18"],
        "fig18_statements": other_results["fig18_statements"],
    }


def broken(row: dict[str, Any], package: dict[str, Any]) -> list[str]:
    """The printed values elsewhere the reading moves out of tolerance (or further out), and Fig. 18."""
    out = []
    for key in ELSEWHERE:
        entry, base = compared(key, row["elsewhere"][key]), compared(key, package["elsewhere"][key])
        moved = abs(entry.computed - base.computed) > 1e-9 * max(1.0, abs(base.computed))
        if moved and not entry.ok and (base.ok or abs(entry.diff) > abs(base.diff)):  # type: ignore[arg-type]
            out.append(key)
    out += [f"fig18.{k}" for k, holds in row["fig18_statements"].items() if not holds]
    return out


def _row_or_reason(reading: Reading, params: RobotParams) -> dict[str, Any]:
    """:func:`evaluate`, or the row of a reading this robot cannot perform (an unreachable task)."""
    try:
        return evaluate(reading, params)
    except (ParameterError, UnreachableError) as err:
        nan = {q.key: math.nan for q in QUOTES}
        return {
            "reading": reading.key,
            "label": reading.label,
            "kind": reading.kind,
            "partial": reading.partial,
            "note": f"not computed on this robot: {err}",
            "values": nan,
            "other_spring": nan,
            "met": [],
            "elsewhere": {k: math.nan for k in ELSEWHERE},
            "fig18": {},
            "fig18_statements": {},
        }


def quote_note(quote: Quote, cross: dict[str, Any], rows: list[dict[str, Any]], other: float) -> str:
    """The account of one quoted value in words: where the model meets it, which readings do."""
    t_n = " / ".join(f"{x:.3f}" for x in cross["T_n"] if math.isfinite(x)) or "none in 0.2-1.6"
    meeting = [
        r["reading"] + (" (" + r["note"] + ")" if r["note"] else "") for r in rows if quote.key in r["met"]
    ]
    spring = f"{quote.spring}; {quote.other} gives {other:.2f}. " if quote.other != quote.spring else ""
    printed = PAPER[quote.key].value
    others = [r for r in rows[1:] if math.isfinite(r["values"][quote.key])]
    near = min(others, key=lambda r: abs(r["values"][quote.key] - printed)) if others else None
    nearest = f"; the nearest: {near['reading']} ({near['values'][quote.key]:.2f})" if near else ""
    return (
        f"investigated: {spring}No single reading of the paper meets the four quoted values "
        f"({len(rows)} computed, table 'fig19_readings'). The model meets this one on the resonance "
        f"diagonal at T_vert = {cross['T_vert']:.3f} s instead of 0.4 s; at T_vert = 0.4 s it needs "
        f"h_t = {cross['rise']:.3f} m (not 0.2), g = {cross['g']:.2f} m/s^2, or T_n = {t_n} s off "
        f"resonance. Readings that meet it (within half its last digit): "
        f"{', '.join(meeting) or 'none'}{nearest} (docs/errata.md, Section 9)"
    )


def _value_columns() -> tuple[tuple[str, str], ...]:
    return tuple((q.key, f"{q.key} (printed {PAPER[q.key].value:g})") for q in QUOTES)


def readings_table(rows: list[dict[str, Any]]) -> Table:
    """The hypothesis table: readings x the four values, what each meets and breaks elsewhere."""
    package = rows[0]
    flat = []
    for row in rows:
        flat.append(
            {
                "reading": row["reading"],
                "label": row["label"],
                "kind": row["kind"] + (", partial" if row["partial"] else ""),
                **row["values"],
                "met": row["met"],
                "breaks": broken(row, package) if row["fig18_statements"] else ["not computed"],
                "note": row["note"],
                "elsewhere": row["elsewhere"],
                "fig18": row["fig18"],
                "other_spring": row["other_spring"],
            }
        )
    columns = (
        ("reading", "reading"),
        ("kind", "kind"),
        *_value_columns(),
        ("met", "met"),
        ("breaks", "breaks elsewhere"),
        ("note", "note"),
    )
    units = {q.key: PAPER[q.key].unit for q in QUOTES} | {
        "reading": "-",
        "label": "-",
        "kind": "-",
        "met": "-",
        "breaks": "-",
        "note": "-",
        "elsewhere": "each printed value's own unit (rr4rr_pin.paper.values.PAPER)",
        "fig18": "s (threshold T_n at T_vert = 1 s, trajectory S)",
        "other_spring": "% of WB",
    }
    note = (
        "Each row is one reading of Section 9 (rr4rr_pin.paper.readings.READINGS), computed at "
        "T_n = T_vert = 0.4 s. 'met': the quoted values within half their last printed digit. "
        "'breaks elsewhere': the printed values of Sections 5.3 and 10 and Fig. 20 that the reading "
        "moves out of tolerance (or further out), and Section 9's statements on Fig. 18 it breaks "
        "(fig18.stops_widen_eb, fig18.ls_wider_with_stops). 'partial': a reading that touches only "
        "the normalization of Fig. 19."
    )
    return Table("Fig. 19 at T_vert = 0.4 s: the readings of the paper", columns, tuple(flat), units, note)


def crossings_table(cross: dict[str, dict[str, Any]], values: dict[str, float]) -> Table:
    """Where the model meets each quoted value: T_vert on the diagonal; h, g, T_n at T_vert = 0.4 s."""
    rows = tuple(
        {
            "value": key,
            "printed": PAPER[key].value,
            "computed": values[key],
            "T_vert": c["T_vert"],
            "rise": c["rise"],
            "g": c["g"],
            "T_n_below": c["T_n"][0],
            "T_n_above": c["T_n"][1],
        }
        for key, c in cross.items()
    )
    columns = (
        ("value", "value"),
        ("printed", "printed"),
        ("computed", "computed at 0.4 s"),
        ("T_vert", "T_vert on T_n = T_vert"),
        ("rise", "h_t at 0.4 s"),
        ("g", "g at 0.4 s"),
        ("T_n_below", "T_n < 0.4 s"),
        ("T_n_above", "T_n > 0.4 s"),
    )
    units = {
        "value": "-",
        "printed": "% of WB",
        "computed": "% of WB",
        "T_vert": "s",
        "rise": "m",
        "g": "m/s^2",
        "T_n_below": "s",
        "T_n_above": "s",
    }
    note = (
        "The settings at which the model meets each printed value, one change at a time: the first "
        "T_vert above 0.4 s on the resonance diagonal; at T_vert = T_n = 0.4 s the rise h_t and the "
        "gravity g nearest the paper's (0.2 m, 9.81 m/s^2); at T_vert = 0.4 s the natural periods "
        "either side of resonance. Empty: none on the searched range."
    )
    return Table("Fig. 19: where the model meets each quoted value", columns, rows, units, note)


def resonance_study(robot: Robot) -> StudyResult:
    """Section 9, Fig. 19 at T_vert = 0.4 s: the four quoted values, where the model meets each, readings.

    The entries compare the four values at ``T_n = T_vert = 0.4 s`` (this package's reading, equal
    to the design maps' resonance section) with their account (status ``investigated``); the
    tables hold the crossings and the readings; the figure shows each reading against the print.
    """
    params = robot.params
    base = Setting(params=params)
    rows = [_row_or_reason(r, params) for r in READINGS]
    package = rows[0]
    cross = {q.key: crossings(base, q) for q in QUOTES}
    out = StudyResult()
    for q in QUOTES:
        note = quote_note(q, cross[q.key], rows, package["other_spring"][q.key])
        out.entries.append(compared(q.key, package["values"][q.key], note, account="investigated"))
    out.tables["fig19_readings"] = readings_table(rows)
    out.tables["fig19_crossings"] = crossings_table(cross, package["values"])
    out.figures["fig19_readings"] = fig19_readings(rows, [(q.key, PAPER[q.key].value) for q in QUOTES])
    return out
