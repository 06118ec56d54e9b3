import numpy as np
import pytest

from rr4rr_pin.balancing import ExactBalancing, LinearSpring, TorsionalSpring, WithoutBalancing
from rr4rr_pin.maps.cell import base_dynamics, thresholds
from rr4rr_pin.maps.sweep import grid_from_step


@pytest.fixture(scope="module")
def base(robot):
    return base_dynamics(robot, "S", 0.0, 1.0, 1e-3)


def test_elastic_moment_basis_equals_each_devices_own_moment(base):
    """The T_n-linear basis of the separated path gives the moment of the tuned device itself."""
    p, th = base.params, base.theta3
    periods = [0.5, 1.1, 2.0]
    for label, make in (("TS", TorsionalSpring.tuned), ("LS", LinearSpring.tuned)):
        moments = base.columns(label, periods).moment
        for k, tn in enumerate(periods):
            assert np.abs(moments[:, k] - make(p, tn).torque(p, th)).max() < 1e-10
    assert np.abs(base.columns("EB", [1.0]).moment[:, 0] - ExactBalancing().torque(p, th)).max() == 0.0
    assert np.abs(base.columns("WB", [1.0]).moment[:, 0] - WithoutBalancing().torque(p, th)).max() == 0.0


def test_infeasible_tunings_are_nan_with_their_reason(base):
    """No LS with l_und >= 0 gives T_n = 20 s: NaN and the reason, the other periods computed."""
    cols = base.columns("LS", [1.0, 20.0])
    assert cols.feasible.tolist() == [True, False]
    assert np.isnan(cols.moment[:, 1]).all() and np.isfinite(cols.moment[:, 0]).all()
    assert "no linear spring at these attachment points gives T_n = 20.0 s" in cols.reasons[1]
    found = base.indexes("LS", [1.0, 20.0])
    assert np.isfinite(found["ICE"][0]) and np.isnan(found["ICE"][1])


def test_thresholds_are_roots(base):
    grid = grid_from_step(0.05)
    for spring in ("TS", "LS"):
        for index in ("ICE", "tau3_max"):
            roots = thresholds(base, spring, index, grid)
            assert len(roots) == 1
            root = roots[0]
            eb = base.indexes("EB", [1.0])[index][0]
            at = base.indexes(spring, [root - 1e-6, root, root + 1e-6])[index] - eb
            assert abs(at[1]) < 1e-6 * eb  # both sides equal at the root (Brent's xtol is 1e-10 s)
            assert at[0] * at[2] < 0  # and the difference changes sign within 1e-6 s


def test_one_period_of_the_grid_is_the_grids_tuning_and_others_are_not_memoized(robot):
    """A root search's single periods: the grid's own device and coefficients on the grid, a fresh tuning
    off it, and neither kept in the process memo (the same values as before, with no objects held)."""
    from rr4rr_pin.tasks.dynamics import _tune_grid, _tuned_grid

    fresh = base_dynamics(robot, "S", 0.2, 0.9)
    grid = [0.8, 0.9, 20.0, 1.4]
    devices, reasons, coefficients = fresh._tunings("LS", grid)
    held = _tuned_grid.cache_info().currsize
    for j, tn in enumerate([*grid, 1.234567]):
        one = fresh._tunings("LS", [tn])
        alone = _tune_grid("LS", fresh.params, (tn,), {})
        assert one[1] == alone[1]
        if alone[2] is None:
            assert one[0] == (None,) and one[2] is None
        else:
            assert one[0] == alone[0] and np.array_equal(one[2], alone[2])
            if j < len(grid):
                assert one[0][0] is devices[j] and np.array_equal(one[2][:, 0], coefficients[:, j])
    assert _tuned_grid.cache_info().currsize == held
