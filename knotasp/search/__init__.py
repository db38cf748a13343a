"""The searches over the rules, the fifth floor; :mod:`.planner` is the front door
(``plan``, ``solve``, ``network``), and the rest one module per job:

* :mod:`.options`  -- what bounds a search and how it goes: its
  :class:`~.options.Limits` and its :class:`~.options.Method` (the task itself is
  :class:`knotasp.model.task.Task`);
* :mod:`.problem`  -- a planning task as facts (initial state, targets, fixed ends,
  crossing bound, grasps, manipulator limit), and what the crossing counts alone rule
  out;
* :mod:`.networks` -- the state transition network, breadth-first;
* :mod:`.explicit` -- N_t proven by breadth-first search from both ends;
* :mod:`.over_network` -- the grasps ranked over the shortest-path network;
* :mod:`.parts`    -- the program parts a horizon grounds;
* :mod:`.horizon`  -- iterative deepening over the horizon, then ranking by grasps;
* :mod:`.naming`   -- the replay check that names each step of a found plan.
"""
