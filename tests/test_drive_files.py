"""File forms of the drives: exact round trips (dict, TOML, YAML, JSON) and clear errors for wrong structures."""

import copy
import json
import math
import sys

import pytest
import tomli_w
import yaml

from rr4rr_pin import ParameterError
from rr4rr_pin.drives import (
    Catalogue,
    Drive,
    Driver,
    Drivetrain,
    Friction,
    Motor,
    example_catalogue,
    example_drivetrain,
    load_catalogue,
    load_drivetrain,
)

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - Python 3.10
    import tomli as tomllib

EXAMPLE = example_catalogue().name
KNOWN = example_catalogue().names


def unusual() -> Drivetrain:
    """Every optional field set, to floats whose decimal forms are long or at the ends of their ranges."""
    odd = Motor(
        k_t=0.1 + 0.2,
        R=1 / 3,
        J_m=1e-300,
        tau_cont=2 / 3,
        tau_peak=math.pi,
        speed_max=math.nextafter(1e5, 0.0),
        voltage=math.nextafter(48.0, 49.0),
        name="odd µ-motor",
    )
    plain = Motor(
        k_t=1.0,
        R=0.0,
        J_m=-0.0,
        tau_cont=1e-4,
        tau_peak=math.nextafter(1e-4, 1.0),
        speed_max=7.0,
        name="no voltage",
    )
    friction = Friction(
        coulomb=5e-324, viscous=1 / 7, stribeck=0.1 * 3, stribeck_speed=math.nextafter(1e-6, 1.0)
    )
    first = Drive(odd, math.sqrt(2), 0.1 + 0.7, friction, input_inertia=1e-300, backdrive_efficiency=1 / 3)
    second = Drive(plain, gear_ratio=1e5, gear_efficiency=math.nextafter(1.0, 0.0), input_inertia=-0.0)
    third = Drive(odd, backdrive_efficiency=0.0)
    return Drivetrain((first, second, third, Drive(plain)), Driver("dc_bus", 0.1 + 0.2))


DRIVETRAINS = [pytest.param(example_drivetrain, id="example"), pytest.param(unusual, id="unusual")]


def same_bits(a: Drivetrain, b: Drivetrain) -> bool:
    """Equal, and every float the same bits (``repr`` of a float is exact; it tells -0.0 from 0.0)."""
    return a == b and repr(a.to_dict()) == repr(b.to_dict())


@pytest.mark.parametrize("make", DRIVETRAINS)
def test_dict_round_trip_is_exact(make):
    d = make()
    data = d.to_dict()
    assert same_bits(Drivetrain.from_dict(data), d)
    assert Drivetrain.from_dict(copy.deepcopy(data), where="[drives]") == d
    # plain data only: floats, strings, nested dicts and lists, no None
    leaves = []

    def walk(x):
        if isinstance(x, dict):
            assert all(isinstance(k, str) for k in x)
            for v in x.values():
                walk(v)
        elif isinstance(x, list):
            for v in x:
                walk(v)
        else:
            leaves.append(x)

    walk(data)
    assert leaves and all(type(v) in (float, str) for v in leaves)
    assert all("motor" in axis and isinstance(axis["motor"], dict) for axis in data["axis"])  # in full


@pytest.mark.parametrize("make", DRIVETRAINS)
def test_text_round_trips_are_exact(make, tmp_path):
    d = make()
    toml_text = tomli_w.dumps(d.to_dict())
    assert same_bits(Drivetrain.from_dict(tomllib.loads(toml_text)), d)
    yaml_text = yaml.safe_dump(d.to_dict())
    assert same_bits(Drivetrain.from_dict(yaml.safe_load(yaml_text)), d)
    assert same_bits(Drivetrain.from_dict(json.loads(json.dumps(d.to_dict(), allow_nan=False))), d)
    # the same through the package's one reader of files
    (tmp_path / "d.toml").write_text(toml_text, encoding="utf-8")
    (tmp_path / "d.yaml").write_text(yaml_text, encoding="utf-8")
    assert same_bits(load_drivetrain(tmp_path / "d.toml"), d)
    assert same_bits(load_drivetrain(tmp_path / "d.yaml"), d)


def test_each_class_round_trips_and_leaves_none_out():
    d = unusual()
    for obj in (*d.drives, d.driver, *(x.motor for x in d.drives), *(x.friction for x in d.drives)):
        assert type(obj).from_dict(obj.to_dict()) == obj
    assert (
        "voltage" not in d.drives[1].motor.to_dict() and "backdrive_efficiency" not in d.drives[1].to_dict()
    )
    assert list(d.drives[0].motor.to_dict()) == [
        "name",
        "k_t",
        "R",
        "J_m",
        "tau_cont",
        "tau_peak",
        "speed_max",
        "voltage",
    ]


def test_catalogue_round_trip(tmp_path):
    cat = example_catalogue()
    assert Catalogue.from_dict(cat.to_dict()) == cat
    (tmp_path / "c.toml").write_text(tomli_w.dumps(cat.to_dict()), encoding="utf-8")
    (tmp_path / "c.yaml").write_text(yaml.safe_dump(cat.to_dict()), encoding="utf-8")
    assert load_catalogue(tmp_path / "c.toml") == cat == load_catalogue(tmp_path / "c.yaml")


def test_motors_by_name_or_in_full():
    cat = example_catalogue()
    data = {
        "axis": [
            {"motor": "DD-40"},
            {"motor": cat["SV-0.3"].to_dict()},
            {"motor": "SV-0.6"},
            {"motor": "SV-0.3"},
        ]
    }
    d = Drivetrain.from_dict(data, cat)
    assert [x.motor for x in d.drives] == [cat["DD-40"], cat["SV-0.3"], cat["SV-0.6"], cat["SV-0.3"]]
    assert d.driver == Driver() and d.drives[0] == Drive(cat["DD-40"])  # the defaults of every field


BASE = {
    "driver": {"mode": "per_axis", "efficiency": 0.0},
    "axis": [
        {"motor": "SV-2.4", "gear_ratio": 50.0, "friction": {"coulomb": 2.0}},
        {"motor": "SV-1.3", "gear_ratio": 50.0},
        {"motor": "DD-20"},
        {"motor": "SV-0.3", "gear_ratio": 20.0},
    ],
}


def _set(path, value):
    def change(data):
        *head, last = path
        target = data
        for key in head:
            target = target[key]
        if value is _DELETE:
            del target[last]
        else:
            target[last] = value

    return change


_DELETE = object()
MOTOR_FIELDS = "['k_t', 'R', 'J_m', 'tau_cont', 'tau_peak', 'speed_max']"
DRIVE_KEYS = "['motor', 'gear_ratio', 'gear_efficiency', 'friction', 'input_inertia', 'backdrive_efficiency']"


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (_set(["axis"], 5), "'axis' must be 4 [[axis]] tables (J1..J4), got 5"),
        (_set(["axis"], "SV-0.3"), "'axis' must be 4 [[axis]] tables (J1..J4), got 'SV-0.3'"),
        (
            _set(["axis"], {"motor": "SV-0.3"}),
            "'axis' must be 4 [[axis]] tables (J1..J4), got {'motor': 'SV-0.3'}",
        ),
        (
            lambda d: d.update(axis=d["axis"][:3]),
            "'axis' must be 4 [[axis]] tables (J1..J4), got a list of 3",
        ),
        (_set(["axis"], _DELETE), "missing 'axis': 4 [[axis]] tables (J1..J4) are needed"),
        (_set(["axis", 1], [1, 2]), "axis J2 must be a table, got list"),
        (
            _set(["axis", 0, "motor"], 5),
            f"axis J1: motor must be a motor name in catalogue {EXAMPLE!r} or a table of Motor fields, got 5",
        ),
        (
            _set(["axis", 0, "motor"], ["a"]),
            f"axis J1: motor must be a motor name in catalogue {EXAMPLE!r} or a table of Motor fields, got ['a']",
        ),
        (
            _set(["axis", 3, "motor"], "huge"),
            f"axis J4: motor 'huge' is not in catalogue {EXAMPLE!r}; known motors: {KNOWN}",
        ),
        (_set(["axis", 2, "motor"], _DELETE), "axis J3: missing field(s) ['motor']; required: ['motor']"),
        (
            _set(["axis", 2, "motor"], {"k_t": 1.0}),
            f"axis J3: motor: missing field(s) ['R', 'J_m', 'tau_cont', 'tau_peak', 'speed_max']; required: {MOTOR_FIELDS}",
        ),
        (_set(["axis", 0, "friction"], 3), "axis J1: friction must be a table, got int"),
        (
            _set(["axis", 0, "friction"], {"coulomb": -1}),
            "axis J1: friction: coulomb must be a finite number in [0, 100000] N m, got -1",
        ),
        (_set(["axis", 0, "gear"], 50.0), f"axis J1: unknown key(s) ['gear']; valid keys: {DRIVE_KEYS}"),
        (
            _set(["axis", 1, "gear_ratio"], "50"),
            "axis J2: gear_ratio must be a finite number in [0.001, 100000], got '50'",
        ),
        (_set(["driver"], "x"), "driver must be a table, got str"),
        (
            _set(["driver", "mode"], "grid"),
            "driver: driver mode must be one of ['none', 'per_axis', 'dc_bus'], got 'grid'",
        ),
        (_set(["robot"], {}), "unknown key(s) ['robot']; valid keys: ['driver', 'axis']"),
    ],
)
@pytest.mark.parametrize("suffix", [".toml", ".yaml"])
def test_wrong_drivetrain_structures_are_named(change, message, suffix, tmp_path):
    data = copy.deepcopy(BASE)
    change(data)
    path = tmp_path / f"d{suffix}"
    text = tomli_w.dumps(data) if suffix == ".toml" else yaml.safe_dump(data)
    path.write_text(text, encoding="utf-8")
    with pytest.raises(ParameterError) as err:
        load_drivetrain(path)
    assert str(err.value) == f"{path}: {message}"
    with pytest.raises(ParameterError) as err:
        Drivetrain.from_dict(data, where="[drives]")
    assert str(err.value) == f"[drives]: {message}"


CATALOGUE = {
    "catalogue": {"name": "mine", "illustrative": False},
    "motor": [
        {
            "name": "big",
            "k_t": 2.0,
            "R": 1.0,
            "J_m": 1e-3,
            "tau_cont": 20.0,
            "tau_peak": 50.0,
            "speed_max": 40.0,
        },
        {
            "name": "small",
            "k_t": 1.0,
            "R": 2.0,
            "J_m": 5e-4,
            "tau_cont": 5.0,
            "tau_peak": 15.0,
            "speed_max": 60.0,
        },
    ],
}


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (_set(["motor"], 5), "'motor' must be a list of [[motor]] tables, got 5"),
        (_set(["motor"], {"name": "a"}), "'motor' must be a list of [[motor]] tables, got {'name': 'a'}"),
        (_set(["motor", 1], 5), "[[motor]] 2 must be a table, got int"),
        (_set(["motor"], []), "catalogue 'mine' holds no motor"),
        (
            _set(["motor", 1, "name"], "big"),
            "catalogue 'mine': motor names must be unique, repeated: ['big']",
        ),
        (_set(["motor", 0, "R"], -1.0), "[[motor]] 1: R must be a finite number in [0, 10000] ohm, got -1.0"),
        (_set(["catalogue"], "x"), "[catalogue] must be a table, got str"),
        (
            _set(["catalogue", "name"], ["x"]),
            "[catalogue] name must be a non-empty string of at most 200 characters, got ['x']",
        ),
        (
            _set(["catalogue", "illustrative"], "yes"),
            "[catalogue] illustrative must be true or false, got 'yes'",
        ),
        (_set(["catalogue", "illustrative"], 1), "[catalogue] illustrative must be true or false, got 1"),
        (
            _set(["catalogue", "vendor"], "x"),
            "[catalogue]: unknown key(s) ['vendor']; valid keys: ['name', 'illustrative']",
        ),
        (_set(["motors"], []), "unknown key(s) ['motors']; valid keys: ['catalogue', 'motor']"),
    ],
)
@pytest.mark.parametrize("suffix", [".toml", ".yaml"])
def test_wrong_catalogue_structures_are_named(change, message, suffix, tmp_path):
    data = copy.deepcopy(CATALOGUE)
    change(data)
    path = tmp_path / f"c{suffix}"
    path.write_text(tomli_w.dumps(data) if suffix == ".toml" else yaml.safe_dump(data), encoding="utf-8")
    with pytest.raises(ParameterError) as err:
        load_catalogue(path)
    assert str(err.value) == f"{path}: {message}"


def test_a_catalogue_without_a_name_takes_the_file_stem(tmp_path):
    data = copy.deepcopy(CATALOGUE)
    del data["catalogue"]
    (tmp_path / "vendor_x.yaml").write_text(yaml.safe_dump(data), encoding="utf-8")
    cat = load_catalogue(tmp_path / "vendor_x.yaml")
    assert cat.name == "vendor_x" and not cat.illustrative and cat.names == ["big", "small"]
