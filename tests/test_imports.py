"""The public API is imported on first use (``rr4rr_pin/__init__.pyi``): complete, and cheap to start."""

import json
import subprocess
import sys

import pytest

import rr4rr_pin


def loaded_after(statement: str) -> set[str]:
    """The modules a fresh interpreter holds after ``statement``."""
    code = f"import json, sys\n{statement}\nprint(json.dumps(sorted(sys.modules)))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    return set(json.loads(out))


def test_every_public_name_resolves():
    assert len(rr4rr_pin.__all__) == len(set(rr4rr_pin.__all__)) > 90
    for name in rr4rr_pin.__all__:
        assert getattr(rr4rr_pin, name) is not None, name
    assert set(rr4rr_pin.__all__) <= set(dir(rr4rr_pin))


def test_importing_the_package_loads_no_dependency():
    heavy = {"pinocchio", "xarray", "matplotlib", "scipy", "numba", "shapely", "dask"}
    assert not heavy & loaded_after("import rr4rr_pin")


def test_the_command_line_loads_only_what_its_commands_share():
    """``rr4rr map`` and ``rr4rr tune`` start without the report, the designer, the drives or plotting."""
    loaded = loaded_after("import rr4rr_pin.app.cli")
    for module in (
        "matplotlib",
        "scipy.integrate",
        "scipy.stats",
        "dask",
        "rr4rr_pin.paper",
        "rr4rr_pin.design",
    ):
        assert module not in loaded, module


def test_subpackages_are_attributes_as_before():
    """``rr4rr_pin.maps.sweep`` after ``import rr4rr_pin``, as the eager package gave, imported on first use."""
    for name in ("app", "balancing", "chain", "design", "drives", "maps", "paper", "robot", "scara", "tasks"):
        assert getattr(rr4rr_pin, name).__name__ == f"rr4rr_pin.{name}"
    assert callable(rr4rr_pin.maps.sweep) and rr4rr_pin.sweep is rr4rr_pin.maps.sweep


#: What each command must not import: the start-up budget of issue 21, held by the modules a command
#: loads rather than by a clock (this machine is shared: timings live in benchmarks/bench_goals.py).
#: numba costs ~0.8 s a process (import, registries, cached kernels), scipy.optimize ~0.6 s,
#: scipy.stats ~1 s, scipy.integrate ~0.5 s, xarray with pandas ~0.6 s, matplotlib ~0.3 s.
NUMERICAL = {"scipy", "numba", "xarray", "pandas", "matplotlib"}
BUDGETS = [
    (["--help"], NUMERICAL | {"numpy", "pinocchio"}),
    (["simulate"], NUMERICAL),
    (["simulate", "--trajectory", "R", "--balancing", "LS", "--t-stop", "0.2"], NUMERICAL),
    (["energy"], NUMERICAL),
    (["tune", "--tn", "1"], NUMERICAL),
    (
        ["design", "--tasks", "{mix}", "--spring", "ts", "--quiet"],
        {"numba", "scipy.stats", "scipy.integrate", "xarray"},
    ),
    (
        ["map", "--out", "{out}", "--min", "0.8", "--max", "0.9", "--trajectory", "S", "--stop-ratio", "0"],
        {"matplotlib", "scipy.integrate", "scipy.stats", "rr4rr_pin.paper", "rr4rr_pin.design"},
    ),
]


@pytest.mark.parametrize(("words", "forbidden"), BUDGETS, ids=[" ".join(w[:2]) for w, _ in BUDGETS])
def test_a_command_imports_only_what_it_needs(tmp_path, words, forbidden):
    mix = tmp_path / "mix.toml"
    mix.write_text('[[task]]\ntrajectory = "S"\nT_vert = 0.55\nT_stop = 0.11\n', encoding="utf-8")
    words = [w.format(mix=mix, out=tmp_path / "map.nc") for w in words]
    listing = tmp_path / "modules.json"
    code = (
        "import json, sys\n"
        f"sys.argv = ['rr4rr', *{words!r}]\n"
        "import rr4rr_cli\n"
        "try:\n    status = rr4rr_cli.main()\nexcept SystemExit as end:\n    status = end.code\n"
        f"open({str(listing)!r}, 'w').write(json.dumps([status, sorted(sys.modules)]))\n"
    )
    subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=tmp_path)
    status, loaded = json.loads(listing.read_text(encoding="utf-8"))
    assert status == 0
    assert not {m for m in loaded for f in forbidden if m == f or m.startswith(f + ".")}
