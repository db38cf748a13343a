"""A teacher's set of exercises (``knotasp serve --exercises FILE``, docs/classroom.md).

The file is YAML: a list of exercises under ``exercises:``, each a knot file's task
(the keys of :mod:`knotasp.model.knotfile`: ``initial``, ``goal``, ``fixed``,
``grasped``, ``manipulators``, ``name``, ``description``) or ``task:`` naming a bundled
knot file, and two keys of its own: ``ops``, the operation kinds the student may use
(default: all), and ``hint``, a line the page shows on request::

    exercises:
      - task: overhand
        hint: the free end first
      - name: a loop and a bigon
        initial: E_l-C1+a-C1+b-C2-a-C3-a-C2-b-C3-b-E_r
        goal: E_l-E_r
        ops: raveling
        hint: which operation removes two crossings at once?

Every problem is reported with the file and line, as a knot file's are.
"""

from __future__ import annotations

import textwrap
from dataclasses import dataclass
from pathlib import Path

import yaml

from ..errors import KnotaspInputError
from ..model.knotfile import KEYS, KnotTask, load, loads
from ..rules.encoding import parse_kinds

#: the keys of an exercise beside a knot file's
OWN_KEYS = ("task", "ops", "hint")


@dataclass
class Exercise:
    """One exercise: its task, the operation kinds allowed and the hint."""

    name: str
    task: KnotTask
    ops: str = "all"
    hint: str = ""

    def to_json(self) -> dict:
        t = self.task
        return {"name": self.name, "initial": t.initial.notation(),
                "goal": t.goal.notation(), "fixed": list(t.fixed),
                "grasped": list(t.grasped), "manipulators": t.manipulators,
                "ops": self.ops, "hint": self.hint, "description": t.description}


def _error(message: str, source: str, node=None) -> KnotaspInputError:
    line = node.start_mark.line + 1 if node is not None else None
    return KnotaspInputError(message, kind="bad-exercises", source=source, line=line)


def loads_exercises(text: str, source: str = "<string>") -> list[Exercise]:
    """The exercises of a file's text."""
    try:
        root = yaml.compose(text)
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        raise KnotaspInputError(f"malformed YAML: {getattr(e, 'problem', e)}",
                                kind="bad-exercises", source=source,
                                line=mark.line + 1 if mark is not None else None) from None
    if not isinstance(root, yaml.MappingNode) or \
            [k.value for k, _ in root.value] != ["exercises"]:
        raise _error("an exercise file is a mapping with one key, exercises: a list of "
                     "exercises", source, root)
    items = root.value[0][1]
    if not isinstance(items, yaml.SequenceNode) or not items.value:
        raise _error("exercises: expected a list of exercises, at least one", source, items)
    lines = text.splitlines()
    return [_exercise(node, k, lines, source) for k, node in enumerate(items.value, 1)]


def _exercise(node, k: int, lines: list[str], source: str) -> Exercise:
    if not isinstance(node, yaml.MappingNode):
        raise _error(f"exercise {k}: expected a mapping of keys such as initial, goal, "
                     "hint", source, node)
    fields = {key.value: value for key, value in node.value}
    for key, _ in node.value:
        if key.value not in KEYS + OWN_KEYS:
            raise _error(f"exercise {k}: unknown key {key.value!r}: expected one of "
                         f"{', '.join(KEYS + OWN_KEYS)}", source, key)
    own = {}
    for key in ("ops", "hint"):
        if key in fields:
            if not isinstance(fields[key], yaml.ScalarNode) or not fields[key].value.strip():
                raise _error(f"exercise {k}: {key} is a line of text", source, fields[key])
            own[key] = fields[key].value.strip()
    if "ops" in own:
        try:
            own["ops"] = ",".join(parse_kinds(own["ops"]))
        except KnotaspInputError as e:
            raise _error(f"exercise {k}: {e.message}", source, fields["ops"]) from None
    if "task" in fields:
        others = [key for key in fields if key not in OWN_KEYS]
        if others:
            raise _error(f"exercise {k}: task names a knot file; give {others[0]} there, "
                         "not here", source, fields[others[0]])
        name = fields["task"].value if isinstance(fields["task"], yaml.ScalarNode) else ""
        try:
            task = load(name)
        except KnotaspInputError as e:
            raise _error(f"exercise {k}: task: {e.message}", source, fields["task"]) from None
    else:
        task = _task(node, k, lines, source, named="name" in fields)
    return Exercise(task.name, task, own.get("ops", "all"), own.get("hint", ""))


def _task(node, k: int, lines: list[str], source: str, named: bool) -> KnotTask:
    """The exercise's knot-file keys read as a knot file, its lines those of the
    exercise file (the item's own lines, the list's dash taken off)."""
    first, end = node.start_mark, node.end_mark
    body = lines[first.line:end.line + 1]
    if end.line < len(lines):   # the node ends where its last line ends
        body[-1] = body[-1][:end.column]
    body[0] = " " * first.column + body[0][first.column:]
    own = {"ops", "hint"}
    text = textwrap.dedent("\n".join(
        "" if any(ln.strip().startswith(f"{key}:") for key in own) else ln for ln in body))
    if not named:
        text += f"\nname: exercise {k}"
    try:
        task = loads(text, source)
    except KnotaspInputError as e:
        line = e.line + first.line if e.line is not None else first.line + 1
        raise KnotaspInputError(f"exercise {k}: {e.message}", kind=e.kind, source=source,
                                line=line, token=e.token) from None
    return task


def load_exercises(path: str | Path) -> list[Exercise]:
    """The exercises of the file ``path``."""
    p = Path(path)
    if not p.is_file():
        raise KnotaspInputError("no such exercise file", kind="missing-file", source=str(path))
    try:
        text = p.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as e:
        raise KnotaspInputError(f"cannot read the exercise file: {e}", kind="missing-file",
                                source=str(path)) from None
    return loads_exercises(text, str(path))
