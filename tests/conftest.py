"""Shared helpers: run the CLI in-process and capture what it prints."""

from __future__ import annotations

import functools
import json
from pathlib import Path

import pytest

from knotasp.cli import main

ROOT = Path(__file__).resolve().parent.parent
KNOTS = ROOT / "knots"


@functools.lru_cache(maxsize=None)
def long_state() -> str:
    """A random state of 30 crossings (``random_state(30, 1)``), whose untying takes
    minutes on any machine: a search still running, its pool at work, when a test
    stops it.  (A tying by knot type no longer serves: the bound of crossings and
    writhe proves the 10-crossing ones in seconds.)"""
    from knotasp.rules.sampling import random_state
    return random_state(30, 1).notation()


class Run:
    def __init__(self, code, out, err):
        self.code, self.out, self.err = code, out, err

    def json(self):
        return json.loads(self.out)


@pytest.fixture
def cli(capsys):
    """``cli("show", "overhand")`` -> Run(code, out, err)."""

    def run(*args):
        try:
            code = main([str(a) for a in args])
        except SystemExit as e:  # argparse usage errors
            code = e.code
        cap = capsys.readouterr()
        return Run(code, cap.out, cap.err)

    return run
