"""The realizability table measured on the rope (knotasp calibrate, --realizability;
docs/criteria.md, "Measured on the rope")."""

from __future__ import annotations

import json
import re
from pathlib import Path

import clingo
import pytest

import knotasp
from knotasp.resources import encoding_text
from knotasp.rules.encoding import KINDS, Encoding
from knotasp.rules.successors import grasp_entries, grasp_sets, successors

ROOT = Path(__file__).resolve().parent.parent


def _facts(text: str) -> dict:
    """The realizability/6 and realizability_pair/9 facts of a table, by key."""
    ctl = clingo.Control(["--warn=none"])
    ctl.add("base", [], text)
    ctl.ground([("base", [])])
    out = {}
    for a in ctl.symbolic_atoms:
        if a.symbol.name.startswith("realizability"):
            *key, v = a.symbol.arguments
            out[(a.symbol.name, *map(str, key))] = v.number
    return out


def test_the_rules_say_which_table_entry_each_grasp_set_is():
    """entry/4 of grasp/options.lp lists, for an operation, every grasp set the table
    has an entry for, value 0 too; the sets of value above 0 are the operation's
    options, with the same values."""
    enc = Encoding(("raveling",))
    s = knotasp.load("fig2").initial
    moves = successors([s], enc, regions=True)[0]
    items = [(s, m.term) for m in moves]
    for m, entries, options in zip(moves, grasp_entries(items, enc), grasp_sets(items, enc)):
        assert entries, m.name
        assert {(v, g) for _, g, v in entries if v > 0} == set(options), m.name
        assert any(v == 0 for _, _, v in entries), m.name
        roles = {r for r, _ in m.region}
        for (kind, ty, ki, *rest), grasps, _ in entries:
            assert (ty, ki) == (m.type, m.kind)
            assert rest[0] in roles and len(grasps) == (1 if kind == "one" else 2)


def test_the_paper_s_table_is_read_with_every_entry():
    from knotasp.sim.calibrate import paper_entries
    paper = paper_entries()
    assert len(paper) == len(_facts(encoding_text("grasp/realizability.lp")))
    assert (("one", "I", "raveling", "loop", "r_p", "-"), 100) in paper


def _tally():
    """A tally as calibrate makes it: RO_I's T_c+ of the segment after reached 1 of 4
    times alone and 3 of 4 anchored."""
    from knotasp.sim.calibrate import Tally
    t = Tally()
    entry = ("one", "I", "raveling", "after", "t_c", "+")
    for k in range(4):
        t.add(entry, False, k == 0)
        t.add(entry, True, k > 0)
    return t, entry


def test_the_measured_table_keeps_the_paper_s_format_and_entries():
    """Every entry of the paper's table is in the measured one; the tried entry has the
    rule of succession of its trials alone ((1 + 1) / (4 + 2) = 33 %), the others the
    paper's value; and the file loads in place of the paper's."""
    from knotasp.sim.calibrate import Calibration, table_text
    tally, entry = _tally()
    text = table_text(tally, Calibration(), "knotasp calibrate")
    paper, measured = _facts(encoding_text("grasp/realizability.lp")), _facts(text)
    assert measured.keys() == paper.keys()
    key = ("realizability", '"I"', "raveling", "after", "t_c", '"+"')
    assert measured[key] == 33 and paper[key] == 100
    assert {k: v for k, v in measured.items() if k != key} == \
        {k: v for k, v in paper.items() if k != key}
    assert re.search(r'realizability\("I",raveling,after,t_c,"\+", 33\)\.  % 1 of 4 reached; '
                     r"anchored 3 of 4 \(paper 100\)", text)


def _json(cli, *args):
    r = cli(*args, "--format", "json")
    assert r.code == 0, r.err
    return json.loads(r.out)


def test_a_table_given_by_file_changes_the_ranking(cli, tmp_path):
    """--realizability FILE ranks the grasps by that table: the case study's plan 1
    (T_c- of the tail L_{3b,r}, realizability 1) is graded by the file's value of
    RO_IV's tail entry, and where the file lowers it below the segment behind, the
    plan grasping that segment comes first."""
    paper = _json(cli, "solve", "overhand", "--manipulators", "3")["plans"][0]
    text = encoding_text("grasp/realizability.lp").replace(
        'realizability("IV",raveling,tail,t_c,"-",100)',
        'realizability("IV",raveling,tail,t_c,"-", 20)')
    assert text != encoding_text("grasp/realizability.lp")
    table = tmp_path / "table.lp"
    table.write_text(text)
    other = _json(cli, "solve", "overhand", "--manipulators", "3",
                  "--realizability", table)["plans"][0]
    tails = [g for st in paper["steps"] for g in st["grasps"] if g["segment"].endswith(",r}")
             and st["operation"].startswith("RO_IV")]
    assert tails, paper
    assert other["N_t"] == paper["N_t"]
    assert other["steps"] != paper["steps"]
    assert not any(g["segment"] == tails[0]["segment"] and g["motion"] == tails[0]["motion"]
                   for st in other["steps"] if st["operation"].startswith("RO_IV")
                   for g in st["grasps"])


def test_an_unknown_table_is_bad_input(cli):
    r = cli("solve", "overhand", "--realizability", "nosuch.lp")
    assert r.code == 2
    assert "no such realizability table: nosuch.lp" in r.err and "Traceback" not in r.err


def test_the_bundled_measured_table_loads_and_ranks():
    """--realizability measured: the table knotasp calibrate measured (bundled) has
    every entry of the paper's, and the case study still has a plan under it."""
    measured = _facts(encoding_text("grasp/realizability_measured.lp"))
    assert measured.keys() == _facts(encoding_text("grasp/realizability.lp")).keys()
    r = knotasp.solve("overhand", manipulators=3, realizability="measured")
    assert r.plans[0].N_t == 3


def test_docs_show_the_two_tables_side_by_side():
    """docs/criteria.md's table of the paper's and the measured values is that of the
    two files."""
    from knotasp.sim.calibrate import side_by_side
    doc = (ROOT / "docs" / "criteria.md").read_text()
    assert side_by_side() in doc
    # and the fact it shows as an example is the bundled table's
    measured = encoding_text("grasp/realizability_measured.lp")
    shown = re.findall(r"^realizability\(.*$", doc.split("## Measured on the rope")[1],
                       re.M)
    assert shown and all(line in measured for line in shown), shown


@pytest.mark.slow
def test_calibrate_measures_on_the_rope_and_its_table_is_used(cli, tmp_path):
    """knotasp calibrate on one state and rope: each grasp set tried alone and with an
    anchor, on the rope; the table it writes ranks a solve."""
    pytest.importorskip("mujoco")
    out = tmp_path / "measured.lp"
    r = cli("calibrate", "--states", "1", "--seeds", "1", "--trials", "2", "--jobs", "1",
            "-o", out)
    assert r.code == 0, r.err
    text = out.read_text()
    assert re.search(r"% \d of 1 reached", text)
    assert len(_facts(text)) == len(_facts(encoding_text("grasp/realizability.lp")))
    r = cli("solve", "overhand", "--manipulators", "3", "--realizability", out)
    assert r.code == 0, r.err
    doc = _json(cli, "calibrate", "--states", "1", "--seeds", "1", "--trials", "2",
                "--jobs", "1")
    assert doc["trials"] >= 2
    assert all(e["alone"]["tried"] + e["anchored"]["tried"] > 0 for e in doc["entries"])


def test_the_api_plans_under_the_measured_table():
    r = knotasp.plan(knotasp.parse("E_l-C1+a-C1+b-E_r"), knotasp.parse("E_l-E_r"),
                     encoding=Encoding(KINDS, realizability="measured"))
    assert r.plans[0].N_t == 1 and r.plans[0].steps[0].grasps


def test_a_table_s_counts_are_read_back_and_added_to():
    """calibrate --add: the counts a written table gives in its comments are read back
    (the bundled table's too), and a run's trials are added to them; the header names
    every command that measured the table."""
    from knotasp.sim.calibrate import Calibration, Tally, table_commands, table_text
    tally, entry = _tally()
    text = table_text(tally, Calibration(), "knotasp calibrate --states 1")
    again = Tally.from_table(text)
    assert again.counts == tally.counts and again.trials == tally.trials == 8
    again.merge(tally)
    assert again.counts[entry] == [[2, 8], [6, 8]] and again.trials == 16
    both = table_text(again, Calibration(),
                      table_commands(text) + ["knotasp calibrate --first 1 --add t.lp"])
    assert table_commands(both) == ["knotasp calibrate --states 1",
                                    "knotasp calibrate --first 1 --add t.lp"]
    assert re.search(r'after,t_c,"\+", 30\)\.  % 2 of 8 reached; anchored 6 of 8', both)
    bundled = encoding_text("grasp/realizability_measured.lp")
    read = Tally.from_table(bundled)
    assert read.trials == sum(a[1] + b[1] for a, b in read.counts.values()) > 0
    assert table_commands(bundled)


def test_calibrate_s_types_and_first_choose_the_trials():
    """--types keeps the operations of those types; --first draws other states."""
    from knotasp.sim.calibrate import Calibration, jobs
    cal = Calibration(states=4, seeds=1, trials=50, types=("I",), every=True)
    chosen = [e for j in jobs(cal) for _, _, e, _ in j[2]]
    assert chosen and {e[1] for e in chosen} == {"I"}
    assert {e[3] for e in chosen} == {"before", "loop", "after"}
    states = [j[0] for j in jobs(Calibration(states=2, seeds=1))]
    later = [j[0] for j in jobs(Calibration(states=2, seeds=1, first=2))]
    assert states[1] != later[0] and later == [j[0] for j in jobs(Calibration(
        states=4, seeds=1))][2:]


@pytest.mark.parametrize("args, says", [
    (("--types", "I,V"), "--types I,V: unknown operation type 'V'; expected a comma list"),
    (("--add", "nosuch.lp"), "--add nosuch.lp: cannot read it"),
    (("--add", str(ROOT / "encodings" / "grasp" / "realizability.lp")),
     "not a table that knotasp calibrate wrote"),
])
def test_calibrate_s_bad_options_are_bad_input(cli, args, says):
    pytest.importorskip("mujoco")
    r = cli("calibrate", "--states", "1", *args)
    assert r.code == 2, r.err
    assert says in r.err and "Traceback" not in r.err
