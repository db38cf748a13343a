"""knotasp: rope manipulation planning over qualitative crossing states.

The Python API, usable from a notebook::

    import knotasp
    s = knotasp.parse("E_l-C1+-C2+-C3+-C1+-C2+-C3+-E_r")   # layers inferred
    knotasp.describe(s)["faces"]
    task = knotasp.load("overhand")                        # a bundled knot file
    result = knotasp.solve(task)                           # fewest transitions, proven
    result.plans[0].operations      # ['RO_IV(C3)', 'RO_IV(C2)', 'RO_I(C1)']
"""

__version__ = "0.1.0"

from .describe import describe
from .errors import KnotaspError, KnotaspInputError
from .knotfile import KnotTask, load, loads
from .notation import parse_state
from .planarity import faces, infer_layers, is_realizable
from .planner import Plan, PlanResult, plan, solve
from .state import Passage, State


def parse(text: str) -> State:
    """Parse notation and complete the layers by planarity (checked)."""
    return infer_layers(parse_state(text))


__all__ = ["KnotTask", "KnotaspError", "KnotaspInputError", "Passage", "Plan", "PlanResult",
           "State", "describe", "faces", "infer_layers", "is_realizable", "load", "loads",
           "parse", "parse_state", "plan", "solve"]
