"""The rope in space, the second floor: a state drawn as a 3-D curve whose projection
is its diagram (:mod:`.layout`, on the right-angled grid of :mod:`.orthogonal`), a
curve read back as a state (:mod:`.curve`), and pictures with matplotlib
(:mod:`.picture`).  It needs only the model (and the ``draw`` extra).
"""
