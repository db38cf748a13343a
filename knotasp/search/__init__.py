"""Finding plans with clingo, one module per job:

* :mod:`.problem`  -- a planning task as facts (initial state, targets, fixed ends,
  crossing bound, grasps, manipulator limit), and what the crossing counts alone rule
  out;
* :mod:`.parts`    -- the program parts a horizon grounds;
* :mod:`.horizon`  -- iterative deepening over the horizon, then ranking by grasps;
* :mod:`.readback` -- a model read back as states, operations and grasps;
* :mod:`.naming`   -- the replay check that names each step of a found plan.

:mod:`knotasp.planner` puts them together.
"""
