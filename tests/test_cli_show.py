"""``knotasp show`` and ``knotasp knots``, and every bad-input class (exit 2)."""

import os
import subprocess
import sys

import pytest

from conftest import KNOTS

FIG2 = "E_l-C1+-C2+-C3--C4--C5+-C1+-C2+-C5+-C4--C3--E_r"


def test_show_overhand_prints_segments_and_faces(cli):
    r = cli("show", KNOTS / "overhand.yaml")
    assert r.code == 0
    for seg in ["L_{l,1a}", "L_{1a,2b}", "L_{2b,3a}", "L_{3a,1b}", "L_{1b,2a}", "L_{2a,3b}",
                "L_{3b,r}"]:
        assert seg in r.out
    assert "faces      4" in r.out
    assert "E_l in F1, E_r in F1" in r.out


def test_show_state_infers_fig2_layers(cli):
    r = cli("show", "--state", FIG2, "--format", "json")
    assert r.code == 0
    d = r.json()
    assert d["layers_inferred"] is True
    assert d["crossings"] == 5
    assert d["notation"] == "E_l-C1+a-C2+b-C3-b-C4-a-C5+a-C1+b-C2+a-C5+b-C4-b-C3-a-E_r"
    assert len(d["faces"]) == 6
    for key in ("notation", "canonical", "crossings", "segments", "faces"):
        assert key in d


def test_json_keeps_user_orientation_and_canonical_agrees(cli):
    a = cli("show", "--state", "E_l-C1+b-C2+a-C3+b-C1+a-C2+b-C3+a-E_r", "--format", "json").json()
    b = cli("show", "--state", "E_l-C5+a-C2+b-C8+a-C5+b-C2+a-C8+b-E_r", "--format", "json").json()
    assert a["notation"] == "E_l-C1+b-C2+a-C3+b-C1+a-C2+b-C3+a-E_r"
    assert a["segments"][-1] == "L_{3a,r}"
    assert a["canonical"] == b["canonical"]


def test_bundled_knot_by_name_from_any_directory(cli, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    for arg in ("overhand", "overhand.yaml"):
        r = cli("show", arg, "--format", "json")
        assert r.code == 0 and r.json()["name"] == "overhand"


def test_knots_lists_names_and_crossings(cli):
    r = cli("knots", "--format", "json")
    rows = {x["name"]: x for x in r.json()}
    assert rows["overhand"]["initial_crossings"] == 3
    assert rows["fig2"]["initial_crossings"] == 5
    assert "overhand.yaml" in cli("knots").out


# -- bad input: one test per error class --------------------------------------------------
def write(tmp_path, text, name="k.yaml"):
    p = tmp_path / name
    p.write_text(text)
    return p


BAD = {
    "malformed-yaml": ("initial: E_l-E_r\ngoal: [E_l-E_r\n", "malformed YAML", 3),
    "unknown-key": ("initial: E_l-E_r\ngoal: E_l-E_r\ncolour: red\n", "unknown key 'colour'", 3),
    "wrong-type": ("initial: E_l-E_r\ngoal: E_l-E_r\nmanipulators: three\n",
                   "'manipulators' must be a whole number", 3),
    "crossing-once": ("initial: E_l-C1+a-E_r\ngoal: E_l-E_r\n", "C1 is met once", 1),
    "crossing-thrice": ("goal: E_l-E_r\ninitial: E_l-C1+a-C1+b-C1+a-E_r\n",
                        "C1 is met three times", 2),
    "two-a-layers": ("initial: E_l-C1+a-C1+a-E_r\ngoal: E_l-E_r\n", "two 'a' layers", 1),
    "sign-mismatch": ("initial: E_l-C1+a-C1-b-E_r\ngoal: E_l-E_r\n", "has type + at one", 1),
    "bad-token": ("initial: E_l-C1+a-Q-C1+b-E_r\ngoal: E_l-E_r\n", "'Q' (column 10) is not", 1),
    "not-realizable": ("name: x\ngoal: E_l-C1+a-C2+b-C3-a-C1+b-C2+a-C3-b-E_r\ninitial: E_l-E_r\n",
                       "is not realizable", 2),
    "ambiguous": ("initial: E_l-C1+-C1+-C2+-C2+-E_r\ngoal: E_l-E_r\n", "ambiguous", 1),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_knot_file(cli, tmp_path, case):
    text, message, line = BAD[case]
    p = write(tmp_path, text)
    r = cli("show", p)
    assert r.code == 2
    assert message in r.err
    assert f"{p}:{line}:" in r.err
    assert "Traceback" not in r.err
    assert r.out == ""


def test_missing_file(cli):
    r = cli("show", "no/such/knot.yaml")
    assert r.code == 2
    assert "no such knot file" in r.err and "no/such/knot.yaml" in r.err


def test_bad_state_option_names_token(cli):
    r = cli("show", "--state", "E_l-C1+a-C2+b-E_r")
    assert r.code == 2 and "C1 is met once" in r.err and "--state" in r.err


def test_usage_errors_exit_2(cli):
    assert cli("show").code == 2
    assert cli("frobnicate").code == 2


def test_no_traceback_from_the_installed_command(tmp_path):
    p = write(tmp_path, "initial: [\n")
    env = dict(os.environ)
    r = subprocess.run([sys.executable, "-m", "knotasp", "show", str(p)], capture_output=True,
                       text=True, env=env, cwd=tmp_path)
    assert r.returncode == 2
    assert "Traceback" not in r.stderr and "malformed YAML" in r.stderr
