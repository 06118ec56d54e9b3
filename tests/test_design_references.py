"""Honest comparisons (issue 19): every reference judged by the design's own box; none inside it wins."""

import pytest

from rr4rr_pin import Robot
from rr4rr_pin.design import TaskSpec, design_spring
from rr4rr_pin.design.result import NOTE_MARGIN, breaks_text

SCENARIOS = [("S", 0.0, 0.4), ("S", 0.2, 0.7), ("R", 0.0, 1.0), ("R", 0.2, 1.4)]


@pytest.fixture(scope="module")
def designs():
    robot = Robot()
    out = {}
    for trajectory, ratio, t_vert in SCENARIOS:
        task = TaskSpec(trajectory, t_vert, ratio * t_vert, 0.5)
        for spring in ("ts", "ls"):
            out[(trajectory, ratio, t_vert, spring)] = design_spring(task, spring, robot=robot, material=None)
    return out


def test_a_feasible_tuned_spring_never_beats_the_optimum(designs):
    """The tuned spring inside the box is a candidate of the search: the optimum is at least as good."""
    inside = 0
    for key, d in designs.items():
        if d.reference_breaks.get("tuned"):
            continue
        inside += 1
        assert d.value <= d.references["tuned"] * (1 + NOTE_MARGIN), key
        assert not any("the search missed it" in note for note in d.notes), key
    assert inside >= 3  # the test compares something


def test_a_tuned_spring_outside_the_box_says_which_bound_and_by_how_much(designs):
    ls = designs[("S", 0.0, 0.4, "ls")]  # the LS tuned to 0.4 s pushes over part of the stroke
    breaks = ls.reference_breaks["tuned"]
    assert "never slack over the stroke" in breaks and all(v < 0 for v in breaks.values())
    assert ls.references["tuned"] < ls.value  # better, but not a spring of the box
    (note,) = [n for n in ls.notes if n.startswith("worse than the LS tuned")]
    assert f"it is outside the box ({breaks_text(breaks)})" in note
    assert "never slack over the stroke by " in note and " m" in note
    data = ls.to_dict()
    assert data["reference_breaks"] == {"tuned": breaks}
