"""The README stays true: its Python example runs and its set-up commands are the CI's."""

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
README = (ROOT / "README.md").read_text()


def test_python_example_runs():
    blocks = re.findall(r"```python\n(.*?)```", README, re.S)
    assert blocks
    namespace: dict = {}
    for block in blocks:  # the blocks build on each other, as a reader runs them
        exec(compile(block, "README.md", "exec"), namespace)


def test_ci_runs_the_readme_test_command():
    commands = re.findall(r"```bash\n(.*?)\n```", README, re.S)
    assert len(commands) == 2, "the README gives exactly two set-up commands"
    main_job, tests = commands
    assert "rr4rr reproduce" in main_job and "pytest" in tests
    assert tests in (ROOT / ".ci" / "run").read_text()


def test_gallery_images_exist():
    images = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", README)
    assert len(images) >= 3
    for image in images:
        assert (ROOT / image).stat().st_size > 10_000, image
