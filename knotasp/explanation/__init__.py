"""Explanations, read from the rules and from a search's result: whether an operation
applies and which precondition fails (:mod:`.operation`, ``explain --op``), and why a
plan is the best (:mod:`.optimality`, ``--why-optimal`` and ``--compare``).
"""
