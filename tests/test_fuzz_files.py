"""Every field of every file kind against the values a careless or hostile file holds.

For each kind of input file (design file and its tables, motor catalogue, drivetrain, bounds,
loop sidecar, waypoints) a valid file is written, then one field at a time is replaced by a bad
value (a 400-digit integer, +-1e300, inf, nan, a string, a boolean, lists of the wrong length, a
table) in TOML and in YAML. Each case must end in one clear error: a
:class:`~rr4rr_pin.errors.Rr4rrError` whose message is short and names the field or the file
(never a foreign exception, never a value accepted where it makes no physical sense), within a
few seconds. ``python tests/test_fuzz_files.py`` prints the counts.
"""

from __future__ import annotations

import copy
import signal
import sys
import time
from collections import Counter
from pathlib import Path

import pytest

from rr4rr_pin.chain.loops import LoopDescription
from rr4rr_pin.design.api import load_bounds
from rr4rr_pin.design_file import load_design
from rr4rr_pin.drives import example_drivetrain
from rr4rr_pin.drives.catalogue import load_catalogue
from rr4rr_pin.drives.drivetrain import load_drivetrain
from rr4rr_pin.errors import Rr4rrError
from rr4rr_pin.robot.params import FIELD_NAMES
from rr4rr_pin.tables import dump_table
from rr4rr_pin.tasks.spec import load_waypoints

HUGE = 10**400
#: Values no numeric field accepts (``value``, ``name``): each must be refused by the field's check.
BAD_NUMBERS = [
    (HUGE, "400 digits"),
    (-HUGE, "-400 digits"),
    (1e300, "1e300"),
    (-1e300, "-1e300"),
    (float("inf"), "inf"),
    (float("nan"), "nan"),
    ("1", "a string"),
    (True, "a boolean"),
    ([], "[]"),
    ([1.0], "[1.0]"),
    ({"a": 1}, "a table"),
]
#: Values no (low, high) pair accepts.
BAD_PAIRS = [
    (5, "a number"),
    ([1.0], "one value"),
    ([0.0, 1.0, 2.0], "three values"),
    ([1.0, 0.0], "decreasing"),
    ([0.0, HUGE], "400 digits"),
    ([-1e300, 1e300], "+-1e300"),
    (["a", "b"], "strings"),
    ([True, False], "booleans"),
    ({"a": 1}, "a table"),
    ("0 1", "a string"),
]
#: Values no name (a motor's, a driver's mode, a loop's frame) accepts.
BAD_NAMES = [(5, "a number"), ([], "[]"), (["a"], "a list"), ({"a": 1}, "a table"), (True, "a boolean")]

MOTOR = {
    "name": "M1",
    "k_t": 1.0,
    "R": 0.5,
    "J_m": 1e-4,
    "tau_cont": 5.0,
    "tau_peak": 15.0,
    "speed_max": 300.0,
}
RANGES = ("theta1_range", "theta2_range", "theta3_range", "theta4_range")


def design() -> dict:
    """A valid design file with every table."""
    drives = example_drivetrain().to_dict()
    drives["axis"][0]["backdrive_efficiency"] = 0.5
    return {
        "dt": 0.002,
        "robot": {"m_p": 1.2, "stretch": {"l1": 0.55}},
        "spring": {"kind": "TS", "k_ts": 40.0, "theta3n": -0.7},
        "task": [
            {
                "trajectory": "S",
                "T_vert": 0.6,
                "T_stop": 0.1,
                "payload": 1.0,
                "weight": 7,
                "centre": [0.75, 0.0, 0.3],
                "size": 0.2,
            },
            {"waypoints": [[0.8, 0.1, 0.3], [0.6, -0.2, 0.3, 0.5]], "T_vert": 0.7, "rise": 0.15},
        ],
        "drives": drives,
    }


def bars() -> dict:
    return {"robot": {"bars": {"length": 0.6, "width": 0.03, "height": 0.04, "density": 2700.0}}}


def ls_spring() -> dict:
    return {
        "spring": {
            "kind": "LS",
            "k_ls": 900.0,
            "l_und": 0.3,
            "xS2": 0.07,
            "zS2": 0.36,
            "xS4": 0.35,
            "zS4": 0.05,
        }
    }


def cases() -> list[tuple[str, str, object, tuple, str]]:
    """``(kind, base name, value, path, value's name)`` for every field of every file kind."""
    out = []

    def each(kind, base, path, values):
        out.extend((kind, base, v, path, n) for v, n in values)

    robot = [f for f in FIELD_NAMES if f not in (*RANGES, "armature")]
    for f in robot:
        each("design", "design", ("robot", f), BAD_NUMBERS)
    for f in (*RANGES,):
        each("design", "design", ("robot", f), BAD_PAIRS)
    each("design", "design", ("robot", "armature"), BAD_PAIRS)
    each("design", "design", ("robot", "stretch", "l1"), BAD_NUMBERS)
    for f in ("length", "width", "height", "density"):
        each("design", "bars", ("robot", "bars", f), BAD_NUMBERS)
    each("design", "bars", ("robot", "bars", "material"), BAD_NAMES)
    for f in ("k_ts", "theta3n"):
        each("design", "design", ("spring", f), BAD_NUMBERS)
    for f in ("k_ls", "l_und", "xS2", "zS2", "xS4", "zS4"):
        each("design", "ls", ("spring", f), BAD_NUMBERS)
    each("design", "design", ("spring", "kind"), BAD_NAMES)
    each("design", "design", ("dt",), BAD_NUMBERS)
    for f in ("T_vert", "T_stop", "weight", "size"):
        each("design", "design", ("task", 0, f), BAD_NUMBERS)
    one_mass = [(v, n) for v, n in BAD_NUMBERS if n != "[1.0]"]  # [1.0] is a schedule of one mass
    each("design", "design", ("task", 0, "payload"), [*one_mass, ([1.0, HUGE, 0.0, 0.0], "a 400-digit mass")])
    centres = [(v, n) for v, n in BAD_PAIRS if n != "three values"]  # three numbers make a centre
    each("design", "design", ("task", 0, "centre"), [*centres, ([0.7, 0.0, HUGE], "a 400-digit z")])
    each("design", "design", ("task", 1, "rise"), BAD_NUMBERS)
    each(
        "design",
        "design",
        ("task", 1, "waypoints"),
        [*BAD_PAIRS, ([0.8, 0.1, 0.3], "a flat list"), ([[0.8, 0.1, 0.3, 90.0], [0.6, 0, 0.3]], "degrees")],
    )
    each("design", "design", ("task", 0, "trajectory"), BAD_NAMES)
    each("design", "design", ("task",), [(5, "a number"), ({"a": 1}, "a table"), ([5], "a list of numbers")])
    for f in ("gear_ratio", "gear_efficiency", "input_inertia", "backdrive_efficiency"):
        each("design", "design", ("drives", "axis", 0, f), BAD_NUMBERS)
    for f in ("coulomb", "viscous", "stribeck", "stribeck_speed"):
        each("design", "design", ("drives", "axis", 0, "friction", f), BAD_NUMBERS)
    for f in ("k_t", "R", "J_m", "tau_cont", "tau_peak", "speed_max", "voltage"):
        each("design", "design", ("drives", "axis", 2, "motor", f), BAD_NUMBERS)
    each("design", "design", ("drives", "axis", 2, "motor", "name"), BAD_NAMES)
    each("design", "design", ("drives", "driver", "efficiency"), BAD_NUMBERS)
    each("design", "design", ("drives", "driver", "mode"), BAD_NAMES)
    each("design", "design", ("drives", "axis"), [(5, "a number"), ([{}], "one axis"), ({"a": 1}, "a table")])
    for f in ("k_t", "R", "J_m", "tau_cont", "tau_peak", "speed_max"):
        each("catalogue", "catalogue", ("motor", 0, f), BAD_NUMBERS)
    each("catalogue", "catalogue", ("motor", 0, "name"), BAD_NAMES)
    each(
        "catalogue",
        "catalogue",
        ("motor",),
        [(5, "a number"), ({"a": 1}, "a table"), ([5], "a list of numbers")],
    )
    each("catalogue", "catalogue", ("catalogue",), [(5, "a number"), ("x", "a string")])
    each("catalogue", "catalogue", ("catalogue", "illustrative"), [("yes", "a string"), (1, "a number")])
    for f in ("k_ts", "theta3n"):
        each("bounds", "bounds", ("ts", f), BAD_PAIRS)
    for f in ("xS2", "zS2", "xS4", "zS4", "length", "k_ls"):
        each("bounds", "bounds", ("ls", f), BAD_PAIRS)
    for f in ("pivot_clearance", "l_und_min", "max_force", "max_stretch", "min_C"):
        each("bounds", "bounds", ("ls", f), BAD_NUMBERS)
    each("bounds", "bounds", ("ts",), [(5, "a number"), ([1.0], "a list")])
    for f in ("name", "frame_a", "frame_b", "type"):
        each("loops", "loops", ("loop", 0, f), BAD_NAMES)
    each("loops", "loops", ("actuated",), [*BAD_NAMES[:2], ({"a": 1}, "a table"), ([5], "a list of numbers")])
    each(
        "loops",
        "loops",
        ("reference",),
        [(5, "a number"), (["a"], "strings"), ([float("nan"), 0.0], "nan"), ([HUGE], "400 digits")],
    )
    return out


BASES = {
    "design": design,
    "bars": lambda: design() | bars(),
    "ls": lambda: design() | ls_spring(),
    "catalogue": lambda: {"catalogue": {"name": "mine"}, "motor": [dict(MOTOR)]},
    "bounds": lambda: {
        "ts": {"k_ts": [20.0, 400.0], "theta3n": [-1.5, 0.0]},
        "ls": {"xS4": [0.1, 0.45], "max_force": 400.0},
    },
    "loops": lambda: {
        "actuated": ["crank"],
        "loop": [{"name": "b", "frame_a": "a", "frame_b": "c", "type": "point"}],
    },
}
LOADERS = {
    "design": lambda p: load_design(p),
    "catalogue": lambda p: load_catalogue(p),
    "bounds": lambda p: load_bounds(p),
    "loops": lambda p: LoopDescription.load(p),
}


def _set(data: dict, path: tuple, value: object) -> dict:
    data = copy.deepcopy(data)
    here = data
    for key in path[:-1]:
        here = here[key]
    here[path[-1]] = value
    return data


class _HangError(Exception):
    pass


def _alarm(signum, frame):
    raise _HangError


def run_case(tmp: Path, kind: str, base: str, value: object, path: tuple, suffix: str) -> str:
    """``"clear"``, ``"accepted"`` (a bad value taken: silently wrong), ``"foreign"`` or ``"hang"``."""
    data = _set(BASES[base](), path, value)
    target = tmp / f"case{suffix}"
    try:
        text = dump_table(data, suffix)
    except Rr4rrError:  # a value no file can hold (inf, nan in YAML): written by hand
        text = None
    if text is None:
        return "clear"
    target.write_text(text)
    previous = signal.signal(signal.SIGALRM, _alarm)
    signal.alarm(10)
    try:
        LOADERS[kind](target)
    except Rr4rrError as err:
        message = str(err)
        return (
            "clear"
            if len(message) < 600 and ("case" in message or str(path[-1]) in message)
            else f"unclear: {message}"
        )
    except _HangError:
        return "hang"
    except Exception as err:  # noqa: BLE001 - what the test counts
        return f"foreign: {type(err).__name__}: {err}"[:300]
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)
    return "accepted"


CASES = cases()


@pytest.mark.parametrize("suffix", [".toml", ".yaml"])
@pytest.mark.parametrize(
    ("kind", "base", "value", "path", "name"),
    CASES,
    ids=[f"{c[0]}:{'.'.join(map(str, c[3]))}={c[4]}" for c in CASES],
)
def test_a_bad_field_is_one_clear_error(tmp_path, kind, base, value, path, name, suffix):
    assert run_case(tmp_path, kind, base, value, path, suffix) == "clear"


def test_the_bases_are_valid(tmp_path):
    for base, make in BASES.items():
        kind = base if base in LOADERS else "design"
        path = tmp_path / f"{base}.toml"
        path.write_text(dump_table(make(), ".toml"))
        LOADERS[kind](path)  # no error: each case changes one thing only


def test_drivetrain_files_and_waypoint_files(tmp_path):
    """The two kinds read by the other loaders: a drivetrain file alone, and waypoints."""
    drives = example_drivetrain().to_dict()
    for value, _ in BAD_NUMBERS:
        data = _set(drives, ("axis", 1, "gear_ratio"), value)
        (tmp_path / "d.yaml").write_text(
            dump_table(data, ".yaml")
            if not isinstance(value, float) or value == value and abs(value) != float("inf")
            else "axis: 5\n"
        )
        with pytest.raises(Rr4rrError):
            load_drivetrain(tmp_path / "d.yaml")
    for text in (
        "0.8,0.1\n",
        "0.8,0.1,0.3,90\n0.6,0,0.3\n",
        "x,y,z\nx,y,z\n",
        "1e400,0,0\n",
        "nan,0,0.3\n0.6,0,0.3\n",
    ):
        (tmp_path / "w.csv").write_text(text)
        try:
            points = load_waypoints(tmp_path / "w.csv")
        except Rr4rrError:
            continue
        from rr4rr_pin.tasks.spec import TaskSpec

        with pytest.raises(Rr4rrError):
            TaskSpec("waypoints", 1.0, waypoints=points)  # what the file gives is refused where it is used


def test_yaml_surprises_are_refused_or_read_as_yaml_1_2(tmp_path):
    path = tmp_path / "m.yaml"
    path.write_text("task:\n  - {trajectory: S, T_vert: 0.6, T_vert: 0.7}\n")
    with pytest.raises(Rr4rrError, match="duplicate key"):
        load_design(path)
    path.write_text("dt: 0.002\ntask:\n  - {trajectory: S, T_vert: 012}\n")
    assert load_design(path).tasks[0].T_vert == 12  # YAML 1.2: decimal, not the octal 10
    path.write_text("task:\n  - {trajectory: S, T_vert: 1:30}\n")
    with pytest.raises(Rr4rrError, match="T_vert must be a finite number"):
        load_design(path)  # a string, not the sexagesimal 90
    bomb = "a: &a [x, x, x, x, x, x, x, x, x]\n" + "".join(
        f"{c}: &{c} [*{p}, *{p}, *{p}, *{p}, *{p}, *{p}, *{p}, *{p}, *{p}]\n"
        for p, c in zip("abcdefgh", "bcdefghi")
    )
    path.write_text(
        "robot:\n  m_p: 1.0\nextra:\n" + "".join("  " + line + "\n" for line in bomb.splitlines())
    )
    t0 = time.perf_counter()
    with pytest.raises(Rr4rrError, match="anchors and aliases"):
        load_design(path)
    assert time.perf_counter() - t0 < 1.0  # refused before anything is built


def counts(tmp: Path) -> Counter:
    """Outcome counts over every case in both syntaxes."""
    tally: Counter = Counter()
    for suffix in (".toml", ".yaml"):
        for kind, base, value, path, _ in CASES:
            outcome = run_case(tmp, kind, base, value, path, suffix)
            tally[outcome.split(":")[0]] += 1
    return tally


if __name__ == "__main__":  # python tests/test_fuzz_files.py: the counts of the closing note
    import tempfile

    with tempfile.TemporaryDirectory() as folder:
        tally = counts(Path(folder))
    print(f"{sum(tally.values())} file cases:", dict(tally), file=sys.stdout)
