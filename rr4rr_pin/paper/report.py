"""``rr4rr reproduce``: run every study, write figures, ``results.json`` and ``report.html``.

The output folder holds only what the package wrote
(:class:`rr4rr_pin.files.OutputFolder`): a non-empty folder without the
package's manifest is refused before anything is computed; the new files are
written to a hidden staging folder inside it and replace only the files of
the previous run (listed in the manifest) when the run has finished, so an
interrupted run leaves the previous outputs intact.
"""

from __future__ import annotations

import html
import json
import time
from collections.abc import Callable, Sequence
from pathlib import Path

import matplotlib.pyplot as plt
from tqdm.auto import tqdm

from .. import __version__
from ..files import OutputFolder
from ..maps.sweep import save
from ..robot.model import Robot
from .errata import ERRATA
from .results import Entry, StudyResult
from .studies import STUDIES

#: The files every run writes beside the figures and data sets.
FIXED_OUTPUTS = ("results.json", "report.html")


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


def reproduce(
    out: str | Path = "results",
    progress: bool | None = None,
    robot: Robot | None = None,
    studies: Sequence[tuple[str, Callable[[Robot], StudyResult]]] = STUDIES,
) -> Path:
    """Reproduce the paper into folder ``out``; return the path of ``report.html``.

    Args:
        out: output folder [path]: new, empty, or written by an earlier run (its manifest);
            the files of that run are replaced when this one completes, nothing else is touched.

        progress: progress bar (``None``: only on a terminal).
        robot: the robot; ``None`` is the paper's.
        studies: ``(title, function)`` pairs (default: every study of the paper).

    Raises:
        OutputError: ``out`` is a file, not writable, or a non-empty folder the package did not write.
    """
    folder = OutputFolder(out, "--out")  # refuses a foreign or unwritable folder before the run
    folder.check_names(list(FIXED_OUTPUTS))
    done = run_studies(robot, studies, progress=progress)
    tmp = folder.staging()
    try:
        entries: list[Entry] = []
        figures: list[tuple[str, str]] = []
        validation: dict[str, float] = {}
        written: list[str] = []
        for _, result, _ in done:
            entries += result.entries
            validation.update(result.validation)
            for name, fig in result.figures.items():
                fig.savefig(tmp / f"{name}.png", dpi=110)
                plt.close(fig)
                figures.append((name, f"{name}.png"))
                written.append(f"{name}.png")
            for name, dataset in result.data.items():
                save(dataset, tmp / f"{name}.nc")
                written.append(f"{name}.nc")
        entries += [Entry(f"validation.{k}", k.replace("_", " "), "", v) for k, v in validation.items()]
        results = json.dumps([e.to_dict() for e in entries], indent=2, allow_nan=False)  # valid JSON only
        (tmp / "results.json").write_text(results + "\n")
        timings = [(title, seconds) for title, _, seconds in done]
        (tmp / "report.html").write_text(_html(entries, figures, timings))
        folder.commit(tmp, [*written, *FIXED_OUTPUTS])
    finally:
        folder.discard(tmp)
    return folder.path / "report.html"
    return out / "report.html"


def _fmt(value: float | None) -> str:
    if value is None:
        return "&ndash;"
    return f"{value:.6g}"


def _html(entries: list[Entry], figures: list[tuple[str, str]], timings: list[tuple[str, float]]) -> str:
    rows = []
    for e in entries:
        rel = e.rel_diff
        if e.paper is None:
            diff, cls = "&ndash;", ""
        elif e.unit.startswith("%"):  # percentages compare in points, not in percent of a percent
            points = e.computed - e.paper
            diff, cls = f"{points:+.3f} pt", "ok" if abs(points) <= 0.1 else "off"
        else:
            diff, cls = f"{100 * (rel or 0.0):+.3f} %", "ok" if abs(rel or 0.0) <= 5e-3 else "off"
        rows.append(
            f"<tr class='{cls}'><td><code>{html.escape(e.id)}</code></td><td>{html.escape(e.quantity)}</td>"
            f"<td>{html.escape(e.unit)}</td><td>{_fmt(e.paper)}</td><td>{_fmt(e.computed)}</td>"
            f"<td>{diff}</td><td>{html.escape(e.note)}</td></tr>"
        )
    errata = "".join(
        f"<li><b>{html.escape(x.where)}</b><br>printed: <code>{html.escape(x.printed)}</code><br>"
        f"corrected: <code>{html.escape(x.corrected)}</code><br>{html.escape(x.evidence)}</li>"
        for x in ERRATA
    )
    figs = "".join(
        f"<figure><img src='{src}' alt='{name}'><figcaption>{html.escape(name)}</figcaption></figure>"
        for name, src in figures
    )
    times = "".join(f"<li>{html.escape(t)}: {s:.2f} s</li>" for t, s in timings)
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>rr4rr_pin reproduction</title>
<style>
body {{ font-family: sans-serif; max-width: 1200px; margin: auto; padding: 1em; }}
table {{ border-collapse: collapse; font-size: 0.9em; }}
td, th {{ border: 1px solid #ccc; padding: 3px 6px; }}
tr.ok td:nth-child(6) {{ background: #dfd; }} tr.off td:nth-child(6) {{ background: #fdd; }}
figure {{ display: inline-block; margin: 0.5em; }} img {{ max-width: 560px; }}
</style></head><body>
<h1>Reproduction of Bruzzone, Verotti, Fanghella: natural motion of the RR-4R-R</h1>
<p>rr4rr_pin {html.escape(__version__)}. Every number below is computed by the package;
the paper's printed value stands beside it. Green: within 0.5 % (0.1 point for percentages); red: further,
with the reason in the note or the errata.</p>
<h2>Results</h2>
<table><tr><th>id</th><th>quantity</th><th>unit</th><th>paper</th><th>computed</th><th>difference</th>
<th>note</th></tr>{"".join(rows)}</table>
<h2>Figures</h2>{figs}
<h2>Errata</h2><ol>{errata}</ol>
<h2>Run time</h2><ul>{times}</ul>
</body></html>
"""
