"""Processes that knotasp starts end with it (knotasp.lifetime): a search whose pool
of workers is running is killed by SIGTERM, SIGINT or SIGKILL, and 5 s later no
process it started is alive.  Linux: the processes are read from /proc."""

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from conftest import long_state

pytestmark = pytest.mark.skipif(not Path("/proc/self/stat").exists(),
                                reason="reads the process tree from /proc")

#: a search of minutes whose successor calls go to the pool
LONG_SEARCH = ["solve", "--state", long_state(), "--jobs", "2"]


def _stat(pid: int):
    """(state, parent pid) of a process, or None once it has gone."""
    try:
        text = Path(f"/proc/{pid}/stat").read_text()
    except (FileNotFoundError, ProcessLookupError):
        return None
    fields = text[text.rindex(")") + 2:].split()
    return fields[0], int(fields[1])


def descendants(root: int) -> set[int]:
    """Every living process below ``root`` (children, their children, ...)."""
    parent = {}
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            st = _stat(int(entry))
            if st is not None:
                parent[int(entry)] = st[1]
    out, frontier = set(), {root}
    while frontier:
        frontier = {p for p, pp in parent.items() if pp in frontier} - out
        out |= frontier
    return out


def alive(pids) -> set[int]:
    """Those of ``pids`` still running (a zombie has ended)."""
    return {p for p in pids if (st := _stat(p)) is not None and st[0] != "Z"}


def start_with_pool(argv, env=None, **kw):
    """``knotasp ARGV`` with every call sent to its pool, once its workers run: the
    process and every process it has started."""
    env = {**os.environ, "KNOTASP_WARM_ATOMS": "0", **(env or {})}
    proc = subprocess.Popen([sys.executable, "-m", "knotasp", *argv], env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, **kw)
    seen: set[int] = set()
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        seen |= descendants(proc.pid)
        # the forkserver, the resource tracker and two workers
        if len(seen) >= 4:
            break
        assert proc.poll() is None, proc.stderr.read().decode()
        time.sleep(0.1)
    else:
        proc.kill()
        pytest.fail(f"the pool did not start: {seen}")
    time.sleep(1.0)  # the workers are at work
    return proc, seen | descendants(proc.pid)


def ended_within(pids, seconds: float) -> set[int]:
    """The processes of ``pids`` still alive after ``seconds`` (killed then, so that a
    failed test leaves none behind)."""
    deadline = time.monotonic() + seconds
    while alive(pids) and time.monotonic() < deadline:
        time.sleep(0.1)
    left = alive(pids)
    for p in left:
        try:
            os.kill(p, signal.SIGKILL)
        except ProcessLookupError:
            pass
    return left


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT, signal.SIGKILL])
def test_the_pool_ends_with_a_killed_search(sig):
    proc, started = start_with_pool(LONG_SEARCH)
    assert len(started) >= 3
    os.kill(proc.pid, sig)
    proc.wait(timeout=10)
    assert ended_within(started, 5.0) == set()
    if sig == signal.SIGINT:
        assert proc.returncode == 130
        # nothing but the one line: no traceback, no leaked semaphores
        assert proc.stderr.read().decode().strip() == "knotasp: interrupted"


def test_a_terminal_ctrl_c_ends_the_search_and_its_pool_without_a_traceback():
    """Ctrl-C at a terminal signals the whole foreground group: the workers too."""
    proc, started = start_with_pool(LONG_SEARCH, start_new_session=True)
    os.killpg(proc.pid, signal.SIGINT)
    proc.wait(timeout=10)
    assert ended_within(started, 5.0) == set()
    assert proc.returncode == 130
    err = proc.stderr.read().decode()
    assert "Traceback" not in err and "KeyboardInterrupt" not in err, err


def test_ctrl_c_stops_a_large_crossing_network_within_seconds():
    """A network that would run for hours (its pool forced): Ctrl-C ends it, and its
    pool, with "interrupted" and status 130 (it had taken 50 s: the pool was waited
    for)."""
    argv = ["network", "overhand", "--ops", "crossing", "--max-crossings", "99", "-q",
            "--jobs", "2"]
    proc, started = start_with_pool(argv, start_new_session=True)
    t0 = time.monotonic()
    os.killpg(proc.pid, signal.SIGINT)
    proc.wait(timeout=60)
    took = time.monotonic() - t0
    assert proc.returncode == 130 and ended_within(started, 5.0) == set()
    err = proc.stderr.read().decode().strip().splitlines()
    assert err[-1] == "knotasp: interrupted" and all("warning" in e for e in err[:-1])
    assert took < 30  # far above the second it takes, far below the pool's calls


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGKILL])
def test_the_motion_search_s_workers_end_with_a_killed_simulate(sig):
    """simulate's motion search runs its candidates in worker processes; killed while
    they simulate, none of them outlives it."""
    pytest.importorskip("mujoco")
    proc, started = start_with_pool(["simulate", "figure-eight", "-q"])
    assert len(started) >= 3
    os.kill(proc.pid, sig)
    proc.wait(timeout=10)
    assert ended_within(started, 5.0) == set()


def test_a_ctrl_c_inside_a_finaliser_still_ends_the_program():
    """A Ctrl-C that lands while a finaliser runs (clingo's Control.__del__ freeing a
    grounding) is one Python cannot raise: it would print it and go on searching.
    The program's hook ends it as an interrupt does: status 130, one line."""
    script = (
        "import sys\n"
        "from knotasp.cli import program\n"
        "sys.argv = ['knotasp', 'show', '--state', 'E_l-E_r']\n"
        "program.main()\n"
        "assert sys.unraisablehook is program._interrupted_in_a_finaliser\n"
        "class Finaliser:\n"
        "    def __del__(self):\n"
        "        raise KeyboardInterrupt\n"
        "Finaliser()\n"
        "print('the program went on')\n")
    r = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                       timeout=60)
    assert r.returncode == 130, r.stderr
    assert r.stderr.strip() == "knotasp: interrupted"
    assert "went on" not in r.stdout
