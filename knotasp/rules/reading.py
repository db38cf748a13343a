"""Reading clingo's answers in bulk, as text: a model's shown atoms, or the ground
atoms of one predicate.

A large network's model or ground program holds hundreds of thousands of atoms.
Through clingo's Python wrapper each costs a Symbol object and several calls into
clingo's library, each with buffers of its own (``str(symbol)`` alone two calls and
two buffers), most of the time spent reading.  Here clingo's symbol values are read
as they are stored and written into one shared buffer, so each atom costs one call
for its text (and, for a ground atom, three to step to it and ask whether it is a
fact).  Where clingo's build does not offer its C functions, or an atom's text does
not fit the buffer, the wrapper is used; both give the same text.
"""

from __future__ import annotations

import clingo

try:  # clingo's C library, as its Python wrapper calls it
    from clingo._internal import _ffi, _lib
    _TO_STRING = _lib.clingo_symbol_to_string
except (ImportError, AttributeError):  # another clingo build: the wrapper alone
    _ffi = _lib = _TO_STRING = None

#: the room for one symbol's text; a longer one is asked for through clingo's wrapper
TEXT_ROOM = 1 << 12


def model_text(symbols) -> str:
    """The text of ``symbols`` (a model's ``symbols()``), one a line: the same as
    ``"\\n".join(map(str, symbols))``."""
    reps = getattr(symbols, "_p_symbols", None)
    if _TO_STRING is None or reps is None:
        return "\n".join(map(str, symbols))
    buf = _ffi.new("char[]", TEXT_ROOM)
    to_string, text = _TO_STRING, _ffi.string
    # to_string is False where the text does not fit (it is then cut short)
    return b"\n".join([text(buf) if to_string(rep, buf, TEXT_ROOM)
                       else str(clingo.Symbol(rep)).encode() for rep in reps]).decode()


def atom_texts(ctl: clingo.Control, name: str, arity: int) -> tuple[list[str], str | None]:
    """The text of every ground atom ``name/arity`` of ``ctl``, in clingo's order, and
    the text of the first that is not a fact (``None`` if every one is): the same as
    ``[str(a.symbol) for a in ctl.symbolic_atoms.by_signature(name, arity)]``."""
    if _TO_STRING is None:
        return atom_texts_by_wrapper(ctl, name, arity)
    rep = ctl.symbolic_atoms._rep
    sig = _ffi.new("clingo_signature_t*")
    it = _ffi.new("clingo_symbolic_atom_iterator_t*")
    valid, fact, sym = _ffi.new("bool*"), _ffi.new("bool*"), _ffi.new("clingo_symbol_t*")
    buf = _ffi.new("char[]", TEXT_ROOM)
    ok = (_lib.clingo_signature_create(name.encode(), arity, True, sig)
          and _lib.clingo_symbolic_atoms_begin(rep, sig, it))
    is_valid, step, symbol = (_lib.clingo_symbolic_atoms_is_valid,
                              _lib.clingo_symbolic_atoms_next, _lib.clingo_symbolic_atoms_symbol)
    is_fact, to_string, text = _lib.clingo_symbolic_atoms_is_fact, _TO_STRING, _ffi.string
    out, loose = [], None
    while ok and is_valid(rep, it[0], valid) and valid[0]:
        if not (symbol(rep, it[0], sym) and is_fact(rep, it[0], fact)):
            ok = False
            break
        out.append(text(buf) if to_string(sym[0], buf, TEXT_ROOM)
                   else str(clingo.Symbol(sym[0])).encode())
        if loose is None and not fact[0]:
            loose = len(out) - 1
        ok = step(rep, it[0], it)
    if not ok:  # a call failed: clingo's wrapper raises its error
        return atom_texts_by_wrapper(ctl, name, arity)
    texts = b"\n".join(out).decode().split("\n") if out else []
    return texts, None if loose is None else texts[loose]


def atom_texts_by_wrapper(ctl: clingo.Control, name: str, arity: int):
    """:func:`atom_texts` through clingo's Python wrapper alone."""
    texts, loose = [], None
    for a in ctl.symbolic_atoms.by_signature(name, arity):
        texts.append(str(a.symbol))
        if loose is None and not a.is_fact:
            loose = texts[-1]
    return texts, loose
