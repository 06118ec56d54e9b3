"""The report of a design file: its spring beside the references, the numbers of simulate --design."""

import json

import pytest

from rr4rr_pin import Robot
from rr4rr_pin.app.cli import main
from rr4rr_pin.balancing import TorsionalSpring
from rr4rr_pin.design_file import DesignFile, load_design
from rr4rr_pin.paper import studies
from rr4rr_pin.paper.design_study import DesignStudy
from rr4rr_pin.tasks.runs import simulate_mix
from rr4rr_pin.tasks.spec import TaskSpec

DESIGN = DesignFile(tasks=(TaskSpec("S", 0.7, 0.1, weight=2), TaskSpec("R", 0.8, name="star")), dt=4e-3)
DESIGN = DESIGN.with_spring(TorsionalSpring(60.0, -0.6))


def test_every_column_is_the_run_of_simulate_mix():
    robot = Robot(DESIGN.params())
    result = DesignStudy(DESIGN, "d.toml")(robot)
    by_id = {e.id: e for e in result.entries}
    own = simulate_mix(robot, DESIGN.mix, DESIGN.device())
    assert by_id["design.mean.design.ICE"].computed == own.indexes["ICE"]
    assert (
        by_id["design.task1.EB.tau3_max"].computed
        == simulate_mix(robot, DESIGN.mix, DESIGN.device("EB")).runs[1].summary.tau3_max
    )
    assert {e.id.split(".")[2] for e in result.entries} == {"design", "WB", "EB", "TS", "LS"}
    assert all(e.status == "reference" for e in result.entries)  # the paper prints none of them
    assert "design_vs_references" in result.figures


def test_reproduce_with_a_design_file_adds_its_section(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(
        studies, "STUDIES", [("Kinematics and workspace (Sections 2-3)", studies.kinematics_study)]
    )
    path = DESIGN.save(tmp_path / "d.toml")
    assert load_design(path) == DESIGN
    out = tmp_path / "out"
    assert main(["reproduce", "--design", str(path), "--out", str(out), "--quiet", "--jobs", "1"]) == 0
    results = json.loads((out / "results.json").read_text())
    counts = results["summary"]
    said = capsys.readouterr().out  # the summary on the terminal, not only in the report
    assert f"{counts['compared']} printed values compared, {counts['ok']} within tolerance" in said
    sections = {e["section"] for e in results["entries"]}
    assert "Your design: d.toml" in sections and results["robot"] == "paper"  # the paper's robot: compared
    assert results["units"]["parameters"]["l1"] == "m"
    assert (out / "design_vs_references.png").stat().st_size > 10_000
    assert "Your design: d.toml" in (out / "report.html").read_text()


def test_reproduce_refuses_a_params_spring_but_takes_a_design(tmp_path, capsys):
    (tmp_path / "p.toml").write_text("[spring]\nxS4 = 0.3\n")
    assert main(["reproduce", "--params", str(tmp_path / "p.toml"), "--out", str(tmp_path / "o")]) == 2
    assert "give a design file as --design for a report about its spring" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()


@pytest.mark.parametrize("kind", ["WB", "EB"])
def test_a_design_without_its_own_spring_has_only_the_references(kind):
    design = DesignFile(tasks=(TaskSpec("S", 0.7),), dt=4e-3)
    runs = DesignStudy(design).columns(Robot())
    assert "design" not in runs and kind in runs
