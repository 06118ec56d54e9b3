"""The fast paths of a design map's root searches, each held to its reference (issue 21).

A threshold's root search evaluates one natural period at a time: the tuner's closed-form
coefficients (:attr:`~rr4rr_pin.balancing.registry.DeviceEntry.tuner`) instead of a device made and
checked per period, :meth:`~rr4rr_pin.tasks.dynamics.BaseDynamics.index_of_period` instead of
:meth:`~rr4rr_pin.tasks.dynamics.BaseDynamics.indexes`, and :func:`~rr4rr_pin.maps.cell.brent`
from the grid's end values instead of scipy's ``brentq``. Each gives the reference's bits (the
roots: the same to well within :data:`~rr4rr_pin.maps.cell.THRESHOLD_XTOL`).
"""

import json
import math
import subprocess
import sys

import numpy as np
import pytest

from rr4rr_pin.balancing import PAPER_ATTACHMENT, Attachment
from rr4rr_pin.balancing.registry import DEVICES, entry
from rr4rr_pin.errors import ParameterError
from rr4rr_pin.maps.cell import THRESHOLD_XTOL, base_dynamics, brent, thresholds
from rr4rr_pin.maps.grid import grid_from_step
from rr4rr_pin.robot.params import RobotParams

#: Periods on and off any grid, feasible and not (LS needs l_und >= 0: none above ~2.6 s here).
PERIODS = [
    *np.round(np.linspace(0.05, 20.0, 397), 6).tolist(),
    *np.geomspace(1e-6, 1e6, 61).tolist(),
    0.4,
    1.0,
    2.2,
]


def _reference(label, params, T_n, options):
    try:
        device = entry(label).make(params, T_n, **options)
        device.check_fits(params)
    except ParameterError:
        return None
    return device.moment_coefficients(params)


@pytest.mark.parametrize(
    ("label", "options"),
    [
        ("TS", {}),
        ("LS", {}),
        ("LS", {"attachment": PAPER_ATTACHMENT.scaled(1.3, 0.8)}),
        ("LS", {"attachment": Attachment(0.0667, 0.36, 0.6, 0.05)}),  # S4 off L4: never fits
    ],
)
def test_the_tuner_gives_the_coefficients_of_the_made_device_bit_for_bit(label, options):
    """``None`` exactly where making or fitting the device fails; elsewhere the same floats."""
    for params in (RobotParams(), RobotParams(m_p=3.0), RobotParams(g=1.62)):
        tune = entry(label).tuner(params, **options)
        feasible = 0
        for tn in PERIODS:
            ref, got = _reference(label, params, float(tn), options), tune(float(tn))
            if ref is None:
                assert got is None, tn
            else:
                feasible += 1
                assert got is not None and got.shape == (len(ref), 1), tn
                assert got[:, 0].view(np.int64).tolist() == ref.view(np.int64).tolist(), tn
        assert feasible > 0 or "attachment" in options


def test_untuned_devices_have_no_tuner():
    assert {label for label, e in DEVICES.items() if e.tuner is not None} == {"TS", "LS"}
    assert all(e.tuned for e in DEVICES.values() if e.tuner is not None)


@pytest.fixture(scope="module", params=[("S", 0.2, 0.9), ("R", 0.0, 1.6)])
def task(request, robot):
    return base_dynamics(robot, *request.param)


@pytest.mark.parametrize("label", ["TS", "LS", "EB", "WB"])
@pytest.mark.parametrize("index", ["ICE", "tau3_max"])
def test_one_period_is_the_reference_index_bit_for_bit(task, label, index):
    """On the task's grid, off it, infeasible (NaN) and before any grid: the float of ``indexes``."""
    from rr4rr_pin.tasks.dynamics import BaseDynamics

    fresh = BaseDynamics(task.params, task.t, task.tau, task.theta_d, task.theta3)
    at = fresh.index_of_period(label, index)
    assert math.isnan(at(20.0)) == (label == "LS")  # no grid asked yet: the reference path
    grid = grid_from_step(0.05)
    fresh.indexes(label, grid, [index])
    for tn in [*grid[::5].tolist(), 0.4321, 1.23456789, 2.6, 20.0, 0.05]:
        ref = float(task.indexes(label, [tn], [index])[index][0])
        got = at(tn)
        assert (math.isnan(got) and math.isnan(ref)) or got == ref, (label, index, tn, got, ref)


def test_brent_is_scipys_brentq():
    """The same root, bit for bit, on smooth, steep, flat and kinked functions, from either end."""
    from scipy.optimize import brentq

    cases = [
        (lambda x: x**3 - 2.0 * x - 5.0, 2.0, 3.0),
        (lambda x: math.cos(x) - x, 0.0, 1.0),
        (lambda x: math.exp(x) - 1e3, 0.0, 10.0),
        (lambda x: (x - 1.0) ** 5 * 1e6, 0.0, 1.7),
        (lambda x: abs(x - 0.3) - 0.1, 0.3, 1.0),
        (lambda x: math.atan(50.0 * (x - 0.77)), 0.0, 1.0),
        (lambda x: x - 0.25, 0.25, 1.0),  # a root at an end
    ]
    for f, a, b in cases:
        for lo, hi in ((a, b), (b, a)):
            for xtol in (1e-10, 2e-12, 1e-4):
                try:
                    ref = brentq(f, lo, hi, xtol=xtol)
                except RuntimeError:  # no convergence in 100 evaluations: neither converges
                    with pytest.raises(ParameterError, match="no root"):
                        brent(f, lo, hi, f(lo), f(hi), xtol, iterations=100)
                    continue
                assert brent(f, lo, hi, f(lo), f(hi), xtol) == ref, (lo, hi, xtol)


def test_brent_refuses_a_bracket_without_a_sign_change_and_nan():
    with pytest.raises(ParameterError, match="opposite signs"):
        brent(lambda x: x, 1.0, 2.0, 1.0, 2.0, 1e-10)
    with pytest.raises(ParameterError, match="is NaN"):
        brent(lambda x: math.nan, -1.0, 2.0, -1.0, 2.0, 1e-10)
    with pytest.raises(ParameterError, match="no root"):
        brent(lambda x: math.cos(x) - x, 0.0, 1.0, 1.0, math.cos(1.0) - 1.0, 1e-10, iterations=2)


@pytest.mark.parametrize("step", [0.05, 0.2])
def test_thresholds_are_the_brentq_roots_of_the_reference_function(task, step):
    """Every threshold of both springs and indexes: scipy's brentq on ``indexes`` finds the same root."""
    from scipy.optimize import brentq

    grid = grid_from_step(step)
    found = 0
    for spring in ("TS", "LS"):
        for index in ("ICE", "tau3_max"):
            eb = float(task.indexes("EB", [1.0], [index])[index][0])
            values = task.indexes(spring, grid, [index])[index] - eb
            roots = thresholds(task, spring, index, grid, values + eb)
            ref = []

            def gap(tn, spring, index, eb):
                return float(task.indexes(spring, [tn], [index])[index][0]) - eb

            for i in range(len(grid) - 1):
                if np.isfinite(values[i : i + 2]).all() and values[i] * values[i + 1] < 0:
                    args = (spring, index, eb)
                    ref.append(brentq(gap, grid[i], grid[i + 1], args=args, xtol=THRESHOLD_XTOL))
            assert len(roots) == len(ref)
            assert np.abs(np.subtract(roots, sorted(ref))).max(initial=0.0) <= THRESHOLD_XTOL
            found += len(roots)
    assert found > 0


def test_the_map_commands_options_import_no_numerical_library():
    """Building ``rr4rr map``'s parser reads the grid's limits (:mod:`rr4rr_pin.maps.grid`) only."""
    code = (
        "import json, sys\n"
        "from rr4rr_pin.app.cli import build_parser\n"
        "build_parser(['map', '--out', 'x.nc'])\n"
        "print(json.dumps(sorted(sys.modules)))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    loaded = set(json.loads(out))
    for heavy in ("xarray", "pandas", "numba", "scipy"):
        assert not {m for m in loaded if m == heavy or m.startswith(heavy + ".")}, heavy
