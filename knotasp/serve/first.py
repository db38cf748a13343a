"""What the page asks first, and those answers made before a class arrives.

Opening a state, the page asks four light questions at once: its facts (``show``),
its knot (``identify``), its drawing (``draw --segments``) and the states one
operation of the chosen kinds makes from it (``network --depth 1``, raveling and
arranging unless the student changes them).  The routes of :mod:`.app` build those
command lines here, and so does the warm-up: when the server starts it asks them, one
at a time on the light workers, for every knot file a link may name and for every
state one operation makes from each, so that a class that opens a bundled knot and
applies an operation finds the answers kept (:mod:`.answers`).  One at a time: a
student's request waits behind at most one of them.
"""

from __future__ import annotations

import json
from typing import Awaitable, Callable

#: the operations the page asks for first (index.html's first choice of operations)
PAGE_OPS = "raveling,arranging"


def show_argv(given: list[str]) -> list[str]:
    return ["show", *given, "--format", "json"]


def identify_argv(given: list[str]) -> list[str]:
    return ["identify", *given, "--format", "json"]


def draw_argv(given: list[str], segments: bool = True) -> list[str]:
    """(written to a file of suffix ``.svg``)"""
    return ["draw", *given, *(["--segments"] if segments else [])]


def next_argv(given: list[str], ops: str, rules: list[str] = ()) -> list[str]:
    """``ops`` as the option ``--ops=KINDS`` (:func:`.app.value`)."""
    return ["network", *given, "--depth", "1", ops, *rules, "--jobs", "1", "-q",
            "--format", "json"]


def opening(given: list[str]) -> list[tuple[list[str], str | None]]:
    """The page's first questions about a state, as ``(argv, suffix)``."""
    return [(show_argv(given), None), (identify_argv(given), None),
            (draw_argv(given), ".svg"), (next_argv(given, f"--ops={PAGE_OPS}"), None)]


Ask = Callable[[list[str], str | None], Awaitable[object]]


async def warm_up(ask: Ask, starts: list[list[str]],
                  state_given: Callable[[str], list[str]]) -> int:
    """Ask :func:`opening` of every state ``starts`` gives (each a command line's
    arguments, a knot file), then of every state one operation makes from one of
    them (``state_given(notation)``), one question at a time through ``ask(argv,
    suffix)``; the number of questions asked.  A question that fails is passed over
    (its answer is not kept, and the student who asks it gets its error then)."""
    asked, reached = 0, {}   # the states one operation away, each once, in order
    for given in starts:
        for argv, suffix in opening(given):
            answer = await ask(argv, suffix)
            asked += 1
            if argv[0] == "network" and getattr(answer, "status", 2) in (0, 1):
                try:
                    doc = json.loads(answer.out)
                except (ValueError, AttributeError):
                    continue
                reached.update((s["notation"], None) for s in doc.get("states", [])
                               if s.get("id") != 1)
    for notation in reached:
        for argv, suffix in opening(state_given(notation)):
            await ask(argv, suffix)
            asked += 1
    return asked
