"""clingo and the encodings, the third floor: which ``.lp`` files make a problem and
states as facts (:mod:`.encoding`), Controls created and grounded in one place
(:mod:`.control`), every applicable operation and its effect (:mod:`.successors`),
extension rules checked against the schema (:mod:`.extension_check`), the
crossing-count bound (:mod:`.bound`), and the rules rewritten to say why they fire
(:mod:`.relax`).

The operations' preconditions and effects are the ``.lp`` files alone; this floor
grounds, solves and reads back, and decides nothing itself.
"""
