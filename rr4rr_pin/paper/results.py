"""Result entries: a computed number next to the paper's printed one, and the rule that compares them.

The tolerance of a comparison is decided here only (:func:`tolerance`); the
report's table and ``results.json`` both read :attr:`Entry.tolerance` and
:attr:`Entry.status`.
"""

from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass, field, replace
from typing import Any

from .values import PAPER, PaperValue

#: Relative tolerance of a printed value that is not a percentage [-]: the paper prints 3-5
#: significant digits and reads some values off its figures, so 0.5 % separates agreement from
#: a real difference (every value that differs by more is explained in a note or the errata).
RELATIVE_TOLERANCE = 5e-3
#: Tolerance of a printed percentage [percentage points]: percentages are compared in points, not in
#: percent of a percent; 0.1 point is the last digit the paper prints for most of them.
POINTS_TOLERANCE = 0.1

#: The statuses of an entry, in the order of the report's summary.
STATUSES = ("ok", "explained", "investigated", "unexplained", "reference")
#: What the note of an entry outside its tolerance gives: an explanation (an erratum, a rounding),
#: a computed account that finds no single cause (``investigated``), or only what was checked.
ACCOUNTS = ("explained", "investigated", "unexplained")


def tolerance(printed: PaperValue) -> float:
    """The largest ``|computed - printed|`` that counts as agreement, in the printed value's unit.

    Percentages (units starting with ``%``) within :data:`POINTS_TOLERANCE`
    points, every other value within :data:`RELATIVE_TOLERANCE` of itself.
    """
    if printed.unit.startswith("%"):
        return POINTS_TOLERANCE
    return RELATIVE_TOLERANCE * abs(printed.value)


@dataclass(frozen=True)
class Entry:
    """One reproduced number.

    Attributes:
        id: stable id; when the paper prints this quantity, the id of
            :data:`rr4rr_pin.paper.values.PAPER`.
        quantity: what it is.
        unit: its unit.
        computed: the value this package computes.
        paper: the printed value, or ``None`` when the paper prints none.
        note: why the two differ, when they do (an erratum reference), or what was checked.
        tolerance: the largest ``|computed - paper|`` that counts as agreement [unit];
            ``None`` when the printed value is shown for reference only (another robot).
        account: what the note gives for a difference beyond the tolerance (:data:`ACCOUNTS`):
            ``"explained"`` (its cause), ``"investigated"`` (a computed account: where the model
            meets the printed value, and which readings were computed, with no single cause),
            ``"unexplained"`` (what was checked).
    """

    id: str
    quantity: str
    unit: str
    computed: float
    paper: float | None = None
    note: str = ""
    tolerance: float | None = None
    account: str = "explained"

    def __post_init__(self) -> None:
        if self.account not in ACCOUNTS:
            raise ValueError(f"account must be one of {ACCOUNTS}, got {self.account!r}")

    @property
    def rel_diff(self) -> float | None:
        """``(computed - paper) / |paper|``, or ``None`` without a printed value."""
        if self.paper is None or self.paper == 0:
            return None
        return (self.computed - self.paper) / abs(self.paper)

    @property
    def diff(self) -> float | None:
        """``computed - paper`` [unit; points for percentages], or ``None`` without a printed value."""
        return None if self.paper is None else self.computed - self.paper

    @property
    def ok(self) -> bool | None:
        """Whether the computed value agrees with the printed one; ``None`` when not compared."""
        if self.paper is None or self.tolerance is None:
            return None
        return abs(self.computed - self.paper) <= self.tolerance

    @property
    def status(self) -> str:
        """``ok``; beyond tolerance its :attr:`account` (``unexplained`` without a note); ``reference``."""
        if self.ok is None:
            return "reference"
        if self.ok:
            return "ok"
        return self.account if self.note else "unexplained"

    def as_reference(self) -> Entry:
        """The entry for another robot: the paper's value kept for reference, not compared, no note."""
        return replace(self, note="", tolerance=None, account="explained")

    def to_dict(self) -> dict[str, Any]:
        """The JSON form: the fields, ``rel_diff``, ``diff``, ``ok`` and ``status``."""
        return {
            "id": self.id,
            "quantity": self.quantity,
            "unit": self.unit,
            "paper": self.paper,
            "computed": self.computed,
            "diff": self.diff,
            "rel_diff": self.rel_diff,
            "tolerance": self.tolerance,
            "ok": self.ok,
            "status": self.status,
            "note": self.note,
        }


def compared(key: str, computed: float, note: str = "", account: str = "explained") -> Entry:
    """An :class:`Entry` for a printed quantity: labelled from the paper table, with its :func:`tolerance`."""
    printed = PAPER[key]
    tol = tolerance(printed)
    return Entry(key, printed.quantity, printed.unit, float(computed), printed.value, note, tol, account)


def summary(entries: list[Entry]) -> dict[str, int]:
    """Counts of the entries by status, and ``compared``: those with a tolerance."""
    counts = Counter(e.status for e in entries)
    out = {"compared": sum(counts[s] for s in ("ok", *ACCOUNTS))}
    return out | {s: counts[s] for s in STATUSES}


@dataclass(frozen=True)
class Table:
    """A table of a study beyond its entries (e.g. readings x values), for the report and ``results.json``.

    Attributes:
        title: what it shows.
        columns: ``(key, heading)`` of each column; every row has a value for each key.
        rows: the rows: numbers, text, or lists of them.
        units: the unit of each column key (``-`` for text).
        note: how to read it.
    """

    title: str
    columns: tuple[tuple[str, str], ...]
    rows: tuple[dict[str, Any], ...]
    units: dict[str, str]
    note: str = ""

    def to_dict(self) -> dict[str, Any]:
        """The JSON form: title, note, column keys and headings, rows (NaN as ``null``), units."""
        return {
            "title": self.title,
            "note": self.note,
            "columns": [{"key": k, "heading": h} for k, h in self.columns],
            "rows": [_json_safe(row) for row in self.rows],
            "units": dict(self.units),
        }


def _json_safe(value: Any) -> Any:
    """``value`` with every non-finite float as ``None`` (``results.json`` is strict JSON)."""
    if isinstance(value, dict):
        return {k: _json_safe(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_json_safe(v) for v in value]
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


@dataclass
class StudyResult:
    """What one study produces: entries, figure data, validation numbers, data sets and tables."""

    entries: list[Entry] = field(default_factory=list)
    figures: dict[str, Any] = field(default_factory=dict)
    validation: dict[str, float] = field(default_factory=dict)
    data: dict[str, Any] = field(default_factory=dict)
    tables: dict[str, Table] = field(default_factory=dict)
