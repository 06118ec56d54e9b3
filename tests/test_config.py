import pytest

from rr4rr_pin import PAPER_ATTACHMENT, Attachment, ParameterError, RobotParams, load_config, load_params


def write(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text)
    return path


def test_robot_and_spring_tables(tmp_path):
    path = write(tmp_path, "r.toml", "[robot]\nl3 = 0.6\ng = 1.62\n\n[spring]\nxS4 = 0.42\n")
    config = load_config(path)
    assert config.robot == RobotParams(l3=0.6, g=1.62)
    assert config.attachment == Attachment(xS4=0.42)
    assert load_params(path) == config.robot


def test_top_level_fields_and_yaml(tmp_path):
    path = write(tmp_path, "r.yaml", "m_p: 1.0\nspring:\n  zS2: 0.3\n")
    config = load_config(path)
    assert config.robot.m_p == 1.0 and config.attachment.zS2 == 0.3
    assert load_config(write(tmp_path, "empty.toml", "")).attachment == PAPER_ATTACHMENT


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("l1 = -5.0\n[robot]\nl3 = 0.6\n", "top-level keys ['l1'] beside a [robot] table are ambiguous"),
        ("[robot]\nxS2 = 0.1\n", "['xS2'] describe the spring, not the robot: put them in a [spring] table"),
        ("[spring]\nk = 3\n", "[spring]: unknown key(s) ['k']; valid keys: ['kind', 'T_n'"),
        ("[robot]\nl3 = -1\n", "l3 must be > 0, got -1"),
        ("[robot]\nbogus = 1\n", "[robot]: unknown key(s) ['bogus']; valid keys: ['base', 'stretch', 'bars'"),
        ("[spring]\nxS4 = -0.35\n", "C = 2 (zS2 xS4 - xS2 zS4)"),
    ],
)
def test_bad_files_name_the_field(tmp_path, text, message):
    with pytest.raises(ParameterError) as err:
        load_config(write(tmp_path, "bad.toml", text))
    assert message in str(err.value) and "bad.toml" in str(err.value)
