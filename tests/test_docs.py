"""Every example whose output a document shows is run, and its output compared, so
that README.md and docs/ cannot drift from the program.

* A fenced block whose first line is ``$ knotasp ...`` is a command: it is run (in the
  repository's root) and what it prints must be the lines below it, where a line
  ``...`` stands for any number of lines.
* A fenced ``python`` block is executed; a line ``expression  # value`` must give that
  value (when the comment is a Python literal).
"""

from __future__ import annotations

import ast
import re
import shlex

import pytest

from conftest import ROOT

DOCS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
_FENCE = re.compile(r"^```(\w*)\n(.*?)^```", re.S | re.M)


def _blocks(kind):
    out = []
    for doc in DOCS:
        text = doc.read_text()
        for m in _FENCE.finditer(text):
            lang, body = m.group(1), m.group(2)
            line = text[:m.start()].count("\n") + 1
            if kind == "command" and body.startswith("$ knotasp "):
                out.append(pytest.param(body, id=f"{doc.name}:{line}"))
            elif kind == "python" and lang == "python":
                out.append(pytest.param(body, id=f"{doc.name}:{line}"))
    return out


def _matches(expected: list[str], got: list[str]) -> bool:
    """``expected`` with ``...`` lines as wildcards matches ``got`` exactly."""
    if not expected:
        return not got
    if expected[0] == "...":
        return any(_matches(expected[1:], got[i:]) for i in range(len(got) + 1))
    return bool(got) and got[0] == expected[0] and _matches(expected[1:], got[1:])


@pytest.mark.parametrize("block", _blocks("command"))
def test_shown_command_output(cli, block, monkeypatch):
    monkeypatch.chdir(ROOT)
    first, *expected = block.rstrip("\n").split("\n")
    args = shlex.split(first[2:])[1:]
    r = cli(*args)
    got = [ln.rstrip() for ln in r.out.rstrip("\n").split("\n")]
    expected = [ln.rstrip() for ln in expected]
    assert _matches(expected, got), "\n".join(["expected:", *expected, "got:", *got])


@pytest.mark.parametrize("block", _blocks("python"))
def test_shown_python(block, monkeypatch):
    monkeypatch.chdir(ROOT)
    env: dict = {}
    for node in ast.parse(block).body:
        src = ast.get_source_segment(block, node)
        line = block.split("\n")[node.end_lineno - 1]
        comment = line.split("#", 1)[1].strip() if "#" in line else None
        try:
            expected = ast.literal_eval(comment) if comment else None
            check = comment is not None and isinstance(node, ast.Expr)
        except (ValueError, SyntaxError):
            check = False
        if check:
            assert eval(compile(ast.Expression(node.value), "<doc>", "eval"), env) == expected, src
        else:
            exec(compile(ast.Module([node], []), "<doc>", "exec"), env)
