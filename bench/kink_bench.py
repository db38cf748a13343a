"""Benchmark: a kink (RO_I's loop) undone on the rope by a pull of one of its sides,
each way, by the motion rule (docs/simulation.md, "Coverage").

    python bench/kink_bench.py                 # seeds 0 to 2
    python bench/kink_bench.py --seeds 4 --jobs 0

The four one-crossing states (both types, either passage above), with both ends free
and with the left end fixed, are drawn and laid on the rope (seed 0: the model as
drawn; seed S > 0: the rope of seed S, its own parameters and perturbation); from
each, RO_I is run by one hand on the ``before`` or the ``after`` side, by ``T_c+``
and by ``T_c-`` (the rule of docs/simulation.md, whatever the realizability table
says of it), and the settled rope is read back.  The table counts the trials whose
rope reads as the straight rope, by side and by whether the pull goes towards the
loop's crossing (``before`` by ``T_c+``, ``after`` by ``T_c-``: the free end drawn
back through it) or away from it (the paper's choice: ``T_c-`` of ``before``,
``T_c+`` of ``after``).
"""

from __future__ import annotations

import argparse
import dataclasses
from collections import Counter

#: the kinks, and the ends fixed
KINKS = ("E_l-C1+a-C1+b-E_r", "E_l-C1+b-C1+a-E_r", "E_l-C1-a-C1-b-E_r", "E_l-C1-b-C1-a-E_r")
ENDS = ((), ("left",))
PULLS = (("before", "T_c+"), ("before", "T_c-"), ("after", "T_c+"), ("after", "T_c-"))


def trial(job) -> tuple:
    """One pull: ``job = (kink, fixed, side, motion, seed)``; whether the rope read back
    as the straight rope, and what it read as."""
    import knotasp
    from knotasp.manipulation.plans import Grasp
    from knotasp.sim.rope import RopeParameters, SimulationFault
    from knotasp.sim.run import initial_rope
    from knotasp.sim.step import do_step
    kink, fixed, side, motion, seed = job
    p = knotasp.plan(knotasp.parse(kink), knotasp.parse("E_l-E_r"), fixed=fixed).plans[0]
    step = p.steps[0]
    segment = next(g for r, g in step.region if r == side)
    step = dataclasses.replace(step, grasps=(Grasp(segment, motion, 1.0, True),))
    try:
        rope, shape = initial_rope(p.states, fixed, 2, RopeParameters(), seed)
        record = do_step(rope, shape, p.states[0], p.states[1], step, 1, None)
    except SimulationFault as e:
        return False, f"fault: {e}"
    return record.ok, None if record.reached is None else record.reached.notation()


def main() -> None:
    from knotasp.rules.executor import executor
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seeds", type=int, default=3, help="seeds 0 to S-1")
    ap.add_argument("--jobs", type=int, default=1, help="processes (0: one per core)")
    a = ap.parse_args()
    jobs = [(k, f, side, m, seed) for k in KINKS for f in ENDS for side, m in PULLS
            for seed in range(a.seeds)]
    ex = executor(jobs=a.jobs)
    reached, tried = Counter(), Counter()
    for (kink, fixed, side, motion, seed), (ok, read) in zip(jobs, ex.each(trial, jobs)):
        towards = (side, motion) in (("before", "T_c+"), ("after", "T_c-"))
        key = (side, motion, "towards" if towards else "away", "left fixed" if fixed else "free")
        tried[key] += 1
        reached[key] += ok
    ex.close()
    print("| side | motion | the pull, from the crossing | ends | reached | tried |")
    print("|---|---|---|---|---|---|")
    for key in sorted(tried):
        print(f"| {' | '.join(key)} | {reached[key]} | {tried[key]} |")
    for way in ("towards", "away"):
        n = sum(v for k, v in tried.items() if k[2] == way)
        ok = sum(v for k, v in reached.items() if k[2] == way)
        print(f"\npulled {way}{' from' if way == 'away' else ''} the crossing: {ok} of {n}",
              end="")
    print()


if __name__ == "__main__":
    main()
