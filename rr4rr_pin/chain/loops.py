"""The loop description of a closed chain: the sidecar file beside its open-chain URDF.

A URDF can only describe a tree. A closed chain is given as the URDF of its
*open-chain equivalent* (the loops cut open at one joint each) plus a small
description of how to close it again, in the spirit of the extended-URDF
sidecar of Gepetto's toolbox-parallel-robots. The sidecar is TOML (or YAML)::

    # four_bar.loop.toml, beside four_bar.urdf
    urdf = "four_bar.urdf"          # optional: the URDF, relative to this file
    actuated = ["crank"]            # the actuated joints (1-DoF each), in order

    [[loop]]
    name = "coupler-rocker"         # a label
    frame_a = "cut_coupler"         # a frame on one side of the cut
    frame_b = "cut_rocker"          # the frame it must meet on the other side
    type = "point"                  # "point": the origins coincide (a cut revolute pivot);
                                    # "weld": the frames coincide (a cut rigid joint)

Every joint that is not actuated is passive: it follows from the loop closure.

The chain's assembly branch is fixed by continuation from one closed tree
configuration, its *reference*: the zero configuration ``pin.neutral`` (so a
URDF should be written to assemble there), or the optional top-level key::

    reference = [0.0, 0.7751933733103613, 1.369438406004566]   # crank, coupler_pin, rocker_pivot

of ``nq`` numbers [rad or m]: the tree configuration in Pinocchio's ``q``
order (:func:`q_order` lists it), on the wanted branch (here the open branch
of the example four-bar written with all its joint origins at zero angle). Newton closes it at
load time, so it need only be near a closed configuration. A ``reference=``
argument in Python overrides it. The page ``docs/chains.md`` walks through it all.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ..checks import shown, table, vector
from ..errors import ParameterError
from ..tables import read_table

if TYPE_CHECKING:
    import pinocchio as pin

LOOP_TYPES = ("point", "weld")
#: The top-level keys of a sidecar.
KEYS = ("urdf", "actuated", "loop", "reference")
#: The keys of a ``[[loop]]`` table.
LOOP_KEYS = ("name", "frame_a", "frame_b", "type")
#: Joints listed in full by :func:`q_order` (a longer model is shortened in the middle).
Q_ORDER_SHOWN = 8


def q_order(model: pin.Model, most: int = Q_ORDER_SHOWN) -> str:
    """The joint order of a model's configuration ``q``: each joint's name and its ``q`` indices.

    Pinocchio orders ``q`` by joint index (the tree order of the URDF, depth
    first), joint ``j`` holding ``q[idx_qs[j] : idx_qs[j] + nqs[j]]``. A
    model of more than ``most`` joints is shortened to its first ``most - 1``
    and its last. The shipped four-bar gives
    ``"crank q[0], coupler_pin q[1], rocker_pivot q[2]"``; a continuous
    (unbounded revolute) joint holds two entries, ``(cos, sin)``: ``"rocker_pivot q[2:4]"``.
    """
    names = []
    for j in range(1, model.njoints):
        i, n = model.idx_qs[j], model.nqs[j]
        if n:
            names.append(f"{model.names[j]} q[{i}]" if n == 1 else f"{model.names[j]} q[{i}:{i + n}]")
    if len(names) > most:
        names = [*names[: most - 1], f"... ({len(names) - most} more)", names[-1]]
    return ", ".join(names)


def reference_hint(model: pin.Model) -> str:
    """How to give a reference configuration of ``model``: the end of every reference error."""
    return (
        f"give a tree configuration on the wanted assembly branch, nq = {model.nq} values [rad or m] "
        f"in Pinocchio's q order ({q_order(model)}): in the loop file, reference = [...]; in Python, "
        "ClosedChain.from_files(..., reference=q) or ClosedChain(model, description, reference=q)"
    )


def reference_values(value: Any, name: str = "reference") -> tuple[float, ...]:
    """A reference configuration as a tuple of finite numbers [rad or m] (a list, tuple or 1-D array).

    Raises:
        ParameterError: not a non-empty list of numbers, or a number that is not finite.
    """
    if isinstance(value, np.ndarray) and value.ndim == 1:
        value = value.tolist()
    if not isinstance(value, (list, tuple)) or not value:
        raise ParameterError(
            f"{name} must be a list of nq numbers [rad or m] (the tree configuration in Pinocchio's "
            f"q order), got {shown(value)}"
        )
    return vector(value, name, len(value), unit="rad or m")


@dataclass(frozen=True)
class LoopConstraint:
    """One cut of the chain.

    Attributes:
        name: a label.
        frame_a: frame on one side of the cut.
        frame_b: frame on the other side.
        kind: ``"point"`` (origins coincide, Pinocchio ``CONTACT_3D``) or
            ``"weld"`` (frames coincide, ``CONTACT_6D``).
    """

    name: str
    frame_a: str
    frame_b: str
    kind: str = "point"

    def __post_init__(self) -> None:
        if self.kind not in LOOP_TYPES:
            raise ParameterError(f"loop {self.name!r}: type must be one of {LOOP_TYPES}, got {self.kind!r}")
        for key in ("name", "frame_a", "frame_b"):
            if not isinstance(getattr(self, key), str) or not getattr(self, key):
                raise ParameterError(f"loop {key} must be a non-empty string, got {getattr(self, key)!r}")


@dataclass(frozen=True)
class LoopDescription:
    """How to close an open-chain URDF: its loops and its actuated joints.

    Attributes:
        actuated: names of the actuated joints, in the order of the actuated
            coordinates ``theta``.
        loops: the cuts.
        urdf: the URDF file, if the description names one (absolute, or
            relative to the description's own file when loaded).
        reference: a tree configuration (nq,) [rad or m] in Pinocchio's ``q``
            order on the wanted assembly branch, or ``None`` for the zero
            configuration ``pin.neutral`` (its length is checked against the
            model's ``nq`` by :class:`~rr4rr_pin.chain.closed_chain.ClosedChain`).
    """

    actuated: tuple[str, ...]
    loops: tuple[LoopConstraint, ...]
    urdf: Path | None = None
    reference: tuple[float, ...] | None = None

    def __post_init__(self) -> None:
        if self.reference is not None:
            object.__setattr__(self, "reference", reference_values(self.reference))
        for name, kind in (("actuated", str), ("loops", LoopConstraint)):
            items = getattr(self, name)
            if not isinstance(items, (tuple, list)) or not all(isinstance(v, kind) for v in items):
                raise ParameterError(f"{name} must be a tuple of {kind.__name__}, got {shown(items)}")
        if not self.actuated:
            raise ParameterError("a loop description needs at least one actuated joint")
        if len(set(self.actuated)) != len(self.actuated):
            raise ParameterError(f"actuated joints must be distinct, got {list(self.actuated)}")
        if not self.loops:
            raise ParameterError("a loop description needs at least one [[loop]]")

    @classmethod
    def from_dict(
        cls, data: dict[str, Any], base: Path | None = None, source: str = "loop description"
    ) -> LoopDescription:
        """Build from a parsed sidecar; ``base`` resolves a relative ``urdf`` path."""
        data = table(data, source, KEYS)
        actuated = data.get("actuated")
        if not isinstance(actuated, list) or not all(isinstance(a, str) for a in actuated):
            raise ParameterError(f"{source}: actuated must be a list of joint names, got {actuated!r}")
        raw = data.get("loop")
        if not isinstance(raw, list) or not raw:
            raise ParameterError(f"{source}: needs at least one [[loop]] table, got {raw!r}")
        loops = []
        for i, entry in enumerate(raw):
            if not isinstance(entry, dict):
                raise ParameterError(f"{source}: loop {i} must be a table, got {entry!r}")
            extra = sorted(set(entry) - set(LOOP_KEYS))
            if extra:
                top = [key for key in extra if key in KEYS]  # written after a [[loop]], so inside it
                hint = f"; {top[0]} is a top-level key: put it before the first [[loop]]" if top else ""
                raise ParameterError(
                    f"{source}: loop {i} has unknown key(s) {extra}; valid keys: {list(LOOP_KEYS)}{hint}"
                )
            try:
                loops.append(
                    LoopConstraint(
                        entry.get("name", f"loop{i}"),
                        entry["frame_a"],
                        entry["frame_b"],
                        entry.get("type", "point"),
                    )
                )
            except KeyError as err:
                raise ParameterError(f"{source}: loop {i} needs {err.args[0]!r}") from None
        urdf = data.get("urdf")
        path = None
        if urdf is not None:
            if not isinstance(urdf, str):
                raise ParameterError(f"{source}: urdf must be a path, got {urdf!r}")
            path = Path(urdf) if base is None else base / urdf
        reference = data.get("reference")
        if reference is not None:
            reference = reference_values(reference, f"{source}: reference")
        return cls(tuple(actuated), tuple(loops), path, reference)

    @classmethod
    def load(cls, path: str | Path) -> LoopDescription:
        """Read a sidecar file (``.toml``, ``.yaml`` or ``.yml``).

        Raises:
            ParameterError: missing or unparsable file, or an invalid description.
        """
        path = Path(path)
        data = read_table(path, "loop description")
        return cls.from_dict(data, path.parent, str(path))

    def to_toml(self) -> str:
        """The sidecar text of this description (``urdf`` as given)."""
        lines = []
        if self.urdf is not None:
            lines.append(f'urdf = "{self.urdf.as_posix()}"')
        lines.append("actuated = [" + ", ".join(f'"{a}"' for a in self.actuated) + "]")
        if self.reference is not None:
            lines.append("reference = [" + ", ".join(repr(x) for x in self.reference) + "]")
        for lp in self.loops:
            lines += [
                "",
                "[[loop]]",
                f'name = "{lp.name}"',
                f'frame_a = "{lp.frame_a}"',
                f'frame_b = "{lp.frame_b}"',
                f'type = "{lp.kind}"',
            ]
        return "\n".join(lines) + "\n"
