"""Chain design files and ``rr4rr design --chain``: round trips, the CLI equals the API, one-line errors."""

from __future__ import annotations

import json
import re

import pytest

from rr4rr_pin.app.cli import main
from rr4rr_pin.chain import JointSpring, PointToPointSpring
from rr4rr_pin.chain.examples import EXAMPLES
from rr4rr_pin.chain.motion import ChainMotion
from rr4rr_pin.design.chain_design import ChainDesign, chain_design_of
from rr4rr_pin.errors import ParameterError

SIDECAR = EXAMPLES / "four_bar.loop.toml"
ELEMENTS = """
objective = "ice"

[[element]]
type = "spring"
frame_a = "spring_ground"
frame_b = "spring_coupler"
stiffness = 300.0
free_length = 0.15
[element.free]
stiffness = [10.0, 2000.0]
free_length = [0.0, 0.3]
offset_a = [[-0.1, 0.0, -0.1], [0.1, 0.0, 0.1]]

[[element]]
type = "joint"
joint = "coupler_pin"
stiffness = 1.0
rest = 0.2
[element.free]
stiffness = [0.01, 20.0]
"""


@pytest.fixture
def files(tmp_path):
    motion = ChainMotion.from_waypoints(
        [[-0.5], [1.5], [1.5], [-0.5], [-0.5]], [0, 0.8, 1.0, 1.8, 2.0], dt=4e-3
    )
    motion.to_csv(tmp_path / "crank.csv", ["crank"])
    (tmp_path / "springs.toml").write_text(ELEMENTS)
    return tmp_path


def test_a_chain_design_file_round_trips_exactly(files):
    spec = chain_design_of(files / "springs.toml", SIDECAR, [files / "crank.csv"])
    assert isinstance(spec.elements[0], PointToPointSpring) and isinstance(spec.elements[1], JointSpring)
    spec.save(files / "a.toml")
    back = ChainDesign.load(files / "a.toml")
    assert back == spec.relocated(files)
    assert back.motions == ({"file": "crank.csv"},)  # below the file's folder: relative
    back.save(files / "b.toml")
    assert (files / "b.toml").read_text() == (files / "a.toml").read_text()


def test_the_cli_equals_the_api_and_its_saved_optimum_is_the_next_input(files, capsys):
    argv = ["design", "--chain", str(SIDECAR), "--motion", str(files / "crank.csv")]
    argv += ["--elements", str(files / "springs.toml"), "--save", str(files / "out.toml"), "--json"]
    assert main(argv) == 0
    out = json.loads(capsys.readouterr().out)
    api = chain_design_of(files / "springs.toml", SIDECAR, [files / "crank.csv"]).design().to_dict()
    # the same computation; a kernel chosen for the CLI's job (rr4rr_pin.jit) may round differently
    assert out["value"] == pytest.approx(api["value"], rel=1e-12)
    assert out["active"] == api["active"]
    for name, value in api["parameters"].items():
        assert out["parameters"][name] == pytest.approx(value, rel=1e-6, abs=1e-9), name
    assert out["units"]["element 0.stiffness"] == "N/m" and out["units"]["value"] == "N^2 m^2 s"
    saved = ChainDesign.load(files / "out.toml")
    assert saved.elements[0].stiffness == out["parameters"]["element 0.stiffness"]
    assert saved.free == chain_design_of(files / "springs.toml", SIDECAR, [files / "crank.csv"]).free
    again = saved.design()
    assert again.references["given"] == pytest.approx(out["value"], rel=1e-12)  # the optimum, read back
    assert again.value <= out["value"] * (1 + 1e-9)


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        ([], "holds no \\[\\[motion\\]\\]: give --motion FILE.csv"),
        (["--tasks", "x.toml"], "--tasks: options of the RR-4R-R's design"),
        (["--motion", "{csv}", "--objective", "energy"], "objective must be one of \\['ice', 'tau_max'\\]"),
        (["--motion", "{csv}", "--spring", "ls"], "--spring: options of the RR-4R-R's design"),
    ],
)
def test_cli_errors_are_one_line_with_status_2(files, capsys, extra, message):
    extra = [str(files / "crank.csv") if a == "{csv}" else a for a in extra]
    argv = ["design", "--chain", str(SIDECAR), "--elements", str(files / "springs.toml"), *extra]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err
    assert re.search(message, err), err


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ('chain = "x"\n[[element]]\ntype = "damper"\n', "type must be one of \\['spring', 'joint'\\]"),
        ('chain = "x"\n[[element]]\ntype = "joint"\njoint = "j"\n', "missing \\['stiffness', 'rest'\\]"),
        (
            'chain = "x"\n[[element]]\ntype = "joint"\njoint = "j"\nstiffness = -1.0\nrest = 0.0\n',
            "stiffness",
        ),
        ('chain = "x"\ncolour = 1\n', "unknown key\\(s\\) \\['colour'\\]"),
        (
            'chain = "x"\n[[element]]\ntype = "joint"\njoint = "j"\nstiffness = 1.0\nrest = 0.0\n'
            "[element.free]\noffset_a = [0, 1]\n",
            "unknown key\\(s\\) \\['offset_a'\\]",
        ),
    ],
)
def test_a_bad_file_is_refused_with_its_table_named(tmp_path, text, message):
    (tmp_path / "bad.toml").write_text(text + '[[motion]]\nfile = "m.csv"\n')
    with pytest.raises(ParameterError, match=message):
        ChainDesign.load(tmp_path / "bad.toml")
