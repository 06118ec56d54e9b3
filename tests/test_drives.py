"""The drive models: validation, friction, the gear's power flow, the rotor in I_eq (one owner)."""

import math

import numpy as np
import pytest

from rr4rr_pin import ParameterError, Robot, RobotParams, torques
from rr4rr_pin.balancing import LinearSpring, TorsionalSpring, stiffness_for_period
from rr4rr_pin.balancing.natural_motion import LockedFourBar, natural_period
from rr4rr_pin.drives import Drive, Driver, Drivetrain, Friction, Motor, with_drives

MOTOR = Motor(k_t=0.5, R=1.2, J_m=2e-4, tau_cont=1.0, tau_peak=3.0, speed_max=300.0, name="m")


def drivetrain(n: float = 1.0, j3: float = 0.05) -> Drivetrain:
    big = Motor(k_t=2.0, R=0.8, J_m=j3, tau_cont=30.0, tau_peak=90.0, speed_max=30.0, name="dd")
    small = Drive(MOTOR, gear_ratio=50.0, gear_efficiency=0.8)
    return Drivetrain((small, small, Drive(big, gear_ratio=n), small))


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"k_t": 0.0}, "k_t must be a finite number in (0.0, inf), got 0.0"),
        ({"R": -1.0}, "R must be a finite number in [0.0, inf), got -1.0"),
        ({"tau_peak": 0.5}, "tau_peak must be >= tau_cont = 1.0 N m, got 0.5 (m)"),
        ({"speed_max": math.nan}, "speed_max must be a finite number in (0.0, inf), got nan"),
    ],
)
def test_motor_validation(kwargs, message):
    fields = {"k_t": 0.5, "R": 1.2, "J_m": 2e-4, "tau_cont": 1.0, "tau_peak": 3.0, "speed_max": 300.0}
    with pytest.raises(ParameterError) as err:
        Motor(**{**fields, **kwargs}, name="m")
    assert str(err.value) == message


def test_drive_and_driver_validation():
    with pytest.raises(ParameterError, match=r"gear_efficiency must be a finite number in \(0.0, 1.0\]"):
        Drive(MOTOR, gear_efficiency=1.2)
    with pytest.raises(ParameterError, match=r"driver mode must be one of \('none', 'per_axis', 'dc_bus'\)"):
        Driver("grid")
    with pytest.raises(ParameterError, match="armature must be 4 finite reflected rotor inertias"):
        RobotParams(armature=(0.0, 0.0, -1.0, 0.0))


def test_friction_known_values():
    f = Friction(coulomb=2.0, viscous=0.5, stribeck=1.0, stribeck_speed=0.1)
    w = np.array([-1.0, -0.1, 0.0, 0.1, 1.0])
    expected = (2.0 + np.exp(-((w / 0.1) ** 2))) * np.sign(w) + 0.5 * w
    assert np.array_equal(f.torque(w), expected)
    assert f.torque(0.0) == 0.0  # at rest: no friction power, no torque added
    assert f.torque(0.1) == pytest.approx(2.0 + math.exp(-1.0) + 0.05, rel=1e-15)


def test_gear_efficiency_follows_the_power_flow():
    d = Drive(MOTOR, gear_ratio=10.0, gear_efficiency=0.8)
    # motoring: the motor supplies the losses; back-driven: the load supplies them
    assert d.motor_torque(4.0, 1.0, 0.0) == pytest.approx(4.0 / (10 * 0.8), rel=1e-15)
    assert d.motor_torque(-4.0, 1.0, 0.0) == pytest.approx(-4.0 * 0.8 / 10, rel=1e-15)
    # the rotor's inertia is taken out of the joint torque and added on the motor side, past the gear
    qdd = 3.0
    tau_j = 4.0 + d.reflected_inertia * qdd
    assert d.motor_torque(tau_j, 1.0, qdd) == pytest.approx(4.0 / 8.0 + MOTOR.J_m * 10 * qdd, rel=1e-14)


def test_envelope():
    m = Motor(k_t=0.5, R=1.0, J_m=0.0, tau_cont=1.0, tau_peak=3.0, speed_max=300.0, voltage=100.0)
    # voltage line: k_t (U - k_t w) / R = 0.5 (100 - 0.5 w)
    assert np.allclose(m.max_torque_at([0.0, 190.0, 199.0, 250.0, 301.0]), [3.0, 2.5, 0.25, 0.0, 0.0])


def test_rotor_inertia_enters_i_eq_and_both_dynamics_paths():
    dt = drivetrain()
    p = with_drives(RobotParams(), dt)
    assert p.armature == (50**2 * 2e-4, 50**2 * 2e-4, 0.05, 50**2 * 2e-4)
    rng = np.random.default_rng(3)
    q, qd, qdd = rng.uniform(-0.5, 0.5, (6, 4)), rng.normal(size=(6, 4)), rng.normal(size=(6, 4))
    tau_pin, tau_cf = Robot(p).inverse_dynamics(q, qd, qdd), torques(p, q, qd, qdd)
    # two formulations of the same model: agreement to rounding of ~10 N m torques
    assert np.abs(tau_pin - tau_cf).max() < 1e-9
    assert np.allclose(tau_cf - torques(RobotParams(), q, qd, qdd), qdd * np.array(p.armature), atol=1e-12)


@pytest.mark.parametrize("device", [TorsionalSpring, LinearSpring])
def test_tuning_on_the_driven_robot_gives_the_period_with_the_rotor(device):
    p = with_drives(RobotParams(), drivetrain(j3=0.2))
    spring = device.tuned(p, 1.0)
    assert stiffness_for_period(p, 1.0) > stiffness_for_period(RobotParams(), 1.0) * 1.05
    # the closed form and Pinocchio (CRBA with the armature, FD stiffness ~1e-12) both see the rotor
    assert natural_period(p, spring) == pytest.approx(1.0, rel=1e-9)
    assert LockedFourBar(Robot(p), spring).natural_period() == pytest.approx(1.0, rel=1e-9)
    # the same spring on the robot without the rotor vibrates faster: sqrt(k_T4 / (k_T4 + J_r3))
    assert natural_period(RobotParams(), spring) < 0.97
