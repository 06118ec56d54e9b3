"""Result entries: a computed number next to the paper's printed one."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from .values import PAPER


@dataclass(frozen=True)
class Entry:
    """One reproduced number.

    Attributes:
        id: stable id; when the paper prints this quantity, the id of
            :data:`rr4rr_pin.paper_values.PAPER`.
        quantity: what it is.
        unit: its unit.
        computed: the value this package computes.
        paper: the printed value, or ``None`` when the paper prints none.
        note: why the two differ, when they do (an erratum reference).
    """

    id: str
    quantity: str
    unit: str
    computed: float
    paper: float | None = None
    note: str = ""

    @property
    def rel_diff(self) -> float | None:
        """``(computed - paper) / |paper|``, or ``None`` without a printed value."""
        if self.paper is None or self.paper == 0:
            return None
        return (self.computed - self.paper) / abs(self.paper)

    def to_dict(self) -> dict[str, Any]:
        """The JSON form: ``{id, quantity, unit, paper, computed, rel_diff, note}``."""
        return {
            "id": self.id,
            "quantity": self.quantity,
            "unit": self.unit,
            "paper": self.paper,
            "computed": self.computed,
            "rel_diff": self.rel_diff,
            "note": self.note,
        }


def compared(key: str, computed: float, note: str = "") -> Entry:
    """An :class:`Entry` for a printed quantity, labelled from the paper table."""
    printed = PAPER[key]
    return Entry(key, printed.quantity, printed.unit, float(computed), printed.value, note)


@dataclass
class StudyResult:
    """What one study produces: entries, figure data and validation numbers."""

    entries: list[Entry] = field(default_factory=list)
    figures: dict[str, Any] = field(default_factory=dict)
    validation: dict[str, float] = field(default_factory=dict)
    data: dict[str, Any] = field(default_factory=dict)
