"""The one checker: every kind of bad number, table and name gives one clear message."""

import math

import numpy as np
import pytest

from rr4rr_pin.checks import choice, integer, interval, pair, real, shown, table, text, vector
from rr4rr_pin.errors import ParameterError


@pytest.mark.parametrize(
    ("value", "message"),
    [
        (10**400, "x must be a finite number > 0 s, got an integer of 401 digits"),
        (math.nan, "x must be a finite number > 0 s, got nan"),
        (math.inf, "x must be a finite number > 0 s, got inf"),
        (True, "x must be a finite number > 0 s, got True"),
        ("1", "x must be a finite number > 0 s, got '1'"),
        (None, "x must be a finite number > 0 s, got None"),
        ([1.0], "x must be a finite number > 0 s, got [1.0]"),
        (0.0, "x must be a finite number > 0 s, got 0.0"),
        (-1, "x must be a finite number > 0 s, got -1"),
    ],
)
def test_real_refuses_with_the_name_the_value_and_the_range(value, message):
    with pytest.raises(ParameterError) as err:
        real(value, "x", 0.0, low_open=True, unit="s")
    assert str(err.value) == message


def test_real_takes_numpy_scalars_and_python_numbers():
    assert real(np.float32(0.5), "x") == 0.5 and real(np.int64(3), "x") == 3.0 and real(2, "x") == 2.0
    assert real(1.0, "x", 0.0, 1.0) == 1.0  # a closed bound is inside
    with pytest.raises(ParameterError, match=r"x must be a finite number in \[0, 1\), got 1.0"):
        real(1.0, "x", 0.0, 1.0, high_open=True)


def test_intervals_read_as_written():
    assert interval(0.0, math.inf, low_open=True) == "> 0"
    assert interval(-math.inf, 5.0) == "<= 5"
    assert interval(0.0, 1.0) == "in [0, 1]" and interval(-math.inf, math.inf) == ""


def test_shown_is_bounded_whatever_the_value():
    nested = [[list(range(1000))] * 1000]
    assert len(shown(nested)) <= 80 and len(shown("x" * 10**6)) <= 80
    assert shown(-(10**30)) == "an integer of 31 digits"

    class Broken:
        def __repr__(self):
            raise RuntimeError("no")

    assert shown(Broken()).startswith("<Broken")  # reprlib's own stand-in: no exception


def test_integer_pair_vector_text_choice_table():
    assert integer(3, "n", 1, 5) == 3
    for bad in (3.0, True, 0, 6):
        with pytest.raises(ParameterError, match=r"n must be an integer in \[1, 5\]"):
            integer(bad, "n", 1, 5)
    assert pair([0.1, 0.2], "box", unit="m") == (0.1, 0.2)
    with pytest.raises(
        ParameterError, match=r"box must be a \(low, high\) pair of numbers \[m\], got \[1.0\]"
    ):
        pair([1.0], "box", unit="m")
    with pytest.raises(
        ParameterError, match=r"box must be a \(low, high\) pair with low < high, got \[2, 1\]"
    ):
        pair([2, 1], "box")
    with pytest.raises(ParameterError, match=r"box\[1\] must be a finite number, got 'a'"):
        pair([1, "a"], "box")
    assert vector((1, 2, 3), "c", 3) == (1.0, 2.0, 3.0)
    with pytest.raises(ParameterError, match="c must be a list of 3 numbers"):
        vector("abc", "c", 3)
    with pytest.raises(ParameterError, match="name must be a non-empty string"):
        text("", "name")
    assert choice("TS", "kind", ["TS", "LS"]) == "TS"
    with pytest.raises(ParameterError, match=r"kind must be one of \['TS', 'LS'\], got \['TS'\]"):
        choice(["TS"], "kind", ["TS", "LS"])
    assert table({"a": 1}, "[t]", ["a", "b"]) == {"a": 1}
    with pytest.raises(ParameterError, match=r"\[t\]: unknown key\(s\) \['c'\]; valid keys: \['a', 'b'\]"):
        table({"c": 1}, "[t]", ["a", "b"])
    with pytest.raises(ParameterError, match=r"\[t\] must be a table, got list"):
        table([1], "[t]")
    with pytest.raises(ParameterError, match=r"\[t\]: keys must be names, got 1"):
        table({1: 2}, "[t]")
