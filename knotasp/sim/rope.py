"""The physical rope: MuJoCo's cable, a discrete elastic rod with bending and twisting
stiffness, lying on a table with gravity, friction and self-contact, held by fixtures
and by hands.

The rope is built from a state's drawing (:func:`knotasp.drawing.layout.geometry`):
the curve is scaled to metres (:attr:`RopeParameters.scale`), resampled into bodies of
about :attr:`RopeParameters.segment` metres, and laid just above the table, the under
strand of each crossing on the table and the over strand raised by a diameter, so that
it settles with every crossing as drawn.  A fixed end is held by the world: ``E_l`` is
the cable's first body, built without a joint, and ``E_r`` is welded to the world.  A
hand is a mocap body; grasping welds it to the rope's body nearest the grasp point
(MuJoCo's ``weld`` equality, added and compiled in place with ``MjSpec.recompile``, so
the rope keeps its state), and letting go removes the weld.

Contact: every capsule collides with the table and with every capsule of the rope but
its two neighbours (MuJoCo filters a body's contact with its parent), so a strand
cannot be pushed through another.  The cable plugin's stiffness is in pascal: Young's
modulus for bending, the shear modulus for twisting (docs/simulation.md).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from ..errors import KnotaspError


class SimulationFault(KnotaspError):
    """The simulation itself failed (positions that are not finite, or a rope that
    passed through itself): not a result about the plan, but a fault of the model,
    named by the step."""


#: how far a rope's friction, stiffness and damping may lie from the model's: the
#: executed rope of a seed, and the model variants a motion search tries
VARIATION = 0.25


@dataclass(frozen=True)
class RopeParameters:
    """The rope model's parameters, in SI units (docs/simulation.md)."""

    #: metres per unit of the drawing (a drawing fits a box of 1 x 1)
    scale: float = 0.2
    #: the rope's radius (m)
    radius: float = 0.003
    #: the length of one body of the cable (m), about
    segment: float = 0.02
    #: Young's modulus (Pa): bending stiffness E * pi r^4 / 4
    bend: float = 5e4
    #: shear modulus (Pa): twisting stiffness G * pi r^4 / 2
    twist: float = 2e4
    #: the rope's density (kg/m^3)
    density: float = 1100.0
    #: damping of every joint of the cable (N m s / rad)
    damping: float = 0.002
    #: sliding friction of the rope on the table
    friction: float = 0.8
    #: sliding friction of the rope on itself (MuJoCo takes the larger of two geoms'
    #: coefficients, so the table's is at least this)
    self_friction: float = 0.2
    #: the time step of the integrator (s)
    timestep: float = 0.002
    #: the rope's pieces collide with each other (off only to show what it prevents)
    self_contact: bool = True
    #: gravity (m/s^2); 0 for a rope in free space
    gravity: float = 9.81
    #: the time constant of a hand's grip (s, MuJoCo's solref): smaller holds stiffer
    grip_time: float = 0.02
    #: the rope is straight at rest (the cable plugin's ``flat``): a rope has no memory
    #: of the shape it was laid in.  False makes the laid shape the rest shape
    straight: bool = True

    def varied(self, rng, spread: float = VARIATION) -> "RopeParameters":
        """Another rope of the same make: friction (on the table and on itself),
        bending and twisting stiffness and damping each scaled by a factor drawn
        uniformly within ``1 +- spread`` from ``rng`` (a numpy Generator)."""
        def f() -> float:
            return float(rng.uniform(1.0 - spread, 1.0 + spread))
        return replace(self, friction=self.friction * f(),
                       self_friction=self.self_friction * f(), bend=self.bend * f(),
                       twist=self.twist * f(), damping=self.damping * f())

    def corners(self, spread: float = VARIATION) -> tuple["RopeParameters", "RopeParameters"]:
        """The two ropes of the same make at the ends of the box that :meth:`varied`
        draws from, along what decides whether a strand laid across stays: the
        springiest (friction and damping at ``1 - spread``, bending and twisting
        stiffness at ``1 + spread``: a strand carried across springs back most) and
        the stickiest (the other way round: a carried strand drags its neighbours
        most)."""
        lo, hi = 1.0 - spread, 1.0 + spread

        def rope(grip: float, stiff: float) -> "RopeParameters":
            return replace(self, friction=self.friction * grip,
                           self_friction=self.self_friction * grip,
                           bend=self.bend * stiff, twist=self.twist * stiff,
                           damping=self.damping * grip)
        return rope(lo, hi), rope(hi, lo)

    def drag(self, length: float) -> float:
        """The force (N) that drags ``length`` metres of the rope across the table:
        their weight times the table's friction."""
        weight = self.density * np.pi * self.radius ** 2 * length * self.gravity
        return float(self.friction * weight)

    @property
    def bending_stiffness(self) -> float:
        """EI (N m^2)."""
        return self.bend * np.pi * self.radius ** 4 / 4

    @property
    def twisting_stiffness(self) -> float:
        """GJ (N m^2)."""
        return self.twist * np.pi * self.radius ** 4 / 2


def laid_out(points, params: RopeParameters):
    """The drawing's curve as the rope's vertices in metres: resampled every
    ``params.segment`` of arc length, its heights mapped from the drawing's -1 (under)
    .. 1 (over) to one radius .. three radii above the table."""
    p = np.asarray(points, dtype=float)
    xy = p[:, :2] * params.scale
    arc = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(xy, axis=0), axis=1))]
    n = max(8, int(round(arc[-1] / params.segment)) + 1)
    s = np.linspace(0.0, arc[-1], n)
    out = np.column_stack([np.interp(s, arc, xy[:, 0]), np.interp(s, arc, xy[:, 1]),
                           np.interp(s, arc, p[:, 2])])
    out[:, :2] -= out[:, :2].mean(axis=0)
    out[:, 2] = params.radius * (2.05 + 1.05 * np.clip(out[:, 2], -1.0, 1.0))
    return out


def mjcf(vertices, fixed, hands: int, params: RopeParameters) -> str:
    """The MJCF of the table, the cable through ``vertices``, its fixtures and
    ``hands`` mocap bodies (their welds are added when they grasp)."""
    verts = " ".join(f"{x:.6f}" for x in np.asarray(vertices).ravel())
    r = params.radius
    hand_bodies = "\n".join(
        f'    <body name="hand{k}" mocap="true" pos="0 0 -1">'
        f'<geom type="sphere" size="{2.5 * r:g}" contype="0" conaffinity="0" '
        f'rgba=".1 .4 .9 .6"/></body>' for k in range(hands))
    fix_right = ('<weld name="fixed_right" body1="rB_last"/>' if "right" in fixed else "")
    # without self-contact the rope's pieces touch the table only: a contact needs one
    # side's contype to meet the other's conaffinity
    table_bits, rope_bits = (("", "") if params.self_contact else
                             ('contype="1" conaffinity="2"', 'contype="2" conaffinity="1"'))
    return f"""<mujoco model="knotasp rope">
  <extension><plugin plugin="mujoco.elasticity.cable"/></extension>
  <compiler autolimits="true"/>
  <option timestep="{params.timestep:g}" integrator="implicitfast" gravity="0 0 {-params.gravity:g}"
          jacobian="dense"/>
  <size memory="64M"/>
  <worldbody>
    <geom name="table" type="plane" size="5 5 .1" friction="{params.friction:g} .005 .0001"
          rgba=".92 .92 .9 1" {table_bits}/>
    <composite prefix="r" type="cable" vertex="{verts}"
               initial="{'none' if 'left' in fixed else 'free'}">
      <plugin plugin="mujoco.elasticity.cable">
        <config key="twist" value="{params.twist:g}"/>
        <config key="bend" value="{params.bend:g}"/>
        <config key="vmax" value="0"/>
        <config key="flat" value="{'true' if params.straight else 'false'}"/>
      </plugin>
      <joint kind="main" damping="{params.damping:g}" armature="1e-6"/>
      <geom type="capsule" size="{r:g}" density="{params.density:g}" condim="3"
            friction="{params.self_friction:g} .005 .0001" rgba=".8 .25 .1 1" {rope_bits}/>
    </composite>
{hand_bodies}
  </worldbody>
  <equality>{fix_right}</equality>
</mujoco>"""


@dataclass(frozen=True)
class Snapshot:
    """A rope's state between steps: its bodies (the laid-out vertices and fixed ends
    it was built from), its number of hands, and MuJoCo's whole integration state
    (``mjSTATE_INTEGRATION``: time, positions, velocities, the constraint solver's
    warm start, the plugin's state, the hands' poses), so that a copy on the same
    parameters steps exactly as the rope does."""

    vertices: np.ndarray
    fixed: tuple
    hands: int
    state: np.ndarray


class Rope:
    """A rope in MuJoCo: built from a drawing, stepped, grasped and read back."""

    def __init__(self, points, fixed=(), hands: int = 2,
                 params: RopeParameters = RopeParameters(), *, vertices=None):
        import mujoco
        self.mujoco = mujoco
        self.params = params
        #: MuJoCo's warnings of an unstable simulation, and how many were seen
        self._unstable = (mujoco.mjtWarning.mjWARN_BADQPOS, mujoco.mjtWarning.mjWARN_BADQVEL,
                          mujoco.mjtWarning.mjWARN_BADQACC)
        self._bad_seen = 0
        self.fixed = tuple(fixed)
        self.vertices = laid_out(points, params) if vertices is None else vertices
        self.spec = mujoco.MjSpec.from_string(mjcf(self.vertices, self.fixed, hands, params))
        self.model = self.spec.compile()
        self.data = mujoco.MjData(self.model)
        names = [self.model.body(i).name for i in range(self.model.nbody)]
        self.bodies = [i for i, name in enumerate(names) if name.startswith("rB")]
        self.hands = [self.model.body(f"hand{k}").mocapid[0] for k in range(hands)]
        #: the body each hand holds (None: free)
        self.held: list[int | None] = [None] * hands
        self.seglen = np.linalg.norm(np.diff(self.vertices, axis=0), axis=1)
        self.tension = 0.0
        mujoco.mj_forward(self.model, self.data)

    # -- copies ---------------------------------------------------------------------
    def snapshot(self) -> "Snapshot":
        """The rope's state now, from which :meth:`restore` makes a copy (taken between
        steps, with every hand let go)."""
        if any(h is not None for h in self.held):
            raise ValueError("a snapshot is taken with every hand let go")
        # the bodies' poses as of the positions now (mj_step leaves them one step
        # behind), as a copy's are: a step's grasps start from them
        self.mujoco.mj_forward(self.model, self.data)
        m, d, kind = self.model, self.data, self.mujoco.mjtState.mjSTATE_INTEGRATION
        state = np.empty(self.mujoco.mj_stateSize(m, kind))
        self.mujoco.mj_getState(m, d, state, kind)
        return Snapshot(self.vertices, self.fixed, len(self.hands), state)

    @classmethod
    def restore(cls, snap: "Snapshot", hands: int, params: RopeParameters) -> "Rope":
        """A rope of ``params`` in the state of ``snap``, with its ``hands`` free hands
        (a model variant of the same rope; on the same parameters, a copy that steps
        bit for bit as the rope would have)."""
        if hands != snap.hands:
            raise ValueError(f"the snapshot's rope has {snap.hands} hands, not {hands}")
        rope = cls(None, snap.fixed, hands, params, vertices=snap.vertices)
        kind = rope.mujoco.mjtState.mjSTATE_INTEGRATION
        rope.mujoco.mj_setState(rope.model, rope.data, snap.state, kind)
        rope.mujoco.mj_forward(rope.model, rope.data)
        return rope

    # -- reading the rope -----------------------------------------------------------
    def curve(self) -> np.ndarray:
        """The rope's centre line, from E_l to E_r: every body's origin and the far
        end of the last capsule."""
        d, last = self.data, self.bodies[-1]
        tip = d.xpos[last] + d.xmat[last].reshape(3, 3)[:, 0] * self.seglen[-1]
        return np.vstack([d.xpos[self.bodies], tip])

    def arc_lengths(self) -> np.ndarray:
        """The arc length at every point of :meth:`curve`."""
        c = self.curve()
        return np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(c, axis=0), axis=1))]

    def check_finite(self, where: str) -> None:
        if not np.isfinite(self.data.qpos).all() or not np.isfinite(self.data.qvel).all():
            raise SimulationFault(f"{where}: the simulation blew up (positions that are "
                                  "not finite)")

    # -- time -----------------------------------------------------------------------
    def step(self, n: int = 1) -> None:
        m, d = self.model, self.data
        for _ in range(n):
            self.mujoco.mj_step(m, d)
        self.tension = max(self.tension, self.hand_force())
        # MuJoCo meets positions, velocities or accelerations that are not finite by
        # printing a warning and resetting the state to the model's own: the rope
        # would go on from there as if nothing had happened
        bad = sum(d.warning[int(w)].number for w in self._unstable)
        if bad > self._bad_seen:
            self._bad_seen = bad
            raise SimulationFault("simulation fault: the simulation became unstable "
                                  "(MuJoCo found values that are not finite, at time "
                                  f"{d.time:.2f} s, and reset the rope)")

    def settle(self, seconds: float = 1.0, speed: float = 2e-3, where: str = "settling"
               ) -> None:
        """Step until the rope is still (every body slower than ``speed`` m/s, checked
        every 0.05 s) or ``seconds`` have gone by."""
        every = max(1, int(round(0.05 / self.params.timestep)))
        for _ in range(max(1, int(seconds / (every * self.params.timestep)))):
            self.step(every)
            self.check_finite(where)
            v = self.data.cvel[self.bodies][:, 3:]
            if float(np.abs(v).max()) < speed:
                return

    # -- hands ----------------------------------------------------------------------
    def body_at(self, s: float) -> int:
        """The index (0 = first) of the body nearest arc length ``s``."""
        return int(np.argmin(np.abs(self.arc_lengths()[:-1] - s)))

    def grasp(self, hand: int, body: int) -> None:
        """Hand ``hand`` takes body ``body`` (an index along the rope) where it is."""
        if self.held[hand] is not None:
            self.release(hand)
        b = self.bodies[body]
        mid = self.hands[hand]
        self.data.mocap_pos[mid] = self.data.xpos[b]
        self.data.mocap_quat[mid] = self.data.xquat[b]
        self.spec.add_equality(name=f"grip{hand}", type=self.mujoco.mjtEq.mjEQ_WELD,
                               objtype=self.mujoco.mjtObj.mjOBJ_BODY,
                               name1=f"hand{hand}", name2=self.model.body(b).name)
        self.held[hand] = body
        self._recompile()

    def release(self, hand: int) -> None:
        if self.held[hand] is None:
            return
        self.spec.delete(self.spec.equality(f"grip{hand}"))
        self.held[hand] = None
        self._recompile()

    def _recompile(self) -> None:
        self.model, self.data = self.spec.recompile(self.model, self.data)
        # each grip holds its body exactly where the hand is: the hand was put at the
        # body's pose, so the relative pose is the identity
        for k, body in enumerate(self.held):
            if body is None:
                continue
            i = self.mujoco.mj_name2id(self.model, self.mujoco.mjtObj.mjOBJ_EQUALITY,
                                       f"grip{k}")
            self.model.eq_data[i][:10] = [0, 0, 0, 0, 0, 0, 1, 0, 0, 0]
            self.model.eq_solref[i] = [self.params.grip_time, 1.0]
        self.mujoco.mj_forward(self.model, self.data)

    def hand_pose(self, hand: int) -> tuple[np.ndarray, np.ndarray]:
        mid = self.hands[hand]
        return self.data.mocap_pos[mid].copy(), self.data.mocap_quat[mid].copy()

    def set_hand(self, hand: int, pos, quat=None) -> None:
        mid = self.hands[hand]
        self.data.mocap_pos[mid] = pos
        if quat is not None:
            self.data.mocap_quat[mid] = quat

    def hand_force(self) -> float:
        """The largest force (N) a hand's grip or a fixture exerts on the rope now."""
        d, m = self.data, self.model
        if not m.neq:
            return 0.0
        eq = np.flatnonzero(d.efc_type[:d.nefc] == self.mujoco.mjtConstraint.mjCNSTR_EQUALITY)
        if not len(eq):
            return 0.0
        f = d.efc_force[eq]
        return float(max(np.linalg.norm(f[i:i + 3]) for i in range(0, len(f), 6)))
