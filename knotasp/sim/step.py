"""One step of a plan on the physical rope: the hands take the step's grasps, follow
their trajectories (:mod:`.motion`), let go, and the rope settles; the step is reached
when the rope's reading is the planned next state up to renumbering and flip.  Both the
run (:mod:`.run`) and the motion search (:mod:`.search`) take steps here.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import KnotaspInputError
from ..model.state import State
from .motion import Context, HandPath, Tuning, path, tuned_point
from .rope import Rope
from .shape import Shape, passed_through

#: seconds the rope may take to come to rest after a step, and at the start
SETTLE = 2.5
#: how often a frame of the rope is kept for a movie (s)
FRAME = 0.1
#: how often the rope is read while the hands move (s): they stop once it reads as the
#: step's target, as a robot watching the rope would
LOOK = 0.05


@dataclass
class StepRecord:
    """One step as the rope did it."""

    index: int
    operation: str
    planned: State
    reached: State | None
    ok: bool
    hands: list[HandPath]
    #: the largest force (N) a hand or a fixture exerted during the step
    tension: float
    #: the rope's centre line after the step (m)
    curve: np.ndarray
    #: why the step was not reached, in words
    reason: str | None = None
    #: the rope's reading after the step (None: not readable)
    shape: Shape | None = None
    #: a simulation fault seen during the step, in words: the rope passed through
    #: itself, or its closure changed knot at a type I-III step (None: none)
    fault: str | None = None
    #: the step was not run: no motion of the search executed it on the model
    refused: bool = False
    #: the motion search chose a motion that reaches another state as near the goal
    #: (a closed loop's detour), and the rope did
    detour: bool = False
    #: what the motion search found (None: no search)
    search: object = None

    def to_json(self) -> dict:
        return {"step": self.index, "operation": self.operation,
                "planned": self.planned.notation(),
                "reached": self.reached.notation() if self.reached is not None else None,
                "ok": self.ok, "reason": self.reason, "fault": self.fault,
                "refused": self.refused, "detour": self.detour,
                "search": self.search.to_json() if self.search is not None else None,
                "hands": [h.to_json() for h in self.hands],
                "max_tension": round(self.tension, 4),
                "curve": [[round(float(x), 5) for x in p] for p in self.curve]}


def do_step(rope: Rope, shape: Shape, before: State, after: State, step, index: int,
            keep, tuning: Tuning = Tuning()) -> StepRecord:
    """Step ``index`` on ``rope`` (read as ``shape``): the hands take the step's grasps
    and follow their trajectories changed by ``tuning`` (an anchoring hand holds the
    rope at ``tuning.anchor``), let go, and the rope settles."""
    ctx = Context(shape, before, after, step, rope.params.radius, rope.fixed)
    rope.tension = 0.0
    paths = []
    for k, g in enumerate(step.grasps):
        body = rope.body_at(tuned_point(ctx, g.segment, tuning))
        rope.grasp(k, body)
        q0 = rope.data.xquat[rope.bodies[body]].copy()
        paths.append(path(ctx, g.segment, g.motion, q0, tuning))
    for helper in [p.helper for p in paths if p.helper is not None]:
        _take(rope, len(paths), helper)
        paths.append(helper)
    if tuning.anchor is not None:
        body = rope.body_at(tuning.anchor)
        rope.grasp(len(paths), body)
        b = rope.bodies[body]
        at = rope.data.xpos[b].copy()
        paths.append(HandPath(ctx.segment_at(tuning.anchor), None, tuning.anchor, at,
                              [(0.0, at, rope.data.xquat[b].copy())], anchor=True))
    where = f"step {index} ({step.operation})"
    duration = max(p.duration for p in paths)
    dt = rope.params.timestep
    every = max(1, int(round(FRAME / dt)))
    look = max(1, int(round(LOOK / dt)))
    last, fault = shape, None  # the latest reading, to catch a pass-through
    n = -1
    while True:
        n += 1
        t = n * dt
        if t > duration + dt / 2:
            # a rule's next phase starts from the rope as it lies now
            later = [p for p in paths if p.then is not None]
            if not later:
                break
            now = _reading(rope.curve())
            for p in later:
                p.then, then = None, p.then
                for h in then(now, p):   # hands that join, where one is free
                    if len(paths) < len(rope.hands):
                        _take(rope, len(paths), h)
                        paths.append(h)
            duration = max(p.duration for p in paths)
            if t > duration + dt / 2:
                break
        for k, p in enumerate(paths):
            pos, quat = p.pose(t)
            rope.set_hand(k, pos, quat)
        rope.step()
        if keep and n % every == 0:
            keep(step.operation)
        if n % look == 0 and n:
            rope.check_finite(where)
            now = _reading(rope.curve())
            if now is None:
                continue
            fault = _pass_through(last, now)
            last = now
            # the hands stop once the rope shows the target (a crossing operation's
            # hand goes on to lay the rope down: held up, it may show the crossing
            # before it lies), or at a fault
            if fault or (now.state.same_as(after) and step.kind != "crossing"):
                for p in paths:
                    p.cut(t)
                break
    for k in range(len(paths)):
        rope.release(k)
    if not fault:
        rope.settle(SETTLE, where=where)
    if keep:
        keep(step.operation)
    curve = rope.curve()
    try:
        reading = Shape.of(curve)
    except KnotaspInputError as e:  # a reading that is not a state: not reached
        return StepRecord(index, step.operation, after, None, False, paths, rope.tension,
                          curve, f"the rope's shape could not be read: {e.message}",
                          fault=fault)
    fault = fault or _pass_through(last, reading) or knot_type_fault(before, reading.state,
                                                                     step)
    ok = reading.state.same_as(after) and not fault
    reason = None if ok else fault or f"the rope reached {reading.state.notation()} instead"
    return StepRecord(index, step.operation, after, reading.state, ok, paths, rope.tension,
                      curve, reason, reading, fault)


def _take(rope: Rope, hand: int, h: HandPath) -> None:
    """Hand ``hand`` takes the rope at ``h.s`` and keeps the body's orientation along
    ``h``'s poses."""
    body = rope.body_at(h.s)
    rope.grasp(hand, body)
    q = rope.data.xquat[rope.bodies[body]].copy()
    h.poses = [(t, x, q) for t, x, _ in h.poses]


def _pass_through(last: Shape, now: Shape) -> str | None:
    through = passed_through(last, now)
    if through is None:
        return None
    over, under = through
    return (f"simulation fault: the rope passed through itself (the pieces {over:.3f} m "
            f"and {under:.3f} m along it swapped over and under)")


def knot_type_fault(before: State, reached: State, step) -> str | None:
    """The fault of a type I-III step whose rope's closure became another knot: those
    operations keep the knot type, whatever the motion does to the diagram, so a
    strand passed through another or an end slipped through a loop."""
    from ..model.invariants import knot_type_difference
    if step.type not in ("I", "II", "III"):
        return None
    differ = knot_type_difference(before, reached)
    if not differ:
        return None
    return (f"simulation fault: the rope reached {reached.notation()}, whose closure is "
            f"another knot ({differ}), at a type {step.type} step: a strand passed "
            "through another, or an end slipped through a loop")


def _reading(curve) -> Shape | None:
    """The rope's reading, or None where it reads as no state."""
    try:
        return Shape.of(curve)
    except KnotaspInputError:
        return None
