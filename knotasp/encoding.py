"""Which ASP files make up a problem, and turning states into facts.

The built-in encodings live in ``encodings/`` (package data): ``state.lp`` (the
state at step t), ``faces.lp`` (whole faces, for crossing operations), one file per
operation in ``encodings/ops/`` named by its kind (``ravel_*``, ``arrange_*``,
``cross_*``), and ``show.lp``.  Extra files given with ``--encoding`` are loaded
beside them: an operation they define appears in networks and plans under its own
name, with no change to Python.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from .errors import KnotaspInputError
from .resources import encodings_dir
from .state import State

KINDS = ("raveling", "arranging", "crossing")
_PREFIX = {"raveling": "ravel_", "arranging": "arrange_", "crossing": "cross_"}


def parse_kinds(text: str) -> tuple[str, ...]:
    """``"raveling,arranging"`` or ``"all"`` -> a tuple of kinds, checked."""
    parts = [p.strip() for p in text.split(",") if p.strip()]
    if parts == ["all"]:
        return KINDS
    for p in parts:
        if p not in KINDS:
            raise KnotaspInputError(f"unknown operation kind '{p}': expected a comma list of "
                                    f"{', '.join(KINDS)}, or 'all'", kind="usage", token=p)
    if not parts:
        raise KnotaspInputError("--ops needs at least one kind", kind="usage")
    return tuple(k for k in KINDS if k in parts)


@dataclass(frozen=True)
class Encoding:
    """The rule files for a set of operation kinds, plus user extensions."""

    kinds: tuple[str, ...] = ("raveling",)
    extra: tuple[str, ...] = field(default_factory=tuple)

    def texts(self) -> list[tuple[str, str]]:
        """``(name, text)`` of every file to load, in order."""
        base = encodings_dir()
        out = [("state.lp", (base / "state.lp").read_text(encoding="utf-8"))]
        if "crossing" in self.kinds or self.extra:
            out.append(("faces.lp", (base / "faces.lp").read_text(encoding="utf-8")))
        ops = sorted((p for p in (base / "ops").iterdir() if p.name.endswith(".lp")),
                     key=lambda p: p.name)
        for p in ops:
            if any(p.name.startswith(_PREFIX[k]) for k in self.kinds):
                out.append((f"ops/{p.name}", p.read_text(encoding="utf-8")))
        for name in self.extra:
            path = Path(name)
            if not path.is_file():
                builtin = base / "extensions" / path.name
                if builtin.is_file():
                    out.append((f"extensions/{path.name}", builtin.read_text(encoding="utf-8")))
                    continue
                raise KnotaspInputError(f"no such encoding file: {name}", kind="missing-file",
                                        source=name)
            out.append((str(path), path.read_text(encoding="utf-8")))
        out.append(("show.lp", (base / "show.lp").read_text(encoding="utf-8")))
        return out


def state_facts(t: int, state: State, out: list[str]) -> None:
    """Append the facts of ``state`` as the state at step ``t`` (see state.lp)."""
    out.append(f"len({t},{len(state.passages)}).")
    signs = {}
    for i, p in enumerate(state.passages, start=1):
        out.append(f"at({t},{i},{p.crossing},{p.layer}).")
        signs[p.crossing] = p.sign
    for c, g in signs.items():
        out.append(f'sign({t},{c},"{g}").')


def fixed_facts(fixed) -> list[str]:
    return [f"fixed({e})." for e in fixed]
