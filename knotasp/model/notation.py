"""Parsing the paper's state notation (docs/model.md section 1).

    E_l-C1+a-C2+b-C3+a-C1+b-C2+a-C3+b-E_r
    E_l C1+ C2+ C3+ C1+ C2+ C3+ E_r          (layers omitted, spaces allowed)

Elements are separated by ``-`` or white space.  A crossing token is ``C``, a
number, the type ``+``/``-`` and an optional layer ``a``/``b``.  Parsing checks
the walk's own consistency (each crossing met exactly twice, one type per crossing,
one ``a`` and one ``b``); realizability in the plane is :mod:`knotasp.model.planarity`'s job.
"""

from __future__ import annotations

import re

from .. import limits
from ..errors import KnotaspInputError
from .planarity import infer_layers
from .state import Passage, State

_TOKEN = re.compile(r"E_l|E_r|C(\d+)([+-])?([ab])?(?=[-\s]|$)", re.ASCII)
_SEP = re.compile(r"[\s-]+")


def _bad(msg: str, token: str, source: str | None, line: int | None, kind: str = "bad-token"):
    return KnotaspInputError(msg, kind=kind, source=source, line=line, token=token)


def tokenize(text: str, *, source: str | None = None, line: int | None = None) -> list[str]:
    """Split a notation string into element tokens, with a clear error on junk."""
    tokens: list[str] = []
    i = 0
    text = text.strip()
    while i < len(text):
        m = _SEP.match(text, i)
        if m and tokens:
            # a '-' right after a signless crossing would be read as the sign by _TOKEN
            i = m.end()
            continue
        m = _TOKEN.match(text, i)
        if not m:
            junk = re.match(r"[^\s-]+", text[i:])
            tok = junk.group(0) if junk else text[i:i + 1]
            raise _bad(f"'{tok}' (column {i + 1}) is not state notation: expected E_l, E_r "
                       f"or a crossing such as C1+a (C, number, type + or -, optional layer a/b)",
                       tok, source, line)
        tok = m.group(0)
        if m.group(1) and len(m.group(1)) > limits.NUMBER_DIGITS:
            raise _bad(f"'{tok[:12]}...' (column {i + 1}): a crossing number has at most "
                       f"{limits.NUMBER_DIGITS} digits", tok[:20], source, line)
        if tok.startswith("C") and m.group(2) is None:
            raise _bad(f"'{tok}' (column {i + 1}) has no crossing type: expected {tok}+ or {tok}-",
                       tok, source, line)
        tokens.append(tok)
        i = m.end()
    return tokens


def parse_state(text: str, *, source: str | None = None, line: int | None = None) -> State:
    """Parse notation into a :class:`State` (renumbered, layers possibly missing).

    Raises :class:`KnotaspInputError` naming the token at fault.
    """
    if not isinstance(text, str):
        raise KnotaspInputError(f"a state must be a string of notation such as "
                                f"'E_l-C1+a-C1+b-E_r', not {type(text).__name__}",
                                kind="wrong-type", source=source, line=line)
    passages = len(re.findall(r"C\d", text))
    if passages > 2 * limits.STATE_CROSSINGS:
        raise KnotaspInputError(f"a state of about {passages // 2} crossings: knotasp reads "
                                f"states of at most {limits.STATE_CROSSINGS} crossings "
                                "(docs/limits.md)", kind="too-large", source=source,
                                line=line)
    tokens = tokenize(text, source=source, line=line)
    if not tokens or tokens[0] != "E_l":
        raise _bad(f"a state starts with E_l, not '{tokens[0] if tokens else ''}'",
                   tokens[0] if tokens else "", source, line, kind="bad-ends")
    if tokens[-1] != "E_r" or len(tokens) < 2:
        raise _bad(f"a state ends with E_r, not '{tokens[-1]}'", tokens[-1], source, line,
                   kind="bad-ends")
    passages = []
    for tok in tokens[1:-1]:
        if tok in ("E_l", "E_r"):
            raise _bad(f"'{tok}' may only stand at the {'start' if tok == 'E_l' else 'end'} "
                       f"of a state", tok, source, line, kind="bad-ends")
        m = _TOKEN.fullmatch(tok)
        passages.append(Passage(int(m.group(1)), m.group(2), m.group(3)))
    _check_walk(passages, source, line)
    return State(tuple(passages)).renumbered()


def parse(text: str, *, source: str | None = None, line: int | None = None) -> State:
    """The notation parsed and its missing layers completed by planarity (checked):
    ``knotasp.parse``."""
    return infer_layers(parse_state(text, source=source, line=line), source=source, line=line)


def _check_walk(passages: list[Passage], source, line) -> None:
    by_crossing: dict[int, list[Passage]] = {}
    for p in passages:
        by_crossing.setdefault(p.crossing, []).append(p)
    for c, ps in by_crossing.items():
        tok = f"C{c}"
        if len(ps) != 2:
            times = {1: "once", 3: "three times"}.get(len(ps), f"{len(ps)} times")
            raise _bad(f"crossing {tok} is met {times}: every crossing is met exactly twice "
                       f"along the rope", tok, source, line, kind="crossing-count")
        if ps[0].sign != ps[1].sign:
            raise _bad(f"crossing {tok} has type {ps[0].sign} at one passage and "
                       f"{ps[1].sign} at the other: a crossing has one type", tok, source, line,
                       kind="sign-mismatch")
        if ps[0].layer is not None and ps[0].layer == ps[1].layer:
            raise _bad(f"crossing {tok} has two '{ps[0].layer}' layers: one passage is above "
                       f"(a) and the other below (b)", tok, source, line, kind="layer-twice")
