"""Execute every notebook in place, so that it is stored with its outputs and reads without running.

Run after editing a notebook: ``python notebooks/execute.py`` (tests/test_notebooks.py runs them too).
"""

import sys
import time
from pathlib import Path

import nbformat
from nbclient import NotebookClient

HERE = Path(__file__).resolve().parent


def execute(path: Path) -> float:
    """Run ``path`` from a clean kernel and save it with its outputs; return the seconds it took."""
    book = nbformat.read(path, as_version=4)
    t0 = time.perf_counter()
    client = NotebookClient(book, timeout=120, kernel_name="python3", resources={"metadata": {"path": str(HERE)}})
    client.execute()
    seconds = time.perf_counter() - t0
    for cell in book.cells:  # tqdm's notice that ipywidgets is missing is not part of the lesson
        if cell.cell_type == "code":
            cell.outputs = [o for o in cell.outputs if "TqdmWarning" not in o.get("text", "")]
    nbformat.write(book, path)
    return seconds


if __name__ == "__main__":
    for notebook in sorted(HERE.glob("*.ipynb")) if len(sys.argv) < 2 else map(Path, sys.argv[1:]):
        print(f"{notebook.name}: {execute(notebook):.1f} s")
