"""A rule file's writer is told the mistakes that make an operation vanish without a
word (knotasp.rules.lint, docs/extending.md "When a rule file is wrong"): each
warning names the file and line, and --strict makes it an error."""

from __future__ import annotations

import pytest

from conftest import ROOT

GOOD = (ROOT / "encodings" / "extensions" / "pull_end_two.lp").read_text()


def _variant(tmp_path, name: str, old: str, new: str):
    assert old in GOOD
    f = tmp_path / name
    f.write_text(GOOD.replace(old, new, 1))
    return f


@pytest.mark.parametrize("name, old, new, warning", [
    ("att.lp", "at(t,1,C,_)", "att(t,1,C,_)", "att/4 is used but no rule defines it"),
    ("dell.lp", "\ndel(", "\ndell(", "dell/3 is defined but nothing uses it"),
    ("opp.lp", '\nop(t,ro_iv2(E,C,D),"IV2",raveling)', '\nopp(t,ro_iv2(E,C,D),"IV2",raveling)',
     "opp/4 is defined but nothing uses it"),
    ("op3.lp", '\nop(t,ro_iv2(E,C,D),"IV2",raveling)', '\nop(t,ro_iv2(E,C,D),"IV2")',
     "op/3: knotasp reads op/4"),
    ("part.lp", "#program step(t).", "#program base.\n#program stepp(t).",
     "is defined under #program stepp, but knotasp grounds it under #program step(t)"),
])
def test_each_mistake_is_a_warning_with_its_line_and_strict_makes_it_an_error(
        cli, tmp_path, name, old, new, warning):
    f = _variant(tmp_path, name, old, new)
    r = cli("network", "overhand", "--encoding", f, "--depth", "1")
    assert r.code == 0 and f"{f}:" in r.err and warning in r.err, r.err
    line = int(r.err.split(f"{f}:")[1].split(":")[0])
    assert line >= 1 and "Traceback" not in r.err
    r = cli("network", "overhand", "--encoding", f, "--depth", "1", "--strict")
    assert r.code == 2 and warning in r.err and "(--strict)" in r.err


def test_an_operation_that_changes_nothing_is_a_warning(cli, tmp_path):
    f = _variant(tmp_path, "dell.lp", "\ndel(", "\ndell(")
    r = cli("network", "overhand", "--encoding", f, "--depth", "1")
    shown = [ln for ln in (ROOT / "docs" / "extending.md").read_text().splitlines()
             if ln.startswith("knotasp: FILE:20: warning: dell/3")]
    assert shown and shown[0].replace("FILE", str(f)) in r.err.splitlines()
    assert "changes nothing" in r.err and "S1 -> S1" in r.out


def test_the_bundled_rule_files_have_no_warning():
    from knotasp.rules.lint import lint_files
    files = [*(ROOT / "encodings" / "extensions").glob("*.lp"),
             *(ROOT / "docs" / "examples").glob("*.lp")]
    assert len(files) >= 3
    for f in files:
        assert lint_files([f]) == [], f
