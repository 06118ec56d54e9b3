"""Safe writing: only regular files replaced, umask permissions, an output folder that holds only our files."""

import json
import os
import stat
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import pytest

from rr4rr_pin.errors import OutputError
from rr4rr_pin.files import MANIFEST, TEMP_PREFIX, OutputFolder, check_target, write_atomic, write_text
from rr4rr_pin.paper.report import reproduce
from rr4rr_pin.paper.results import Entry, StudyResult


@pytest.fixture
def umask_022():
    old = os.umask(0o022)
    yield
    os.umask(old)


def mode(path):
    return stat.S_IMODE(os.stat(path).st_mode)


@pytest.mark.parametrize("device", ["/dev/null", "/dev/full"])
def test_devices_are_never_replaced(device):
    before = os.stat(device)
    with pytest.raises(OutputError, match=f"{device}.*character device; only a regular file"):
        write_text(device, "x", "--csv")
    after = os.stat(device)
    assert stat.S_ISCHR(after.st_mode) and after.st_rdev == before.st_rdev


def test_folder_symlink_and_fifo_are_refused(tmp_path):
    (tmp_path / "dir").mkdir()
    (tmp_path / "link").symlink_to("/dev/null")
    os.mkfifo(tmp_path / "fifo")
    for name, kind in (("dir", "a folder"), ("link", "a symbolic link"), ("fifo", "a named pipe")):
        with pytest.raises(OutputError, match=kind):
            write_text(tmp_path / name, "x")
    assert (tmp_path / "link").is_symlink() and (tmp_path / "dir").is_dir()
    with pytest.raises(OutputError, match="does not exist"):
        check_target(tmp_path / "missing" / "x.csv")
    with pytest.raises(OutputError, match="must name a file"):
        check_target(tmp_path / "..")


def test_new_files_follow_the_umask_and_overwrites_keep_their_mode(tmp_path, umask_022):
    new = write_text(tmp_path / "new.csv", "a")
    assert mode(new) == 0o644  # 0666 & ~022, not mkstemp's 0600
    old = os.umask(0o027)
    try:
        assert mode(write_text(tmp_path / "other.csv", "b")) == 0o640
        existing = tmp_path / "new.csv"
        os.chmod(existing, 0o644)
        write_text(existing, "c")
        assert mode(existing) == 0o644 and existing.read_text() == "c"
    finally:
        os.umask(old)
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(TEMP_PREFIX)]


def test_a_failing_writer_leaves_the_old_file_and_no_temporary(tmp_path):
    target = tmp_path / "map.nc"
    target.write_text("previous")

    def fail(path):
        path.write_text("half")
        raise RuntimeError("disk gone")

    with pytest.raises(RuntimeError):
        write_atomic(target, fail)
    assert target.read_text() == "previous"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["map.nc"]


def _study(names):
    def run(robot):
        figures = {}
        for name in names:
            fig = plt.figure(figsize=(1, 1))
            figures[name] = fig
        return StudyResult(entries=[Entry("x.one", "one", "", 1.0)], figures=figures)

    return [("tiny", run)]


def test_reproduce_refuses_a_foreign_folder_before_computing(tmp_path):
    (tmp_path / "thesis.tex").write_text("years of work")
    (tmp_path / "sub").mkdir()
    ran = []
    studies = [("never", lambda robot: ran.append(1))]
    with pytest.raises(OutputError, match="non-empty folder that rr4rr did not write"):
        reproduce(tmp_path, progress=False, studies=studies)
    assert not ran
    assert sorted(p.name for p in tmp_path.iterdir()) == ["sub", "thesis.tex"]
    blocker = tmp_path / "thesis.tex"
    with pytest.raises(OutputError, match="is a file, not a folder"):
        reproduce(blocker, progress=False, studies=studies)
    with pytest.raises(OutputError, match="is a file, not a folder"):
        reproduce(blocker / "sub", progress=False, studies=studies)
    assert not ran


def test_reproduce_replaces_only_what_it_wrote(tmp_path, umask_022, robot):
    out = tmp_path / "results"
    reproduce(out, progress=False, robot=robot, studies=_study(["fig_a", "fig_b"]))
    manifest = json.loads((out / MANIFEST).read_text())
    assert manifest["written_by"] == "rr4rr_pin"
    assert sorted(manifest["files"]) == ["fig_a.png", "fig_b.png", "report.html", "results.json"]
    assert mode(out) == 0o755 and mode(out / "report.html") == 0o644  # umask, not mkdtemp's 0700
    (out / "notes.txt").write_text("mine")  # the user's file beside our outputs
    os.chmod(out / "fig_a.png", 0o664)
    reproduce(out, progress=False, robot=robot, studies=_study(["fig_a"]))
    names = sorted(p.name for p in out.iterdir())
    assert names == sorted([MANIFEST, "fig_a.png", "notes.txt", "report.html", "results.json"])  # fig_b stale
    assert (out / "notes.txt").read_text() == "mine" and mode(out / "fig_a.png") == 0o664
    (out / "fig_c.png").write_text("the user's picture")  # same name as a new output, not ours
    with pytest.raises(OutputError, match="fig_c.png was not written by rr4rr"):
        reproduce(out, progress=False, robot=robot, studies=_study(["fig_c"]))
    assert (out / "fig_c.png").read_text() == "the user's picture"
    assert not [p for p in out.iterdir() if p.name.startswith(TEMP_PREFIX)]


def test_a_forged_manifest_cannot_point_outside(tmp_path):
    (tmp_path / MANIFEST).write_text(json.dumps({"written_by": "rr4rr_pin", "files": ["../victim"]}))
    with pytest.raises(OutputError, match="was not written by rr4rr_pin"):
        OutputFolder(tmp_path)
    (tmp_path / MANIFEST).write_text("{not json")
    with pytest.raises(OutputError, match="unreadable"):
        OutputFolder(tmp_path)


def test_unwritable_folder_is_refused_up_front(tmp_path):
    locked = tmp_path / "locked"
    locked.mkdir(mode=0o555)
    if os.access(locked, os.W_OK):  # root ignores the permission bits; /proc/1 refuses even root
        locked = Path("/proc/1")
    assert not os.access(locked, os.W_OK)
    with pytest.raises(OutputError, match="not writable"):
        OutputFolder(locked / "results")
    with pytest.raises(OutputError, match="not writable"):
        check_target(locked / "x.csv")


def test_a_failed_run_removes_the_folder_it_created(tmp_path, robot):
    def broken(robot):
        return StudyResult(entries=[Entry("x.nan", "nan", "", float("nan"))])  # results.json refuses NaN

    out = tmp_path / "new" / "results"
    with pytest.raises(ValueError, match="not JSON compliant"):
        reproduce(out, progress=False, robot=robot, studies=[("broken", broken)])
    assert not out.exists()
