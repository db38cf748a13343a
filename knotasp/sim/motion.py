"""From a step's grasps and unit motions to each hand's trajectory in space.

Every hand takes its segment at the middle of the segment's arc length on the
physical rope, but for two roles (:func:`grasp_point`).  A hand that holds (``hold L_x``) stays where it took the rope.  A
moving hand follows the rule of its operation type and its role in the operation's
crossing region, computed from the rope's current shape (:class:`~.shape.Shape`); the
rules are listed in docs/simulation.md.  The frame of a grasp point: ``t`` the rope's
tangent in the table's plane (from E_l towards E_r), ``z`` up, ``n = z x t``.  Signs
as in docs/criteria.md: ``T_c+`` along ``t``; ``T_p+`` towards the other part of the
crossing region; a rotation ``+`` is a left-handed turn about its axis (a right-handed
turn by a negative angle).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..model.state import State
from .shape import Shape

#: the speed of a hand (m/s)
SPEED = 0.15
#: how far past its target a hand carries a strand (m)
MARGIN = 0.03
#: how much of the loop (RO_I) or the tail (RO_IV) a pull takes out, in its length
PULL = 2.0
#: how far past its crossing RO_IV's tail is drawn back, in the tail's length
TAIL = 1.0
#: how far across the other part ``T_p+`` carries a strand, in their distance
ACROSS_FACTOR = 2.0
#: how high ``T_p`` carries a strand that passes over, in the rope's radius
CARRY = 12
#: how high a crossing operation carries the tail, and how far past the crossed
#: segment it lays it down (m): the rope hanging from the hand is then in the air
#: while the hand crosses, and comes down across the segment
LAY = 0.08


@dataclass
class HandPath:
    """One hand during one step: where it takes the rope and the poses it goes
    through, ``(time, position, quaternion)`` from the start of the step."""

    segment: str
    motion: str | None
    #: arc length of the grasp point, and the point itself
    s: float
    point: np.ndarray
    poses: list[tuple[float, np.ndarray, np.ndarray]] = field(default_factory=list)
    #: a hand the motion search added, which holds the rope while the others move
    anchor: bool = False
    #: a second hand this one's rule asks for (CO_IV's tail passing under a strand: the
    #: hand that lifts that strand), run beside it as an anchor is
    helper: "HandPath | None" = None
    #: the rule's next phase: called with the rope's reading (a Shape, or None where
    #: it reads as no state) and this path once the poses so far are done, it adds
    #: the poses that follow (a fold's second crossing, laid where the loop of its
    #: first now lies) and returns the hands that join then (holding the rope)
    then: object = field(default=None, repr=False, compare=False)

    @property
    def duration(self) -> float:
        return self.poses[-1][0] if self.poses else 0.0

    def pose(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """The pose at time ``t``: positions interpolated, rotations slerped."""
        times = [p[0] for p in self.poses]
        if t <= times[0]:
            return self.poses[0][1], self.poses[0][2]
        if t >= times[-1]:
            return self.poses[-1][1], self.poses[-1][2]
        k = int(np.searchsorted(times, t)) - 1
        (t0, p0, q0), (t1, p1, q1) = self.poses[k], self.poses[k + 1]
        u = (t - t0) / (t1 - t0) if t1 > t0 else 1.0
        return p0 + u * (p1 - p0), slerp(q0, q1, u)

    def cut(self, t: float) -> None:
        """End the trajectory at time ``t`` (the hand stopped there)."""
        if t >= self.duration:
            return
        pos, quat = self.pose(t)
        self.poses = [p for p in self.poses if p[0] < t] + [(t, pos, quat)]

    def to_json(self) -> dict:
        return {"segment": self.segment, "motion": self.motion, "anchor": self.anchor,
                "arc_length": round(self.s, 5),
                "grasp_point": [round(float(x), 5) for x in self.point],
                "poses": [{"t": round(t, 4), "position": [round(float(x), 5) for x in p],
                           "quaternion": [round(float(x), 6) for x in q]}
                          for t, p, q in self.poses]}


# -- rotations ------------------------------------------------------------------------
def axis_angle(axis, angle: float) -> np.ndarray:
    a = np.asarray(axis, dtype=float)
    a = a / np.linalg.norm(a)
    return np.r_[np.cos(angle / 2), np.sin(angle / 2) * a]


def qmul(a, b) -> np.ndarray:
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return np.array([w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                     w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2])


def rotate(q, v) -> np.ndarray:
    """The vector ``v`` turned by the unit quaternion ``q``."""
    qv = np.r_[0.0, v]
    return qmul(qmul(q, qv), q * np.array([1, -1, -1, -1]))[1:]


def slerp(q0, q1, u: float) -> np.ndarray:
    d = float(np.dot(q0, q1))
    if d < 0:
        q1, d = -q1, -d
    if d > 0.9995:
        q = q0 + u * (q1 - q0)
        return q / np.linalg.norm(q)
    th = np.arccos(d)
    return (np.sin((1 - u) * th) * q0 + np.sin(u * th) * q1) / np.sin(th)


def turn(sign: str) -> float:
    """The angle of a half turn ``+`` (left-handed: negative) or ``-``."""
    return -np.pi if sign == "+" else np.pi


# -- the rules ------------------------------------------------------------------------
@dataclass
class Context:
    """What a rule sees: the rope now, the planned states and the step."""

    shape: Shape
    before: State
    after: State
    step: object
    radius: float
    #: the rope's fixed ends ("left", "right")
    fixed: tuple = ()

    @property
    def by_role(self) -> dict[str, str]:
        """The operation's region: each role's segment."""
        return {r: g for r, g in self.step.region}

    def role(self, segment: str) -> str | None:
        return next((r for r, g in self.step.region if g == segment), None)

    def ends(self, segment: str) -> list:
        """The passages of the state at the segment's two ends (one for an end segment)."""
        k, ps = self.index(segment), self.before.passages
        return [ps[i] for i in (k - 1, k) if 0 <= i < len(ps)]

    def index(self, segment: str) -> int:
        return self.before.segments().index(segment)

    def interval(self, segment: str) -> tuple[float, float]:
        return self.shape.segment(self.index(segment))

    def crossings(self) -> list[int]:
        """The crossings of the operation that the rope has now (those named in its
        printed name; a crossing operation names the crossing it makes)."""
        import re
        present = {p.crossing for p in self.before.passages}
        return [c for c in map(int, re.findall(r"C(\d+)", self.step.operation))
                if c in present]

    def segment_at(self, s: float) -> str:
        """The name of the segment at arc length ``s``."""
        names = self.before.segments()
        return next((g for k, g in enumerate(names) if s <= self.shape.segment(k)[1]),
                    names[-1])

    def centre(self, segment: str) -> np.ndarray:
        lo, hi = self.interval(segment)
        return self.shape.at((lo + hi) / 2)

    def others(self, segment: str) -> list[str]:
        return [g for _, g in self.step.region if g != segment]


#: how near its bigon's crossing a neighbour of a bigon's side is taken (m)
NEAR = 0.03
#: how near its end a crossing operation's tail is taken (m)
TIP = 0.05


def grasp_point(ctx: Context, segment: str) -> float:
    """Where a hand takes a segment (arc length): the middle of the segment, except a
    neighbour of a bigon's side (RO_II's ``*_before`` and ``*_after``), which is taken
    :data:`NEAR` from the bigon's crossing (or at its middle, when that is nearer), so
    that pulling it pulls the side, and a crossing operation's tail (and the end that
    lays CO_I's loop or CO_II's fold), taken :data:`TIP` from its end (or a third of
    the way), so that the hand leads it."""
    lo, hi = ctx.interval(segment)
    role = ctx.role(segment) or ""
    if ctx.step.kind == "crossing" and (ctx.by_role.get("tail") == segment
                                        or _lays_a_loop(ctx, segment)
                                        or _folds(ctx, segment)):
        # a tail to be carried across: taken near its end, so that the hand leads it
        tip = min(TIP, (hi - lo) / 3)
        return hi - tip if hi >= ctx.shape.length - 1e-9 else lo + tip
    if role.endswith("_before"):
        return max((lo + hi) / 2, hi - NEAR)
    if role.endswith("_after"):
        return min((lo + hi) / 2, lo + NEAR)
    return (lo + hi) / 2


@dataclass(frozen=True)
class Tuning:
    """The quantitative parameters of a step's motion, which a motion search varies
    (:mod:`.search`; docs/simulation.md, "Motion search"): each moving hand's
    trajectory by its rule, changed by them.  ``Tuning()`` is the rule itself."""

    #: the grasp point moved along its segment, in the segment's length (+: towards E_r)
    shift: float = 0.0
    #: the hand's displacement in the table's plane scaled by this (an in-place turn,
    #: ``R_p`` about a horizontal axis: the turn's angle scaled by this)
    reach: float = 1.0
    #: its height above the grasp point scaled by this
    lift: float = 1.0
    #: its displacement in the table's plane turned by this angle (rad, anticlockwise
    #: seen from above; an in-place ``R_p``: its axis turned so)
    angle: float = 0.0
    #: a free hand holds the rope at this arc length (m) while the others move
    #: (None: no anchor)
    anchor: float | None = None
    #: a free hand lifts the strand that a crossing operation's tail is to pass under,
    #: while the tail goes under it (CO_IV)
    helper: bool = False

    def to_json(self) -> dict:
        return {"shift": round(self.shift, 4), "reach": round(self.reach, 4),
                "lift": round(self.lift, 4), "angle": round(self.angle, 4),
                "anchor": None if self.anchor is None else round(self.anchor, 5),
                "helper": self.helper}


def tuned_point(ctx: Context, segment: str, tuning: Tuning) -> float:
    """The grasp point of :func:`grasp_point` moved by ``tuning.shift``, kept inside
    the segment (a tenth of its length from its ends)."""
    s = grasp_point(ctx, segment)
    if not tuning.shift:
        return s
    lo, hi = ctx.interval(segment)
    margin = 0.1 * (hi - lo)
    return float(np.clip(s + tuning.shift * (hi - lo), lo + margin, hi - margin))


def path(ctx: Context, segment: str, motion: str | None, q0, tuning: Tuning = Tuning()
         ) -> HandPath:
    """The trajectory of one hand: the rule of its unit motion, with the distances and
    targets of its operation type and role (docs/simulation.md, "Motion rules"),
    changed by ``tuning``."""
    hp = _rule(ctx, segment, motion, q0, tuned_point(ctx, segment, tuning), tuning)
    if tuning != Tuning(anchor=tuning.anchor, helper=tuning.helper):
        _tune(hp, tuning)
        if hp.helper is not None:   # it keeps pace with the hand it helps
            _retime(hp.helper, hp)
    return hp


def _retime(helper: HandPath, hp: HandPath) -> None:
    """The helper's poses at the same fractions of the (tuned) hand's duration."""
    old = helper.poses[-1][0] or 1.0
    helper.poses = [(t / old * hp.duration, x, q) for t, x, q in helper.poses]


def _tune(hp: HandPath, tuning: Tuning) -> None:
    """Every pose's displacement from the grasp point turned by ``tuning.angle`` and
    scaled by ``tuning.reach`` in the table's plane and by ``tuning.lift`` in height;
    the times stretched with the distances, so that the hand keeps its speed."""
    p0 = hp.point
    poses, t_new = [hp.poses[0]], 0.0
    for (t0, a, _), (t1, b, q) in zip(hp.poses, hp.poses[1:]):
        d = b - p0
        u, v = _turned_in_plane(d, tuning.angle)
        x = p0 + np.array([tuning.reach * u, tuning.reach * v, tuning.lift * d[2]])
        old = float(np.linalg.norm(b - a))
        new = float(np.linalg.norm(x - poses[-1][1]))
        t_new += (t1 - t0) * (new / old) if old > 1e-9 else (t1 - t0)
        poses.append((t_new, x, q))
    hp.poses = poses


def _turned_in_plane(v, angle: float) -> tuple[float, float]:
    """The table-plane part of ``v`` turned by ``angle`` (rad, anticlockwise seen from
    above)."""
    c, s = np.cos(angle), np.sin(angle)
    return c * v[0] - s * v[1], s * v[0] + c * v[1]


def _rule(ctx: Context, segment: str, motion: str | None, q0, s: float,
          tuning: Tuning = Tuning()) -> HandPath:
    p0 = ctx.shape.at(s)
    helper = tuning.helper
    hp = HandPath(segment, motion, s, p0, [(0.0, p0, q0)])
    if motion is None:
        return hp
    kind, sign = motion[:3], motion[3]
    t, z = ctx.shape.tangent(s), np.array([0.0, 0.0, 1.0])
    lift = np.array([0.0, 0.0, 3 * ctx.radius])
    if kind == "T_c" and ctx.role(segment) == "tail":
        _retrace(ctx, hp, segment, s, q0, helper=helper)
    elif kind == "T_p" and ctx.step.kind == "crossing" and \
            ctx.by_role.get("tail") == segment and "crossed" in ctx.by_role:
        _cross_with_tail(ctx, hp, segment, s, q0, helper=helper)
    elif kind == "R_p" and _lays_a_loop(ctx, segment):
        _cross_with_tail(ctx, hp, segment, s, q0, crossed=segment)
    elif _folds(ctx, segment):
        _cross_with_tail(ctx, hp, segment, s, q0, crossed=segment, fold=True, helper=helper)
    elif kind == "T_c":
        way = t if sign == "+" else -t
        _go(hp, [p0 + lift, p0 + lift + _pull_distance(ctx, segment) * way], q0)
    elif kind == "T_p":
        target = _other_part(ctx, segment, p0)
        toward = target - p0
        toward[2] = 0.0
        dist = float(np.linalg.norm(toward))
        toward = toward / dist if dist > 0 else np.cross(z, t)
        if sign == "+":   # towards the other part and across it, to as far beyond
            end = p0 + (ACROSS_FACTOR * dist + MARGIN) * toward
        else:             # away from it
            end = p0 - (dist + MARGIN) * toward
        # an over strand is carried; an under strand slides (CO_II's by its role)
        over = ctx.role(segment) == "over" if ctx.step.type == "II" and \
            ctx.step.kind == "crossing" else _over(ctx, segment)
        high = np.array([0.0, 0.0, CARRY * ctx.radius]) if over else np.zeros(3)
        _go(hp, [p0 + high, end + high, end], q0)
    elif kind == "R_c":
        # a full turn of torsion, towards the region's side of the hand, while the hand
        # draws back along the axis as much as a pull would: a twist alone runs off a
        # free end
        away = _away_from_region(ctx, segment, s, t)
        angle = 2 * turn(sign) * (1 if np.dot(away, t) > 0 else -1)
        d = _pull_distance(ctx, segment)
        _go(hp, [p0 + lift], q0)
        _turn(hp, p0 + lift, q0, t, angle, seconds=2.0, towards=p0 + lift + d * away,
              turns=16)
    elif kind == "R_p":
        axis = _other_part(ctx, segment, p0) - p0
        axis[2] = 0.0
        if np.linalg.norm(axis) == 0:
            axis = np.cross(z, t)
        lo, hi = ctx.interval(segment)
        up = p0 + np.array([0.0, 0.0, max(0.25 * (hi - lo), 3 * ctx.radius)])
        # a turn in place has no displacement in the table's plane for the tuning to
        # scale and turn (:func:`_tune`): its reach scales the turn and its angle turns
        # the axis about the vertical
        axis = np.array([*_turned_in_plane(axis, tuning.angle), 0.0])
        _go(hp, [up], q0)
        _turn(hp, up, q0, axis, turn(sign) * tuning.reach)
        _go(hp, [p0 + lift], hp.poses[-1][2])
    return hp


def has_helper(ctx: Context) -> bool:
    """Whether the step's rule has a second hand to offer (``Tuning.helper``): a hand
    lifting the strand CO_IV's tail is laid under, pinning a fold's loop (CO_II of the
    straight rope), or lifting the strand RO_IV's tail is drawn out from under."""
    if ctx.step.kind == "crossing":
        return "crossed" in ctx.by_role or any(_folds(ctx, g) for _, g in ctx.step.region)
    tail = ctx.by_role.get("tail")
    return ctx.step.type == "IV" and tail is not None and not _over(ctx, tail) and \
        any(g.segment == tail and (g.motion or "").startswith("T_c") for g in ctx.step.grasps)


#: how high a helper lifts the strand RO_IV's tail is drawn out from under (m)
LIFT_STRAND = 0.03


def _retrace(ctx: Context, hp: HandPath, segment: str, s: float, q0,
             helper: bool = False) -> None:
    """RO_IV's tail drawn back out of its crossing: the hand goes back along the rope's
    own path, beside it (4 radii to the side, so that the tail folds into a hairpin),
    past the crossing by :data:`TAIL` times the tail's length and :data:`MARGIN`; it
    slides on the table when the tail passes under there, and is carried over it when
    the tail passes above.  With ``helper``, where the tail passes under, a second hand
    lifts the strand above it at the crossing by :data:`LIFT_STRAND` while the tail is
    drawn out (a jammed knot presses the strand down on the tail), and lowers it
    after."""
    lo, hi = ctx.interval(segment)
    at_right = hi >= ctx.shape.length - 1e-9
    cross = lo if at_right else hi            # the tail's own crossing
    back = -1.0 if at_right else 1.0          # along the rope, towards the crossing
    # past the crossing by the tail's own length: the fold the tail makes is then drawn
    # out from under (or over) the strand it crossed
    end = cross + back * ((hi - lo) * TAIL + MARGIN)
    over = _over(ctx, segment)
    n_pts = 12
    pts = []
    for k in range(1, n_pts + 1):
        u = s + (end - s) * k / n_pts
        tan = ctx.shape.tangent(u)
        side = np.cross(np.array([0.0, 0.0, 1.0]), tan) * 4 * ctx.radius
        x = ctx.shape.at(u) + side
        x[2] = (7 if over else 1) * ctx.radius
        pts.append(x)
    _go(hp, pts, q0)
    if helper and not over:
        # the other passage of the tail's crossing: the strand the tail is under
        mine = ctx.ends(segment)[0]   # the tail's own passage (an end segment has one)
        other = next(j for j, p in enumerate(ctx.before.passages)
                     if p.crossing == mine.crossing and p is not mine)
        s_o = float(ctx.shape.passages[other])
        at = ctx.shape.at(s_o)
        up = at + np.array([0.0, 0.0, LIFT_STRAND])
        t_up, t = hp.poses[min(3, len(hp.poses) - 1)][0], hp.duration
        hp.helper = HandPath(ctx.segment_at(s_o), None, s_o, at,
                             [(0.0, at, q0), (t_up, up, q0), (0.85 * t, up, q0), (t, at, q0)],
                             anchor=True)


def _lays_a_loop(ctx: Context, segment: str) -> bool:
    """CO_I of the segment ending at E_r, when that end is free: the loop is laid by swinging the end
    round (``R_p`` about the vertical) and across the rope behind it, as CO_IV lays a
    tail across a segment; the loop's crossing is the one the step makes."""
    if ctx.step.kind != "crossing" or ctx.step.type != "I" or ctx.role(segment) != "twisted":
        return False
    # the loop is laid by the end E_r (the tail's rule): that end must be free
    return ctx.index(segment) == len(ctx.before.passages) and "right" not in ctx.fixed


def _folds(ctx: Context, segment: str) -> bool:
    """CO_II of one segment over itself (the straight rope folded over itself), when
    the segment ends at a free E_r: the end lays a loop as CO_I's does, and then goes
    on across the rope before the loop a second time (:func:`_cross_with_tail`)."""
    if ctx.step.kind != "crossing" or ctx.step.type != "II":
        return False
    roles = ctx.by_role
    return roles.get("over") == segment == roles.get("under") and \
        ctx.index(segment) == len(ctx.before.passages) and "right" not in ctx.fixed


#: a fold's second crossing: how far along the loop from its crossing the tail crosses
#: it, how high the hand carries the tail there and how far past it lays it (m)
FOLD = 0.04
FOLD_LIFT = 0.04
FOLD_PAST = 0.04


def _fold_over_loop(now, hp: HandPath, radius: float, q0, pin: bool = False) -> list:
    """A fold's second phase, from the rope's reading ``now`` once the loop is laid: the
    hand carries the tail over the loop :data:`FOLD` along it from the crossing the
    loop begins at (the rope beside that crossing towards the end the hand holds), from
    the side the hand is on to the other, and lowers it there.  Where the rope does not
    read as one loop, the hand stays: the settled rope tells what it reached.  With
    ``pin`` (a hand is free), a second hand holds the tail where it crosses the rope,
    as one would pin that crossing while the other hand lays the tail round (alone,
    the tail drags its crossing off the rope's bend); the hands that join are
    returned."""
    if now is None or now.state.n != 1:
        return []
    lo, hi = now.segment(1)   # the loop: between the crossing's two passages
    y_s = lo + min(FOLD, (hi - lo) / 3)
    y = now.at(y_s)
    y[2] = 0.0
    n = np.cross([0.0, 0.0, 1.0], now.tangent(y_s))
    p = hp.poses[-1][1]
    side = 1.0 if float(np.dot(p - y, n)) > 0 else -1.0
    up = np.array([0.0, 0.0, FOLD_LIFT])
    last = y - side * FOLD_PAST * n
    t0 = hp.duration
    _go(hp, [p + up, y + side * 0.5 * FOLD_PAST * n + up, last + up,
             last + np.array([0.0, 0.0, radius])], q0)
    if not pin:
        return []
    s_q = float(now.passages[1])   # the tail's passage of the loop's crossing
    at = now.at(s_q)
    return [HandPath(hp.segment, None, s_q, at, [(t0, at, q0), (hp.duration, at, q0)],
                     anchor=True)]


def _cross_with_tail(ctx: Context, hp: HandPath, segment: str, s: float, q0,
                     crossed: str | None = None, helper: bool = False,
                     fold: bool = False) -> None:
    """CO_IV: the tail, taken near its end, carried across the crossed segment, so
    that the rope the hand draws after it comes down across that segment: high above
    it when the tail is to pass over, at the table when under.  The hand crosses at
    the crossed segment's middle (on a rope of no crossing, half the rope back from
    the grasp), from the side it is on; on a rope of no crossing either side will
    do, and the side is the one that gives the new crossing its planned type with the
    tail passing over.  A fold (CO_II of the straight rope) crosses the rope twice:
    the loop is laid so, and then, from the rope's reading, the tail is laid across the
    loop (:func:`_fold_over_loop`)."""
    from ..model.planarity import KNOT_SIGN
    c = int(ctx.step.operation.split("(C")[1].split(")")[0].split(",")[0])
    at = [k for k, p in enumerate(ctx.after.passages) if p.crossing == c]
    at_right = ctx.index(segment) == len(ctx.before.passages)
    tail_k = at[1] if at_right else at[0]
    planned = ctx.after.passages[tail_k]
    sigma = KNOT_SIGN[planned.sign]
    crossed = crossed or ctx.by_role["crossed"]
    if crossed == segment:  # the straight rope: half of it back from the grasp
        x_s = s - ctx.shape.length / 2 if at_right else s + ctx.shape.length / 2
    else:
        lo, hi = ctx.interval(crossed)
        x_s = (lo + hi) / 2
    x = ctx.shape.at(x_s)
    x[2] = 0.0
    u = ctx.shape.tangent(x_s)
    n = np.cross([0.0, 0.0, 1.0], u)
    p0 = hp.point
    # the rope the hand lays across the segment runs against the hand's motion towards
    # E_r when the tail is E_r's (it is the rope behind the hand, laid down from the
    # far side back), with it when E_l's: the crossing's sign is that of (o x u) . z
    trail = -1.0 if at_right else 1.0
    if ctx.before.n == 0:
        over, v = True, sigma * trail * n
    else:
        side = 1.0 if float(np.dot(p0 - x, n)) > 0 else -1.0
        v = -side * n   # from the hand's side across to the other
        # over when (trail v x u) . z has the planned sign; else the tail passes under
        over = float(np.sign(np.dot(np.cross(trail * v, u), [0.0, 0.0, 1.0]))) == sigma
    width = max(0.03, 0.5 * float(np.linalg.norm((p0 - x)[:2])))
    height = np.array([0.0, 0.0, LAY if over else ctx.radius])
    a = x - width * v + height
    b = x + LAY * v + height
    _go(hp, [p0 + height, a, b, b - height + np.array([0.0, 0.0, ctx.radius])], q0)
    if fold:
        hp.then = lambda now, hp: _fold_over_loop(now, hp, ctx.radius, q0, pin=helper)
    if helper and not over and crossed != segment:
        # a second hand lifts the crossed segment's middle while the tail goes under it:
        # up by the time the hand reaches the near side, down once it is past
        (t_a, _, _), (t_b, _, _) = hp.poses[2], hp.poses[3]
        up = x + np.array([0.0, 0.0, LAY])
        at = ctx.shape.at(x_s)
        hp.helper = HandPath(crossed, None, float(x_s), at,
                             [(0.0, at, q0), (t_a, up, q0), (t_b, up, q0),
                              (hp.duration, at, q0)], anchor=True)


def _go(hp: HandPath, points, q) -> None:
    t, p = hp.poses[-1][0], hp.poses[-1][1]
    for x in points:
        t += max(float(np.linalg.norm(x - p)) / SPEED, 0.05)
        hp.poses.append((t, np.asarray(x, dtype=float), q))
        p = x


def _turn(hp: HandPath, at, q0, axis, angle: float, seconds: float = 1.0, towards=None,
          turns: int = 8) -> None:
    """Turn from ``q0`` by ``angle`` (rad) about ``axis`` (in the world's frame), in
    ``turns`` pieces, moving from ``at`` to ``towards`` meanwhile.  The axis is given,
    not recovered from the end pose: a full turn ends where it began."""
    t = hp.poses[-1][0]
    at = np.asarray(at, dtype=float)
    end = at if towards is None else np.asarray(towards, dtype=float)
    for k in range(1, turns + 1):
        u = k / turns
        hp.poses.append((t + seconds * u, at + u * (end - at),
                         qmul(axis_angle(axis, u * angle), q0)))


def _away_from_region(ctx: Context, segment: str, s: float, t) -> np.ndarray:
    """The tangent direction that leads away from the operation's region."""
    lo = min(ctx.interval(g)[0] for _, g in ctx.step.region)
    hi = max(ctx.interval(g)[1] for _, g in ctx.step.region)
    a, b = ctx.interval(segment)
    return t if (a + b) / 2 - lo >= hi - (a + b) / 2 else -t


def _over(ctx: Context, segment: str) -> bool:
    """Whether the segment passes above at its crossings (it is carried over)."""
    return any(p.layer == "a" for p in ctx.ends(segment))


#: for a side of a bigon (RO_II), the side it moves across
ACROSS = {"upper": "lower", "lower": "upper"}


def _other_part(ctx: Context, segment: str, p0) -> np.ndarray:
    """What ``T_p`` moves towards and what ``R_p`` turns about: for a side of a bigon,
    the other side's middle; for a strand of a triangle (AO_III), the crossing of the
    other two; otherwise the operation's crossing nearest the grasp."""
    role, by_role = ctx.role(segment), ctx.by_role
    if role in ACROSS and ACROSS[role] in by_role:
        return ctx.centre(by_role[ACROSS[role]])
    if ctx.step.type == "III":
        return _opposite_crossing(ctx, segment, p0)
    xs = [ctx.shape.crossing(ctx.before, c) for c in ctx.crossings()]
    if not xs and ctx.others(segment):
        return np.mean([ctx.centre(g) for g in ctx.others(segment)], axis=0)
    if not xs:  # a segment alone (CO_I's twisted segment): to its side, in the plane
        s = grasp_point(ctx, segment)
        return p0 + np.cross([0.0, 0.0, 1.0], ctx.shape.tangent(s)) * MARGIN
    return _nearest(xs, p0)


def _nearest(points, p0) -> np.ndarray:
    """The point of ``points`` nearest ``p0`` in the table's plane."""
    return min(points, key=lambda x: float(np.linalg.norm((x - p0)[:2])))


def _opposite_crossing(ctx: Context, segment: str, p0) -> np.ndarray:
    """The crossing of a triangle (AO_III) that ``segment`` does not pass."""
    mine = {p.crossing for p in ctx.ends(segment)}
    rest = [c for c in ctx.crossings() if c not in mine]
    return _nearest([ctx.shape.crossing(ctx.before, c) for c in rest or ctx.crossings()], p0)


def _pull_distance(ctx: Context, segment: str) -> float:
    """How far a pull along the axis goes: as much rope as the operation must take out
    of its region (RO_I's loop, RO_IV's tail, RO_II's lower side), times
    :data:`PULL`, and a margin."""
    by_role = ctx.by_role
    inner = next((by_role[r] for r in ("loop", "tail", "lower", "upper") if r in by_role),
                 None)
    if inner is None:
        return 0.1 + MARGIN
    a, b = ctx.interval(inner)
    return (b - a) * PULL + MARGIN
