"""docs/tutorial.md runs: its files are written, its commands and its Python run in order, in a new folder."""

import re
import shlex
from pathlib import Path

from rr4rr_pin.app.cli import main

ROOT = Path(__file__).resolve().parent.parent
FENCE = re.compile(r"^```(\w+)\n(.*?)^```$", re.M | re.S)


def steps():
    """``(kind, text)`` of each code block of the tutorial, in order."""
    return FENCE.findall((ROOT / "docs" / "tutorial.md").read_text())


def test_the_tutorial_runs_as_written(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    ran = {"files": 0, "commands": 0, "python": 0}
    for kind, text in steps():
        first = text.splitlines()[0]
        if kind in ("toml", "text") and first.startswith("# "):  # a file: its name on the first line
            Path(first[2:].strip()).write_text(text)
            ran["files"] += 1
        elif kind == "bash":
            for line in text.strip().splitlines():
                argv = shlex.split(line)
                assert argv[0] == "rr4rr", line
                status = main(argv[1:])
                assert status == 0, (line, capsys.readouterr().err)
                ran["commands"] += 1
        elif kind == "python":
            exec(compile(text, "docs/tutorial.md", "exec"), {})
            ran["python"] += 1
    assert ran == {"files": 4, "commands": 13, "python": 1}  # every block of the page ran
    assert Path("mine-ts.toml").read_text().count("[[task]]") == 2
    assert Path("feeder.html").stat().st_size > 100_000 and Path("report/report.html").exists()
