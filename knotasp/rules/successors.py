"""Successor states by clingo: every applicable operation and its effect.

A batch of states is given as facts (``crossing/5``, ``len/2``), with the program
parts ``state(t)``, ``step(t)`` and ``name(t)`` grounded once per state, and solved
once; the single model lists, per state, each operation (``op/4``) and its effect as
an edit of the walk (``del/3``, ``swap/3``, ``ins/6``, ``new_sign/4``).  Python
applies the edit as written, renumbers the result and names the operation; it
decides nothing about which operations apply.
"""

from __future__ import annotations

import gc
import re
import sys
import time
from contextlib import contextmanager
from dataclasses import dataclass, field
from functools import cached_property, lru_cache

import clingo

from ..errors import KnotaspInputError
from ..model.state import State, passage, walk_key
from .control import control, ground
from .encoding import Encoding, fixed_facts, state_facts
from .reading import model_text

class _Unnamed:
    """The type of :data:`UNNAMED`: one object, which pickles as itself (a move may
    be sent to another process, knotasp.rules.executor)."""

    def __reduce__(self):
        return "UNNAMED"


#: the label of a move found without names (``successors(names=False)``)
UNNAMED = _Unnamed()


@dataclass(frozen=True)
class Move:
    """One applicable operation: its printed name, type, kind and result.

    The result is kept as the edited walk, ``(crossing, sign, layer)`` triples in
    the source's numbering (new crossings numbered after the source's);
    :attr:`key` identifies it, :attr:`code` renumbers it and :attr:`target` builds
    the :class:`State`, each only when asked (a network asks for the target of new
    states only)."""

    type: str
    kind: str
    walk: tuple[tuple[int, str, str], ...]
    term: str  # the operation as the encoding knows it (unique within a state)
    #: the crossing region, ``(role, segment name)`` pairs (only with ``regions=True``)
    region: tuple[tuple[str, str], ...] = ()
    #: the rank of its type where several operations make one step (types.lp)
    rank: int = 0
    #: the label to print (label/3 of the name(t) part, or the term) and the numbers
    #: given to new crossings in the walk; :attr:`name` is made from them when asked
    label: object = None
    new_ids: tuple = ()

    @cached_property
    def name(self) -> str:
        """The printed name, e.g. ``RO_II(C4,C5)``; new crossings by their numbers in
        the target."""
        if self.label is UNNAMED:
            raise ValueError("this move was found with successors(names=False)")
        new_number = {}
        if self.new_ids:
            renum = _numbering(self.walk)
            new_number = {x: renum[i] for x, i in self.new_ids}
        return operation_name(self.label if self.label is not None else self.term,
                              new_number)

    @cached_property
    def target(self) -> State:
        """The result renumbered by first appearance, in the orientation reached."""
        return walk_state(self.walk)

    @property
    def code(self) -> tuple[tuple[int, str, str], ...]:
        """:attr:`target`'s walk as ``(crossing, sign, layer)`` triples."""
        return self.target.passages

    @cached_property
    def key(self) -> tuple:
        """The target's :meth:`State.key`."""
        return walk_key(self.walk)

    @property
    def n(self) -> int:
        """Crossings of the target."""
        return len(self.walk) // 2


def walk_state(walk) -> State:
    """The state of a walk of ``(crossing, sign, layer)`` triples, renumbered by
    first appearance."""
    num = _numbering(walk)
    return State(tuple([passage(num[c], g, layer) for c, g, layer in walk]))


def _numbering(walk) -> dict[int, int]:
    """Crossing -> its number by first appearance in ``walk`` (as
    :meth:`State.numbering`, on ``(crossing, sign, layer)`` triples)."""
    num: dict[int, int] = {}
    for c, _, _ in walk:
        if c not in num:
            num[c] = len(num) + 1
    return num


@dataclass
class _Edit:
    """What the model says of one operation of one state."""

    #: the operation term and its label, as Symbols or (flat terms) as text
    term: clingo.Symbol | str | None = None
    type: str = ""
    kind: str = ""
    label: clingo.Symbol | str | None = None
    dels: set = field(default_factory=set)
    swaps: list = field(default_factory=list)
    ins: list = field(default_factory=list)
    signs: dict = field(default_factory=dict)
    region: list = field(default_factory=list)


#: seconds spent, summed over calls: "ground" (parsing and grounding), "solve", "python";
#: and the ground atoms and shown atoms of all calls ("atoms", "shown": measures of
#: the work that do not depend on the machine)
STATS = {"ground": 0.0, "solve": 0.0, "python": 0.0, "calls": 0, "atoms": 0, "shown": 0}


def _control(encoding: Encoding, facts: list[str], steps: list[int],
             parts=("state", "step", "name"), window: bool = False) -> clingo.Control:
    ctl = control()
    encoding.add_to(ctl, grasps="options" in parts, window=window)
    ctl.add("base", [], "\n".join(facts))
    # the built-in rules on a batch sized by CallSizer ground in some milliseconds:
    # here, and only here, grounding is not handed to the interruptible thread, whose
    # hand-over would cost more than 2 % of a network made of many such calls
    ground(ctl, [("base", [])] + [(part, [clingo.Number(t)]) for t in steps
                                  for part in parts], interruptible=bool(encoding.extra))
    return ctl


def _apply(passages: tuple, e: _Edit, top: int) -> tuple[list, dict]:
    """The walk after edit ``e``, as ``(crossing, sign, layer)`` triples, with the
    numbers given to new crossings (from ``top`` + 1 on)."""
    ps = list(passages)
    for k in sorted(e.swaps):  # swap positions k and k+1 (1-based)
        ps[k - 1], ps[k] = ps[k], ps[k - 1]
    if e.dels:
        dels = e.dels
        ps = [p for p in ps if p[0] not in dels]
    ids: dict[str, int] = {}
    if e.ins:
        for x in sorted({x for _, _, x, _ in e.ins}):  # new crossings, as text: new(1)
            ids[x] = top + len(ids) + 1
        # the inserted passages in walk order: by segment (after position k), then rank
        inserted = []
        for k, r, x, layer in e.ins:
            if x not in e.signs:  # only an extension's rule can leave one out
                raise KnotaspInputError(
                    f"an operation inserts the new crossing {x} and gives it no type: "
                    f"show new_sign(t,O,{x},G) with its ins/6 (docs/extending.md)",
                    kind="bad-extension", token="new_sign")
            inserted.append((k, r, (ids[x], e.signs[x], layer)))
        inserted.sort(key=lambda a: (a[0], a[1]))
        walk, done = [], 0
        for k, _, p in inserted:
            if k > done:
                walk.extend(ps[done:k])
                done = k
            walk.append(p)
        walk.extend(ps[done:])
        ps = walk
    return ps, ids


def named_region(state: State, region) -> tuple[tuple[str, str], ...]:
    """A crossing region's ``(role, segment number)`` pairs as ``(role, segment
    name)`` pairs of ``state``, in walk order."""
    m = len(state.passages)
    for role, k in region:
        if not 0 <= k <= m:  # only an extension's rule can show this (region/4)
            raise KnotaspInputError(
                f"region(t,O,{role},{k}) on {state.notation()}: segment K must be 0 to {m}",
                kind="bad-extension", token="region")
    return tuple((role, state.segment_name(k))
                 for role, k in sorted(region, key=lambda r: (r[1], r[0])))


def operation_name(sym: clingo.Symbol | str, new_number: dict[str, int]) -> str:
    """``ro_ii(4,5)`` -> ``RO_II(C4,C5)``.

    Number arguments are crossings of the source state; ``new(I)`` arguments are new
    crossings, named by their numbers in the target (``new_number``), in that order.
    A term may also be given as its text when its arguments are flat (numbers,
    constants, strings without commas or parentheses, ``new(I)``), as the model reader
    keeps it."""
    if isinstance(sym, str):
        return _text_name(sym) if not new_number else _text_new_name(sym, new_number)
    if not new_number:
        return _plain_name(sym)
    return _name(sym, new_number)


@lru_cache(maxsize=1 << 16)
def _plain_name(sym: clingo.Symbol) -> str:
    """The name of an operation that adds no crossing (the same in every state)."""
    return _name(sym, {})


@lru_cache(maxsize=1 << 16)
def _text_name(text: str) -> str:
    """:func:`_name` of a term given as text with flat arguments (``ro_ii(4,5)``)."""
    i = text.find("(")
    if i < 0:
        return text.upper()
    args = [f"C{a}" if a.lstrip("-").isdigit() else a for a in text[i + 1:-1].split(",")]
    return f"{text[:i].upper()}({','.join(args)})"


def _text_new_name(text: str, new_number: dict[str, int]) -> str:
    """:func:`_name` of a term given as text with flat or ``new(I)`` arguments."""
    i = text.find("(")
    if i < 0:
        return text.upper()
    args, new = [], []
    for a in text[i + 1:-1].split(","):
        if a.startswith("new("):
            new.append(_new_number(a, new_number, text))
        else:
            args.append(f"C{a}" if a.lstrip("-").isdigit() else a)
    args += [f"C{n}" for n in sorted(new)]
    return f"{text[:i].upper()}({','.join(args)})"


def _new_number(x: str, new_number: dict[str, int], label: str) -> int:
    """The number in the target of the new crossing ``x`` that a label names."""
    if x not in new_number:  # only an extension's label can name one
        raise KnotaspInputError(
            f"the label {label} names the new crossing {x}, which its operation does not "
            f"insert (it inserts {', '.join(sorted(new_number)) or 'none'}): a label/3 "
            "names the crossings of its operation's ins/6 (docs/extending.md)",
            kind="bad-extension", token=x)
    return new_number[x]


def _name(sym: clingo.Symbol, new_number: dict[str, int]) -> str:
    args = []
    new = []
    for a in sym.arguments:
        if a.type == clingo.SymbolType.Number:
            args.append(f"C{a.number}")
        elif a.type == clingo.SymbolType.Function and a.name == "new":
            new.append(_new_number(str(a), new_number, str(sym)))
        else:
            args.append(str(a))
    args += [f"C{n}" for n in sorted(new)]
    return sym.name.upper() + (f"({','.join(args)})" if args else "")


# -- reading the model ------------------------------------------------------------
# A large network's model has hundreds of thousands of shown atoms.  Walking each
# through clingo's Symbol API costs several calls into the C library per atom, so an
# atom is read from its text, ``name(t,O,...)``, when its operation term O has flat
# arguments and no strings (every built-in raveling and arranging operation); any
# other atom is read through the Symbol API.  Both give the same record.

def _edit(edits: list[dict], t: int, key: str) -> "_Edit":
    e = edits[t].get(key)
    if e is None:
        e = edits[t][key] = _Edit()
    return e


#: ``name(t,O,rest)`` where O is a constant or has flat arguments (numbers, constants,
#: strings without commas, quotes or parentheses, e.g. ``co_i(3,"+",a)``); one atom a
#: line, so that it also finds every atom of a model's text at once (``findall``)
_ATOM = re.compile(r'^(\w+)\((\d+),(\w+(?:\((?:[^()"\n]|"[^"(),\\\n]*")*\))?),([^\n]*)\)$',
                   re.M)
#: a label that can be named from its text: arguments that are numbers, constants,
#: strings without commas, quotes or parentheses, or new(I)
_LABEL = re.compile(r'\w+(?:\((?:[^()"]|new\(\d+\)|"[^"(),\\]*")*\))?$')


def _read_text(text: str, edits: list[dict]) -> bool:
    """Record the atom written ``text``; False if it needs the Symbol API."""
    m = _ATOM.match(text)
    return m is not None and _record(*m.groups(), edits)


def _record(name: str, t: str, key: str, rest: str, edits: list[dict]) -> bool:
    """Record an atom read from its text as ``name(t,key,rest)``; False if it needs
    the Symbol API."""
    try:
        if name == "op":
            ty, kind = rest.split(",")
            if ty[0] != '"':
                return False
            e = _edit(edits, int(t), key)
            e.type, e.kind, e.term = ty[1:-1], kind, key
        elif name == "label":
            if not _LABEL.match(rest):
                return False
            _edit(edits, int(t), key).label = rest
        elif name == "del":
            _edit(edits, int(t), key).dels.add(int(rest))
        elif name == "swap":
            _edit(edits, int(t), key).swaps.append(int(rest))
        elif name == "ins":
            kk, r, x, layer = rest.split(",")
            _edit(edits, int(t), key).ins.append((int(kk), int(r), x, layer))
        elif name == "new_sign":
            x, g = rest.rsplit(",", 1)
            _edit(edits, int(t), key).signs[x] = g[1:-1]
        elif name == "region":
            role, kk = rest.split(",")
            _edit(edits, int(t), key).region.append((role, int(kk)))
        else:
            return False
    except ValueError:
        return False
    return True


def _read_model(shown, edits: list[dict]) -> None:
    """Record every shown atom: all from one text where each is read from its text
    (the built-in operations' atoms), else one by one, as text or through the Symbol
    API."""
    found = _ATOM.findall(model_text(shown)) if shown else []
    if len(found) != len(shown):  # some atom has another form: one by one
        for sym in shown:
            if not _read_text(str(sym), edits):
                _read_symbol(sym, edits)
        return
    for i, groups in enumerate(found):
        if not _record(*groups, edits):
            _read_symbol(shown[i], edits)


def _read_symbol(sym: clingo.Symbol, edits: list[dict]) -> None:
    """Record one shown atom through the Symbol API (any term)."""
    args = sym.arguments
    if len(args) < 2 or args[0].type != clingo.SymbolType.Number:
        return
    e = _edit(edits, args[0].number, str(args[1]))
    name = sym.name
    if name == "op":
        e.type, e.kind, e.term = args[2].string, args[3].name, args[1]
    elif name == "label":
        e.label = args[2]
    elif name == "del":
        e.dels.add(args[2].number)
    elif name == "swap":
        e.swaps.append(args[2].number)
    elif name == "ins":
        e.ins.append((args[2].number, args[3].number, str(args[4]), args[5].name))
    elif name == "new_sign":
        e.signs[str(args[2])] = args[3].string
    elif name == "region":
        e.region.append((args[2].name, args[3].number))


def type_ranks(ctl: clingo.Control) -> dict:
    """The rank of each operation type (types.lp: ``type_rank/2``), and under ``None``
    the rank of every other type (``unranked/1``)."""
    ranks: dict = {a.symbol.arguments[0].string: a.symbol.arguments[1].number
                   for a in ctl.symbolic_atoms.by_signature("type_rank", 2)}
    ranks[None] = max((a.symbol.arguments[0].number
                       for a in ctl.symbolic_atoms.by_signature("unranked", 1)), default=0)
    return ranks


def successors(states: list[State], encoding: Encoding, fixed=(),
               regions: bool = False, window=None, names: bool = True) -> list[list[Move]]:
    """For each state, every applicable operation with its renumbered target; with
    ``regions``, also each operation's crossing region (program part region(t)).

    ``window``, if given, holds one ``(fewest, most)`` crossing count per state: the
    operations whose result has a count outside it are left out of the model
    (``window.lp``: a bounded search asks for no more; the rules still match them).  With
    ``names=False`` the ``name(t)`` parts are not grounded, and the moves have no
    :attr:`Move.name` (a search that only needs the states)."""
    t0 = time.perf_counter()
    facts = fixed_facts(fixed)
    for t, s in enumerate(states):
        state_facts(t, s, facts)
    if window is not None:
        facts.extend(f"window({t},{lo},{hi if hi is not None else 1 << 30})."
                     for t, (lo, hi) in enumerate(window))
    t1 = time.perf_counter()
    parts = ("state", "step") + (("name",) if names else ()) + (("region",) if regions else ())
    ctl = _control(encoding, facts, list(range(len(states))), parts, window is not None)
    t2 = time.perf_counter()
    edits: list[dict] = [dict() for _ in states]
    ranks = type_ranks(ctl)
    with ctl.solve(yield_=True) as handle:
        model = next(iter(handle), None)
        t3 = time.perf_counter()
        if model is None:
            raise KnotaspInputError("the rules have no model for these states: an "
                                    "extension file may hold a constraint that fails",
                                    kind="bad-encoding", source=", ".join(encoding.extra)
                                    or None)
        shown = model.symbols(shown=True)
        checked = _Checker(encoding, states) if encoding.extra else None
        if checked is None:
            _read_model(shown, edits)
        else:  # an extension's atoms are checked one by one
            for sym in shown:
                text = str(sym)
                if checked.wants(text):
                    checked.atom(sym)
                    _read_symbol(sym, edits)
                elif not _read_text(text, edits):
                    _read_symbol(sym, edits)
    result = []
    for t, (s, per) in enumerate(zip(states, edits)):
        moves = []
        top = max((p.crossing for p in s.passages), default=0)
        for key, e in per.items():
            if not e.type:
                continue  # effect atoms of an operation that is not applicable
            mine = checked is not None and checked.mine(e.term)
            if mine:
                checked.signs(t, e)
            walk, new_ids = _apply(s.passages, e, top)
            if mine:
                checked.result(t, e, walk)
            region = named_region(s, e.region) if e.region else ()
            moves.append(Move(e.type, e.kind, tuple(walk), key, region,
                              ranks.get(e.type, ranks[None]),
                              (e.label or e.term) if names else UNNAMED,
                              tuple(new_ids.items())))
        moves.sort(key=lambda m: m.term)
        result.append(moves)
    t4 = time.perf_counter()
    STATS["ground"] += t2 - t1
    STATS["solve"] += t3 - t2
    STATS["python"] += (t1 - t0) + (t4 - t3)
    STATS["calls"] += 1
    STATS["atoms"] += len(ctl.symbolic_atoms)
    STATS["shown"] += len(shown)
    return result



#: the operation types (with their rule files) already warned of as changing nothing
_SAID_UNCHANGED: set = set()


class _Checker:
    """The checks of an extension's atoms and results (knotasp/rules/extension_check.py),
    for one successors() call: each fault is bad input naming the rule."""

    def __init__(self, encoding: Encoding, states: list[State]):
        from . import extension_check
        self.ec = extension_check
        self.states = states
        self.files = [f for f in encoding.files()
                      if f[2] is not None or f[0].startswith("extensions/")]
        self.shape = [(len(s.passages), {p.crossing for p in s.passages}) for s in states]
        #: each state's key, to tell a result that is the state itself
        self.keys = [walk_key(s.passages) for s in states]
        # the operations the extension's rules can show atoms of: by the functor of
        # their operation term, or (a rule whose term is a variable) of every one
        self.functors: dict = {}
        for name, text, path in self.files:
            for pred, functor, _ in self.ec.rules(name, text, path):
                self.functors.setdefault(pred, set()).add(functor)
        effects = set().union(*(self.functors.get(p, set())
                                for p in ("op", "del", "swap", "ins", "new_sign")))
        self.every = None in effects
        self.effects = effects

    def wants(self, text: str) -> bool:
        """Whether the shown atom written ``text`` is one the extension's rules may
        derive (the built-in operations' atoms are proven well formed)."""
        i = text.find("(")
        functors = self.functors.get(text[:i])
        if not functors:
            return False
        if None in functors:
            return True
        rest = text[text.find(",", i) + 1:]
        j = min((k for k in (rest.find("("), rest.find(",")) if k >= 0), default=len(rest))
        return rest[:j] in functors

    def mine(self, term) -> bool:
        """Whether the result of the operation ``term`` is to be checked."""
        if self.every:
            return True
        t = str(term)
        return t.split("(", 1)[0] in self.effects

    def _raise(self, fault, t: int, term) -> None:
        functor = term.name if isinstance(term, clingo.Symbol) and \
            term.type == clingo.SymbolType.Function else str(term).split("(")[0]
        raise self.ec.fault_error(self.files, fault, functor, str(term),
                                  self.states[t].notation()) from None

    def atom(self, sym: clingo.Symbol) -> None:
        args = sym.arguments
        if len(args) < 2 or args[0].type != clingo.SymbolType.Number \
                or not 0 <= args[0].number < len(self.states):
            return
        t = args[0].number
        try:
            self.ec.check_atom(sym, *self.shape[t])
        except self.ec.ExtensionFault as fault:
            self._raise(fault, t, args[1])

    def signs(self, t: int, e: "_Edit") -> None:
        """Before the edit is applied: every new crossing is given a type."""
        missing = sorted({x for _, _, x, _ in e.ins if x not in e.signs})
        if missing:
            self._raise(self.ec.ExtensionFault(
                "ins", f"the new crossing {missing[0]} has no new_sign"), t, e.term)

    def result(self, t: int, e: "_Edit", walk) -> None:
        """After it: the result is a state, and a real rope; one that is the state
        itself is warned of (once an operation type)."""
        why = self.ec.check_result(walk)
        if why is not None:
            self._raise(self.ec.ExtensionFault("ins" if e.ins else "del", why), t, e.term)
        key = walk_key(walk)
        if key == self.keys[t]:
            self._unchanged(t, e)
        if key not in _REALIZABLE:
            from ..model.planarity import is_realizable
            if len(_REALIZABLE) > 200_000:
                _REALIZABLE.clear()
            _REALIZABLE[key] = is_realizable(walk_state(walk))
        if not _REALIZABLE[key]:
            self._raise(self.ec.ExtensionFault(
                "op", f"the result {walk_state(walk).notation()} is not a real rope (its "
                      "rotation system is not planar)"), t, e.term)

    def _unchanged(self, t: int, e: "_Edit") -> None:
        """Warn of an operation whose result is the state it started from (once an
        operation type and its rule files)."""
        said = (e.type, tuple(f[0] for f in self.files))
        if said in _SAID_UNCHANGED:
            return
        _SAID_UNCHANGED.add(said)
        functor = str(e.term).split("(")[0]
        source, line = self.ec.locate(self.files, "op", functor)
        where = f"{source}:{line}: " if source else ""
        print(f"knotasp: {where}warning: the operation {e.term} on "
              f"{self.states[t].notation()} changes nothing (a transition from the "
              "state to itself): are its del/swap/ins atoms misspelt?", file=sys.stderr)


#: planarity of the results of extension operations, by walk key (a network meets
#: one result from many states)
_REALIZABLE: dict = {}


#: ground atoms of one clingo call of a large batch: about 0.05 s, and the call's
#: memory (under 100 MB) is freed before the next one; a call costs 3 to 6 ms besides
CALL_ATOMS = 100_000


class CallSizer:
    """How many states to give one clingo call, so that each call grounds about
    ``atoms`` atoms: learnt per encoding from the calls so far (ground atoms per
    state); an encoding not seen yet gets ``first`` states.  The sizes depend on the
    rules and the states only, not on the machine."""

    def __init__(self, atoms: int = CALL_ATOMS, first: int = 8, most: int = 2000):
        self.atoms, self.first, self.most = atoms, first, most
        self._seen: dict = {}  # encoding -> [states, atoms]

    def per_state(self, encoding: Encoding) -> float | None:
        """Ground atoms per state of ``encoding`` so far (``None``: not seen)."""
        n, atoms = self._seen.get(encoding, (0, 0))
        return atoms / n if n else None

    def size(self, encoding: Encoding) -> int:
        """States for the next call with ``encoding``."""
        per = self.per_state(encoding)
        if per is None:
            return self.first
        return max(1, min(self.most, int(self.atoms / max(per, 1.0))))

    def record(self, encoding: Encoding, states: int, atoms: int) -> None:
        """A call of ``states`` states under ``encoding`` grounded ``atoms`` atoms."""
        seen = self._seen.setdefault(encoding, [0, 0])
        seen[0] += states
        seen[1] += atoms


def _grasps_of(s: clingo.Symbol) -> frozenset:
    """A grasp set term, ``one(K,M,D)`` or ``two(K1,M1,D1,K2,M2,D2)``, as a set of
    ``(segment number, motion term, direction)``."""
    a = s.arguments
    return frozenset((a[i].number, a[i + 1].name, a[i + 2].string)
                     for i in range(0, len(a), 3))


def _chosen_model(items: list[tuple[State, str]], encoding: Encoding, fixed=(),
                  more=()) -> list[clingo.Symbol]:
    """The atoms of the one model of the grasp rules for each ``(state, operation
    term)`` as the operation chosen at step t (program parts up to options(t), and
    ``more``)."""
    facts = fixed_facts(fixed)
    for t, (s, term) in enumerate(items):
        state_facts(t, s, facts)
        facts.append(f"chosen({t},{term}).")
    ctl = _control(encoding, facts, list(range(len(items))),
                   ("state", "step", "region", "options", *more))
    with ctl.solve(yield_=True) as handle:
        model = next(iter(handle), None)
        return list(model.symbols(atoms=True)) if model else []


def table_key(kind: str, args) -> tuple:
    """A realizability table's entry as a tuple: ``kind`` (``one`` or ``two``) and the
    entry's arguments, strings as their text and constants as their names."""
    return (kind, *(a.string if a.type == clingo.SymbolType.String else a.name
                    for a in args))


def grasp_sets(items: list[tuple[State, str]], encoding: Encoding, fixed=()
               ) -> list[list[tuple[int, frozenset]] | None]:
    """For each ``(state, operation term)``, the grasp sets that perform the
    operation (grasp/options.lp, program part options(t)): ``(realizability in
    percent, grasps)`` pairs, or ``None`` when its type has no realizability entries
    (not graded).  One clingo call for all."""
    out: list = [[] for _ in items]
    graded = set()
    for sym in _chosen_model(items, encoding, fixed):
        if sym.name == "option" and len(sym.arguments) == 3:
            t, opt, v = sym.arguments
            out[t.number].append((v.number, _grasps_of(opt)))
        elif sym.name == "graded" and len(sym.arguments) == 1:
            graded.add(sym.arguments[0].number)
    return [sorted(o, key=lambda x: (-x[0], sorted(x[1]))) if t in graded else None
            for t, o in enumerate(out)]


def grasp_entries(items: list[tuple[State, str]], encoding: Encoding, fixed=()
                  ) -> list[list[tuple[tuple, frozenset, int]]]:
    """For each ``(state, operation term)``, every grasp set the realizability table
    has an entry for, value 0 too (``entry/4`` of grasp/options.lp, its part
    ``entries(t)``): ``(entry,
    grasps, value)``, where ``entry`` is the table's own key, ``("one", Ty, Ki, R, M,
    D)`` or ``("two", Ty, Ki, R1, M1, D1, R2, M2, D2)``, ``grasps`` as in
    :func:`grasp_sets` and ``value`` the set's realizability in percent (0 when it
    is no option).  One clingo call for all; what ``knotasp calibrate`` tries."""
    entries: list[dict] = [dict() for _ in items]
    values: list[dict] = [dict() for _ in items]
    for sym in _chosen_model(items, encoding, fixed, ("entries",)):
        if sym.name == "entry" and len(sym.arguments) == 4:
            t, opt, e, v = sym.arguments
            key = table_key(e.name, e.arguments)
            # a set of two entries (its segment has two roles) is the higher one's
            grasps, have = _grasps_of(opt), entries[t.number]
            if grasps not in have or v.number > have[grasps][1]:
                have[grasps] = (key, v.number)
        elif sym.name == "option" and len(sym.arguments) == 3:
            t, opt, v = sym.arguments
            values[t.number][_grasps_of(opt)] = v.number
    return [sorted(((key, g, values[t].get(g, 0)) for g, (key, _) in e.items()),
                   key=lambda x: (x[0], sorted(x[1])))
            for t, e in enumerate(entries)]


@contextmanager
def no_cyclic_gc():
    """Pause Python's cyclic garbage collector while successors are read in bulk.  A
    network or an explicit search allocates hundreds of thousands of small tuples
    (walks and keys) and no reference cycles, so reference counting frees
    everything, and the collector's passes only cost time: about a sixth of the
    whole on a 7500-state network, and a full pass over a long-lived process's
    objects can stall a search for a second."""
    enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if enabled:
            gc.enable()
