"""The paper's Fig. 10 on the physical rope: a rope whose end axes are aligned, one
end twisted and moved towards the other along the axis, makes a loop of one crossing,
its type given by the direction of the twist.

The rope is straight and free of gravity, its left end clamped and its right end held
by a hand that grips stiffly (so that it passes its torque on).  The hand first moves
towards the left end by ``slack`` of the rope's length, then turns about the axis in
steps; the rope is read along the smallest principal axis of its shape (the plane the
loop opens in) after each, and the twist at which the reading first has a crossing is
the result.  It is compared with Greenhill's critical twist of a clamped rod, the twist
at which a straight rod buckles: ``2.86 pi EI / GJ`` (a twisting moment of
``2.86 pi EI / L``).

:func:`greenhill_onset` is Greenhill's own case on the same rope: straight, clamped at
both ends (no slack), free of gravity, twisted slowly; the onset of buckling is read
from the rope's centre line, where its largest distance from the axis, shrinking
while the twist stiffens it, turns and grows to twice its least.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..drawing.curve import state_from_curve
from ..errors import KnotaspInputError
from ..model.state import State
from .motion import axis_angle, qmul, turn
from .rope import Rope, RopeParameters


@dataclass
class TwistedLoop:
    """Where the loop appeared."""

    #: the state read back (None: no loop within the twist tried)
    state: State | None
    #: the hand's twist when it appeared (rad)
    twist: float
    #: Greenhill's critical twist of a clamped rod of these stiffnesses (rad)
    greenhill: float
    #: the rope's centre line then (m)
    curve: np.ndarray


def greenhill(params: RopeParameters) -> float:
    """Greenhill's critical twist of a clamped rod, ``2.86 pi EI / GJ`` (rad)."""
    return 2.86 * np.pi * params.bending_stiffness / params.twisting_stiffness


def twisted_loop(direction: str = "+", *, slack: float = 0.3, length: float = 0.6,
                 turns: float = 5.0, params: RopeParameters | None = None,
                 beyond: float = 0.0, hold: float = 0.3) -> TwistedLoop:
    """Twist a clamped rope ``direction`` (``+``: left-handed, as the crossing type) with
    its ends ``slack`` of its length nearer than straight, until a loop appears or
    ``turns`` full turns have been given.  With ``beyond``, the hand goes on twisting by
    that many radians after the loop appeared, so that it opens (for a picture); the
    curve is then the rope's at the end.  The hand turns by 0.05 rad every ``hold``
    seconds."""
    params = params or RopeParameters(scale=length, timestep=0.001, damping=0.001,
                                      gravity=0.0, grip_time=0.002)
    n = max(8, int(round(length / params.segment)) + 1)
    s = np.linspace(0.0, 1.0, n)
    # a small bow in the plane, so that the rope knows which way to bend first
    points = np.column_stack([s, 5e-3 * np.sin(np.pi * s), np.zeros(n)])
    rope = Rope(points, fixed=("left",), hands=1, params=params)
    rope.grasp(0, len(rope.bodies) - 1)
    start, q0 = rope.hand_pose(0)
    axis = np.array([1.0, 0.0, 0.0])
    near = start - axis * slack * length
    for k in range(1, 101):
        rope.set_hand(0, start + (near - start) * k / 100, q0)
        rope.step(20)
    sense = turn(direction) / np.pi        # -1 for a left-handed turn
    phi, dphi = 0.0, 0.05
    while phi < turns * 2 * np.pi:
        phi += dphi
        rope.set_hand(0, near, qmul(axis_angle(axis, sense * phi), q0))
        rope.step(int(round(hold / params.timestep)))
        rope.check_finite("twisting the rope")
        curve = rope.curve()
        view = np.linalg.svd(curve - curve.mean(axis=0))[2][2]
        try:
            state = state_from_curve(curve, direction=tuple(view))
        except KnotaspInputError:
            continue
        if state.n:
            for k in range(1, int(round(beyond / dphi)) + 1):
                rope.set_hand(0, near, qmul(axis_angle(axis, sense * (phi + k * dphi)), q0))
                rope.step(int(round(hold / params.timestep)))
            rope.check_finite("twisting the rope")
            return TwistedLoop(state, phi, greenhill(params), rope.curve())
    return TwistedLoop(None, phi, greenhill(params), rope.curve())


@dataclass
class Buckling:
    """Where a straight clamped rope began to buckle under twist."""

    #: the twist at the onset (rad; None: none within the twist tried)
    twist: float | None
    #: Greenhill's critical twist of these stiffnesses (rad)
    greenhill: float
    #: (twist, the centre line's largest distance from the axis) after every step
    trace: list


def greenhill_onset(*, length: float = 0.6, segment: float = 0.02, step: float = 0.02,
                    hold: float = 0.3, bow: float = 1e-4, upto: float = 1.6,
                    params: RopeParameters | None = None) -> Buckling:
    """Twist a straight rope of ``length`` (m), clamped at both ends with no slack and
    no gravity, by ``step`` radians every ``hold`` seconds, up to ``upto`` times
    Greenhill's twist; ``bow`` (m) is the small bow it starts with, so that it knows
    which way to bend; it is the rod's rest shape (an imperfect rod, as in the
    theory of buckling: a rod straight at rest would straighten itself first, and its
    distance from the axis would shrink towards nothing).  The onset is the first twist
    at which the centre line's largest distance from the axis is twice the least it has
    had (it shrinks while the twist stiffens the rod, and grows once the rod
    buckles)."""
    params = params or RopeParameters(scale=length, timestep=0.001, damping=0.001,
                                      gravity=0.0, grip_time=0.002, segment=segment,
                                      straight=False)
    n = max(8, int(round(length / params.segment)) + 1)
    s = np.linspace(0.0, 1.0, n)
    points = np.column_stack([s, bow / length * np.sin(np.pi * s), np.zeros(n)])
    rope = Rope(points, fixed=("left",), hands=1, params=params)
    rope.grasp(0, len(rope.bodies) - 1)
    start, q0 = rope.hand_pose(0)
    axis = np.array([1.0, 0.0, 0.0])
    rope.step(int(round(0.2 / params.timestep)))
    critical = greenhill(params)
    phi, least, onset, trace = 0.0, np.inf, None, []
    while phi < upto * critical:
        phi += step
        rope.set_hand(0, start, qmul(axis_angle(axis, -phi), q0))
        rope.step(int(round(hold / params.timestep)))
        rope.check_finite("twisting the rope")
        c = rope.curve()
        off = float(np.max(np.linalg.norm(c[:, 1:] - c[0, 1:], axis=1)))
        trace.append((phi, off))
        least = min(least, off)
        if onset is None and off > 2 * least:
            onset = phi
            break
    return Buckling(onset, critical, trace)
