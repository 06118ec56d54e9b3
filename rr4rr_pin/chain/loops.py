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
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..errors import ParameterError
from ..files import read_table

LOOP_TYPES = ("point", "weld")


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
    """

    actuated: tuple[str, ...]
    loops: tuple[LoopConstraint, ...]
    urdf: Path | None = None

    def __post_init__(self) -> None:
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
        if not isinstance(data, dict):
            raise ParameterError(f"{source} must be a table, got {type(data).__name__}")
        unknown = sorted(set(data) - {"urdf", "actuated", "loop"})
        if unknown:
            raise ParameterError(
                f"{source}: unknown key(s) {unknown}; valid keys: ['actuated', 'loop', 'urdf']"
            )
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
            extra = sorted(set(entry) - {"name", "frame_a", "frame_b", "type"})
            if extra:
                raise ParameterError(f"{source}: loop {i} has unknown key(s) {extra}")
            try:
                loops.append(
                    LoopConstraint(
                        str(entry.get("name", f"loop{i}")),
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
        return cls(tuple(actuated), tuple(loops), path)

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
