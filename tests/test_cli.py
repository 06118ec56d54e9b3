import json
import subprocess
import sys

import pytest


def rr4rr(*args, cwd=None):
    return subprocess.run(
        [sys.executable, "-m", "rr4rr_pin.app.cli", *args],
        capture_output=True,
        text=True,
        cwd=cwd,
        timeout=600,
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
    manifest = json.loads((reproduced / ".rr4rr-manifest.json").read_text())  # what the package owns there
    assert sorted(manifest["files"]) == sorted(
        p.name for p in reproduced.iterdir() if p.name != ".rr4rr-manifest.json"
    )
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


def test_reproduce_covers_every_printed_number(reproduced):
    from rr4rr_pin.paper.values import PAPER

    entries = {e["id"]: e for e in json.loads((reproduced / "results.json").read_text())}
    missing = sorted(set(PAPER) - set(entries))
    assert not missing, f"printed values without a computed entry: {missing}"
    for key, printed in PAPER.items():
        assert entries[key]["paper"] == printed.value
        assert entries[key]["computed"] is not None
    figures = {p.stem.split("_")[0] for p in reproduced.glob("fig*.png")}
    expected = {f"fig{n:02d}" for n in (3, 5, 6, 7, 8, 9, 10, 11, 12, 13)} | {
        f"fig{n}" for n in range(14, 20)
    }
    assert expected | {"fig20a", "fig20b"} <= figures
    assert (reproduced / "sweep.nc").stat().st_size > 10_000
    assert "Errata" in (reproduced / "report.html").read_text()


def test_tune_prints_the_section10_springs():
    run = rr4rr("tune", "--tn", "1.0", "--payload", "1.0", "--json")
    assert run.returncode == 0, run.stderr
    data = json.loads(run.stdout)
    assert data["ts"]["k_ts"] == pytest.approx(77.31, abs=0.005)
    assert data["ts"]["theta3n"] == pytest.approx(-0.5393, abs=5e-5)
    assert data["ls"]["k_ls"] == pytest.approx(1081.4, abs=0.05)
    assert data["ls"]["l_und"] == pytest.approx(0.2880, abs=5e-5)
    assert data["ls"]["T_n0"] == pytest.approx(0.9340, abs=5e-5)
    text = rr4rr("tune", "--tn", "1.0", "--spring", "ls")
    assert "k_ls" in text.stdout and "k_ts" not in text.stdout


def test_simulate_prints_indexes_and_writes_csv(tmp_path):
    csv = tmp_path / "task.csv"
    run = rr4rr(
        "simulate",
        "--trajectory",
        "R",
        "--t-vert",
        "0.8",
        "--t-stop",
        "0.16",
        "--balancing",
        "TS",
        "--tn",
        "0.9",
        "--csv",
        str(csv),
        "--json",
    )
    assert run.returncode == 0, run.stderr
    data = json.loads(run.stdout)
    assert data["cycle_s"] == pytest.approx(12 * (1.6 + 0.16), abs=1e-9)
    assert data["ice"] > 0 and data["tau3_max"] == pytest.approx(data["tau_peak"][2], abs=1e-12)
    import numpy as np

    table = np.loadtxt(csv, delimiter=",", skiprows=1)
    header = csv.read_text().splitlines()[0].split(",")
    assert header[0] == "t_s" and "tau3_Nm" in header and table.shape == (data["samples"], len(header))
    assert np.abs(np.abs(table[:, header.index("tau3_Nm")]).max() - data["tau3_max"]) < 1e-9


def test_map_writes_netcdf(tmp_path):
    out = tmp_path / "map.nc"
    run = rr4rr("map", "--step", "0.6", "--trajectory", "S", "--stop-ratio", "0", "--out", str(out), "--json")
    assert run.returncode == 0, run.stderr
    from rr4rr_pin.maps.sweep import load

    ds = load(out)
    assert list(ds["T_n"].values) == [0.4, 1.0, 1.6, 2.2] and list(ds["trajectory"].values) == ["S"]
    assert json.loads(run.stdout)["out"] == str(out)


def test_view_writes_static_html(tmp_path):
    out = tmp_path / "robot.html"
    run = rr4rr("view", "--html", str(out), "--trajectory", "S", "--t-vert", "1.0")
    assert run.returncode == 0, run.stderr
    assert out.stat().st_size > 100_000 and "<script>" in out.read_text()


def test_params_from_toml_and_yaml(tmp_path):
    toml = tmp_path / "robot.toml"
    toml.write_text("[robot]\nm_p = 1.0\n")
    yaml = tmp_path / "robot.yaml"
    yaml.write_text("m_p: 1.0\n")
    for path in (toml, yaml):
        run = rr4rr("tune", "--tn", "1.0", "--params", str(path), "--json")
        assert run.returncode == 0, run.stderr
        assert json.loads(run.stdout)["ts"]["k_ts"] == pytest.approx(77.31, abs=0.005)


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["tune", "--tn", "0"], "argument --tn: --tn must be in [0.001, 100], got '0'"),
        (["tune"], "the following arguments are required: --tn"),
        (["simulate", "--trajectory", "Q"], "invalid choice: 'Q'"),
        (["simulate", "--t-vert", "abc"], "--t-vert must be a number, got 'abc'"),
        (["tune", "--tn", "1", "--params", "missing.toml"], "params file not found: missing.toml"),
        (
            ["tune", "--tn", "30", "--spring", "ls"],
            "no linear spring at these attachment points gives T_n = 30.0 s",
        ),
        (
            ["simulate", "--csv", "/no/such/folder/x.csv"],
            "--csv '/no/such/folder/x.csv': folder '/no/such/folder' does not exist",
        ),
        (["frobnicate"], "invalid choice: 'frobnicate'"),
    ],
)
def test_user_errors_are_one_line_and_exit_2(tmp_path, args, message):
    run = rr4rr(*args, cwd=tmp_path)
    assert run.returncode == 2
    assert message in run.stderr
    assert len(run.stderr.strip().splitlines()) == 1 and "Traceback" not in run.stderr
    assert run.stdout == ""


def test_bad_params_file_names_the_field(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[robot]\nl3 = -0.5\n")
    run = rr4rr("tune", "--tn", "1", "--params", str(bad))
    assert run.returncode == 2 and "l3 must be > 0, got -0.5" in run.stderr
    unknown = tmp_path / "unknown.yaml"
    unknown.write_text("l9: 1.0\n")
    run = rr4rr("tune", "--tn", "1", "--params", str(unknown))
    assert run.returncode == 2 and "unknown RobotParams field(s) ['l9']" in run.stderr


def test_every_command_has_help():
    for command in ("reproduce", "tune", "simulate", "map", "view"):
        run = rr4rr(command, "--help")
        assert run.returncode == 0 and "--params" in run.stdout
