"""What an extension file's operations show, checked against the documented schema.

The built-in operations are proven, by the tests, to give only well-formed edits and
real ropes (tests/test_operations_properties.py); an operation loaded with
``--encoding`` is not, so every atom it shows and every state it produces is checked
here, and a fault is bad input that names the rule's file and line, the operation
and the state it came from.  The schema is docs/extending.md's, section 2:

* ``op(t,O,Type,Kind)``: Type a string, Kind ``raveling``, ``arranging`` or
  ``crossing``;
* ``del(t,O,C)``: C a crossing of the state; ``swap(t,O,K)``: 1 <= K < M;
* ``ins(t,O,K,R,X,L)``: 0 <= K <= M, R a number, X a term ``new(I)``, L ``a`` or
  ``b``, and ``new_sign(t,O,X,G)`` with G ``"+"`` or ``"-"`` for every such X;
* ``label(t,O,N)``: N a constant or a function term (printed as the operation);
* ``region(t,O,R,K)``: R a constant, 0 <= K <= M;

and the result must be a state (each crossing met twice, with one type, one ``a``
and one ``b``) whose rotation system is planar (:func:`knotasp.model.planarity.
is_realizable`, networkx's planarity test).
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import clingo

from ..errors import KnotaspInputError

#: the atoms an operation shows, by name: their arity
SCHEMA = {"op": 4, "del": 3, "swap": 3, "ins": 6, "new_sign": 4, "label": 3, "region": 4}
KINDS = ("raveling", "arranging", "crossing")
N, F, S = clingo.SymbolType.Number, clingo.SymbolType.Function, clingo.SymbolType.String


class ExtensionFault(Exception):
    """One atom or result that breaks the schema: the predicate whose rule is at
    fault and what is wrong."""

    def __init__(self, predicate: str, message: str):
        super().__init__(message)
        self.predicate, self.message = predicate, message


def _const(sym) -> bool:
    return sym.type == F and not sym.arguments


def check_atom(sym: clingo.Symbol, length: int, crossings: set[int]) -> None:
    """Raise :class:`ExtensionFault` if the shown atom ``sym`` (of a state with
    ``length`` passages and these crossing numbers) breaks the schema."""
    name, args = sym.name, sym.arguments
    if name not in SCHEMA:
        return
    if len(args) != SCHEMA[name] or args[0].type != N:
        return  # another predicate of that name: not an operation's
    a = args[2:]
    sym = f"{name}(t,{','.join(str(x) for x in args[1:])})"  # as the rule writes it
    if name == "op":
        if a[0].type != S:
            raise ExtensionFault(name, f"{sym}: the type must be a string, such as \"IV2\"")
        if not (_const(a[1]) and a[1].name in KINDS):
            raise ExtensionFault(name, f"{sym}: the kind must be raveling, arranging or "
                                       "crossing")
    elif name == "del":
        if a[0].type != N or a[0].number not in crossings:
            raise ExtensionFault(name, f"{sym}: deletes no crossing of the state (its "
                                       f"crossings are {_span(crossings)})")
    elif name == "swap":
        if a[0].type != N or not 1 <= a[0].number < length:
            raise ExtensionFault(name, f"{sym}: swaps positions K and K+1 of the walk, so K "
                                       f"must be 1 to {length - 1}")
    elif name == "ins":
        k, r, x, layer = a
        if k.type != N or not 0 <= k.number <= length:
            raise ExtensionFault(name, f"{sym}: inserts into segment K, so K must be 0 to "
                                       f"{length}")
        if r.type != N:
            raise ExtensionFault(name, f"{sym}: the rank R must be a number")
        if not (x.type == F and x.name == "new" and len(x.arguments) == 1):
            raise ExtensionFault(name, f"{sym}: the new crossing must be a term new(I)")
        if not (_const(layer) and layer.name in ("a", "b")):
            raise ExtensionFault(name, f"{sym}: the layer must be a or b")
    elif name == "new_sign":
        if a[1].type != S or a[1].string not in ("+", "-"):
            raise ExtensionFault(name, f"{sym}: the type must be \"+\" or \"-\"")
    elif name == "label":
        if a[0].type != F or not a[0].name:
            raise ExtensionFault(name, f"{sym}: the name must be a term such as "
                                       "ro_iv2(3,5)")
    elif name == "region":
        if not _const(a[0]):
            raise ExtensionFault(name, f"{sym}: the role must be a constant")
        if a[1].type != N or not 0 <= a[1].number <= length:
            raise ExtensionFault(name, f"{sym}: segment K must be 0 to {length}")


def _span(crossings: set[int]) -> str:
    return f"C1 to C{max(crossings)}" if crossings else "none"


def check_result(walk) -> str | None:
    """What is wrong with the result of an edit (``(crossing, sign, layer)``
    triples), or ``None``: each crossing met twice with one type, one ``a`` and one
    ``b``.  (That each new crossing has a ``new_sign`` is checked before the edit is
    applied, which needs it.)"""
    seen: dict = {}
    for c, g, layer in walk:
        seen.setdefault(c, []).append((g, layer))
    for c, ps in seen.items():
        if len(ps) != 2:
            return f"a crossing is met {len(ps)} time{'s' if len(ps) != 1 else ''}"
        if ps[0][0] != ps[1][0]:
            return "a crossing has two types"
        if {ps[0][1], ps[1][1]} != {"a", "b"}:
            return f"a crossing has two '{ps[0][1]}' layers"
    return None


def rules(name: str, text: str | None, path) -> tuple:
    """``(predicate, functor, line)`` of every rule of an encoding file (``text``, or
    read from ``path``) whose head is an atom of :data:`SCHEMA`; ``functor`` is the
    name of its operation term, if it has one."""
    if text is None:
        try:
            text = Path(path or name).read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError):
            return ()
    return _rules(text)


@lru_cache(maxsize=64)
def _rules(source: str) -> tuple:
    from clingo import ast
    out = []

    def visit(node):
        if node.ast_type != ast.ASTType.Rule:
            return
        head = node.head
        if head.ast_type != ast.ASTType.Literal:
            return
        atom = head.atom
        if atom.ast_type != ast.ASTType.SymbolicAtom:
            return
        fn = atom.symbol
        if fn.ast_type != ast.ASTType.Function or SCHEMA.get(fn.name) != len(fn.arguments):
            return
        term = fn.arguments[1]
        functor = term.name if term.ast_type == ast.ASTType.Function else None
        out.append((fn.name, functor, node.location.begin.line))

    try:
        ast.parse_string(source, visit, logger=lambda *_: None)
    except RuntimeError:
        return ()
    return tuple(out)


def locate(files, predicate: str, functor: str | None) -> tuple[str | None, int | None]:
    """The file and line of the extension rule that derives ``predicate`` atoms for
    operations named ``functor`` (else any such rule, else the first file)."""
    found = []
    for name, text, path in files:
        for pred, fun, line in rules(name, text, path):
            if pred == predicate:
                found.append((fun == functor, name, line))
    if found:
        _, name, line = max(found, key=lambda f: f[0])  # a rule of that functor first
        return name, line
    return (files[0][0], None) if files else (None, None)


def fault_error(files, fault: ExtensionFault, functor: str | None, operation: str,
                state: str) -> KnotaspInputError:
    """The error for a fault of the operation ``operation`` on ``state``."""
    source, line = locate(files, fault.predicate, functor)
    return KnotaspInputError(f"the operation {operation} on {state}: {fault.message}",
                             kind="bad-extension", source=source, line=line)
