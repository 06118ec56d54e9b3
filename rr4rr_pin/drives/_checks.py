"""Validation helpers of the drive models: finite numbers in a range, named in the message."""

from __future__ import annotations

import math
import numbers

from ..errors import ParameterError


def check_number(
    name: str, value: object, low: float = 0.0, strict: bool = True, high: float = math.inf
) -> float:
    """``value`` as a float, or a :class:`ParameterError` naming it and the valid range.

    Args:
        name: the parameter's name, for the message.
        value: the value to check.
        low: lower bound of the valid range.
        strict: whether the lower bound is excluded.
        high: upper bound (included).

    """
    ok = isinstance(value, numbers.Real) and not isinstance(value, bool) and math.isfinite(float(value))
    if ok:
        v = float(value)  # type: ignore[arg-type]
        ok = (v > low if strict else v >= low) and v <= high
    if not ok:
        bracket = "(" if strict else "["
        top = "inf)" if math.isinf(high) else f"{high!r}]"
        raise ParameterError(f"{name} must be a finite number in {bracket}{low!r}, {top}, got {value!r}")
    return float(value)  # type: ignore[arg-type]
