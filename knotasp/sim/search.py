"""The motion search: for one step of a plan, the quantitative motion that the rope
model executes, found by simulating candidates from the rope's state now
(docs/simulation.md, "Motion search").

The qualitative plan names the operation, the grasped segments and each hand's unit
motion; the rules of :mod:`.motion` turn them into one trajectory.  The search varies
that trajectory by a :class:`~.motion.Tuning` (the grasp point along its segment, the
reach and the direction in the table's plane, the height, and an anchoring hand where
the plan leaves a manipulator free), simulates each candidate on copies of the rope
(:meth:`~.rope.Rope.restore`) and keeps the first whose settled reading is the
planned next state on every model variant.  In a closed loop, a reading that is
another state from which the goal is as near as from the planned one (``near``) counts
too: the step is then a detour, and the loop plans again from where the rope is.

**The model searched is not the rope run.**  The variants are ropes of the model's
make whose friction, stiffness and damping are drawn within
:data:`~.rope.VARIATION` by the search's own generator, which knows nothing of the
executed rope's parameters (:func:`.run.executed_parameters`).  A motion that
succeeds on all of them is the one run.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from .motion import Context, Tuning, has_helper
from .rope import Rope, RopeParameters, Snapshot, SimulationFault


@dataclass(frozen=True)
class MotionSearch:
    """How a step's motion is searched."""

    #: model variants each candidate must succeed on (the first is the model itself)
    variants: int = 3
    #: more variants a candidate that succeeded on all ``variants`` is tried on, where
    #: the time left allows it: the search goes on past a candidate that fails one of
    #: them and keeps the one that succeeds on most (0: the first is kept)
    confirm: int = 0
    #: candidates tried at most, the rule itself first
    candidates: int = 16
    #: wall-clock seconds the search may take: no new batch of candidates is started
    #: that would end past them, at the batches' average time so far
    seconds: float = 60.0
    #: free hands an anchor, and a rule's helping hand (motion.has_helper), may use (the
    #: plan's manipulators less the step's grasps; two at most are used)
    free_hands: int = 0
    #: the search's own generator seed (never the executed rope's)
    seed: int = 0
    #: where the candidates' simulations run (an Executor; None: this process)
    executor: object = None
    #: the hardest pull a kept motion may take, in units of the force that drags the
    #: whole rope across the table (:meth:`~.rope.RopeParameters.drag`; 24 N per metre
    #: of the default rope).  The model's motions that reach their state pull at most
    #: a fifth of it; one that pulls harder drags a jammed knot through itself, which
    #: the model lets happen at a force a real rope would not survive
    max_pull: float = 100.0
    #: the first two variants after the model are the corners of the box the
    #: executed rope is drawn from (:meth:`~.rope.RopeParameters.corners`: the
    #: springiest and the stickiest rope), not drawn: a motion that succeeds on both
    #: ends of the box, rather than on two ropes drawn inside it
    corners: bool = False


@dataclass
class Found:
    """What the search found for a step."""

    #: the best candidate (the rule itself when none succeeded)
    tuning: Tuning
    #: on how many variants it succeeded, of ``variants``
    score: int
    variants: int
    #: candidates simulated, and the seconds the search took
    tried: int
    seconds: float
    #: per candidate tried: its tuning, whether it succeeded on the model itself (1 or
    #: 0; the other variants are tried only after it did), what the model read back
    #: (a notation, or None), and the hardest pull of its hands (N)
    log: list = field(default_factory=list)
    #: the tuning kept reaches, on some variant, not the planned state but another as
    #: near the goal (a detour; ``near`` of :func:`find`)
    detour: bool = False
    #: on how many of the search's ``confirm`` further variants it succeeded (None: it
    #: was not tried on them)
    confirmed: int | None = None
    #: the variants after the model were the box's corners (MotionSearch.corners)
    corners: bool = False

    @property
    def found(self) -> bool:
        return self.score == self.variants

    def to_json(self) -> dict:
        return {"tuning": self.tuning.to_json(), "score": self.score,
                "variants": self.variants, "tried": self.tried,
                "seconds": round(self.seconds, 2), "detour": self.detour,
                "confirmed": self.confirmed, "corners": self.corners}


#: the values each knob of a candidate is drawn from (the rule's own value first)
SHIFTS = (0.0, -0.3, 0.3, -0.15, 0.15)
REACHES = (1.0, 0.6, 1.5, 0.8, 2.0)
LIFTS = (1.0, 2.0, 0.5)
ANGLES = (0.0, -0.35, 0.35)


def anchors(ctx: Context) -> list[float]:
    """Where a free hand may hold the rope: the middle of each segment of the step's
    region that no hand takes, and of the segments just outside the region (the rope
    on the far side of what the moving hands pull)."""
    names = ctx.before.segments()
    region = [g for _, g in ctx.step.region if g in names]
    taken = {g.segment for g in ctx.step.grasps}
    ks = sorted({names.index(g) for g in region})
    near = set(ks) | ({ks[0] - 1, ks[-1] + 1} if ks else set())
    out = []
    for k in sorted(near):
        if 0 <= k < len(names) and names[k] not in taken:
            lo, hi = ctx.shape.segment(k)
            out.append(float((lo + hi) / 2))
    return out


def candidates(ctx: Context, how: MotionSearch, rng) -> list[Tuning]:
    """The rule itself, then ``how.candidates - 1`` tunings drawn from the knobs'
    values (an anchor among :func:`anchors` where a hand is free, or, for a crossing
    operation, a hand lifting the strand its tail passes under), no two alike."""
    spots = [None] + (anchors(ctx) if how.free_hands > 0 else [])
    # a free hand may instead help the rule: lift the strand a tail passes under, or
    # pin a fold's loop (motion.has_helper)
    lifts = how.free_hands > 0 and has_helper(ctx)
    out, seen = [Tuning()], {Tuning()}
    if lifts:   # the rule with the lifting hand comes second
        out.append(Tuning(helper=True))
        seen.add(out[-1])
    for _ in range(50 * how.candidates):
        if len(out) >= how.candidates:
            break
        helper = lifts and bool(rng.integers(2))
        # one free hand anchors or lifts; two may do both
        anchor = spots[int(rng.integers(len(spots)))] \
            if not helper or how.free_hands >= 2 else None
        t = Tuning(shift=float(rng.choice(SHIFTS)), reach=float(rng.choice(REACHES)),
                   lift=float(rng.choice(LIFTS)), angle=float(rng.choice(ANGLES)),
                   anchor=anchor, helper=helper)
        if t not in seen:
            seen.add(t)
            out.append(t)
    return out


def variants(params: RopeParameters, n: int, rng, corners: bool = False) -> list[RopeParameters]:
    """The model itself and ``n - 1`` ropes of its make drawn from ``rng``; with
    ``corners``, the first two of them are the box's corners instead
    (:meth:`~.rope.RopeParameters.corners`; ``rng`` draws as many, so that what it
    draws next is the same either way)."""
    drawn = [params.varied(rng) for _ in range(n - 1)]
    if corners:
        drawn[:2] = params.corners()[:n - 1]
    return [params] + drawn


def find(snap: Snapshot, hands: int, params: RopeParameters, before, after, step,
         index: int, how: MotionSearch, shape=None, near=None) -> Found:
    """The motion for step ``index`` (``before`` to ``after`` by ``step``) from the rope
    ``snap``: each candidate simulated on the model first, and on the other variants
    only when it succeeded there; the first to succeed on all of them is kept, else
    the one that succeeded on most (the rule itself when none did).  With
    ``how.confirm``, a candidate that succeeded on all of them is tried on that many
    further variants while the time allows, and the first to succeed on those too is
    kept, else the one of the most.  ``shape`` is the
    rope's reading, if the caller has it (else it is read from ``snap``).

    A candidate succeeds on a variant when the settled rope reads as ``after``, or,
    given ``near`` (a function of a reading's notation: whether the goal is as near
    from that state as from ``after``), as another state that ``near`` accepts (never
    ``before`` itself: a motion that leaves the rope as it was is no detour); and its
    hands pulled no harder than ``how.max_pull`` times the force that drags the rope
    across the table."""
    from ..rules.executor import SERIAL
    start = time.perf_counter()
    rng = np.random.default_rng([how.seed, index])
    models = variants(params, how.variants, rng, how.corners)
    # drawn apart, so that the candidates are those of a search without them
    further = variants(params, how.confirm + 1, np.random.default_rng([how.seed, index, 1]))[1:]
    shape = shape or _shape(snap, hands, params)
    ctx = Context(shape, before, after, step, params.radius, snap.fixed)
    limit = how.max_pull * params.drag(shape.length)
    pool = candidates(ctx, how, rng)
    ex = how.executor or SERIAL
    width = max(1, ex.jobs)
    score: dict[Tuning, int] = {}
    away: set[Tuning] = set()   # candidates that reached another state somewhere
    seen: dict[str, bool] = {}  # near() of each reading, asked once

    def good(ok: bool, read: str | None, pull: float, t: Tuning) -> bool:
        if pull > limit:
            return False
        if ok or near is None or read is None:
            return ok
        if read not in seen:
            seen[read] = not _same(read, before) and bool(near(read))
        if seen[read]:
            away.add(t)
        return seen[read]

    def successes(ts: list[Tuning], on: list[RopeParameters]) -> list[int]:
        """On how many of the variants ``on`` each candidate of ``ts`` succeeds, all
        simulated at once."""
        nonlocal sims
        jobs = [(snap, hands, m, shape, before, after, step, t, index)
                for t in ts for m in on]
        results = list(ex.each(trial, jobs))
        sims += len(jobs)
        return [sum(good(ok, read, pull, t)
                    for ok, read, pull in results[k * len(on):(k + 1) * len(on)])
                for k, t in enumerate(ts)]
    log, tried, sims = [], 0, 0
    best = Found(Tuning(), 0, how.variants, 0, 0.0)
    confirmed: dict[Tuning, int] = {}   # the found candidates' successes on ``further``
    for n, lo in enumerate(range(0, len(pool), width)):
        # no batch is started that would, as long as the batches so far took on
        # average, end past the time limit
        spent = time.perf_counter() - start
        if n and spent + spent / n > how.seconds:
            break
        batch = pool[lo:lo + width]
        jobs = [(snap, hands, models[0], shape, before, after, step, t, index)
                for t in batch]
        passed = []
        for t, (ok, read, pull) in zip(batch, ex.each(trial, jobs)):
            tried += 1
            sims += 1
            score[t] = int(good(ok, read, pull, t))
            log.append((t, int(ok), read, pull))
            if score[t]:
                passed.append(t)
        if passed and how.variants > 1:
            for t, n in zip(passed, successes(passed, models[1:])):
                score[t] += n
        for t in batch:   # in the candidates' order: the rule first
            if score[t] > best.score:
                best = Found(t, score[t], how.variants, 0, 0.0, detour=t in away)
        if best.found and further:
            full = [t for t in batch if score[t] == how.variants]
            spent = time.perf_counter() - start
            if full and spent + spent / sims * len(full) * len(further) <= how.seconds:
                confirmed.update(zip(full, successes(full, further)))
                top = max(confirmed, key=confirmed.get)   # the first of the most
                best = Found(top, score[top], how.variants, 0, 0.0, detour=top in away,
                             confirmed=confirmed[top])
                if confirmed[top] < len(further):
                    continue   # a candidate that succeeds on them all may come
        if best.found:
            break
    best.tried, best.log, best.corners = tried, log, how.corners
    best.seconds = time.perf_counter() - start
    return best


def _shape(snap: Snapshot, hands: int, params: RopeParameters):
    from .shape import Shape
    return Shape.of(Rope.restore(snap, hands, params).curve())


def _same(read: str, state) -> bool:
    from ..model.notation import parse_state
    return parse_state(read).same_as(state)


def trial(job) -> tuple[bool, str | None, float]:
    """One candidate on one model variant: whether the step was reached, what the rope
    read back as (None: no state, or a simulation fault), and the hardest pull of a
    hand or fixture (N); a module-level function, so that it runs in a worker.  The
    step starts from the rope's own reading (``shape``): a copy on the model's own
    parameters then steps exactly as the rope will."""
    from .step import do_step
    snap, hands, params, shape, before, after, step, tuning, index = job
    rope = Rope.restore(snap, hands, params)
    try:
        record = do_step(rope, shape, before, after, step, index, None, tuning)
    except SimulationFault:
        return False, None, float("inf")
    # a reading with a fault (the rope passed through itself) is no state to go on from
    read = record.reached.notation() if record.reached is not None and not record.fault \
        else None
    return record.ok, read, record.tension
