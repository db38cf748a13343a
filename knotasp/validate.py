"""Replaying a plan with the encodings, step by step (as VAL does for PDDL).

A plan is a list of operation names in paper notation (``RO_IV(C3)``), optionally
with the state expected after each step.  Each step is checked against the
successors that the same encodings give for the current state (one clingo call per
step); the first step that does not apply, or that does not give the stated state,
is reported.  At the end the goal must be reached, after the via states in order.
"""

from __future__ import annotations

import json
from dataclasses import dataclass

from .encoding import Encoding
from .errors import KnotaspInputError
from .knotfile import KnotTask
from .notation import parse_state
from .planarity import infer_layers
from .state import State
from .successors import successors


@dataclass
class Verdict:
    """The outcome of a replay: ``valid``, or the first problem (1-based ``step``)."""

    valid: bool
    message: str
    step: int | None = None
    states: list[State] | None = None

    def to_json(self) -> dict:
        return {"valid": self.valid, "message": self.message, "step": self.step,
                "states": [s.notation() for s in self.states or []]}


def load_plan(text: str, source: str) -> tuple[list[str], list[str] | None]:
    """Operation names (and stated states, if any) of the first plan in a JSON text.

    Accepts the output of ``knotasp solve --format json`` (``{"plans": [...]}``) or
    one plan object ``{"operations": [...], "states": [...]}``."""
    try:
        doc = json.loads(text)
    except json.JSONDecodeError as e:
        raise KnotaspInputError(f"not valid JSON: {e.msg} (column {e.colno})",
                                kind="bad-plan", source=source, line=e.lineno) from None
    if isinstance(doc, dict) and "plans" in doc:
        if not isinstance(doc["plans"], list) or not doc["plans"]:
            raise KnotaspInputError('"plans" holds no plan', kind="bad-plan", source=source)
        doc = doc["plans"][0]
    if not isinstance(doc, dict) or not isinstance(doc.get("operations"), list) \
            or not all(isinstance(o, str) for o in doc["operations"]):
        raise KnotaspInputError('expected a plan object with "operations": a list of '
                                'names such as "RO_IV(C3)"', kind="bad-plan", source=source)
    states = doc.get("states")
    if states is not None and (not isinstance(states, list)
                               or len(states) != len(doc["operations"]) + 1
                               or not all(isinstance(s, str) for s in states)):
        raise KnotaspInputError('"states" must list one state more than "operations" '
                                '(the initial state first)', kind="bad-plan", source=source)
    return doc["operations"], states


def check_plan(task: KnotTask, operations: list[str], states: list[str] | None = None,
               encoding: Encoding | None = None, source: str = "plan") -> Verdict:
    """Replay ``operations`` from the task's initial state; the first invalid step."""
    encoding = encoding or Encoding()
    stated = None
    if states is not None:
        stated = [infer_layers(parse_state(s, source=f"{source}: state {i}"),
                               source=f"{source}: state {i}") for i, s in enumerate(states)]
        if not stated[0].same_as(task.initial):
            return Verdict(False, f"the plan starts from {stated[0]}, the task from "
                                  f"{task.initial}", 0)
    cur = task.initial
    seq = [cur]
    vias = list(task.via)
    met = 0  # via states met so far, in order

    def meet(state: State) -> int:
        n = met
        while n < len(vias) and vias[n].same_as(state):
            n += 1
        return n

    met = meet(cur)
    for i, name in enumerate(operations, start=1):
        moves = successors([cur], encoding, task.fixed)[0]
        named = [m for m in moves if m.name == name]
        if not named:
            allowed = ", ".join(sorted({m.name for m in moves})) or "none"
            return Verdict(False, f"step {i}: {name} does not apply to {cur} "
                                  f"(applicable: {allowed})", i, seq)
        # a crossing operation is named by its new crossings only, so one name may
        # stand for several results: the stated state tells them apart
        if stated is not None:
            m = next((m for m in named if stated[i].same_as(m.target)), None)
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
        met = meet(cur)
    if met < len(vias):
        return Verdict(False, f"the plan never meets via state {met + 1} "
                              f"({vias[met]}) in order", None, seq)
    if not cur.same_as(task.goal):
        return Verdict(False, f"the plan ends at {cur}, not at the goal {task.goal}",
                       None, seq)
    return Verdict(True, f"valid: {len(operations)} steps reach the goal", None, seq)
