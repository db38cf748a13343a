"""Which knot a rope ties: its closure (knotasp/formats.py) named by its Jones and
Alexander polynomials (knotasp/invariants.py), from the KnotInfo table in
knotasp/data/knots.json (prime knots of up to 10 crossings;
knotasp/data/make_knot_table.py makes it).  A table knot is a candidate when both
polynomials agree (the Alexander polynomial does not see chirality; the Jones
polynomial often does).

Names: ``unknot``, ``4_1``, ``5_2`` for KnotInfo's diagram of a chiral knot and
``5_2 mirror`` for its mirror image, ``3_1 right`` and ``3_1 left`` for the trefoils
(KnotInfo's 3_1 is the right-handed one).  A knot with no prime match may be a
connected sum of two table knots: ``3_1 left # 3_1 right``.

The two polynomials do not tell every knot apart (nor every chiral knot from its
mirror image): when several names fit, all are given as candidates and none is
chosen.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from functools import lru_cache

from . import limits
from .errors import KnotaspInputError
from .invariants import alexander, jones, mirror, multiply, to_text
from .state import State
from .words import count

#: the most crossings of a closure whose Jones polynomial is computed (2^n states)
MAX_CROSSINGS = limits.IDENTIFY_CROSSINGS


@lru_cache(maxsize=1)
def table() -> dict:
    from importlib import resources
    data = json.loads(resources.files("knotasp").joinpath("data", "knots.json")
                      .read_text(encoding="utf-8"))
    for k in data["knots"]:
        k["jones"] = {int(e): c for e, c in k["jones"].items()}
        k["alexander"] = {int(e): c for e, c in k["alexander"].items()}
    return data


def _name(entry: dict, mirrored: bool) -> str:
    n = entry["name"]
    if n == "0_1":
        return "unknot"
    if entry["amphicheiral"]:
        return n
    if n == "3_1":
        return "3_1 left" if mirrored else "3_1 right"
    return f"{n} mirror" if mirrored else n


def _key(p: dict) -> tuple:
    return tuple(sorted(p.items()))


@lru_cache(maxsize=1)
def _by_jones() -> dict:
    """Jones polynomial -> names of the table knots (and mirrors) that have it."""
    out: dict = {}
    for k in table()["knots"]:
        for mirrored, v in ((False, k["jones"]), (True, mirror(k["jones"]))):
            name = _name(k, mirrored)
            names = out.setdefault(_key(v), [])
            if name not in names:
                names.append(name)
    return out


@dataclass
class Identification:
    """The knot of a closure: ``knot`` when exactly one name fits, the names that
    fit (``candidates``), and the invariants used."""

    knot: str | None
    candidates: list[str]
    invariants: dict = field(default_factory=dict)

    def to_json(self) -> dict:
        return {"knot": self.knot, "candidates": self.candidates,
                "invariants": self.invariants,
                "table": table()["source"] + f", prime knots of up to "
                                             f"{table()['max_crossings']} crossings"}


def identify(state: State) -> Identification:
    """Name the knot of ``state``'s closure (see the module's description)."""
    state = state.renumbered()
    from .closure import closed_rope
    closure = closed_rope(state).n
    if closure > MAX_CROSSINGS:
        raise KnotaspInputError(f"identify computes the Jones polynomial of closures of at "
                                f"most {MAX_CROSSINGS} crossings; this state's closure has "
                                f"{closure}", kind="too-large")
    v, delta = jones(state), alexander(state)
    inv = {"jones": to_text(v), "alexander": to_text(delta)}
    if v == {0: 1} and delta == {0: 1}:
        return Identification("unknot", ["unknot"], inv)
    by_name = {k["name"]: k for k in table()["knots"]}
    found = [n for n in _by_jones().get(_key(v), [])
             if by_name[n.split(" ")[0]]["alexander"] == delta]
    if not found:  # a connected sum of two table knots
        primes = [(k, m) for k in table()["knots"] if k["crossings"] > 0
                  for m in ((False, True) if not k["amphicheiral"] else (False,))]
        for i, (a, ma) in enumerate(primes):
            va = mirror(a["jones"]) if ma else a["jones"]
            for b, mb in primes[i:]:
                if a["crossings"] + b["crossings"] > state.n:
                    continue
                vb = mirror(b["jones"]) if mb else b["jones"]
                if multiply(va, vb) == v and multiply(a["alexander"], b["alexander"]) == delta:
                    name = " # ".join(sorted((_name(a, ma), _name(b, mb))))
                    if name not in found:
                        found.append(name)
    return Identification(found[0] if len(found) == 1 else None, found, inv)


def _base(name: str) -> str:
    return " # ".join(sorted(part.replace(" mirror", "").replace(" left", "")
                             .replace(" right", "").strip() for part in name.split("#")))


def same_knot(claimed: str, identified: Identification) -> bool:
    """Whether a knot file's ``knot:`` agrees with what was identified: a name
    without chirality agrees with either chirality."""
    claimed = " # ".join(sorted(p.strip() for p in claimed.split("#")))
    for name in identified.candidates:
        chiral = any(w in claimed for w in (" left", " right", " mirror"))
        if name == claimed or (not chiral and _base(name) == _base(claimed)):
            return True
    return False


#: ``unknot`` as a goal: the states of at most this many crossings whose closure is
#: the unknot
UNKNOT_CROSSINGS = 2


def unknot_diagrams(max_crossings: int = UNKNOT_CROSSINGS) -> list[State]:
    """Every state of at most ``max_crossings`` crossings whose closure
    (:mod:`knotasp.closure`) is the unknot, up to renumbering and flip: each Gauss
    word with each choice of types and layers that is realizable and identifies so.
    A state whose ends share a face and that has at most 2 crossings always does (no
    knot has a smaller diagram than 3 crossings); one whose ends lie apart may not:
    the arc that closes it adds crossings."""
    from itertools import product
    from .planarity import is_realizable
    out: dict = {}
    for n in range(max_crossings + 1):
        for word in _gauss_words(n):
            for signs in product("+-", repeat=n):
                for layers in product("ab", repeat=n):
                    seen: set = set()
                    walk = []
                    for c in word:
                        first = c not in seen
                        seen.add(c)
                        layer = layers[c - 1] if first else "ab"[layers[c - 1] == "a"]
                        walk.append((c, signs[c - 1], layer))
                    s = State.from_tuples(walk)
                    if s.key() in out or not is_realizable(s):
                        continue
                    if n and identify(s).knot != "unknot":
                        continue
                    out[s.key()] = s.renumbered()
    return list(out.values())


def _gauss_words(n: int) -> list[tuple[int, ...]]:
    """Each sequence of 1..n, each twice, numbered by first appearance."""
    words: list = []

    def grow(word, count, top):
        if len(word) == 2 * n:
            words.append(tuple(word))
            return
        for c in range(1, top + 2 if top < n else top + 1):
            if count.get(c, 0) < 2:
                count[c] = count.get(c, 0) + 1
                grow(word + [c], count, max(top, c))
                count[c] -= 1
    grow([], {}, 0)
    return words


def goal_meaning(name: str) -> str:
    """What a goal by knot type ``name`` stands for, in words."""
    if name.strip() in ("unknot", "0_1"):
        return (f"any state of at most {count(UNKNOT_CROSSINGS, 'crossing')} whose "
                "closure is the unknot")
    return "any opening of its table diagram"


def openings(name: str) -> list[State]:
    """Every opening of a knot's table diagram as a rope: cut in each arc, run either
    way, as states up to renumbering and flip (a flip is the same state).  ``name``
    is as :func:`identify` names knots (``3_1 left``, ``5_2 mirror``, ``4_1``), or
    ``K any`` for both chiralities.  ``unknot`` has infinitely many diagrams; as a
    goal it means those of at most :data:`UNKNOT_CROSSINGS` crossings
    (:func:`unknot_diagrams`)."""
    from .formats import from_pd
    if name.strip() in ("unknot", "0_1"):
        return sorted(unknot_diagrams(), key=lambda s: (s.n, s.notation()))
    base, _, chirality = name.strip().partition(" ")
    entry = next((k for k in table()["knots"] if k["name"] == base), None)
    if entry is None or entry["name"] == "0_1" or chirality not in (
            "", "any", "mirror", "left", "right"):
        raise KnotaspInputError(f"unknown knot {name!r}: expected unknot or a prime knot of "
                                f"up to {table()['max_crossings']} crossings as KnotInfo "
                                "names it, such as 3_1 left, 4_1, 5_2 mirror, or K any for "
                                "both chiralities", kind="unknown-knot", token=name)
    if base == "3_1" and chirality in ("left", "right"):
        want = {chirality == "left"}
    elif chirality == "mirror":
        want = {True}
    elif chirality == "any" or entry["amphicheiral"]:
        want = {False, True}
    elif chirality:
        raise KnotaspInputError(f"{name!r}: left and right name the trefoils only; other "
                                f"knots are {base} or {base} mirror", kind="unknown-knot",
                                token=name)
    else:
        want = {False}
    code = entry["pd"].replace("[[", "[(").replace("]]", ")]").replace("],[", "),(")
    out: dict = {}
    for cut in range(1, 2 * entry["crossings"] + 1):
        s = from_pd(code, cut)
        for mirrored in want:
            t = s.mirrored() if mirrored else s
            for u in (t, t.reversed()):
                out.setdefault(u.key(), u.renumbered())
    return list(out.values())
