"""The last printed digit: when a value within tolerance still prints otherwise, and why.

A percentage within its 0.1-point tolerance may print another last digit than the paper's (2.153
prints 2.15, the paper 2.16). :func:`misprinted` finds those; :func:`derived_note` gives the
computed account of a percentage the paper derives from its own printed, rounded values (Table 1:
a peak over the release angle, a period over the printed T_n), so that every such entry says why.
"""

from __future__ import annotations

from dataclasses import replace

from .results import Entry
from .values import PAPER


def decimals(printed: float) -> int:
    """The decimals the paper prints ``printed`` with (``-66.6``: 1, ``0.03``: 2)."""
    text = repr(float(printed))
    return len(text.split(".")[1].rstrip("0")) if "." in text else 0


def half_digit(printed: float) -> float:
    """Half a unit of the printed value's last digit: "about -51 %" is met within 0.5 point."""
    return 0.5 * 10.0 ** -decimals(printed)


def prints_as(value: float, printed: float) -> bool:
    """Whether ``value`` rounds to ``printed`` at the printed digits (half a unit either way)."""
    return abs(value - printed) <= half_digit(printed) + 1e-12


def misprinted(entry: Entry) -> bool:
    """A compared percentage within tolerance that does not round to the printed value."""
    return bool(entry.ok) and entry.unit.startswith("%") and not prints_as(entry.computed, entry.paper or 0.0)


def ratio_pct(numerator: str | float, denominator: str | float) -> float:
    """``100 (a / b - 1)`` [%] of two printed values (ids of :data:`PAPER`) or numbers."""
    a = PAPER[numerator].value if isinstance(numerator, str) else numerator
    b = PAPER[denominator].value if isinstance(denominator, str) else denominator
    return 100.0 * (a / b - 1.0)


def derived_note(entry: Entry, numerator: str | float, denominator: str | float, words: str) -> Entry:
    """``entry`` with the account of its last digit when it is :func:`misprinted`.

    The paper's percentage is :func:`ratio_pct` of its own printed (rounded) values; when that
    gives the printed digits, the entry's note says so and shows ours beside it. Otherwise the
    entry is returned as it is (a note would not explain it).
    """
    if not misprinted(entry):
        return entry
    paper = ratio_pct(numerator, denominator)
    if not prints_as(paper, entry.paper or 0.0):
        return entry
    digits = decimals(entry.paper or 0.0)
    shown = [PAPER[x].value if isinstance(x, str) else x for x in (numerator, denominator)]
    note = (
        f"rounding: the paper's percentage is that of its printed {words}, "
        f"100 ({shown[0]:g} / {shown[1]:g} - 1) = {paper:.{digits + 2}f}, which prints {entry.paper:g}; "
        f"ours, {entry.computed:.{digits + 2}f}, is that of the unrounded values"
    )
    return replace(entry, note=(entry.note + "; " if entry.note else "") + note)
