"""The replay check: each step of a found plan named, and checked, by the successor
rules.

A plan's model gives the operation term done at each step (``do/2``) and the state
after it, but not the operation's printed name nor the other operations that make
the same step: the search never grounds the ``name(t)`` parts, which would cost it
time for every operation a step could hold.  So once a plan is found, the distinct
states it passes through are given, in one batch, to :func:`knotasp.rules.successors`,
which applies the same rule files to known states (cheap: no step is unknown).
For each step this

* checks that the operation done is among the successors of the state and leads
  to the next state: the planning effects (``plan/effects.lp``) agree with the
  operation files' own edit, so a plan never prints a step that does not replay;
* names the step by that operation, and lists the other operations making the same
  step (RO_I(C1) and RO_IV(C1) both delete a loop at a free end) as alternatives;
* gives the operation's crossing region, where the plan has no grasps to show it.

This is the only second clingo call after a search, and it grounds only the kinds
the steps can be (:func:`naming_encoding`).
"""

from __future__ import annotations

from dataclasses import replace

from ..errors import KnotaspError
from ..manipulation.plans import Plan, Step, with_grasps
from ..model.state import State
from ..rules.encoding import Encoding
from ..rules.successors import successors


def name_steps(states: list[State], done: dict[int, str] | None, encoding: Encoding,
               fixed=(), regions: bool = True, moves: list | None = None) -> Plan:
    """The plan through ``states``, each step named by the successor rules.

    The operation done at step t (its term ``done[t]``) must be among the successors
    of ``states[t]`` and lead to ``states[t+1]``, else the plan does not replay and
    this raises (an internal error: the planning effects and the operation files
    disagree).  With ``done=None`` (a plan found backwards) some successor must lead
    there, and the one of lowest type rank (types.lp) names the step, as the paper
    does.  With ``regions``, each step gets its operation's crossing region.
    ``moves``, if given, are the successors of ``states[:-1]`` already computed (see
    :func:`name_all`)."""
    steps = []
    if moves is None:
        moves = successors(states[:-1], naming_encoding(encoding, [states]), fixed,
                           regions=regions)
    for t, here in enumerate(moves):
        key = states[t + 1].key()
        same = sorted((m for m in here if m.key == key),
                      key=lambda m: (m.rank, m.name))
        if done is not None:
            same.sort(key=lambda m: m.term != done[t])
        if not same or (done is not None and same[0].term != done[t]):
            raise KnotaspError(f"internal error: step {t + 1} of the plan does not replay "
                               f"({states[t]} -> {states[t + 1]})")
        best = same[0]
        others = dict.fromkeys(m.name for m in same[1:] if m.name != best.name)
        steps.append(Step(best.name, best.type, best.kind, tuple(others), best.region))
    return Plan(states, steps)


def naming_encoding(encoding: Encoding, sequences) -> Encoding:
    """The encoding restricted to the kinds the steps of ``sequences`` can be: an
    operation that makes a step from n to n' crossings is raveling (n' < n),
    arranging (n' = n) or crossing (n' > n), so the operations making the same step
    are all of one kind, and naming needs no other (extension files stay)."""
    needed = set()
    for states in sequences:
        for a, b in zip(states, states[1:]):
            needed.add("raveling" if b.n < a.n else "arranging" if b.n == a.n else "crossing")
    return replace(encoding, kinds=tuple(k for k in encoding.kinds if k in needed), ops=None)


def name_all(found: list, encoding: Encoding, fixed) -> list[Plan]:
    """The found plans, ``(states, done, grasps, cost)`` each, as :class:`Plan` with
    their grasps: one replay check for the distinct states of all of them."""
    distinct: dict = {}
    for states, *_ in found:
        for s in states[:-1]:
            distinct.setdefault(s, None)
    order = list(distinct)
    regions = any(gm is None for _, _, gm, _ in found)
    enc = naming_encoding(encoding, [states for states, *_ in found])
    moves = dict(zip(order, successors(order, enc, fixed, regions=regions))) if order else {}
    out = []
    for states, done, gm, cost in found:
        p = name_steps(states, done, encoding, fixed, moves=[moves[s] for s in states[:-1]])
        out.append(with_grasps(p, gm, cost) if gm is not None else p)
    return out
