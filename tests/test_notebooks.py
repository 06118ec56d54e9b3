"""The notebooks: one per question, narrative between the cells, stored executed, and they run."""

from pathlib import Path

import nbformat
import pytest
from nbclient import NotebookClient

NOTEBOOKS = sorted((Path(__file__).resolve().parent.parent / "notebooks").glob("*.ipynb"))
#: The questions a user asks, one notebook each, and the kind of output each must show.
QUESTIONS = {
    "reproduce_a_figure": "image/png",
    "bring_your_robot": "text",
    "pick_a_spring": "image/png",
    "read_a_design_map": "image/png",
    "view_the_robot": "text/html",
    "size_the_motors": "image/png",
    "optimize_a_spring": "image/png",
    "design_a_chain_spring": "image/png",
}


def _kinds(cell):
    kinds = set()
    for out in cell.outputs:
        if out.output_type == "stream":
            kinds.add("text")
        kinds |= set(out.get("data", {}))
    return kinds


def test_one_notebook_per_question():
    assert [p.stem.split("_", 1)[1] for p in NOTEBOOKS] == list(QUESTIONS)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_notebook_is_stored_executed_with_narrative(path):
    """Every code cell follows a markdown cell, and is stored run in order, with outputs and no error."""
    nb = nbformat.read(path, as_version=4)
    code = [i for i, c in enumerate(nb.cells) if c.cell_type == "code"]
    assert nb.cells[0].cell_type == "markdown" and nb.cells[0].source.startswith("# ")
    for i in code:
        assert nb.cells[i - 1].cell_type == "markdown", f"{path.name}: cell {i} has no explanation before it"
    counts = [nb.cells[i].execution_count for i in code]
    assert counts == list(range(1, len(code) + 1)), f"run python notebooks/execute.py {path.name}"
    kinds = set().union(*(_kinds(nb.cells[i]) for i in code))
    assert QUESTIONS[path.stem.split("_", 1)[1]] in kinds, path.name
    assert all(o.output_type != "error" for i in code for o in nb.cells[i].outputs)
    words = sum(len(c.source.split()) for c in nb.cells if c.cell_type == "markdown")
    assert words > 120, f"{path.name}: {words} words of narrative"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_notebook_runs(path, tmp_path):
    nb = nbformat.read(path, as_version=4)
    NotebookClient(
        nb, timeout=120, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}}
    ).execute()
    expected = QUESTIONS[path.stem.split("_", 1)[1]]
    assert any(expected in _kinds(c) for c in nb.cells if c.cell_type == "code"), (
        f"{path.name}: no {expected}"
    )
