"""Shared helpers: run the CLI in-process and capture what it prints."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from knotasp.cli import main

ROOT = Path(__file__).resolve().parent.parent
KNOTS = ROOT / "knots"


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
