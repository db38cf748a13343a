"""Random crossing states, for benchmarks and for measuring the rope (calibrate).

A random state of n crossings is tied from the straight rope by crossing operations
chosen at random among those that keep at most n crossings, until it has n: every
such state is one a rope can be laid in, and the same ``(n, seed)`` gives the same
state on every machine.
"""

from __future__ import annotations

import random

from ..model.notation import parse
from ..model.state import State
from .encoding import Encoding
from .successors import successors


def random_state(n: int, seed: int) -> State:
    """A state of ``n`` crossings tied at random from the straight rope (``seed``)."""
    rng = random.Random(seed)
    s = parse("E_l-E_r")
    enc = Encoding(("crossing",))
    while s.n < n:
        moves = [m for m in successors([s], enc)[0] if m.target.n <= n]
        s = rng.choice(moves).target
    return s
