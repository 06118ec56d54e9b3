r"""A chain design file: which chain, which motions, which force elements in which boxes; and the answer.

One TOML or YAML file holds a spring design of any closed chain (``rr4rr design --elements FILE``),
and ``--save`` writes the same format with the optimal values, so the saved file is the next run's
input (the boxes kept; a round trip is exact: floats in their shortest exact form)::

    chain = "four_bar.loop.toml"   # the loop sidecar (it names the URDF), relative to this file
    objective = "ice"              # optional: a name of rr4rr_pin.design.elements.OBJECTIVES
    actuators = ["crank"]          # optional: the actuated joints the objective reads (default all)

    [[motion]]                     # samples from a CSV file: t, and j, j_d, j_dd per actuated joint j
    file = "crank.csv"
    weight = 1.0

    [[motion]]                     # or rest-to-rest segments through waypoints (ChainMotion.from_waypoints)
    waypoints = [[-0.5], [1.5], [1.5], [-0.5], [-0.5]]
    times = [0.0, 0.8, 1.0, 1.8, 2.0]
    law = "cycloidal"
    dt = 0.001

    [[element]]
    type = "spring"                # a key of ELEMENT_TYPES
    frame_a = "spring_ground"
    frame_b = "spring_coupler"
    stiffness = 300.0              # [N/m]
    free_length = 0.15             # [m]
    offset_a = [0.0, 0.0, 0.0]     # [m], in frame_a
    offset_b = [0.0, 0.0, 0.0]
    [element.free]                 # the free parameters and their boxes (what is absent stays fixed)
    stiffness = [1.0, 2000.0]
    free_length = [0.0, 0.3]
    offset_a = [[-0.2, 0.0, -0.2], [0.2, 0.0, 0.2]]
    force = "tension"              # optional: any, tension (never slack), compression

A joint spring is ``type = "joint"`` with ``joint``, ``stiffness`` [N m/rad] and ``rest`` [rad].
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from ..chain.closed_chain import ClosedChain
from ..chain.forces import ForceElement, JointSpring, PointToPointSpring
from ..chain.motion import ChainMotion
from ..checks import shown, table, text
from ..errors import ParameterError
from .elements import FORCES, OBJECTIVES, PARAMETERS, ElementDesign, optimize_element

#: The element types of a chain design file: ``type`` -> (class, its fields in the file).
ELEMENT_TYPES: dict[str, tuple[type, tuple[str, ...]]] = {
    "spring": (
        PointToPointSpring,
        ("frame_a", "frame_b", "stiffness", "free_length", "offset_a", "offset_b"),
    ),
    "joint": (JointSpring, ("joint", "stiffness", "rest")),
}
#: The keys of a motion table, by kind.
MOTION_KEYS = {
    "file": ("file", "weight", "name"),
    "waypoints": ("waypoints", "times", "law", "dt", "weight", "name"),
}
#: A saved file names its inputs relative to its folder if they are at most this many folders up.
RELATIVE_UP = 2
#: The top-level keys of a chain design file.
KEYS = ("chain", "objective", "actuators", "motion", "element")


def _type_of(element: ForceElement) -> str:
    for name, (cls, _) in ELEMENT_TYPES.items():
        if type(element) is cls:
            return name
    raise ParameterError(
        f"a chain design file holds {list(ELEMENT_TYPES)} elements, got {type(element).__name__}"
    )


def element_from_dict(data: Any, where: str) -> tuple[ForceElement, dict[str, Any]]:
    """An element and its free boxes from an ``[[element]]`` table (module docstring).

    Raises:
        ParameterError: an unknown type or key, a missing field, or a value the element refuses (named).
    """
    values = table(data, where)
    kind = values.get("type")
    if kind not in ELEMENT_TYPES:
        raise ParameterError(f"{where}: type must be one of {list(ELEMENT_TYPES)}, got {shown(kind)}")
    cls, names = ELEMENT_TYPES[kind]
    values = table(data, where, ("type", *names, "free"))
    missing = [n for n in names if n not in values and n not in ("offset_a", "offset_b")]
    if missing:
        raise ParameterError(f"{where}: missing {missing} (a {kind} element has {list(names)})")
    args = {
        n: (tuple(values[n]) if n.startswith("offset") and isinstance(values[n], list) else values[n])
        for n in names
        if n in values
    }
    try:
        element = cls(**args)
    except (ParameterError, TypeError) as err:
        raise ParameterError(f"{where}: {err}") from None
    linear, attachment = PARAMETERS[cls]
    free = table(
        values.get("free", {}), f"{where} free", (*linear, *attachment, *(("force",) if attachment else ()))
    )
    boxes: dict[str, Any] = {}
    for name, box in free.items():
        if name == "force":
            if box not in FORCES:
                raise ParameterError(f"{where} free: force must be one of {list(FORCES)}, got {shown(box)}")
            boxes[name] = box
        elif name in attachment:
            boxes[name] = tuple(tuple(b) for b in box) if isinstance(box, list) else box
        else:
            boxes[name] = tuple(box) if isinstance(box, list) else box
    return element, boxes


def element_to_dict(element: ForceElement, free: Mapping[str, Any]) -> dict[str, Any]:
    """The ``[[element]]`` table of an element and its boxes (what :func:`element_from_dict` reads)."""
    kind = _type_of(element)
    _, names = ELEMENT_TYPES[kind]
    out: dict[str, Any] = {"type": kind}
    for n in names:
        v = getattr(element, n)
        out[n] = (
            [float(x) for x in v] if isinstance(v, tuple) else (float(v) if not isinstance(v, str) else v)
        )
    boxes = {}
    for name, box in free.items():
        if name == "force":
            boxes[name] = box
        elif isinstance(box[0], (tuple, list)):
            boxes[name] = [[float(x) for x in b] for b in box]
        else:
            boxes[name] = [float(b) for b in box]
    if boxes:
        out["free"] = boxes
    return out


@dataclass(frozen=True)
class ChainDesign:
    """A chain design file's content (module docstring).

    Attributes:
        chain: the loop sidecar of the chain [path].
        motions: the ``[[motion]]`` tables as read (paths resolved against ``folder`` when used).
        elements: the elements (their values: the design's start, or the optimum once saved).
        free: per element, its free parameters and boxes.
        objective: a name of :data:`~rr4rr_pin.design.elements.OBJECTIVES`.
        actuators: the actuated joints the objective reads, or ``None`` for all.
        folder: where relative paths are read from.
    """

    chain: Path
    motions: tuple[dict[str, Any], ...]
    elements: tuple[ForceElement, ...]
    free: tuple[dict[str, Any], ...]
    objective: str = "ice"
    actuators: tuple[str, ...] | None = None
    folder: Path = field(default=Path("."), compare=False)

    def __post_init__(self) -> None:
        if isinstance(self.objective, str):
            object.__setattr__(self, "objective", self.objective.lower())
        if self.objective not in OBJECTIVES:
            raise ParameterError(f"objective must be one of {list(OBJECTIVES)}, got {shown(self.objective)}")
        if len(self.elements) != len(self.free):
            raise ParameterError(f"{len(self.elements)} elements but {len(self.free)} free tables")
        if not self.elements:
            raise ParameterError("a chain design needs at least one [[element]]")
        if not self.motions:
            raise ParameterError("a chain design needs at least one [[motion]] (or --motion FILE)")

    @classmethod
    def from_dict(cls, data: Any, folder: Path, where: str = "chain design") -> ChainDesign:
        """From the tables of a file (module docstring); relative paths against ``folder``."""
        values = table(data, where, KEYS)
        chain = values.get("chain")
        if not isinstance(chain, str) or not chain:
            raise ParameterError(
                f"{where}: chain must be the path of a loop sidecar (a string), got {shown(chain)}"
            )
        motions = []
        for i, m in enumerate(values.get("motion", [])):
            m = table(m, f"{where} motion {i}", sorted({k for keys in MOTION_KEYS.values() for k in keys}))
            kind = "file" if "file" in m else "waypoints"
            motions.append(table(m, f"{where} motion {i} (a {kind} motion)", MOTION_KEYS[kind]))
        pairs = [
            element_from_dict(e, f"{where} element {i}") for i, e in enumerate(values.get("element", []))
        ]
        actuators = values.get("actuators")
        if actuators is not None:
            if not isinstance(actuators, list) or not actuators:
                raise ParameterError(
                    f"{where}: actuators must be a list of joint names, got {shown(actuators)}"
                )
            actuators = tuple(text(a, f"{where} actuator") for a in actuators)
        return cls(
            Path(chain),
            tuple(motions),
            tuple(e for e, _ in pairs),
            tuple(f for _, f in pairs),
            values.get("objective", "ice"),
            actuators,
            folder,
        )

    @classmethod
    def load(cls, path: str | Path) -> ChainDesign:
        """Read a chain design file (TOML or YAML)."""
        from ..tables import read_table

        p = Path(path)
        return cls.from_dict(read_table(p, "chain design"), p.resolve().parent, str(p))

    def to_dict(self) -> dict[str, Any]:
        """The tables of the file; paths as given."""
        out: dict[str, Any] = {"chain": str(self.chain), "objective": self.objective}
        if self.actuators is not None:
            out["actuators"] = list(self.actuators)
        out["motion"] = [dict(m) for m in self.motions]
        out["element"] = [element_to_dict(e, f) for e, f in zip(self.elements, self.free, strict=True)]
        return out

    def save(self, path: str | Path, what: str = "--save") -> Path:
        """Write the file atomically (TOML or YAML by the suffix); paths relative to its folder stay so."""
        from ..files import write_text
        from ..tables import dump_table

        p = Path(path)
        moved = self.relocated(p.resolve().parent)
        return write_text(p, dump_table(moved.to_dict(), p.suffix.lower()), what)

    def relocated(self, folder: Path) -> ChainDesign:
        """The same design with its relative paths rewritten to be read from ``folder``."""

        def moved(path: str) -> str:
            p = Path(path)
            target = p if p.is_absolute() else (self.folder / p).resolve()
            relative = Path(os.path.relpath(target, folder))
            # relative when near the new folder (a file moved with its inputs keeps working), else absolute
            return (
                str(relative) if relative.parts[: RELATIVE_UP + 1].count("..") <= RELATIVE_UP else str(target)
            )

        motions = tuple({**m, "file": moved(m["file"])} if "file" in m else dict(m) for m in self.motions)
        return replace(self, chain=Path(moved(str(self.chain))), motions=motions, folder=folder)

    def load_chain(self) -> ClosedChain:
        """The closed chain of the sidecar."""
        return ClosedChain.from_files(loops=self._path(str(self.chain)))

    def load_motions(self, chain: ClosedChain) -> list[ChainMotion]:
        """The motions, built against the chain's actuated joints."""
        names = list(chain.description.actuated)
        out = []
        for i, m in enumerate(self.motions):
            weight = float(m.get("weight", 1.0))
            try:
                if "file" in m:
                    out.append(ChainMotion.from_csv(self._path(m["file"]), names, weight, m.get("name")))
                else:
                    missing = [k for k in ("waypoints", "times") if k not in m]
                    if missing:
                        raise ParameterError(
                            f"a motion table needs file, or waypoints and times: missing {missing}"
                        )
                    out.append(
                        ChainMotion.from_waypoints(
                            m["waypoints"],
                            m["times"],
                            m.get("law", "cycloidal"),
                            float(m.get("dt", 1e-3)),
                            weight,
                            m.get("name", f"motion {i}"),
                        )
                    )
            except (ParameterError, TypeError, ValueError) as err:
                raise ParameterError(f"motion {i}: {err}") from None
            out[-1].check(chain.n_actuated, f"chain {self.chain}")
        return out

    def design(self, **options: Any) -> ElementDesign:
        """Run :func:`~rr4rr_pin.design.elements.optimize_element` on this file's chain and motions."""
        chain = self.load_chain()
        return optimize_element(
            chain,
            self.load_motions(chain),
            list(self.elements),
            list(self.free),
            objective=self.objective,
            actuators=self.actuators,
            **options,
        )

    def with_elements(self, elements: Sequence[ForceElement]) -> ChainDesign:
        """The same file with other element values (the optimum), the boxes kept."""
        return replace(self, elements=tuple(elements))

    def _path(self, value: str) -> Path:
        p = Path(value)
        return p if p.is_absolute() else self.folder / p


def chain_design_of(
    elements: str | Path | None,
    chain: str | Path | None = None,
    motions: Sequence[str | Path] | None = None,
    objective: str | None = None,
) -> ChainDesign:
    """The design of ``rr4rr design --elements FILE [--chain SIDECAR] [--motion CSV ...] [--objective X]``.

    The file gives the elements (and may give the chain, the motions, the objective); ``chain``
    replaces its chain, ``motions`` its motions (each of weight 1), ``objective`` its objective. Paths
    given here are read from the working folder.

    Raises:
        ParameterError: no elements file, or no chain or motion from either.
    """
    if elements is None:
        raise ParameterError(
            "--chain needs --elements FILE: the [[element]] tables to design and their boxes"
        )
    spec_data = _read(elements)
    folder = Path(elements).resolve().parent
    if chain is not None:
        spec_data["chain"] = str(Path(chain).resolve())
    if motions:
        spec_data["motion"] = [{"file": str(Path(m).resolve())} for m in motions]
    if objective is not None:
        spec_data["objective"] = objective
    if "chain" not in spec_data:
        raise ParameterError(f"{elements} names no chain: give --chain FILE.loop.toml")
    if not spec_data.get("motion"):
        raise ParameterError(f"{elements} holds no [[motion]]: give --motion FILE.csv")
    return ChainDesign.from_dict(spec_data, folder, str(elements))


def _read(path: str | Path) -> dict[str, Any]:
    from ..tables import read_table

    data = read_table(path, "chain design")
    return dict(table(data, str(path), KEYS))
