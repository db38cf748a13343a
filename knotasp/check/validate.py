"""Replaying a plan with the encodings, step by step (as VAL does for PDDL).

A plan is a list of operation names in paper notation (``RO_IV(C3)``), optionally
with the state expected after each step.  Each step is checked against the
successors that the same encodings give for the current state (one clingo call per
step); the first step that does not apply, or that does not give the stated state,
is reported.  At the end the goal must be reached, after the via states in order.
When the plan lists each step's grasps (``"steps": [{"grasps": [...]}]``, as
``knotasp solve --format json`` writes them), they are checked too
(:mod:`knotasp.check.grasp_check`).
"""

from __future__ import annotations

import json
from dataclasses import dataclass

from ..errors import KnotaspInputError, reading
from ..model.knotfile import KnotTask
from ..model.notation import parse_state
from ..model.opname import label_key, op_key
from ..model.planarity import infer_layers
from ..model.state import State
from ..rules.encoding import Encoding
from ..rules.successors import successors
from ..words import count
from .grasp_check import GraspError, check_grasps


@dataclass
class Verdict:
    """The outcome of a replay: ``valid``, or the first problem (1-based ``step``)."""

    valid: bool
    message: str
    step: int | None = None
    states: list[State] | None = None
    #: N_c, N_m and realizability, when the plan's grasps were checked
    criteria: dict | None = None

    def to_json(self) -> dict:
        return {"valid": self.valid, "message": self.message, "step": self.step,
                "states": [s.notation() for s in self.states or []],
                "criteria": self.criteria}


@dataclass
class PlanDoc:
    """A plan as read from JSON: operation names, and optionally the stated states,
    each step's grasps and the stated criteria."""

    operations: list[str]
    states: list[str] | None = None
    grasps: list[list[dict]] | None = None
    criteria: dict | None = None
    #: the steps as written (dicts with "operation", "grasps", ...), for drawing
    steps: list[dict] | None = None


def _reach(n: int) -> str:
    """``1 step reaches``, ``3 steps reach``."""
    return count(n, "step") + (" reaches" if n == 1 else " reach")


def _bad(msg: str, source: str) -> KnotaspInputError:
    return KnotaspInputError(msg, kind="bad-plan", source=source)


@reading("the plan", "bad-plan", source_arg=1)
def load_plans(text: str, source: str) -> list[PlanDoc]:
    """Every plan in a JSON text, in order.

    Accepts the output of ``knotasp solve --format json`` (``{"plans": [...]}``) or
    one plan object ``{"operations": [...], "states": [...], "steps": [...]}``."""
    try:
        doc = json.loads(text)
    except json.JSONDecodeError as e:
        raise KnotaspInputError(f"not valid JSON: {e.msg} (column {e.colno})",
                                kind="bad-plan", source=source, line=e.lineno) from None
    if isinstance(doc, dict) and "plans" in doc:
        if not isinstance(doc["plans"], list) or not doc["plans"]:
            raise _bad('"plans" holds no plan', source)
        return [_plan_doc(d, source, f"plan {i}: ") for i, d in enumerate(doc["plans"], 1)]
    return [_plan_doc(doc, source, "")]


def _plan_doc(doc, source: str, where: str) -> PlanDoc:
    """One plan object, checked for shape (``where`` prefixes the messages).  Its
    operations are ``"operations"``, or else those of its ``"steps"``."""
    if isinstance(doc, dict) and "operations" not in doc and isinstance(doc.get("steps"), list) \
            and doc["steps"] and all(isinstance(st, dict) and isinstance(st.get("operation"), str)
                    for st in doc["steps"]):
        doc = {**doc, "operations": [st["operation"] for st in doc["steps"]]}
    if not isinstance(doc, dict) or not isinstance(doc.get("operations"), list) \
            or not all(isinstance(o, str) for o in doc["operations"]):
        raise _bad(f'{where}expected a plan object with "operations": a list of names such '
                   f'as "RO_IV(C3)"', source)
    n = len(doc["operations"])
    states = doc.get("states")
    if states is not None and (not isinstance(states, list) or len(states) != n + 1
                               or not all(isinstance(s, str) for s in states)):
        raise _bad(f'{where}"states" must list one state more than "operations" (the '
                   f'initial state first)', source)
    grasps = None
    steps = doc.get("steps")
    if steps is not None:
        if not isinstance(steps, list) or len(steps) != n:
            raise _bad(f'{where}"steps" must list one step per operation', source)
        if any(isinstance(st, dict) and "grasps" in st for st in steps):
            grasps = []
            for i, st in enumerate(steps, 1):
                gs = st.get("grasps") if isinstance(st, dict) else None
                if not isinstance(gs, list) or not all(
                        isinstance(g, dict) and isinstance(g.get("segment"), str)
                        and (g.get("motion") is None or isinstance(g.get("motion"), str))
                        for g in gs):
                    raise _bad(f'{where}step {i}: "grasps" must be a list of {{"segment": '
                               f'"L_{{3b,r}}", "motion": "T_c-"}} (motion null for a grasp '
                               f'held still)', source)
                grasps.append(gs)
    criteria = {k: doc[k] for k in ("N_c", "N_m", "realizability")
                if isinstance(doc.get(k), (int, float)) and not isinstance(doc.get(k), bool)}
    return PlanDoc(doc["operations"], states, grasps, criteria or None, steps)


def check_plan(task: KnotTask, operations: list[str], states: list[str] | None = None,
               encoding: Encoding | None = None, source: str = "plan", *,
               grasps: list[list[dict]] | None = None, criteria: dict | None = None,
               manipulators: int | None = None) -> Verdict:
    """Replay ``operations`` from the task's initial state; the first invalid step.

    With ``grasps`` (per step, ``{"segment", "motion"}``), they are checked as well,
    under ``manipulators`` (default: the task's), and so are stated ``criteria``."""
    encoding = encoding or Encoding()
    stated = None
    if states is not None:
        stated = []
        for i, s in enumerate(states):
            try:
                stated.append(infer_layers(parse_state(s, source=f"{source}: state {i}"),
                                           source=f"{source}: state {i}"))
            except KnotaspInputError as e:
                if e.kind != "not-realizable":
                    raise
                # well written, but no rope: the plan is invalid, not the input
                return Verdict(False, f"state {i + 1} of the plan, {s}, is not a real rope "
                                      "(its rotation system is not planar)", i, stated)
        if not stated[0].same_as(task.initial):
            return Verdict(False, f"the plan starts from {stated[0]}, the task from "
                                  f"{task.initial}", 0)
    cur = task.initial
    seq = [cur]
    terms = []
    vias = list(task.via)
    met = 0  # via states met so far, in order

    def meet(state: State) -> int:
        n = met
        while n < len(vias) and vias[n].same_as(state):
            n += 1
        return n

    met = meet(cur)
    for i, name in enumerate(operations, start=1):
        key = op_key(name, source)
        moves = successors([cur], encoding, task.fixed)[0]
        named = [m for m in moves if label_key(m.name) == key]
        if not named:
            allowed = ", ".join(sorted({m.name for m in moves})) or "none"
            return Verdict(False, f"step {i}: {name} does not apply to {cur} "
                                  f"(applicable: {allowed})", i, seq)
        # a crossing operation is named by its new crossings only, so one name may
        # stand for several results: the stated state tells them apart
        if stated is not None:
            # the same state exactly first (then its segment names are the plan's)
            m = next((m for m in named if m.target == stated[i].renumbered()),
                     next((m for m in named if stated[i].same_as(m.target)), None))
            if m is None:
                results = sorted({str(m.target) for m in named})
                gives = (" or ".join(results) if len(results) <= 3
                         else f"one of {len(results)} states")
                return Verdict(False, f"step {i}: {name} gives {gives}, the plan says "
                                      f"{stated[i]}", i, seq)
        else:
            m = named[0]
            if len({x.target.key() for x in named}) > 1:
                return Verdict(False, f"step {i}: {name} has {len(named)} different results "
                                      f"from {cur}; the plan must give its \"states\"", i, seq)
        cur = stated[i] if stated is not None else m.target
        seq.append(cur)
        # every operation of that name with the same result may be the one meant
        # (RO_IV(C1) at either end of E_l-C1-...-C1-E_r)
        terms.append([x.term for x in named if x.code == m.code])
        met = meet(cur)
    if met < len(vias):
        return Verdict(False, f"the plan never meets via state {met + 1} "
                              f"({vias[met]}) in order", None, seq)
    goals = task.goals or [task.goal]  # a goal by knot type: any opening of its diagram
    if not any(cur.same_as(g) for g in goals):
        from ..model.knot_names import goal_meaning
        goal = (f"{task.goal_knot} ({goal_meaning(task.goal_knot)})" if task.goal_knot
                else task.goal)
        return Verdict(False, f"the plan ends at {cur}, not at the goal {goal}", None, seq)
    if grasps is None:
        return Verdict(True, f"valid: {_reach(len(operations))} the goal", None, seq)
    limit = manipulators if manipulators is not None else task.manipulators
    try:
        got = check_grasps(seq, terms, grasps, encoding, task.fixed, task.grasped, limit,
                           criteria, operations)
    except GraspError as e:
        return Verdict(False, e.message, e.step, seq)
    return Verdict(True, f"valid: {_reach(len(operations))} the goal, with their grasps "
                         f"(N_c = {got['N_c']}, max N_m = {got['N_m']}, realizability = "
                         f"{got['realizability']:g})", None, seq, got)
