"""Plans as the paper grades them, the fourth floor: steps, grasped segments, unit
motions and the criteria N_t, N_c, N_m and realizability (:mod:`.plans`), read back
from clingo's answers (:mod:`.readback`).  It reads what the encodings decided.
"""
