"""knotasp.rules.reading: a model's text and a predicate's ground atoms read from clingo's symbol
values as they are stored is the text ``str()`` gives, for every kind of symbol."""

import clingo

from knotasp.rules.reading import TEXT_ROOM as _TEXT_ROOM
from knotasp.rules.reading import atom_texts, atom_texts_by_wrapper, model_text


def _model(program: str):
    ctl = clingo.Control(["--warn=none"])
    ctl.add("base", [], program)
    ctl.ground([("base", [])])
    with ctl.solve(yield_=True) as handle:
        model = next(iter(handle))
        shown = model.symbols(shown=True)
        return shown, [str(s) for s in shown]


def test_the_text_of_every_kind_of_symbol_is_str():
    long = "x" * (2 * _TEXT_ROOM)  # longer than the shared buffer: asked for as str()
    edge = "y" * (_TEXT_ROOM - 3)  # its atom's text just fills the buffer
    shown, texts = _model(f"""
        a(1,co_i(3,"+",a),"IV",crossing). b(-7). c. d("quote \\" and \\\\ slash").
        e("line\\nbreak"). f((1,2),(a,)). g("ünïcode ✓"). h(#inf). i(#sup).
        j("{long}"). k("{edge}"). l(f(g(h(1)))).
    """)
    assert len(texts) == 12
    assert model_text(shown) == "\n".join(texts)
    assert len(max(model_text(shown).split("\n"), key=len)) > 2 * _TEXT_ROOM


def test_a_plain_list_of_symbols_is_read_by_str():
    shown, texts = _model("p(1). q(\"s\").")
    assert model_text(list(shown)) == "\n".join(texts)
    assert model_text([]) == ""


def test_a_predicates_ground_atoms_are_read_with_the_first_that_is_not_a_fact():
    long = "x" * (2 * _TEXT_ROOM)
    ctl = clingo.Control(["--warn=none"])
    ctl.add("base", [], f"""
        w(1,"a"). w(2,"{long}"). w(3,f("\\n")). {{ w(4,b) }}. w(5,c) :- w(4,b).
        v(1). w(1).
    """)
    ctl.ground([("base", [])])
    texts, loose = atom_texts(ctl, "w", 2)
    assert (texts, loose) == atom_texts_by_wrapper(ctl, "w", 2)
    assert texts == [str(a.symbol) for a in ctl.symbolic_atoms.by_signature("w", 2)]
    assert len(texts) == 5 and loose == "w(4,b)"
    assert atom_texts(ctl, "w", 1) == (["w(1)"], None)
    assert atom_texts(ctl, "nosuch", 3) == ([], None)


def test_without_clingos_c_library_the_wrapper_reads_the_same(monkeypatch):
    """Where clingo's build gives no C functions to call, the wrapper alone reads."""
    import knotasp.rules.reading as reading
    shown, texts = _model('a(1,"x"). b(f(2)).')
    ctl = clingo.Control(["--warn=none"])
    ctl.add("base", [], "w(1). w(2). { w(3) }.")
    ctl.ground([("base", [])])
    fast = (model_text(shown), atom_texts(ctl, "w", 1))
    monkeypatch.setattr(reading, "_TO_STRING", None)
    assert (reading.model_text(shown), reading.atom_texts(ctl, "w", 1)) == fast
    assert fast == ("\n".join(texts), (["w(1)", "w(2)", "w(3)"], "w(3)"))
