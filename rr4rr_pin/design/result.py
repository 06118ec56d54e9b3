"""The result of a spring design: the device, its objective, how it was found and what binds it."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..balancing.base import Balancing

#: The unit of the slacks of an LS design's constraints (:func:`~rr4rr_pin.design.packaging.all_constraints`).
SLACK_UNIT = (
    "each constraint's own: m (lengths, clearances), N (force), N/m (stiffness), m^2 (C), - (stretch)"
)
#: By how much [-, a fraction of the objective] a reference must beat the design to be noted: above
#: the optimizer's relative tolerance (1e-10), so that a tie is not reported as a loss.
NOTE_MARGIN = 1e-9


@dataclass(frozen=True)
class SpringDesign:
    """A spring chosen for a task mix.

    Attributes:
        device: the spring (a :class:`~rr4rr_pin.balancing.TorsionalSpring` or
            :class:`~rr4rr_pin.balancing.LinearSpring`).
        objective: the objective's name (``"ICE"``).
        unit: the objective's unit.
        value: the objective at the design.
        parameters: the spring's parameters by name, SI units, angles in rad.
        references: the objective of ``"WB"``, ``"EB"`` and the spring tuned to
            ``T_n = T_vert`` (``"tuned"``) on the same mix.
        metrics: every metric of the objective at the design, weighted over the mix.
        start: the objective at the least-squares start.
        grid_best: the best objective on the brute-force grid (TS) or over the starts (LS).
        grid_gap: ``(grid_best - value) / |value|`` [-]; >= 0 when nothing on the grid beats the design.
        active: the constraints and bounds active at the design (names).
        evaluations: objective evaluations (candidates) spent.
        seconds: wall time [s].
        extra: the LS's length and force ranges and slacks, the coil sized for it.
        reference_breaks: for a reference spring outside the design's box (the tuned one), each
            constraint it violates and its slack (< 0; units of :func:`breaks_text`): the
            references are evaluated on the same robot, mix and constraint set as the design.
    """

    device: Balancing
    objective: str
    unit: str
    value: float
    parameters: dict[str, float]
    references: dict[str, float]
    metrics: dict[str, float]
    start: float
    grid_best: float
    grid_gap: float
    active: tuple[str, ...] = ()
    evaluations: int = 0
    seconds: float = 0.0
    extra: dict[str, Any] = field(default_factory=dict)
    reference_breaks: dict[str, dict[str, float]] = field(default_factory=dict)

    @property
    def vs_eb(self) -> float:
        """Change of the objective w.r.t. exact balancing, a fraction of EB [-] (negative: better)."""
        return (self.value - self.references["EB"]) / self.references["EB"]

    @property
    def vs_eb_pct(self) -> float:
        """:attr:`vs_eb` in percent [%], for text."""
        return 100.0 * self.vs_eb

    @property
    def notes(self) -> tuple[str, ...]:
        """Each reference that does better than the design, and what stops the design reaching it.

        The design is the best spring of its kind in its box; WB (no spring) and EB (exact
        balancing) are other devices, and the spring tuned to resonance may lie outside
        the box. A reference better by more than :data:`NOTE_MARGIN` is reported, with the
        box's active constraints when they bind (the box excludes the better spring), else
        the statement that no spring of this kind in the box reaches it.
        """
        what = {"WB": "WB (no spring)", "EB": "EB (exact balancing)"}
        why = (
            f"the box binds it ({', '.join(self.active)})"
            if self.active
            else f"no {self.device.label} in the box reaches it"
        )
        out = []
        for name, ref in self.references.items():
            if not (np.isfinite(ref) and ref < self.value - NOTE_MARGIN * abs(self.value)):
                continue
            breaks = self.reference_breaks.get(name, {})
            reason = f"it is outside the box ({breaks_text(breaks)})" if breaks else why
            if name == "tuned" and not breaks:
                reason = "a spring inside the box beats the optimum: the search missed it"
            out.append(
                f"worse than {what.get(name, f'the {self.device.label} tuned to resonance')}: "
                f"{ref:.6g} {self.unit} < {self.value:.6g} {self.unit}; {reason}"
            )
        return tuple(out)

    def to_dict(self) -> dict[str, Any]:
        """A JSON-ready summary: ``balancing`` (the spring, as every command prints a device), the rest.

        ``balancing`` holds its label, title and ``parameters`` by name (SI, rad), as
        ``simulate`` and ``energy`` print a device; ``objective`` is its value.

        Keys with numbers have their units in :meth:`units` (the objective's, the coil's) and
        :mod:`rr4rr_pin.units`; ``vs_EB`` is a fraction of EB.
        """
        from ..balancing.registry import entry

        return {
            "balancing": {
                "label": self.device.label,
                "title": entry(self.device.label).title,
                "parameters": dict(self.parameters),
            },
            "objective": self.value,
            "objective_name": self.objective,
            "references": dict(self.references),
            "reference_breaks": {k: dict(v) for k, v in self.reference_breaks.items()},
            "metrics": dict(self.metrics),
            "vs_EB": self.vs_eb,
            "start": self.start,
            "grid_best": self.grid_best,
            "grid_gap": self.grid_gap,
            "active": list(self.active),
            "notes": list(self.notes),
            "evaluations": self.evaluations,
            "seconds": self.seconds,
            **{k: _plain(v) for k, v in self.extra.items()},
        }

    def units(self) -> dict[str, str]:
        """The units of :meth:`to_dict`'s keys that this design owns: its objective's and its coil's."""
        from .sizing import UNITS

        own = {k: self.unit for k in ("objective", "references", "start", "grid_best")}
        own["reference_breaks"] = SLACK_UNIT
        own |= {"length_range": "m", "force_range": "N", "slack": SLACK_UNIT}
        return own | (UNITS if "coil" in self.extra else {})


def breaks_text(breaks: dict[str, float]) -> str:
    """``"never slack over the stroke by 0.0118 m, max force by 45.6 N"``: each violation and its margin.

    An LS's constraints have the units of :func:`~rr4rr_pin.design.packaging.slack_unit`; a TS's
    box bounds are on ``k_ts`` [N m/rad] and ``theta3n`` [rad].
    """
    from .packaging import slack_unit

    def unit(name: str) -> str:
        if name.startswith("k_ts"):
            return "N m/rad"
        if name.startswith("theta3n"):
            return "rad"
        return slack_unit(name)

    return ", ".join(f"{name} by {-v:.4g} {unit(name)}" for name, v in breaks.items())


def _plain(value: Any) -> Any:
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, (np.floating, np.integer)):
        return value.item()
    return value
