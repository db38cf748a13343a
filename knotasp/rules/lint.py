"""Warnings for the writer of a rule file: the mistakes that make an operation vanish
without a word (docs/extending.md, "When a rule file is wrong").

A rule file loaded with ``--encoding`` is read with clingo's own parser
(:mod:`clingo.ast`), and each rule is looked at against what the built-in encodings
define and docs/extending.md's schema:

* a predicate used in a body that no rule defines (``att(`` for ``at(``): the rule
  never fires;
* a predicate defined that nothing uses and knotasp does not read (``dell(`` for
  ``del(``);
* a schema predicate with another arity (``op/3``): knotasp does not read it;
* an operation's atom outside the part knotasp grounds it in (``op`` outside
  ``#program step(t).``, ``label`` outside ``#program name(t).``).

Each warning names the file and the line.  An operation that changes nothing
(``S1 -> S1``) is found where it is applied (:mod:`.extension_check`).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

#: the atoms knotasp reads, by name: their arity and the ``#program`` part they
#: belong to (docs/extending.md, section 2)
SCHEMA = {"op": (4, "step"), "del": (3, "step"), "swap": (3, "step"), "ins": (6, "step"),
          "new_sign": (4, "step"), "label": (3, "name"), "region": (4, "region"),
          "ref_sign": (3, "region"), "reversed": (2, "region"),
          "realizability": (6, "base")}


@dataclass(frozen=True)
class Warning_:
    """One warning: where, and what."""

    source: str
    line: int
    message: str

    def __str__(self) -> str:
        return f"{self.source}:{self.line}: warning: {self.message}"


def _atoms(node, role: str, out: list, line: int = 0) -> None:
    """``(role, name, arity, line)`` of every predicate atom under ``node``: ``role``
    is ``head`` or ``body``; the condition of a head's element is a body."""
    from clingo.ast import ASTType
    kind = node.ast_type
    if "location" in node.keys():
        line = node.location.begin.line
    if kind == ASTType.SymbolicAtom:
        sym = node.symbol
        if sym.ast_type == ASTType.Function:
            out.append((role, sym.name, len(sym.arguments), line))
        elif sym.ast_type == ASTType.SymbolicTerm and str(sym.symbol).isidentifier():
            out.append((role, str(sym.symbol), 0, line))
        return
    if kind == ASTType.ConditionalLiteral:
        _atoms(node.literal, role, out, line)
        for c in node.condition:
            _atoms(c, "body", out, line)
        return
    for key in node.child_keys:
        child = getattr(node, key)
        for c in (child if isinstance(child, list) else [child]):
            if c is not None and hasattr(c, "ast_type"):
                _atoms(c, role, out, line)


def signatures(text: str | None = None, path: str | None = None) -> list[tuple]:
    """``(part, role, name, arity, line)`` of every atom in a rule file's rules."""
    from clingo.ast import ASTType, parse_files, parse_string
    out: list = []
    part = ["base"]

    def statement(s) -> None:
        if s.ast_type == ASTType.Program:
            part[0] = s.name
        elif s.ast_type == ASTType.Rule:
            found: list = []
            _atoms(s.head, "head", found)
            for lit in s.body:
                _atoms(lit, "body", found)
            out.extend((part[0], *a) for a in found)
        elif s.ast_type in (ASTType.ShowSignature,):
            out.append((part[0], "body", s.name, s.arity, s.location.begin.line))
        elif s.ast_type == ASTType.External:
            found = []
            _atoms(s.atom, "head", found)
            out.extend((part[0], *a) for a in found)

    if path is not None:
        parse_files([path], statement)
    else:
        parse_string(text, statement)
    return out


@lru_cache(maxsize=1)
def _builtin() -> frozenset:
    """``(name, arity)`` of every predicate the built-in encodings define or read (what
    they read that no rule defines, knotasp gives as facts: ``fixed/1``, ...)."""
    from ..resources import encodings_dir
    out = set()

    def walk(folder):
        for entry in folder.iterdir():
            if entry.name.endswith(".lp"):
                for _, _, name, arity, _ in signatures(entry.read_text(encoding="utf-8")):
                    out.add((name, arity))
            elif entry.is_dir() and not entry.name.startswith(("_", ".")) \
                    and entry.name != "extensions":
                walk(entry)

    walk(encodings_dir())
    return frozenset(out)


def lint(paths) -> list[Warning_]:
    """The warnings of the rule files ``paths`` (read together: one may define what
    another uses)."""
    atoms = {str(p): signatures(path=str(p)) for p in paths}
    defined = set(_builtin())
    used = set()
    for found in atoms.values():
        for _, role, name, arity, _ in found:
            (defined if role == "head" else used).add((name, arity))
    out = []
    for source, found in atoms.items():
        said = set()  # one warning an atom of a file, at its first line
        for part, role, name, arity, line in found:
            key = (role, name, arity)
            if key in said:
                continue
            said.add(key)
            if name in SCHEMA:
                want, where = SCHEMA[name]
                if arity != want:
                    out.append(Warning_(source, line, f"{name}/{arity}: knotasp reads "
                                        f"{name}/{want} (docs/extending.md): this atom is "
                                        "not read as the operation's"))
                elif role == "head" and part != where:
                    out.append(Warning_(source, line, f"{name}/{arity} is defined under "
                                        f"#program {part}, but knotasp grounds it under "
                                        f"#program {where}{'(t)' if where != 'base' else ''}."
                                        " (docs/extending.md)"))
            elif role == "body" and (name, arity) not in defined:
                out.append(Warning_(source, line, f"{name}/{arity} is used but no rule "
                                    "defines it (a misspelt predicate? the rule never "
                                    "fires)"))
            elif role == "head" and (name, arity) not in used:
                near = _closest(name)
                out.append(Warning_(source, line, f"{name}/{arity} is defined but nothing "
                                    "uses it, and knotasp does not read it"
                                    + (f" (a misspelt {near}?)" if near else "")))
    return sorted(out, key=lambda w: (w.source, w.line))


def _closest(name: str) -> str | None:
    """The schema's name that ``name`` is one letter away from, if any."""
    import difflib
    got = difflib.get_close_matches(name, SCHEMA, n=1, cutoff=0.75)
    return got[0] if got else None


def lint_files(paths) -> list[Warning_]:
    """:func:`lint`, with files that do not parse left to clingo's own message."""
    try:
        return lint([Path(p) for p in paths])
    except RuntimeError:
        return []
