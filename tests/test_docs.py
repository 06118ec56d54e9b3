"""The API reference site builds from the docstrings with warnings as errors, and covers every module."""

import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def test_every_module_has_a_reference_page():
    pages = "".join(p.read_text() for p in (ROOT / "docs" / "api").glob("*.md"))
    documented = set(re.findall(r"^::: (rr4rr_pin[\w.]*)$", pages, re.M))
    modules = {
        "rr4rr_pin." + ".".join(p.relative_to(ROOT / "rr4rr_pin").with_suffix("").parts)
        for p in (ROOT / "rr4rr_pin").rglob("*.py")
        if p.name != "__init__.py" and p.name != "__main__.py"
    }
    assert modules - documented == set(), "add them to docs/api/*.md"


def test_the_api_index_lists_every_subpackage():
    index = (ROOT / "docs" / "api" / "index.md").read_text()
    subpackages = {p.parent.name for p in (ROOT / "rr4rr_pin").glob("*/__init__.py")} - {"examples"}
    missing = {name for name in subpackages if f"[`{name}`]({name}.md)" not in index}
    assert missing == set(), "add them to docs/api/index.md"


def test_mkdocs_builds_strict(tmp_path):
    run = subprocess.run(
        [sys.executable, "-m", "mkdocs", "build", "--strict", "--site-dir", str(tmp_path / "site")],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert run.returncode == 0, run.stderr[-3000:]
    page = (tmp_path / "site" / "api" / "tasks" / "index.html").read_text()
    assert "Integral Control Effort of Eq. (48)" in page  # the docstrings are rendered, not just the titles
