"""The rope in space, the second floor: a state drawn as a 3-D curve whose projection
is its diagram (:mod:`.layout`, on the right-angled grid of :mod:`.orthogonal`), a
curve read back as a state (:mod:`.curve`), and pictures with matplotlib
(:mod:`.picture`).  It needs only the model (and the ``draw`` extra).
"""

#: resolution of a PNG picture, dots per inch (``--dpi``); here so that the command
#: line's parser knows it without importing a drawing module
DPI = 100
