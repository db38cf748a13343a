"""A plan as ``solve`` prints it: the operations, the criteria, the states with each
step's grasps, and with several plans their ranking as in paper Table 2."""

from __future__ import annotations

from ..words import count


def value(v) -> str:
    return "-" if v is None else f"{v:g}"


def grasp_cell(step) -> str:
    """A step's grasps as in paper Table 2: ``T_c- of L_{3b,r}``; a new grasp is
    marked ``*``, a grasp held still ``hold L_x``."""
    if step.no_grasp_data:
        return "(no grasp data)"
    return " + ".join(str(g) + ("*" if g.new else "") for g in step.grasps)


def ranking(plans) -> list[str]:
    """The plans as rows of paper Table 2: a column per transition (headed by the
    crossing counts when every plan has the same), then max N_m, N_t, N_c and
    realizability; under each row, the operations."""
    n = max(p.N_t for p in plans)
    counts = {tuple(s.n for s in p.states) for p in plans}
    if len(counts) == 1:
        (c,) = counts
        heads = [f"{c[i]}\u2192{c[i + 1]}" for i in range(n)]
    else:
        heads = [f"step {i + 1}" for i in range(n)]
    rows = [["plan", *heads, "max N_m", "N_t", "N_c", "realizability"]]
    for i, p in enumerate(plans, 1):
        cells = [grasp_cell(s) for s in p.steps] + [""] * (n - p.N_t)
        rows.append([str(i), *cells, value(p.N_m), str(p.N_t), value(p.N_c),
                     value(p.realizability)])
        rows.append(["", *p.operations, *[""] * (n - p.N_t), "", "", "", ""])
    widths = [max(len(r[j]) for r in rows) for j in range(len(rows[0]))]
    return ["  ".join(c.ljust(w) for c, w in zip(r, widths)).rstrip() for r in rows]


def plan_text(task, result, ops: str, limits, asked: int = 1) -> str:
    """The plan as text: the operations on one line, the criteria, then the states
    with each step's grasps; with several plans, first their ranking (Table 2).
    ``limits.max_crossings`` is None when no operation adds crossings (the bound
    then restricts nothing and is not told)."""
    p = result.plans[0]
    lines = [_heading(task, p, ops, limits.manipulators)]
    if task.goal_knot:
        from ..model.knot_names import goal_meaning
        lines.append(f"goal: {task.goal_knot}, {goal_meaning(task.goal_knot)}; reached "
                     f"{p.states[-1].notation()}")
    if asked > 1:
        lines += _ranked(result, asked, limits)
    lines += _criteria(result, limits.max_crossings)
    lines += _states(p)
    return "\n".join(lines)


def _heading(task, p, ops: str, manipulators) -> str:
    return (f"{task.name} ({task.path}): {p.states[0].n} -> {p.states[-1].n} crossings, "
            f"--ops {ops}" + (f", fixed: {', '.join(task.fixed)}" if task.fixed else "")
            + (f", grasped: {', '.join(task.grasped)}" if task.grasped else "")
            + (f", manipulators: {manipulators}" if manipulators else ""))


def _ranked(result, asked: int, limits) -> list[str]:
    """The ranking of several plans, with what is known of the plans not given."""
    plans, max_crossings = result.plans, limits.max_crossings
    lines = [f"{count(len(plans), 'plan')}, best first: fewest N_t, then N_c, then "
             f"best realizability, then fewest max N_m (* = a new grasp)"]
    lines += ranking(plans)
    if len(plans) < asked and result.ranking_stopped:
        lines.append(f"(the {count(len(plans), 'plan')} ranked within --rank-time; more "
                     "may exist)")
    elif len(plans) < asked and all(q.proven for q in plans):
        lines.append(f"(only {count(len(plans), 'plan')} of up to "
                     f"{count(limits.max_steps, 'transition')}"
                     + (f" through states of at most {count(max_crossings, 'crossing')}"
                        if max_crossings else "")
                     + ")")
    late = [str(i) for i, q in enumerate(plans, 1) if not q.proven]
    if late:
        lines.append(f"plan {', '.join(late)}: the best found within --rank-time, not "
                     f"proven to be the next best")
    return lines + ["", "plan 1 in detail:"]


def _criteria(result, max_crossings: int | None) -> list[str]:
    """The best plan's operations and criteria, and how N_t was proven."""
    p = result.plans[0]
    bound = (f" among states of at most {count(max_crossings, 'crossing')}"
             if max_crossings else "")
    lines = ["plan: " + (" \u2192 ".join(p.operations)
                         or "(empty: the initial state is the goal)")]
    lines.append(f"N_t = {p.N_t}" + (f" (optimal: no plan has fewer transitions{bound})"
                                     if result.optimal else ""))
    if not p.graded and result.grasps_requested:
        lines.append("grasps: no grasp plan found within the time limit; the plan of "
                     "crossing states is given alone")
    blind = sorted({st.type for st in p.steps if st.no_grasp_data})
    if p.graded and blind:
        lines.append(f"N_c = {p.N_c} and max N_m = {p.N_m} over the steps with grasp data; "
                     f"realizability unknown: operation type{'s' if len(blind) > 1 else ''} "
                     f"{', '.join(blind)} {'have' if len(blind) > 1 else 'has'} no "
                     "realizability entries (docs/criteria.md)")
    elif p.graded:
        lines.append(f"N_c = {p.N_c}, max N_m = {p.N_m}, realizability = "
                     f"{value(p.realizability)}"
                     + ("" if p.proven else "   (best found within --rank-time, not "
                                            "proven optimal)"))
        b = p.bound
        if b is not None and b["N_c"] == 0:
            lines.append("bound: none proven within --rank-time")
        elif b is not None:
            known = f"no plan of N_t = {p.N_t} has N_c below {b['N_c']}"
            if b["realizability"] is not None:
                known += (f", and none with N_c = {b['N_c']} has realizability above "
                          f"{value(b['realizability'])}")
            lines.append(f"bound: {known}")
    b = result.bound
    if b is not None and b.source == "derived":
        lines.append(f"crossing-count bound: no operation changes the walk by more than "
                     f"{count(b.passages, 'passage')}, derived from the rules")
    elif b is not None and b.source == "none":
        lines.append("crossing-count bound: none (the extension files' largest change was "
                     "not derived in time), so every shorter horizon was searched in full")
    if result.method == "explicit":
        searched = {e["horizon"] for e in result.log
                    if e.get("method") == "explicit" and e["result"] == "none"}
        ways = (["the bounds of crossings and writhe (plan/bound.lp)"]
                if len(searched) < result.horizon else []) \
            + (["breadth-first search from both ends"] if searched else [])
        lines.append("proven by the explicit search: every shorter plan refuted by "
                     + (" or by ".join(ways) if ways else "none being shorter"))
    how = result.ranking if p.graded else None
    if how is not None and how["method"] == "dynamic program":
        lines.append("grasps ranked by a dynamic program over the network's states and "
                     "grasps held, each plan graded by clingo's #minimize")
    elif how is not None:
        lines.append(f"grasps ranked by clingo's #minimize over the network ({how['why']})")
    if result.direction == "backward":
        lines.append("found backwards, as the paper plans knotting: the goal raveled down "
                     "to the initial state, then reversed")
    return lines


def _states(p) -> list[str]:
    """The states of a plan, each step's operation, grasps and region between them."""
    lines = []
    for i, st in enumerate(p.states):
        lines.append(f"  S{i + 1}  {st.notation()}")
        if i == len(p.steps):
            break
        step = p.steps[i]
        alt = step.alternatives
        lines.append(f"        {step.operation}" + (f"   (also: {', '.join(alt)})" if alt else ""))
        if p.graded:
            how = grasp_cell(step)
            if step.moving:
                how += f"   (realizability {value(step.realizability)})"
            lines.append(f"          grasp: {how}")
        if step.region:
            lines.append("          region: " + ", ".join(f"{g} ({r})" for r, g in step.region))
    return lines
