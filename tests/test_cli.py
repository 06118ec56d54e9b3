import json
import subprocess
import sys

import pytest


def rr4rr(*args, cwd=None):
    return subprocess.run(
        [sys.executable, "-m", "rr4rr_pin.cli", *args], capture_output=True, text=True, cwd=cwd, timeout=600
    )


@pytest.fixture(scope="session")
def reproduced(tmp_path_factory):
    out = tmp_path_factory.mktemp("repro") / "results"
    run = rr4rr("reproduce", "--out", str(out), "--quiet")
    assert run.returncode == 0, run.stderr
    return out


def test_reproduce_writes_report_json_and_figures(reproduced):
    entries = json.loads((reproduced / "results.json").read_text())
    assert isinstance(entries, list)
    for e in entries:
        assert set(e) >= {"id", "quantity", "unit", "paper", "computed", "rel_diff"}
    ids = {e["id"] for e in entries}
    assert "sec6.theta3C_deg" in ids
    assert "<table>" in (reproduced / "report.html").read_text()
    pngs = list(reproduced.glob("*.png"))
    assert len(pngs) >= 2
    for png in pngs:
        data = png.read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000  # a real picture, not an empty canvas


def test_help_on_every_command():
    assert rr4rr("--help").returncode == 0
    assert "--out" in rr4rr("reproduce", "--help").stdout


def test_unwritable_output_is_a_user_error(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    run = rr4rr("reproduce", "--out", str(blocker / "sub"), "--quiet")
    assert run.returncode == 2
    assert run.stderr.startswith("rr4rr: error:") and "Traceback" not in run.stderr
    assert len(run.stderr.strip().splitlines()) == 1
