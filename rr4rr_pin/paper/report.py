"""``rr4rr reproduce``: run every study, write figures, ``results.json`` and ``report.html``.

The report reads as a paper comparison: a summary (values compared, within
tolerance, explained, unexplained), one section per study in the paper's
order with its table and its figures (full width, captioned), the validation
in its own section, the parameters, errata, package version and date. For
another robot than the paper's the printed values are shown as a reference
only: nothing is flagged against them and the notes written for the paper's
robot are left out.

The output folder holds only what the package wrote
(:class:`rr4rr_pin.files.OutputFolder`): a non-empty folder without the
package's manifest, and a manifest that lists a file whose content is not the
one it records (a file changed since, a manifest copied or forged), are
refused before anything is computed; the new files are written to a hidden
staging folder inside it and replace only the files of the previous run
(listed in the manifest with their SHA-256, still unchanged) when the run has
finished, so an interrupted run leaves the previous outputs intact.
"""

from __future__ import annotations

import datetime
import io
import json
import multiprocessing
import pickle
import time
from collections.abc import Callable, Sequence
from concurrent.futures import as_completed
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from threadpoolctl import threadpool_limits
from tqdm.auto import tqdm

from .. import __version__
from ..checks import integer
from ..files import OutputFolder
from ..jit import preferred
from ..maps.sweep import encode, save
from ..robot.model import Robot
from ..robot.params import RobotParams, field_units
from ..warmup import WARMUPS, cold, warm
from ..workers import process_pool, stop_pool, worker_count
from .captions import caption, is_validation
from .html import render
from .plots import close_figure
from .results import Entry, StudyResult, Table, summary
from .studies import STUDIES

#: Title of the report of the paper's robot.
PAPER_TITLE = "Reproduction of Bruzzone, Verotti, Fanghella: natural motion of the RR-4R-R"

#: Title of the validation section.
VALIDATION_TITLE = "Validation: Pinocchio against the closed form and conservation checks"


@dataclass(frozen=True)
class Section:
    """One section of the report: a study's entries and figures ``(name, file, caption)``."""

    title: str
    entries: list[Entry]
    figures: list[tuple[str, str, str]]
    seconds: float
    tables: dict[str, Table] = field(default_factory=dict)


@dataclass(frozen=True)
class Report:
    """Everything the report and ``results.json`` hold."""

    title: str
    paper_robot: bool
    params: RobotParams
    sections: list[Section]
    validation: Section
    date: str
    version: str = __version__

    @property
    def entries(self) -> list[Entry]:
        """Every entry, sections first, then validation."""
        return [e for s in self.sections for e in s.entries] + self.validation.entries

    def to_dict(self) -> dict[str, Any]:
        """The JSON form of ``results.json``."""
        return {
            "title": self.title,
            "package": "rr4rr_pin",
            "version": self.version,
            "date": self.date,
            "robot": "paper" if self.paper_robot else "custom",
            "parameters": self.params.to_dict(),
            "summary": summary(self.entries),
            "entries": [e.to_dict() | {"section": s.title} for s in self.all_sections for e in s.entries],
            "tables": {
                name: table.to_dict() | {"section": s.title}
                for s in self.all_sections
                for name, table in s.tables.items()
            },
            "units": {
                "parameters": field_units(),
                "entries": "each entry's own 'unit' (paper, computed, diff, tolerance); rel_diff: -",
                "summary": "- (counts of entries)",
                "tables": "each table's own 'units', by column key",
            },
        }

    @property
    def all_sections(self) -> list[Section]:
        """The paper's sections and the validation section."""
        return [*self.sections, self.validation]


#: The files every run writes beside the figures and data sets.
FIXED_OUTPUTS = ("results.json", "report.html")
#: Resolution of the report's figures [dots per inch].
FIGURE_DPI = 110
#: zlib level of the rendered PNGs: 3 encodes them in about two thirds of the time of PIL's default
#: (6), for about 3 % more bytes (``benchmarks/bench_figures.py``).
PNG_COMPRESSION = 3

Study = Callable[[Robot], StudyResult]


def run_studies(
    robot: Robot | None = None,
    studies: Sequence[tuple[str, Callable[[Robot], StudyResult]]] = STUDIES,
    progress: bool | None = None,
) -> list[tuple[str, StudyResult, float]]:
    """Run studies in order; return ``(title, result, seconds)`` for each.

    Args:
        robot: the robot; ``None`` is the paper's.
        studies: ``(title, function)`` pairs.
        progress: show a progress bar; ``None`` shows it only on a terminal.
    """
    robot = robot if robot is not None else Robot()
    done = []
    bar = tqdm(
        studies, desc="rr4rr reproduce", unit="study", disable=None if progress is None else not progress
    )
    for title, study in bar:
        bar.set_postfix_str(title)
        t0 = time.perf_counter()
        result = study(robot)
        done.append((title, result, time.perf_counter() - t0))
    return done


def build_report(
    done: Sequence[tuple[str, StudyResult, float]],
    folder: Path,
    params: RobotParams | None = None,
    name: str | None = None,
) -> Report:
    """Write the studies' figures and data into ``folder`` and assemble the :class:`Report`.

    Args:
        done: ``(title, result, seconds)`` of each study, as :func:`run_studies` returns; a
            figure is a matplotlib figure or its PNG bytes (:func:`render_figures`).
        folder: where the figures (``.png``) and data sets (``.nc``) go [path].
        params: the robot's parameters; ``None`` or the paper's gives the paper comparison.
        name: what to call another robot in the title (e.g. its parameters file).
    """
    params = params if params is not None else RobotParams()
    paper_robot = params == RobotParams()
    sections: list[Section] = []
    val_entries: list[Entry] = []
    val_figures: list[tuple[str, str, str]] = []
    val_seconds = 0.0
    for title, result, seconds in done:
        figures: list[tuple[str, str, str]] = []
        for fig_name, fig in result.figures.items():
            if isinstance(fig, bytes):  # rendered already (:func:`render_figures`)
                (folder / f"{fig_name}.png").write_bytes(fig)
            else:
                fig.savefig(
                    folder / f"{fig_name}.png", dpi=FIGURE_DPI, pil_kwargs={"compress_level": PNG_COMPRESSION}
                )
                close_figure(fig)
            item = (fig_name, f"{fig_name}.png", caption(fig_name))
            (val_figures if is_validation(fig_name) else figures).append(item)
        for data_name, dataset in result.data.items():
            if isinstance(dataset, bytes):  # encoded already (:func:`render_figures`)
                (folder / f"{data_name}.nc").write_bytes(dataset)
            else:
                save(dataset, folder / f"{data_name}.nc")
        val_entries += [
            Entry(f"validation.{k}", k.replace("_", " "), _validation_unit(k), v)
            for k, v in result.validation.items()
        ]
        entries = result.entries if paper_robot else [e.as_reference() for e in result.entries]
        if entries or figures or result.tables:
            sections.append(Section(title, entries, figures, seconds, dict(result.tables)))
        else:
            val_seconds += seconds
    title = PAPER_TITLE if paper_robot else f"rr4rr_pin report: {name or 'a custom RR-4R-R robot'}"
    validation = Section(VALIDATION_TITLE, val_entries, val_figures, val_seconds)
    date = datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")
    return Report(title, paper_robot, params, sections, validation, date)


def _validation_unit(key: str) -> str:
    for suffix, unit in (("_Nm", "N m"), ("_m", "m"), ("_samples", "-"), ("_max", "-")):
        if key.endswith(suffix):
            return unit
    return ""


def render_figures(result: StudyResult) -> StudyResult:
    """The study's result with its figures as PNG bytes and its data sets as NetCDF bytes.

    As :func:`build_report` writes them: the work of writing is done where the study ran.
    """
    rendered = {}
    for name, fig in result.figures.items():
        buffer = io.BytesIO()
        fig.savefig(buffer, format="png", dpi=FIGURE_DPI, pil_kwargs={"compress_level": PNG_COMPRESSION})
        close_figure(fig)
        rendered[name] = buffer.getvalue()
    data = {name: encode(ds) for name, ds in result.data.items()}
    return replace(result, figures=rendered, data=data)


def _rendered_study(title: str, study: Study, params: RobotParams) -> tuple[str, StudyResult, float]:
    """One study and its figures, in a worker of the pool of :func:`run_rendered`."""
    t0 = time.perf_counter()
    with threadpool_limits(1, user_api="blas"), preferred(None):  # a job of seconds: every kernel repays
        result = render_figures(study(Robot(params)))
    return title, result, time.perf_counter() - t0


def _can_pool(robot: Robot, studies: Sequence[tuple[str, Study]]) -> bool:
    """Whether the studies can go to worker processes: a plain :class:`Robot` and picklable studies."""
    if type(robot) is not Robot:  # a subclass may hold what its parameters do not say
        return False
    try:
        pickle.dumps(list(studies))
    except (pickle.PicklingError, AttributeError, TypeError):  # e.g. a closure or a lambda
        return False
    return True


#: Seconds each study of :data:`STUDIES` took on this 2-core machine (``run_rendered`` with 2 jobs, load
#: 1.5): the pool takes the longest first, so that the last to end is a short one.
STUDY_SECONDS = {
    "maps_study": 5.6,
    "drives_study": 4.0,
    "springs_beyond_study": 3.9,
    "resonance_study": 1.9,
    "tasks_study": 1.9,
    "natural_motion_study": 1.6,
    "kinematics_study": 0.6,
    "validation_study": 0.4,
    "payload_study": 0.4,
}


def _name(study: Study) -> str:
    return str(getattr(study, "__name__", ""))


def run_rendered(
    robot: Robot | None = None,
    studies: Sequence[tuple[str, Study]] = STUDIES,
    progress: bool | None = None,
    jobs: int | None = None,
) -> list[tuple[str, StudyResult, float]]:
    """:func:`run_studies` with the figures rendered (:func:`render_figures`), on ``jobs`` processes.

    The studies are independent, so they run side by side on a process pool of
    ``jobs`` workers (default :func:`rr4rr_pin.workers.worker_count`), the
    longest first (:data:`STUDY_SECONDS`; others after them); a study's
    own pools run inside its worker (``RR4RR_WORKERS=1`` there). With one job,
    a :class:`Robot` subclass, or studies that cannot be pickled (closures),
    they run here one after another: the same computation, the same bytes
    (``tests/test_report.py``). Results come back in the order of ``studies``.
    On a first run (numba's cache empty, :func:`rr4rr_pin.warmup.cold`) the pool's
    first two tasks compile the shared kernels, half in each worker (:mod:`rr4rr_pin.warmup`).
    """
    if jobs is not None:
        integer(jobs, "jobs", 1)
    robot = robot if robot is not None else Robot()
    jobs = min(jobs or worker_count(), len(studies))
    hide = None if progress is None else not progress
    done: dict[int, tuple[str, StudyResult, float]] = {}
    if jobs <= 1 or not _can_pool(robot, studies):
        with tqdm(total=len(studies), desc="rr4rr reproduce", unit="study", disable=hide) as bar:
            for i, (title, study) in enumerate(studies):
                bar.set_postfix_str(title)
                t0 = time.perf_counter()
                with threadpool_limits(1, user_api="blas"), preferred(None):  # as in a worker
                    done[i] = (title, render_figures(study(robot)), time.perf_counter() - t0)
                bar.update()
        return [done[i] for i in range(len(studies))]
    warmups = len(WARMUPS) if cold() else 0  # a first run: the shared kernels compiled once, half each
    barrier = multiprocessing.Barrier(warmups) if warmups else None
    pool = process_pool(jobs, barrier)
    try:
        for part in range(warmups):  # the pool's first tasks: one per worker (each waits at the barrier)
            pool.submit(warm, part)
        order = sorted(range(len(studies)), key=lambda i: -STUDY_SECONDS.get(_name(studies[i][1]), 0.0))
        futures = {  # submitted (the workers forked) before the progress bar starts its thread
            pool.submit(_rendered_study, *studies[i], robot.params): i for i in order
        }
        with tqdm(total=len(studies), desc="rr4rr reproduce", unit="study", disable=hide) as bar:
            for future in as_completed(futures):
                done[futures[future]] = future.result()
                bar.set_postfix_str(done[futures[future]][0])
                bar.update()
    except BaseException:  # an error, Ctrl-C or SIGTERM: end the workers now
        stop_pool(pool)
        raise
    pool.shutdown()
    return [done[i] for i in range(len(studies))]


def reproduce(
    out: str | Path = "results",
    progress: bool | None = None,
    robot: Robot | None = None,
    name: str | None = None,
    studies: Sequence[tuple[str, Study]] = STUDIES,
    jobs: int | None = None,
    announce: Callable[[Path, dict[str, int]], None] | None = None,
) -> Path:
    """Reproduce the paper into folder ``out``; return the path of ``report.html``.

    Args:
        out: output folder [path]: new, empty, or written by an earlier run (its manifest);
            the files of that run are replaced when this one completes (only while they have the
            content recorded in the manifest), nothing else is touched.
        progress: progress bar (``None``: only on a terminal).
        robot: the robot; ``None`` is the paper's.
        name: what to call another robot in the report's title (e.g. its parameters file).
        studies: ``(title, function)`` pairs to run (default: every study of the paper).
        jobs: worker processes (default: ``RR4RR_WORKERS`` or the cores), see :func:`run_rendered`.
        announce: called with the report's path and the summary counts (:func:`summary`) before the
            new files replace the old ones: the command line prints there, so a run whose output
            cannot be written (a full disk behind stdout) exits with nothing replaced.

    Raises:
        OutputError: ``out`` is a file, not writable, a non-empty folder the package did not write,
            or its manifest lists a file changed since the package wrote it (or names only, the
            first format); checked before any study runs.
    """
    folder = OutputFolder(out, "--out")  # refuses a foreign or unwritable folder before the run
    folder.check_names(list(FIXED_OUTPUTS))
    done = run_rendered(robot, studies, progress=progress, jobs=jobs)
    tmp = folder.staging()
    try:
        with threadpool_limits(1, user_api="blas"):
            report = build_report(done, tmp, robot.params if robot is not None else None, name)
        results = json.dumps(report.to_dict(), indent=2, allow_nan=False)  # valid JSON only
        (tmp / "results.json").write_text(results + "\n")
        (tmp / "report.html").write_text(render(report))
        written = sorted(path.name for path in tmp.iterdir())
        if announce is not None:  # before the commit: a run that fails to say so leaves no report
            announce(folder.path / "report.html", summary(report.entries))
        folder.commit(tmp, written)
    finally:
        folder.discard(tmp)
    return folder.path / "report.html"
