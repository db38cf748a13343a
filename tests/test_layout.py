"""The package's layout stays true (docs/architecture.md): each stage package imports
only from the floors below it, and no module imports, even lazily inside a function,
a module that imports it back.  The imports are read from the source (ast), so a
new arrow up fails here before it can make a circle."""

from __future__ import annotations

import ast
from pathlib import Path

import networkx as nx
import pytest

PACKAGE = Path(__file__).resolve().parent.parent / "knotasp"

#: the floors, lowest first, as docs/architecture.md draws them; a module of a floor may
#: import its own floor's modules and any floor below
FLOORS = [
    {"errors", "limits", "words", "output", "resources", "lifetime"},   # the ground floor
    {"model"}, {"drawing"}, {"rules"}, {"manipulation"}, {"sim"}, {"search"}, {"check"},
    {"explanation"}, {"cli"}, {"serve"},
    {"__init__", "__main__", "launch"},                      # the API and the program
]

#: the one documented way up (knotasp/model/state.py): notebook and code conveniences
#: of a State call this hook, which imports the module doing the work when first used
HOOK = "_upstairs"
HOOK_TARGETS = {("knotasp.model.formats", "from_code"), ("knotasp.model.formats", "to_code"),
                ("knotasp.drawing.picture", "svg")}


def _module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _modules() -> dict[str, Path]:
    return {_module_name(p): p for p in PACKAGE.rglob("*.py")}


def _resolve(importer: str, is_package: bool, node: ast.ImportFrom) -> list[str]:
    """The modules an ``import from`` names: its module, and each imported name that is
    itself a module (``from . import limits``)."""
    if node.level:
        base = importer.split(".")
        if not is_package:
            base = base[:-1]
        base = base[:len(base) - (node.level - 1)]
        target = ".".join(base + ([node.module] if node.module else []))
    else:
        target = node.module or ""
    named = [f"{target}.{a.name}" for a in node.names]
    return named + [target] if node.module else named  # not the package of "from . import"


def imports() -> dict[str, set[str]]:
    """Every knotasp module and the knotasp modules it imports, anywhere in its code."""
    modules = _modules()
    out: dict[str, set[str]] = {}
    for name, path in modules.items():
        tree = ast.parse(path.read_text(encoding="utf-8"))
        found: set[str] = set()
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom):
                found.update(_resolve(name, path.name == "__init__.py", node))
            elif isinstance(node, ast.Import):
                found.update(a.name for a in node.names)
            elif (isinstance(node, ast.Call) and getattr(node.func, "attr", None) == "import_module"
                  and node.args and isinstance(node.args[0], ast.Constant)):
                found.add(node.args[0].value)
        out[name] = {m for m in found if m in modules and m != name}
    return out


def floor(module: str) -> int:
    parts = module.split(".")
    key = parts[1] if len(parts) > 1 else "__init__"
    return next(i for i, f in enumerate(FLOORS) if key in f)


def test_every_module_is_on_a_floor():
    for m in _modules():
        floor(m)  # StopIteration: a package docs/architecture.md does not place


def test_no_arrow_goes_up():
    up = sorted(f"{a} -> {b}" for a, targets in imports().items() for b in targets
                if floor(b) > floor(a))
    assert not up, "imports from a higher floor:\n" + "\n".join(up)


def test_no_import_circle():
    g = nx.DiGraph([(a, b) for a, targets in imports().items() for b in targets])
    cycles = list(nx.simple_cycles(g))
    assert not cycles, "import circles:\n" + "\n".join(" -> ".join(c) for c in cycles)


def test_the_one_way_up_is_the_documented_hook():
    """Only knotasp/model/state.py calls the hook, for the documented targets only."""
    calls = []
    for name, path in _modules().items():
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Call) and getattr(node.func, "id", None) == HOOK:
                calls.append((name, tuple(a.value for a in node.args)))
    assert {m for m, _ in calls} == {"knotasp.model.state"}
    assert {args for _, args in calls} == HOOK_TARGETS


def test_the_check_sees_an_arrow_up(tmp_path, monkeypatch):
    """The test itself can fail: a model module that imports the planner is caught."""
    fake = tmp_path / "knotasp"
    for p in PACKAGE.rglob("*.py"):
        q = fake / p.relative_to(PACKAGE)
        q.parent.mkdir(parents=True, exist_ok=True)
        q.write_text(p.read_text(encoding="utf-8"), encoding="utf-8")
    (fake / "model" / "notation.py").write_text(
        (fake / "model" / "notation.py").read_text(encoding="utf-8")
        + "\n\ndef _late():\n    from ..search.planner import plan\n", encoding="utf-8")
    monkeypatch.setitem(globals(), "PACKAGE", fake)
    with pytest.raises(AssertionError, match="knotasp.model.notation -> knotasp.search.planner"):
        test_no_arrow_goes_up()
    with pytest.raises(AssertionError, match="import circles"):
        test_no_import_circle()


def test_command_functions_are_short():
    """The command line is one module per command group, each function short enough to
    read at once: none is longer than 60 lines."""
    long = []
    for path in (PACKAGE / "cli").glob("*.py"):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                n = node.end_lineno - node.lineno + 1
                if n > 60:
                    long.append(f"{path.name}:{node.lineno} {node.name} ({n} lines)")
    assert not long, long


def test_every_package_is_installed():
    """pyproject.toml lists every subpackage, so that a wheel holds the whole program."""
    import tomllib
    conf = tomllib.loads((PACKAGE.parent / "pyproject.toml").read_text(encoding="utf-8"))
    listed = set(conf["tool"]["setuptools"]["packages"])
    folders = {_module_name(p.parent / "__init__.py") for p in PACKAGE.rglob("__init__.py")}
    assert folders <= listed, sorted(folders - listed)
