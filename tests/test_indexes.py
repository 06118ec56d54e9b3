import numpy as np
import pytest

from rr4rr_pin.balancing import LinearSpring, TorsionalSpring
from rr4rr_pin.tasks.indexes import change_pct, ice, ice_integral, mechanical_power, percent_of, tau3_max
from rr4rr_pin.tasks.simulate import simulate
from rr4rr_pin.tasks.trajectories import radial_task, sample, square_task


def test_ice_known_answer():
    """tau = sin t, qd = 1 on [0, 2 pi]: only the half with positive power counts, int sin^2 = pi / 2."""
    t = np.linspace(0, 2 * np.pi, 200001)
    tau = np.zeros((len(t), 4))
    tau[:, 0] = np.sin(t)
    qd = np.ones_like(tau)
    assert ice(t, tau, qd) == pytest.approx(np.pi / 2, rel=1e-8)
    # at rest (qd = 0) every torque costs: stop phases count
    assert ice_integral(t, tau, np.zeros_like(tau))[0] == pytest.approx(np.pi, rel=1e-8)
    assert np.array_equal(mechanical_power(tau, qd), tau)


def test_peak_and_percentages():
    tau = np.array([[0, 0, 3.0, 0], [0, 0, -5.0, 0]])
    assert tau3_max(tau) == 5.0
    assert percent_of(2.0, 8.0) == 25.0
    assert change_pct(3.0, 4.0) == -25.0


@pytest.mark.parametrize("stop", [0.0, 0.2])
@pytest.mark.parametrize("make", [square_task, radial_task], ids=["S", "R"])
def test_ice_converges_with_the_time_step(robot, make, stop):
    """Halving the step from 1 ms changes ICE by less than 0.1 %."""
    p = robot.params
    for spring in (TorsionalSpring.tuned(p, 0.7), LinearSpring.tuned(p, 1.6)):
        coarse = simulate(robot, sample(p, make(1.0, stop), dt=1e-3), spring, "closed_form").ice
        fine = simulate(robot, sample(p, make(1.0, stop), dt=5e-4), spring, "closed_form").ice
        assert abs(coarse / fine - 1) < 1e-3


def test_ice_refuses_torques_that_are_not_numbers_and_columns_carry_their_nan():
    """ICE of a task needs finite torques; a NaN candidate column (a design map's) stays NaN, alone."""
    from rr4rr_pin.errors import ShapeError

    t = np.linspace(0.0, 1.0, 11)
    tau = np.ones((11, 4))
    thd = np.ones((11, 4))
    tau[3, 1] = np.nan
    with pytest.raises(ShapeError, match="tau must be finite"):
        ice(t, tau, thd)
    with pytest.raises(ShapeError, match="t must be finite"):
        ice_integral(np.where(t > 0.5, np.inf, t), np.ones((11, 4)), thd)
    columns = ice_integral(t, tau, thd)
    assert np.isnan(columns[1]) and np.allclose(columns[[0, 2, 3]], 1.0, rtol=0, atol=1e-15)


def test_the_ice_gradient_is_the_derivative_of_the_same_discrete_rule():
    """ice_gradient's value is ice_integral's; its gradient equals central differences (the power changes
    sign on several steps, and an instant appears twice)."""
    from rr4rr_pin.tasks.indexes import ice_gradient

    rng = np.random.default_rng(3)
    t = np.sort(np.concatenate([np.linspace(0.0, 1.0, 401), [0.5]]))
    speed = rng.normal(size=len(t)) * np.cos(5 * t)
    tau0, dtau = np.sin(7 * t) + 0.2, np.column_stack([np.cos(3 * t), t**2, np.ones_like(t)])
    c = np.array([0.3, -0.2, 0.1])
    value, grad = ice_gradient(t, tau0 + dtau @ c, speed, dtau)
    assert value == pytest.approx(float(ice_integral(t, tau0 + dtau @ c, speed)), rel=1e-13)
    h = 1e-6
    for i in range(3):
        e = np.zeros(3)
        e[i] = h
        up, down = (float(ice_integral(t, tau0 + dtau @ (c + s * e), speed)) for s in (1, -1))
        assert grad[i] == pytest.approx((up - down) / (2 * h), rel=1e-6, abs=1e-9)
