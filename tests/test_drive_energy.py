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
