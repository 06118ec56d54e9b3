"""``rr4rr design``: its JSON equals the Python API, bounds files, one-line user errors."""

import json

from rr4rr_pin.app.cli import main
from rr4rr_pin.design import LSBounds, TSBounds, design_spring, load_mix

MIX = '[[task]]\ntrajectory = "S"\nT_vert = 0.55\nT_stop = 0.165\npayload = 0.5\nweight = 1.0\n'


def _json(capsys, *argv):
    assert main(list(argv)) == 0
    return json.loads(capsys.readouterr().out)


def _same(cli, api):
    cli, api = dict(cli), json.loads(json.dumps(api))  # the API's dict through JSON, as the CLI prints it
    cli.pop("seconds"), api.pop("seconds")
    units = cli.pop("units")
    assert units["objective"] == "N^2 m^2 s" and units["vs_EB"].startswith("-")  # every JSON has its units
    assert cli == api


def test_ts_json_equals_the_api(tmp_path, capsys, robot):
    (tmp_path / "mix.toml").write_text(MIX)
    out = _json(capsys, "design", "--tasks", str(tmp_path / "mix.toml"), "--spring", "ts", "--json")
    assert set(out) >= {"objective", "balancing"} and set(out["balancing"]["parameters"]) == {
        "k_ts",
        "theta3n",
    }
    assert out["units"]["k_ts"] == "N m/rad" and out["units"]["theta3n"] == "rad"
    _same(out, design_spring(load_mix(tmp_path / "mix.toml"), "ts", "ice", robot=robot).to_dict())


def test_ls_json_with_a_bounds_file_equals_the_api(tmp_path, capsys, robot):
    (tmp_path / "mix.toml").write_text(MIX)
    (tmp_path / "b.toml").write_text(
        "[ls]\nmax_force = 400.0\nxS4 = [0.1, 0.45]\n[ts]\nk_ts = [20.0, 400.0]\n"
    )
    argv = ["design", "--tasks", str(tmp_path / "mix.toml"), "--spring", "ls", "--objective", "ice"]
    out = _json(capsys, *argv, "--bounds", str(tmp_path / "b.toml"), "--json")
    assert set(out) >= {"objective", "balancing", "coil", "active"}
    assert set(out["balancing"]["parameters"]) == {"k_ls", "l_und", "xS2", "zS2", "xS4", "zS4"}
    assert out["units"]["d"] == "m" and out["units"]["rate"] == "N/m"  # the coil's own units
    bounds = LSBounds(max_force=400.0, xS4=(0.1, 0.45))
    api = design_spring(load_mix(tmp_path / "mix.toml"), "ls", "ice", robot=robot, bounds=bounds)
    _same(out, api.to_dict())
    assert out["force_range"][1] <= 400.0 * (1 + 1e-9)  # the force bound of the file holds (SLSQP tolerance)


def test_ts_bounds_from_the_file(tmp_path, capsys):
    (tmp_path / "mix.toml").write_text(MIX)
    (tmp_path / "b.yaml").write_text("ts:\n  k_ts: [20.0, 60.0]\n")
    out = _json(
        capsys,
        "design",
        "--tasks",
        str(tmp_path / "mix.toml"),
        "--bounds",
        str(tmp_path / "b.yaml"),
        "--json",
    )
    assert out["active"] == ["k_ts <= 60"] and 20.0 <= out["balancing"]["parameters"]["k_ts"] <= 60.0
    assert TSBounds(k_ts=(20.0, 60.0)) == TSBounds.from_dict({"k_ts": [20.0, 60.0]})


def test_user_errors_are_one_line(tmp_path, capsys):
    assert main(["design", "--tasks", str(tmp_path / "none.toml")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("rr4rr: error: task mix file not found") and err.count("\n") == 1
    (tmp_path / "mix.toml").write_text(MIX)
    assert main(["design", "--tasks", str(tmp_path / "mix.toml"), "--objective", "joules"]) == 2
    assert "objective must name metrics among" in capsys.readouterr().err
    (tmp_path / "b.toml").write_text("[xx]\n")
    assert main(["design", "--tasks", str(tmp_path / "mix.toml"), "--bounds", str(tmp_path / "b.toml")]) == 2
    assert "b.toml: unknown key(s) ['xx']; valid keys: ['ts', 'ls']" in capsys.readouterr().err


def test_a_box_that_excludes_the_better_springs_is_reported(tmp_path, capsys):
    """The optimum of a narrow box is worse than WB, EB and the tuned TS: each is noted, with the binding bounds."""
    (tmp_path / "mix.toml").write_text(MIX)
    (tmp_path / "b.toml").write_text("[ts]\ntheta3n = [2.0, 2.5]\n")
    argv = ["design", "--tasks", str(tmp_path / "mix.toml"), "--bounds", str(tmp_path / "b.toml"), "--quiet"]
    out = _json(capsys, *argv, "--json")
    refs, value = out["references"], out["objective"]
    assert all(refs[name] < value for name in ("WB", "EB", "tuned")) and "theta3n >= 2" in out["active"]
    assert [note.split(":")[0] for note in out["notes"]] == [
        "worse than WB (no spring)",
        "worse than EB (exact balancing)",
        "worse than the TS tuned to resonance",
    ]
    assert all("the box binds it (" in note for note in out["notes"][:2])
    # the tuned TS is judged by the same box: outside it, by its margin (issue 19, honest comparisons)
    assert "it is outside the box (theta3n >= 2 by " in out["notes"][2]
    (margin,) = out["reference_breaks"]["tuned"].values()
    assert margin < -2.0 and out["units"]["reference_breaks"]
    assert main(argv) == 0
    text = capsys.readouterr().out
    assert text.count("  note: worse than") == 3
    default = _json(capsys, "design", "--tasks", str(tmp_path / "mix.toml"), "--quiet", "--json")
    assert default["notes"] == []  # the default box holds a spring better than every reference
