"""The documented limits on what knotasp accepts, in one place.

Each bounds an input whose cost grows with it, so that bad or careless input gets
a clear message at once instead of minutes of work and gigabytes of memory.  The
command line checks its numbers against them (``--max-crossings`` and the rest),
the parsers check the sizes of what they read.  docs/limits.md lists them with the
reason for each.
"""

from __future__ import annotations

#: the largest plan length that may be asked for (--max-steps)
MAX_STEPS = 1000
#: the largest crossing bound (--max-crossings): far above any state whose network
#: can be searched, and far below clingo's 32-bit integers
MAX_CROSSINGS = 1000
#: the most crossings of a state read (notation, a code, a knot file): the largest
#: crossing bound, and about 3 s for ``show`` (a state of 100,000 kinks took minutes)
STATE_CROSSINGS = MAX_CROSSINGS
#: the most manipulators (--manipulators): more than a state of MAX_CROSSINGS
#: crossings has segments, so any larger number means "no limit"
MAX_MANIPULATORS = 2 * MAX_CROSSINGS + 1
#: the most ranked plans that may be asked for (--plans)
MAX_PLANS = 1000
#: the longest time limit for ranking, in seconds (--rank-time): a week
MAX_SECONDS = 7 * 24 * 3600.0
#: the most crossings of a state whose layers are inferred by planarity: every one of
#: the 2^(n-1) assignments is tested (about 1 s at 10 crossings)
INFER_CROSSINGS = 10
#: the most crossings of a closure whose Jones polynomial is computed: the Kauffman
#: bracket summed crossing by crossing, whose cost grows with the arcs left open
#: (random closures of 40 crossings: 0.1 to 0.4 s)
IDENTIFY_CROSSINGS = 40
#: the most crossings of a state whose ground rules ``knotasp ground`` prints
GROUND_CROSSINGS = 16
#: the most digits of a number in a code or notation (Python's own limit is 4300)
NUMBER_DIGITS = 9
#: the most characters of a notation or code given on the command line or in a file
TEXT_CHARS = 1_000_000
