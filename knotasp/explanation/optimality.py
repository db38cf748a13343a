"""Why a plan is the best: the proof that no shorter plan exists, and what separates
two ranked plans.  Everything here is read from a :class:`~knotasp.search.planner.PlanResult`
(the bound the search used and its log); nothing is decided again.

* :func:`why_optimal` -- the lower bound (the crossing-count bound of plan/bound.lp:
  no operation changes the walk by more than D passages, so a plan needs at least
  ceil(|2n - 2n'| / D) transitions) and the bound of crossings and writhe (each
  operation also changes the split writhe by at most what plan/bound.lp declares),
  each horizon below N_t and how it was refuted (by a bound, or by an exhaustive
  search: the explicit search's states expanded, or clingo's proof at that horizon),
  and the criteria of the best plan against the next best;
* :func:`compare` -- two ranked plans side by side: the first criterion, in the
  order of plan/criteria.lp, on which they differ, and the steps where they differ;
* :func:`explain` -- the Python face of ``knotasp explain``: one of the two above,
  or whether an operation applies and why (:mod:`knotasp.explanation.operation`).
"""

from __future__ import annotations

from ..words import count

#: the ranking criteria of plan/criteria.lp, highest priority first, and which way
#: is better
CRITERIA = (("N_t", "fewer transitions", min), ("N_c", "fewer grasp changes", min),
            ("realizability", "higher realizability", max),
            ("N_m", "fewer manipulators at once", min))


def criteria(plan) -> dict:
    return {"N_t": plan.N_t, "N_c": plan.N_c, "realizability": plan.realizability,
            "N_m": plan.N_m}


def separating(a, b):
    """The first criterion on which plans ``a`` and ``b`` differ, with the better
    value's plan (0 or 1); ``None`` when they tie on every criterion."""
    ca, cb = criteria(a), criteria(b)
    for name, why, best in CRITERIA:
        if ca[name] != cb[name] and ca[name] is not None and cb[name] is not None:
            return name, why, 0 if best(ca[name], cb[name]) == ca[name] else 1
    return None


def why_optimal(result, initial, goal) -> dict:
    """The proof that N_t is minimal, horizon by horizon, and the best plan against
    the next best (when the result holds two plans)."""
    b = result.bound
    fewest = b.fewest_steps(initial.n, goal.n) if b is not None else 0
    horizons = []
    for h in range(result.horizon):
        if h < fewest:
            horizons.append({"horizon": h, "refuted_by": "bound"})
            continue
        entry = next((e for e in result.log if e["horizon"] == h
                      and e["result"] in ("none", "bound")), None)
        how = {"horizon": h, "refuted_by": "search"}
        if entry is not None and entry.get("bound") == "writhe":
            how["refuted_by"] = "writhe bound"
        elif entry is not None:
            how["seconds"] = round(entry["ground"] + entry["solve"], 4)
            if "expanded" in entry:
                how["states_expanded"] = entry["expanded"]
            if entry["result"] == "bound":
                how["refuted_by"] = "bound"
        horizons.append(how)
    # the bound of crossings and writhe: the first horizon it did not refute
    by_writhe = max((h["horizon"] + 1 for h in horizons
                     if h["refuted_by"] == "writhe bound"), default=None)
    out = {"N_t": result.horizon, "method": result.method,
           "bound": None if b is None else {
               "passages": b.passages, "source": b.source,
               "fewest_transitions": fewest, "writhe_transitions": by_writhe},
           "horizons": horizons,
           "best": criteria(result.plans[0])}
    if len(result.plans) > 1:
        out["next"] = criteria(result.plans[1])
        sep = separating(result.plans[0], result.plans[1])
        out["separated_by"] = sep[0] if sep else None
    return out


def compare(result, i: int, j: int) -> dict:
    """Plans ``i`` and ``j`` (from 1) of ``result`` side by side."""
    a, b = result.plans[i - 1], result.plans[j - 1]
    sep = separating(a, b)
    steps = []
    for k in range(max(a.N_t, b.N_t)):
        sa = a.steps[k] if k < a.N_t else None
        sb = b.steps[k] if k < b.N_t else None
        da = (sa.operation, [str(g) for g in sa.grasps]) if sa else None
        db = (sb.operation, [str(g) for g in sb.grasps]) if sb else None
        steps.append({"step": k + 1, "differ": da != db,
                      f"plan {i}": da and {"operation": da[0], "grasps": da[1]},
                      f"plan {j}": db and {"operation": db[0], "grasps": db[1]}})
    return {"plans": [i, j], f"plan {i}": criteria(a), f"plan {j}": criteria(b),
            "separated_by": sep[0] if sep else None,
            "better": None if sep is None else (i, j)[sep[2]],
            "steps": steps}


def why_optimal_text(d: dict) -> str:
    lines = [f"N_t = {d['N_t']}, proven by the {d['method']} search"]
    b = d["bound"]
    if b and b["passages"] is not None:
        lines.append(f"lower bound: {count(b['fewest_transitions'], 'transition')} (no "
                     f"operation changes the walk by more than "
                     f"{count(b['passages'], 'passage')}, {b['source']} bound, plan/bound.lp)")
    else:
        lines.append("lower bound: none (every shorter horizon was searched)")
    if b and b.get("writhe_transitions"):
        lines.append(f"lower bound by crossings and writhe: "
                     f"{count(b['writhe_transitions'], 'transition')} (each operation "
                     "changes the crossing count and the split writhe by at most what "
                     "plan/bound.lp declares)")
    for h in d["horizons"]:
        if h["refuted_by"] == "bound":
            how = "refuted by the bound"
        elif h["refuted_by"] == "writhe bound":
            how = "refuted by the bound of crossings and writhe"
        else:
            how = "refuted by exhaustive search"
            extra = []
            if "states_expanded" in h:
                extra.append(f"{count(h['states_expanded'], 'state')} expanded")
            if "seconds" in h:
                extra.append(f"{h['seconds']:.3f} s")
            if extra:
                how += " (" + ", ".join(extra) + ")"
        lines.append(f"  horizon {h['horizon']}: {how}")
    lines.append("best plan:  " + _vector(d["best"]))
    if "next" in d:
        lines.append("next best:  " + _vector(d["next"]))
        lines.append("separated by " + (d["separated_by"] or "nothing: a tie on every "
                                        "criterion, broken by the solver"))
    return "\n".join(lines)


def compare_text(d: dict) -> str:
    i, j = d["plans"]
    lines = [f"plan {i}: {_vector(d[f'plan {i}'])}", f"plan {j}: {_vector(d[f'plan {j}'])}"]
    if d["separated_by"]:
        why = next(w for n, w, _ in CRITERIA if n == d["separated_by"])
        lines.append(f"plan {d['better']} is better by {d['separated_by']} ({why})")
    else:
        lines.append("equal on every criterion: the order is a tie broken by the solver")
    for s in d["steps"]:
        mark = "*" if s["differ"] else " "
        cells = []
        for k in (f"plan {i}", f"plan {j}"):
            v = s[k]
            cells.append("-" if v is None else f"{v['operation']}: {', '.join(v['grasps']) or 'no grasp'}")
        lines.append(f" {mark} step {s['step']}  {cells[0]}  |  {cells[1]}")
    return "\n".join(lines)


def _vector(c: dict) -> str:
    r = c["realizability"]
    return (f"N_t {c['N_t']}, N_c {c['N_c']}, realizability "
            f"{'-' if r is None else f'{r:g}'}, max N_m {c['N_m']}")


def explain(task, *, op: str | None = None, why_optimal: bool = False,
            compare: tuple[int, int] | None = None, ops="all", encodings=(),
            manipulators: int | None = None, method: str = "auto") -> dict:
    """What ``knotasp explain`` prints with ``--format json``, for exactly one of:

    * ``op="RO_II(C4,C5)"``: whether that operation applies to the task's initial
      state (``task`` may also be a :class:`~knotasp.model.state.State` or a notation), by
      the encodings' rules (:func:`knotasp.explanation.operation.explain_op`);
    * ``why_optimal=True``: the proof of N_t (:func:`why_optimal`);
    * ``compare=(1, 2)``: two ranked plans side by side (:func:`compare`).

    ``ops``, ``encodings``, ``manipulators`` and ``method`` are as in
    :func:`knotasp.solve`."""
    from ..errors import KnotaspInputError
    from ..model.state import State
    from ..rules.encoding import Encoding, parse_kinds
    from ..search.planner import as_task, solve
    if sum((op is not None, bool(why_optimal), compare is not None)) != 1:
        raise KnotaspInputError("explain takes op=, why_optimal=True or compare=(i, j) "
                                "(one of them)", kind="usage")
    kinds = parse_kinds(ops) if isinstance(ops, str) else tuple(ops)
    if op is not None:
        from .operation import explain_op
        if isinstance(task, State):
            return explain_op(task, op, Encoding(kinds, tuple(encodings)))
        if isinstance(task, str) and task.lstrip().startswith("E_l"):
            from ..model.notation import parse
            return explain_op(parse(task), op, Encoding(kinds, tuple(encodings)))
        t = as_task(task)
        return explain_op(t.initial, op, Encoding(kinds, tuple(encodings)), t.fixed)
    t = as_task(task)
    wanted = 2 if why_optimal else max(compare)
    if not why_optimal and min(compare) < 1:
        raise KnotaspInputError("compare takes plan numbers from 1", kind="usage")
    result = solve(t, kinds, encodings=encodings, manipulators=manipulators, plans=wanted,
                   rank_time=None, method=method)
    if why_optimal:
        return _why_optimal(result, t.initial, t.goal)
    if wanted > len(result.plans):
        raise KnotaspInputError(f"compare={tuple(compare)}: the task has only "
                                f"{count(len(result.plans), 'plan')}", kind="usage")
    return _compare(result, *compare)


#: the module's functions under names that explain()'s keywords do not hide
_why_optimal, _compare = why_optimal, compare
