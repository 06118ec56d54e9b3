"""Plots draw the data they are given, in the registry's colours, with units on every axis."""

import matplotlib.colors as mcolors
import matplotlib.pyplot as plt
import numpy as np
import pytest

from rr4rr_pin import LinearSpring, sample, simulate, square_task
from rr4rr_pin.balancing import DEVICES, make_device
from rr4rr_pin.maps.sweep import sweep
from rr4rr_pin.paper import plots


@pytest.fixture(scope="module")
def tiny_map():
    """A 2 x 2 map at a 5 ms step: every coordinate of the full sweep, in about a second."""
    return sweep(T_n=[0.8, 1.0], T_vert=[0.8, 1.0], executor="serial", progress=False, dt=5e-3)


@pytest.fixture(scope="module")
def square(robot):
    return sample(robot.params, square_task(1.0), dt=1e-2)


def _labels_have_units(fig):
    for ax in fig.axes:
        for label in (ax.get_xlabel(), ax.get_ylabel()):
            if label:
                assert any(c in label for c in "[") and label.rstrip().endswith("]"), label


def test_colors_come_from_the_registry():
    for label, entry in DEVICES.items():
        assert plots.COLORS[label] == entry.color


def test_tau3_comparison_draws_the_given_curves(square):
    t = square.t
    curves = {"EB": (t, np.sin(t), plots.COLORS["EB"], "-"), "LS": (t, np.cos(t), plots.COLORS["LS"], "--")}
    fig = plots.tau3_comparison(curves, "title")
    lines = fig.axes[0].get_lines()
    assert [line.get_label() for line in lines] == ["EB", "LS"]
    assert np.array_equal(lines[1].get_ydata(), np.cos(t))
    assert mcolors.same_color(lines[1].get_color(), plots.COLORS["LS"])
    _labels_have_units(fig)
    plt.close(fig)


def test_fig8_plots_tau3_of_every_device_and_the_other_torques_once(robot, square):
    results = {label: simulate(robot, square, make_device(label, robot.params, 0.7)) for label in DEVICES}
    fig = plots.fig8_torques(results, "Fig. 8")
    tau3_axis = fig.axes[2]
    assert [line.get_label() for line in tau3_axis.get_lines()] == list(DEVICES)
    for label, line in zip(DEVICES, tau3_axis.get_lines()):
        assert np.array_equal(line.get_ydata(), results[label].tau[:, 2])
    assert np.array_equal(fig.axes[0].get_lines()[0].get_ydata(), results["WB"].tau[:, 0])
    _labels_have_units(fig)
    plt.close(fig)


def test_trajectory_figure_shows_path_and_coordinates(square):
    fig = plots.trajectory_figure(square, "S")
    plan = fig.axes[1].get_lines()[0]
    assert np.array_equal(plan.get_xdata(), square.x[:, 0]) and np.array_equal(
        plan.get_ydata(), square.x[:, 1]
    )
    joints = fig.axes[3].get_lines()
    assert len(joints) == 4 and np.allclose(joints[2].get_ydata(), np.degrees(square.theta[:, 2]), atol=0)
    _labels_have_units(fig)
    plt.close(fig)


def test_fig6_and_fig12(robot):
    payload = np.linspace(0, 2, 5)
    fig = plots.fig6_period_vs_payload(payload, 1 + payload, 0.5)
    assert any(np.array_equal(line.get_ydata(), 1 + payload) for line in fig.axes[0].get_lines())
    _labels_have_units(fig)
    plt.close(fig)
    theta3 = np.linspace(-0.5, 0.5, 11)
    spring = LinearSpring.tuned(robot.params, 1.0)
    moments = {1.0: {"TS": theta3, "LS": spring.torque(robot.params, theta3)}}
    fig = plots.fig12_elastic_moments(theta3, np.cos(theta3), moments)
    ys = [line.get_ydata() for line in fig.axes[0].get_lines()]
    assert len(ys) == 3 and np.array_equal(ys[2], moments[1.0]["LS"])
    _labels_have_units(fig)
    plt.close(fig)


def test_design_map_draws_one_surface_per_balanced_device(tiny_map):
    fig = plots.design_map(tiny_map, "S", 0.0)
    for ax in fig.axes:
        labels = [c.get_label() for c in ax.collections]
        assert labels == [d for d in DEVICES if d != "WB"]
    plt.close(fig)


def test_thresholds_and_resonance_have_a_curve_per_scenario_and_spring(tiny_map):
    for make in (plots.fig18_thresholds, plots.fig19_resonance):
        fig = make(tiny_map)
        for ax in fig.axes:
            labels = [line.get_label() for line in ax.get_lines() if not line.get_label().startswith("_")]
            curves = [lab for lab in labels if lab != plots.IDENTITY_LABEL]
            assert len(curves) == 4 * 2 and len(set(curves)) == len(curves)  # no colliding labels
        _labels_have_units(fig)
        plt.close(fig)
