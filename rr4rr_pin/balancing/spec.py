"""The ``[spring]`` table: a balancing device by its parameters, or tuned to a natural period.

A device is written down in one of three ways (SI units, angles in rad)::

    [spring]              # a designed spring: its own numbers
    kind = "TS"
    k_ts = 41.7           # [N m/rad]
    theta3n = -0.71       # [rad]

    [spring]              # tuned on the robot it is used on: Eqs. (41), (46), (47)
    kind = "LS"
    T_n = 0.55            # [s]
    xS2 = 0.0667          # the attachment of Fig. 4 [m] (LS only; default: Section 5.3's)
    zS2 = 0.36
    xS4 = 0.42
    zS4 = 0.05

    [spring]              # no kind: only where the LS is attached, for the command's --balancing
    xS4 = 0.42

The kinds, their parameters and units are those of the device registry
(:data:`~rr4rr_pin.balancing.registry.DEVICES`); :meth:`SpringSpec.device`
builds the device for a robot, and :meth:`SpringSpec.of` writes a device
back (``SpringSpec.of(d).device(p) == d``, bit for bit).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from ..checks import choice, real, shown, table
from ..errors import ParameterError
from ..robot.params import RobotParams
from .base import Balancing
from .linear import PAPER_ATTACHMENT, Attachment
from .registry import DEVICES, entry

#: The coordinates of an attachment, as a ``[spring]`` table writes them [m].
ATTACHMENT_KEYS = tuple(f.name for f in dataclasses.fields(Attachment))
#: The range of the natural period a spring may be tuned to [s] (a ``[spring]`` table, ``--tn``).
MIN_PERIOD, MAX_PERIOD = 1e-3, 100.0


@dataclass(frozen=True)
class SpringSpec:
    """A balancing device as a ``[spring]`` table says it (module docstring).

    Attributes:
        kind: a label of the device registry (``"WB"``, ``"EB"``, ``"TS"``, ``"LS"``), or ``None``:
            the table only places the LS (``attachment``) and a command chooses the device.
        values: the device's own parameters by name (``(("k_ts", 41.7), ("theta3n", -0.71))``), SI.
        T_n: the natural period the device is tuned to [s] on the robot it is used on, instead of
            ``values``; ``None`` with no values: tuned to the command's period (``T_n = T_vert``).
        attachment: where an LS is attached (Fig. 4), whatever the kind: a file with a TS still
            says where an LS would go (``--balancing LS``).

    Raises:
        ParameterError: an unknown kind, parameters of another device, some but not all of a
            device's parameters, or both parameters and ``T_n``.
    """

    kind: str | None = None
    values: tuple[tuple[str, float], ...] = ()
    T_n: float | None = None
    attachment: Attachment = field(default=PAPER_ATTACHMENT)

    def __post_init__(self) -> None:
        if not isinstance(self.attachment, Attachment):
            raise ParameterError(f"attachment must be an Attachment, got {shown(self.attachment)}")
        if self.T_n is not None:
            real(self.T_n, "T_n", MIN_PERIOD, MAX_PERIOD, unit="s")
        if self.kind is None:
            if self.values or self.T_n is not None:
                raise ParameterError(
                    f"[spring] gives parameters or T_n without a kind: add kind = one of {list(DEVICES)}"
                )
            return
        e = entry(self.kind)
        names = [n for n, _ in e.parameters]
        given = [n for n, _ in self.values]
        extra = sorted(set(given) - set(names))
        if extra:
            raise ParameterError(
                f"[spring] kind {self.kind!r} ({e.title}) has no parameter(s) {extra}; "
                f"its parameters: {names}"
            )
        if given and self.T_n is not None:
            raise ParameterError(
                f"[spring] gives both T_n and {given}: a {e.title} is tuned or given, not both"
            )
        if given and sorted(given) != sorted(names):
            missing = sorted(set(names) - set(given))
            raise ParameterError(f"[spring] kind {self.kind!r} needs all of {names}; missing {missing}")
        if not e.tuned and self.T_n is not None:
            raise ParameterError(f"[spring] kind {self.kind!r} ({e.title}) is not tuned: remove T_n")
        if given:
            self.device(RobotParams())  # the device's own checks, once, here

    @property
    def given(self) -> bool:
        """Whether the device is given by its own parameters (not tuned on the robot it is used on)."""
        return bool(self.values)

    def device(self, params: RobotParams, T_n: float | None = None) -> Balancing:
        """The device of the table on the robot ``params``.

        Args:
            params: the robot (a tuned device is tuned on it, with its payload and rotors).
            T_n: the period [s] of a tuned device whose table has none (a command's default,
                ``T_n = T_vert``); the table's own ``T_n`` wins.

        Raises:
            ParameterError: no kind, a tuned device without a period, or a tuning that does not exist.
        """
        if self.kind is None:
            raise ParameterError(f"no balancing device: give one (kind = one of {list(DEVICES)})")
        e = entry(self.kind)
        options = {"attachment": self.attachment} if e.attached else {}
        if self.values:
            return e.cls(**dict(self.values), **options)  # type: ignore[call-arg]
        period = self.T_n if self.T_n is not None else T_n
        return e.make(params, period if e.tuned else None, **options)

    def replaced(self, kind: str) -> SpringSpec:
        """The table with another device (``--balancing``), tuned afresh; the attachment kept."""
        choice(kind, "balancing", DEVICES)
        return SpringSpec(kind, (), None, self.attachment)

    def with_device(self, device: Balancing) -> SpringSpec:
        """The table of ``device`` (:meth:`of`), keeping this table's attachment if ``device`` has none.

        A designed TS written over a file's ``[spring]`` keeps where the file puts an LS, for
        ``--balancing LS`` later.
        """
        spec = SpringSpec.of(device)
        return spec if entry(device.label).attached else dataclasses.replace(spec, attachment=self.attachment)

    @classmethod
    def of(cls, device: Balancing) -> SpringSpec:
        """The table of a device (its parameters, and its attachment if it has one)."""
        return cls.from_dict(device.to_dict())

    def to_dict(self) -> dict[str, Any]:
        """The ``[spring]`` table (:meth:`from_dict` reads it back to an equal spec)."""
        out: dict[str, Any] = {} if self.kind is None else {"kind": self.kind}
        out.update(dict(self.values))
        if self.T_n is not None:
            out["T_n"] = self.T_n
        if self.attachment != PAPER_ATTACHMENT or (self.kind is not None and entry(self.kind).attached):
            out.update(self.attachment.to_dict())
        return out

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], where: str = "[spring]") -> SpringSpec:
        """A spec from a ``[spring]`` table; unknown keys are an error naming the valid ones.

        Raises:
            ParameterError: prefixed with ``where``.
        """
        parameters = sorted({n for e in DEVICES.values() for n, _ in e.parameters})
        values = table(data, where, ("kind", "T_n", *parameters, *ATTACHMENT_KEYS))
        try:
            kind = values.pop("kind", None)
            if kind is not None:
                choice(kind, "kind", DEVICES)
            T_n = values.pop("T_n", None)
            points = {k: values.pop(k) for k in ATTACHMENT_KEYS if k in values}
            attachment = dataclasses.replace(PAPER_ATTACHMENT, **points) if points else PAPER_ATTACHMENT
            if kind is not None:  # the device's own order of its parameters
                order = [n for n, _ in entry(kind).parameters]
                ordered = tuple((n, values[n]) for n in order if n in values)
                ordered += tuple((n, v) for n, v in values.items() if n not in order)
            else:
                ordered = tuple(values.items())
            for name, value in ordered:
                real(value, name)
            return cls(kind, ordered, T_n, attachment)
        except ParameterError as err:
            raise ParameterError(f"{where}: {err}") from None
