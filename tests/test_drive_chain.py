"""The energy of any closed chain's motion through one drive per actuator (rr4rr_pin.drives.chain)."""

from __future__ import annotations

import numpy as np
import pytest

from rr4rr_pin import Robot, RobotParams
from rr4rr_pin.balancing import TorsionalSpring
from rr4rr_pin.chain import ChainMotion, PointToPointSpring
from rr4rr_pin.chain.examples import five_bar
from rr4rr_pin.drives import Drive, Driver, Drivetrain, Friction, Motor, chain_cycle, drive_cycle, with_drives
from rr4rr_pin.errors import ParameterError
from rr4rr_pin.tasks.spec import TaskSpec

MOTOR = Motor(k_t=0.5, R=1.2, J_m=2e-5, tau_cont=2.0, tau_peak=6.0, speed_max=300.0)
GEARED = Drive(MOTOR, gear_ratio=30.0, gear_efficiency=0.85, friction=Friction(0.05, 0.01))


def test_the_rr4rr_is_the_case_of_its_four_drives():
    """chain_cycle on the RR-4R-R (rotors added on each axis) equals drive_cycle of the robot carrying them."""
    direct = Drive(Motor(k_t=3.0, R=0.6, J_m=0.02, tau_cont=40.0, tau_peak=120.0, speed_max=40.0))
    dt = Drivetrain((GEARED, GEARED, direct, GEARED), Driver("per_axis", 0.6))
    params = RobotParams()
    spring = TorsionalSpring.tuned(params, 0.8)
    tr = TaskSpec("S", 0.8, 0.1).sample(params, 1e-3)
    carrying = Robot(with_drives(params, dt))
    tau = carrying.inverse_dynamics(tr.theta, tr.theta_d, tr.theta_dd, balancing=spring)
    reference = drive_cycle(tr.t, tr.theta_d, tr.theta_dd, tau, dt)
    robot = Robot(params)
    motion = ChainMotion(tr.t, tr.theta, tr.theta_d, tr.theta_dd)
    found = chain_cycle(robot, motion, dt.drives, dt.driver, robot.balancing_elements(spring))
    scale = np.abs(reference.electrical_power).max()
    assert np.abs(found.electrical_power - reference.electrical_power).max() < 1e-12 * scale
    assert found.energy.supply == pytest.approx(reference.energy.supply, rel=1e-12)


def test_a_five_bar_cycle_balances_its_joules():
    """Two drives on the five-bar with two springs: supply = change of energy + losses + dumped, to rounding."""
    chain = five_bar()
    springs = [
        PointToPointSpring("spring_ground_1", "spring_distal_1", 50.0, 0.1),
        PointToPointSpring("spring_ground_2", "spring_distal_2", 50.0, 0.1),
    ]
    motion = ChainMotion.from_waypoints([[-0.4, 0.3], [0.4, -0.3], [0.4, -0.3]], [0, 0.8, 1.0], dt=2e-4)
    c = chain_cycle(chain, motion, [GEARED, GEARED], Driver("per_axis", 0.5), springs).energy
    ends = chain.energy(motion.theta[[0, -1]], motion.theta_d[[0, -1]], springs)["total"]
    change = float(ends[1] - ends[0])
    assert abs(change) > 0.05  # the links' energy changes [J]
    # the work of the joint torques (trapezoid at 0.2 ms) against Pinocchio's energies at the ends
    assert float((c.links + c.rotor).sum()) == pytest.approx(change, rel=1e-5)
    assert abs(c.balance_residual) < 1e-12 * abs(c.supply)  # one integration rule: to rounding
    assert (c.copper > 0).all() and (c.friction > 0).all() and c.copper.shape == (2,)


def test_not_one_drive_per_actuator_is_refused():
    chain = five_bar()
    motion = ChainMotion.from_waypoints([[0.0, 0.0], [0.1, 0.1]], [0, 1], dt=1e-2)
    with pytest.raises(
        ParameterError, match=r"one drive per actuated joint \['shoulder_1', 'shoulder_2'\], got 1"
    ):
        chain_cycle(chain, motion, [GEARED])
    with pytest.raises(ParameterError, match="drives must be Drive objects"):
        chain_cycle(chain, motion, [GEARED, "motor"])
