"""Plans as the user sees them: steps, grasps, unit motions and the paper's criteria.

A :class:`Plan` is a sequence of crossing states and the :class:`Step` between each
two; once grasps are planned (``encodings/plan/grasps.lp``) every step carries its
:class:`Grasp` es and the plan its N_m, N_c and realizability (paper sections 4, 5).
This module only reads what clingo decided; it decides nothing.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

from ..model.state import State
from ..rules.successors import named_region

#: how the encodings' motion terms are printed (grasp/motions.lp)
MOTION_NAMES = {"t_c": "T_c", "t_p": "T_p", "r_c": "R_c", "r_p": "R_p"}


def motion_name(m: str, d: str) -> str:
    """``("t_c", "-")`` -> ``"T_c-"`` (paper Table 1)."""
    return MOTION_NAMES.get(m, m) + d


@dataclass(frozen=True)
class Grasp:
    """A manipulator on a segment during one transition, and how it moves it."""

    segment: str
    #: a unit motion such as ``"T_c-"``, or ``None`` for a grasp held still
    motion: str | None
    #: realizability of the grasp set it belongs to (1, 0.5); ``None`` when held still
    realizability: float | None
    #: a new grasp: the grasping point changes here (counted in N_c)
    new: bool = False

    def __str__(self) -> str:
        return (f"{self.motion} of {self.segment}" if self.motion
                else f"hold {self.segment}")

    def __repr__(self) -> str:
        return f"<Grasp {self}{' (new)' if self.new else ''}>"

    def to_json(self) -> dict:
        return {"segment": self.segment, "motion": self.motion,
                "realizability": self.realizability, "new": self.new}

    @classmethod
    def from_json(cls, d: dict) -> "Grasp":
        """The grasp :meth:`to_json` wrote (a ValueError naming the field at fault for
        anything else)."""
        if not isinstance(d, dict) or not isinstance(d.get("segment"), str):
            raise ValueError('a grasp is {"segment": "L_{...}", "motion": ..., '
                             '"realizability": ...}')
        motion, value = d.get("motion"), d.get("realizability")
        if motion is not None and not isinstance(motion, str):
            raise ValueError(f'a grasp\'s "motion" is text such as "T_c+", not {motion!r}')
        if value is not None and (isinstance(value, bool)
                                  or not isinstance(value, (int, float))):
            raise ValueError(f'a grasp\'s "realizability" is a number, not {value!r}')
        return cls(d["segment"], motion, value, bool(d.get("new", False)))


@dataclass(frozen=True)
class Step:
    """One transition of a plan: the operation's printed name, type and kind."""

    operation: str
    type: str
    kind: str
    #: other operations that make the same step (same source and target)
    alternatives: tuple[str, ...] = ()
    #: the crossing region of the operation: ``(role, segment)`` pairs, in walk order
    region: tuple[tuple[str, str], ...] = ()
    #: the manipulators during this transition: moving ones first, then held ones
    grasps: tuple[Grasp, ...] = ()
    #: the operation's type has no realizability entries, so no grasp was planned
    no_grasp_data: bool = False

    @property
    def moving(self) -> tuple[Grasp, ...]:
        return tuple(g for g in self.grasps if g.motion)

    @property
    def N_m(self) -> int:
        """Manipulators needed during this transition."""
        return len(self.grasps)

    @property
    def realizability(self) -> float | None:
        vals = [g.realizability for g in self.moving]
        return min(vals) if vals else None

    @property
    def signature(self) -> str:
        """The step as a closed loop tells steps apart: its operation and its grasps."""
        return self.operation + " by " + ", ".join(map(str, self.grasps))

    def __repr__(self) -> str:
        how = ", ".join(map(str, self.grasps)) or ("no grasp data" if self.no_grasp_data
                                                   else "no grasps planned")
        return f"<Step {self.operation}: {how}>"

    def to_json(self) -> dict:
        return {"operation": self.operation, "type": self.type, "kind": self.kind,
                "alternatives": list(self.alternatives),
                "region": [{"role": r, "segment": g} for r, g in self.region],
                "grasps": [g.to_json() for g in self.grasps],
                "N_m": self.N_m, "realizability": self.realizability}

    @classmethod
    def from_json(cls, d: dict) -> "Step":
        """The step :meth:`to_json` wrote (``solve --format json``'s steps); a
        ValueError naming the field at fault for anything else."""
        def listed(key):
            v = d.get(key, ())
            if not isinstance(v, (list, tuple)):
                raise ValueError(f'a step\'s "{key}" is a list, not {str(v)[:30]}')
            return v
        region = listed("region")
        if any(not isinstance(r, dict) or not isinstance(r.get("role"), str)
               or not isinstance(r.get("segment"), str) for r in region):
            raise ValueError('a step\'s "region" lists {"role": ..., "segment": ...} pairs')
        alternatives = listed("alternatives")
        if not all(isinstance(a, str) for a in alternatives):
            raise ValueError('a step\'s "alternatives" are operation names')
        return cls(d["operation"], str(d.get("type", "")), str(d.get("kind", "")),
                   tuple(alternatives), tuple((r["role"], r["segment"]) for r in region),
                   tuple(Grasp.from_json(g) for g in listed("grasps")))


@dataclass
class Plan:
    """A sequence of states, ``states[0]`` the initial one, and the steps between."""

    states: list[State]
    steps: list[Step]
    #: grasps were planned (otherwise N_m, N_c, realizability are unknown)
    graded: bool = False
    #: clingo's cost vector, highest priority first (encodings/plan/criteria.lp)
    cost: tuple[int, ...] = ()
    #: its criteria are proven the best left (False: best found within --rank-time)
    proven: bool = True
    #: its realizability as the rules compute it (plan/criteria.lp), when graded
    value: float | None = None
    #: when not proven: clingo's lower bounds of the cost levels (GraspModel.lower),
    #: and the fixed-point unit of the realizability level
    lower: tuple | None = None
    unit: int = 1

    @property
    def N_t(self) -> int:
        """Number of transitions."""
        return len(self.steps)

    @property
    def N_c(self) -> int | None:
        """Changes of grasping point: new grasps along the plan."""
        return sum(g.new for s in self.steps for g in s.grasps) if self.graded else None

    @property
    def N_m(self) -> int | None:
        """The most manipulators needed at once (the paper's max{N_m})."""
        return max((s.N_m for s in self.steps), default=0) if self.graded else None

    @property
    def realizability(self) -> float | None:
        """The product of the steps' realizabilities (steps with no grasp data count
        1), as the rules compute it (``plan_value/2`` of plan/criteria.lp)."""
        return self.value if self.graded else None

    @property
    def bound(self) -> dict | None:
        """What is proven of the best plan when this one is not proven to be it: the
        fewest N_c any plan can have (``"N_c"``) and, when this plan's N_c is that
        many, the highest realizability any plan with it can have
        (``"realizability"``).  None when proven, or when nothing is known."""
        if self.proven or not self.lower or len(self.lower) < 2 or len(self.cost) < 3:
            return None
        out = {"N_c": self.lower[1], "realizability": None}
        if self.lower[1] == self.cost[1] and len(self.lower) > 2 and self.unit > 1:
            out["realizability"] = (self.unit - self.lower[2]) / self.unit
        return out

    @property
    def operations(self) -> list[str]:
        return [s.operation for s in self.steps]

    def __repr__(self) -> str:
        crit = f"N_t={self.N_t}"
        if self.graded:
            r = "-" if self.realizability is None else f"{self.realizability:g}"
            crit += (f" N_c={self.N_c} N_m={self.N_m} realizability={r}"
                     + ("" if self.proven else " (not proven)"))
        return f"<Plan {crit}: {' → '.join(self.operations) or 'no steps'}>"

    def _repr_svg_(self):
        """Its storyboard, in a notebook (None without the draw extra)."""
        try:
            import io

            from ..drawing.picture import draw_plan, save
            buf = io.BytesIO()
            save(draw_plan(self.states, self.steps), buf, "svg")
            return buf.getvalue().decode()
        except Exception:  # no drawing extra
            return None

    def to_json(self) -> dict:
        return {"operations": self.operations,
                "states": [s.notation() for s in self.states],
                "steps": [s.to_json() for s in self.steps],
                "N_t": self.N_t, "N_c": self.N_c, "N_m": self.N_m,
                "realizability": self.realizability, "proven": self.proven,
                "bound": self.bound}


@dataclass
class GraspModel:
    """What one model says of the grasps at each step (``plan/show.lp``)."""

    moved: dict[int, list[tuple[int, str, str]]] = field(default_factory=dict)
    held: dict[int, list[int]] = field(default_factory=dict)
    new: set[tuple[int, int]] = field(default_factory=set)
    value: dict[int, int] = field(default_factory=dict)
    used: set[int] = field(default_factory=set)
    region: dict[int, list[tuple[str, int]]] = field(default_factory=dict)
    #: plan_value/2 (plan/criteria.lp): the realizability after each step, fixed point
    plan_value: dict[int, int] = field(default_factory=dict)
    #: realizability_unit/1: plan_value/2 counts in units of 1/unit
    unit: int = 1
    #: the model was proven optimal (False: the best found before a time limit)
    proven: bool = True
    #: when not proven: the lower bounds proven by then of clingo's cost levels,
    #: highest priority first (None: none known)
    lower: tuple | None = None

    def add(self, sym) -> bool:
        """Take one shown symbol; ``False`` if it is not about grasps."""
        a = sym.arguments
        if sym.name == "moved_by":
            self.moved.setdefault(a[0].number, []).append(
                (a[1].number, a[2].name, a[3].string))
        elif sym.name == "hold":
            self.held.setdefault(a[0].number, []).append(a[1].number)
        elif sym.name == "take":
            self.new.add((a[0].number, a[1].number))
        elif sym.name == "step_value":
            self.value[a[0].number] = a[1].number
        elif sym.name == "use":
            self.used.add(a[0].number)
        elif sym.name == "region":
            self.region.setdefault(a[0].number, []).append((a[2].name, a[3].number))
        elif sym.name == "plan_value":
            self.plan_value[a[0].number] = a[1].number
        elif sym.name == "realizability_unit":
            self.unit = a[0].number
        else:
            return False
        return True


def with_grasps(plan: Plan, gm: GraspModel, cost=()) -> Plan:
    """``plan`` with the grasps of ``gm`` on its steps, by segment name, and the
    crossing region of each operation done."""
    steps = []
    for t, step in enumerate(plan.steps):
        names = plan.states[t].segments()
        v = gm.value.get(t)
        grasps = [Grasp(names[k], motion_name(m, d), v / 100 if v is not None else None,
                        (t, k) in gm.new)
                  for k, m, d in sorted(gm.moved.get(t, []))]
        grasps += [Grasp(names[k], None, None, False) for k in sorted(gm.held.get(t, []))]
        region = named_region(plan.states[t], gm.region.get(t, []))
        steps.append(replace(step, grasps=tuple(grasps), no_grasp_data=t not in gm.used,
                             region=region or step.region))
    value = None
    if gm.plan_value:
        value = gm.plan_value[max(gm.plan_value)] / gm.unit
    return Plan(plan.states, steps, graded=True, cost=tuple(cost), proven=gm.proven,
                value=value, lower=gm.lower, unit=gm.unit)
