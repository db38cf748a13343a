"""The program parts a plan of a given horizon grounds (docs/planning.md, "Program
parts")."""

from __future__ import annotations

import clingo


def horizon_parts(t: int) -> list:
    """The program parts horizon ``t`` adds (plan/horizon.lp): the operations of the
    state at t-1, the transition to t, the passages of the state at t, the targets met
    at t, and the goal test."""
    n = clingo.Number
    parts = [("step", [n(t - 1)]), ("trans", [n(t)]), ("edit", [n(t)])] if t > 0 else []
    return parts + [("state", [n(t)]), ("target", [n(t)]), ("check", [n(t)])]


def grasp_parts(t: int) -> list:
    """The program parts that plan the grasps of transition t-1 -> t (plan/grasps.lp):
    the crossing regions and grasp sets of the state at t-1, the grasps, and the
    tie-break between operations of the same edit (plan/criteria.lp)."""
    n = clingo.Number
    return ([("region", [n(t - 1)]), ("options", [n(t - 1)]), ("hands", [n(t - 1)]),
             ("tiebreak", [n(t - 1)]),
             ("grasps", [n(t)])] if t > 0 else [])


def criteria_part(h: int) -> list:
    """The program part that ranks the plans of horizon ``h`` (plan/criteria.lp)."""
    return [("criteria", [clingo.Number(h)])]
