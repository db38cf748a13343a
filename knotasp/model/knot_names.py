"""Which knot a rope ties: its closure (knotasp/model/formats.py) named by its Jones and
Alexander polynomials (knotasp/model/invariants.py), from the KnotInfo table in
knotasp/model/data/knots.json (prime knots of up to 10 crossings;
knotasp/model/data/make_knot_table.py makes it).  A table knot is a candidate when both
polynomials agree (the Alexander polynomial does not see chirality; the Jones
polynomial often does).

Names (:func:`parse_knot`): ``unknot``; KnotInfo's name for KnotInfo's diagram of a
chiral knot (``5_2``) and ``5_2 mirror`` for its mirror image, ``K any`` for either;
``3_1 right`` and ``3_1 left`` for the trefoils (KnotInfo's 3_1 is the right-handed
one); an amphichiral knot (``4_1``) has no chirality word.  A connected sum joins its
summands by ``#``: ``3_1 left # 3_1 right``.

The closure is first simplified (spherogram, where installed), and a knot whose
crossing number exceeds the crossings of a diagram of it cannot be it: candidates are
the prime knots and their connected sums of at most that many crossings, all listed
together (a second shipped table, knots-11-13.zip, adds the prime knots of 11 to
13 crossings, filed by determinant: only those whose determinant divides the knot's
are read).  The two polynomials do not tell every knot apart (nor every chiral
knot from its mirror image): when several names fit, all are given and none is
chosen; when the diagram has more crossings than the table covers, a knot beyond the
table may share them, and no name is chosen either.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass, field
from functools import lru_cache

from .. import limits
from ..errors import KnotaspInputError
from ..words import count
from .invariants import (
    alexander,
    jones,
    mirror,
    to_text,
)
from .state import State

#: the most crossings of a closure whose Jones polynomial is computed
MAX_CROSSINGS = limits.IDENTIFY_CROSSINGS


def polynomial(entry: dict, which: str) -> dict:
    """A table knot's ``"jones"`` or ``"alexander"`` polynomial, ``{exponent:
    coefficient}``, read from the table's text (:func:`compact`), which a comparison
    can use as it is."""
    return dict(_read_compact(entry[which]))   # a copy: the read one is shared


def compact(poly: dict) -> str:
    """A polynomial as the shipped tables write it: ``"LOW:c,...,c"``, its lowest
    exponent and every coefficient from there to the highest."""
    low, high = min(poly), max(poly)
    return f"{low}:" + ",".join(str(poly.get(e, 0)) for e in range(low, high + 1))


@lru_cache(maxsize=4096)
def _read_compact(text: str) -> dict:
    low, coefficients = text.split(":")
    return {int(low) + i: int(c) for i, c in enumerate(coefficients.split(",")) if c != "0"}


def _shipped(name: str) -> dict:
    """The first shipped table (knotasp/model/data/NAME); its polynomials as the table
    writes them (:func:`polynomial` reads one)."""
    from importlib import resources
    return json.loads(resources.files("knotasp.model.data").joinpath(name).read_bytes())


@lru_cache(maxsize=1)
def table() -> dict:
    return _shipped("knots.json")


#: the most crossings of the knots of the second shipped table
#: (knotasp/model/data/knots-11-13.zip, made from KnotInfo's own tables)
KNOTINFO_CROSSINGS = 13

#: the second shipped table: a zip archive of JSON members, ``about.json`` (its source
#: and crossing numbers), ``names.json`` (each knot's determinant, by name) and
#: ``det/D.json`` (the table entries of the knots of determinant D)
KNOTINFO_ARCHIVE = "knots-11-13.zip"


def member(determinant: int) -> str:
    """The archive's member that holds the knots of ``determinant``."""
    return f"det/{determinant}.json"


@lru_cache(maxsize=1)
def _archive():
    import io
    import zipfile
    from importlib import resources
    raw = resources.files("knotasp.model.data").joinpath(KNOTINFO_ARCHIVE).read_bytes()
    return zipfile.ZipFile(io.BytesIO(raw))


def _member(name: str):
    try:
        return json.loads(_archive().read(name))
    except KeyError:   # no knot of that determinant
        return None


@lru_cache(maxsize=None)
def knotinfo_of_determinant(determinant: int) -> list[dict]:
    """The prime knots of the second table (11 to :data:`KNOTINFO_CROSSINGS` crossings)
    whose determinant is ``determinant``, as table entries: one member of the archive,
    read when first asked for."""
    return _member(member(determinant)) or []


@lru_cache(maxsize=1)
def _knotinfo_names() -> dict:
    return _member("names.json")


def knotinfo_entry(name: str) -> dict | None:
    """The second table's entry of the knot ``name`` (KnotInfo's, e.g. ``13n_2041``)."""
    d = _knotinfo_names().get(name)
    return None if d is None else next(k for k in knotinfo_of_determinant(d)
                                       if k["name"] == name)


def knotinfo_knots() -> list[dict]:
    """Every prime knot of the second table (every member read: for tests and
    benchmarks; identify reads only the determinants it needs)."""
    return [k for d in sorted(set(_knotinfo_names().values()))
            for k in knotinfo_of_determinant(d)]


@lru_cache(maxsize=1)
def known_crossings() -> int:
    """The most crossings of the knots knotasp can name: the second shipped table's."""
    return _member("about.json")["max_crossings"]


def _name(entry: dict, mirrored: bool) -> str:
    n = entry["name"]
    if n == "0_1":
        return "unknot"
    if entry["amphicheiral"]:
        return n
    if n == "3_1":
        return "3_1 left" if mirrored else "3_1 right"
    return f"{n} mirror" if mirrored else n


@dataclass
class Identification:
    """The knot of a closure: ``knot`` when exactly one name fits and no knot beyond
    the table can, the names that fit (``candidates``), and the invariants used.
    ``crossings`` is the closure's number of crossings and ``bound`` the fewest of a
    diagram of it found (by spherogram's simplification, where installed): no knot
    of a larger crossing number can be it.  ``beyond_table`` says that a prime knot
    past the crossings of the knots compared may share the invariants."""

    knot: str | None
    candidates: list[str]
    invariants: dict = field(default_factory=dict)
    crossings: int = 0
    bound: int = 0
    beyond_table: bool = False
    #: the most crossings of the knots that were compared
    table_crossings: int = 10

    def to_json(self) -> dict:
        return {"knot": self.knot, "candidates": self.candidates,
                "invariants": self.invariants, "closure_crossings": self.crossings,
                "crossing_bound": self.bound, "beyond_table": self.beyond_table,
                "table": table()["source"] + f", prime knots of up to "
                                             f"{self.table_crossings} crossings and "
                                             "their connected sums"}


def simplified(closure: State) -> State:
    """A diagram of the same knot as ``closure`` (a rope whose ends share a face, as
    :func:`knotasp.model.closure.closed_rope` gives) with as few crossings as spherogram's
    simplification finds (Reidemeister moves and global moves), as a rope; the closure
    itself when spherogram is not installed (the draw extra)."""
    try:
        import spherogram
    except ImportError:
        return closure
    from .formats import from_pd, pd_tuples
    if closure.n == 0:
        return closure
    import random
    saved = random.getstate()
    random.seed(0)  # spherogram's moves are random: the same diagram every run
    try:
        link = spherogram.Link(pd_tuples(closure))
        link.simplify("global")
    finally:
        random.setstate(saved)
    code = [tuple(a + 1 for a in x) for x in link.PD_code()]  # its arcs count from 0
    if len(code) >= closure.n:
        return closure
    return from_pd(str(code)) if code else State(())


def identify(state: State) -> Identification:
    """Name the knot of ``state``'s closure (see the module's description)."""
    from .closure import closed_rope
    diagram = closed_rope(state.renumbered())
    closure = diagram.n
    small = simplified(diagram)  # the same knot, in as few crossings as found
    bound = min(closure, small.n)
    if bound > MAX_CROSSINGS:
        raise KnotaspInputError(f"identify computes the Jones polynomial of diagrams of at "
                                f"most {MAX_CROSSINGS} crossings; this state's closure has "
                                f"{closure}" + (f", simplified to {small.n}"
                                                if small.n < closure else ""),
                                kind="too-large")
    v, delta = jones(small), alexander(small)
    inv = {"jones": to_text(v), "alexander": to_text(delta)}
    top = table()["max_crossings"] if bound <= table()["max_crossings"] else known_crossings()
    if v == {0: 1} and delta == {0: 1} and bound <= 2:
        return Identification("unknot", ["unknot"], inv, closure, bound, False, top)
    found = _candidates(v, delta, bound)
    # a prime knot past the knots compared could share both
    beyond = bound > top
    knot = found[0] if len(found) == 1 and not beyond else None
    return Identification(knot, found, inv, closure, bound, beyond, top)


def _summands(bound: int, det: int) -> list:
    """``(entry, mirrored)`` of every prime knot known of at most ``bound`` crossings
    that may be the knot of determinant ``det`` or a summand of it, each chirality
    once (an amphichiral knot once): the first table's knots, and of the second's,
    past it, those whose determinant divides ``det`` (determinants multiply under
    connected sum)."""
    more = [k for d in _divisors(det) for k in knotinfo_of_determinant(d)] \
        if bound > table()["max_crossings"] else []
    return [(k, m) for k in [*table()["knots"], *more] if 0 < k["crossings"] <= bound
            for m in ((False, True) if not k["amphicheiral"] else (False,))]


def _poly(entry, mirrored: bool) -> dict:
    v = polynomial(entry, "jones")
    return mirror(v) if mirrored else v


def _divisors(n: int) -> list[int]:
    """The positive divisors of ``n`` (of 0: none; no knot has determinant 0)."""
    out = set()
    d = 1
    while d * d <= n:
        if n % d == 0:
            out |= {d, n // d}
        d += 1
    return sorted(out)


def determinant(entry: dict) -> int:
    """A table knot's determinant, |Delta(-1)|: the archive files it by this."""
    return _determinant(polynomial(entry, "alexander"))


def _determinant(alex: dict) -> int:
    """|Delta(-1)|, the knot's determinant: multiplicative under connected sum."""
    return abs(sum(c if e % 2 == 0 else -c for e, c in alex.items()))


def _candidates(v: dict, delta: dict, bound: int) -> list[str]:
    """Every name of at most ``bound`` crossings whose Jones and Alexander polynomials
    are ``v`` and ``delta``: prime knots, then sums of two or more of them (crossing
    numbers add under connected sum, as is proven for alternating and adequate
    knots), in that order."""
    out: list[str] = []
    if v == {0: 1} and delta == {0: 1}:
        out.append("unknot")
    det = _determinant(delta)
    primes = _summands(bound, det)
    # compared by the tables' text, so that only the knots that may be it are read
    want = {False: compact(v), True: compact(mirror(v))}
    alex = compact(delta)
    for k, m in primes:
        if k["alexander"] == alex and k["jones"] == want[m]:
            name = _name(k, m)
            if name not in out:
                out.append(name)
    # summands: their determinants divide the knot's, and each leaves room for another
    parts = [(k, m) for k, m in primes if k["crossings"] <= bound - 3
             and det % max(1, _determinant(polynomial(k, "alexander"))) == 0]

    def grow(start: int, crossings: int, v_rest, a_rest, names: list) -> None:
        # both polynomials multiply under connected sum: a summand's must divide what
        # is left of the knot's, so only sums that may be it are followed
        for i in range(start, len(parts)):
            k, m = parts[i]
            n = crossings + k["crossings"]
            if n > bound:
                continue
            aa = divide(a_rest, polynomial(k, "alexander"))
            vv = divide(v_rest, _poly(k, m)) if aa is not None else None
            if vv is None:
                continue
            here = [*names, _name(k, m)]
            if len(here) >= 2 and vv == {0: 1} and aa == {0: 1}:
                name = " # ".join(sorted(here))
                if name not in out:
                    out.append(name)
            if n + 3 <= bound:  # room for one more summand
                grow(i, n, vv, aa, here)

    grow(0, 0, v, delta, [])
    return out


def divide(p: dict, d: dict) -> dict | None:
    """``p / d`` when ``d`` divides ``p`` in the Laurent polynomials with integer
    coefficients, else None."""
    from fractions import Fraction
    if not d:
        return None
    lo_p, lo_d = min(p), min(d)
    num = [Fraction(p.get(e, 0)) for e in range(lo_p, max(p) + 1)]
    den = [d.get(e, 0) for e in range(lo_d, max(d) + 1)]
    if len(den) > len(num):
        return None
    quotient = [Fraction(0)] * (len(num) - len(den) + 1)
    for i in range(len(quotient) - 1, -1, -1):   # from the highest power down
        c = num[i + len(den) - 1] / den[-1]
        quotient[i] = c
        if c:
            for j, x in enumerate(den):
                num[i + j] -= c * x
    if any(num) or any(c.denominator != 1 for c in quotient):
        return None
    return {lo_p - lo_d + i: int(c) for i, c in enumerate(quotient) if c}


#: the words of a chirality after a knot's name: KnotInfo's diagram, its mirror
#: image, either; and for the trefoil its handedness (KnotInfo's 3_1 is right-handed)
CHIRALITY = ("", "mirror", "any", "left", "right")
#: KnotInfo's names of the knots past the shipped table, 11 to 13 crossings
_KNOTINFO_NAME = re.compile(r"1[1-3][an]_\d+")


def parse_knot(text: str) -> list[tuple[dict | None, set[bool]]]:
    """A knot's name, as knot files, --goal-knot and identify write it: ``unknot``, or
    summands joined by ``#``, each KnotInfo's name and a chirality word (docs/
    formats.md, "Knot names"): nothing for KnotInfo's own diagram, ``mirror`` for its
    mirror image, ``any`` for either; ``left`` and ``right`` for the trefoil's two.
    Returns per summand its table entry (``None`` for the unknot) and which of its
    chiralities (mirrored or not) are meant.  Bad input for an unknown knot, a word
    that is no chirality, ``left``/``right`` on another knot than the trefoil, and a
    chirality on an amphichiral knot (its own mirror image)."""
    out = []
    for part in str(text).split("#"):
        base, _, word = part.strip().partition(" ")
        word = word.strip()
        if base in ("unknot", "0_1") and not word:
            out.append((None, {False}))
            continue
        entry = next((k for k in table()["knots"] if k["name"] == base), None)
        if entry is None and _KNOTINFO_NAME.fullmatch(base):  # 11a_175, 12n_3, 13a_1
            entry = knotinfo_entry(base)
        if entry is None or entry["name"] == "0_1" or word not in CHIRALITY:
            raise KnotaspInputError(
                f"unknown knot {text!r}: expected unknot, or KnotInfo's name of a prime knot "
                f"of up to {known_crossings()} crossings with nothing (KnotInfo's "
                "diagram), mirror or any after it, such as 4_1, 5_2 mirror, 3_1 left; "
                "summands joined by #", kind="unknown-knot", token=str(text))
        if entry["amphicheiral"] and word in ("mirror", "left", "right"):
            raise KnotaspInputError(f"{text!r}: {base} is amphichiral (its own mirror image), "
                                    f"so it has no chirality to name: write {base}",
                                    kind="unknown-knot", token=str(text))
        if word in ("left", "right") and base != "3_1":
            raise KnotaspInputError(f"{text!r}: left and right name the trefoils only; write "
                                    f"{base} or {base} mirror", kind="unknown-knot",
                                    token=str(text))
        mirrored = {"": {False}, "right": {False}, "mirror": {True}, "left": {True},
                    "any": {False, True}}[word]
        out.append((entry, {False} if entry["amphicheiral"] else mirrored))
    return out


def names_meant(text: str) -> set[str]:
    """Every name, as :func:`identify` writes names, that the knot ``text`` stands for
    (``3_1 any``: ``3_1 left`` and ``3_1 right``)."""
    from itertools import product
    parts = parse_knot(text)
    out = set()
    for choice in product(*[sorted(ms) for _, ms in parts]):
        names = [("unknot" if e is None else _name(e, m)) for (e, _), m in zip(parts, choice)]
        names = [n for n in names if n != "unknot"] or ["unknot"]
        out.add(" # ".join(sorted(names)))
    return out


def mirror_name(name: str) -> str:
    """The name of the mirror image of the knot ``name`` (as :func:`identify` writes
    names): each chiral summand's chirality turned."""
    out = []
    for entry, ms in parse_knot(name):
        out.append("unknot" if entry is None else _name(entry, not next(iter(ms))))
    out = [n for n in out if n != "unknot"] or ["unknot"]
    return " # ".join(sorted(out))


def knots_of_diagrams(diagrams) -> list[str]:
    """Every knot that one of ``diagrams`` or its mirror image can be (the readings of
    a DT code: :func:`knotasp.model.formats.dt_readings`), each once, in order."""
    names: list[str] = []
    for s in diagrams:
        for n in identify(s).candidates:
            for m in (n, mirror_name(n)):
                if m not in names:
                    names.append(m)
    return names


def same_knot(claimed: str, identified: Identification) -> bool:
    """Whether a knot file's ``knot:`` is among what was identified (``K`` is
    KnotInfo's diagram, ``K mirror`` its mirror image, ``K any`` either)."""
    return bool(names_meant(claimed) & set(identified.candidates))


#: ``unknot`` as a goal: the states of at most this many crossings whose closure is
#: the unknot
UNKNOT_CROSSINGS = 2


def unknot_diagrams(max_crossings: int = UNKNOT_CROSSINGS) -> list[State]:
    """Every state of at most ``max_crossings`` crossings whose closure
    (:mod:`knotasp.model.closure`) is the unknot, up to renumbering and flip: each Gauss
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
    parts = parse_knot(name)
    if len(parts) != 1:
        raise KnotaspInputError(f"{name!r}: a goal by knot type is one prime knot of the "
                                "table (its table diagram is opened), not a sum",
                                kind="unknown-knot", token=name)
    entry, want = parts[0]
    code = entry["pd"].replace("[[", "[(").replace("]]", ")]").replace("],[", "),(")
    out: dict = {}
    for cut in range(1, 2 * entry["crossings"] + 1):
        s = from_pd(code, cut)
        for mirrored in want:
            t = s.mirrored() if mirrored else s
            for u in (t, t.reversed()):
                out.setdefault(u.key(), u.renumbered())
    return list(out.values())
