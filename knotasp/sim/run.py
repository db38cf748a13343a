"""A plan executed on the physical rope, step by step, each step checked by reading
the rope's shape back.

The rope is built from the drawing of the plan's first state and let settle; its
reading must be that state.  At each step the hands take the step's grasps, follow
their trajectories (:mod:`.motion`), let go, and the rope settles; the step is
reached when the reading equals the plan's next state up to renumbering and flip.  A
step that is not reached ends the run there: a physical failure is a result.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..drawing.layout import geometry
from ..errors import KnotaspInputError
from ..model.state import State
from .motion import Context, HandPath, Tuning, path, tuned_point
from .rope import Rope, RopeParameters, SimulationFault
from .shape import Shape, passed_through

#: the hands a rope of a closed loop has: enough for any step of a replanned plan
REPLAN_HANDS = 8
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
    #: what the motion search found (None: no search)
    search: object = None

    def to_json(self) -> dict:
        return {"step": self.index, "operation": self.operation,
                "planned": self.planned.notation(),
                "reached": self.reached.notation() if self.reached is not None else None,
                "ok": self.ok, "reason": self.reason, "fault": self.fault,
                "refused": self.refused,
                "search": self.search.to_json() if self.search is not None else None,
                "hands": [h.to_json() for h in self.hands],
                "max_tension": round(self.tension, 4),
                "curve": [[round(float(x), 5) for x in p] for p in self.curve]}


@dataclass
class Run:
    """A simulated plan: the initial rope and each step tried."""

    initial: State
    initial_curve: np.ndarray
    steps: list[StepRecord] = field(default_factory=list)
    params: RopeParameters = RopeParameters()
    seed: int = 0
    #: (time, operation, curve, hand positions) every :data:`FRAME` seconds
    frames: list = field(default_factory=list)
    #: the plan's goal (a state, or a tuple of alternatives), and how many times the
    #: closed loop planned again
    goal: State | tuple | None = None
    replans: int = 0
    #: why the closed loop stopped before the goal, in words (None: it did not)
    stopped: str | None = None

    @property
    def reached(self) -> bool:
        """Every step run was reached."""
        return all(s.ok for s in self.steps)

    @property
    def goal_reached(self) -> bool:
        """The rope's last reading is the goal (and no step had a simulation fault)."""
        if self.goal is None:
            return self.reached
        if self.fault:
            return False
        last = next((s.shape.state for s in reversed(self.steps) if s.shape is not None),
                    self.initial)
        goals = self.goal if isinstance(self.goal, tuple) else (self.goal,)
        return any(last.same_as(g) for g in goals)

    @property
    def failures(self) -> list[StepRecord]:
        return [s for s in self.steps if not s.ok]

    @property
    def fault(self) -> str | None:
        """The run's simulation fault, if a step had one (the run stops there)."""
        return next((s.fault for s in self.steps if s.fault), None)

    def to_json(self) -> dict:
        p = self.params
        return {"reached": self.reached, "goal_reached": self.goal_reached,
                "steps_run": sum(not s.refused for s in self.steps),
                "replans": self.replans, "stopped": self.stopped,
                "failures": [{"step": s.index, "operation": s.operation,
                              "reason": s.reason} for s in self.failures],
                "fault": self.fault, "seed": self.seed,
                "rope": {"length": round(float(Shape.of(self.initial_curve).length), 4),
                         "radius": p.radius, "bend": p.bend, "twist": p.twist,
                         "density": p.density, "friction": p.friction,
                         "self_friction": p.self_friction, "damping": p.damping,
                         "timestep": p.timestep, "scale": p.scale},
                "initial": self.initial.notation(),
                "initial_curve": [[round(float(x), 5) for x in q] for q in self.initial_curve],
                "steps": [s.to_json() for s in self.steps]}


def executed_parameters(params: RopeParameters, seed: int) -> RopeParameters:
    """The rope a run of ``seed`` executes on: the model itself for seed 0, else a rope
    of its make whose friction, stiffness and damping are drawn by the seed within
    :data:`~.rope.VARIATION` (a motion search never sees them)."""
    if not seed:
        return params
    return params.varied(np.random.default_rng([seed, 0x5eed]))


def simulate(states: list[State], steps: list, fixed=(), *,
             params: RopeParameters = RopeParameters(), seed: int = 0,
             progress=None, frames: bool = False, search=None, replan=None,
             budget: int = 0, goal=None) -> Run:
    """Execute the plan ``states``/``steps`` (:class:`~knotasp.manipulation.plans.Step`
    with their grasps) on a rope with ``fixed`` ends.  ``progress(i, n, what)`` is
    called before each step.

    The rope run is :func:`executed_parameters` of ``params`` and ``seed``.  With
    ``search`` (a :class:`~.search.MotionSearch`), each step's motion is first searched
    on ``params``'s model variants (:func:`.search.find`).  With ``replan``, the loop is
    closed: a step that is not reached (or that no motion of the search executes on the
    model) is followed by ``replan(state, avoid)``, the plan from the state the rope
    reached to the goal avoiding the ``(state notation, step)`` pairs that already
    failed, as ``(states, steps)`` or None; at most ``budget`` times.  ``goal`` (a
    state, or a tuple of alternatives: the openings of a knot type) is what the run
    must reach; default the plan's last state."""
    if any(not s.grasps for s in steps):
        raise KnotaspInputError("a plan to simulate needs the grasps of every step, as "
                                "knotasp solve --format json writes them", kind="bad-plan")
    hands = max([len(s.grasps) for s in steps] or [1]) + (1 if search else 0)
    if replan:   # a replanned step may take more hands (mocap bodies cost nothing)
        hands = max(hands, REPLAN_HANDS)
    points = initial_points(states)
    if seed:
        points = points + np.random.default_rng(seed).normal(0.0, 2e-3, points.shape) \
            * np.array([1.0, 1.0, 0.0])
    executed = executed_parameters(params, seed)
    rope = Rope(points, fixed=fixed, hands=hands, params=executed)
    rope.settle(SETTLE, where="the initial rope")
    run = Run(states[0], rope.curve(), params=executed, seed=seed,
              goal=states[-1] if goal is None else goal)
    keep = _recorder(rope, run, "start") if frames else None
    shape = Shape.of(run.initial_curve)  # settle has checked that it is finite
    if not shape.state.same_as(states[0]):
        raise SimulationFault(f"the initial rope settled as {shape.state.notation()}, not as "
                              f"drawn ({states[0].notation()})")
    plan_states, plan_steps, i = list(states), list(steps), 0
    avoid: set = set()
    tried_at: list[State] = []   # the states steps were tried from, as the plan names them
    while i < len(plan_steps):
        step, before, after = plan_steps[i], plan_states[i], plan_states[i + 1]
        index = len(run.steps) + 1
        if progress:
            progress(len(run.steps), len(run.steps) + len(plan_steps) - i, step.operation)
        found = None
        if search:
            found = _search(search, rope, hands, params, before, after, step, index)
        if found is not None and not found.score and replan:
            # the model executes no motion of this step: it is not run
            record = StepRecord(index, step.operation, after, None, False, [], 0.0,
                                rope.curve(), "no motion of the search executes it on the "
                                "rope model", shape, refused=True)
        else:
            record = do_step(rope, shape, before, after, step, index, keep,
                             found.tuning if found is not None else Tuning())
        record.search = found
        run.steps.append(record)
        if record.ok:
            shape, i = record.shape, i + 1
            continue
        if replan is None or record.fault or record.shape is None \
                or run.replans >= budget:
            break
        tried_at.append(before)
        avoid.add((before.notation(), step.signature))
        shape = record.shape
        now = next((t for t in tried_at if t.same_as(shape.state)), shape.state)
        new = replan(now, frozenset(avoid))
        run.replans += 1
        if new is None:
            run.stopped = f"no plan from {now.notation()} avoids the steps that failed there"
            break
        plan_states, plan_steps, i = list(new[0]), list(new[1]), 0
        if not plan_steps:
            break
    return run


def _search(how, rope: Rope, hands: int, params: RopeParameters, before, after, step,
            index: int):
    from .search import find
    return find(rope.snapshot(), hands, params, before, after, step, index, how)


def initial_points(states: list[State]) -> np.ndarray:
    """The drawing of the plan's first state, made as long as the longest drawing of
    the plan's states: a rope that is to be tied must have the length of the knot it
    ties (the drawing scaled in the table's plane, which keeps its state)."""
    def length(p) -> float:
        return float(np.sum(np.linalg.norm(np.diff(p[:, :2], axis=0), axis=1)))
    points = np.asarray(geometry(states[0]).points, dtype=float)
    longest = max(length(np.asarray(geometry(s).points, dtype=float)) for s in states)
    factor = longest / (length(points) or 1.0)
    if factor > 1.0:
        points = points.copy()
        points[:, :2] *= factor
    return points


def _recorder(rope: Rope, run: Run, label: str):
    def keep(operation: str) -> None:
        hands = [rope.data.mocap_pos[m].copy() for k, m in enumerate(rope.hands)
                 if rope.held[k] is not None]
        run.frames.append((float(rope.data.time), operation, rope.curve(), hands))
    keep(label)
    return keep


def do_step(rope: Rope, shape: Shape, before: State, after: State, step, index: int,
            keep, tuning: Tuning = Tuning()) -> StepRecord:
    """Step ``index`` on ``rope`` (read as ``shape``): the hands take the step's grasps
    and follow their trajectories changed by ``tuning`` (an anchoring hand holds the
    rope at ``tuning.anchor``), let go, and the rope settles."""
    ctx = Context(shape, before, after, step, rope.params.radius)
    rope.tension = 0.0
    paths = []
    for k, g in enumerate(step.grasps):
        body = rope.body_at(tuned_point(ctx, g.segment, tuning))
        rope.grasp(k, body)
        q0 = rope.data.xquat[rope.bodies[body]].copy()
        paths.append(path(ctx, g.segment, g.motion, q0, tuning))
    if tuning.anchor is not None:
        body = rope.body_at(tuning.anchor)
        rope.grasp(len(paths), body)
        b = rope.bodies[body]
        at = rope.data.xpos[b].copy()
        paths.append(HandPath(_segment_at(ctx, tuning.anchor), None, tuning.anchor, at,
                              [(0.0, at, rope.data.xquat[b].copy())], anchor=True))
    where = f"step {index} ({step.operation})"
    duration = max(p.duration for p in paths)
    dt = rope.params.timestep
    every = max(1, int(round(FRAME / dt)))
    look = max(1, int(round(LOOK / dt)))
    last, fault = shape, None  # the latest reading, to catch a pass-through
    for n in range(int(np.ceil(duration / dt)) + 1):
        t = n * dt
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


def _segment_at(ctx: Context, s: float) -> str:
    """The name of the segment of ``ctx.before`` at arc length ``s``."""
    names = ctx.before.segments()
    return next((g for k, g in enumerate(names) if s <= ctx.shape.segment(k)[1]), names[-1])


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
