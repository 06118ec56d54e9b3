"""Every public callable against wrong values: a wrong class, shape or number is a Rr4rrError, never another.

Each callable of ``rr4rr_pin.__all__`` is called with each required argument in turn replaced by a
value of the wrong kind (``None``, a string, a tuple, a number, NaN, a list, a table, a
``RobotParams`` where something else goes, a bare object), the others ``None``. Whatever it does,
it must not raise an exception that is not a :class:`~rr4rr_pin.errors.Rr4rrError` (an
``AttributeError`` deep inside, a ``TypeError`` of numpy), and must end within seconds.
``python tests/test_fuzz_api.py`` prints the counts.
"""

from __future__ import annotations

import inspect
import signal
import sys
import warnings
from collections import Counter

import pytest

import rr4rr_pin as api
from rr4rr_pin.errors import Rr4rrError

BAD = [None, "paper", (1, 2), 5, -1.0, float("nan"), [1.0, 2.0], {"a": 1}, api.RobotParams(), object()]


def callables() -> list[tuple[str, object, int]]:
    """``(name, callable, number of required positional arguments)`` of the public API."""
    out = []
    for name in sorted(api.__all__):
        obj = getattr(api, name)
        if name.startswith("_") or not callable(obj) or inspect.ismodule(obj):
            continue
        if isinstance(obj, type) and issubclass(obj, BaseException):
            continue
        try:
            signature = inspect.signature(obj)
        except (TypeError, ValueError):
            continue
        kinds = (inspect.Parameter.POSITIONAL_ONLY, inspect.Parameter.POSITIONAL_OR_KEYWORD)
        required = [
            p for p in signature.parameters.values() if p.default is inspect._empty and p.kind in kinds
        ]
        if required:
            out.append((name, obj, len(required)))
    return out


class _TimeoutError(Exception):
    pass


def _alarm(signum, frame):
    raise _TimeoutError


def outcome(func: object, args: list) -> str:
    """``"refused"``, ``"accepted"``, ``"foreign: ..."`` or ``"hang"``."""
    previous = signal.signal(signal.SIGALRM, _alarm)
    signal.alarm(10)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # a warning is an answer that goes unseen: count it
            func(*args)
    except Rr4rrError:
        return "refused"
    except _TimeoutError:
        return "hang"
    except Exception as err:  # noqa: BLE001 - what the test counts
        return f"foreign: {type(err).__name__}: {err}"[:200]
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)
    return "accepted"


CASES = [(name, func, i, bad) for name, func, n in callables() for i in range(n) for bad in BAD]


@pytest.mark.parametrize(
    ("name", "func", "position", "value"), CASES, ids=[f"{c[0]}[{c[2]}]={type(c[3]).__name__}" for c in CASES]
)
def test_a_wrong_argument_is_a_rr4rr_error(name, func, position, value, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # a writer given a string as its path writes there, nowhere else
    n = len([c for c in CASES if c[0] == name and c[3] is value])
    args = [value if j == position else None for j in range(n)]
    assert not outcome(func, args).startswith(("foreign", "hang"))


if __name__ == "__main__":  # python tests/test_fuzz_api.py: the counts of the closing note
    import os
    import tempfile

    os.chdir(tempfile.mkdtemp())
    tally: Counter = Counter()
    for name, func, position, value in CASES:
        n = len([c for c in CASES if c[0] == name and c[3] is value])
        result = outcome(func, [value if j == position else None for j in range(n)])
        tally[result.split(":")[0]] += 1
        if result.startswith(("foreign", "hang")):
            print(name, position, repr(value)[:40], result, file=sys.stderr)
    print(f"{sum(tally.values())} API cases:", dict(tally))
