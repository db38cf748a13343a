"""Words for messages a user reads: counts with their nouns, singular or plural."""

from __future__ import annotations


def count(n: int, noun: str, plural: str | None = None) -> str:
    """``count(1, "plan")`` -> ``"1 plan"``; ``count(3, "plan")`` -> ``"3 plans"``."""
    return f"{n} {noun if n == 1 else plural or noun + 's'}"
