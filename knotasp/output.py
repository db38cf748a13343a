"""Writing what a command produces: paths checked before the work, files complete or absent.

An output path is checked before a command starts its work (:func:`check_writable`),
so a long solve does not end in "no such directory".  Every file is written to a
temporary file in the same directory and renamed over the target only once it is
complete (:func:`atomic_write`), so a full disk, an error or Ctrl-C part-way leaves
the file that was there before, never a truncated one (the convention of matplotlib
and Graphviz, to replace an existing output, is kept: with a complete file).
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from pathlib import Path

from .errors import KnotaspInputError


def _target(path) -> Path:
    """The file that writing ``path`` writes: a symbolic link's target."""
    return Path(os.path.realpath(path)) if Path(path).is_symlink() else Path(path)


def check_writable(path: str, option: str = "-o") -> Path:
    """``path`` as a :class:`Path`, if a file can be written there; else bad input
    naming the option and what is wrong (no such directory, a directory, a device or
    pipe, no permission, a directory where no file can be made).  A symbolic link is
    written through: its target is checked."""
    p = _target(path)
    parent = p.parent if str(p.parent) else Path(".")
    if p.exists() and not p.is_file() and not p.is_dir():
        raise KnotaspInputError(f"{option} {path}: is a device or pipe, expected a file to "
                                "write", kind="unwritable-output", token=path)
    if p.is_dir():
        raise KnotaspInputError(f"{option} {path}: is a directory, expected a file to write",
                                kind="unwritable-output", token=path)
    if not parent.is_dir():
        raise KnotaspInputError(f"{option} {path}: no such directory: {parent}",
                                kind="unwritable-output", token=path)
    if not os.access(parent, os.W_OK | os.X_OK):
        raise KnotaspInputError(f"{option} {path}: the directory {parent} is not writable",
                                kind="unwritable-output", token=path)
    if p.exists() and not os.access(p, os.W_OK):
        raise KnotaspInputError(f"{option} {path}: the file is not writable",
                                kind="unwritable-output", token=path)
    try:  # as atomic_write will: a file made beside it (/proc allows no new file)
        fd, probe = tempfile.mkstemp(prefix=f".{p.name}.", suffix=".part", dir=parent)
        os.close(fd)
        os.unlink(probe)
    except OSError as e:
        raise KnotaspInputError(f"{option} {path}: no file can be written in {parent} "
                                f"({e.strerror or e})", kind="unwritable-output",
                                token=path) from None
    return p


@contextlib.contextmanager
def atomic_write(path: str | os.PathLike, binary: bool = False):
    """A file object to write ``path`` with: it is a temporary file beside ``path``,
    renamed to ``path`` when the block ends normally, and removed when it does not.
    The new file has the permissions a plain ``open`` would give it.  A symbolic link
    is written through (its target replaced, the link kept)."""
    p = _target(path)
    fd, tmp = tempfile.mkstemp(prefix=f".{p.name}.", suffix=".part", dir=p.parent or ".")
    try:
        with os.fdopen(fd, "wb" if binary else "w", **({} if binary else
                                                       {"encoding": "utf-8"})) as f:
            yield f
            f.flush()
            os.fsync(f.fileno())
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, p)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise
