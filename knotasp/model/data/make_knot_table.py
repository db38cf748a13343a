"""Make knotasp/model/data/knots.json and knots-11-13.zip, the tables `knotasp
identify` names knots by.

    pip install 'knotasp[tables]' && python knotasp/model/data/make_knot_table.py

Source: the KnotInfo database (Livingston and Moore, knotinfo.math.indiana.edu) as
the database-knotinfo package gives it, the version recorded in the table.  For every
prime knot of at most MAX_CROSSINGS crossings (knots.json), and of MAX_CROSSINGS + 1 to
MORE_CROSSINGS crossings (knots-11-13.zip, one compressed JSON member per determinant,
so that identify reads only the knots whose determinant divides the one it names,
where KnotInfo's own tables take seconds to load): its name, its crossing number, whether
it is amphicheiral (the same as its mirror image), its PD code, the Jones
polynomial of KnotInfo's diagram and its Alexander polynomial, made symmetric with
Delta(1) = 1 (knotasp.model.invariants.alexander_normal), each as the text
"LOWEST EXPONENT:COEFFICIENTS" (knotasp.model.knot_names.compact: read only for the knots
it may be).
Every polynomial read is checked against KnotInfo's text, evaluated independently at a
few points (:func:`checked`): a table is not written if one differs.
"""

from __future__ import annotations

import json
import zipfile
from fractions import Fraction
from pathlib import Path

import database_knotinfo

from knotasp.model.invariants import alexander_normal, evaluate, evaluate_text, parse_laurent
from knotasp.model.knot_names import KNOTINFO_ARCHIVE, compact, determinant, member

MAX_CROSSINGS = 10
MORE_CROSSINGS = 13
#: where each polynomial is evaluated, as read and as written
POINTS = (Fraction(2), Fraction(3), Fraction(-1, 2), Fraction(5, 3))


def checked(name: str, text: str) -> dict:
    """KnotInfo's polynomial ``text`` read as ``{exponent: coefficient}``, once it is
    seen to take the text's values at :data:`POINTS`."""
    poly = parse_laurent(text)
    for t in POINTS:
        if evaluate(poly, t) != evaluate_text(text, t):
            raise SystemExit(f"{name}: {text!r} read as {poly}, which differs at t = {t}")
    return poly


def entry(k: dict) -> dict:
    """A knot's table entry."""
    symmetry = k.get("symmetry_type", "").strip()
    alexander = alexander_normal(checked(k["name"], k["alexander_polynomial"]))
    return {"name": k["name"], "crossings": int(k["crossing_number"]),
            "amphicheiral": "amphicheiral" in symmetry,
            "pd": k["pd_notation"],
            "jones": compact(checked(k["name"], k["jones_polynomial"])),
            "alexander": compact(alexander)}


def write_archive(path: Path, knots: list[dict], source: str) -> None:
    """The second table as knot_names reads it (:data:`KNOTINFO_ARCHIVE`): its about
    and names members, and the knots of each determinant in member(D), every member
    dated the same so that the same table makes the same bytes."""
    by_det: dict[int, list] = {}
    for k in knots:
        d = determinant(k)
        by_det.setdefault(d, []).append(k)
    about = {"source": source, "min_crossings": MAX_CROSSINGS + 1,
             "max_crossings": MORE_CROSSINGS, "knots": len(knots)}
    names = {k["name"]: d for d, ks in sorted(by_det.items()) for k in ks}
    members = [("about.json", about), ("names.json", names),
               *[(member(d), ks) for d, ks in sorted(by_det.items())]]
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED, compresslevel=9) as z:
        for name, doc in members:
            info = zipfile.ZipInfo(name, date_time=(1980, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            z.writestr(info, json.dumps(doc, separators=(",", ":")) + "\n")


def main() -> None:
    source = ("KnotInfo (knotinfo.math.indiana.edu), through the database-knotinfo "
              f"package {database_knotinfo.version()}")
    small, more = [], []
    for k in database_knotinfo.link_list():
        n = k.get("crossing_number", "")
        if not n.isdigit() or "_" not in k["name"]:
            continue
        if int(n) <= MAX_CROSSINGS:
            small.append(entry(k))
        elif int(n) <= MORE_CROSSINGS and k.get("pd_notation"):
            more.append(entry(k))
    folder = Path(__file__).resolve().parent
    table = {"source": source, "max_crossings": MAX_CROSSINGS, "knots": small}
    (folder / "knots.json").write_text(json.dumps(table, indent=0) + "\n")
    write_archive(folder / KNOTINFO_ARCHIVE, more, source)
    print(f"{len(small)} + {len(more)} knots -> {folder}")


if __name__ == "__main__":
    main()
