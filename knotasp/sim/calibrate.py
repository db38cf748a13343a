"""The realizability table measured on the rope (``knotasp calibrate``,
docs/criteria.md, "Measured on the rope").

The paper grades each grasp by hand: 1, 0.5 or 0 for each (operation type, role of the
grasped segment, unit motion).  Here each entry is tried on the rope model instead.
Random states (tied from the straight rope, :func:`knotasp.rules.sampling.random_state`)
are laid on ropes of several seeds (their friction, stiffness and damping drawn as a
run's are, :func:`.run.executed_parameters`); for every operation the rules find in
a state, the grasp sets the table has an entry for (``entry/4`` of grasp/options.lp,
so that the mirror and end rules of the table are the rules' own) are each run once
by the motion rule alone and once with a second hand anchoring the rope beside the
operation; a trial counts when the settled rope reads as the operation's result.

The table written (:func:`table_text`) has the paper's table's format and entries: an
entry that was tried gets the measured value, the rule of succession
``(reached + 1) / (tried + 2)`` in percent, taken from the trials without an anchor
(the grasp set alone, which is what the table grades), so an entry tried a few times
stays near one half and no entry is ruled out by chance; an entry not tried keeps the
paper's value.  The comments give both counts.
"""

from __future__ import annotations

import random
import re
from dataclasses import dataclass, field

import clingo

from ..manipulation.plans import Grasp, Step, motion_name
from ..model.state import State
from ..resources import encoding_text
from ..rules.encoding import Encoding
from ..rules.successors import grasp_entries, successors, table_key
from ..rules.sampling import random_state

#: the first random state's seed: the states measured are not those of the coverage
#: benchmark (bench/sim_coverage.py, seeds from 1000), which measures plans with them
FIRST_SEED = 5000
#: hands a trial's rope has: two moving (a pair entry) and an anchor
HANDS = 3


@dataclass(frozen=True)
class Calibration:
    """What ``knotasp calibrate`` tries."""

    #: random states drawn, of ``crossings`` crossings each in turn
    states: int = 24
    crossings: tuple[int, int] = (3, 6)
    #: rope seeds per state: 1 .. seeds (seed 0 is the model itself)
    seeds: int = 2
    #: at most this many grasp sets tried per (state, seed), chosen at random; each is
    #: tried without and with an anchor
    trials: int = 12
    #: the operation kinds whose operations are tried
    kinds: tuple[str, ...] = ("raveling",)
    #: the operation types tried (None: every type)
    types: tuple[str, ...] | None = None
    #: the first random state: states ``first .. first + states - 1`` are drawn, so that
    #: a run whose tally is added to an earlier table's (``--add``) can take other states
    first: int = 0
    #: entries of value 0 are tried too (else only the grasp sets the table allows)
    every: bool = False
    #: the rope model (None: :class:`~.rope.RopeParameters`' defaults); this module
    #: leaves MuJoCo's rope and numpy unimported until a calibration runs, so that the
    #: command line reads these defaults cheaply
    params: object = None


@dataclass
class Tally:
    """Per table entry, ``[reached, tried]`` without and with an anchoring hand, and
    the ropes that settled as another state before any trial (not counted)."""

    counts: dict = field(default_factory=dict)
    unsettled: int = 0
    trials: int = 0

    def add(self, entry: tuple, anchored: bool, ok: bool) -> None:
        c = self.counts.setdefault(entry, [[0, 0], [0, 0]])[int(anchored)]
        c[0] += ok
        c[1] += 1
        self.trials += 1

    @classmethod
    def from_table(cls, text: str) -> "Tally":
        """The counts a table written by :func:`table_text` gives in its comments (an
        earlier calibration, to which a run's trials are added)."""
        tally = cls()
        for key, _, counts in table_lines(text):
            if not counts:
                continue
            a, b = [int(counts[1]), int(counts[2])], [int(counts[3] or 0), int(counts[4] or 0)]
            tally.counts[key] = [a, b]
            tally.trials += a[1] + b[1]
        head = _UNSETTLED.search(text)
        tally.unsettled = int(head[1]) if head else 0
        return tally

    def merge(self, other: "Tally") -> None:
        """Add ``other``'s counts to these."""
        for entry, pair in other.counts.items():
            mine = self.counts.setdefault(entry, [[0, 0], [0, 0]])
            for m, o in zip(mine, pair):
                m[0] += o[0]
                m[1] += o[1]
        self.trials += other.trials
        self.unsettled += other.unsettled

    def to_json(self) -> dict:
        return {"trials": self.trials, "unsettled": self.unsettled,
                "entries": [{"entry": list(e), "alone": {"reached": a[0], "tried": a[1]},
                             "anchored": {"reached": b[0], "tried": b[1]},
                             "value": measured_value(a)}
                            for e, (a, b) in sorted(self.counts.items())]}


def measured_value(count) -> int | None:
    """The table's value of ``[reached, tried]``: the rule of succession, in
    percent; None when untried."""
    ok, n = count
    return round(100 * (ok + 1) / (n + 2)) if n else None


def jobs(cal: Calibration) -> list[tuple]:
    """One job per (state, seed): the state, its fixed ends (every other state has
    its left end fixed), the grasp sets to try and the rope.  The states, their
    operations and the sets chosen depend on ``cal`` alone."""
    lo, hi = cal.crossings
    encoding = Encoding(cal.kinds)
    out = []
    for k in range(cal.first, cal.first + cal.states):
        n = lo + k % (hi - lo + 1)
        state = random_state(n, FIRST_SEED + k)
        fixed = ("left",) if k % 2 else ()
        moves = successors([state], encoding, fixed, regions=True)[0]
        found = grasp_entries([(state, m.term) for m in moves], encoding, fixed)
        sets = [(m, entry, grasps, value) for m, es in zip(moves, found)
                for entry, grasps, value in es if (value > 0 or cal.every)
                and (cal.types is None or m.type in cal.types)]
        for seed in range(1, cal.seeds + 1):
            rng = random.Random(f"{k}/{seed}")
            chosen = rng.sample(sets, min(cal.trials, len(sets)))
            tries = [(_step(state, m, grasps, value), m.target, entry, rng.random())
                     for m, entry, grasps, value in chosen]
            out.append((state, fixed, tries, seed, cal.params))
    return out


def _step(state: State, move, grasps, value: int) -> Step:
    """The plan step that performs ``move`` by the grasp set ``grasps``."""
    names = state.segments()
    return Step(move.name, move.type, move.kind, region=move.region,
                grasps=tuple(Grasp(names[k], motion_name(m, d), value / 100 or None)
                             for k, m, d in sorted(grasps)))


def trial(job) -> tuple[bool, list[tuple[tuple, bool, bool]]]:
    """Every trial of one job, on one rope (a worker's function): whether the rope
    settled as drawn, and ``(entry, anchored, reached)`` per trial."""
    from .motion import Context, Tuning
    from .rope import Rope
    from .rope import RopeParameters, SimulationFault
    from .run import initial_rope
    from .search import anchors
    from .step import do_step
    state, fixed, tries, seed, params = job
    params = params if params is not None else RopeParameters()
    try:
        rope, shape = initial_rope([state], fixed, HANDS, params, seed)
    except SimulationFault:
        return False, []
    snap, executed = rope.snapshot(), rope.params
    out = []
    for step, after, entry, pick in tries:
        spots = anchors(Context(shape, state, after, step, executed.radius, fixed))
        for anchored in (False, True):
            if anchored and not spots:
                continue
            tuning = Tuning(anchor=spots[int(pick * len(spots))] if anchored else None)
            r = Rope.restore(snap, HANDS, executed)
            try:
                ok = do_step(r, shape, state, after, step, 1, None, tuning).ok
            except SimulationFault:
                ok = False
            out.append((entry, anchored, ok))
    return True, out


def calibrate(cal: Calibration = Calibration(), executor=None, progress=None) -> Tally:
    """Try the table's entries on the rope (:func:`jobs`, each run by :func:`trial` on
    ``executor``, default this process); ``progress(done, total)`` after each job."""
    from ..rules.executor import SERIAL
    todo = jobs(cal)
    tally = Tally()
    for i, (settled, results) in enumerate((executor or SERIAL).each(trial, todo), 1):
        tally.unsettled += not settled
        for entry, anchored, ok in results:
            tally.add(entry, anchored, ok)
        if progress:
            progress(i, len(todo))
    return tally


def paper_entries() -> list[tuple[tuple, int]]:
    """The paper's table (grasp/realizability.lp) as ``(entry, value)``, in its
    file's order of types, entry keys as :func:`~knotasp.rules.successors.grasp_entries`
    gives them."""
    ctl = clingo.Control(["--warn=none"])
    ctl.add("base", [], encoding_text("grasp/realizability.lp"))
    ctl.ground([("base", [])])
    out = []
    for atom in ctl.symbolic_atoms:
        s = atom.symbol
        if s.name in ("realizability", "realizability_pair"):
            *args, v = s.arguments
            key = table_key("one" if s.name == "realizability" else "two", args)
            out.append((key, v.number))
    return out


def _fact(entry: tuple, value: int) -> str:
    kind, ty, ki, *rest = entry
    q = [f'"{x}"' if x in ("+", "-") else x for x in rest]
    name = "realizability" if kind == "one" else "realizability_pair"
    return f'{name}("{ty}",{ki},{",".join(q)},{value:3d}).'


def table_text(tally: Tally, cal: Calibration, commands) -> str:
    """The measured table as an ASP fact file in the paper's table's format;
    ``commands`` the command line (or lines, when runs were added up) that measured it."""
    commands = [commands] if isinstance(commands, str) else list(commands)
    lines = [
        "% realizability_measured.lp -- the realizability table measured on the rope model",
        "% (docs/criteria.md), by",
        *(f"%   {c}" for c in commands),
        "%",
        "% The facts of grasp/realizability.lp (its header says what they mean), with the",
        "% value of every entry that was tried replaced by the rule of succession",
        "% (reached + 1) / (tried + 2) in percent, of the trials by the grasp set alone;",
        "% entries not tried keep the paper's value.  Each comment gives the counts",
        "% alone and with a second hand anchoring the rope beside the operation.",
        f"% {tally.trials} trials, {tally.unsettled} ropes settled as another state "
        "before any (not counted).",
        "",
        "#program base.",
        "",
    ]
    for entry, paper in paper_entries():
        alone, anchored = tally.counts.get(entry, ([0, 0], [0, 0]))
        value = measured_value(alone)
        if value is None:
            lines.append(f"{_fact(entry, paper)}  % not tried: the paper's value")
        else:
            note = f"{alone[0]} of {alone[1]} reached"
            if anchored[1]:
                note += f"; anchored {anchored[0]} of {anchored[1]}"
            lines.append(f"{_fact(entry, value)}  % {note} (paper {paper})")
    return "\n".join(lines) + "\n"


def table_commands(text: str) -> list[str]:
    """The command lines a table written by :func:`table_text` names in its header."""
    return re.findall(r"^%\s+\(?(knotasp calibrate[^;\n]*)", text, re.M)


#: a line of a measured table: its fact and the counts in its comment
_LINE = re.compile(r'^(realizability(?:_pair)?)\((.*),\s*(\d+)\)\.\s*%\s*(.*)$')
_COUNTS = re.compile(r"(\d+) of (\d+) reached(?:; anchored (\d+) of (\d+))?")
#: the header's count of ropes that settled as another state
_UNSETTLED = re.compile(r"trials, (\d+) ropes settled as another state")


def table_lines(text: str):
    """Each fact of a table written by :func:`table_text`: its entry (as
    :func:`paper_entries` keys it), its value (text), and its comment's counts (a
    match of ``reached``, ``tried`` and the anchored pair; None where not tried)."""
    for line in text.splitlines():
        m = _LINE.match(line)
        if m:
            name, args, value, note = m.groups()
            key = ("one" if name == "realizability" else "two",
                   *(a.strip().strip('"') for a in args.split(",")))
            yield key, value, _COUNTS.search(note)


def side_by_side(measured: str = "grasp/realizability_measured.lp") -> str:
    """A Markdown table of the bundled measured table beside the paper's: every entry
    that either grades above 0 or that was tried, with the trials' counts."""
    paper = dict(paper_entries())
    head = ["| type | role | motion | paper | measured | reached alone | anchored |",
            "|---|---|---|---|---|---|---|"]
    rows = []
    for key, value, counts in table_lines(encoding_text(measured)):
        was = paper.get(key)
        if not counts and not was:
            continue
        ty, _, *rest = key[1:]
        if key[0] == "one":
            role, motion = rest[0], motion_name(rest[1], rest[2])
        else:
            role = f"{rest[0]} + {rest[3]}"
            motion = f"{motion_name(rest[1], rest[2])} + {motion_name(rest[4], rest[5])}"
        alone = f"{counts[1]} of {counts[2]}" if counts else "not tried"
        anchored = f"{counts[3]} of {counts[4]}" if counts and counts[3] else ""
        rows.append(f"| {ty} | {role} | {motion} | {was} | {value} | {alone} | {anchored} |")
    return "\n".join(head + rows)
