"""ruff (lint and format) and mypy, as part of the test command."""

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def run(*args):
    return subprocess.run(
        [sys.executable, "-m", *args], cwd=ROOT, capture_output=True, text=True, timeout=300
    )


def test_ruff_lint_and_format():
    lint = run("ruff", "check", "rr4rr_pin", "rr4rr_cli.py", "tests", "benchmarks")
    assert lint.returncode == 0, lint.stdout
    fmt = run("ruff", "format", "--check", "rr4rr_pin", "rr4rr_cli.py", "tests", "benchmarks")
    assert fmt.returncode == 0, fmt.stdout


def test_mypy():
    result = run("mypy")
    assert result.returncode == 0, result.stdout
