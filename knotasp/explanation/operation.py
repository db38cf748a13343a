"""Whether an operation applies to a state, and why, from the encodings' own rules.

``knotasp explain --op "RO_II(C4,C5)"`` grounds the state with the operation files
and the rewritten rules of :mod:`knotasp.rules.relax`, then reads back:

* when an operation of that name applies (the same list of operations as a network
  or a plan uses), each ground rule that derives it, its variables' values and its
  body, and one level down the rules behind each body atom that an operation file
  defines (``bigon/3`` behind ``RO_II``);
* when none does, every single precondition whose failure keeps an operation of that
  name from applying: the rule, the literal that is false, and the rules through
  which it would have led to the operation.  A name that not even one relaxed
  precondition would give is reported with the operations of its type that do apply.

Each literal is shown with the documentation comment of its predicate, taken from
the encodings (every predicate is documented where it is introduced).

:func:`ground_instances` lists, from the same witness rules, every ground instance of
the operation files' rules for a state (``knotasp ground``).
"""

from __future__ import annotations

import re

import clingo
from clingo import ast

from ..errors import KnotaspInputError
from ..model.opname import label_key, op_key
from ..model.state import State
from ..rules.control import check_includes, control, ground
from ..rules.encoding import KINDS, Encoding, fixed_facts, state_facts
from ..rules.relax import (
    atom_of,
    ground_literal,
    rewrite,
    unnamed,
    variables,
    witnesses,
)
from ..rules.successors import successors

_NAME = re.compile(r"^\s*([A-Za-z][A-Za-z0-9_]*)\s*(?:\((.*)\))?\s*$")
_BASE_FILES = ("state.lp", "types.lp", "faces.lp", "show.lp")
#: how deep "because" goes below an operation's own rule
DEPTH = 2
#: reasons printed as text (JSON gives all)
SHOWN = 4


def parse_name(text: str) -> tuple[str, tuple[str, ...]]:
    """``"RO_II(C4,C5)"`` -> ``("ro_ii", ("4", "5"))``: the functor as the encoding
    writes it and the arguments, a crossing ``Ci`` as its number."""
    op_key(text)  # one set of spellings for every command (knotasp/model/opname.py)
    m = _NAME.match(text)
    if not m:
        raise KnotaspInputError(f"cannot read the operation '{text}': expected a name such as "
                                "RO_II(C4,C5) or RO_I(C1)", kind="usage", token=text)
    args = tuple(a.strip() for a in m.group(2).split(",")) if m.group(2) else ()
    out = []
    for a in args:
        if not a:
            raise KnotaspInputError(f"cannot read the operation '{text}': an empty argument",
                                    kind="usage", token=text)
        out.append(a[1:] if re.fullmatch(r"[Cc]\d+", a, re.ASCII) else a)
    return m.group(1).lower(), tuple(out)


def _matches(sym: clingo.Symbol, want: tuple[str, tuple[str, ...]]) -> bool:
    """A label or term ``sym`` could be printed as the requested name (a new crossing,
    ``new(I)``, matches any number)."""
    functor, args = want
    if sym.type != clingo.SymbolType.Function or sym.name != functor \
            or len(sym.arguments) != len(args):
        return False
    for a, w in zip(sym.arguments, args):
        if a.type == clingo.SymbolType.Function and a.name == "new":
            if not w.isdigit():
                return False
        elif str(a).strip('"').lower() != w.lower():
            return False
    return True


def predicate_docs(texts) -> dict[tuple[str, int], str]:
    """The documentation comment of each predicate, ``(name, arity)`` -> text, from the
    comments of the encoding files: ``% bigon(t,K1,K2): segments ...`` (running on
    over the comment lines below, to the end of its first sentence), or a table row
    ``%   len(t,M)        the walk has ...`` (running on over lines indented more)."""
    # "name(args): text", "a(args) / b(args): text", or in a table "name(args)   text"
    head = re.compile(r"((?:\b\w+(?:\([^()]*\))?\s*/\s*)?\b(\w+)\(([^()]*)\))"
                      r"(?:\s*:\s+|(\s{2,})(?=[a-zA-Z]))")
    docs: dict[tuple[str, int], str] = {}
    for text in texts:
        lines = [ln.strip()[1:] if ln.strip().startswith("%") else None
                 for ln in text.splitlines()]
        for i, line in enumerate(lines):
            if line is None:
                continue
            indent = len(line) - len(line.lstrip())
            marks = list(head.finditer(line))
            for k, m in enumerate(marks):
                end = marks[k + 1].start() if k + 1 < len(marks) else len(line)
                parts = [line[m.end():end].strip()]
                table = m.group(4) is not None
                for nxt in lines[i + 1:] if k + 1 == len(marks) else ():
                    if nxt is None or not nxt.strip() or nxt.strip().startswith("--"):
                        break
                    nind = len(nxt) - len(nxt.lstrip())
                    starts = head.match(nxt.strip())
                    if (table and nind <= indent) or (not table and starts):
                        break
                    parts.append(nxt.strip())
                    if not table and re.search(r"\.(\s|$)", nxt):
                        break
                body = re.split(r"(?<=\.)\s", " ".join(parts))[0].rstrip(".;, ")
                arity = len([a for a in m.group(3).split(",") if a.strip()])
                entry = f"{m.group(1)}: {body}"
                docs.setdefault((m.group(2), arity), entry)
                alias = re.match(r"\b(\w+)(?:\([^()]*\))?\s*/", m.group(1))
                if alias:
                    docs.setdefault((alias.group(1), arity), entry)
    return docs


def _op_files(encoding: Encoding) -> tuple[list, list]:
    files = encoding.files()
    texts, ops = [], []
    for name, text, path in files:
        if text is None:
            check_includes(path)  # as clingo's load does (knotasp.rules.control)
            text = path.read_text(encoding="utf-8")
        texts.append(text)
        if name not in _BASE_FILES:
            ops.append((name, text))
    return ops, texts


def file_headers(encoding: Encoding | None = None) -> dict[str, str]:
    """Each operation file's opening comment (what it defines, as every rule file
    says at its top), by the file's name as rules name it, the ``%`` marks taken off."""
    ops, _ = _op_files(encoding or Encoding(KINDS))
    out = {}
    for name, text in ops:
        lines = []
        for line in text.splitlines():
            if not line.startswith("%"):
                break
            lines.append(line[1:].removeprefix(" ").rstrip())
        out[name] = "\n".join(lines).strip()
    return out


def ground_instances(state: State, encoding: Encoding | None = None, fixed=(),
                     files=None) -> list[tuple]:
    """The ground program of the operation files for ``state`` (as step 0): for each
    rule, ``(RuleInfo, [ground rule text, ...])``, every instance whose body holds, in
    the order of the files.  ``files`` keeps the operation files whose name ends so
    (e.g. ``["ravel_ii.lp"]``); an unknown one is bad input."""
    from .. import limits
    if state.n > limits.GROUND_CROSSINGS:
        raise KnotaspInputError(f"ground prints the ground rules of states of at most "
                                f"{limits.GROUND_CROSSINGS} crossings, not {state.n}",
                                kind="too-large")
    encoding = encoding or Encoding(KINDS)
    ops, _ = _op_files(encoding)
    if files:
        def named(n, f):   # "ravel_ii.lp" names "ops/ravel_ii.lp"
            return n == f or n.endswith("/" + f)
        keep = [(n, t) for n, t in ops if any(named(n, f) for f in files)]
        missing = [f for f in files if not any(named(n, f) for n, _ in ops)]
        if missing:
            raise KnotaspInputError(f"--op-file {missing[0]}: not an operation file of the rules "
                                    f"loaded; they are {', '.join(n for n, _ in ops)}",
                                    kind="usage", token=missing[0])
        ops = keep
    parts, infos = witnesses(ops)
    atoms = _atoms(state, encoding, fixed, parts, ("state", "step", "name", "region"))
    found: dict[int, list[str]] = {}
    for s in atoms.get("_why", []):
        rid = s.arguments[0].number
        info = infos[rid]
        vals = _values(info.variables, s.arguments[2])
        head = ground_literal(info.head_literal, vals, step=0)
        body = "; ".join(ground_literal(b, vals, step=0) for b in info.body)
        found.setdefault(rid, []).append(f"{head} :- {body}." if body else f"{head}.")
    return [(info, sorted(found.get(i, []))) for i, info in enumerate(infos)]


def _atoms(state: State, encoding: Encoding, fixed, parts,
           ground_parts=("state", "step", "name")) -> dict:
    """Ground and solve the state with the rewritten rules: every atom, by predicate."""
    ctl = control()
    encoding.add_to(ctl)
    with ast.ProgramBuilder(ctl) as b:
        loc = ast.Location(ast.Position("<relax>", 1, 1), ast.Position("<relax>", 1, 1))
        for part, rules in parts:
            b.add(ast.Program(loc, part, [ast.Id(loc, "t")]))
            for r in rules:
                b.add(r)
    facts: list[str] = []
    state_facts(0, state, facts)
    facts.extend(fixed_facts(fixed))
    ctl.add("base", [], "\n".join(facts))
    ground(ctl, [("base", [])] + [(p, [clingo.Number(0)]) for p in ground_parts])
    out: dict = {}
    with ctl.solve(yield_=True) as h:
        for m in h:
            for s in m.symbols(atoms=True):
                out.setdefault(s.name, []).append(s)
            break
    return out


def explain_op(state: State, name: str, encoding: Encoding | None = None,
               fixed=()) -> dict:
    """Whether the operation printed ``name`` applies to ``state``, with the reasons
    (see the module's doc).  ``encoding`` defaults to every built-in kind."""
    encoding = encoding or Encoding(KINDS)
    want = parse_name(name)
    ops, texts = _op_files(encoding)
    parts, infos = rewrite(ops)
    docs = predicate_docs(texts)
    labelled = {i.functor for i in infos if i.head == "label/3" and i.functor}
    known = labelled | {i.functor for i in infos if i.head == "op/4" and i.functor}
    if want[0] not in known:
        kinds = ",".join(encoding.kinds)
        raise KnotaspInputError(
            f"no operation named {want[0].upper()} in the rules loaded (--ops {kinds}"
            + (", --encoding " + ", ".join(encoding.extra) if encoding.extra else "")
            + f"): they define {', '.join(sorted(k.upper() for k in known))}",
            kind="usage", token=name)
    atoms = _atoms(state, encoding, fixed, parts)
    why: dict = {}
    for s in atoms.get("_why", []):
        why.setdefault(s.arguments[1], []).append((s.arguments[0].number, s.arguments[2]))
    key = op_key(name)
    every = successors([state], encoding, fixed)[0]
    moves = [m for m in every if label_key(m.name) == key]
    shown = moves[0].name if moves else key
    out = {"operation": shown, "state": state.notation(), "applies": bool(moves)}
    if moves:
        terms = {m.term: m for m in moves}
        reasons = []
        for s in atoms.get("op", []):
            if s.arguments[0].number == 0 and str(s.arguments[1]) in terms:
                for rid, values in why.get(s, []):
                    reasons.append({"operation": str(s.arguments[1]),
                                    "type": s.arguments[2].string,
                                    "kind": str(s.arguments[3]),
                                    **_instance(infos, rid, values, why, docs, DEPTH)})
        out["reasons"] = reasons
        return out
    functor = want[0]
    out["same_type"] = sorted({m.name for m in every if m.name.lower().startswith(functor + "(")
                               or m.name.lower() == functor})
    if out["same_type"] and any(i.functor == functor and i.head == "label/3"
                                and "new(" in str(i.head_literal) for i in infos):
        # the name numbers a new crossing as in the result: a relaxed operation would
        # match it whatever that number is, so its failures would not tell this one
        out["reasons"] = []
        out["note"] = (f"{functor.upper()} is named by the number of its new crossing in "
                       "the result; none of those that apply gives it that number")
        return out
    reasons = _failures(atoms, infos, docs, want, labelled)
    # the files that define the operation, for the larger groundings below
    mine = {i.source for i in infos if i.functor == functor}
    own = [(n, t) for n, t in ops if n in mine]
    if not reasons:
        # no single failing precondition: look for two (a second, larger grounding)
        parts2, infos2 = rewrite(own, faults=2)
        reasons = _failures(_atoms(state, encoding, fixed, parts2), infos2, docs, want,
                            labelled)
    if not reasons:
        # named by crossings that no part of the state joins as the rules need: a
        # precondition that binds the parts is taken false, the parts ranging over the
        # walk's numbers (relax.rewrite, domain)
        for faults in (1, 2):
            parts3, infos3 = rewrite(own, faults=faults, domain=True)
            atoms3 = _atoms(state, encoding, fixed, parts3)
            reasons = _grouped(_failures(atoms3, infos3, docs, want, labelled), infos3,
                               atoms3, docs)
            if reasons:
                break
    out["reasons"] = reasons
    _segment_names(out, state)
    return out


def _segment_names(out: dict, state: State) -> None:
    """Beside each value of a segment variable (K1, K2, ...), the segment's name in
    the state, ``L_{1a,2b}``: the explanation speaks of the state's own parts."""
    m = len(state.passages)

    def names(vals: dict) -> dict:
        return {k: state.segment_name(int(v)) for k, v in vals.items()
                if re.fullmatch(r"K\d+", k) and v.lstrip("-").isdigit() and 0 <= int(v) <= m}
    for r in out.get("reasons", []):
        for f in r.get("fails", []):
            f["segments"] = names(f["with"])
        for c in r.get("through", []):
            c["segments"] = names(c["with"])


def _grouped(reasons, infos, atoms, docs) -> list[dict]:
    """The reasons of a relaxation over the walk's numbers, one per failing literal
    and values of the variables the rest of the rule binds (the others: any value),
    each with why that literal fails one level down: the first precondition of its
    rules that no atom of the state meets."""
    out, seen = [], set()
    for r in reasons:
        if len(r["fails"]) != 1:
            key = tuple((f["_rule_id"], f["_literal"]) for f in r["fails"])
            if key not in seen:  # two faults: one entry per pair of literals
                seen.add(key)
                out.append(r)
            continue
        f = r["fails"][0]
        rid, j = f["_rule_id"], f["_literal"]
        info = infos[rid]
        lit = info.body[j]
        # the literal's variables that no other precondition binds: in the relaxation
        # they ran over every number, so any value is as good (the head's operation
        # term holds them too, but the name printed does not)
        others = set().union(*(variables(b) for i, b in enumerate(info.body) if i != j))
        free = sorted(v for v in variables(lit) - others if not v.startswith("_"))
        kept = {k: v for k, v in f["with"].items() if k not in free}
        key = (rid, j, tuple(sorted(kept.items())))
        if key in seen:
            continue
        seen.add(key)
        f = {**f, "with": kept, "any": free}
        f["literal"] = ground_literal(lit, {k: clingo.parse_term(v) for k, v in kept.items()})
        below = _first_unmet(atom_of(lit), kept, infos, atoms, docs)
        if below:
            f["because"] = below
        out.append({**r, "fails": [f]})
    return out


def _first_unmet(fn, vals: dict, infos, atoms, docs) -> dict | None:
    """Of the rules that define the predicate of ``fn`` (with ``vals`` bound), the
    first positive body literal that no atom of the state matches."""
    if fn is None:
        return None
    pred = f"{fn.name}/{len(fn.arguments)}"
    want = [vals.get(a.name) if a.ast_type == ast.ASTType.Variable else None
            for a in fn.arguments]
    for info in infos:
        if info.head != pred:
            continue
        head = atom_of(info.head_literal)
        bind = {}
        for a, w in zip(head.arguments, want):
            if a.ast_type == ast.ASTType.Variable and w is not None:
                bind[a.name] = w
        for k, lit in enumerate(info.body):
            b = atom_of(lit)
            if b is None or lit.sign != ast.Sign.NoSign:
                continue
            pattern = [bind.get(a.name) if a.ast_type == ast.ASTType.Variable else None
                       for a in b.arguments]
            if not any(s.name == b.name and len(s.arguments) == len(pattern) and all(
                    p is None or str(x) == p for x, p in zip(s.arguments, pattern))
                    for s in atoms.get(b.name, [])):
                d = _literal(info, k, {n: clingo.parse_term(v) for n, v in bind.items()},
                             docs, unnamed(lit))
                d.update({"rule": f"{info.source}:{info.line}", "text": info.text,
                          "with": bind})
                return d
    return None


def _values(names, values: clingo.Symbol) -> dict:
    """A rule's variable names and the tuple of their values -> a dict."""
    return dict(zip(names, values.arguments))


def _named(values: clingo.Symbol) -> dict:
    """``(("K1",4),("K2",8))`` -> ``{"K1": 4, "K2": 8}`` (Symbols)."""
    return {p.arguments[0].string: p.arguments[1] for p in values.arguments}


def _literal(info, j: int, vals: dict, docs, lit=None) -> dict:
    lit = info.body[j] if lit is None else lit
    d = {"literal": ground_literal(lit, vals)}
    fn = atom_of(lit)
    if fn is not None:
        doc = docs.get((fn.name, len(fn.arguments)))
        if doc:
            d["doc"] = doc
    return d


def _instance(infos, rid: int, values, why, docs, depth: int) -> dict:
    """One ground rule instance that fires: the rule, its values, its body, and below
    each body atom of a rewritten predicate the rule that derives it."""
    info = infos[rid]
    vals = _values(info.variables, values)
    body = []
    for j, lit in enumerate(info.body):
        d = _literal(info, j, vals, docs)
        fn = atom_of(lit)
        if depth > 0 and fn is not None and lit.sign == ast.Sign.NoSign \
                and not (variables(lit) - set(vals)) and "_" not in d["literal"]:
            atom = clingo.parse_term(ground_literal(lit, vals, step=0))
            below = why.get(atom, [])
            if below:
                d["because"] = _instance(infos, below[0][0], below[0][1], why, docs, depth - 1)
        body.append(d)
    return {"rule": f"{info.source}:{info.line}", "text": info.text,
            "derives": ground_literal(info.head_literal, vals),
            "with": {k: str(v) for k, v in vals.items()}, "body": body}


def _failures(atoms, infos, docs, want, labelled) -> list[dict]:
    """Each set of failing preconditions (one, or two) that keeps an operation named
    ``want`` from applying."""
    via: dict = {}
    for s in atoms.get("_rxvia", []):
        h, r, j, v, f = s.arguments
        via.setdefault((h, f), []).append((r.number, j.number, v))
    out, seen = [], set()
    by_label = want[0] in labelled
    for s in atoms.get("_rx", []):
        h, f = s.arguments
        if not ((h.name == "label" and by_label and _matches(h.arguments[2], want))
                or (h.name == "op" and not by_label and _matches(h.arguments[1], want))):
            continue
        fails = [_fault(x, infos, docs) for x in (f.arguments if f.name == "faults" else [f])]
        key = tuple((x["rule"], x["literal"]) for x in fails)   # one entry per literal(s)
        if key in seen:
            continue
        seen.add(key)
        out.append({"fails": fails, "through": _chain(h, f, via, infos)})
    # the plain reasons first: a fact that holds and stands in the way (fixed(left)),
    # before an atom that is false for values the state does not have (len(t,1))
    out.sort(key=lambda r: (not all("holds" in x for x in r["fails"]), len(r["fails"]),
                            len(r["through"]),
                            [(x["rule"], x["literal"]) for x in r["fails"]]))
    return out


def _fault(f: clingo.Symbol, infos, docs) -> dict:
    """``fault(R,J,V)``: the literal J of rule R, false with the values V."""
    rid, j, values = f.arguments[0].number, f.arguments[1].number, f.arguments[2]
    info = infos[rid]
    vals = _named(values)
    lit = info.body[j]
    d = _literal(info, j, vals, docs, unnamed(lit))
    if lit.ast_type == ast.ASTType.Literal and lit.sign == ast.Sign.Negation:
        d["holds"] = d["literal"].removeprefix("not ").strip()
    d.update({"rule": f"{info.source}:{info.line}", "text": info.text,
              "with": {k: str(v) for k, v in vals.items()}, "_rule_id": rid, "_literal": j})
    return d


def _chain(top, fault, via, infos) -> list[dict]:
    """The rules from ``top`` down to the one whose literal fails."""
    chain, atom = [], top
    for _ in range(16):
        steps = via.get((atom, fault))
        if not steps:
            break
        rid, j, values = steps[0]
        info = infos[rid]
        vals = _values(info.variables, values)
        chain.append({"rule": f"{info.source}:{info.line}", "text": info.text,
                      "with": {k: str(v) for k, v in vals.items()}})
        atom = clingo.parse_term(ground_literal(info.body[j], vals, step=0))
    return chain


def explain_op_text(d: dict) -> str:
    """The text ``knotasp explain --op`` prints."""
    if d["applies"]:
        lines = [f"{d['operation']} applies to {d['state']}"]
        for r in d["reasons"][:SHOWN]:
            lines.append(f"  as {r['operation']}, type {r['type']}, {r['kind']}")
            lines.extend(_rule_lines(r, 2))
        if len(d["reasons"]) > SHOWN:
            lines.append(f"  and {len(d['reasons']) - SHOWN} more ways (--format json "
                         "lists them all)")
        return "\n".join(lines)
    lines = [f"{d['operation']} does not apply to {d['state']}"]
    if not d["reasons"]:
        lines.append("  " + d.get("note", "no rule gives an operation of that name, even "
                                          "with one or two preconditions made true"))
        same = d.get("same_type") or []
        lines.append("  of its type, these apply: " + (", ".join(same) if same else "none"))
        return "\n".join(lines)
    lines.append("  it would apply if one of these held:")
    for r in d["reasons"][:SHOWN]:
        for k, f in enumerate(r["fails"]):
            what = f"{f['holds']} holds" if "holds" in f else f"{f['literal']} is false"
            if f.get("any"):
                what += " for every " + ", ".join(f["any"])
            lead = "  - " if k == 0 else "    and "
            lines.append(lead + what + (f"    {f['doc']}" if f.get("doc") else ""))
            lines.append(f"      in {f['rule']}  {f['text']}")
            if _with(f["with"]):
                lines.append("        with " + _with(f["with"], f.get("segments")))
            b = f.get("because")
            if b:
                lines.append(f"      because no {b['literal']} holds"
                             + (f"    {b['doc']}" if b.get("doc") else ""))
                lines.append(f"        in {b['rule']}  {b['text']}")
        for c in r["through"][::-1]:
            if c["text"].startswith("label("):   # the naming rule: no precondition
                continue
            lines.append(f"      for {c['rule']}  {c['text']}")
            if _with(c["with"]):
                lines.append("        with " + _with(c["with"], c.get("segments")))
    if len(d["reasons"]) > SHOWN:
        lines.append(f"  and {len(d['reasons']) - SHOWN} more (--format json lists them all)")
    return "\n".join(lines)


def _with(vals: dict, segments: dict | None = None) -> str:
    """The values of a rule's own variables (not those named for ``_``), a segment's
    with its name in the state."""
    segments = segments or {}
    return ", ".join(f"{k} = {v}" + (f" ({segments[k]})" if k in segments else "")
                     for k, v in vals.items() if not k.startswith("_"))


def _rule_lines(r: dict, indent: int) -> list[str]:
    pad = " " * indent
    lines = [f"{pad}by {r['rule']}  {r['text']}"]
    lines.append(f"{pad}  with {_with(r['with'])}, every literal holds:" if _with(r["with"])
                 else f"{pad}  every literal holds:")
    for b in r["body"]:
        lines.append(f"{pad}    {b['literal']}" + (f"    {b['doc']}" if b.get("doc") else ""))
        if "because" in b:
            lines.extend(_rule_lines(b["because"], indent + 6))
    return lines
