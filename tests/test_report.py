"""The report and results.json from small synthetic studies (no study of the paper is run)."""

import json

import matplotlib.pyplot as plt
import pytest

from rr4rr_pin import Robot, RobotParams
from rr4rr_pin.paper.captions import CAPTIONS
from rr4rr_pin.paper.report import PAPER_TITLE, VALIDATION_TITLE, build_report, reproduce
from rr4rr_pin.paper.results import Entry, StudyResult, Table, compared
from rr4rr_pin.paper.values import PAPER


def _figure():
    fig, ax = plt.subplots(figsize=(3, 2))
    ax.plot([0, 1], [0, 1])
    return fig


def _study(robot):
    """One value within tolerance, one off with a reason, one off without, one not printed."""
    out = StudyResult()
    k = PAPER["sec5.k_ls"].value
    out.entries += [
        compared("sec5.k_ls", k),
        compared("sec5.T_n", 2 * PAPER["sec5.T_n"].value, "written for the paper's robot"),
        compared("fig20b.ls_vs_eb_pct", PAPER["fig20b.ls_vs_eb_pct"].value + 1.0),
        Entry("extra.mass", "a mass", "kg", robot.params.m1),
        compared("fig19.ice.S.stop.0.4", 5.0, "met at T_vert = 0.55 s", account="investigated"),
    ]
    out.tables["crossings"] = Table(
        "Where it is met",
        (("value", "value"), ("T_vert", "T_vert"), ("found", "found")),
        (
            {"value": "fig19.x", "T_vert": 0.55, "found": ["a", "b"]},
            {"value": "fig19.y", "T_vert": float("nan")},
        ),
        {"value": "-", "T_vert": "s", "found": "-"},
        "one change at a time",
    )
    out.figures["fig05_free_vibration"] = _figure()
    out.figures["validation_energy_drift"] = _figure()
    out.validation["energy_drift_max"] = 1e-9
    return out


def _validation_only(robot):
    out = StudyResult()
    out.figures["validation_closed_form"] = _figure()
    out.validation["closed_form_vs_pinocchio_max_Nm"] = 3e-14
    return out


STUDIES = [("Natural motion (Section 5)", _study), ("Closed form vs Pinocchio", _validation_only)]


@pytest.fixture(scope="module")
def paper_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("rep") / "results"
    page = reproduce(out, progress=False, studies=STUDIES)
    return out, page.read_text(), json.loads((out / "results.json").read_text())


def test_results_json_has_version_date_parameters_and_a_summary(paper_run):
    _, _, data = paper_run
    assert data["package"] == "rr4rr_pin" and data["version"] and data["date"].endswith("+00:00")
    assert data["robot"] == "paper" and data["parameters"] == RobotParams().to_dict()
    assert data["summary"] == {
        "compared": 4,
        "ok": 1,
        "explained": 1,
        "investigated": 1,
        "unexplained": 1,
        "reference": 3,
    }
    table = data["tables"]["crossings"]
    assert table["section"] == "Natural motion (Section 5)" and table["units"]["T_vert"] == "s"
    assert table["rows"][1]["T_vert"] is None  # NaN: not found, strict JSON
    assert [c["key"] for c in table["columns"]] == ["value", "T_vert", "found"]
    assert "tables" in data["units"]
    by_id = {e["id"]: e for e in data["entries"]}
    assert by_id["sec5.k_ls"]["ok"] is True and by_id["sec5.k_ls"]["tolerance"] > 0
    assert by_id["fig20b.ls_vs_eb_pct"]["status"] == "unexplained"
    assert by_id["validation.closed_form_vs_pinocchio_max_Nm"]["section"] == VALIDATION_TITLE
    assert by_id["validation.closed_form_vs_pinocchio_max_Nm"]["unit"] == "N m"


def test_report_has_summary_sections_and_captioned_full_width_figures(paper_run):
    out, page, _ = paper_run
    assert PAPER_TITLE in page
    summary = page[page.index("<h2>Summary</h2>") : page.index("<h2 id='s1'>")]
    assert "printed values compared</td><td class='num'>4<" in summary
    assert "investigated (a computed account, no single cause)</td><td class='num'>1<" in summary
    assert "unexplained</td><td class='num'>1<" in summary
    assert (
        "<code>fig20b.ls_vs_eb_pct</code>: paper -66.6" in summary
    )  # listed with the reason, or its absence
    assert "no reason recorded" in summary
    assert page.index("Natural motion (Section 5)</h2>") < page.index(f"{VALIDATION_TITLE}</h2>")
    natural = page[page.index("Natural motion (Section 5)</h2>") : page.index(f"{VALIDATION_TITLE}</h2>")]
    assert "fig05_free_vibration.png" in natural and "validation_energy_drift.png" not in natural
    assert CAPTIONS["fig05"] in natural  # the caption says what the paper's figure shows
    validation = page[page.index(f"{VALIDATION_TITLE}</h2>") :]
    assert "validation_closed_form.png" in validation and "validation_energy_drift.png" in validation
    assert "figure img { width: 100%" in page
    assert "<tr class='unexplained'>" in page and "<tr class='explained'>" in page
    assert "<tr class='investigated'>" in page
    assert "Where it is met (<code>crossings</code>)" in page and "<th>T_vert [s]</th>" in page
    assert "<td>a, b</td>" in page and "one change at a time" in page
    assert "id='params'" in page and "<code>m1</code>" in page
    for png in ("fig05_free_vibration", "validation_closed_form", "validation_energy_drift"):
        assert (out / f"{png}.png").read_bytes()[:4] == b"\x89PNG"


def test_report_of_another_robot_compares_nothing_and_drops_the_papers_notes(tmp_path):
    params = RobotParams().replace(m1=9.0)
    done = [(title, study(Robot(params)), 0.1) for title, study in STUDIES]
    report = build_report(done, tmp_path, params, name="the robot of my.toml")
    assert report.title == "rr4rr_pin report: the robot of my.toml" and not report.paper_robot
    assert all(e.status == "reference" and e.note == "" for e in report.entries)
    data = report.to_dict()
    assert data["robot"] == "custom" and data["parameters"]["m1"] == 9.0
    assert data["summary"]["compared"] == 0
    from rr4rr_pin.paper.html import render

    page = render(report)
    assert PAPER_TITLE not in page and "written for the paper's robot" not in page
    assert "paper's robot (reference)" in page and "unexplained" not in page.split("</style>")[1]


def test_studies_side_by_side_give_what_one_after_another_gives(tmp_path, monkeypatch):
    """The pool of ``reproduce`` (jobs=2) and the serial run (jobs=1): the same entries, the same PNG bytes."""
    from rr4rr_pin.paper import report
    from rr4rr_pin.paper.studies import kinematics_study, payload_study

    pools = []
    real_pool = report.process_pool
    monkeypatch.setattr(
        report, "process_pool", lambda jobs, barrier=None: pools.append(jobs) or real_pool(jobs, barrier)
    )
    studies = [("Kinematics", kinematics_study), *STUDIES, ("Variable payload", payload_study)]
    runs = {}
    for jobs in (1, 2):
        out = tmp_path / f"jobs{jobs}"
        reproduce(out, progress=False, studies=studies, jobs=jobs)
        assert pools == ([2] if jobs == 2 else [])  # the second run did go to a pool of two
        data = json.loads((out / "results.json").read_text())
        pngs = {p.name: p.read_bytes() for p in sorted(out.glob("*.png"))}
        runs[jobs] = (data["entries"], data["summary"], pngs)
    assert runs[1][0] == runs[2][0] and runs[1][1] == runs[2][1]
    assert runs[1][2].keys() == runs[2][2].keys() and len(runs[1][2]) >= 5
    for name, png in runs[1][2].items():
        assert png == runs[2][2][name], name


def test_studies_that_cannot_be_pickled_run_in_this_process(tmp_path):
    """A closure cannot go to a worker: it runs here, and the report is complete."""
    marker = []

    def closure(robot):
        marker.append(robot.params.m1)
        return _validation_only(robot)

    reproduce(tmp_path / "out", progress=False, studies=[("closure", closure), *STUDIES], jobs=2)
    assert marker == [RobotParams().m1]  # ran in this process
    assert (tmp_path / "out" / "validation_closed_form.png").read_bytes()[:4] == b"\x89PNG"


@pytest.mark.parametrize("jobs", [0, -1, 2.5, True, "2"])
def test_a_bad_jobs_value_is_refused(tmp_path, jobs):
    from rr4rr_pin import ParameterError

    with pytest.raises(ParameterError, match="jobs must be an integer >= 1"):
        reproduce(tmp_path / "out", progress=False, studies=STUDIES, jobs=jobs)
    assert not (tmp_path / "out" / "results.json").exists()


def test_every_study_has_the_cost_that_orders_the_pool():
    from rr4rr_pin.paper.report import STUDY_SECONDS
    from rr4rr_pin.paper.studies import STUDIES

    assert {study.__name__ for _, study in STUDIES} == set(STUDY_SECONDS)
