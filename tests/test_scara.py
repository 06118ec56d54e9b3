"""The conventional SCARA: kinematics, the vertical-axis force balance by hand, energy, ball screw."""

import math

import numpy as np
import pytest

from rr4rr_pin import RobotParams, UnreachableError, sample, square_task
from rr4rr_pin.drives import Friction, Motor, drive_cycle, example_drivetrain
from rr4rr_pin.scara import BallScrew, Scara, ScaraParams, VerticalSpring, scara_run, with_drives

RNG = np.random.default_rng(7)
SCREW = BallScrew(lead=0.02, efficiency=0.9, screw_inertia=1.5e-5, friction=Friction(5.0, 10.0))
MOTOR = Motor(k_t=0.45, R=3.0, J_m=4e-5, tau_cont=0.64, tau_peak=1.9, speed_max=630.0)


def states(n=6):
    q = RNG.uniform(-0.25, 0.25, (n, 4))
    q[:, 1] += 1.0
    return q, RNG.normal(size=(n, 4)), RNG.normal(size=(n, 4))


def test_kinematics_pinocchio_and_ik():
    s = Scara()
    q, qd, qdd = states()
    assert np.abs(s.fk(q) - s.fk_pinocchio(q)).max() < 1e-14  # one formula, rounding only
    # the Cartesian velocity and acceleration of (q, qd, qdd) by central differences along the motion
    h = 1e-4

    def x_of(t):
        return s.fk(q + qd * t + 0.5 * qdd * t**2)

    xd = (x_of(h) - x_of(-h)) / (2 * h)
    xdd = (x_of(h) - 2 * x_of(0.0) + x_of(-h)) / h**2
    back, backd, backdd = s.ik(s.fk(q), xd, xdd)
    assert np.abs(back - q).max() < 1e-12
    # central differences: O(h^2) ~ 1e-8 for the velocity, O(h^2) + eps/h^2 ~ 1e-7 for the acceleration
    assert np.abs(backd - qd).max() < 1e-7 and np.abs(backdd - qdd).max() < 1e-5
    with pytest.raises(UnreachableError, match="the SCARA cannot reach"):
        s.ik([[0.7, 0.0, 0.9, 0.0]], [[0.0] * 4], [[0.0] * 4])  # above the stroke


def test_vertical_axis_force_balance_by_hand():
    sp = ScaraParams(armature=(0.0, 0.0, 2.5, 0.0))
    spring = VerticalSpring(k=300.0, F0=20.0)
    q, qd, qdd = states()
    tau = Scara(sp).inverse_dynamics(q, qd, qdd, spring)
    by_hand = (
        (sp.m_quill + sp.robot.m6) * (qdd[:, 2] + sp.robot.g) + 2.5 * qdd[:, 2] - (20.0 - 300.0 * q[:, 2])
    )
    # the vertical axis is decoupled from J1, J2, J4 (all axes vertical): equal to rounding of ~50 N
    assert np.abs(tau[:, 2] - by_hand).max() < 1e-12
    # J4 carries only the vertical moments of the quill and L6
    izz = sp.I_quill + sp.robot.IG6
    assert np.allclose(tau[:, 3], izz * (qdd[:, 0] + qdd[:, 1] + qdd[:, 3]), rtol=0, atol=1e-13)


def test_work_of_a_task_is_the_change_of_energy():
    dt = example_drivetrain().with_drive(2, SCREW.drive(MOTOR))
    sp = with_drives(ScaraParams(), dt)
    task = sample(RobotParams(), square_task(T_vert=0.5), dt=5e-5)
    keep = task.t <= 0.3
    s = Scara(sp)
    q, qd, qdd = s.ik(task.x[keep], task.xd[keep], task.xdd[keep])
    spring = VerticalSpring.tuned(sp, 0.5)
    tau = s.inverse_dynamics(q, qd, qdd, spring)
    c = drive_cycle(task.t[keep], qd, qdd, tau, dt).energy
    e = s.energy(q[[0, -1]], qd[[0, -1]], spring)
    # trapezoid at 0.05 ms against Pinocchio's energies (with the rotors) at the ends: O(h^2) ~ 1e-7
    assert float((c.links + c.rotor).sum()) == pytest.approx(e[1] - e[0], rel=1e-6)
    assert abs(c.balance_residual) < 1e-12 * c.supply


def test_ball_screw_known_answer():
    # lifting at constant speed v: F = m_v g + viscous * v + Coulomb; motor torque F p / (2 pi eta)
    v, T = 0.1, 1.0
    d = SCREW.drive(MOTOR)
    assert d.reflected_inertia == pytest.approx((2 * math.pi / 0.02) ** 2 * (4e-5 + 1.5e-5), rel=1e-15)
    assert SCREW.back_efficiency == pytest.approx(2 - 1 / 0.9, rel=1e-15)
    sp = ScaraParams()
    force = sp.vertical_mass * sp.robot.g
    t = np.linspace(0, T, 11)
    qd = np.zeros((11, 4))
    qd[:, 2] = v
    tau = np.zeros((11, 4))
    tau[:, 2] = force
    dt = example_drivetrain().with_drive(2, d)
    cycle = drive_cycle(t, qd, np.zeros((11, 4)), tau, dt)
    load = force + 5.0 + 10.0 * v
    assert cycle.motor_torque[0, 2] == pytest.approx(load * 0.02 / (2 * math.pi * 0.9), rel=1e-14)
    # lowering: the load back-drives the screw at 2 - 1/eta
    tau[:, 2], qd[:, 2] = force, -v
    cycle = drive_cycle(t, qd, np.zeros((11, 4)), tau, dt)
    down = force - 5.0 - 10.0 * v
    assert cycle.motor_torque[0, 2] == pytest.approx(down * 0.02 * (2 - 1 / 0.9) / (2 * math.pi), rel=1e-14)


def test_scara_run_counterbalance_saves_energy():
    dt = example_drivetrain().with_drive(2, SCREW.drive(MOTOR))
    task = sample(RobotParams(), square_task(T_vert=0.8, T_stop=0.16), dt=2e-3)
    sp = ScaraParams()
    plain = scara_run(sp, task, dt)
    balanced = scara_run(sp, task, dt, VerticalSpring.counterbalance(sp))
    assert balanced.cycle.energy.supply < plain.cycle.energy.supply
    # with the constant-force counterbalance the J3 force is the inertial force only
    m = sp.vertical_mass + with_drives(sp, dt).armature[2]
    assert np.abs(balanced.tau[:, 2] - m * plain.qdd[:, 2]).max() < 1e-10


def test_scara_task_is_scara_run():
    """The IK and rotor-free RNEA once, each drivetrain's armature added: scara_run's numbers."""
    from rr4rr_pin.scara import ScaraTask
    from rr4rr_pin.tasks.trajectories import square_task as square

    p = RobotParams()
    tasks = [
        sample(p, square_task(T_vert=0.8, T_stop=0.16), dt=2e-3),
        sample(p, square([0.5, 0.6, 0.5, 0.6], [0.1] * 4, payload=[0.5, 1.5, 0.5, 1.5]), dt=2e-3),
    ]
    sp = ScaraParams(p, armature=(0.1, 0.2, 0.3, 0.4))  # its own armature is replaced by the drives'
    big = Motor(k_t=1.2, R=0.8, J_m=6e-4, tau_cont=3.0, tau_peak=9.0, speed_max=300.0)
    screws = [SCREW, BallScrew(lead=0.01, efficiency=0.7, screw_inertia=3e-5)]
    for task in tasks:
        shared = ScaraTask(sp, task)
        for screw in screws:
            for m in (MOTOR, big):
                dt = example_drivetrain().with_drive(2, screw.drive(m))
                with_rotors = with_drives(sp, dt)
                for spring in (
                    None,
                    VerticalSpring.counterbalance(sp),
                    VerticalSpring.tuned(with_rotors, 0.8),
                ):
                    ref, got = scara_run(sp, task, dt, spring), shared.run(dt, spring)
                    for a, b in ((got.q, ref.q), (got.qd, ref.qd), (got.qdd, ref.qdd)):
                        assert np.array_equal(a, b)  # the same IK
                    scale = np.abs(ref.tau).max()
                    np.testing.assert_allclose(got.tau, ref.tau, rtol=1e-12, atol=1e-12 * scale)
                    assert got.cycle.energy.supply == pytest.approx(ref.cycle.energy.supply, rel=1e-12)
                    torque = np.abs(ref.cycle.motor_torque).max()
                    np.testing.assert_allclose(
                        got.cycle.motor_torque, ref.cycle.motor_torque, rtol=1e-12, atol=1e-12 * torque
                    )
