"""The rope's crossing state, the first floor: what a state is (:mod:`.state`), how
it is written (:mod:`.notation`, :mod:`.formats`, :mod:`.opname`), whether it is a real
rope (:mod:`.planarity`), the knot it ties (:mod:`.closure`, :mod:`.invariants`,
:mod:`.knot_names` with its table in ``data/``), what ``show`` says of it
(:mod:`.description`), and a task read from a knot file (:mod:`.knotfile`).

Nothing here knows clingo or the rules.  docs/architecture.md maps the floors.
"""
