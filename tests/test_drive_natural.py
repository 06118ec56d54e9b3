"""Friction and natural motion: decay per cycle (viscous, Coulomb, sticking), energy to sustain it."""

import math

import numpy as np
import pytest

from rr4rr_pin import ParameterError, RobotParams
from rr4rr_pin.balancing import TorsionalSpring
from rr4rr_pin.drives import Drive, Friction, Motor, example_drivetrain, with_drives
from rr4rr_pin.drives.natural import damped_vibration, sustain_natural_motion
from rr4rr_pin.robot.closed_form import constants

DRIVES = example_drivetrain()
PARAMS = with_drives(RobotParams(), DRIVES)
SPRING = TorsionalSpring.tuned(PARAMS, 1.0)  # equilibrium at theta3 = 0, k = I_eq (2 pi)^2
I_EQ = constants(PARAMS).I_eq
K = I_EQ * (2 * math.pi) ** 2


def test_viscous_decay_per_cycle_is_the_logarithmic_decrement():
    b = 0.5
    zeta = b / (2 * math.sqrt(K * I_EQ))
    expected = math.exp(-2 * math.pi * zeta / math.sqrt(1 - zeta**2))
    r = damped_vibration(PARAMS, SPRING, Friction(viscous=b), 1e-3, cycles=3)
    decay = r.decay_per_cycle
    # successive cycles alternate by O(A) = 1e-5 (gravity's cos makes the two sides differ); the mean of
    # the two sides is O(A^2) from the linear oscillator's decrement: 1e-5 relative is ample
    assert 0.5 * (decay[0] + decay[1]) == pytest.approx(expected, rel=1e-5)
    assert np.abs(decay - expected).max() < 2e-5


def test_coulomb_friction_drops_the_amplitude_linearly_then_sticks():
    fc = 0.05
    r = damped_vibration(PARAMS, SPRING, Friction(coulomb=fc), 0.01, cycles=3)
    drop = r.drop_per_cycle
    # the linear oscillator loses 4 F_c / k per cycle; at A = 0.01 rad the two sides differ by O(A)
    assert 0.5 * (drop[0] + drop[1]) == pytest.approx(4 * fc / K, rel=1e-3)
    stuck = damped_vibration(PARAMS, SPRING, Friction(coulomb=0.3), 0.01, cycles=3)
    assert len(stuck.turning_angles) == 1  # one stroke, then held by static friction
    held = stuck.turning_angles[0]
    static = constants(PARAMS).m_eq * PARAMS.g * PARAMS.l3 * math.cos(held) - SPRING.torque(PARAMS, held)
    assert abs(static) <= 0.3
    assert (stuck.theta3[stuck.t > stuck.turning_times[0]] == held).all()


def test_pinocchio_and_the_closed_form_damped_vibrations_agree():
    f = Friction(coulomb=0.05, viscous=0.5, stribeck=0.02, stribeck_speed=0.05)
    a = damped_vibration(PARAMS, SPRING, f, 0.02, cycles=1.5, model="pinocchio", samples=50)
    b = damped_vibration(PARAMS, SPRING, f, 0.02, cycles=1.5, model="nonlinear", samples=50)
    # two formulations of the same ODE, both integrated to rtol 1e-10
    assert np.abs(a.theta3 - b.theta3).max() < 1e-9
    assert np.allclose(a.turning_angles, b.turning_angles, rtol=0, atol=1e-10)


def test_energy_to_sustain_the_natural_motion():
    b, A = 0.05, 0.1
    motor = Motor(k_t=2.0, R=1.6, J_m=4.5e-3, tau_cont=20.0, tau_peak=60.0, speed_max=50.0)
    dt = DRIVES.with_drive(2, Drive(motor, friction=Friction(viscous=b)))
    spring = TorsionalSpring.tuned(with_drives(RobotParams(), dt), 1.0)
    c = sustain_natural_motion(RobotParams(), spring, dt, A, model="linear")
    w = 2 * math.pi
    # harmonic motion: trigonometric polynomials over a period, the trapezoid is exact (to rounding)
    assert c.energy.friction[2] == pytest.approx(math.pi * b * w * A**2, rel=1e-12)
    assert c.energy.copper[2] == pytest.approx(1.6 / 4.0 * math.pi * b**2 * w * A**2, rel=1e-12)
    assert c.energy.supply == pytest.approx(c.energy.friction[2] + c.energy.copper[2], rel=1e-12)
    fc = 0.2
    dt = DRIVES.with_drive(2, Drive(motor, friction=Friction(coulomb=fc)))
    c = sustain_natural_motion(RobotParams(), spring, dt, A, model="linear")
    # 4 F_c A: the trapezoid of |sin| with its kinks on samples, O(h^2) ~ 1e-6 at 2001 samples
    assert c.energy.friction[2] == pytest.approx(4 * fc * A, rel=1e-5)
    nonlinear = sustain_natural_motion(RobotParams(), spring, dt, 0.01)
    linear = sustain_natural_motion(RobotParams(), spring, dt, 0.01, model="linear")
    # small amplitude: the nonlinear motion approaches the linear one, O(A) = 1e-2 relative at most
    assert nonlinear.energy.supply == pytest.approx(linear.energy.supply, rel=1e-2)
    with pytest.raises(
        ParameterError, match=r"amplitude must be a finite number in \(0, 1.5708\] rad, got -0.1"
    ):
        sustain_natural_motion(RobotParams(), spring, dt, -0.1)
