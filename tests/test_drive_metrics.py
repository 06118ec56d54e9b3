"""Energy models as design-map metrics: the map's value is the drive cycle's, thresholds exist."""

import numpy as np
import pytest

from rr4rr_pin import ParameterError, Robot, RobotParams
from rr4rr_pin.balancing import LinearSpring
from rr4rr_pin.drives import Drive, Driver, copper_metric, drive_task, example_drivetrain, with_drives
from rr4rr_pin.maps.cell import base_dynamics, task_trajectory, thresholds
from rr4rr_pin.tasks.metrics import METRICS


def test_registered_metrics_equal_the_drive_cycle_of_the_task():
    dt = example_drivetrain()
    p = with_drives(RobotParams(), dt)
    base = base_dynamics(Robot(p), "S", 0.2, 0.5, dt=2e-3)
    values = base.indexes("LS", [0.9], ["E_cu", "E_bus"])
    run = drive_task(p, task_trajectory(p, "S", 0.2, 0.5, 2e-3), LinearSpring.tuned(p, 0.9), dt)
    bus = drive_task(
        p,
        task_trajectory(p, "S", 0.2, 0.5, 2e-3),
        LinearSpring.tuned(p, 0.9),
        dt.with_driver(Driver("dc_bus")),
    )
    # the same motor model on two torque paths (the map's basis product and Pinocchio with the spring's
    # body forces), which agree to ~1e-10 relative
    assert values["E_cu"][0] == pytest.approx(run.cycle.energy.copper.sum(), rel=1e-9)
    assert values["E_bus"][0] == pytest.approx(bus.cycle.energy.supply, rel=1e-9)
    assert METRICS["E_cu"].unit == METRICS["E_bus"].unit == "J"


def test_thresholds_of_copper_loss_exist_and_differ_from_ice():
    p = with_drives(RobotParams(), example_drivetrain())
    base = base_dynamics(Robot(p), "S", 0.2, 0.8, dt=4e-3)
    grid = np.linspace(0.4, 1.6, 7)
    ice, cu = thresholds(base, "TS", "ICE", grid), thresholds(base, "TS", "E_cu", grid)
    assert len(ice) == len(cu) == 1
    # copper losses count the braking phases too (ICE does not); measured: the threshold moves below ICE's
    assert cu[0] < ice[0]


def test_a_metric_needs_no_accelerations():
    dt = example_drivetrain()
    geared = dt.with_drive(0, Drive(dt.drives[0].motor, gear_ratio=50.0, gear_efficiency=0.8))
    with pytest.raises(ParameterError, match=r"J1 has gear_efficiency = 0.8 and J_m = 0.0003 kg m\^2"):
        copper_metric(geared)


def test_energy_thresholds_figure(tmp_path):
    from rr4rr_pin import sweep
    from rr4rr_pin.paper.drive_plots import energy_thresholds

    p = with_drives(RobotParams(), example_drivetrain())
    ds = sweep(
        p,
        T_n=np.linspace(0.4, 1.6, 5),
        T_vert=[0.6, 0.9],
        trajectories=["S"],
        stop_ratios=[0.2],
        dt=5e-3,
        executor="serial",
        progress=False,
        indexes=["E_cu", "E_bus"],
    )
    found = ds["threshold"].sel(index="E_cu", spring="TS").values.ravel()
    assert np.isfinite(found).all()
    fig = energy_thresholds(ds)
    lines = [line for ax in fig.axes for line in ax.lines]
    assert len(lines) == 2 * (2 + 1)  # TS, LS and the diagonal, per index
    fig.savefig(tmp_path / "thresholds.png")
