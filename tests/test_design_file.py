"""The design file: every table read by its owner, written and read back bit for bit, rules that compose."""

import dataclasses
import math

import pytest

from rr4rr_pin import RobotParams
from rr4rr_pin.balancing import PAPER_ATTACHMENT, Attachment, ExactBalancing, LinearSpring, TorsionalSpring
from rr4rr_pin.balancing.spec import SpringSpec
from rr4rr_pin.design_file import DesignFile, design_from_dict, load_design, load_params
from rr4rr_pin.drives import example_drivetrain
from rr4rr_pin.drives.friction import Friction
from rr4rr_pin.errors import ParameterError
from rr4rr_pin.robot.links import UniformBar, stretch_links, with_bars
from rr4rr_pin.robot.spec import RobotSpec
from rr4rr_pin.tables import dump_table
from rr4rr_pin.tasks.spec import TaskSpec

ODD = 0.1 + 0.2  # 0.30000000000000004: a float whose shortest form has 17 digits


def a_design() -> DesignFile:
    """Every kind of table, with values that a lossy writer would change."""
    robot = RobotSpec(
        fields=(("m_p", 1.2), ("g", 9.80665), ("theta3_range", (-0.6, 0.6 + 1e-15))),
        stretch=(("l1", 0.55),),
        bars=(("length", 0.6), ("width", 0.03), ("height", 0.04), ("material", "aluminium")),
    )
    drives = example_drivetrain()
    axis = dataclasses.replace(drives.drives[2], friction=Friction(coulomb=ODD, viscous=1 / 3))
    tasks = (
        TaskSpec("S", 0.6, 0.1, weight=7, centre=(0.78, 0.01, ODD), size=0.21),
        TaskSpec("R", 0.7, ODD, payload=tuple([0.0, 1.2] * 12), weight=3, name="star"),
        TaskSpec("waypoints", 0.8, waypoints=((0.85, 0.1, 0.3), (0.65, -0.2, 0.3, 0.5)), rise=0.15),
    )
    spring = SpringSpec("LS", (("k_ls", 1013.0 + ODD), ("l_und", 0.2873)), None, Attachment(xS4=0.42))
    return DesignFile(robot, spring, tasks, 2e-3, drives.with_drive(2, axis))


@pytest.mark.parametrize("suffix", [".toml", ".yaml", ".yml"])
def test_save_then_load_gives_the_same_design_bit_for_bit(tmp_path, suffix):
    design = a_design()
    path = design.save(tmp_path / f"d{suffix}")
    back = load_design(path)
    assert back == design
    assert back.params() == design.params() and back.device() == design.device()
    assert repr(back.tasks[0].centre[2]) == repr(ODD)  # the shortest exact form, not a rounded one
    assert back.drives.drives[2].friction.coulomb == ODD
    assert load_design(back.save(tmp_path / f"again{suffix}")) == design  # and again: a fixed point


def test_the_written_file_reads_as_a_person_would_write_it(tmp_path):
    text = (a_design().save(tmp_path / "d.toml")).read_text()
    assert text.startswith("# rr4rr design file, written by rr4rr_pin")
    assert "[robot.bars]" in text and 'material = "aluminium"' in text  # the rules are kept
    assert text.count("[[task]]") == 3 and "[0.85, 0.1, 0.3]" in text  # tables, arrays on one line
    assert '[spring]\nkind = "LS"' in text


def test_every_table_is_optional_and_a_params_file_is_a_design_file(tmp_path):
    (tmp_path / "p.toml").write_text("[robot]\nm_p = 1.0\n[spring]\nxS4 = 0.42\n")
    design = load_design(tmp_path / "p.toml", ("robot", "spring"))
    assert design.params() == RobotParams(m_p=1.0) and design.spring.attachment == Attachment(xS4=0.42)
    assert design.tasks == () and design.spring.kind is None
    (tmp_path / "old.yaml").write_text("m_p: 1.0\n")  # the first releases: fields at the top level
    assert load_params(tmp_path / "old.yaml") == RobotParams(m_p=1.0)
    assert load_design(tmp_path / "old.yaml") == DesignFile(RobotSpec(fields=(("m_p", 1.0),)))


@pytest.mark.parametrize(
    ("text", "message"),
    [
        (
            "[robot]\nm3 = 2.5\n[robot.bars]\nlength = 0.6\nwidth = 0.03\nheight = 0.04\ndensity = 2700\n",
            "[robot] field(s) ['m3'] are set by [robot.bars]: give each field once",
        ),
        (
            "[robot.stretch]\nl3 = 0.6\n[robot.bars]\nlength = 0.6\nwidth = 0.03\nheight = 0.04\ndensity = 1\n",
            "[robot.stretch] l3 and [robot.bars] both make the bars: keep one",
        ),
        ("[robot]\nbase = 'mine'\n", "base must be one of ['paper'], got 'mine'"),
        (
            "[robot.bars]\nlength = 0.6\nwidth = 0.03\nheight = 0.04\nmaterial = 'wood'\n",
            "bar material must be one of ['aluminium', 'steel', 'stainless_steel', 'titanium', 'carbon_fibre']",
        ),
        (
            "[robot.bars]\nlength = 0.6\nwidth = 0.03\nheight = 0.04\n",
            "needs a density [kg/m^3] or a material",
        ),
        ("[spring]\nkind = 'TS'\nk_ts = 40.0\n", "[spring] kind 'TS' needs all of ['k_ts', 'theta3n']"),
        ("[spring]\nkind = 'TS'\nk_ls = 40.0\ntheta3n = 0\n", "has no parameter(s) ['k_ls']"),
        (
            "[spring]\nkind = 'LS'\nT_n = 1.0\nk_ls = 900.0\nl_und = 0.3\n",
            "gives both T_n and ['k_ls', 'l_und']",
        ),
        (
            "[spring]\nkind = 'EB'\nT_n = 1.0\n",
            "[spring] kind 'EB' (exact balancing) is not tuned: remove T_n",
        ),
        ("[spring]\nk_ts = 40.0\n", "without a kind"),
        ("[spring]\nkind = 'XS'\n", "kind must be one of ['WB', 'EB', 'TS', 'LS'], got 'XS'"),
        ("[spring]\nkind = 'LS'\nxS4 = 0.9\n", "S4 must lie on L4, in [0, l3] = [0, 0.5] m"),
        ("format = 'rr4rr-design 9'\n", "format must be 'rr4rr-design 1', got 'rr4rr-design 9'"),
        ("[tasks]\n", "unknown key(s) ['tasks']"),
        ("[drives]\nfile = 'none.toml'\n", "drivetrain file not found"),
        (
            "[drives]\nfile = 'x.toml'\n[drives.driver]\nmode = 'none'\n",
            "give file = ... or an inline drivetrain",
        ),
        ("dt = 0\n", "dt must be a finite number in [1e-06, 1] s, got 0"),
    ],
)
def test_bad_design_files_name_the_table_and_the_key(tmp_path, text, message):
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(ParameterError) as err:
        load_design(path)
    assert message in str(err.value) and "bad.toml" in str(err.value)


def test_a_params_file_with_tasks_is_refused_naming_design(tmp_path):
    path = tmp_path / "p.toml"
    path.write_text("[[task]]\nT_vert = 1.0\n")
    with pytest.raises(
        ParameterError, match=r"may hold \['robot', 'spring'\], not \['task'\] \(give a design file"
    ):
        load_design(path, ("robot", "spring"))


def test_robot_rules_are_the_library_functions():
    spec = RobotSpec(
        fields=(("m_p", 1.2),),
        stretch=(("l1", 0.55),),
        bars=(("length", 0.6), ("width", 0.03), ("height", 0.04), ("material", "steel")),
    )
    expected = with_bars(stretch_links(RobotParams(m_p=1.2), l1=0.55), UniformBar(0.6, 0.03, 0.04, 7850.0))
    assert spec.params() == expected
    assert RobotSpec.from_dict(spec.to_dict()) == spec
    assert RobotSpec.of(expected).params() == expected  # the fields a robot changes, written plainly


@pytest.mark.parametrize(
    "device",
    [
        TorsionalSpring(41.7, -0.71),
        LinearSpring(1013.2 + ODD, 0.2873, Attachment(xS2=0.07, xS4=0.42)),
        LinearSpring(900.0, 0.3),
        ExactBalancing(),
    ],
)
def test_a_device_is_written_and_read_back_equal(device):
    spec = SpringSpec.of(device)
    assert spec.device(RobotParams()) == device
    assert SpringSpec.from_dict(spec.to_dict()) == spec


def test_a_tuned_spring_is_tuned_on_the_robot_it_is_used_on():
    robot = RobotParams(m_p=1.2)
    design = DesignFile(RobotSpec(fields=(("m_p", 1.2),)), SpringSpec("LS", T_n=0.8), (TaskSpec("S", 0.6),))
    assert design.device() == LinearSpring.tuned(robot, 0.8) and design.tuned_to() == 0.8
    assert design.device("TS") == TorsionalSpring.tuned(robot, 0.6)  # another device: resonance, T_vert
    assert design.device("TS", 0.9) == TorsionalSpring.tuned(robot, 0.9)
    mix = design.with_tasks([TaskSpec("S", 0.6, weight=3), TaskSpec("R", 1.0, weight=1)])
    assert mix.with_spring(SpringSpec("TS")).device() == TorsionalSpring.tuned(robot, 0.7)  # the mean T_vert
    given = design.with_spring(TorsionalSpring(41.7, -0.71))
    assert given.device() == TorsionalSpring(41.7, -0.71) and given.tuned_to() is None
    with pytest.raises(ParameterError, match="is given by its parameters .* choose the device too"):
        given.device(T_n=0.9)
    ls = DesignFile(spring=SpringSpec(attachment=Attachment(xS4=0.42)), tasks=(TaskSpec("S", 0.6),))
    assert ls.device("LS").attachment == Attachment(xS4=0.42)  # --balancing LS keeps the file's attachment
    with pytest.raises(ParameterError, match="no balancing device: give one"):
        ls.device()


def test_a_designed_ts_keeps_where_the_file_puts_an_ls():
    design = DesignFile(spring=SpringSpec(attachment=Attachment(xS4=0.42)), tasks=(TaskSpec("S", 0.6),))
    with_ts = design.with_spring(TorsionalSpring(41.7, -0.71))
    assert with_ts.spring.kind == "TS" and with_ts.spring.attachment == Attachment(xS4=0.42)
    assert SpringSpec.from_dict(with_ts.spring.to_dict()) == with_ts.spring  # written and read back
    assert with_ts.device("LS").attachment == Attachment(xS4=0.42)
    with_ls = design.with_spring(LinearSpring(900.0, 0.3, Attachment(xS4=0.3)))
    assert with_ls.spring.attachment == Attachment(xS4=0.3)  # an LS brings its own points


def test_a_catalogue_of_ones_own_is_kept_for_the_selection(tmp_path):
    (tmp_path / "motors.toml").write_text(
        "[catalogue]\nname = 'mine'\n[[motor]]\nname = 'BIG'\nk_t = 1.0\nR = 0.5\nJ_m = 1e-4\n"
        "tau_cont = 5.0\ntau_peak = 15.0\nspeed_max = 300.0\n"
    )
    (tmp_path / "d.toml").write_text("[drives]\ncatalogue = 'motors.toml'\n")
    design = load_design(tmp_path / "d.toml")
    assert design.drives is None and [m.name for m in design.catalogue.motors] == ["BIG"]
    back = load_design(design.save(tmp_path / "again.toml"))  # written whole: no path to follow
    assert back == design and back.catalogue == design.catalogue


def test_drives_inline_from_a_file_and_by_name_from_a_catalogue(tmp_path):
    (tmp_path / "motors.toml").write_text(
        "[catalogue]\nname = 'mine'\n[[motor]]\nname = 'BIG'\nk_t = 1.0\nR = 0.5\nJ_m = 1e-4\n"
        "tau_cont = 5.0\ntau_peak = 15.0\nspeed_max = 300.0\n"
    )
    axes = "".join(
        f"[[drives.axis]]\nmotor = '{m}'\ngear_ratio = 50.0\n" for m in ("BIG", "SV-1.3", "DD-40", "SV-0.3")
    )
    (tmp_path / "d.toml").write_text(f"[drives]\ncatalogue = 'motors.toml'\n{axes}")
    design = load_design(tmp_path / "d.toml")
    assert design.drives.drives[0].motor.name == "BIG" and design.drives.drives[1].motor.name == "SV-1.3"
    assert design.params().armature[0] == pytest.approx(50.0**2 * 1e-4, rel=1e-15)  # the rotors in the robot
    (tmp_path / "drv.toml").write_text(dump_table(design.drives.to_dict(), ".toml"))
    (tmp_path / "f.toml").write_text("[drives]\nfile = 'drv.toml'\n")
    assert load_design(tmp_path / "f.toml").drives == design.drives  # motors written whole: no catalogue


def test_a_design_without_tasks_says_so():
    with pytest.raises(ParameterError, match=r"has no \[\[task\]\]: add one, or give a task by options"):
        _ = DesignFile().mix


def test_non_finite_values_are_never_written(tmp_path):
    with pytest.raises(ParameterError, match="not finite"):
        dump_table({"dt": math.inf}, ".toml")
    with pytest.raises(ParameterError, match=r"must be \.toml, \.yaml or \.yml"):
        a_design().save(tmp_path / "d.json")
    assert not (tmp_path / "d.json").exists()


def test_design_from_dict_reads_the_same_as_the_file(tmp_path):
    design = a_design()
    assert design_from_dict(design.to_dict()) == design
    assert PAPER_ATTACHMENT == SpringSpec().attachment
