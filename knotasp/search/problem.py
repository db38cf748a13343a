"""A planning task as facts for the planning encodings (plan/goal.lp, plan/grasps.lp),
and what the crossing counts alone rule out."""

from __future__ import annotations

from ..model.state import State
from ..rules.encoding import Encoding, fixed_facts, state_facts
from ..words import count


def target_facts(i: int, state: State, out: list[str]) -> None:
    """Append the facts of ``state`` as target ``i`` (see plan/goal.lp)."""
    out.append(f"target({i},{len(state.passages)}).")
    pos = state.positions()
    for k, p in enumerate(state.passages, start=1):
        a, b = pos[p.crossing]
        out.append(f"t_pair({i},{k},{b if k == a else a}).")
        out.append(f"t_layer({i},{k},{p.layer}).")
        out.append(f't_sign({i},{k},"{p.sign}").')


def default_max_crossings(initial: State, targets) -> int:
    """The default crossing bound: the most crossings among the task's states."""
    return max(s.n for s in [initial, *targets])


def problem_facts(initial: State, targets: list[State], fixed, max_crossings: int,
                  grasped=(), manipulators: int | None = None) -> list[str]:
    """Facts of a planning problem: the state at 0, the targets in order (the last,
    the goal, may be a list of alternative goals), fixed ends,
    the crossing bound, the initial grasps (segment numbers of ``initial``) and the
    manipulator limit."""
    facts = fixed_facts(fixed)
    facts.append(f"max_len({2 * max_crossings}).")
    state_facts(0, initial.renumbered(), facts)
    *vias, goal = targets
    for i, s in enumerate(vias, start=1):
        target_facts(i, s, facts)
    g = len(targets)
    if isinstance(goal, list):   # alternative goals: targets g+1, g+2, ... (goal.lp)
        for j, s in enumerate(goal, start=g + 1):
            target_facts(j, s, facts)
            facts.append(f"alternative({g},{j}).")
    else:
        target_facts(g, goal, facts)
    facts.append(f"goal({g}).")
    facts.extend(f"grasped({k})." for k in grasped)
    if manipulators is not None:
        facts.append(f"manipulators({manipulators}).")
    return facts


def grasped_segments(state: State, grasped) -> list[int]:
    """The knot file's ``grasped`` entries (ends or segment names) as segment numbers
    of ``state``: an end is the segment at that end."""
    names = state.segments()
    out = []
    for g in grasped:
        k = 0 if g == "left" else len(names) - 1 if g == "right" else names.index(g)
        if k not in out:
            out.append(k)
    return out


def impossible_reason(initial: State, targets: list[State], encoding: Encoding,
                      fixed=()) -> str | None:
    """Why no plan can exist, from the crossing counts and the knot type; ``None``
    if it may exist.

    Without crossing operations no operation adds a crossing, without raveling
    operations none removes one.  With both ends fixed no type IV operation applies
    (each moves an end), and types I to III keep the knot type of the rope's
    closure, so a target whose closure is another knot cannot be reached at any
    length.  Extension files may do anything, so with extensions nothing is
    concluded."""
    if encoding.extra:
        return None
    names = ["the initial state", *(f"via state {i}" for i in range(1, len(targets))),
             "the goal"]
    states = [initial, *targets]
    legs = list(zip(states, names, states[1:], names[1:]))  # each target from the one before
    if {"left", "right"} <= set(fixed):
        for prev, prev_name, s, name in legs:
            from ..model.invariants import knot_type_difference
            why = knot_type_difference(prev, s)
            if why:
                return (f"both ends are fixed, so only operations of types I to III apply, "
                        f"and they keep the knot type of the rope's closure; {prev_name} "
                        f"and {name} close to different knots ({why})")
    ops = ",".join(encoding.kinds)
    for prev, prev_name, s, name in legs:
        if s.n > prev.n and "crossing" not in encoding.kinds:
            return (f"{name} has {count(s.n, 'crossing')} and {prev_name} {prev.n}; only crossing "
                    f"operations add crossings, and ops={ops} has none")
        if s.n < prev.n and "raveling" not in encoding.kinds:
            return (f"{name} has {count(s.n, 'crossing')} and {prev_name} {prev.n}; only raveling "
                    f"operations remove crossings, and ops={ops} has none")
    return None
