"""The public API is imported on first use (``rr4rr_pin/__init__.pyi``): complete, and cheap to start."""

import json
import subprocess
import sys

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
