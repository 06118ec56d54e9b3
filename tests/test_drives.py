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
        ({"k_t": 0.0}, "k_t must be a finite number in [0.0001, 1000] N m/A, got 0.0"),
        ({"R": -1.0}, "R must be a finite number in [0, 10000] ohm, got -1.0"),
        ({"J_m": True}, "J_m must be a finite number in [0, 100] kg m^2, got True"),
        ({"tau_peak": 0.5}, "tau_peak must be >= tau_cont = 1.0 N m, got 0.5 (m)"),
        ({"speed_max": math.nan}, "speed_max must be a finite number in [0.01, 100000] rad/s, got nan"),
        (
            {"voltage": 10**400},
            "voltage must be a finite number in [1, 100000] V, got an integer of 401 digits",
        ),
        ({"name": ""}, "name must be a non-empty string of at most 200 characters, got ''"),
    ],
)
def test_motor_validation(kwargs, message):
    fields = {"k_t": 0.5, "R": 1.2, "J_m": 2e-4, "tau_cont": 1.0, "tau_peak": 3.0, "speed_max": 300.0}
    with pytest.raises(ParameterError) as err:
        Motor(**{**fields, "name": "m", **kwargs})
    assert str(err.value) == message


def test_drive_and_driver_validation():
    with pytest.raises(
        ParameterError, match=r"^gear_efficiency must be a finite number in \[0.01, 1\], got 1.2$"
    ):
        Drive(MOTOR, gear_efficiency=1.2)
    with pytest.raises(
        ParameterError, match=r"^input_inertia must be a finite number in \[0, 100\] kg m\^2, got -1$"
    ):
        Drive(MOTOR, input_inertia=-1)
    with pytest.raises(ParameterError, match=r"^motor must be a Motor, got 'm'$"):
        Drive("m")  # type: ignore[arg-type]
    with pytest.raises(
        ParameterError, match=r"^stribeck_speed must be a finite number in \[1e-06, 10000\] rad/s, got 0$"
    ):
        Friction(stribeck_speed=0)
    with pytest.raises(
        ParameterError, match=r"^coulomb must be a finite number in \[0, 100000\] N m, got '1'$"
    ):
        Friction(coulomb="1")  # type: ignore[arg-type]
    with pytest.raises(
        ParameterError, match=r"^driver mode must be one of \['none', 'per_axis', 'dc_bus'\], got 'grid'$"
    ):
        Driver("grid")
    with pytest.raises(ParameterError, match=r"^efficiency must be a finite number in \[0, 1\], got 1.5$"):
        Driver("dc_bus", 1.5)
    with pytest.raises(ParameterError, match=r"^drives must be 4 Drive objects \(J1..J4\)"):
        Drivetrain((Drive(MOTOR),) * 3)  # type: ignore[arg-type]
    with pytest.raises(ParameterError, match="armature must be 4 finite reflected rotor inertias"):
        RobotParams(armature=(0.0, 0.0, -1.0, 0.0))


def test_numbers_are_stored_as_floats():
    m = Motor(k_t=1, R=np.float64(0.5), J_m=0, tau_cont=2, tau_peak=np.int64(3), speed_max=10, voltage=48)
    assert all(
        type(getattr(m, f)) is float
        for f in ("k_t", "R", "J_m", "tau_cont", "tau_peak", "speed_max", "voltage")
    )
    d = Drive(m, gear_ratio=50, gear_efficiency=1, input_inertia=0, backdrive_efficiency=np.float32(0.5))
    assert (
        type(d.gear_ratio) is float
        and type(d.backdrive_efficiency) is float
        and d.backdrive_efficiency == 0.5
    )
    assert type(Friction(coulomb=1).coulomb) is float and type(Driver("dc_bus", 1).efficiency) is float
    assert Drivetrain([d, d, d, d]).drives == (d, d, d, d)  # a list given is stored as a tuple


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
