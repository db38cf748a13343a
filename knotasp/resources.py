"""Package data: the ASP encodings and the bundled knot files.

Both are shipped inside the wheel (``knotasp.encodings``, ``knotasp.knots``) and
read with :mod:`importlib.resources`, so an installed knotasp works outside the
checkout.  Running from a source tree without installing falls back to the
top-level ``encodings/`` and ``knots/`` folders.
"""

from __future__ import annotations

import importlib.resources as ir
from pathlib import Path

from .errors import KnotaspInputError

_ROOT = Path(__file__).resolve().parent.parent  # the checkout, above knotasp/


def _folder(package: str, fallback: str):
    try:
        return ir.files(package)
    except ModuleNotFoundError:
        return _ROOT / fallback


def encodings_dir():
    """The folder of built-in ``.lp`` files (a Traversable)."""
    return _folder("knotasp.encodings", "encodings")


def encodings_location() -> str:
    """Where the built-in encodings are read from, as a path a user can open: the
    checkout's ``encodings/`` in an editable install (``pip install -e``), where an
    edit takes effect at once, or the copy inside an installed wheel."""
    d = encodings_dir()
    paths = getattr(d, "_paths", None)  # a namespace package's MultiplexedPath
    return str(paths[0] if paths else d)


def knots_dir():
    """The folder of bundled knot files (a Traversable)."""
    return _folder("knotasp.knots", "knots")


def encoding_text(name: str) -> str:
    """Text of the built-in encoding ``name`` (e.g. ``"state.lp"``, ``"ops/ravel_i.lp"``)."""
    folder = encodings_dir()
    for part in name.split("/"):
        folder = folder / part
    return folder.read_text(encoding="utf-8")


def bundled_knots() -> list[str]:
    """Names (file stems) of the bundled knot files, sorted."""
    return sorted(p.name[:-5] for p in knots_dir().iterdir() if p.name.endswith(".yaml"))


def resolve_knot_file(arg: str) -> tuple[str, str]:
    """Find a knot file: an existing path, else, for a bare name (``overhand`` or
    ``overhand.yaml``, no directory), a bundled knot.  A path that does not exist is
    not looked up among the bundled knots.  Returns ``(display name, text)``."""
    p = Path(arg)
    if p.is_dir():
        raise KnotaspInputError("is a directory, expected a knot file (.yaml)",
                                kind="missing-file", source=arg)
    if p.is_file():
        try:
            return str(p), p.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as e:
            raise KnotaspInputError(f"cannot read knot file: {e}", kind="missing-file",
                                    source=arg) from None
    stem = p.name[:-5] if p.name.endswith(".yaml") else p.name
    bare = len(p.parts) == 1 and "/" not in arg and "\\" not in arg
    if bare and stem in bundled_knots():
        return f"{stem}.yaml", (knots_dir() / f"{stem}.yaml").read_text(encoding="utf-8")
    if not bare:
        hint = (f" (the bundled knot of that name is given by its bare name: {stem})"
                if stem in bundled_knots() else "")
        raise KnotaspInputError(f"no such knot file{hint}", kind="missing-file",
                                source=arg)
    raise KnotaspInputError(
        f"no such knot file, and no bundled knot of that name "
        f"(bundled: {', '.join(bundled_knots())})", kind="missing-file", source=arg)
