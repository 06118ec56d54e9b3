"""What a command prints: its JSON (always with a ``units`` table) or its lines of text.

Printing flushes stdout at once, so that a full or failing stdout raises in the
command, before it commits its output file (:func:`rr4rr_pin.files.staged`):
a run that exits with an error leaves no new file.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from collections.abc import Mapping, Sequence
from typing import Any

from ..errors import OutputError, ParameterError
from ..units import units_of


def print_now(text: str) -> None:
    """Print ``text`` on stdout and flush it now.

    Raises:
        BrokenPipeError: stdout was closed (``| head``); the command line ends quietly.
        OutputError: stdout cannot take the text (a full disk, ``> /dev/full``, an I/O error);
            what is still buffered is dropped, so that the interpreter's exit does not fail again.
    """
    try:
        print(text)
        sys.stdout.flush()
    except BrokenPipeError:
        raise
    except OSError as err:
        drop_stdout()
        raise OutputError(f"cannot write the result to stdout: {err.strerror or err}") from None


def drop_stdout() -> None:
    """Point stdout's descriptor at /dev/null: the text still buffered is flushed there, silently.

    After a failed write or a closed pipe (``| head``), so that the interpreter's final flush
    is silent.
    """
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    except (OSError, ValueError, AttributeError):  # pragma: no cover - stdout without a descriptor
        pass


def emit(
    args: argparse.Namespace,
    data: dict[str, Any],
    lines: Sequence[str],
    units: Mapping[str, str] | None = None,
) -> None:
    """Print ``data`` as JSON (``--json``) or ``lines``; the JSON gets its ``units`` table.

    Args:
        args: the parsed options (``json``).
        data: the result, SI units, keys as :mod:`rr4rr_pin.units` names them.
        lines: the text form, every number with its unit.
        units: units of keys the command owns (e.g. a design's objective), beside the shared table.

    Raises:
        ParameterError: a result that is not finite (JSON never holds NaN or Infinity).
        OutputError: stdout cannot take the text (see :func:`print_now`).
        BrokenPipeError: stdout was closed.
    """
    out = dict(data)
    out["units"] = units_of(out, units) | dict(out.get("units", {}))
    try:
        text = json.dumps(out, indent=2, allow_nan=False)
    except ValueError:
        raise ParameterError("a result is not finite (NaN or inf); check the inputs") from None
    print_now(text if getattr(args, "json", False) else "\n".join(lines))


def device_dict(device: Any, tuned_to: float | None, payload: float) -> dict[str, Any]:
    """The device of a run: its label, what it is, its parameters, and how it was tuned."""
    from ..balancing.registry import entry

    e = entry(device.label)
    return {
        "label": device.label,
        "title": e.title,
        "parameters": {k: v for k, v in device.to_dict().items() if k != "kind"},
        "T_n": tuned_to,
        "tuned_with_payload": payload if tuned_to is not None else None,
    }


def device_line(device: Any, tuned_to: float | None, payload: float, retuned: bool = False) -> str:
    """The device in words with its parameters and units."""
    from ..balancing.registry import entry
    from ..units import unit

    e = entry(device.label)
    values = ", ".join(f"{k} = {v:.6g} {unit(k)}" for k, v in device.to_dict().items() if k != "kind")
    text = f"{device.label} ({e.title}" + (f": {values})" if values else ")")
    if tuned_to is not None:
        text += f", tuned to T_n = {tuned_to:g} s with the payload m_p = {payload:g} kg"
        text += " (--payload retunes it)" if retuned else ""
    return text
