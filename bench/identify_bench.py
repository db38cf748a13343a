"""How much of KnotInfo's table ``knotasp identify`` names, and how often it is wrong.

Every knot of KnotInfo (the database-knotinfo package, the tables extra) with a given
range of crossing numbers is read from its PD code, in both chiralities, and
identified.  An answer is *named* when it is the one right name, *listed* when the
right name is among several candidates (or, past the table, when no name is chosen),
and *wrong* when a name is chosen that is not the knot (a knot past the table named
as one in it, or the right name missing).  Run it on two checkouts side by side::

    python bench/identify_bench.py --crossings 3-10
    PYTHONPATH=/path/to/other/checkout python bench/identify_bench.py --crossings 11
"""

from __future__ import annotations

import argparse
import time


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--crossings", default="3-10", help="a crossing number or a range A-B")
    ap.add_argument("--limit", type=int, help="at most this many knots (a quick look)")
    a = ap.parse_args()
    lo, _, hi = a.crossings.partition("-")
    lo, hi = int(lo), int(hi or lo)
    from database_knotinfo import link_list

    import knotasp
    from knotasp.model.formats import from_code
    from knotasp.model.knot_names import _name, table
    try:
        from knotasp.model.knot_names import knotinfo_knots
        known = [*table()["knots"], *knotinfo_knots()]
    except ImportError:  # a version that names knots of the shipped table only
        known = table()["knots"]
    by_name = {k["name"]: k for k in known}
    knots = [k for k in link_list() if k.get("crossing_number", "").isdigit()
             and lo <= int(k["crossing_number"]) <= hi and k["pd_notation"]]
    if a.limit:
        knots = knots[:a.limit]
    counts = {"named": 0, "listed": 0, "wrong": 0}
    wrong: list = []
    start = time.perf_counter()
    for k in knots:
        code = k["pd_notation"].replace("[[", "[(").replace("]]", ")]").replace("],[", "),(")
        base = from_code(code, "pd")
        entry = by_name.get(k["name"])
        for mirrored in (False, True):
            s = base.mirrored() if mirrored else base
            r = knotasp.identify(s)
            right = _name(entry, mirrored) if entry else None
            if right is not None and r.knot == right:
                counts["named"] += 1
            elif r.knot is None and (right is None or right in r.candidates):
                counts["listed"] += 1
            else:
                counts["wrong"] += 1
                wrong.append((k["name"] + (" mirror" if mirrored else ""), r.knot))
    seconds = time.perf_counter() - start
    total = sum(counts.values())
    print(f"{len(knots)} knots of {a.crossings} crossings, both chiralities: {total} diagrams "
          f"in {seconds:.1f} s")
    for key, n in counts.items():
        print(f"  {key:6} {n:5}  ({100 * n / total:.1f} %)")
    if wrong:
        print("  wrong: " + ", ".join(f"{w} as {g}" for w, g in wrong[:12])
              + (" ..." if len(wrong) > 12 else ""))


if __name__ == "__main__":
    main()
