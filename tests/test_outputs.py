"""Outputs are never destructive: a folder's manifest is checked by hash, and a failed run writes nothing.

Issue 22, cause G. ``reproduce --out`` replaces or removes only files whose content it wrote (each
listed in ``.rr4rr-manifest.json`` with its SHA-256): a manifest copied from another folder, or
forged, or a file the user edited since, is refused before anything runs. A command that exits
non-zero (its result could not be printed: ``> /dev/full``) leaves no new file, and an existing
one unchanged.
"""

import json
import os
import shutil
import subprocess
import sys

import pytest

from rr4rr_pin.errors import OutputError
from rr4rr_pin.files import MANIFEST, TEMP_PREFIX, file_record
from rr4rr_pin.paper.report import reproduce
from rr4rr_pin.paper.results import StudyResult
from rr4rr_pin.paper.studies import kinematics_study

KINEMATICS = ("Kinematics", kinematics_study)
FIRST_RUN = ["fig03_workspace.png", "report.html", "results.json"]


def run_reproduce(out, *extra):
    return reproduce(out, studies=[KINEMATICS, *extra], progress=False, jobs=1)


def never(ran):
    """A study that records that it ran: a refusal must come before any computation."""

    def study(robot):
        ran.append(True)
        return StudyResult()

    return ("Never", study)


def listing(folder):
    return sorted(p.name for p in folder.iterdir())


@pytest.fixture(scope="module")
def first_run(tmp_path_factory):
    """A folder that ``reproduce`` wrote (read only: copy it to change it)."""
    out = tmp_path_factory.mktemp("first") / "results"
    run_reproduce(out)
    return out


def copy_of(first_run, tmp_path, name="results"):
    return shutil.copytree(first_run, tmp_path / name)


def test_a_manifest_copied_from_another_run_cannot_remove_a_users_file(first_run, tmp_path):
    # another run's manifest, copied beside the user's thesis, made to list it (with report.html's record)
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "thesis.tex").write_text("years of work")
    manifest = json.loads((first_run / MANIFEST).read_text())
    manifest["files"]["thesis.tex"] = manifest["files"]["report.html"]
    (mine / MANIFEST).write_text(json.dumps(manifest))
    ran = []
    with pytest.raises(OutputError) as caught:
        reproduce(mine, studies=[never(ran)], progress=False, jobs=1)
    assert str(caught.value) == (
        f"--out {str(mine)!r}: thesis.tex was changed since rr4rr wrote it (not the content recorded in "
        f"{MANIFEST}); rr4rr neither replaces nor removes it: move it away or give another --out"
    )
    assert not ran  # refused before any study
    assert (mine / "thesis.tex").read_text() == "years of work"
    assert listing(mine) == [MANIFEST, "thesis.tex"]

    # the manifest copied as it is: it lists no file of this folder, so thesis.tex stays the user's
    shutil.copy(first_run / MANIFEST, mine / MANIFEST)
    (mine / "results.json").write_text("the user's own results")  # a name a run writes, not ours
    with pytest.raises(OutputError, match="results.json was changed since rr4rr wrote it"):
        reproduce(mine, studies=[never(ran)], progress=False, jobs=1)
    assert not ran and (mine / "results.json").read_text() == "the user's own results"


def test_an_old_manifest_is_refused_and_the_users_file_kept(tmp_path):
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "thesis.tex").write_text("years of work")
    (mine / MANIFEST).write_text(json.dumps({"written_by": "rr4rr_pin", "files": ["thesis.tex"]}))
    ran = []
    with pytest.raises(
        OutputError, match="lists names only, no content hashes: thesis.tex cannot be checked"
    ):
        reproduce(mine, studies=[never(ran)], progress=False, jobs=1)
    assert not ran and (mine / "thesis.tex").read_text() == "years of work"


@pytest.mark.parametrize("edited", ["report.html", "fig03_workspace.png"])
def test_a_file_the_user_edited_is_neither_replaced_nor_removed(first_run, tmp_path, edited):
    out = copy_of(first_run, tmp_path)
    (out / edited).write_text("my annotations")
    before = {name: (out / name).read_bytes() for name in listing(out)}
    ran = []
    # report.html would be replaced; the figure would be stale (this run draws none)
    with pytest.raises(OutputError) as caught:
        reproduce(out, studies=[never(ran)], progress=False, jobs=1)
    assert str(caught.value) == (
        f"--out {str(out)!r}: {edited} was changed since rr4rr wrote it (not the content recorded in "
        f"{MANIFEST}); rr4rr neither replaces nor removes it: move it away or give another --out"
    )
    assert not ran
    assert {name: (out / name).read_bytes() for name in listing(out)} == before


def test_a_second_run_replaces_its_own_files_and_removes_its_stale_ones(first_run, tmp_path):
    out = copy_of(first_run, tmp_path)
    (out / "notes.txt").write_text("mine")  # the user's file beside the outputs: never touched
    previous = json.loads((out / MANIFEST).read_text())["files"]
    inodes = {name: os.stat(out / name).st_ino for name in FIRST_RUN}
    run_reproduce(out, ("Nothing", lambda robot: StudyResult()))  # same files: each replaced
    assert listing(out) == sorted([MANIFEST, "notes.txt", *FIRST_RUN])
    assert all(os.stat(out / name).st_ino != inodes[name] for name in FIRST_RUN)
    written = json.loads((out / MANIFEST).read_text())["files"]
    assert written == {name: file_record(out / name) for name in FIRST_RUN}
    assert written["fig03_workspace.png"] == previous["fig03_workspace.png"]  # same study, same bytes

    def drawn(robot):
        import matplotlib.pyplot as plt

        return StudyResult(figures={"extra": plt.figure(figsize=(1, 1))})

    run_reproduce(out, ("Extra", drawn))
    assert "extra.png" in json.loads((out / MANIFEST).read_text())["files"]
    reproduce(out, studies=[("Nothing", lambda robot: StudyResult())], progress=False, jobs=1)
    assert listing(out) == [MANIFEST, "notes.txt", "report.html", "results.json"]  # the figures were stale
    assert (out / "notes.txt").read_text() == "mine"
    assert not [p for p in out.iterdir() if p.name.startswith(TEMP_PREFIX)]


# --- a command whose result cannot be printed writes nothing ---------------------------------------

MIX = 'dt = 0.004\n[[task]]\ntrajectory="S"\nT_vert=0.6\n'
FAST_MAP = ("--step", "0.5", "--min", "0.4", "--max", "1.4", "--dt", "0.01", "--trajectory", "S")
TASK = ("--dt", "0.01", "--t-vert", "0.6")
COMMANDS = {
    "map": ("m.nc", ("map", *FAST_MAP, "--stop-ratio", "0", "--serial", "--json", "--out")),
    "simulate": ("s.csv", ("simulate", *TASK, "--json", "--csv")),
    "view": ("v.html", ("view", *TASK, "--html")),
    "design": ("d.toml", ("design", "--tasks", "mix.toml", "--json", "--save")),
}


def rr4rr(args, cwd, stdout, unbuffered):
    env = {k: v for k, v in os.environ.items() if k != "PYTHONUNBUFFERED"}
    if unbuffered:
        env["PYTHONUNBUFFERED"] = "1"
    return subprocess.Popen(
        [sys.executable, "-m", "rr4rr_pin.app.cli", *args],
        cwd=cwd,
        stdout=stdout,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )


@pytest.mark.parametrize("name", list(COMMANDS))
def test_a_run_that_cannot_print_its_result_leaves_no_output(tmp_path, name):
    out, args = COMMANDS[name]
    (tmp_path / "mix.toml").write_text(MIX)
    # a buffered stdout fails when emit flushes it; an unbuffered one when it prints
    for existing, unbuffered in ((False, False), (True, True)):
        if existing:
            (tmp_path / out).write_text("the previous output")
        with open("/dev/full", "w") as full:
            run = rr4rr([*args, out], tmp_path, full, unbuffered)
            _, err = run.communicate(timeout=240)
        assert run.returncode == 2, err
        assert err.strip().splitlines()[-1] == (
            "rr4rr: error: cannot write the result to stdout: No space left on device"
        )
        assert "Traceback" not in err and "Exception ignored" not in err
        assert listing(tmp_path) == (sorted(["mix.toml", out]) if existing else ["mix.toml"])  # no temporary
        if existing:
            assert (tmp_path / out).read_text() == "the previous output"


def test_a_closed_pipe_ends_quietly_and_leaves_no_output(tmp_path):
    run = rr4rr(["simulate", *TASK, "--json", "--csv", "s.csv"], tmp_path, subprocess.PIPE, False)
    run.stdout.close()  # long before the result is printed
    _, err = run.communicate(timeout=240)
    assert run.returncode == 141 and err == "", err
    assert listing(tmp_path) == []


def test_reproduce_that_cannot_announce_its_report_replaces_nothing(first_run, tmp_path):
    """The command line prints the summary before the commit: a failed print leaves the old report."""
    out = copy_of(first_run, tmp_path)
    before = {name: (out / name).read_bytes() for name in listing(out)}

    def announce(report, counts):
        raise OSError(28, "No space left on device")  # what printing to a full stdout raises

    with pytest.raises(OSError):
        reproduce(out, studies=[KINEMATICS], progress=False, jobs=1, announce=announce)
    assert {name: (out / name).read_bytes() for name in listing(out)} == before
