"""The one checker of the package: numbers, names and tables from a file, an option or an API call.

Every layer validates its inputs here, so a value is judged the same way
wherever it comes from:

* :func:`real` takes a real number (Python or numpy; not a bool, not a
  string) and checks that it is finite and in a range; an integer too large
  for a float is refused, not an ``OverflowError``.
* :func:`integer`, :func:`pair`, :func:`choice` and :func:`text` do the same
  for counts, ``(low, high)`` pairs, names in a registry and labels.
* :func:`table` takes a mapping with known keys only (an unknown key is an
  error listing the valid ones), as every file kind's tables are read.
* :func:`shown` is the bounded ``repr`` of a value for a message: a
  400-digit integer or a huge nested list never ends up whole in an error.

Every failure is a :class:`~rr4rr_pin.errors.ParameterError` whose message
names the parameter, the value and what was expected (with the unit).
"""

from __future__ import annotations

import functools
import inspect
import math
import numbers
import reprlib
from collections.abc import Callable, Iterable, Mapping
from typing import Any, TypeVar, cast

from .errors import ArgumentError, ParameterError, ShapeError

T = TypeVar("T")

_REPR = reprlib.Repr()
_REPR.maxlevel, _REPR.maxlist, _REPR.maxtuple, _REPR.maxdict = 2, 6, 6, 6
_REPR.maxstring, _REPR.maxother, _REPR.maxlong = 40, 40, 40


def shown(value: Any) -> str:
    """A short ``repr`` of ``value`` for a message: bounded in length and depth, whatever the value.

    >>> shown(10**400)
    'an integer of 401 digits'
    """
    if isinstance(value, int) and not isinstance(value, bool) and abs(value) > 10**20:
        return f"an integer of {len(str(abs(value)))} digits"
    try:
        text = _REPR.repr(value)
    except Exception:  # noqa: BLE001 - a value whose repr fails is still shown
        text = f"a {type(value).__name__}"
    return text if len(text) <= 80 else text[:77] + "..."


def is_real(value: Any) -> bool:
    """Whether ``value`` is a real number (Python or numpy, not a bool) that fits a finite float."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        return False
    try:
        return math.isfinite(value)
    except OverflowError:  # an integer too large for a float
        return False


def interval(low: float, high: float, low_open: bool = False, high_open: bool = False) -> str:
    """The range ``[low, high]`` written as in a message: ``> 0``, ``in [0, 1]``, ``<= 100``."""
    lo, hi = math.isfinite(low), math.isfinite(high)
    if lo and hi:
        return f"in {'(' if low_open else '['}{low:g}, {high:g}{')' if high_open else ']'}"
    if lo:
        return f"{'>' if low_open else '>='} {low:g}"
    if hi:
        return f"{'<' if high_open else '<='} {high:g}"
    return ""


def real(
    value: Any,
    name: str,
    low: float = -math.inf,
    high: float = math.inf,
    *,
    low_open: bool = False,
    high_open: bool = False,
    unit: str = "",
) -> float:
    """``value`` as a float, checked to be a finite real number within ``[low, high]``.

    Args:
        value: the value to check.
        name: the parameter's name, for the message.
        low: the lower end of the valid range (``-inf``: unbounded).
        high: the upper end (``inf``: unbounded).
        low_open: whether ``low`` itself is excluded.
        high_open: whether ``high`` itself is excluded.
        unit: the unit of the value and the bounds, for the message (``"s"``, ``"N m/rad"``).

    Raises:
        ParameterError: not a real number, not finite, or out of range (named, with the range).
    """
    where = interval(low, high, low_open, high_open)
    expected = "a finite number" + (f" {where}" if where else "") + (f" {unit}" if unit else "")
    if not is_real(value):
        raise ParameterError(f"{name} must be {expected}, got {shown(value)}")
    v = float(value)
    if v < low or v > high or (low_open and v == low) or (high_open and v == high):
        raise ParameterError(f"{name} must be {expected}, got {shown(value)}")
    return v


def integer(value: Any, name: str, low: int = 0, high: int | None = None) -> int:
    """``value`` as an int in ``[low, high]`` (a bool or a float is refused).

    Raises:
        ParameterError: not an integer, or out of range.
    """
    top = "" if high is None else f", {high}]"
    expected = f"an integer >= {low}" if high is None else f"an integer in [{low}{top}"
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise ParameterError(f"{name} must be {expected}, got {shown(value)}")
    v = int(value)
    if v < low or (high is not None and v > high):
        raise ParameterError(f"{name} must be {expected}, got {shown(value)}")
    return v


def pair(
    value: Any, name: str, low: float = -math.inf, high: float = math.inf, *, unit: str = ""
) -> tuple[float, float]:
    """``value`` as a ``(low, high)`` pair of finite numbers in ``[low, high]`` with first < second.

    Raises:
        ParameterError: not a list or tuple of two numbers, out of range, or not increasing.
    """
    if isinstance(value, (str, bytes, Mapping)) or not isinstance(value, (list, tuple)) or len(value) != 2:
        raise ParameterError(
            f"{name} must be a (low, high) pair of numbers [{unit or '-'}], got {shown(value)}"
        )
    a, b = (real(v, f"{name}[{i}]", low, high, unit=unit) for i, v in enumerate(value))
    if not a < b:
        raise ParameterError(f"{name} must be a (low, high) pair with low < high, got {shown(value)}")
    return a, b


def vector(value: Any, name: str, n: int, low: float = -math.inf, high: float = math.inf, *, unit: str = ""
           ) -> tuple[float, ...]:  # fmt: skip
    """``value`` as ``n`` finite numbers in ``[low, high]`` (a list or tuple).

    Raises:
        ParameterError: not a list or tuple of ``n`` numbers, or one out of range.
    """
    if isinstance(value, (str, bytes, Mapping)) or not isinstance(value, (list, tuple)) or len(value) != n:
        raise ParameterError(f"{name} must be a list of {n} numbers [{unit or '-'}], got {shown(value)}")
    return tuple(real(v, f"{name}[{i}]", low, high, unit=unit) for i, v in enumerate(value))


def text(value: Any, name: str, max_length: int = 200) -> str:
    """``value`` as a non-empty string of at most ``max_length`` characters.

    Raises:
        ParameterError: not a string, empty, or too long.
    """
    if not isinstance(value, str) or not value or len(value) > max_length:
        raise ParameterError(
            f"{name} must be a non-empty string of at most {max_length} characters, got {shown(value)}"
        )
    return value


def choice(value: Any, name: str, valid: Iterable[str]) -> str:
    """``value`` if it is one of ``valid`` (a registry's names), else an error listing them.

    Raises:
        ParameterError: naming the value and the valid names.
    """
    names = list(valid)
    if not isinstance(value, str) or value not in names:
        raise ParameterError(f"{name} must be one of {names}, got {shown(value)}")
    return value


def lookup(registry: Mapping[str, T], name: Any, what: str) -> T:
    """The entry ``name`` of a registry (devices, tasks, materials...), else an error listing the names.

    Raises:
        ParameterError: ``{what} must be one of [...], got ...``.
    """
    try:
        return registry[name]
    except (KeyError, TypeError):
        raise ParameterError(f"{what} must be one of {list(registry)}, got {shown(name)}") from None


def table(data: Any, where: str, valid: Iterable[str] | None = None) -> dict[str, Any]:
    """``data`` as a dict with string keys, every key among ``valid`` (when given).

    Args:
        data: a table read from a file (or given in Python).
        where: what it is, for the message (``"[robot]"``, ``"task 2"``).
        valid: the keys allowed; ``None`` allows any.

    Raises:
        ParameterError: not a mapping, a key that is not a string, or an unknown key (the valid
            keys listed).
    """
    if not isinstance(data, Mapping):
        raise ParameterError(f"{where} must be a table, got {type(data).__name__}")
    out = dict(data)
    for key in out:
        if not isinstance(key, str):
            raise ParameterError(f"{where}: keys must be names, got {shown(key)}")
    if valid is not None:
        allowed = list(valid)
        unknown = sorted(set(out) - set(allowed))
        if unknown:
            raise ParameterError(f"{where}: unknown key(s) {unknown}; valid keys: {allowed}")
    return out


F = TypeVar("F", bound=Callable[..., Any])


def _names(kinds: type | tuple[type, ...]) -> str:
    """``a Robot``, ``an Attachment``, ``a Robot or a RobotParams``."""
    classes = kinds if isinstance(kinds, tuple) else (kinds,)
    return " or ".join(f"{'an' if c.__name__[0] in 'AEIOU' else 'a'} {c.__name__}" for c in classes)


def instance(value: Any, kinds: type | tuple[type, ...], name: str, where: str = "") -> Any:
    """``value`` if it is an instance of ``kinds``; else an :class:`ArgumentError` naming both.

    Raises:
        ArgumentError: ``{where}: {name} must be a {kinds}, got {value}``.
    """
    if not isinstance(value, kinds):
        head = f"{where}: " if where else ""
        raise ArgumentError(f"{head}{name} must be {_names(kinds)}, got {shown(value)}")
    return value


def expects(**kinds: type | tuple[type, ...]) -> Callable[[F], F]:
    """Check the classes of a function's arguments by name, at the API's edge.

    ``@expects(robot=Robot, balancing=Balancing)``: a call with another class for one of them
    raises :class:`~rr4rr_pin.errors.ArgumentError` naming the function, the argument and the class
    it must be (never the ``AttributeError`` deep inside that a wrong object would give). An
    argument whose default is ``None`` may be ``None``.
    """

    def decorate(func: F) -> F:
        signature = inspect.signature(func)
        order = list(signature.parameters)
        optional = {n for n, p in signature.parameters.items() if p.default is None}
        where = func.__qualname__.removesuffix(".__init__")

        @functools.wraps(func)
        def checked(*args: Any, **kw: Any) -> Any:
            for name, cls in kinds.items():
                if name in kw:
                    value = kw[name]
                else:
                    index = order.index(name)
                    if index >= len(args):
                        continue  # its default
                    value = args[index]
                if value is None and name in optional:
                    continue
                instance(value, cls, name, where)
            return func(*args, **kw)

        return cast(F, checked)

    return decorate


def array(value: Any, name: str, unit: str = "", finite: bool = True) -> Any:
    """``value`` as a float numpy array, its numbers finite (``finite``); else a :class:`ShapeError`.

    Raises:
        ShapeError: not numbers (``None``, strings, ragged lists), or a NaN or an infinity.
    """
    import numpy as np

    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ShapeError(f"{name} must be an array of numbers [{unit or '-'}], got {shown(value)}") from None
    if finite and not np.all(np.isfinite(arr)):
        raise ShapeError(f"{name} must be finite [{unit or '-'}], got {shown(value)}")
    return arr


def path(value: Any, name: str) -> Any:
    """``value`` as a :class:`pathlib.Path` (a ``str`` or a path-like); else an :class:`ArgumentError`."""
    import os
    from pathlib import Path

    if isinstance(value, str) and value or isinstance(value, os.PathLike):
        return Path(value)
    raise ArgumentError(f"{name} must be a file path (a str or a Path), got {shown(value)}")


def finite_result(value: Any, what: str) -> Any:
    """``value`` (an array) if every number in it is finite; else a :class:`ParameterError`.

    A computation that overflows (velocities of 1e200 rad/s, a stiffness of 1e300) never returns
    inf or NaN to the caller.

    Raises:
        ParameterError: ``{what} is not finite (overflow): the inputs are out of any physical range``.
    """
    import numpy as np

    if not np.all(np.isfinite(value)):
        raise ParameterError(f"{what} is not finite (overflow): the inputs are out of any physical range")
    return value
