"""Which knot a rope ties: its closure (knotasp/formats.py) named by its Jones
polynomial (knotasp/invariants.py), from the KnotInfo table in knotasp/data/knots.json
(prime knots of up to 10 crossings; knotasp/data/make_knot_table.py makes it).

Names: ``unknot``, ``4_1``, ``5_2`` for KnotInfo's diagram of a chiral knot and
``5_2 mirror`` for its mirror image, ``3_1 right`` and ``3_1 left`` for the trefoils
(KnotInfo's 3_1 is the right-handed one).  A knot with no prime match may be a
connected sum of two table knots: ``3_1 left # 3_1 right``.

The Jones polynomial does not tell every knot apart (nor every chiral knot from its
mirror image): when several names fit, all are given as candidates and none is
chosen.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from functools import lru_cache

from .errors import KnotaspInputError
from .invariants import jones, mirror, multiply, to_text
from .state import State

#: the most crossings whose Jones polynomial is computed (2^n states)
MAX_CROSSINGS = 16


@lru_cache(maxsize=1)
def table() -> dict:
    from importlib import resources
    data = json.loads(resources.files("knotasp").joinpath("data", "knots.json")
                      .read_text(encoding="utf-8"))
    for k in data["knots"]:
        k["jones"] = {int(e): c for e, c in k["jones"].items()}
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
    if state.n > MAX_CROSSINGS:
        raise KnotaspInputError(f"identify computes the Jones polynomial of states of at "
                                f"most {MAX_CROSSINGS} crossings, not {state.n}",
                                kind="usage")
    v = jones(state)
    inv = {"jones": to_text(v)}
    if v == {0: 1}:
        return Identification("unknot", ["unknot"], inv)
    found = list(_by_jones().get(_key(v), []))
    if not found:  # a connected sum of two table knots
        primes = [(k, m) for k in table()["knots"] if k["crossings"] > 0
                  for m in ((False, True) if not k["amphicheiral"] else (False,))]
        for i, (a, ma) in enumerate(primes):
            va = mirror(a["jones"]) if ma else a["jones"]
            for b, mb in primes[i:]:
                if a["crossings"] + b["crossings"] > state.n:
                    continue
                vb = mirror(b["jones"]) if mb else b["jones"]
                if multiply(va, vb) == v:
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


def openings(name: str) -> list[State]:
    """Every opening of a knot's table diagram as a rope: cut in each arc, run either
    way, as states up to renumbering and flip (a flip is the same state).  ``name``
    is as :func:`identify` names knots (``3_1 left``, ``5_2 mirror``, ``4_1``), or
    ``K any`` for both chiralities."""
    from .formats import from_pd
    base, _, chirality = name.strip().partition(" ")
    entry = next((k for k in table()["knots"] if k["name"] == base), None)
    if entry is None or entry["name"] == "0_1" or chirality not in (
            "", "any", "mirror", "left", "right"):
        raise KnotaspInputError(f"unknown knot {name!r}: expected a prime knot of up to "
                                f"{table()['max_crossings']} crossings as KnotInfo names "
                                "it, such as 3_1 left, 4_1, 5_2 mirror, or K any for both "
                                "chiralities", kind="unknown-knot", token=name)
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
