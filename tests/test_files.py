"""Safe writing: only regular files replaced, umask permissions, an output folder that holds only our files."""

import hashlib
import json
import os
import stat
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import pytest

from rr4rr_pin.errors import OutputError
from rr4rr_pin.files import (
    MANIFEST,
    TEMP_PREFIX,
    OutputFolder,
    check_target,
    file_record,
    staged,
    write_atomic,
    write_text,
)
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
    assert manifest["written_by"] == "rr4rr_pin" and manifest["format"] == 2
    assert sorted(manifest["files"]) == ["fig_a.png", "fig_b.png", "report.html", "results.json"]
    for name, record in manifest["files"].items():  # an independent hash of what is on disk
        raw = (out / name).read_bytes()
        assert record == {"sha256": hashlib.sha256(raw).hexdigest(), "size": len(raw)}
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


def test_staged_replaces_the_target_only_when_the_block_succeeds(tmp_path, umask_022):
    target = tmp_path / "out.csv"
    target.write_text("previous")
    os.chmod(target, 0o640)
    with pytest.raises(RuntimeError, match="printing failed"), staged(target, "--csv") as tmp:
        assert tmp.parent == tmp_path and tmp.name.startswith(TEMP_PREFIX) and tmp.read_text() == ""
        tmp.write_text("new")
        raise RuntimeError("printing failed")
    assert target.read_text() == "previous" and sorted(os.listdir(tmp_path)) == ["out.csv"]
    with pytest.raises(KeyboardInterrupt), staged(tmp_path / "fresh.csv") as tmp:
        tmp.write_text("half")
        raise KeyboardInterrupt
    assert sorted(os.listdir(tmp_path)) == ["out.csv"]
    with staged(target, "--csv") as tmp:
        tmp.write_text("new")
        assert target.read_text() == "previous"  # nothing replaced before the block ends
    assert target.read_text() == "new" and mode(target) == 0o640  # the overwritten file keeps its mode
    with staged(tmp_path / "fresh.csv") as tmp:
        tmp.write_text("x")
    assert mode(tmp_path / "fresh.csv") == 0o644 and sorted(os.listdir(tmp_path)) == ["fresh.csv", "out.csv"]
    with (
        pytest.raises(OutputError, match="--csv '/dev/full' is a character device"),
        staged("/dev/full", "--csv"),
    ):
        pass


def test_staged_refuses_a_target_that_became_a_folder_during_the_block(tmp_path):
    target = tmp_path / "out.csv"
    with pytest.raises(OutputError, match="is a folder; only a regular file is replaced"):
        with staged(target, "--csv") as tmp:
            tmp.write_text("new")
            target.mkdir()
    assert target.is_dir() and sorted(os.listdir(tmp_path)) == ["out.csv"]


def _written(folder, files):
    """A folder as a run of this version leaves it: the files and a manifest with their hashes."""
    folder.mkdir(exist_ok=True)
    for name, text in files.items():
        (folder / name).write_text(text)
    records = {name: file_record(folder / name) for name in files}
    body = {"written_by": "rr4rr_pin", "version": "0", "format": 2, "files": records}
    (folder / MANIFEST).write_text(json.dumps(body))
    return folder


def test_the_manifest_records_are_checked(tmp_path):
    good = {"sha256": "0" * 64, "size": 1}
    for records in (
        {"a.png": {"sha256": "0" * 63, "size": 1}},  # not a SHA-256
        {"a.png": {"sha256": "0" * 64, "size": -1}},
        {"a.png": {"sha256": "0" * 64, "size": True}},
        {"a.png": {"sha256": "0" * 64}},
        {"../victim": good},
        {MANIFEST: good},
    ):
        body = {"written_by": "rr4rr_pin", "format": 2, "files": records}
        (tmp_path / MANIFEST).write_text(json.dumps(body))
        with pytest.raises(OutputError, match=f"{MANIFEST} was not written by rr4rr_pin"):
            OutputFolder(tmp_path)
    (tmp_path / MANIFEST).write_text(json.dumps({"written_by": "rr4rr_pin", "format": 3, "files": {}}))
    with pytest.raises(OutputError, match="was not written by rr4rr_pin"):
        OutputFolder(tmp_path)
    (tmp_path / MANIFEST).write_text(
        json.dumps({"written_by": "rr4rr_pin", "format": 2, "files": {"a.png": good}})
    )
    assert OutputFolder(tmp_path).owned == {}  # a listed file that is absent: nothing to protect


def test_an_old_manifest_of_names_only_cannot_be_checked(tmp_path):
    (tmp_path / MANIFEST).write_text(
        json.dumps({"written_by": "rr4rr_pin", "files": ["results.json", "a.png"]})
    )
    (tmp_path / "results.json").write_text("the user's results")
    with pytest.raises(OutputError) as caught:
        OutputFolder(tmp_path, "--out")
    assert str(caught.value) == (
        f"--out {str(tmp_path)!r}: {MANIFEST} was written by an earlier rr4rr_pin and lists names only, "
        "no content hashes: results.json cannot be checked, so rr4rr neither replaces nor removes it; "
        "move it away or give another --out"
    )
    (tmp_path / "results.json").rename(tmp_path.parent / f"{tmp_path.name}-moved.json")
    folder = OutputFolder(
        tmp_path, "--out"
    )  # nothing listed is left: accepted, and rewritten in the new format
    assert folder.owned == {}
    tmp = folder.staging()
    (tmp / "results.json").write_text("{}")
    folder.commit(tmp, ["results.json"])
    folder.discard(tmp)
    assert json.loads((tmp_path / MANIFEST).read_text())["files"] == {
        "results.json": file_record(tmp_path / "results.json")
    }


def test_a_file_changed_during_the_run_is_neither_replaced_nor_removed(tmp_path):
    out = _written(tmp_path / "out", {"results.json": "ours", "old.png": "ours too"})
    folder = OutputFolder(out, "--out")
    assert sorted(folder.owned) == ["old.png", "results.json"]
    (out / "results.json").write_text("edited while the studies ran")
    tmp = folder.staging()
    (tmp / "results.json").write_text("new")
    with pytest.raises(OutputError, match="results.json was changed since rr4rr wrote it"):
        folder.commit(tmp, ["results.json"])
    folder.discard(tmp)
    assert (out / "results.json").read_text() == "edited while the studies ran"
    assert (out / "old.png").read_text() == "ours too"  # nothing moved, nothing removed

    out = _written(tmp_path / "again", {"results.json": "ours", "old.png": "ours too"})
    folder = OutputFolder(out, "--out")
    (out / "old.png").write_text("the user drew on it")  # stale, but no longer what rr4rr wrote
    tmp = folder.staging()
    (tmp / "results.json").write_text("new")
    folder.commit(tmp, ["results.json"])
    folder.discard(tmp)
    assert (out / "results.json").read_text() == "new" and (
        out / "old.png"
    ).read_text() == "the user drew on it"
    assert sorted(json.loads((out / MANIFEST).read_text())["files"]) == ["results.json"]  # no longer listed
