"""Benchmark: how many plans a physical rope follows (knotasp simulate, docs/simulation.md).

    python bench/sim_coverage.py                  # every group, Markdown tables
    python bench/sim_coverage.py --group case --seeds 4
    python bench/sim_coverage.py --group random --random 50
    python bench/sim_coverage.py --group random --random 10 --first 20 --mode closed
    python bench/sim_coverage.py --group untying --mode closed --runs granny:0 square:3

Groups:

* ``case``: the paper's case study, raveling the overhand knot with the left end fixed
  and three manipulators (section 6): plans 1, 2 and 3 of its Table 2, found among the
  plans knotasp ranks by their grasps, each run with the rope as drawn (seed 0) and
  perturbed by seeds 1 .. S-1;
* ``fig2``: the paper's Fig. 2 state raveled, knotasp's three best plans, the same way;
* ``untying``: every bundled knot file whose goal is the straight rope, plan 1;
* ``tying``: the overhand (3_1) and the figure-eight (4_1) tied from the straight rope
  by knot type (any opening of the knot is the goal), plan 1;
* ``random``: N random states of 3 to 6 crossings (seeded), each raveled to the
  straight rope with raveling operations, both ends free and, for every other one, the
  left end fixed; every task on the ropes of ``--random-seed`` S, or with
  ``--task-seeds`` task k on those of seed S + k.

Rows run on every core (``--jobs``, default 0: one process per core; the executor of
knotasp.rules.executor), so the seconds of each run are those of a loaded machine.
Each run's motion search simulates its candidates in that run's process
(``--search-jobs 1``, the default).  ``knotasp simulate`` runs one plan with its
search on every core: ``--jobs 1 --search-jobs 0`` measures that, one run at a time.

A run counts as followed when every step is reached.  A step that is not reached is
put in words by what the rope read back as: nothing changed (the motion did not carry
the strand across, or the rope slid back), more crossings than planned (the rope made a
new crossing), fewer (the motion went past the step, or undid more than the
operation), another state of as many crossings, or a shape that could not be read.
The seconds are the simulation's, per run.
"""

from __future__ import annotations

import argparse
import sys
import time
from collections import Counter
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import knotasp  # noqa: E402
from knotasp.check.ties import order_ties  # noqa: E402
from knotasp.errors import KnotaspError  # noqa: E402
from knotasp.resources import bundled_knots  # noqa: E402
from knotasp.rules.executor import Executor, executor  # noqa: E402
from knotasp.sim.rope import RopeParameters  # noqa: E402
from knotasp.sim.run import simulate  # noqa: E402
from knotasp.sim.search import MotionSearch  # noqa: E402


def reason(run, states, s=None, before=None) -> str:
    """Why a run stopped, in words (docs/simulation.md, "Coverage")."""
    if s is None:   # the plan's first step not reached, and the state it started from
        s = next(s for s in run.steps if not s.ok)
        before = states[s.index - 1] if s.index - 1 < len(states) else None
    if s.refused:
        return "no motion of the search executes the step on the rope model"
    if s.reached is None:
        return "the rope's shape could not be read"
    if before is not None and s.reached.same_as(before):
        return "nothing changed: the strand was not carried across, or slid back"
    if s.reached.n > s.planned.n:
        return "more crossings than planned: the rope made a new crossing"
    if s.reached.n < s.planned.n:
        return "fewer crossings than planned: the motion went past the step"
    return "another state of as many crossings"


#: per operation type and unit motion of the step's moving hands: [reached, tried]
TALLY: dict = {}


#: how a run is made (main() sets it from --mode): ``rule`` (each step by its motion
#: rule), ``search`` (each step's motion searched on model variants first, open loop),
#: ``closed`` (searched, and replanned from what the rope reached, within BUDGET); and
#: the rope model's parameters (--bend, --rest).  Each trial takes them with its job,
#: since a worker process does not run main()
MODE = "rule"
BUDGET = 6
PARAMS = RopeParameters()
#: the table equally good plans are ordered by (--ties; "none": the ranking's order)
TIES = "measured"


def trial(job) -> tuple[bool, str | None, float, int, dict]:
    """One simulation, ``job = (states, steps, fixed, seed, kinds, manipulators)``:
    followed (closed loop: the goal reached), why not, seconds, steps reached, per
    (operation, motion) the steps [reached, tried], and the replans."""
    (states, steps, fixed, seed, kinds, manipulators, *goal), \
        (mode, budget, params, ties, search_jobs, variants, confirm, corners) = job
    goal = goal[0] if goal else None   # a knot type's openings (tying by knot type)
    t0 = time.perf_counter()
    search = replan = None
    if mode in ("search", "closed", "model"):
        most = max((len(s.grasps) for s in steps), default=0)
        # a hand for an anchor, where the manipulator limit leaves one free
        free = 1 if manipulators is None else max(0, manipulators - most)
        search = MotionSearch(free_hands=min(free, 2), variants=variants, confirm=confirm,
                              corners=corners,
                              executor=executor(jobs=search_jobs))
    if mode in ("closed", "model"):
        from knotasp.rules.encoding import Encoding
        from knotasp.search.options import Limits
        from knotasp.search.replan import replanner
        replan = replanner(goal or states[-1], fixed, encoding=Encoding(kinds),
                           limits=Limits(manipulators=manipulators, rank_time=10),
                           order=None if ties == "none" else
                           lambda plans: order_ties(plans, ties, fixed, (), manipulators,
                                                    kinds))
    try:
        run = simulate(states, steps, fixed, seed=seed, search=search, replan=replan,
                       budget=budget, params=params, goal=goal, read=mode != "model")
    except KnotaspError as e:
        return (False, f"simulation fault: {e}", time.perf_counter() - t0, 0, {}, 0)
    finally:
        if search is not None:
            search.executor.close()
    tried: dict = {}
    # the steps of the plan as given: up to its first failure (a closed loop's steps
    # after it are those of another plan); a step the model refused was not run
    first = next((k for k, s in enumerate(run.steps) if not s.ok), len(run.steps))
    for s, planned in zip(run.steps[:first + 1], steps):
        if s.refused:
            continue
        key = (planned.operation.split("(")[0],
               " + ".join(f"{g.motion} ({planned_role(planned, g.segment)})"
                          for g in planned.moving))
        tried.setdefault(key, [0, 0])
        tried[key][0] += s.ok
        tried[key][1] += 1
    done = sum(s.ok for s in run.steps)
    ok = run.goal_reached if mode in ("closed", "model") or goal else \
        run.reached and len(run.steps) == len(steps)
    if mode == "model":   # the rope run's step that stopped it, else the model's refusals
        ran = [s for s in run.steps if not s.refused]
        why = None if ok else (run.fault or run.stopped or (
            reason(run, states, ran[-1], ran[-2].planned if len(ran) > 1 else states[0])
            if ran and not ran[-1].ok else "budget: no plan's steps found on every variant"))
    else:
        why = None if ok else (run.fault or run.stopped or reason(run, states)
                               if mode != "closed" or run.failures else "budget")
    return ok, why, time.perf_counter() - t0, done, tried, run.replans


#: the seed of the random group's runs (main() sets it from --random-seed)
SEED = 0
#: each random task on its own rope: task k on the ropes of seed SEED + k (--task-seeds)
TASK_SEEDS = False
#: every kind of operation (a plan of a knot file)
ALL = ("raveling", "arranging", "crossing")

#: where the trials run (main() sets it from --jobs)
EXECUTOR = Executor()
#: the processes of each run's motion search (--search-jobs; 0: one per core)
SEARCH_JOBS = 1
#: the model variants a searched motion must succeed on (--variants)
VARIANTS = MotionSearch.variants
#: further variants a found motion is confirmed on, where the time allows (--confirm)
CONFIRM = MotionSearch.confirm
#: the search's first two variants are the corners of the box (--corners)
CORNERS = MotionSearch.corners


def trials(rows: list[tuple]):
    """The rows ``(name, plan, seed, N_t, (states, steps, fixed, seed))`` with their
    trials run on EXECUTOR, each yielded as soon as it and those before it are done,
    and TALLY counted."""
    how = (MODE, BUDGET, PARAMS, TIES, SEARCH_JOBS, VARIANTS, CONFIRM, CORNERS)
    for row, result in zip(rows, EXECUTOR.each(trial, [(r[4], how) for r in rows])):
        for key, (ok, n) in result[4].items():
            TALLY.setdefault(key, [0, 0])
            TALLY[key][0] += ok
            TALLY[key][1] += n
        yield (*row[:4], result[:4] + (result[5],))


def planned_role(step, segment: str) -> str:
    return next((r for r, g in step.region if g == segment), "outside")


def tally() -> None:
    """Every step of the given plans tried (to a run's first failure), by operation type
    and the moving hands' motions and roles."""
    print("\n### Steps tried, by operation and motion\n")
    print("| operation | motion (role) | reached | tried |")
    print("|---|---|---|---|")
    for (op, how), (ok, n) in sorted(TALLY.items(), key=lambda kv: (-kv[1][1], kv[0])):
        print(f"| {op} | {how} | {ok} | {n} |")


def table(title: str, rows: list[tuple]) -> None:
    """A group's table, each row printed as soon as its run is done (a long group can
    be read while it runs, and what ran is kept if it is stopped)."""
    print(f"\n### {title}\n")
    print(f"mode: {MODE}" + (f", budget {BUDGET} replans" if MODE in ("closed", "model") else "")
          + f"; rope: E {PARAMS.bend:g} Pa, rest {'straight' if PARAMS.straight else 'drawn'}")
    print()
    print("| task | plan | seed | steps reached | followed | replans | seconds | why not |")
    print("|---|---|---|---|---|---|---|---|")
    sys.stdout.flush()
    done_rows = []
    for row in trials(rows):
        name, plan, seed, n, (ok, why, secs, done, replans) = row
        print(f"| {name} | {plan} | {seed} | {done} of {n} | {'yes' if ok else 'no'} | "
              f"{replans} | {secs:.1f} | {why or ''} |")
        sys.stdout.flush()
        done_rows.append(row)
    followed = sum(r[4][0] for r in done_rows)
    print(f"\n{followed} of {len(done_rows)} followed.")
    why = Counter(r[4][1] for r in done_rows if not r[4][0])
    for w, k in why.most_common():
        print(f"- {k} x {w}")
    sys.stdout.flush()


#: the paper's Table 2: each plan's grasped segment and unit motion, step by step
TABLE_2 = (("T_c- of L_{3b,r}", "T_c- of L_{2a,r}", "T_c+ of L_{1b,r}"),
           ("T_c- of L_{2a,3b}", "T_c- of L_{2a,r}", "T_c+ of L_{1b,r}"),
           ("T_c- of L_{3b,r}", "T_c- of L_{1b,2a}", "T_c+ of L_{1b,r}"))


def ordered(plans, task=None, fixed=(), manipulators=None, kinds=ALL, groups=None):
    """``plans`` with equally good ones ordered by the --ties table."""
    if TIES == "none":
        return plans
    if task is not None:
        fixed, manipulators = task.fixed, task.manipulators
    return order_ties(plans, TIES, fixed, task.grasped if task is not None else (),
                      manipulators, kinds, groups=groups)


def case(seeds: int) -> None:
    t = knotasp.load("overhand")
    ranked = knotasp.solve(t, plans=20, manipulators=3).plans
    rows = []
    for i, want in enumerate(TABLE_2, 1):
        p = next(p for p in ranked
                 if tuple(" + ".join(map(str, s.grasps)) for s in p.steps) == want)
        rows += [("overhand", f"Table 2, {i}", seed, p.N_t,
                  (p.states, p.steps, t.fixed, seed, ALL, 3)) for seed in range(seeds)]
    table("The paper's case study: the overhand raveled, plans 1 to 3 of Table 2", rows)


def fig2(seeds: int) -> None:
    t = knotasp.load("fig2")
    plans = ordered(knotasp.solve(t, plans=20).plans, t)[:3]
    rows = [("fig2", i, seed, p.N_t, (p.states, p.steps, t.fixed, seed, ALL, t.manipulators))
            for i, p in enumerate(plans, 1) for seed in range(seeds)]
    table("The Fig. 2 state raveled, knotasp's plans 1 to 3", rows)


def untying(seeds: int, runs=None) -> None:
    """Every bundled untying task under seeds 0 .. ``seeds`` - 1, or only ``runs``
    (``(name, seed)`` pairs: runs of an earlier table, run again)."""
    rows = []
    for name in bundled_knots():
        t = knotasp.load(name)
        if t.goal.n or not t.initial.n:
            continue
        mine = [seed for n, seed in runs if n == name] if runs else range(seeds)
        if not mine:
            continue
        p = ordered(knotasp.solve(t, plans=20).plans, t, groups=1)[0]
        rows += [(name, 1, seed, p.N_t, (p.states, p.steps, t.fixed, seed, ALL,
                                         t.manipulators)) for seed in mine]
    table("Every bundled untying task, plan 1" + (" (the runs given)" if runs else ""), rows)


def tying(seeds: int, knots=("3_1 any", "4_1")) -> None:
    """The overhand (3_1, either hand) and the figure-eight (4_1) tied from the straight
    rope, by knot type: the goal is any opening of the knot (knotasp.openings), the
    left end fixed, three manipulators; the run counts when the rope reads as one."""
    from knotasp.model.knot_names import openings
    rows = []
    for knot in knots:
        goal = tuple(openings(knot))
        p = ordered(knotasp.plan(knotasp.parse("E_l-E_r"), goal, fixed=("left",),
                                 manipulators=3, encoding=None, plans=20).plans,
                    fixed=("left",), manipulators=3, groups=1)[0]
        rows += [(f"tie {knot.split()[0]}", 1, seed, p.N_t,
                  (p.states, p.steps, ("left",), seed, ALL, 3, goal))
                 for seed in range(seeds)]
    table("Tying from the straight rope by knot type (crossing operations), plan 1", rows)


def random_group(n: int, first: int = 0) -> None:
    """Tasks ``first .. first + n - 1`` of the random group (task k is the same in
    every split, so the group can be run in parts)."""
    from network_bench import random_state
    from knotasp.rules.encoding import Encoding
    rows = []
    for k in range(first, first + n):
        crossings = 3 + k % 4
        s = random_state(crossings, 1000 + k)
        fixed = ("left",) if k % 2 else ()
        r = knotasp.plan(s, knotasp.parse("E_l-E_r"), encoding=Encoding(("raveling",)),
                         fixed=fixed, rank_time=10, plans=20)
        p = ordered(r.plans, fixed=fixed, kinds=("raveling",), groups=1)[0]
        seed = SEED + k if TASK_SEEDS else SEED
        rows.append((f"random {crossings} #{k}" + (" (left fixed)" if fixed else ""), 1, seed,
                     p.N_t, (p.states, p.steps, fixed, seed, ("raveling",), None)))
    part = f" (tasks {first} to {first + n - 1})" if first else ""
    table(f"{n} random raveling plans of 3 to 6 crossings{part}", rows)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--group", choices=("case", "fig2", "untying", "tying", "random", "all"),
                    default="all")
    ap.add_argument("--seeds", type=int, default=4, help="seeds per case-study plan")
    ap.add_argument("--random", type=int, default=50, help="random plans")
    ap.add_argument("--tie", choices=("3_1", "4_1", "both"), default="both",
                    help="the knots of the tying group")
    ap.add_argument("--runs", nargs="+", metavar="NAME:SEED",
                    help="the untying group: only these runs (e.g. granny:0 square:3)")
    ap.add_argument("--first", type=int, default=0,
                    help="the random group's first task (run the group in parts)")
    ap.add_argument("--jobs", type=int, default=0, help="processes (0: one per core)")
    ap.add_argument("--search-jobs", type=int, default=1,
                    help="processes of each run's motion search (0: one per core, as "
                         "knotasp simulate; with --jobs 1)")
    ap.add_argument("--variants", type=int, default=MotionSearch.variants,
                    help="model variants a searched motion must succeed on (default: "
                         "%(default)s, as knotasp simulate)")
    ap.add_argument("--confirm", type=int, default=MotionSearch.confirm,
                    help="further variants a motion found on all of them is tried on, "
                         "where the search's time allows (default: %(default)s, as "
                         "knotasp simulate)")
    ap.add_argument("--corners", action=argparse.BooleanOptionalAction,
                    default=MotionSearch.corners,
                    help="the search's first two variants after the model are the "
                         "springiest and the stickiest rope of the box the executed rope "
                         "is drawn from, not drawn (default: %(default)s, as knotasp "
                         "simulate)")
    ap.add_argument("--mode", choices=("rule", "search", "model", "closed"),
                    default="rule",
                    help="each step by its rule; its motion searched first (open loop); "
                         "searched, and replanned only where the search finds no motion "
                         "on every model variant (open loop on the rope, closed on the "
                         "model); or searched and replanned from the rope's reading "
                         "(closed loop)")
    ap.add_argument("--budget", type=int, default=6,
                    help="replans (modes model and closed)")
    ap.add_argument("--random-seed", type=int, default=0,
                    help="the seed of the random group's runs (0: the model as drawn; "
                         "else the initial rope perturbed and its parameters drawn)")
    ap.add_argument("--task-seeds", action="store_true",
                    help="the random group: task k on the ropes of seed S + k (S of "
                         "--random-seed), each task on a rope of its own, rather than "
                         "every task on the ropes of seed S")
    ap.add_argument("--bend", type=float, default=RopeParameters.bend,
                    help="the model's Young's modulus (Pa); the shear modulus is 0.4 of it")
    ap.add_argument("--rest", choices=("straight", "drawn"), default="straight",
                    help="the rope's rest shape: straight, or the drawing it is built in")
    ap.add_argument("--ties", default="measured",
                    help="the table equally good plans are ordered by, the plans' and the "
                         "replans' (default: measured; none: the ranking's own order)")
    a = ap.parse_args()
    global EXECUTOR, MODE, BUDGET, SEED, PARAMS, TIES, SEARCH_JOBS, VARIANTS, CONFIRM, \
        CORNERS, TASK_SEEDS
    if a.search_jobs != 1 and a.jobs != 1:
        ap.error("--search-jobs needs --jobs 1 (a run's search in the run's own process)")
    if a.task_seeds and not a.random_seed:
        ap.error("--task-seeds needs --random-seed S > 0 (seed 0 is the model itself)")
    EXECUTOR = executor(jobs=a.jobs)
    MODE, BUDGET, SEED, TIES, SEARCH_JOBS = a.mode, a.budget, a.random_seed, a.ties, \
        a.search_jobs
    VARIANTS, CONFIRM, CORNERS, TASK_SEEDS = a.variants, a.confirm, a.corners, a.task_seeds
    PARAMS = RopeParameters(bend=a.bend, twist=0.4 * a.bend, straight=a.rest == "straight")
    if a.group in ("case", "all"):
        case(a.seeds)
    if a.group in ("fig2", "all"):
        fig2(a.seeds)
    if a.group in ("untying", "all"):
        untying(a.seeds, [(r.split(":")[0], int(r.split(":")[1])) for r in a.runs or ()])
    if a.group in ("tying", "all"):
        tying(a.seeds, {"3_1": ("3_1 any",), "4_1": ("4_1",)}.get(a.tie, ("3_1 any", "4_1")))
    if a.group in ("random", "all"):
        random_group(a.random, a.first)
    tally()
    EXECUTOR.close()


if __name__ == "__main__":
    main()
