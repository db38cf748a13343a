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
from .motion import Tuning
from .rope import Rope, RopeParameters, SimulationFault
from .shape import Shape
from .step import SETTLE, StepRecord, do_step, knot_type_fault  # noqa: F401 (the API)

#: the hands a rope of a closed loop has: enough for any step of a replanned plan
REPLAN_HANDS = 8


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
    #: the loop: "open" (the plan as given), "closed" (replanned from the rope's
    #: reading) or "model" (replanned only where the model refused a step)
    loop: str = "open"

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
                "loop": self.loop, "replans": self.replans, "stopped": self.stopped,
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
             budget: int = 0, goal=None, read: bool = True) -> Run:
    """Execute the plan ``states``/``steps`` (:class:`~knotasp.manipulation.plans.Step`
    with their grasps) on a rope with ``fixed`` ends.  ``progress(i, n, what)`` is
    called before each step.

    The rope run is :func:`executed_parameters` of ``params`` and ``seed``.  With
    ``search`` (a :class:`~.search.MotionSearch`), each step's motion is first searched
    on ``params``'s model variants (:func:`.search.find`).  With ``replan``, the loop is
    closed: a step that is not reached (or that no motion of the search executes on the
    model) is followed by ``replan(state, avoid)``, the plan from the state the rope
    reached to the goal avoiding the ``(state notation, step)`` pairs that already
    failed, as ``(states, steps)`` or None (where all of them start so, they are tried
    again: :func:`replan_past`); at most ``budget`` times.  A replanner that says how
    near the goal is (:class:`~knotasp.search.replan.Replanner`) lets the motion search
    take a detour: a motion whose rope reads as another state from which the goal is
    as near as from the planned one (the step is then not reached, and the loop plans
    again from there).  ``goal`` (a
    state, or a tuple of alternatives: the openings of a knot type) is what the run
    must reach; default the plan's last state.

    With ``read=False`` the loop is open with respect to the rope run and closed on
    the model: the rope's reading after a step only scores it (the run stops at the
    first step it did not reach), and ``replan`` plans again only where the motion
    search finds no motion that executes the step on every model variant, from the
    plan's own state (which, all steps so far reached, is the rope's); with replans
    left, such a step is not run.  There is no detour."""
    if any(not s.grasps for s in steps):
        raise KnotaspInputError("a plan to simulate needs the grasps of every step, as "
                                "knotasp solve --format json writes them", kind="bad-plan")
    hands = max([len(s.grasps) for s in steps] or [1]) + \
        (min(search.free_hands, 2) if search else 0)
    if replan:   # a replanned step may take more hands (mocap bodies cost nothing)
        hands = max(hands, REPLAN_HANDS)
    rope, shape = initial_rope(states, fixed, hands, params, seed)
    run = Run(states[0], rope.curve(), params=rope.params, seed=seed,
              goal=states[-1] if goal is None else goal,
              loop="open" if replan is None else "closed" if read else "model")
    keep = _recorder(rope, run, "start") if frames else None
    plan_states, plan_steps, i = list(states), list(steps), 0
    avoid: set = set()
    tried_at: list[State] = []   # the states steps were tried from, as the plan names them
    while i < len(plan_steps):
        step, before, after = plan_steps[i], plan_states[i], plan_states[i + 1]
        index = len(run.steps) + 1
        if progress:
            progress(len(run.steps), len(run.steps) + len(plan_steps) - i, step.operation)
        found = near = None
        if search:
            from .search import find
            near = _near(replan, len(plan_steps) - i - 1) if read else None
            found = find(rope.snapshot(), hands, params, before, after, step, index,
                         search, shape, near)
        if found is not None and replan and (
                not found.score if read else not found.found and run.replans < budget):
            # the model executes no motion of this step (on every variant, when the
            # rope run is not read): it is not run
            record = StepRecord(index, step.operation, after, None, False, [], 0.0,
                                rope.curve(), "no motion of the search executes it on the "
                                "rope model" + ("" if read else "'s every variant"), shape,
                                refused=True)
        else:
            record = do_step(rope, shape, before, after, step, index, keep,
                             found.tuning if found is not None else Tuning())
        record.search = found
        if found is not None and found.detour and not record.ok and not record.fault \
                and record.reached is not None and near(record.reached.notation()):
            record.detour = True
            record.reason = (f"a detour: the rope reached {record.reached.notation()}, "
                             "from which the goal is as near")
        run.steps.append(record)
        if record.ok:
            shape, i = record.shape, i + 1
            continue
        if replan is None or record.fault or record.shape is None \
                or run.replans >= budget or not (read or record.refused):
            break
        tried_at.append(before)
        avoid.add((before.notation(), step.signature))
        shape = record.shape
        now = next((t for t in tried_at if t.same_as(shape.state)), shape.state) \
            if read else before
        new = replan_past(replan, now, avoid)
        run.replans += 1
        if new is None:
            run.stopped = f"no plan from {now.notation()} to the goal"
            break
        plan_states, plan_steps, i = list(new[0]), list(new[1]), 0
        if not plan_steps:
            break
    return run


def _near(replan, remaining: int):
    """For the motion search of a closed loop: whether the goal is within ``remaining``
    transitions of a reading (a notation), by the replanner; None in an open loop."""
    within = getattr(replan, "within", None)
    if within is None:
        return None
    from ..model.notation import parse_state
    return lambda read: within(parse_state(read), remaining)


def replan_past(replan, now: State, avoid: set):
    """The plan ``replan`` gives from ``now`` avoiding the failed steps ``avoid`` (a
    set of ``(state notation, step signature)``).  When every plan from ``now`` starts
    with a step that already failed there, those steps are tried again: each failure
    left the rope elsewhere in the same state, and the motion search looks for the
    step's motion from where it lies now; ``avoid`` forgets them (the other states'
    stay).  None when there is no plan at all."""
    new = replan(now, frozenset(avoid))
    here = {a for a in avoid if a[0] == now.notation()}
    if new is None and here:
        avoid -= here
        new = replan(now, frozenset(avoid))
    return new


def initial_rope(states: list[State], fixed, hands: int, params: RopeParameters,
                 seed: int = 0) -> tuple[Rope, Shape]:
    """The rope of a run, laid as ``states[0]`` is drawn (perturbed by ``seed``), with
    :func:`executed_parameters`, settled, and its reading; a
    :class:`~.rope.SimulationFault` when it settles as another state."""
    points = initial_points(states)
    if seed:
        points = points + np.random.default_rng(seed).normal(0.0, 2e-3, points.shape) \
            * np.array([1.0, 1.0, 0.0])
    rope = Rope(points, fixed=fixed, hands=hands, params=executed_parameters(params, seed))
    rope.settle(SETTLE, where="the initial rope")
    shape = Shape.of(rope.curve())  # settle has checked that it is finite
    if not shape.state.same_as(states[0]):
        raise SimulationFault(f"the initial rope settled as {shape.state.notation()}, not as "
                              f"drawn ({states[0].notation()})")
    return rope, shape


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
