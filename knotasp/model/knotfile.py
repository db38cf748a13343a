"""Knot files (YAML): a manipulation task on one rope.

Keys (all optional but ``initial`` and ``goal``)::

    name: overhand                  # a short name
    description: free text
    source: where the diagram comes from
    knot: 3_1                       # knot type of the closure (Rolfsen), for tests
    initial: E_l-C1+a-C2+b-C3+a-C1+b-C2+a-C3+b-E_r
    goal: E_l-E_r
    via: [ ... ]                    # intermediate states, in order
    fixed: [left]                   # ends held by a fixture: left / right
    grasped: [right]                # ends or segment names held at the start
    manipulators: 3                 # available manipulators (N_m limit)

Every problem is reported as a :class:`KnotaspInputError` with the file and line.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from .. import limits
from ..errors import KnotaspInputError, reading
from .notation import parse_state
from .planarity import infer_layers
from .state import State
from .task import Task

KEYS = ("name", "description", "source", "knot", "initial", "goal", "via", "fixed",
        "grasped", "manipulators")
ENDS = ("left", "right")
_SEGMENT = re.compile(r"L_\{(l|\d+[ab]),(r|\d+[ab])\}")


@dataclass
class KnotTask:
    """A parsed, validated knot file."""

    name: str
    initial: State
    goal: State
    description: str = ""
    source: str = ""
    knot: str | None = None
    via: list[State] = field(default_factory=list)
    fixed: list[str] = field(default_factory=list)
    grasped: list[str] = field(default_factory=list)
    manipulators: int | None = None
    path: str | None = None
    #: a goal by knot type (``goal: {knot: 3_1 left}``): its name, and every opening
    #: of the knot's table diagram (``goal`` is the first of them)
    goal_knot: str | None = None
    goals: list[State] = field(default_factory=list)
    #: what the file states that does not hold, e.g. a ``knot:`` that the initial
    #: state's closure is not (the CLI prints these as warnings)
    warnings: list[str] = field(default_factory=list)

    @property
    def task(self) -> Task:
        """What a search is given: the states and what holds the rope (the goal is
        the alternatives of :attr:`goals` when the file names a knot type)."""
        return Task(self.initial, tuple(self.goals) or self.goal, self.via, self.fixed,
                    self.grasped)


def _err(msg, kind, source, node=None, token=None):
    line = node.start_mark.line + 1 if node is not None else None
    return KnotaspInputError(msg, kind=kind, source=source, line=line, token=token)


def _scalar_str(node, key, source) -> str:
    """A text value, exactly as written: ``knot: 5_2`` is the text "5_2" (YAML alone
    would read it as the number 52)."""
    if isinstance(node, yaml.ScalarNode) and node.tag in ("tag:yaml.org,2002:str",
                                                          "tag:yaml.org,2002:int"):
        return str(node.value)
    if isinstance(node, yaml.ScalarNode):
        raise _err(f"'{key}' must be text, and YAML reads {node.value!r} as another type: "
                   f"quote it, as in {key}: \"{node.value}\"", "wrong-type", source, node)
    raise _err(f"'{key}' must be text", "wrong-type", source, node)


def _goal_knot(node, source) -> str | None:
    """The knot name of ``goal: {knot: NAME}`` (or of ``goal: unknot``), else None."""
    if isinstance(node, yaml.ScalarNode) and node.value.strip() == "unknot":
        return "unknot"
    if isinstance(node, yaml.MappingNode):
        fields = {k.value if isinstance(k, yaml.ScalarNode) else str(k.value): v
                  for k, v in node.value}
        if set(fields) == {"knot"}:
            return _scalar_str(fields["knot"], "knot", source)
    return None


def _state(node, key, source) -> State:
    line = node.start_mark.line + 1
    if key == "goal" and _goal_knot(node, source) is not None:
        from .knot_names import openings
        try:
            return openings(_goal_knot(node, source))[0]
        except KnotaspInputError as e:
            raise KnotaspInputError(e.message, kind=e.kind, source=source, line=line,
                                    token=e.token) from None
    if isinstance(node, yaml.MappingNode):  # {format: pd, code: "X[...]", cut: K}
        from .formats import FORMATS, from_code
        fields = {k.value: v for k, v in node.value}
        unknown = set(fields) - {"format", "code", "cut"}
        if unknown or "format" not in fields or "code" not in fields:
            raise _err(f"'{key}' as a code is {{format: FORMAT, code: CODE}} (and "
                       f"optionally cut: K), with FORMAT one of {', '.join(FORMATS)}",
                       "wrong-type", source, node)
        fmt = _scalar_str(fields["format"], "format", source)
        cut = None
        if "cut" in fields:
            try:
                cut = int(fields["cut"].value)
            except (TypeError, ValueError):
                raise _err("'cut' must be a number", "wrong-type", source,
                           fields["cut"]) from None
        try:
            return from_code(_scalar_str(fields["code"], "code", source), fmt, cut)
        except KnotaspInputError as e:
            raise KnotaspInputError(f"'{key}': {e.message}", kind=e.kind, source=source,
                                    line=fields["code"].start_mark.line + 1,
                                    token=e.token) from None
    if not isinstance(node, yaml.ScalarNode) or node.tag != "tag:yaml.org,2002:str":
        raise _err(f"'{key}' must be a state in notation, such as 'E_l-C1+a-C1+b-E_r', "
                   "or a code {format: pd, code: ...}", "wrong-type", source, node)
    s = parse_state(node.value, source=source, line=line)
    return infer_layers(s, source=source, line=line)


def _str_list(node, key, source) -> list[tuple[str, yaml.Node]]:
    if isinstance(node, yaml.ScalarNode) and node.tag == "tag:yaml.org,2002:str":
        return [(node.value, node)]
    if not isinstance(node, yaml.SequenceNode):
        raise _err(f"'{key}' must be a list", "wrong-type", source, node)
    out = []
    for item in node.value:
        if not isinstance(item, yaml.ScalarNode) or item.tag != "tag:yaml.org,2002:str":
            raise _err(f"'{key}' must be a list of strings", "wrong-type", source, item)
        out.append((item.value, item))
    return out


def loads(text: str, source: str = "<string>") -> KnotTask:
    """Parse and validate the text of a knot file."""
    if not isinstance(text, str):
        raise KnotaspInputError(f"a knot file's text is a string, not {type(text).__name__}",
                                kind="wrong-type", source=source)
    return _loads(text, source)


@reading("the knot file", "malformed-yaml", source_arg=1)
def _loads(text: str, source: str) -> KnotTask:
    try:
        root = yaml.compose(text)
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        line = mark.line + 1 if mark is not None else None
        problem = getattr(e, "problem", None) or str(e)
        text_line = text.splitlines()[mark.line] if mark is not None and \
            mark.line < len(text.splitlines()) else ""
        if "L_{" in text_line:
            # inside [...] YAML reads "{" as the start of a mapping
            problem += ("; a segment name such as L_{1a,1b} must be quoted in YAML: "
                        "grasped: ['L_{1a,1b}']")
        raise KnotaspInputError(f"malformed YAML: {problem}", kind="malformed-yaml",
                                source=source, line=line) from None
    if root is None:
        raise KnotaspInputError("the knot file is empty: expected a mapping with at least "
                                "'initial' and 'goal'", kind="missing-key", source=source)
    if not isinstance(root, yaml.MappingNode):
        raise _err("a knot file is a mapping of keys (name, initial, goal, ...)", "wrong-type",
                   source, root)
    nodes: dict[str, yaml.Node] = {}
    for knode, vnode in root.value:
        key = knode.value if isinstance(knode, yaml.ScalarNode) else str(knode)
        if key not in KEYS:
            raise _err(f"unknown key '{key}': expected one of {', '.join(KEYS)}",
                       "unknown-key", source, knode, token=key)
        if key in nodes:
            raise _err(f"key '{key}' is given twice", "duplicate-key", source, knode, token=key)
        nodes[key] = vnode
    for key in ("initial", "goal"):
        if key not in nodes:
            raise KnotaspInputError(f"missing key '{key}': a knot file gives the initial and "
                                    f"the goal state", kind="missing-key", source=source)
    task = KnotTask(name=Path(source).stem if source != "<string>" else "knot",
                    initial=_state(nodes["initial"], "initial", source),
                    goal=_state(nodes["goal"], "goal", source), path=source)
    for key in ("name", "description", "source", "knot"):
        if key in nodes and not (isinstance(nodes[key], yaml.ScalarNode)
                                 and nodes[key].tag == "tag:yaml.org,2002:null"):
            setattr(task, key, _scalar_str(nodes[key], key, source))
    if task.knot is not None:  # one vocabulary of knot names (docs/formats.md)
        from .knot_names import parse_knot
        try:
            parse_knot(task.knot)
        except KnotaspInputError as e:
            raise KnotaspInputError(f"'knot': {e.message}", kind=e.kind, source=source,
                                    line=nodes["knot"].start_mark.line + 1,
                                    token=e.token) from None
    if "via" in nodes:
        if not isinstance(nodes["via"], yaml.SequenceNode):
            raise _err("'via' must be a list of states", "wrong-type", source, nodes["via"])
        task.via = [_state(n, "via", source) for n in nodes["via"].value]
    if "fixed" in nodes:
        for value, n in _str_list(nodes["fixed"], "fixed", source):
            if value not in ENDS:
                raise _err(f"'fixed' lists ends: expected 'left' or 'right', not '{value}'",
                           "bad-value", source, n, token=value)
            if value not in task.fixed:
                task.fixed.append(value)
    if "grasped" in nodes:
        names = set(task.initial.segments())
        for value, n in _str_list(nodes["grasped"], "grasped", source):
            if value not in ENDS and value not in names:
                hint = (f"a segment of the initial state ({', '.join(sorted(names))})"
                        if _SEGMENT.fullmatch(value) else "'left', 'right' or a segment name")
                raise _err(f"'grasped' entry '{value}' is not an end or a segment of the "
                           f"initial state: expected {hint}", "bad-value", source, n, token=value)
            if value in task.fixed or (value in names and _at_fixed_end(task, value)):
                raise _err(f"'grasped' entry '{value}' is held by the fixture ('fixed' lists "
                           f"that end): a manipulator cannot grasp it", "bad-value", source,
                           n, token=value)
            task.grasped.append(value)
    if "manipulators" in nodes:
        n = nodes["manipulators"]
        if not isinstance(n, yaml.ScalarNode) or n.tag != "tag:yaml.org,2002:int" \
                or not n.value.isdigit() or int(n.value) > limits.MAX_MANIPULATORS:
            raise _err(f"'manipulators' must be a whole number, written in digits, from 0 to "
                       f"{limits.MAX_MANIPULATORS}", "wrong-type", source, n)
        task.manipulators = int(n.value)
    name = _goal_knot(nodes["goal"], source)
    if name is not None:
        from .knot_names import openings
        task.goal_knot, task.goals = name, openings(name)
    if task.knot:
        task.warnings.extend(_check_knot(task))
    return task


#: the most crossings of a state whose claimed knot is checked when the file is loaded
CHECK_KNOT = 12


def _check_knot(task: KnotTask) -> list[str]:
    """A warning when the initial state's closure is not the file's ``knot:``."""
    from .closure import closing_path
    from .knot_names import identify, same_knot
    s = task.initial
    if s.n + len(closing_path(s)) > CHECK_KNOT:
        return []  # too large to check at every load
    found = identify(s)
    if same_knot(task.knot, found):
        return []
    named = found.knot or (" or ".join(found.candidates) if found.candidates
                           else "a knot not in the table")
    return [f"{task.path or task.name}: the file says knot: {task.knot}, but the initial "
            f"state's closure is {named} (knotasp identify)"]


def _at_fixed_end(task: KnotTask, segment: str) -> bool:
    """Is ``segment`` the initial state's segment at a fixed end?"""
    names = task.initial.segments()
    return ((segment == names[0] and "left" in task.fixed)
            or (segment == names[-1] and "right" in task.fixed))


def load(path: str | Path) -> KnotTask:
    """Read a knot file: a path, or the name of a bundled knot (``overhand``)."""
    from ..resources import resolve_knot_file

    source, text = resolve_knot_file(str(path))
    return loads(text, source=source)
