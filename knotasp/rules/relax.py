"""The operation rules rewritten to say why they fire, or which precondition fails.

Rewriting is done on clingo's AST of the encodings themselves, so the reasons that
``knotasp explain --op`` gives are the rules' own, for a built-in operation and for
one added with ``--encoding`` alike.  Rules are taken from the ``step(t)`` and
``name(t)`` parts of the operation files (``ops/*.lp`` and extensions): those that
define ``op/4`` and ``label/3`` and every predicate their bodies use that such a rule
defines (``bigon/3``, ``tri_ok/4``, ``tail/3``, ...).  The state's own predicates
(``at/4``, ``next/3``, ``loop/2``, ...) are facts of the state, not rewritten.

For every such rule ``R``, ``H :- L_1, ..., L_n.``, two kinds of rules are added,
beside the rules themselves:

* the witness ``_why(R,H,V) :- L_1, ..., L_n.``: each ground instance of ``R`` that
  derives ``H``, with ``V`` the values of ``R``'s variables;
* the single-fault relaxation ``_rx(H,F)``: ``H`` would be derived if exactly one
  literal that is false were true.  ``F = fault(R,J,V)`` names the rule, its J-th
  literal and the values of the variables.  It is made by dropping ``L_J`` and
  requiring it false (``not L_J``; for ``not A``, ``A``; for a comparison, its
  negation), or by using a relaxed ``_rx(L_J,F)`` for a literal of a rewritten
  predicate (``_rxvia(H,R,J,V,F)`` records that step).  Where ``L_J`` alone binds a
  variable that the rest needs, it is kept with its other arguments widened to
  ``_``: ``at(t,1,C,_)`` dropped keeps ``at(t,_,C,_)``, "C is some crossing".
  A drop that leaves the rule unsafe is not made, nor a widened drop of a rewritten
  predicate (that one is explained from its own rules), nor any in a naming rule
  (``label/3``: how an operation is printed is no precondition of it).
"""

from __future__ import annotations

from dataclasses import dataclass

import clingo
from clingo import ast

from .control import messages_error

#: the predicates that name an operation, from which the rewriting starts
ROOTS = (("op", 4), ("label", 3))
#: the program parts whose rules are rewritten
PARTS = ("step", "name")
_NEGATE = {ast.ComparisonOperator.Equal: ast.ComparisonOperator.NotEqual,
           ast.ComparisonOperator.NotEqual: ast.ComparisonOperator.Equal,
           ast.ComparisonOperator.LessThan: ast.ComparisonOperator.GreaterEqual,
           ast.ComparisonOperator.GreaterEqual: ast.ComparisonOperator.LessThan,
           ast.ComparisonOperator.GreaterThan: ast.ComparisonOperator.LessEqual,
           ast.ComparisonOperator.LessEqual: ast.ComparisonOperator.GreaterThan}


@dataclass(frozen=True)
class RuleInfo:
    """A rewritten rule: where it is and what its variables are."""

    source: str          # the encoding file, e.g. "ops/ravel_ii.lp"
    line: int
    text: str            # the rule as clingo prints it (pools expanded)
    head: str            # its head predicate, e.g. "op/4"
    variables: tuple     # names of its variables, in the order of V in _why
    body: tuple          # the body literals as AST nodes
    #: for a rule of op/4, the functor of its operation term; for label/3, of the name
    functor: str | None = None
    #: its head literal as an AST node
    head_literal: object = None


# ---- small AST helpers ---------------------------------------------------------

def variables(node, anonymous: bool = False) -> set[str]:
    """The names of the variables in ``node`` (``_`` too, with ``anonymous``)."""
    key = (str(node), anonymous)
    if key not in _VARIABLES:
        _VARIABLES[key] = frozenset(_walk_variables(node, anonymous))
    return set(_VARIABLES[key])


#: variables() by a node's text: the rewriting asks of the same literals many times
_VARIABLES: dict = {}


def _walk_variables(node, anonymous: bool) -> set[str]:
    found: set[str] = set()

    class V(ast.Transformer):
        def visit_Variable(self, v):
            if v.name != "_" or anonymous:
                found.add(v.name)
            return v
    V()(node)
    return found


def _binding_vars(term) -> set[str]:
    """Variables a positive atom binds through ``term``: those not inside
    arithmetic."""
    t = term.ast_type
    if t == ast.ASTType.Variable:
        return set() if term.name == "_" else {term.name}
    if t in (ast.ASTType.Function, ast.ASTType.Pool):
        out: set[str] = set()
        for a in term.arguments:
            out |= _binding_vars(a)
        return out
    return set()


def atom_of(lit):
    """The function term of a plain literal (positive or negative), else None."""
    if lit.ast_type == ast.ASTType.Literal and lit.atom.ast_type == ast.ASTType.SymbolicAtom:
        sym = lit.atom.symbol
        if sym.ast_type == ast.ASTType.Function:
            return sym
    return None


def _pred(fn) -> tuple[str, int]:
    return fn.name, len(fn.arguments)


def _is_positive(lit) -> bool:
    return lit.ast_type == ast.ASTType.Literal and lit.sign == ast.Sign.NoSign


def _bound(body) -> set[str]:
    """The variables that ``body`` binds (gringo's safety, to a fixpoint: positive
    atoms bind their variables outside arithmetic; ``X = t`` binds X when t is
    bound, either way round)."""
    bound: set[str] = set()
    changed = True
    while changed:
        changed = False
        for lit in body:
            new: set[str] = set()
            fn = atom_of(lit)
            if fn is not None and _is_positive(lit):
                new = _binding_vars(fn)
            elif (lit.ast_type == ast.ASTType.Literal and lit.sign == ast.Sign.NoSign
                  and lit.atom.ast_type == ast.ASTType.Comparison
                  and len(lit.atom.guards) == 1
                  and lit.atom.guards[0].comparison == ast.ComparisonOperator.Equal):
                left, right = lit.atom.term, lit.atom.guards[0].term
                # the side that gives the value must be ground, with no "_"
                if variables(right, True) <= bound:
                    new |= _binding_vars(left)
                if variables(left, True) <= bound:
                    new |= _binding_vars(right)
            if not new <= bound:
                bound |= new
                changed = True
    return bound


def _safe(head_vars: set[str], body) -> bool:
    """Every variable bound (a comparison cannot hold ``_`` at all)."""
    need = set(head_vars)
    for b in body:
        comparison = b.ast_type == ast.ASTType.Literal and b.atom.ast_type == ast.ASTType.Comparison
        need |= variables(b, anonymous=comparison)
    return need <= _bound(body)


def _lit(loc, fn, sign=ast.Sign.NoSign):
    return ast.Literal(loc, sign, ast.SymbolicAtom(fn))


def _fun(loc, name, args):
    return ast.Function(loc, name, args, 0)


def _tuple(loc, names):
    return ast.Function(loc, "", [ast.Variable(loc, n) for n in names], 0)


def _widened(fn, keep: set[str]):
    """``fn`` with every argument that holds none of ``keep`` made ``_`` (the step
    parameter ``t`` stays)."""
    loc = fn.location
    args = []
    for a in fn.arguments:
        if (variables(a) & keep) or _is_step(a):
            args.append(a)
        else:
            args.append(ast.Variable(loc, "_"))
    return _fun(loc, fn.name, args)


def _negated(lit):
    """The literal that is true when ``lit`` is false, or None."""
    fn = atom_of(lit)
    if fn is not None:
        return _lit(lit.location, fn, ast.Sign.Negation if _is_positive(lit) else ast.Sign.NoSign) \
            if lit.sign != ast.Sign.DoubleNegation else None
    if lit.ast_type == ast.ASTType.Literal and lit.atom.ast_type == ast.ASTType.Comparison \
            and len(lit.atom.guards) == 1 and lit.sign == ast.Sign.NoSign:
        g = lit.atom.guards[0]
        neg = ast.Guard(_NEGATE[g.comparison], g.term)
        return ast.Literal(lit.location, ast.Sign.NoSign, ast.Comparison(lit.atom.term, [neg]))
    return None


# ---- the rewriting ------------------------------------------------------------------

#: the prefix of the names given to ``_`` (no encoding's own variable starts so)
_ANON = "_Anon__"


def _named_anonymous(rule):
    """``rule`` with each ``_`` of a positive body literal named (``_Anon__1``, ...), so
    that a witness gives its value too; ``_`` elsewhere (under ``not``) stays."""
    k = [0]

    class N(ast.Transformer):
        def visit_Variable(self, v):
            if v.name != "_":
                return v
            k[0] += 1
            return ast.Variable(v.location, f"{_ANON}{k[0]}")
    body = [N()(b) if atom_of(b) is not None and _is_positive(b) else b for b in rule.body]
    return rule.update(body=body)


def unnamed(lit):
    """``lit`` with the names ``_named_anonymous`` gave made ``_`` again."""
    class U(ast.Transformer):
        def visit_Variable(self, v):
            return ast.Variable(v.location, "_") if v.name.startswith(_ANON) else v
    return U()(lit)


def _text(rule) -> str:
    """The rule as its file has it (``_`` unnamed), pools expanded."""
    return str(rule.update(body=[unnamed(b) for b in rule.body]))


def _parse(files) -> list:
    """``(name, text)`` pairs -> ``(name, part, rule)`` for every plain rule, pools
    expanded and anonymous variables of positive literals named."""
    out = []
    for name, text in files:
        part = ["base"]

        def take(node, name=name, part=part):
            if node.ast_type == ast.ASTType.Program:
                part[0] = node.name
            elif node.ast_type == ast.ASTType.Rule:
                for r in node.unpool():
                    out.append((name, part[0], _named_anonymous(r)))
        messages: list[str] = []
        try:
            ast.parse_string(text, take, logger=lambda code, msg: messages.append(msg),
                             message_limit=10)
        except RuntimeError:
            raise messages_error(messages, name, "cannot parse") from None
    return out


def _rewritten(rules) -> list:
    """The rules to rewrite: heads in the closure of ROOTS over positive bodies."""
    defining = {}
    for name, part, r in rules:
        if part not in PARTS or r.head.ast_type != ast.ASTType.Literal:
            continue
        fn = atom_of(r.head)
        if fn is not None and _is_positive(r.head):
            defining.setdefault(_pred(fn), []).append((name, part, r))
    want, todo = set(), [p for p in ROOTS if p in defining]
    while todo:
        p = todo.pop()
        if p in want:
            continue
        want.add(p)
        for _, _, r in defining[p]:
            for lit in r.body:
                fn = atom_of(lit)
                if fn is not None and _is_positive(lit) and _pred(fn) in defining:
                    todo.append(_pred(fn))
    return [x for p in sorted(want) for x in defining[p]], want


def _drop(rest, lit, want, domain: bool = False):
    """What replaces ``lit`` when it is the false literal, beside ``rest``: its
    negation, after a widened copy that binds what only ``lit`` bound; None where no
    such drop is made.  With ``domain``, a rewritten predicate that alone binds some
    variables is dropped too, each of them ranging over ``_dom/2`` (the numbers of
    the walk's positions, segments and crossings): "no segments K1, K2, K3 make
    tri_ok(t,K1,K2,K3) true"."""
    lit = unnamed(lit)   # its own "_" again: "no such passage", not "not this layer"
    fn = atom_of(lit)
    neg = _negated(lit)
    if neg is None:
        return None
    if fn is not None and _is_positive(lit):
        need = variables(lit) - _bound(rest)
        if need and _pred(fn) in want and domain and fn.arguments and _is_step(fn.arguments[0]):
            loc = lit.location
            return [*(_lit(loc, _fun(loc, "_dom", [fn.arguments[0], ast.Variable(loc, v)]))
                      for v in sorted(need) if not v.startswith("_")), neg]
        if need and _pred(fn) in want:
            return None   # a rewritten predicate is explained from its own rules
        if need:
            wide = _widened(fn, need)
            if str(wide) == str(fn):   # nothing to widen: L_j cannot be false
                return None
            return [_lit(lit.location, wide), neg]
    return [neg]


def _named_values(loc, names):
    """The term ``(("K1",K1),("K2",K2),...)``: a rule's variables and their values."""
    return ast.Function(loc, "", [ast.Function(loc, "", [ast.SymbolicTerm(loc, clingo.String(n)),
                                                         ast.Variable(loc, n)], 0)
                                  for n in names], 0)


def _witness(rid: int, name: str, r) -> tuple:
    """Rule ``r`` (the ``rid``-th, from file ``name``): its witness rule
    ``_why(R,H,V) :- body.`` and its :class:`RuleInfo`."""
    loc = r.location
    head = atom_of(r.head)
    names_r = tuple(sorted(variables(r)))
    why = ast.Rule(loc, _lit(loc, _fun(loc, "_why", [ast.SymbolicTerm(loc, clingo.Number(rid)),
                                                   head, _tuple(loc, names_r)])),
                   list(r.body))
    arg = {"op": 1, "label": 2}.get(head.name)
    term = head.arguments[arg] if arg is not None and len(head.arguments) > arg else None
    functor = term.name if term is not None and term.ast_type == ast.ASTType.Function else None
    info = RuleInfo(source=name, line=loc.begin.line, text=_text(r), functor=functor,
                    head=f"{head.name}/{len(head.arguments)}", head_literal=r.head,
                    variables=names_r, body=tuple(r.body))
    return why, info


def rewrite(files, faults: int = 1, domain: bool = False) -> tuple[list, list[RuleInfo]]:
    """The witness and relaxation rules for the operation files ``files``
    (``(name, text)`` pairs), as ``(part, [AST rules])`` to add, and the
    :class:`RuleInfo` of each rule, indexed by R.  With ``faults=2``, the
    relaxations by two false literals (``faults(F1,F2)``, F1 < F2) are made too.
    With ``domain``, a precondition that alone binds variables may be the false one,
    the variables ranging over the walk's numbers (see :func:`_drop`), in naming rules
    too: how an operation named by its crossings fails when no segments of the state
    give it that name (AO_III(C1,C2,C3) with no triangle at C1, C2, C3)."""
    rules, want = _rewritten(_parse(files))
    out: dict[str, list] = {}
    if domain:
        ast.parse_string("#program step(t). _dom(t,0..M+1) :- len(t,M).",
                         lambda node: out.setdefault("step", []).append(node)
                         if node.ast_type == ast.ASTType.Rule else None)
    infos = []
    for rid, (name, part, r) in enumerate(rules):
        loc = r.location
        head = atom_of(r.head)
        why, info = _witness(rid, name, r)
        names_r = info.variables
        body = list(r.body)
        add = out.setdefault(part, []).append
        rnum = ast.SymbolicTerm(loc, clingo.Number(rid))
        head_vars = variables(head)

        def num(n):
            return ast.SymbolicTerm(loc, clingo.Number(n))

        def fault(j, lits):
            bound = _bound(lits)
            return _fun(loc, "fault", [rnum, num(j),
                                       _named_values(loc, [v for v in names_r if v in bound])])

        def relaxed(fn, var):
            return _lit(loc, _fun(loc, "_rx", [fn, ast.Variable(loc, var)]))

        def relaxed1(fn, k):
            """``_rx(fn, fault(R_k,J_k,V_k))``: relaxed by one fault; and that fault."""
            f = _fun(loc, "fault", [ast.Variable(loc, f"{x}{k}__") for x in "RJV"])
            return _lit(loc, _fun(loc, "_rx", [fn, f])), f

        def derive(term, lits, extra=()):
            if _safe(head_vars, lits + list(extra)):
                add(ast.Rule(loc, _lit(loc, _fun(loc, "_rx", [head, term])), lits + list(extra)))

        def ordered(a, b):
            """``faults(a,b)`` for a < b and ``faults(b,a)`` otherwise: two rules."""
            lt = ast.ComparisonOperator.LessThan
            return [(_fun(loc, "faults", [a, b]), [ast.Literal(loc, ast.Sign.NoSign,
                                                               ast.Comparison(a, [ast.Guard(lt, b)]))]),
                    (_fun(loc, "faults", [b, a]), [ast.Literal(loc, ast.Sign.NoSign,
                                                               ast.Comparison(b, [ast.Guard(lt, a)]))])]

        viable = [j for j, lit in enumerate(body)
                  if atom_of(lit) is not None and _is_positive(lit) and _pred(atom_of(lit)) in want]
        add(why)
        for j, lit in enumerate(body):
            rest = body[:j] + body[j + 1:]
            if j in viable:
                # relaxed through a rewritten predicate (any number of faults below)
                via = rest + [relaxed(atom_of(lit), "F__")]
                f = ast.Variable(loc, "F__")
                add(ast.Rule(loc, _lit(loc, _fun(loc, "_rx", [head, f])), via))
                add(ast.Rule(loc, _lit(loc, _fun(loc, "_rxvia", [head, rnum, num(j),
                                                 _tuple(loc, names_r), f])), via))
            # a naming rule (label/3) is no precondition: it is only relaxed through op/4,
            # or, with domain, by any of its literals (the parts it names not joined)
            dropped = (_drop(rest, lit, want, domain)
                       if head.name != "label" or domain else None)
            if dropped is not None:
                derive(fault(j, rest + dropped), rest + dropped)
            if faults == 1 or (head.name == "label" and not domain):
                continue
            for k in range(j + 1, len(body)):
                rest2 = [b for i, b in enumerate(body) if i not in (j, k)]
                other = body[k]
                d_k = _drop(rest2, other, want, domain)
                # j and k both false
                if dropped is not None and d_k is not None:
                    d_j = _drop(rest2 + d_k, lit, want, domain)
                    if d_j is not None:
                        lits = rest2 + d_k + d_j
                        for term, cond in ordered(fault(j, lits), fault(k, lits)):
                            derive(term, lits, cond)
                # one false, the other relaxed by one fault of its own
                for false_i, lit_i, via_i in ((j, lit, k), (k, other, j)):
                    if via_i not in viable:
                        continue
                    d_i = _drop(rest2, lit_i, want, domain)
                    if d_i is None:
                        continue
                    rx, g = relaxed1(atom_of(body[via_i]), 1)
                    lits = rest2 + d_i + [rx]
                    for term, cond in ordered(fault(false_i, lits), g):
                        derive(term, lits, cond)
                # both relaxed, by one fault each
                if j in viable and k in viable:
                    rx1, a_ = relaxed1(atom_of(lit), 1)
                    rx2, b_ = relaxed1(atom_of(other), 2)
                    for term, cond in ordered(a_, b_):
                        derive(term, rest2 + [rx1, rx2], cond)
        infos.append(info)
    return list(out.items()), infos


def ground_literal(lit, values: dict, step: int | None = None) -> str:
    """``lit`` with its variables replaced by ``values`` (clingo Symbols) and its
    ground arithmetic worked out, as text: ``at(t,P+1,C,_)`` -> ``at(t,7,1,_)``;
    with ``step``, the parameter ``t`` is replaced by that number too."""
    class S(ast.Transformer):
        def visit_Variable(self, v):
            if v.name in values:
                return ast.SymbolicTerm(v.location, values[v.name])
            return v

        def visit_SymbolicTerm(self, term):
            if step is not None and _is_step(term):
                return ast.SymbolicTerm(term.location, clingo.Number(step))
            return term

        def _evaluate(self, node):
            node = node.update(**self.visit_children(node))
            if not variables(node, anonymous=True) and "t" not in _constants(node):
                try:
                    return ast.SymbolicTerm(node.location, clingo.parse_term(str(node)))
                except RuntimeError:
                    pass
            return node
        visit_BinaryOperation = visit_UnaryOperation = _evaluate
    return str(S()(lit))


def _is_step(term) -> bool:
    """``term`` is the program parameter ``t``."""
    if term.ast_type == ast.ASTType.SymbolicTerm:
        sym = term.symbol
        return sym.type == clingo.SymbolType.Function and sym.name == "t" and not sym.arguments
    return term.ast_type == ast.ASTType.Function and term.name == "t" and not term.arguments


def _constants(node) -> set[str]:
    found: set[str] = set()

    class C(ast.Transformer):
        def visit_SymbolicTerm(self, term):
            if _is_step(term):
                found.add("t")
            return term
    C()(node)
    return found


def witnesses(files, parts=("step", "name", "region")) -> tuple[list, list[RuleInfo]]:
    """The witness rule ``_why(R,H,V)`` of every plain rule of ``parts`` in ``files``
    (``(name, text)`` pairs), as ``(part, [AST rules])``, and the rules' RuleInfo:
    every ground instance clingo makes of them whose body holds."""
    out: dict[str, list] = {}
    infos = []
    for name, part, r in _parse(files):
        head = atom_of(r.head) if r.head.ast_type == ast.ASTType.Literal else None
        if part not in parts or head is None:
            continue
        why, info = _witness(len(infos), name, r)
        out.setdefault(part, []).append(why)
        infos.append(info)
    return list(out.items()), infos
