"""Make knotasp/model/data/knots.json, the table `knotasp identify` names knots by.

    pip install 'knotasp[tables]' && python knotasp/model/data/make_knot_table.py

Source: the KnotInfo database (Livingston and Moore, knotinfo.math.indiana.edu) as
the database-knotinfo package gives it, the version recorded in the table.  For every
prime knot of at most MAX_CROSSINGS crossings: its name, its crossing number, whether
it is amphicheiral (the same as its mirror image), its PD code, the Jones
polynomial of KnotInfo's diagram, as {exponent of t: coefficient}, and its Alexander
polynomial, made symmetric with Delta(1) = 1 (knotasp.model.invariants.alexander_normal).
"""

from __future__ import annotations

import json
from pathlib import Path

import database_knotinfo

from knotasp.model.invariants import alexander_normal, parse_laurent

MAX_CROSSINGS = 10


def main() -> None:
    knots = []
    for k in database_knotinfo.link_list():
        n = k.get("crossing_number", "")
        if not n.isdigit() or int(n) > MAX_CROSSINGS or "_" not in k["name"]:
            continue
        symmetry = k.get("symmetry_type", "").strip()
        knots.append({"name": k["name"], "crossings": int(n),
                      "amphicheiral": "amphicheiral" in symmetry,
                      "pd": k["pd_notation"],
                      "jones": {str(e): c for e, c in sorted(parse_laurent(
                          k["jones_polynomial"]).items())},
                      "alexander": {str(e): c for e, c in sorted(alexander_normal(
                          parse_laurent(k["alexander_polynomial"])).items())}})
    table = {"source": "KnotInfo (knotinfo.math.indiana.edu), through the "
                       f"database-knotinfo package {database_knotinfo.version()}",
             "max_crossings": MAX_CROSSINGS, "knots": knots}
    out = Path(__file__).resolve().parent / "knots.json"
    out.write_text(json.dumps(table, indent=0) + "\n")
    print(f"{len(knots)} knots -> {out}")


if __name__ == "__main__":
    main()
