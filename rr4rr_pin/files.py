"""Safe writing of outputs: replace only regular files, follow the umask, never leave half a file.

Every file the package writes (CSV, NetCDF, HTML, the report) goes through
:func:`write_atomic`: the content is written to a hidden temporary file beside
the target, which then replaces the target in one rename. The target must be
absent or a regular file: a device (``/dev/null``, ``/dev/full``), a folder, a
symlink or a pipe is refused before anything is computed (:func:`check_target`).
A new file gets the permissions of the umask (as ``open()`` gives), an
overwritten file keeps its own.

A command writes its file through :func:`staged`: the temporary replaces the
target only once the command has printed its result, so a run that exits with
an error (a full or closed stdout included) leaves no new output. A folder of
outputs (:class:`OutputFolder`) lists each file the package wrote there with
its SHA-256 and size, and replaces or removes a listed file only while it
still has that content.
"""

from __future__ import annotations

import hashlib
import os
import re
import secrets
import stat
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from .checks import path as file_path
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
    given = file_path(path, what)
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


@contextmanager
def staged(path: str | Path, what: str = "output") -> Iterator[Path]:
    """A temporary file beside ``path`` that replaces it, in one rename, when the block succeeds.

    The block writes the temporary (created empty, hidden). When the block ends
    without an exception, the temporary gets the target's permissions
    (:func:`new_file_mode`) and replaces the target; when it raises (an error,
    Ctrl-C, a full stdout), the temporary is removed and the target is left as
    it was. A command prints and flushes its result inside the block, so its
    file appears only if that succeeded::

        with staged(args.out, "--out") as tmp:
            save(ds, tmp)
            emit(args, data, lines)  # prints and flushes: a full stdout raises here

    Args:
        path: the target [path], absent or a regular file.
        what: how to name the target in an error (e.g. ``"--csv"``).

    Yields:
        The temporary [path], in the target's folder.

    Raises:
        OutputError: the target may not be replaced (see :func:`check_target`), checked on
            entry and again right before the rename.
    """
    target = check_target(path, what)
    mode = new_file_mode(target)
    tmp = temp_path(target.parent, target.name)
    try:
        yield tmp
        os.chmod(tmp, mode)
        check_target(target, what)  # still a regular file (or absent) right before the rename
        os.replace(tmp, target)
    finally:
        if os.path.lexists(tmp):
            os.remove(tmp)


def write_atomic(path: str | Path, write: Callable[[Path], Any], what: str = "output") -> Path:
    """Write ``path`` through ``write(temporary_path)`` and one rename (:func:`staged`); return its path.

    Args:
        path: the target [path], absent or a regular file.
        write: writes the content to the path it is given.
        what: how to name the target in an error.

    Raises:
        OutputError: the target may not be replaced (see :func:`check_target`).
    """
    target = check_target(path, what)
    with staged(target, what) as tmp:
        write(tmp)
    return target


def write_text(path: str | Path, text: str, what: str = "output") -> Path:
    """Write ``text`` (UTF-8) to ``path`` with :func:`write_atomic`."""
    return write_atomic(path, lambda p: p.write_text(text, encoding="utf-8"), what)


def make_folder(path: Path) -> None:
    """Create a folder (and its parents) with the umask's permissions (not ``mkdtemp``'s 0700)."""
    path.mkdir(parents=True, exist_ok=True)


#: The marker of a folder the package wrote: the files it owns there, each with its SHA-256 and size.
MANIFEST = ".rr4rr-manifest.json"
#: The manifest's format: 2 records a hash per file; the first (a list of names) cannot be checked.
MANIFEST_FORMAT = 2

#: What the manifest records of a file: ``{"sha256": hex digest, "size": bytes}``.
Record = dict[str, Any]


def file_record(path: str | Path) -> Record:
    """The manifest's record of a regular file: its SHA-256 (hex) and its size [bytes].

    Raises:
        OSError: ``path`` cannot be read, or is not a regular file (a symlink is not followed).
    """
    fd = os.open(path, os.O_RDONLY | getattr(os, "O_NOFOLLOW", 0) | getattr(os, "O_NONBLOCK", 0))
    with open(fd, "rb") as handle:
        if not stat.S_ISREG(os.fstat(handle.fileno()).st_mode):
            raise OSError(f"{str(path)!r} is not a regular file")
        digest = hashlib.sha256()
        size = 0
        for chunk in iter(lambda: handle.read(1 << 20), b""):
            digest.update(chunk)
            size += len(chunk)
    return {"sha256": digest.hexdigest(), "size": size}


def _matches(path: Path, record: Record) -> bool:
    """Whether ``path`` is a regular file with the recorded content (size first, then the hash)."""
    try:
        st = os.lstat(path)
        if not stat.S_ISREG(st.st_mode) or st.st_size != record["size"]:
            return False
        return file_record(path) == record
    except OSError:
        return False


def _valid_record(record: Any) -> bool:
    if not isinstance(record, dict) or set(record) != {"sha256", "size"}:
        return False
    digest, size = record["sha256"], record["size"]
    hexadecimal = isinstance(digest, str) and re.fullmatch("[0-9a-f]{64}", digest) is not None
    return hexadecimal and type(size) is int and size >= 0


class OutputFolder:
    """A folder of outputs that holds only what the package wrote, listed in its manifest.

    Made before any computation, it refuses a path that is a file, a folder
    that is not writable, a non-empty folder without the manifest (a folder
    the package did not write), and a manifest that lists a file whose content
    is not the one recorded there: a file the user changed since, or a
    manifest copied from another folder or forged. :meth:`commit` then moves
    the new files in, replacing only listed files that still have their
    recorded content, and removes the package's stale files (only those that
    still have it); everything else in the folder is left alone.

    The manifest (:data:`MANIFEST`) holds ``{"written_by": "rr4rr_pin",
    "version": ..., "format": 2, "files": {name: {"sha256": ..., "size": ...}}}``.
    The first format (a list of names, no hashes) cannot be checked: a folder
    where any of its files is still present is refused.

    Args:
        path: the folder [path]; created by :meth:`staging` if missing.
        what: how to name it in an error (e.g. ``"--out"``).

    Raises:
        OutputError: the folder may not be written.
    """

    def __init__(self, path: str | Path, what: str = "output folder"):
        self.what = what
        self.path = Path(path).absolute()
        self.owned: dict[str, Record] = {}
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

    @property
    def _where(self) -> str:
        return f"{self.what} {str(self.path)!r}"

    def _read_manifest(self) -> dict[str, Record]:
        """The files of the manifest that are present, each checked against its record."""
        import json

        manifest = self.path / MANIFEST
        mode = os.lstat(manifest).st_mode
        if not stat.S_ISREG(mode):
            raise OutputError(f"{self._where}: {MANIFEST} is {_describe(mode)}, not a file rr4rr wrote")
        try:
            data = json.loads(manifest.read_text(encoding="utf-8"))
        except (OSError, ValueError) as err:
            raise OutputError(f"{self._where}: unreadable {MANIFEST}: {err}") from None
        if isinstance(data, dict) and data.get("written_by") == "rr4rr_pin":
            files = data.get("files")
            if isinstance(files, dict) and data.get("format") == MANIFEST_FORMAT:
                if all(_plain_name(f) and _valid_record(r) for f, r in files.items()):
                    present = {f: r for f, r in sorted(files.items()) if os.path.lexists(self.path / f)}
                    changed = [f for f, r in present.items() if not _matches(self.path / f, r)]
                    if changed:
                        raise OutputError(self._changed(changed))
                    return present
            elif isinstance(files, list) and all(isinstance(f, str) and _plain_name(f) for f in files):
                listed = sorted(f for f in files if os.path.lexists(self.path / f))
                if not listed:
                    return {}  # nothing left to protect: the next commit writes the new format
                them = "it" if len(listed) == 1 else "them"
                raise OutputError(
                    f"{self._where}: {MANIFEST} was written by an earlier rr4rr_pin and lists names only, "
                    f"no content hashes: {', '.join(listed)} cannot be checked, so rr4rr neither replaces "
                    f"nor removes {them}; move {them} away or give another {self.what}"
                )
        raise OutputError(f"{self._where}: {MANIFEST} was not written by rr4rr_pin")

    def _changed(self, names: list[str]) -> str:
        were, them = ("was", "it") if len(names) == 1 else ("were", "them")
        return (
            f"{self._where}: {', '.join(names)} {were} changed since rr4rr wrote {them} (not the content "
            f"recorded in {MANIFEST}); rr4rr neither replaces nor removes {them}: move {them} away or "
            f"give another {self.what}"
        )

    def check_names(self, names: list[str]) -> None:
        """Refuse names that would replace a file the package does not own, or no longer has as it wrote it.

        Raises:
            OutputError: a name that is not a plain file name; a present file that is not a regular
                file, is not in the manifest, or does not have the content recorded there.
        """
        changed = []
        for name in names:
            if not _plain_name(name):
                raise OutputError(f"{self.what}: {name!r} is not a plain file name")
            target = self.path / name
            if not os.path.lexists(target):
                continue
            mode = os.lstat(target).st_mode
            if not stat.S_ISREG(mode):
                raise OutputError(f"{self._where}: {name} is {_describe(mode)}; not replaced")
            if name not in self.owned:
                raise OutputError(
                    f"{self._where}: {name} was not written by rr4rr (not in {MANIFEST}); not replaced"
                )
            if not _matches(target, self.owned[name]):
                changed.append(name)
        if changed:
            raise OutputError(self._changed(changed))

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
        """Move ``names`` from ``staged`` into the folder, record their hashes, drop stale owned files.

        Every file to replace is checked again first (:meth:`check_names`), so nothing is
        moved if one was changed during the run; a stale file is removed only while it
        still has its recorded content (else it is left, and no longer listed).
        """
        import json

        from . import __version__

        self.check_names(names)
        written = {name: file_record(staged / name) for name in names}

        def manifest(files: dict[str, Record]) -> str:
            body = {
                "written_by": "rr4rr_pin",
                "version": __version__,
                "format": MANIFEST_FORMAT,
                "files": dict(sorted(files.items())),
            }
            return json.dumps(body, indent=2) + "\n"

        # while moving, the manifest lists both runs' files: a commit cut short makes the next run
        # refuse a file it did not move yet (its old content), never lose one
        write_text(self.path / MANIFEST, manifest(self.owned | written), self.what)
        for name in names:
            target = self.path / name
            os.chmod(staged / name, new_file_mode(target))
            os.replace(staged / name, target)
        for stale, record in sorted(self.owned.items()):
            target = self.path / stale
            if stale not in written and _matches(target, record):
                os.remove(target)
        self.owned = written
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
