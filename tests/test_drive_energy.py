"""The energy of a cycle through the drives: known answers and the balance on a robot task."""

import math

import numpy as np
import pytest

from rr4rr_pin import Robot, RobotParams, sample, square_task
from rr4rr_pin.balancing import TorsionalSpring
from rr4rr_pin.drives import Drive, Driver, Drivetrain, Friction, Motor, drive_cycle, drive_task, with_drives
from rr4rr_pin.drives.integrals import negative_part, positive_part, trapezoid

K_T, R = 0.8, 1.5


def motor(J_m: float = 0.0) -> Motor:
    return Motor(k_t=K_T, R=R, J_m=J_m, tau_cont=5.0, tau_peak=15.0, speed_max=400.0)


def same(drive: Drive, driver: Driver | None = None) -> Drivetrain:
    return Drivetrain((drive, drive, drive, drive), driver or Driver())


def test_positive_and_negative_parts_are_exact_for_a_linear_power():
    t = np.array([0.0, 1.0, 3.0])
    p = np.array([2.0, -2.0, -2.0])  # crosses zero at t = 0.5
    assert positive_part(t, p) == 0.5 * 0.5 * 2.0
    assert negative_part(t, p) == 0.5 * 0.5 * 2.0 + 4.0
    rng = np.random.default_rng(0)
    t, p = np.sort(rng.uniform(0, 1, 50)), rng.normal(size=(50, 3))
    # the identity int P+ - int P- = int P, to rounding of sums of ~50 terms
    assert np.allclose(positive_part(t, p) - negative_part(t, p), trapezoid(t, p), rtol=0, atol=1e-14)


def test_constant_speed_against_viscous_friction():
    b, w, T, n, eta = 0.3, 2.0, 1.5, 5.0, 0.85
    drive = Drive(motor(J_m=1e-3), gear_ratio=n, gear_efficiency=eta, friction=Friction(viscous=b))
    t = np.linspace(0.0, T, 31)
    qd = np.full((31, 4), w)
    zero = np.zeros((31, 4))
    c = drive_cycle(t, qd, zero, zero, same(drive)).energy
    tau_m = b * w / (n * eta)
    # a constant integrand: the trapezoid is exact, so every term to rounding (1e-13)
    assert np.allclose(c.friction, b * w**2 * T, rtol=1e-13)
    assert np.allclose(c.gear, b * w**2 * T * (1 / eta - 1), rtol=1e-13)
    assert np.allclose(c.copper, R / K_T**2 * tau_m**2 * T, rtol=1e-13)
    assert np.allclose(c.electrical, (tau_m * n * w + R / K_T**2 * tau_m**2) * T, rtol=1e-13)
    assert c.supply == pytest.approx(4 * c.electrical[0], rel=1e-13)
    assert c.regenerated == c.dumped == 0.0


@pytest.mark.parametrize("driver", [Driver("per_axis", 1.0), Driver("dc_bus", 1.0)])
def test_pure_inertia_move_copper_loss_in_closed_form(driver):
    # a rest-to-rest cycloidal move q = h (t/T - sin(2 pi t/T) / (2 pi)) of a load J_L, direct drive
    h, T, J_L, J_m = 1.2, 0.5, 0.04, 0.01
    t = np.linspace(0.0, T, 201)
    s = 2 * math.pi * t / T
    qd = h / T * (1 - np.cos(s))
    qdd = 2 * math.pi * h / T**2 * np.sin(s)
    drive = Drive(motor(J_m))
    cols = np.column_stack([qd] * 4), np.column_stack([qdd] * 4)
    tau_j = (J_L + J_m) * cols[1]  # the joint torque of a robot carrying the rotor (armature J_m)
    c = drive_cycle(t, *cols, tau_j, same(drive, driver)).energy
    copper = R / K_T**2 * (J_L + J_m) ** 2 * (2 * math.pi * h / T**2) ** 2 * T / 2
    # trigonometric polynomials over a full period: the trapezoid is exact, so to rounding (1e-12)
    assert np.allclose(c.copper, copper, rtol=1e-12)
    assert np.allclose(c.links + c.rotor, 0.0, atol=1e-12 * copper)
    # full regeneration: the supply pays the copper loss only
    assert c.supply == pytest.approx(4 * copper, rel=1e-12)


def test_drivers_order_the_supply_energy():
    h, T = 1.0, 0.4
    t = np.linspace(0.0, T, 101)
    s = 2 * math.pi * t / T
    qd = np.column_stack([h / T * (1 - np.cos(s)) * k for k in (1.0, -1.0, 0.5, 0.0)])
    qdd = np.column_stack([2 * math.pi * h / T**2 * np.sin(s) * k for k in (1.0, -1.0, 0.5, 0.0)])
    tau = 0.05 * qdd + np.roll(qdd, 1, axis=1) * 0.01
    dr = Drive(motor())
    e = {
        name: drive_cycle(t, qd, qdd, tau, same(dr, driver)).energy
        for name, driver in {
            "none": Driver("none"),
            "axis": Driver("per_axis", 0.7),
            "bus0": Driver("dc_bus", 0.0),
            "bus": Driver("dc_bus", 0.7),
        }.items()
    }
    assert e["none"].supply > e["axis"].supply > e["bus"].supply
    assert e["none"].supply >= e["bus0"].supply > e["bus"].supply
    for c in e.values():  # identities of one integration rule: to rounding
        assert abs(c.balance_residual) < 1e-12 * c.supply


def test_energy_balance_of_a_robot_task_closes():
    rotor = Motor(k_t=3.0, R=0.6, J_m=0.02, tau_cont=40.0, tau_peak=120.0, speed_max=40.0)
    geared = Drive(motor(2e-5), gear_ratio=40.0, gear_efficiency=0.9, friction=Friction(0.4, 0.05, 0.2))
    direct = Drive(rotor, friction=Friction(0.3, 0.1))
    dt = Drivetrain((geared, geared, direct, geared), Driver("per_axis", 0.6))
    params = with_drives(RobotParams(), dt)
    spring = TorsionalSpring.tuned(params, 0.8)
    # half of the first move of task S: the robot's kinetic and potential energy both change
    full = sample(params, square_task(T_vert=0.4), dt=5e-5)
    keep = full.t <= 0.27
    t, q, qd, qdd = full.t[keep], full.theta[keep], full.theta_d[keep], full.theta_dd[keep]
    robot = Robot(params)
    tau = robot.inverse_dynamics(q, qd, qdd, balancing=spring)
    c = drive_cycle(t, qd, qdd, tau, dt).energy
    energy = robot.energy(q[[0, -1]], qd[[0, -1]], robot.balancing_elements(spring))["total"]
    change = float(energy[1] - energy[0])
    assert abs(change) > 1.0  # a real change of the robot's energy [J]
    work = float((c.links + c.rotor).sum())
    # the work of the joint torques by the trapezoid at 0.05 ms against Pinocchio's energies at the ends
    # (its kinetic energy includes the armature): the trapezoid's O(h^2) error is ~2e-6 relative at
    # 0.2 ms, so ~1.3e-7 here, inside 1e-6
    assert work == pytest.approx(change, rel=1e-6)
    # electrical in (what the motors draw) - regenerated = change of the robot's energy + copper,
    # friction and gear losses + braking energy not regenerated (brake resistor)
    electrical_in = float(c.motoring.sum())
    assert electrical_in - c.regenerated == pytest.approx(change + c.losses + c.dumped, rel=1e-6)
    assert c.regenerated == pytest.approx(0.6 * c.braking.sum(), rel=1e-15)
    assert abs(c.balance_residual) < 1e-12 * c.supply  # one integration rule: to rounding
    assert (c.copper > 0).all() and (c.friction > 0).all() and (c.gear[[0, 1, 3]] > 0).all()


def test_drive_task_uses_the_robot_with_the_rotors():
    big = Motor(k_t=3.0, R=0.6, J_m=0.3, tau_cont=40.0, tau_peak=120.0, speed_max=40.0)
    dt = Drivetrain((Drive(motor()), Drive(motor()), Drive(big), Drive(motor())))
    params = with_drives(RobotParams(), dt)
    task = sample(params, square_task(T_vert=0.5, T_stop=0.1), dt=2e-3)
    spring = TorsionalSpring.tuned(params, 1.0)
    a = drive_task(RobotParams(), task, spring, dt)
    b = drive_task(params, task, spring, dt, method="closed_form")
    # Pinocchio and the closed form, both with the armature: to rounding of ~10 J
    assert a.cycle.energy.supply == pytest.approx(b.cycle.energy.supply, rel=1e-9)
    assert np.allclose(a.result.tau[:, 2] - b.result.tau[:, 2], 0.0, atol=1e-9)


def numbers(data, path=()):
    """Every number of a JSON-ready dict with its path of keys (bools and strings are not numbers)."""
    if isinstance(data, dict):
        for key, value in data.items():
            yield from numbers(value, (*path, key))
    elif isinstance(data, list):
        for i, value in enumerate(data):
            yield from numbers(value, (*path, i))
    elif isinstance(data, (int, float)) and not isinstance(data, bool):
        yield path, data


def unit_of(path, units):
    """The unit of a number: that of the first key on its path in the units table (summary_units)."""
    return next((units[k] for k in path if isinstance(k, str) and k in units), None)


def test_cycle_summary_is_the_cycle_in_one_convention():
    import json

    from rr4rr_pin.balancing import LinearSpring
    from rr4rr_pin.drives import cycle_summary, example_drivetrain, size_axes, summary_units

    dt = example_drivetrain()
    p = with_drives(RobotParams(), dt)
    task = sample(p, square_task(T_vert=0.8, T_stop=0.1), dt=4e-3)
    cycle = drive_task(p, task, LinearSpring.tuned(p, 0.8), dt).cycle
    sizing = size_axes(cycle, dt)
    s = cycle_summary(cycle, sizing, dt)
    units = summary_units()
    found = list(numbers(s))
    assert len(found) == 4 + 4 * 4 + 4 * (7 + 3)  # scalars, 4 lists of 4, per axis 7 values and 3 margins
    assert all(unit_of(path, units) is not None for path, _ in found), [
        p for p, _ in found if not unit_of(p, units)
    ]
    assert unit_of(("axes", 0, "margins", "rms"), units) == "- (fraction of the rating)"
    assert unit_of(("axes", 0, "rms"), units) == "N m" and unit_of(("copper", 1), units) == "J"
    # the numbers are the cycle's, bit for bit, in plain Python types
    e = cycle.energy
    assert (s["supply"], s["regenerated"], s["dumped"], s["cycle"]) == (
        e.supply,
        e.regenerated,
        e.dumped,
        cycle.duration,
    )
    for key in ("copper", "friction", "gear", "positive_work"):
        assert s[key] == getattr(e, key).tolist() and all(type(v) is float for v in s[key])
    assert s["driver"] == "per_axis"
    for axis, a in zip(s["axes"], sizing):
        assert axis["motor"] == a.motor and axis["passes"] == a.passes and axis["failed"] == a.failed
        assert [
            axis[k] for k in ("rms", "tau_cont", "peak", "tau_peak", "speed", "speed_max", "outside")
        ] == [a.rms, a.tau_cont, a.peak, a.tau_peak, a.speed, a.speed_max, a.outside]
        assert axis["margins"] == a.margins  # fractions (rating / required - 1), not percents
    assert s["axes"][0]["margins"]["rms"] == sizing[0].tau_cont / sizing[0].rms - 1.0
    assert json.loads(json.dumps(s, allow_nan=False)) == s


def test_cycle_summary_writes_an_infinite_margin_as_none_and_checks_its_inputs():
    import json

    from rr4rr_pin import ParameterError
    from rr4rr_pin.drives import cycle_summary, size_axes

    dt = same(Drive(motor()))
    t = np.linspace(0.0, 1.0, 11)
    cycle = drive_cycle(t, np.zeros((11, 4)), np.zeros((11, 4)), np.zeros((11, 4)), dt)  # nothing required
    sizing = size_axes(cycle, dt)
    s = cycle_summary(cycle, sizing, dt)
    assert s["axes"][0]["margins"] == {"rms": None, "peak": None, "speed": None} and s["axes"][0]["passes"]
    json.dumps(s, allow_nan=False)  # valid JSON
    with pytest.raises(ParameterError, match=r"^sizing must be 4 AxisSizing \(J1..J4\)"):
        cycle_summary(cycle, sizing[:3], dt)
    other = same(
        Drive(Motor(k_t=1.0, R=1.0, J_m=0.0, tau_cont=1.0, tau_peak=1.0, speed_max=1.0, name="other"))
    )
    with pytest.raises(
        ParameterError, match="^sizing of J1 is of motor 'motor', the drivetrain's is 'other'$"
    ):
        cycle_summary(cycle, sizing, other)


def test_the_units_table_has_no_key_the_summaries_lack():
    from rr4rr_pin.drives import LineYear, cycle_summary, size_axes, summary_units, year_summary

    dt = same(Drive(motor()))
    t = np.linspace(0.0, 1.0, 11)
    cycle = drive_cycle(t, np.ones((11, 4)), np.zeros((11, 4)), np.ones((11, 4)), dt)
    keys = set()
    for data in (cycle_summary(cycle, size_axes(cycle, dt), dt), year_summary(LineYear(1e6, 10.0, 0.3))):
        keys |= {k for path, _ in numbers(data) for k in path if isinstance(k, str)}
    assert set(summary_units()) <= keys


def _payload_task():
    """A square task with stops whose payload changes at the corners (two payload stretches)."""
    from rr4rr_pin.tasks.trajectories import square_task as square

    return sample(
        RobotParams(), square([0.5, 0.6, 0.5, 0.6], [0.1] * 4, payload=[0.5, 1.5, 0.5, 1.5]), dt=2e-3
    )


def _drivetrains():
    from rr4rr_pin.drives import example_catalogue, example_drivetrain

    ex = example_drivetrain()
    big = Motor(k_t=3.0, R=0.6, J_m=0.3, tau_cont=40.0, tau_peak=120.0, speed_max=40.0)
    yield ex
    yield ex.with_drive(2, ex.drives[2].with_motor(example_catalogue()["DD-80"]))
    yield Drivetrain(
        (Drive(motor(1e-4), 50.0), Drive(motor(2e-4), 30.0), Drive(big), Drive(motor(1e-5), 20.0))
    )


@pytest.mark.parametrize("payloads", [False, True])
def test_task_dynamics_is_drive_task(payloads):
    """The shared rotor-free dynamics plus each drivetrain's armature: drive_task's numbers."""
    from rr4rr_pin.balancing import ExactBalancing, LinearSpring, WithoutBalancing
    from rr4rr_pin.drives.task import LinkDynamics

    task = (
        _payload_task() if payloads else sample(RobotParams(), square_task(T_vert=0.5, T_stop=0.1), dt=2e-3)
    )
    assert (len(np.unique(task.payload)) > 1) == payloads
    shared = LinkDynamics(RobotParams(), task)
    on_robot = LinkDynamics(Robot(), task)  # a Robot without rotors is used as it is
    devices = [
        lambda p: WithoutBalancing(),
        lambda p: ExactBalancing(),
        lambda p: TorsionalSpring.tuned(p, 0.8),
        lambda p: LinearSpring.tuned(p, 0.6),
    ]
    for dt in _drivetrains():
        for make in devices:
            device = make(with_drives(RobotParams(), dt))
            ref = drive_task(RobotParams(), task, device, dt)
            for got in (shared.drive_task(device, dt), on_robot.drive_task(device, dt)):
                scale = np.abs(ref.result.tau).max()
                np.testing.assert_allclose(got.result.tau, ref.result.tau, rtol=1e-12, atol=1e-12 * scale)
                power = np.abs(ref.result.power).max()
                np.testing.assert_allclose(got.result.power, ref.result.power, rtol=1e-12, atol=1e-12 * power)
                assert got.result.ice == pytest.approx(ref.result.ice, rel=1e-12)
                assert got.result.tau3_max == pytest.approx(ref.result.tau3_max, rel=1e-12)
                assert got.result.device is device and got.result.method == ref.result.method
                ce, re = got.cycle.energy, ref.cycle.energy
                assert ce.supply == pytest.approx(re.supply, rel=1e-12)
                np.testing.assert_allclose(ce.copper, re.copper, rtol=1e-12)
                np.testing.assert_allclose(
                    got.cycle.motor_torque, ref.cycle.motor_torque, rtol=1e-12, atol=1e-12 * scale
                )
    # a robot already carrying rotors is solved without them: its armature is each drivetrain's
    ex = next(_drivetrains())
    got = LinkDynamics(with_drives(RobotParams(), dt), task).drive_task(ExactBalancing(), ex)
    ref = drive_task(RobotParams(), task, ExactBalancing(), ex)
    np.testing.assert_allclose(got.result.tau, ref.result.tau, rtol=1e-12, atol=1e-12 * scale)
