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
    data = json.loads((reproduced / "results.json").read_text())
    assert set(data) >= {"version", "date", "parameters", "summary", "entries"}
    for e in data["entries"]:
        assert set(e) >= {
            "id",
            "quantity",
            "unit",
            "paper",
            "computed",
            "rel_diff",
            "tolerance",
            "ok",
            "status",
        }
    ids = {e["id"] for e in data["entries"]}
    assert "sec6.theta3C_deg" in ids
    assert "<table>" in (reproduced / "report.html").read_text()
    manifest = json.loads((reproduced / ".rr4rr-manifest.json").read_text())  # what the package owns there
    assert sorted(manifest["files"]) == sorted(
        p.name for p in reproduced.iterdir() if p.name != ".rr4rr-manifest.json"
    )
    pngs = list(reproduced.glob("*.png"))
    assert len(pngs) >= 2
    for png in pngs:
        raw = png.read_bytes()
        assert raw[:8] == b"\x89PNG\r\n\x1a\n" and len(raw) > 10_000  # a real picture, not an empty canvas


def test_every_value_outside_tolerance_has_its_reason(reproduced):
    data = json.loads((reproduced / "results.json").read_text())
    off = [e for e in data["entries"] if e["ok"] is False]
    assert off and all(e["note"] for e in off), [e["id"] for e in off if not e["note"]]
    counts = data["summary"]
    assert counts["compared"] == sum(counts[k] for k in ("ok", "explained", "investigated", "unexplained"))
    assert counts["unexplained"] == 0  # every value off print carries an account (issue 23)
    assert counts["ok"] + len(off) == counts["compared"]


def test_unwritable_output_is_a_user_error(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    run = rr4rr("reproduce", "--out", str(blocker / "sub"), "--quiet")
    assert run.returncode == 2
    assert run.stderr.startswith("rr4rr: error:") and "Traceback" not in run.stderr
    assert len(run.stderr.strip().splitlines()) == 1


def test_reproduce_covers_every_printed_number(reproduced):
    from rr4rr_pin.paper.values import PAPER

    entries = {e["id"]: e for e in json.loads((reproduced / "results.json").read_text())["entries"]}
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
    assert data["ls"]["xS4"] == 0.35 and data["units"]["xS4"] == "m"  # spelled as a [spring] table spells it
    assert data["units"]["k_ls"] == "N/m" and data["ts"]["T_n_check"] == pytest.approx(1.0, abs=1e-9)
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
    (task,) = data["tasks"]
    assert task["cycle"] == pytest.approx(12 * (1.6 + 0.16), abs=1e-9) and task["share"] == 1.0
    indexes = data["indexes"]
    assert indexes == task["indexes"]  # one task: the mean is the task's
    assert indexes["ICE"] > 0 and indexes["tau3_max"] == pytest.approx(
        task["peaks"]["tau"]["tau3"], abs=1e-12
    )
    balancing = data["balancing"]
    assert data["units"]["ICE"] == "N^2 m^2 s" and data["units"]["k_ts"] == "N m/rad"
    assert (balancing["label"], balancing["T_n"], balancing["tuned_with_payload"]) == ("TS", 0.9, 0.5)
    assert set(balancing["parameters"]) == {"k_ts", "theta3n"}
    import numpy as np
    from scipy.interpolate import CubicSpline

    table = np.loadtxt(csv, delimiter=",", skiprows=1)
    header = csv.read_text().splitlines()[0].split(",")
    assert header[:5] == ["task", "t_s", "phase", "moving", "left_limit"] and "tau3_Nm" in header
    assert table.shape == (task["samples"], len(header))
    assert np.abs(np.abs(table[:, header.index("tau3_Nm")]).max() - indexes["tau3_max"]) < 1e-9
    col = {name: table[:, i] for i, name in enumerate(header)}
    right = col["left_limit"] == 0
    assert np.all(np.diff(col["t_s"][right]) > 0)  # strictly increasing once the left limits are filtered
    assert (~right).sum() == 12 * 3 - 1  # 24 moves and 12 stops: 36 segments, 35 inner boundaries twice
    CubicSpline(col["t_s"][right], col["tau3_Nm"][right])  # refuses repeated times
    assert set(col["phase"]) == set(range(24)) and set(col["moving"]) == {0.0, 1.0}
    assert np.all(col["moving"][col["t_s"] < 1.6 - 1e-9] == 1)  # the first move lasts T_vert = 0.8 s, twice


def test_simulate_a_longer_arm_on_a_task_that_fits_it(tmp_path):
    params = tmp_path / "long.toml"
    params.write_text("[robot]\nl3 = 0.8\n")
    run = rr4rr("simulate", "--params", str(params), "--balancing", "EB", "--json")
    assert run.returncode == 0, run.stderr  # the paper's C is out of reach: the task is scaled to the arm
    (task,) = json.loads(run.stdout)["tasks"]
    assert task["centre"] == pytest.approx([0.707 * 1.3, 0.0, 0.3], abs=1e-12) and task[
        "size"
    ] == pytest.approx(0.26)
    run = rr4rr(
        "simulate", "--params", str(params), "--centre", "0.9", "0.1", "0.3", "--size", "0.1", "--json"
    )
    assert json.loads(run.stdout)["tasks"][0]["centre"] == [0.9, 0.1, 0.3]
    run = rr4rr("simulate", "--params", str(params), "--centre", "0.707", "0", "0.3", "--size", "0.2")
    assert run.returncode == 2 and "unreachable" in run.stderr


def test_view_writes_a_page_for_a_longer_arm_without_a_server_url(tmp_path):
    params = tmp_path / "long.toml"
    params.write_text("[robot]\nl3 = 0.8\n")
    page = tmp_path / "robot.html"
    run = rr4rr("view", "--params", str(params), "--html", str(page), "--dt", "0.01")
    assert run.returncode == 0, run.stderr
    assert run.stdout.strip() == f"wrote {page}"  # no URL of a server that stops at once
    assert "MeshCat" in page.read_text()


def test_simulate_prints_rounded_torques_and_says_when_the_payload_retunes_the_spring():
    run = rr4rr("simulate", "--payload", "1.0")
    assert run.returncode == 0, run.stderr
    assert "tau4 0 N m" in run.stdout and "e-20" not in run.stdout  # tau4 has no load: rounding noise
    assert "tuned to T_n = 1 s with the payload m_p = 1 kg (--payload retunes it)" in run.stdout
    assert "retunes" not in rr4rr("simulate").stdout


def test_map_writes_netcdf(tmp_path):
    out = tmp_path / "map.nc"
    run = rr4rr("map", "--step", "0.6", "--trajectory", "S", "--stop-ratio", "0", "--out", str(out), "--json")
    assert run.returncode == 0, run.stderr
    from rr4rr_pin.maps.sweep import load

    ds = load(out)
    assert list(ds["T_n"].values) == [0.4, 1.0, 1.6, 2.2] and list(ds["trajectory"].values) == ["S"]
    data = json.loads(run.stdout)
    assert data["out"] == str(out)
    fastest = data["resonance_at_fastest"]
    assert fastest["T_vert"] == 0.4 and set(fastest["spring_minus_EB"]["S"]["0"]) == {"TS", "LS"}
    assert set(fastest["spring_minus_EB"]["S"]["0"]["LS"]) == {"ICE", "tau3_max"}


def test_map_reports_infeasible_cells_and_keeps_the_rest(tmp_path):
    """No LS with l_und >= 0 reaches T_n = 2.8 s: the map is written, the CLI says how many cells and why."""
    out = tmp_path / "map.nc"
    args = ("map", "--min", "0.4", "--max", "2.8", "--step", "1.2", "--trajectory", "S", "--stop-ratio", "0")
    run = rr4rr(*args, "--method", "closed_form", "--serial", "--out", str(out))
    assert run.returncode == 0, run.stderr
    assert (
        "LS: 1 of 3 T_n infeasible (NaN in the map): no linear spring at these attachment points"
        in run.stdout
    )
    from rr4rr_pin.maps.sweep import load

    ds = load(out)
    assert bool(ds["value"].sel(balancing="LS", T_n=2.8).isnull().all())
    assert bool(ds["value"].sel(balancing="TS", T_n=2.8).notnull().all())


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
        (["tune", "--tn", "0"], "argument --tn: --tn must be a finite number in [0.001, 100] s, got '0'"),
        (["tune"], "give the natural period --tn [s]"),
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
    assert run.returncode == 2 and "unknown key(s) ['l9']" in run.stderr


def test_every_command_has_help():
    assert rr4rr("--help").returncode == 0
    assert "--out" in rr4rr("reproduce", "--help").stdout
    for command in ("reproduce", "tune", "simulate", "map", "view"):
        run = rr4rr(command, "--help")
        assert run.returncode == 0 and "--params" in run.stdout


def test_reproduce_refuses_a_spring_table_it_would_ignore(tmp_path):
    """The paper's studies use the paper's attachment: a user's [spring] table is refused, not dropped."""
    params = tmp_path / "mine.toml"
    params.write_text("[robot]\nl3 = 0.5\n\n[spring]\nxS4 = 0.3\n")
    run = rr4rr("reproduce", "--params", str(params), "--out", str(tmp_path / "out"))
    assert run.returncode == 2 and "a [spring] table is used by tune, simulate, energy and map" in run.stderr
    assert not (tmp_path / "out").exists()


def test_out_of_memory_names_the_commands_limits(monkeypatch, capsys):
    """A MemoryError is a user error naming the options that bound the command's work."""
    from rr4rr_pin.app import cli
    from rr4rr_pin.app.commands import design

    def exhausted(args):
        raise MemoryError

    monkeypatch.setattr(design, "run", exhausted)
    assert cli.main(["design"]) == 2
    assert (
        capsys.readouterr().err.strip()
        == "rr4rr: error: out of memory; ask for less (--max-samples, --max-tasks)"
    )
