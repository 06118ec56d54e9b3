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


def test_figures_need_no_pyplot_and_join_it_where_it_is_in_use(square, monkeypatch):
    """The report never imports pyplot: a plain Figure, saved to PNG; with pyplot in use, pyplot's figure."""
    import io
    import sys

    from rr4rr_pin.paper.report import render_figures
    from rr4rr_pin.paper.results import StudyResult

    fig = plots.trajectory_figure(square, "S")
    assert fig.canvas.manager is not None and plt.fignum_exists(fig.number)  # pyplot is imported here
    plt.close(fig)
    with monkeypatch.context() as m:
        m.delitem(sys.modules, "matplotlib.pyplot")
        fig = plots.trajectory_figure(square, "S")
        assert fig.canvas.manager is None
        png = render_figures(StudyResult(figures={"f": fig})).figures["f"]
    assert png.startswith(b"\x89PNG") and len(png) > 10_000
    fig.savefig(io.BytesIO(), format="png")  # and a plain figure saves again


def test_ticks_are_made_inside_the_view_only(square):
    """The default ticks minus the ones beyond the ends (made, never drawn); 3-D axes at most 7 labels."""
    fig = plots.trajectory_figure(square, "S")
    fig.canvas.draw()
    for ax in fig.axes:
        for axis in (ax.xaxis, ax.yaxis, *([ax.zaxis] if ax.name == "3d" else [])):
            lo, hi = sorted(axis.get_view_interval())
            locs = axis.get_majorticklocs()
            assert len(locs) >= 3 and np.all(
                (locs >= lo - 1e-9 * (hi - lo)) & (locs <= hi + 1e-9 * (hi - lo))
            )
            assert len(axis.get_major_ticks()) == len(locs)
            if ax.name == "3d":
                assert len(locs) <= plots.TICKS_3D + 1
    plt.close(fig)


def test_log_axes_label_every_tick_and_have_no_minor_ticks():
    residuals = {"tau1": np.logspace(-16, -13, 50)}
    fig = plots.validation_residuals(residuals)
    fig.canvas.draw()
    axis = fig.axes[0].xaxis
    labels = [t.get_text() for t in axis.get_ticklabels()]
    assert labels[
        0
    ] == "10\N{SUPERSCRIPT MINUS}\N{SUPERSCRIPT ONE}\N{SUPERSCRIPT SEVEN}" and "$" not in "".join(labels)
    assert len(labels) == 9 and len(axis.get_minorticklocs()) == 0
    plt.close(fig)
