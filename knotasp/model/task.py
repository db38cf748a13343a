"""A manipulation task: the states a plan must join and what holds the rope.

A :class:`Task` is what every search is given, whether it comes from a knot file
(:attr:`knotasp.model.knotfile.KnotTask.task`) or is built from states in Python.
"""

from __future__ import annotations

from dataclasses import dataclass

from .state import State


@dataclass(frozen=True)
class Task:
    """From ``initial`` through the ``via`` states, in order, to ``goal``.

    ``goal`` is a state, or a tuple of alternative goals (the openings of a knot
    type, any one will do).  ``fixed`` names the ends held by a fixture (``left``,
    ``right``); ``grasped`` the ends or segments held at the start."""

    initial: State
    goal: State | tuple[State, ...]
    via: tuple[State, ...] = ()
    fixed: tuple[str, ...] = ()
    grasped: tuple[str, ...] = ()

    def __post_init__(self):
        # lists from a caller are frozen here, so that a task can be hashed and shared
        if isinstance(self.goal, list):
            object.__setattr__(self, "goal", tuple(self.goal))
        if isinstance(self.goal, tuple) and len(self.goal) == 1:
            object.__setattr__(self, "goal", self.goal[0])
        for name in ("via", "fixed", "grasped"):
            object.__setattr__(self, name, tuple(getattr(self, name)))

    @property
    def goals(self) -> tuple[State, ...]:
        """The alternative goals (one, for a goal state)."""
        return self.goal if isinstance(self.goal, tuple) else (self.goal,)

    @property
    def main_goal(self) -> State:
        """The goal that stands for the alternatives where one state is needed (the
        default crossing bound): the one of most crossings."""
        return self.goals[0] if len(self.goals) == 1 else max(self.goals, key=lambda g: g.n)

    def targets(self, alternatives: bool = True) -> list:
        """The via states and the goal, in order; with several goals and
        ``alternatives``, the last target is the list of them (plan/goal.lp's
        ``alternative/2``), else :attr:`main_goal`."""
        last = list(self.goals) if alternatives and len(self.goals) > 1 else self.main_goal
        return [*self.via, last]
