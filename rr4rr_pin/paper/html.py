"""The HTML page of a :class:`~rr4rr_pin.paper.report.Report`: presentation only."""

from __future__ import annotations

import html
from typing import TYPE_CHECKING

from .errata import ERRATA
from .results import POINTS_TOLERANCE, RELATIVE_TOLERANCE, Entry, Table, summary

if TYPE_CHECKING:
    from .report import Report, Section

_STYLE = """
body { font-family: sans-serif; max-width: 1100px; margin: auto; padding: 1em; line-height: 1.4; }
table { border-collapse: collapse; font-size: 0.88em; margin: 0.5em 0 1em; }
td, th { border: 1px solid #ccc; padding: 3px 6px; vertical-align: top; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
tr.ok td.status { background: #dfd; } tr.explained td.status { background: #fec; }
tr.investigated td.status { background: #fde7c8; }
tr.unexplained td.status { background: #fdd; font-weight: bold; }
figure { margin: 1em 0 2em; } figure img { width: 100%; height: auto; border: 1px solid #eee; }
figcaption { font-size: 0.9em; color: #333; } .summary td { font-size: 1.1em; }
"""


def _fmt(value: float | None) -> str:
    if value is None:
        return "&ndash;"
    if value != 0 and (abs(value) >= 1e6 or abs(value) < 1e-3):
        return f"{value:.3e}"
    return f"{value:.6g}"


def _row(e: Entry, compare: bool) -> str:
    cells = [
        f"<td><code>{html.escape(e.id)}</code></td>",
        f"<td>{html.escape(e.quantity)}</td>",
        f"<td>{html.escape(e.unit)}</td>",
        f"<td class='num'>{_fmt(e.paper)}</td>",
        f"<td class='num'>{_fmt(e.computed)}</td>",
    ]
    if compare:
        diff = "&ndash;" if e.diff is None else f"{e.diff:+.4g}"
        tol = "&ndash;" if e.tolerance is None else f"&plusmn;{e.tolerance:.3g}"
        status = {"reference": "&ndash;"}.get(e.status, e.status)
        cells += [f"<td class='num'>{diff}</td>", f"<td class='num'>{tol}</td>"]
        cells.append(f"<td class='status'>{status}</td>")
        cells.append(f"<td>{html.escape(e.note)}</td>")
    return f"<tr class='{e.status}'>{''.join(cells)}</tr>"


def _table(entries: list[Entry], compare: bool) -> str:
    if not entries:
        return ""
    paper = "paper" if compare else "paper's robot (reference)"
    head = f"<th>id</th><th>quantity</th><th>unit</th><th>{paper}</th><th>computed</th>"
    if compare:
        head += "<th>difference</th><th>tolerance</th><th>status</th><th>reason</th>"
    rows = "".join(_row(e, compare) for e in entries)
    return f"<table><tr>{head}</tr>{rows}</table>"


def _cell(value: object) -> str:
    if isinstance(value, bool) or value is None:
        return f"<td>{html.escape(str(value))}</td>"
    if isinstance(value, int | float):
        return f"<td class='num'>{_fmt(float(value)) if value == value else '&ndash;'}</td>"
    if isinstance(value, list | tuple):
        return f"<td>{html.escape(', '.join(str(v) for v in value)) or '&ndash;'}</td>"
    return f"<td>{html.escape(str(value))}</td>"


def _unit(unit: str) -> str:
    return "" if unit == "-" else f" [{html.escape(unit)}]"


def _tables(tables: dict[str, Table]) -> str:
    """Each table of a section: its title, its columns with their units, its note."""
    out = []
    for name, t in tables.items():
        head = "".join(f"<th>{html.escape(h)}{_unit(t.units.get(k, '-'))}</th>" for k, h in t.columns)
        rows = "".join("<tr>" + "".join(_cell(row.get(k)) for k, _ in t.columns) + "</tr>" for row in t.rows)
        out.append(
            f"<h3 id='{html.escape(name)}'>{html.escape(t.title)} (<code>{html.escape(name)}</code>)</h3>"
            f"<p>{html.escape(t.note)}</p><table><tr>{head}</tr>{rows}</table>"
        )
    return "".join(out)


def _figures(section: Section) -> str:
    return "".join(
        f"<figure id='{html.escape(name)}'><img src='{html.escape(src)}' alt='{html.escape(name)}'>"
        f"<figcaption><b>{html.escape(name)}</b>. {html.escape(text)}</figcaption></figure>"
        for name, src, text in section.figures
    )


def _summary(report: Report) -> str:
    counts = summary(report.entries)
    if not report.paper_robot:
        return (
            f"<p>{len(report.entries)} values computed for this robot. The paper's printed values, which "
            "belong to the paper's robot, are shown beside them for reference only: nothing is compared.</p>"
        )
    labels = [
        ("compared", "printed values compared"),
        ("ok", "within tolerance"),
        ("explained", "outside tolerance, explained (note or errata)"),
        ("investigated", "outside tolerance, investigated (a computed account, no single cause)"),
        ("unexplained", "outside tolerance, unexplained"),
    ]
    rows = "".join(f"<tr><td>{text}</td><td class='num'>{counts[key]}</td></tr>" for key, text in labels)
    open_items = "".join(
        f"<li><code>{html.escape(e.id)}</code>: paper {_fmt(e.paper)}, computed {_fmt(e.computed)} "
        f"{html.escape(e.unit)}. {html.escape(e.note or 'no reason recorded')}</li>"
        for e in report.entries
        if e.status == "unexplained"
    )
    listed = f"<p>Unexplained differences:</p><ul>{open_items}</ul>" if open_items else ""
    return (
        f"<table class='summary'>{rows}</table>{listed}"
        f"<p>Tolerance: {POINTS_TOLERANCE:g} point for percentages, "
        f"{100 * RELATIVE_TOLERANCE:g} % of the printed value otherwise "
        "(<code>rr4rr_pin.paper.results.tolerance</code>). Every value outside it carries its reason "
        "(an unexplained one says what was checked); the errata below give the evidence.</p>"
    )


def _parameters(report: Report) -> str:
    rows = "".join(
        f"<tr><td><code>{html.escape(k)}</code></td><td class='num'>{html.escape(str(v))}</td></tr>"
        for k, v in report.params.to_dict().items()
    )
    return f"<table><tr><th>RobotParams field (SI units, angles in rad)</th><th>value</th></tr>{rows}</table>"


def render(report: Report) -> str:
    """The self-contained page (figures by relative path) of ``report``."""
    compare = report.paper_robot
    toc, body = [], []
    for i, s in enumerate(report.all_sections, 1):
        toc.append(f"<li><a href='#s{i}'>{html.escape(s.title)}</a></li>")
        body.append(
            f"<h2 id='s{i}'>{i}. {html.escape(s.title)}</h2>{_table(s.entries, compare)}"
            f"{_tables(s.tables)}{_figures(s)}"
        )
    errata = "".join(
        f"<li><b>{html.escape(x.where)}</b><br>printed: <code>{html.escape(x.printed)}</code><br>"
        f"corrected: <code>{html.escape(x.corrected)}</code><br>{html.escape(x.evidence)}</li>"
        for x in ERRATA
    )
    times = "".join(f"<li>{html.escape(s.title)}: {s.seconds:.2f} s</li>" for s in report.all_sections)
    intro = (
        "Every number is computed by the package; the paper's printed value stands beside it."
        if compare
        else "A report about this robot, computed by the package with the paper's studies."
    )
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{html.escape(report.title)}</title>
<style>{_STYLE}</style></head><body>
<h1>{html.escape(report.title)}</h1>
<p>rr4rr_pin {html.escape(report.version)}, {html.escape(report.date)}. {intro}</p>
<h2>Summary</h2>{_summary(report)}
<ol>{"".join(toc)}<li><a href='#params'>Parameters</a></li><li><a href='#errata'>Errata</a></li></ol>
{"".join(body)}
<h2 id='params'>Parameters</h2>{_parameters(report)}
<h2 id='errata'>Errata of the paper</h2><ol>{errata}</ol>
<h2>Run time</h2><ul>{times}</ul>
</body></html>
"""
