import numpy as np
import pytest

from rr4rr_pin.balancing import ExactBalancing, LinearSpring, TorsionalSpring, WithoutBalancing
from rr4rr_pin.balancing.registry import DEVICES
from rr4rr_pin.errors import ArgumentError, ParameterError
from rr4rr_pin.tasks.indexes import ice, mechanical_power, tau3_max
from rr4rr_pin.tasks.simulate import simplified_tau3, simulate, simulate_devices
from rr4rr_pin.tasks.trajectories import radial_task, sample, square_task


@pytest.fixture(scope="module")
def trajectories(robot):
    p = robot.params
    return {
        "S": sample(p, square_task(1.0, 0.2)),
        "R": sample(p, radial_task(0.8, 0.16)),
        "S-payload": sample(p, square_task([0.934, 1.0, 0.934, 1.0], payload=[0, 1, 0, 1])),
        "S-no-stop": sample(p, square_task(1.0)),
        "R-no-stop": sample(p, radial_task(1.0)),
    }


@pytest.mark.parametrize("name", ["S", "R", "S-payload"])
def test_pinocchio_equals_closed_form_along_the_tasks(robot, trajectories, name):
    p = robot.params
    for device in (
        WithoutBalancing(),
        ExactBalancing(),
        TorsionalSpring.tuned(p, 0.7),
        LinearSpring.tuned(p, 1.2),
    ):
        b = simulate(robot, trajectories[name], device, "closed_form")
        for method in ("pinocchio", "pinocchio_forces"):
            a = simulate(robot, trajectories[name], device, method)
            assert np.abs(a.tau - b.tau).max() < 1e-9


@pytest.mark.parametrize("name", ["S", "S-payload"])
@pytest.mark.parametrize("label", list(DEVICES))
def test_elastic_moment_by_virtual_work_equals_the_body_forces(robot, trajectories, name, label):
    """The fast path (WB by RNEA + tau_3el on tau3) is the same computation as the device's body forces."""
    device = DEVICES[label].make(robot.params, 0.9)
    fast = simulate(robot, trajectories[name], device)
    forces = simulate(robot, trajectories[name], device, "pinocchio_forces")
    # one potential V_e(theta3), two evaluations of its generalized force: rounding only, ~1e-15
    # relative per operation over a few dozen operations; 1e-12 of the largest torque is ample.
    assert np.abs(fast.tau - forces.tau).max() < 1e-12 * np.abs(forces.tau).max()
    assert fast.method == "pinocchio" and forces.method == "pinocchio_forces"


def test_fast_path_still_checks_that_the_device_fits(robot, trajectories):
    with pytest.raises(ParameterError, match="l_und"):
        simulate(robot, trajectories["S"], LinearSpring(800.0, 0.7))


def test_balancing_changes_tau3_only(robot, trajectories):
    tr = trajectories["S"]
    wb = simulate(robot, tr, WithoutBalancing(), "closed_form")
    ls = simulate(robot, tr, LinearSpring.tuned(robot.params, 1.0), "closed_form")
    assert np.abs(wb.tau[:, [0, 1, 3]] - ls.tau[:, [0, 1, 3]]).max() == 0.0
    assert np.abs(wb.tau[:, 2] - ls.tau[:, 2]).max() > 10


def test_exact_balancing_needs_no_torque_at_rest(robot, trajectories):
    tr = trajectories["S"]
    eb = simulate(robot, tr, ExactBalancing())
    assert np.abs(eb.tau[~tr.moving, 2]).max() < 1e-12
    ts = simulate(robot, tr, TorsionalSpring.tuned(robot.params, 1.0))
    assert np.abs(ts.tau[~tr.moving, 2]).min() > 0.1  # natural balancing holds a torque in the stops


def test_resonance_lowers_the_peak_torque(robot):
    """Section 6: with T_n = T_vert the torque is much lower than with EB (Fig. 9)."""
    p = robot.params
    tr = sample(p, square_task(1.0))
    eb = simulate(robot, tr, ExactBalancing(), "closed_form").tau3_max
    for spring in (TorsionalSpring.tuned(p, 1.0), LinearSpring.tuned(p, 1.0)):
        assert simulate(robot, tr, spring, "closed_form").tau3_max < 0.25 * eb


def test_simplified_tau3_is_close_but_not_equal(robot, trajectories):
    """Fig. 10: the simplified Eqs. (33)/(37) miss the J1, J2 inertial effects only."""
    tr = trajectories["S"]
    spring = TorsionalSpring.tuned(robot.params, 0.7)
    full = simulate(robot, tr, spring).tau[:, 2]
    diff = np.abs(full - simplified_tau3(robot, tr, spring))
    assert 0.1 < diff.max() < 0.2 * np.abs(full).max()
    assert diff[~tr.moving].max() < 1e-12  # at rest J1, J2 do not move


def test_power_is_torque_times_velocity(robot, trajectories):
    tr = trajectories["S"]
    r = simulate(robot, tr, WithoutBalancing())
    assert np.array_equal(r.power, r.tau * tr.theta_d)


def four_devices(p, tn=0.8):
    """WB, EB, TS, LS of the registry at natural period ``tn``."""
    return [DEVICES[label].make(p, tn) for label in ("WB", "EB", "TS", "LS")]


def assert_bit_equal(a, b):
    assert a.device is b.device and a.trajectory is b.trajectory and a.method == b.method
    for name in ("tau", "power"):
        assert np.array_equal(getattr(a, name), getattr(b, name)), name
    assert a.ice == b.ice and a.tau3_max == b.tau3_max


@pytest.mark.parametrize("name", ["S", "R", "S-no-stop", "R-no-stop", "S-payload"])
def test_devices_sharing_the_rnea_equal_separate_simulations_bit_for_bit(robot, trajectories, name):
    tr = trajectories[name]
    devices = four_devices(robot.params)
    shared = simulate_devices(robot, tr, devices)
    assert [r.label for r in shared] == ["WB", "EB", "TS", "LS"]
    for r, device in zip(shared, devices, strict=True):
        assert_bit_equal(r, simulate(robot, tr, device))
    for a, b in zip(shared, shared[1:]):  # each result owns its torques
        assert not np.shares_memory(a.tau, b.tau)


@pytest.mark.parametrize("name", ["S", "S-payload"])
def test_the_default_path_is_the_rnea_plus_the_elastic_moment_bit_for_bit(robot, trajectories, name):
    """The computation of ``simulate`` as written before ``simulate_devices`` shared it."""
    tr = trajectories[name]
    devices = four_devices(robot.params)
    for r, device in zip(simulate_devices(robot, tr, devices), devices, strict=True):
        tau = np.empty_like(tr.theta)
        masses = np.unique(tr.payload)
        for mass in masses:
            rows = slice(None) if len(masses) == 1 else tr.payload == mass
            carrying = robot.with_payload(float(mass))
            theta = tr.theta[rows]
            tau[rows] = carrying.inverse_dynamics(theta, tr.theta_d[rows], tr.theta_dd[rows])
            tau[rows, 2] += device.torque(carrying.params, theta[:, 2])
        assert np.array_equal(r.tau, tau)
        assert np.array_equal(r.power, mechanical_power(tau, tr.theta_d))
        assert r.ice == ice(tr.t, tau, tr.theta_d) and r.tau3_max == tau3_max(tau)


@pytest.mark.parametrize("method", ["closed_form", "pinocchio_forces"])
def test_the_methods_without_a_shared_rnea_equal_separate_simulations(robot, trajectories, method):
    tr = trajectories["S-payload"]
    devices = four_devices(robot.params)[2:] if method == "pinocchio_forces" else four_devices(robot.params)
    for r, device in zip(simulate_devices(robot, tr, devices, method), devices, strict=True):
        assert_bit_equal(r, simulate(robot, tr, device, method))


def test_simulate_devices_checks_its_arguments(robot, trajectories):
    tr = trajectories["S"]
    assert simulate_devices(robot, tr, []) == []
    with pytest.raises(ArgumentError, match=r"devices\[1\]"):
        simulate_devices(robot, tr, [ExactBalancing(), "LS"])
    with pytest.raises(ParameterError, match="l_und"):
        simulate_devices(robot, tr, [ExactBalancing(), LinearSpring(800.0, 0.7)])
    with pytest.raises(ParameterError, match="method"):
        simulate_devices(robot, tr, [ExactBalancing()], "rnea")
