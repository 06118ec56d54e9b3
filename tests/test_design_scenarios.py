"""Beyond the paper: the scenario table, its study entries and figure."""

import math

import pytest

from rr4rr_pin.design.plots import pareto_figure, robustness_figure, scenarios_figure
from rr4rr_pin.design.scenarios import COLUMNS, compare_scenarios
from rr4rr_pin.paper.studies import STUDIES, springs_beyond_study


@pytest.fixture(scope="module")
def rows(robot):
    return compare_scenarios(robot, scenarios=[("S", 0.2, 0.7)])


def test_optimal_springs_are_no_worse_than_tuned_ones_within_the_same_bounds(rows):
    (row,) = rows
    assert set(row.values) == set(COLUMNS)
    # the TS box contains the tuned TS (T_n = 0.7 s lies in 0.2 .. 5 s): the optimum cannot be worse
    assert row.values["TS optimal"] <= row.values["TS tuned"]
    assert row.values["TS optimal"] < row.values["EB"]
    # the paper's LS breaks the default packaging bounds the optimal LS obeys: no ordering is implied
    assert row.tuned_ls_breaks == ("never slack over the stroke",)
    assert row.breaks["LS tuned"]["never slack over the stroke"] < 0  # with its margin
    assert all(math.isfinite(v) for v in row.values.values())


def test_the_study_is_registered_and_reports_every_column(robot, monkeypatch, rows):
    assert ("Beyond the paper: task-optimal springs", springs_beyond_study) in STUDIES
    import rr4rr_pin.design.scenarios as scenarios

    monkeypatch.setattr(scenarios, "SCENARIOS", (("S", 0.2, 0.7),))
    monkeypatch.setattr(scenarios, "compare_scenarios", lambda robot, executor: rows)
    out = springs_beyond_study(robot, executor="serial")
    assert [e.id for e in out.entries] == [
        f"beyond.S.stop0.2.T0.7.{c.replace(' ', '_')}" for c in COLUMNS[1:]
    ]
    tuned_ls = out.entries[COLUMNS[1:].index("LS tuned")]
    assert "outside the designer's default box: never slack over the stroke by" in tuned_ls.note
    assert out.figures["beyond_springs_ice"].axes[0].get_ylabel() == "ICE [% of WB]"


def test_figures_draw(robot, rows):
    from rr4rr_pin.design import TaskSpec, optimize_ts
    from rr4rr_pin.design.pareto import pareto_ts
    from rr4rr_pin.design.robustness import robustness

    task = TaskSpec("S", 0.7, 0.14, 0.5)
    fig = scenarios_figure(rows)
    assert len(fig.axes[0].patches) == len(COLUMNS) - 1
    front = pareto_ts(task, robot=robot, weights=(1.0, 0.0))
    assert len(pareto_figure(front).axes[0].lines) >= 3
    r = robustness(optimize_ts(task, robot=robot).device, task, [0.2, 0.5, 0.9], robot=robot)
    assert "beats EB" in robustness_figure(r).axes[0].get_legend().get_texts()[0].get_text()
