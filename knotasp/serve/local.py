"""A classroom server of this machine's own, for the tests and the figures script:
``knotasp serve`` started on a free port, and stopped when done."""

from __future__ import annotations

import contextlib
import json
import os
import socket
import subprocess
import sys
import time
import urllib.request


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@contextlib.contextmanager
def serving(*args: str, wait: float = 120.0, log=None, cwd=None, env=None, server=None,
            warm: bool = False):
    """``knotasp serve`` with ``args`` on a free port of 127.0.0.1: yields its URL once it
    answers, and stops it after.  ``log``: a file for what the server writes to
    standard error; ``server``: a dict that gets the server's process (``"proc"``).
    Without ``warm``, the server is started ``--no-warm`` (a test then sees every
    answer made when it is asked); with it, the URL is yielded once the page's first
    answers are made (``/api/status``)."""
    port = free_port()
    flags = [] if warm else ["--no-warm"]
    proc = subprocess.Popen([sys.executable, "-m", "knotasp", "serve", "--port", str(port),
                             *flags, *args], stdout=subprocess.DEVNULL,
                            stderr=log if log is not None else subprocess.PIPE, cwd=cwd,
                            env={**os.environ, "PYTHONUNBUFFERED": "1", **(env or {})},
                            start_new_session=True)
    if server is not None:
        server["proc"] = proc
    url = f"http://127.0.0.1:{port}/"
    try:
        end = time.monotonic() + wait  # a loaded machine starts it slowly
        while True:
            try:
                urllib.request.urlopen(url + "api/rules", timeout=5)
                break
            except OSError:
                if proc.poll() is not None:
                    raise RuntimeError(proc.stderr.read().decode() if proc.stderr else
                                       f"knotasp serve ended: {proc.returncode}") from None
                if time.monotonic() > end:
                    raise RuntimeError(f"knotasp serve did not answer within {wait:.0f} s") \
                        from None
                time.sleep(0.2)
        while warm and time.monotonic() < end and proc.poll() is None:
            with urllib.request.urlopen(url + "api/status", timeout=5) as r:
                if json.loads(r.read()).get("first_answers") != "being made":
                    break
            time.sleep(0.2)
        yield url
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            proc.kill()


#: how Chromium is started headless on a closed network (no background connections)
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                 "--no-first-run", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync"]


def show_knot(page, name: str) -> None:
    """On the classroom page open in ``page`` (a Playwright page), show the bundled
    knot ``name`` on the State tab and wait until its state and drawing are there."""
    from ..model.knotfile import load
    notation = load(name).initial.notation()
    page.wait_for_selector(f"#knot-select option[value={name}]", state="attached")
    page.wait_for_function("Number(document.body.dataset.opened || 0) > 0")  # the first
    before = page.evaluate("Number(document.body.dataset.opened)")
    page.select_option("#knot-select", name)
    page.click("#show-button")
    page.wait_for_function(f"Number(document.body.dataset.opened) > {before}")
    page.wait_for_function(f"document.getElementById('notation').textContent == '{notation}'")
    page.wait_for_selector("#drawing svg")


def plan_task(page, *, fixed: str | None = None, grasped: str | None = None,
              manipulators: int | None = None) -> None:
    """On the Plan tab, plan the state shown to the straight rope with the ``fixed``
    and ``grasped`` end ("left" or "right") and at most ``manipulators``; the caller
    waits for what it wants of the answer."""
    page.click("#tab-plan")
    if fixed:
        page.check(f"#fixed-{fixed}")
    if grasped:
        page.check(f"#grasped-{grasped}")
    if manipulators is not None:
        page.fill("#manipulators", str(manipulators))
    page.click("#plan-button")
