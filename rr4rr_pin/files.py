"""Safe writing of outputs: replace only regular files, follow the umask, never leave half a file.

Every file the package writes (CSV, NetCDF, HTML, the report) goes through
:func:`write_atomic`: the content is written to a hidden temporary file beside
the target, which then replaces the target in one rename. The target must be
absent or a regular file: a device (``/dev/null``, ``/dev/full``), a folder, a
symlink or a pipe is refused before anything is computed (:func:`check_target`).
A new file gets the permissions of the umask (as ``open()`` gives), an
overwritten file keeps its own.
"""

from __future__ import annotations

import os
import secrets
import stat
from collections.abc import Callable
from pathlib import Path
from typing import Any

from .errors import OutputError

TEMP_PREFIX = ".rr4rr-tmp-"


def _describe(mode: int) -> str:
    kinds = (
        (stat.S_ISDIR, "a folder"),
        (stat.S_ISLNK, "a symbolic link"),
        (stat.S_ISCHR, "a character device"),
        (stat.S_ISBLK, "a block device"),
        (stat.S_ISFIFO, "a named pipe"),
        (stat.S_ISSOCK, "a socket"),
    )
    default = "a file" if stat.S_ISREG(mode) else "not a regular file"
    return next((text for test, text in kinds if test(mode)), default)


def check_target(path: str | Path, what: str = "output") -> Path:
    """Check that ``path`` can be written: absent or a regular file, in a writable folder.

    Args:
        path: the file to write [path].
        what: how to name it in an error (e.g. ``"--csv"``).

    Returns:
        The absolute path (its folder resolved, the file name kept).

    Raises:
        OutputError: the target exists and is not a regular file (or is a
            symlink), or its folder is missing or not writable.
    """
    given = Path(path)
    if given.name in ("", ".", ".."):
        raise OutputError(f"{what} {str(path)!r} must name a file, not a folder")
    folder = given.absolute().parent.resolve()
    target = folder / given.name
    try:
        mode = os.lstat(target).st_mode
    except FileNotFoundError:
        mode = None
    except OSError as err:
        raise OutputError(f"{what} {str(path)!r}: cannot inspect it: {err.strerror}") from None
    if mode is not None and not stat.S_ISREG(mode):
        raise OutputError(f"{what} {str(path)!r} is {_describe(mode)}; only a regular file is replaced")
    if not folder.is_dir():
        raise OutputError(f"{what} {str(path)!r}: folder {str(folder)!r} does not exist")
    if not os.access(folder, os.W_OK | os.X_OK):
        raise OutputError(f"{what} {str(path)!r}: folder {str(folder)!r} is not writable")
    return target


def check_inputs(path: str | Path | None, what: str, *inputs: str | Path | None) -> Path | None:
    """:func:`check_target`, and refuse an output that is one of the command's inputs.

    Args:
        path: the output [path], or ``None`` (nothing to check).
        what: how to name it in an error (``"--csv"``).
        inputs: the files the command reads (``None`` for an option not given).

    Raises:
        OutputError: see :func:`check_target`; or ``path`` is the same file as an input (it would be
            replaced by the output: never).
    """
    if path is None:
        return None
    target = check_target(path, what)
    for source in inputs:
        if source is None or not os.path.exists(source) or not os.path.lexists(target):
            continue
        if os.path.samefile(source, target):
            raise OutputError(
                f"{what} {str(path)!r} is an input of this command ({str(source)!r}): not replaced"
            )
    return target


def _umask() -> int:
    old = os.umask(0o022)
    os.umask(old)
    return old


def new_file_mode(existing: Path | None = None) -> int:
    """Permission bits of a file written to ``existing``: its own if it is a file, else the umask's."""
    if existing is not None:
        try:
            st = os.lstat(existing)
        except FileNotFoundError:
            pass
        else:
            if stat.S_ISREG(st.st_mode):
                return stat.S_IMODE(st.st_mode)
    return 0o666 & ~_umask()


def temp_path(folder: Path, name: str) -> Path:
    """A fresh hidden name in ``folder`` for a temporary copy of ``name`` (created empty, umask mode)."""
    while True:
        candidate = folder / f"{TEMP_PREFIX}{secrets.token_hex(4)}-{name}"
        try:
            fd = os.open(candidate, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)
        except FileExistsError:  # pragma: no cover - 32 random bits
            continue
        os.close(fd)
        return candidate


def write_atomic(path: str | Path, write: Callable[[Path], Any], what: str = "output") -> Path:
    """Write ``path`` through ``write(temporary_path)`` and one rename; return the absolute path.

    Args:
        path: the target [path], absent or a regular file.
        write: writes the content to the path it is given.
        what: how to name the target in an error.

    Raises:
        OutputError: the target may not be replaced (see :func:`check_target`).
    """
    target = check_target(path, what)
    mode = new_file_mode(target)
    tmp = temp_path(target.parent, target.name)
    try:
        write(tmp)
        os.chmod(tmp, mode)
        check_target(target, what)  # still a regular file (or absent) right before the rename
        os.replace(tmp, target)
    finally:
        if os.path.lexists(tmp):
            os.remove(tmp)
    return target


def write_text(path: str | Path, text: str, what: str = "output") -> Path:
    """Write ``text`` (UTF-8) to ``path`` with :func:`write_atomic`."""
    return write_atomic(path, lambda p: p.write_text(text, encoding="utf-8"), what)


def make_folder(path: Path) -> None:
    """Create a folder (and its parents) with the umask's permissions (not ``mkdtemp``'s 0700)."""
    path.mkdir(parents=True, exist_ok=True)


#: The marker of a folder the package wrote: the names of the files it owns there.
MANIFEST = ".rr4rr-manifest.json"


class OutputFolder:
    """A folder of outputs that holds only what the package wrote, listed in its manifest.

    Made before any computation, it refuses a path that is a file, a folder
    that is not writable, and a non-empty folder without the manifest (a
    folder the package did not write). :meth:`commit` then moves the new
    files in, replacing only files the manifest lists, and removes the
    package's stale files; everything else in the folder is left alone.

    Args:
        path: the folder [path]; created by :meth:`staging` if missing.
        what: how to name it in an error (e.g. ``"--out"``).

    Raises:
        OutputError: the folder may not be written.
    """

    def __init__(self, path: str | Path, what: str = "output folder"):
        self.what = what
        self.path = Path(path).absolute()
        self.owned: set[str] = set()
        self._created = False
        if os.path.lexists(self.path):
            if not self.path.is_dir():
                mode = os.lstat(self.path).st_mode
                raise OutputError(f"{what} {str(path)!r} is {_describe(mode)}, not a folder")
            self.path = self.path.resolve()
            entries = [e for e in os.listdir(self.path) if not e.startswith(TEMP_PREFIX)]
            if MANIFEST in entries:
                self.owned = self._read_manifest()
            elif entries:
                raise OutputError(
                    f"{what} {str(path)!r} is a non-empty folder that rr4rr did not write (no {MANIFEST}); "
                    "give an empty or a new folder"
                )
            writable = self.path
        else:
            writable = self.path.parent
            while not os.path.lexists(writable):
                writable = writable.parent
            if not writable.is_dir():
                raise OutputError(f"{what} {str(path)!r}: {str(writable)!r} is a file, not a folder")
        if not os.access(writable, os.W_OK | os.X_OK):
            raise OutputError(f"{what} {str(path)!r}: {str(writable)!r} is not writable")

    def _read_manifest(self) -> set[str]:
        import json

        try:
            data = json.loads((self.path / MANIFEST).read_text(encoding="utf-8"))
        except (OSError, ValueError) as err:
            raise OutputError(f"{self.what} {str(self.path)!r}: unreadable {MANIFEST}: {err}") from None
        files = data.get("files") if isinstance(data, dict) else None
        if (
            not isinstance(data, dict)
            or data.get("written_by") != "rr4rr_pin"
            or not isinstance(files, list)
            or not all(isinstance(f, str) and _plain_name(f) for f in files)
        ):
            raise OutputError(f"{self.what} {str(self.path)!r}: {MANIFEST} was not written by rr4rr_pin")
        return set(files)

    def check_names(self, names: list[str]) -> None:
        """Refuse names that would replace a file the package does not own (or anything not a file)."""
        for name in names:
            if not _plain_name(name):
                raise OutputError(f"{self.what}: {name!r} is not a plain file name")
            target = self.path / name
            if not os.path.lexists(target):
                continue
            mode = os.lstat(target).st_mode
            if not stat.S_ISREG(mode):
                where = f"{self.what} {str(self.path)!r}"
                raise OutputError(f"{where}: {name} is {_describe(mode)}; not replaced")
            if name not in self.owned:
                raise OutputError(
                    f"{self.what} {str(self.path)!r}: {name} was not written by rr4rr (not in {MANIFEST}); "
                    "not replaced"
                )

    def staging(self) -> Path:
        """Create the folder if needed and a hidden staging folder inside it (removed by :meth:`discard`)."""
        self._created = not os.path.lexists(self.path)
        make_folder(self.path)
        while True:
            tmp = self.path / f"{TEMP_PREFIX}{secrets.token_hex(4)}"
            try:
                tmp.mkdir()  # mode 0777 & ~umask
            except FileExistsError:  # pragma: no cover - 32 random bits
                continue
            return tmp

    def commit(self, staged: Path, names: list[str]) -> None:
        """Move ``names`` from ``staged`` into the folder, update the manifest, drop stale owned files."""
        import json

        self.check_names(names)

        def manifest(files: set[str]) -> str:
            from . import __version__

            body = {"written_by": "rr4rr_pin", "version": __version__, "files": sorted(files)}
            return json.dumps(body, indent=2) + "\n"

        write_text(self.path / MANIFEST, manifest(self.owned | set(names)), self.what)
        for name in names:
            target = self.path / name
            os.chmod(staged / name, new_file_mode(target))
            os.replace(staged / name, target)
        for stale in sorted(self.owned - set(names)):
            target = self.path / stale
            if os.path.lexists(target) and stat.S_ISREG(os.lstat(target).st_mode):
                os.remove(target)
        self.owned = set(names)
        write_text(self.path / MANIFEST, manifest(self.owned), self.what)

    def discard(self, staged: Path) -> None:
        """Remove a staging folder (only what the package put there), and the folder if new and empty."""
        if staged.is_dir():
            for entry in os.listdir(staged):
                os.remove(staged / entry)
            staged.rmdir()
        if self._created and not os.listdir(self.path):
            self.path.rmdir()


def _plain_name(name: str) -> bool:
    special = not name or name.startswith(".") or name == MANIFEST
    return not special and "/" not in name and "\\" not in name
