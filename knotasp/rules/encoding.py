"""Which ASP files make up a problem, and turning states into facts.

The built-in encodings live in ``encodings/`` (package data): ``state.lp`` (the
state at step t), ``faces.lp`` (whole faces, for crossing operations), one file per
operation in ``encodings/ops/`` named by its kind (``ravel_*``, ``arrange_*``,
``cross_*``), the grasp files of ``encodings/grasp/`` (unit motions, the
realizability table, grasp sets) and ``show.lp``.  Extra files given with ``--encoding`` are loaded
beside them: an operation they define appears in networks and plans under its own
name, with no change to Python.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

from ..errors import KnotaspInputError
from ..model.state import State
from ..resources import encoding_text, encodings_dir
from .control import add_files

KINDS = ("raveling", "arranging", "crossing")
#: the planning files, in load order (encodings/plan/)
PLAN_FILES = ("horizon.lp", "effects.lp", "goal.lp", "bound.lp", "grasps.lp", "criteria.lp",
              "show.lp")
#: the planning files for ranking over a known network (the explicit search):
#: network.lp in place of the horizon, the goal and the bound, and edges.lp for the
#: dynamic program (knotasp/search/grasp_paths.py)
NETWORK_PLAN_FILES = ("network.lp", "effects.lp", "grasps.lp", "criteria.lp", "edges.lp",
                      "show.lp")
#: the grasp files (encodings/grasp/): unit motions, the realizability table, and the
#: grasp sets of the operation chosen at a step (program part options(t))
GRASP_FILES = ("motions.lp", "realizability.lp", "options.lp")
#: the realizability tables by name (``--realizability``): the paper's, and the one
#: measured on the rope model (``knotasp calibrate``, docs/criteria.md)
REALIZABILITY = {"paper": "grasp/realizability.lp",
                 "measured": "grasp/realizability_measured.lp"}
_PREFIX = {"raveling": "ravel_", "arranging": "arrange_", "crossing": "cross_"}


def parse_kinds(text: str) -> tuple[str, ...]:
    """``"raveling,arranging"`` or ``"all"`` -> a tuple of kinds, checked."""
    parts = [p.strip() for p in text.split(",") if p.strip()]
    if parts == ["all"]:
        return KINDS
    for p in parts:
        if p not in KINDS:
            raise KnotaspInputError(f"unknown operation kind '{p}': expected a comma list of "
                                    f"{', '.join(KINDS)}, or 'all'", kind="usage", token=p)
    if not parts:
        raise KnotaspInputError("--ops needs at least one kind", kind="usage")
    return tuple(k for k in KINDS if k in parts)


@dataclass(frozen=True)
class Encoding:
    """The rule files for a set of operation kinds, plus user extensions."""

    kinds: tuple[str, ...] = ("raveling",)
    extra: tuple[str, ...] = field(default_factory=tuple)
    #: the built-in operation files to load, by name (``None``: every file of the
    #: kinds); a bounded search leaves out the files whose results it does not want
    #: (:func:`knotasp.rules.bound.ops_for`)
    ops: tuple[str, ...] | None = None
    #: the realizability table: ``"paper"``, ``"measured"`` (:data:`REALIZABILITY`),
    #: or the path of a file of ``realizability/6`` facts (``knotasp calibrate --out``)
    realizability: str = "paper"

    def op_files(self) -> tuple[str, ...]:
        """The built-in operation files loaded (names in ``encodings/ops/``)."""
        return tuple(name for name in _builtin_ops()
                     if any(name.startswith(_PREFIX[k]) for k in self.kinds)
                     and (self.ops is None or name in self.ops))

    def applies(self) -> bool:
        """Whether any operation file is loaded (else no state has a successor)."""
        return bool(self.op_files() or self.extra)

    def files(self, plan: bool = False, grasps: bool | None = None,
              window: bool = False) -> list[tuple]:
        """``(name, text, path)`` of every file to load, in order: built-in files with
        their text, extension files on disk with their ``path`` (and no text): clingo
        loads them itself, so that its messages name them.

        With ``plan``, the planning files of ``encodings/plan/`` (horizon, effects,
        goal, grasps, criteria, what to show) replace ``show.lp``; with
        ``plan="network"``, those for ranking over a known network (network.lp in
        place of horizon, goal and bound).  The grasp files
        of ``encodings/grasp/`` come with ``plan``, or when ``grasps`` says so (a
        network never needs them).  Built-in files are read once per process;
        extension files are read by clingo at every load, so that an edited file is
        seen (e.g. in a notebook).  With ``window``, ``window.lp`` replaces
        ``show.lp``: only the operations whose result lies in the crossing window of
        ``window/3`` are shown."""
        out = [("state.lp", _builtin("state.lp"), None), ("types.lp", _builtin("types.lp"), None)]
        ops = self.op_files()
        if self.extra or any(name.startswith(_PREFIX["crossing"]) for name in ops):
            out.append(("faces.lp", _builtin("faces.lp"), None))
        out.extend((f"ops/{name}", _builtin(f"ops/{name}"), None) for name in ops)
        if plan if grasps is None else grasps:
            out.extend(self._grasp_file(n) for n in GRASP_FILES)
        out.extend(self.extension_files())
        if plan:
            names = NETWORK_PLAN_FILES if plan == "network" else PLAN_FILES
            out.extend((f"plan/{n}", _builtin(f"plan/{n}"), None) for n in names)
        else:
            name = "window.lp" if window else "show.lp"
            out.append((name, _builtin(name), None))
        return out

    def extension_files(self) -> list[tuple]:
        """``(name, text, path)`` of each extension file, as :meth:`files` loads them: a
        file on disk with its ``path`` (and no text), else a bundled extension of
        ``encodings/extensions/`` by that name with its text; a name that is neither,
        or a file that is not UTF-8 text, is bad input."""
        out = []
        for name in self.extra:
            path = Path(name)
            if path.is_file():
                # read here only to report a file that is not UTF-8 text: clingo,
                # which loads it, cannot even print its message about such a file
                try:
                    path.read_text(encoding="utf-8")
                except (OSError, UnicodeDecodeError) as e:
                    raise KnotaspInputError(f"cannot read encoding file: {e}",
                                            kind="missing-file", source=name) from None
                out.append((str(path), None, path))
            elif (encodings_dir() / "extensions" / path.name).is_file():
                rel = f"extensions/{path.name}"
                out.append((rel, _builtin(rel), None))
            else:
                raise KnotaspInputError(f"no such encoding file: {name}", kind="missing-file",
                                        source=name)
        return out

    def table(self) -> str:
        """The realizability table's file name (bad input, naming it, when a table
        that is neither built in nor a file is asked for)."""
        return self._grasp_file("realizability.lp")[0]

    def _grasp_file(self, name: str) -> tuple:
        """A grasp file's ``(name, text, path)``: the realizability table chosen."""
        if name != "realizability.lp" or self.realizability == "paper":
            return (f"grasp/{name}", _builtin(f"grasp/{name}"), None)
        if self.realizability in REALIZABILITY:
            rel = REALIZABILITY[self.realizability]
            return (rel, _builtin(rel), None)
        path = Path(self.realizability)
        if not path.is_file():
            raise KnotaspInputError(f"no such realizability table: {self.realizability} "
                                    f"(expected {' or '.join(REALIZABILITY)}, or a file "
                                    "of realizability/6 facts)", kind="missing-file",
                                    source=self.realizability)
        return (str(path), None, path)

    def add_to(self, ctl, plan: bool = False, grasps: bool | None = None,
               window: bool = False) -> None:
        """Add every file to a clingo Control made by :func:`knotasp.rules.control.control`
        (each file opens its own ``#program`` parts).  An error names the file and
        line."""
        add_files(ctl, self.files(plan, grasps, window))


#: text of a built-in encoding file, read once per process
_builtin = lru_cache(maxsize=None)(encoding_text)


@lru_cache(maxsize=None)
def _builtin_ops() -> tuple[str, ...]:
    """File names in ``encodings/ops/``, sorted."""
    return tuple(sorted(p.name for p in (encodings_dir() / "ops").iterdir()
                        if p.name.endswith(".lp")))


def state_facts(t: int, state: State, out: list[str]) -> None:
    """Append the facts of ``state`` as the state at step ``t`` (see state.lp): its
    length and one ``crossing(t,C,O,U,G)`` per crossing (over at O, under at U)."""
    out.append(f"len({t},{len(state.passages)}).")
    over: dict[int, int] = {}
    under: dict[int, int] = {}
    for i, p in enumerate(state.passages, start=1):
        (over if p.layer == "a" else under)[p.crossing] = i
    if len(over) != len(under) or len(over) * 2 != len(state.passages):
        raise ValueError(f"state_facts needs a state with layers: {state.notation()}")
    signs = {p.crossing: p.sign for p in state.passages}
    out.extend(f'crossing({t},{c},{o},{under[c]},"{signs[c]}").' for c, o in over.items())


def fixed_facts(fixed) -> list[str]:
    return [f"fixed({e})." for e in fixed]
