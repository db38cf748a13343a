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


def blocks(text: str, kind: str, name: str = "") -> list[tuple[str, int]]:
    """The ``kind`` ("command" or "python") blocks of a document, with their lines."""
    out = []
    for m in _FENCE.finditer(text):
        lang, body = m.group(1), m.group(2)
        line = text[:m.start()].count("\n") + 1
        if kind == "command" and body.startswith("$ knotasp "):
            out.append((body, line))
        elif kind == "python" and lang == "python":
            out.append((body, line))
    return out


def _blocks(kind):
    return [pytest.param(body, id=f"{doc.name}:{line}")
            for doc in DOCS for body, line in blocks(doc.read_text(), kind)]


def _matches(expected: list[str], got: list[str]) -> bool:
    """``expected`` with ``...`` lines as wildcards matches ``got`` exactly."""
    if not expected:
        return not got
    if expected[0] == "...":
        return any(_matches(expected[1:], got[i:]) for i in range(len(got) + 1))
    return bool(got) and got[0] == expected[0] and _matches(expected[1:], got[1:])


def command_mismatch(cli, block: str) -> str | None:
    """Run a shown command; None when it prints what the block shows, else both."""
    first, *expected = block.rstrip("\n").split("\n")
    args = shlex.split(first[2:])[1:]
    r = cli(*args)
    got = [ln.rstrip() for ln in r.out.rstrip("\n").split("\n")]
    expected = [ln.rstrip() for ln in expected]
    if _matches(expected, got):
        return None
    return "\n".join(["expected:", *expected, "got:", *got])


def python_mismatch(block: str) -> str | None:
    """Run a shown Python block; None when every ``expression  # value`` gives its
    value, else the first that does not."""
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
            value = eval(compile(ast.Expression(node.value), "<doc>", "eval"), env)
            if value != expected:
                return f"{src}\nexpected: {expected!r}\ngot: {value!r}"
        else:
            exec(compile(ast.Module([node], []), "<doc>", "exec"), env)
    return None


@pytest.mark.parametrize("block", _blocks("command"))
def test_shown_command_output(cli, block, monkeypatch):
    monkeypatch.chdir(ROOT)
    problem = command_mismatch(cli, block)
    assert problem is None, problem


@pytest.mark.parametrize("block", _blocks("python"))
def test_shown_python(block, monkeypatch):
    monkeypatch.chdir(ROOT)
    problem = python_mismatch(block)
    assert problem is None, problem


def _failing(text: str, cli) -> list[int]:
    """The lines of the blocks of a document whose shown output is not what runs."""
    return sorted([line for body, line in blocks(text, "command") if command_mismatch(cli, body)]
                  + [line for body, line in blocks(text, "python") if python_mismatch(body)])


@pytest.mark.parametrize("shown, broken", [
    ("N_t = 1 (optimal: no plan has fewer", "N_t = 2 (optimal: no plan has fewer"),
    ("(14, 32)", "(14, 31)"),
    ("  S1 -> S3  raveling  RO_I2(C1,C2)\n", "  S1 -> S3  raveling  RO_I(C1)\n")])
@pytest.mark.slow
def test_breaking_one_shown_output_of_the_tutorial_fails_its_test(cli, monkeypatch, shown,
                                                                   broken):
    """The tutorial as written passes; with one shown output changed, exactly the block
    that shows it fails."""
    monkeypatch.chdir(ROOT)
    text = (ROOT / "docs" / "tutorial.md").read_text()
    assert text.count(shown) == 1
    assert _failing(text, cli) == []
    changed = text.replace(shown, broken)
    (line,) = _failing(changed, cli)
    start = changed.rfind("```", 0, changed.index(broken))
    assert line == changed[:start].count("\n") + 1
