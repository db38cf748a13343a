"""Crossing states (docs/model.md section 1) and their identity (section 2).

A state is the walk along the rope from ``E_l`` to ``E_r``: a tuple of
:class:`Passage` objects, each crossing met twice.  A passage carries the
crossing number, the crossing type (``+``/``-``, the paper's left/right-hand
helix, the same at both passages) and the layer (``a`` above, ``b`` below).

Identity: two states are the same when they agree after renumbering by first
appearance, or after renumbering and flipping every layer (turning the rope
over).  :meth:`State.key` is a hashable canonical key; :meth:`State.canonical`
the canonical state.  The flip decides identity only: a state keeps the
orientation it was given.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass
from functools import cached_property, lru_cache
from typing import NamedTuple

SIGNS = ("+", "-")
LAYERS = ("a", "b")
FLIP = {"a": "b", "b": "a", None: None, "": ""}


def _upstairs(module: str, name: str):
    """The one way up from this floor (docs/architecture.md).  A state's codes
    (:meth:`State.from_code`, :meth:`State.to_code`) and its picture in a notebook
    (:meth:`State._repr_svg_`) are conveniences on the class a user holds, but the work
    is done by modules that build on this one (``model.formats``, ``drawing.picture``);
    they are imported by name when first used, so that no import goes up and no
    import circle forms.  tests/test_layout.py allows these three calls and no other."""
    return getattr(importlib.import_module(module), name)


def code_key(code: tuple) -> tuple:
    """The identity key of a renumbered walk given as ``(crossing, sign, layer)``
    triples (layer ``""`` when unknown): the smaller of its code and its flip's.

    The two differ only in layers, so the first known layer decides: the code whose
    first known layer is ``a`` is the smaller one."""
    for _, _, layer in code:
        if layer:
            if layer == "a":
                return code
            return tuple((c, g, FLIP[layer]) for c, g, layer in code)
    return code


def walk_key(walk) -> tuple:
    """The identity key (docs/model.md section 2) of a walk of ``(crossing, sign, layer)``
    triples with any crossing numbers: :func:`code_key` of the walk renumbered by
    first appearance, in one pass when the first layer is known (a network's case)."""
    num: dict[int, int] = {}
    first = walk[0][2] if walk else "a"
    if first == "a":
        return tuple([(num.setdefault(c, len(num) + 1), g, layer) for c, g, layer in walk])
    if first == "b":
        return tuple([(num.setdefault(c, len(num) + 1), g, FLIP[layer])
                      for c, g, layer in walk])
    return code_key(tuple((num.setdefault(c, len(num) + 1), g, layer or "")
                          for c, g, layer in walk))


class Passage(NamedTuple):
    """One passage of the rope through crossing ``crossing`` (a named triple, so a
    walk is cheap to build and compares as its ``(crossing, sign, layer)`` code)."""

    crossing: int
    sign: str
    layer: str | None = None

    def token(self) -> str:
        """The passage in paper notation, e.g. ``C1+a``."""
        return f"C{self.crossing}{self.sign}{self.layer or ''}"


@lru_cache(maxsize=4096)
def passage(crossing: int, sign: str | None, layer: str | None) -> Passage:
    """``Passage(crossing, sign, layer)``, one shared object per value: the states of a
    large network hold millions of passages, of few different values."""
    return Passage(crossing, sign, layer)


@dataclass(frozen=True)
class State:
    """A crossing state: the passages met from ``E_l`` to ``E_r``."""

    passages: tuple[Passage, ...] = ()

    # -- construction -------------------------------------------------------------
    @classmethod
    def from_tuples(cls, items) -> "State":
        """Build from ``(crossing, sign, layer)`` triples."""
        return cls(tuple([passage(int(c), s, l) for c, s, l in items]))

    # -- basic facts ---------------------------------------------------------------
    @property
    def n(self) -> int:
        """Number of crossings."""
        return len(self.passages) // 2

    def __len__(self) -> int:
        return len(self.passages)

    def has_layers(self) -> bool:
        return all(p.layer is not None for p in self.passages)

    def positions(self) -> dict[int, tuple[int, int]]:
        """Crossing -> its two positions in the walk (1-based, ``E_l`` is 0)."""
        seen: dict[int, list[int]] = {}
        for i, p in enumerate(self.passages, start=1):
            seen.setdefault(p.crossing, []).append(i)
        return {c: (v[0], v[1]) for c, v in seen.items()}

    # -- identity ------------------------------------------------------------------
    def numbering(self) -> dict[int, int]:
        """Crossing -> its number 1..n by first appearance from ``E_l``."""
        new: dict[int, int] = {}
        for p in self.passages:
            if p.crossing not in new:
                new[p.crossing] = len(new) + 1
        return new

    def renumbered(self, numbering: dict[int, int] | None = None) -> "State":
        """Crossings numbered 1..n by first appearance from ``E_l``."""
        new = self.numbering() if numbering is None else numbering
        return State(tuple(passage(new[p.crossing], p.sign, p.layer) for p in self.passages))

    def flipped(self) -> "State":
        """The rope turned over: every layer swapped, walk and types kept."""
        return State(tuple(Passage(p.crossing, p.sign, FLIP[p.layer]) for p in self.passages))

    def mirrored(self) -> "State":
        """The mirror image (through the plane of the drawing): every layer swapped
        and every type changed.  (Up to a flip, every type changed.)"""
        other = {"+": "-", "-": "+"}
        return State(tuple(Passage(p.crossing, other.get(p.sign, p.sign),
                                   FLIP[p.layer] if p.layer else p.layer)
                           for p in self.passages))

    def reversed(self) -> "State":
        """The rope read from its other end: the passages in reverse order, renumbered;
        types and layers kept (a crossing's sign does not depend on which way both
        strands run)."""
        return State(tuple(reversed(self.passages))).renumbered()

    def _code(self) -> tuple:
        return tuple((p.crossing, p.sign, p.layer or "") for p in self.passages)

    def canonical(self) -> "State":
        """The canonical representative: renumbered, and of the two orientations
        the one whose code is smaller (``a`` < ``b``)."""
        r = self.renumbered()
        f = r.flipped()
        return r if r._code() <= f._code() else f

    @cached_property
    def _key(self) -> tuple:
        return walk_key(self.passages)

    def key(self) -> tuple:
        """A hashable key; equal keys mean the same state (docs/model.md section 2).
        It is the code of :meth:`canonical`, computed once per state."""
        return self._key

    def same_as(self, other: "State") -> bool:
        return self.key() == other.key()

    # -- names ---------------------------------------------------------------------
    def notation(self) -> str:
        """Paper notation with layers, e.g. ``E_l-C1+a-C2+b-...-E_r``."""
        return "-".join(["E_l", *(p.token() for p in self.passages), "E_r"])

    def __repr__(self) -> str:
        return f"State({self.notation()!r})"

    @classmethod
    def from_code(cls, code: str, format: str, cut: int | None = None) -> "State":
        """The state of a knot code (``"paper"``, ``"ext-gauss"``, ``"gauss"``,
        ``"pd"``, ``"dt"``; docs/formats.md)."""
        return _upstairs("knotasp.model.formats", "from_code")(code, format, cut)

    def to_code(self, format: str) -> str:
        """This state as a knot code (docs/formats.md)."""
        return _upstairs("knotasp.model.formats", "to_code")(self, format)

    def _repr_svg_(self):
        """Its drawing, in a notebook (None without matplotlib: text only)."""
        if not self.has_layers():
            return None
        try:
            return _upstairs("knotasp.drawing.picture", "svg")(self)
        except Exception:  # no drawing extra, or a state too large to draw
            return None

    def __str__(self) -> str:
        return self.notation()

    def element_name(self, position: int) -> str:
        """Name of walk element ``position`` inside a segment name: ``l``, ``r`` or ``3b``."""
        if position == 0:
            return "l"
        if position == len(self.passages) + 1:
            return "r"
        p = self.passages[position - 1]
        return f"{p.crossing}{p.layer or ''}"

    def segment_name(self, k: int) -> str:
        """Name of segment ``k`` (between walk positions k and k+1): ``L_{1b,2a}``."""
        return f"L_{{{self.element_name(k)},{self.element_name(k + 1)}}}"

    def segments(self) -> list[str]:
        """The 2n+1 segment names, in walk order."""
        return [self.segment_name(k) for k in range(len(self.passages) + 1)]
