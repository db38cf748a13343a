"""The plan checker, above the searches: a plan from a file replayed step by step with
the encodings (:mod:`.validate`, ``knotasp check-plan``), and its grasps and unit
motions replayed with the grasp encodings (:mod:`.grasp_check`).
"""
