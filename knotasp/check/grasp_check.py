"""Replaying a plan's grasps and unit motions with the encodings (``check-plan``).

Once a plan's states and operations replay (:mod:`knotasp.check.validate`), its
grasps are checked with the planning encodings themselves: at each step the moving
grasps must be one of the operation's grasp sets (``grasp/options.lp``), no step may
need more manipulators than the task has, and the whole plan, operations and grasps
fixed by assumptions, must be a model of ``plan/grasps.lp`` over the plan's own
states (``plan/network.lp`` on a network of one path): a grasp held still must be on
a piece of rope held before, outside the operation's crossing region.  The model
then gives N_c, max N_m and the realizability, which must agree with any the plan
states.
"""

from __future__ import annotations

import re

import clingo

from ..manipulation.plans import (
    MOTION_NAMES,
    GraspModel,
    Plan,
    Step,
    motion_name,
    with_grasps,
)
from ..model.state import State
from ..rules.encoding import Encoding
from ..rules.successors import grasp_sets
from ..search.over_network import network_program, path_network
from ..search.problem import grasped_segments
from ..words import count

_MOTION = re.compile(r"([TR]_[cp])([+-])")
_TERMS = {v: k for k, v in MOTION_NAMES.items()}


class GraspError(Exception):
    """A grasp claim that does not hold: ``step`` (1-based) and a message."""

    def __init__(self, step: int | None, message: str):
        super().__init__(message)
        self.step = step
        self.message = message


def _parse_motion(text: str, step: int) -> tuple[str, str]:
    m = _MOTION.fullmatch(text or "")
    if not m:
        raise GraspError(step, f"step {step}: unknown unit motion {text!r}: expected one of "
                               "T_c+, T_c-, T_p+, T_p-, R_c+, R_c-, R_p+, R_p-")
    return _TERMS[m.group(1)], m.group(2)


def _segment(state: State, name: str, step: int) -> int:
    names = state.segments()
    if name not in names:
        raise GraspError(step, f"step {step}: {name} is not a segment of {state} "
                               f"(segments: {', '.join(names)})")
    return names.index(name)


def check_grasps(seq: list[State], terms: list[list[str]], claims: list[list[dict]],
                 encoding: Encoding, fixed=(), grasped=(), manipulators: int | None = None,
                 stated: dict | None = None, operations: list[str] | None = None) -> dict:
    """Check the grasps ``claims[t]`` (``{"segment", "motion"}``; motion ``None`` for
    a grasp held still) of a plan whose states ``seq`` replay, ``terms[t]`` being the
    operations (terms) that step t may stand for: one name with the same result.
    Returns the plan's ``N_c``, ``N_m`` and ``realizability``; raises
    :class:`GraspError` at the first claim that does not hold."""
    n = len(terms)
    items = [(seq[t], term) for t, ts in enumerate(terms) for term in ts]
    flat = dict(zip(items, grasp_sets(items, encoding, fixed)))
    # per step: the grasp sets of any of its operations; None if none is graded
    sets = []
    for t, ts in enumerate(terms):
        graded = [flat[(seq[t], term)] for term in ts if flat[(seq[t], term)] is not None]
        sets.append([x for g in graded for x in g] if graded else None)
    # the plan as a network of one path (plan/network.lp): its states are known, so
    # only its operations' grasps are ground, not every operation of every state a
    # plan of n steps could reach
    ctl, _, _ = network_program(path_network(seq, terms), encoding, fixed,
                                max(s.n for s in seq), grasped_segments(seq[0], grasped),
                                manipulators)
    atoms = ctl.symbolic_atoms

    def at_step(name, arity, t):
        return [a.symbol for a in atoms.by_signature(name, arity)
                if a.symbol.arguments[0].number == t]

    assume = []
    for t, claim in enumerate(claims[:n]):
        step = t + 1
        state = seq[t]
        moving, still = set(), set()
        for g in claim:
            k = _segment(state, g.get("segment"), step)
            if g.get("motion") is None:
                still.add(k)
            else:
                moving.add((k, *_parse_motion(g["motion"], step)))
        options = [g for _, g in sets[t] or ()]
        names = state.segments()
        op = operations[t] if operations else "the operation"

        def show(gs):
            return " + ".join(f"{motion_name(m, d)} of {names[k]}" for k, m, d in sorted(gs))

        if sets[t] is None and moving:
            raise GraspError(step, f"step {step}: the operation's type has no grasp data, "
                                   f"so no grasp can perform {op}")
        if sets[t] is not None and moving not in options:
            listed = "; ".join(sorted(show(o) for o in options))
            raise GraspError(step, f"step {step}: {show(moving) or 'no grasp'} does not "
                                   f"perform {op} (grasp sets of realizability > 0: "
                                   f"{listed})")
        if manipulators is not None and len(moving) + len(still) > manipulators:
            raise GraspError(step, f"step {step}: needs "
                                   f"{count(len(moving) + len(still), 'manipulator')}, the "
                                   f"task has {manipulators}")
        for s in at_step("moved_by", 4, t):
            a = s.arguments
            assume.append((s, (a[1].number, a[2].name, a[3].string) in moving))
        for s in at_step("hold", 2, t):
            assume.append((s, s.arguments[1].number in still))
        for k in still:
            if clingo.Function("hold", [clingo.Number(t), clingo.Number(k)]) not in atoms:
                raise GraspError(step, f"step {step}: {names[k]} is held still, but no "
                                       f"grasp is on that piece of rope or it is in the "
                                       f"operation's crossing region")
    found = []
    # the plan's grasps are fixed; where a grasp goes when its segment splits is not,
    # so take the placement the criteria prefer (fewest N_c)
    ctl.configuration.solve.opt_mode = "opt"
    res = ctl.solve(assumptions=assume, on_model=lambda m: found.append(m.symbols(shown=True)))
    if not res.satisfiable:
        # the network holds the plan's operations only: with no grasps fixed, it has
        # a model unless the rule files contradict each other
        if not ctl.solve().satisfiable:
            raise GraspError(None, "the planning rules (encodings/plan/) admit no plan with "
                                   "these operations and states, although each step "
                                   "replays; the rule files disagree with each other")
        raise GraspError(None, "the grasps do not carry over from step to step: a grasp "
                               "held still must be on a piece of rope held before, outside "
                               "the operation's crossing region, within the manipulator limit")
    gm = GraspModel()
    for s in found[-1]:
        gm.add(s)
    # the criteria as a plan reports them (manipulation.Plan)
    graded = with_grasps(Plan(seq, [Step(name, "", "") for name in operations or
                                    ["?"] * n]), gm)
    got = {"N_c": graded.N_c, "N_m": graded.N_m, "realizability": graded.realizability}
    for key, value in (stated or {}).items():
        if value is not None and key in got and abs(value - got[key]) > 1e-9:
            raise GraspError(None, f"the plan says {key} = {value:g}, its grasps give "
                                   f"{got[key]:g}")
    return got
