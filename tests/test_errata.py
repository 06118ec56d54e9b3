import re
from pathlib import Path

from rr4rr_pin.paper.errata import ERRATA, markdown

ROOT = Path(__file__).resolve().parent.parent


def test_docs_errata_is_generated_from_the_package():
    assert (ROOT / "docs" / "errata.md").read_text() == markdown(), (
        "stale: run python -m rr4rr_pin.paper.errata > docs/errata.md"
    )


def test_the_regeneration_command_the_page_states_works():
    import subprocess
    import sys

    page = (ROOT / "docs" / "errata.md").read_text()
    command = re.search(r"`python -m ([\w.]+) > docs/errata.md`", page)
    assert command, "docs/errata.md must say how to regenerate it"
    run = subprocess.run([sys.executable, "-m", command.group(1)], capture_output=True, text=True, cwd=ROOT)
    assert run.returncode == 0, run.stderr
    assert run.stdout == page  # the command it states writes exactly this page


def test_every_erratum_names_an_existing_test():
    for e in ERRATA:
        path, name = e.test.split("::")
        source = (ROOT / path).read_text()
        assert re.search(rf"^def {re.escape(name)}\(", source, re.M), e.test
