"""A teacher's exercise file (knotasp serve --exercises, docs/classroom.md)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from knotasp.errors import KnotaspInputError
from knotasp.serve.exercises import load_exercises, loads_exercises

ROOT = Path(__file__).resolve().parent.parent


def test_the_bundled_example_loads():
    got = load_exercises(ROOT / "docs" / "examples" / "exercises.yaml")
    assert [e.name for e in got] == ["overhand", "three crossings", "fig2", "tie a loop"]
    overhand = got[0].to_json()
    assert overhand["fixed"] == ["left"] and overhand["manipulators"] == 3   # the file's
    assert overhand["ops"] == "raveling,arranging" and overhand["hint"]
    assert got[3].task.initial.n == 0 and got[3].ops == "crossing"


def test_the_docs_example_is_an_exercise_file():
    doc = (ROOT / "docs" / "classroom.md").read_text()
    block = re.search(r"```yaml\n(exercises:.*?)```", doc, re.S).group(1)
    assert len(loads_exercises(block, "docs/classroom.md")) == 2


@pytest.mark.parametrize("text, line, words", [
    ("exercises:\n  - name: x\n    initial: E_l-C1+a-E_r\n    goal: E_l-E_r\n", 3,
     "crossing C1 is met once"),
    ("exercises:\n  - name: x\n    initial: E_l-E_r\n    colour: red\n", 4,
     "unknown key 'colour'"),
    ("exercises:\n  - task: overhand\n    initial: E_l-E_r\n", 3,
     "task names a knot file; give initial there"),
    ("exercises:\n  - task: overhand\n    ops: knotting\n", 3, "unknown operation kind"),
    ("exercises:\n  - task: nosuch\n", 2, "task: no such knot file"),
    ("lessons: []\n", 1, "a mapping with one key, exercises"),
    ("exercises: []\n", 1, "at least one"),
    ("exercises:\n  - [a, b\n", 3, "malformed YAML"),
])
def test_a_wrong_exercise_file_says_where_and_what(text, line, words):
    with pytest.raises(KnotaspInputError) as e:
        loads_exercises(text, "lesson.yaml")
    assert words in e.value.message and e.value.line == line, (e.value.message, e.value.line)
    assert e.value.source == "lesson.yaml"
