"""Processes that knotasp starts end with it (docs/parallel.md, "When knotasp is
killed").

A worker of a pool (``--jobs``, the classroom server's commands) calls
:func:`end_with` as it starts.  From then on it ends when the process it serves ends,
however that process ended, SIGKILL included, which no handler sees:

* on Linux, the kernel's parent-death signal (``prctl(PR_SET_PDEATHSIG, SIGKILL)``):
  the worker is killed as soon as its parent (a forkserver or the server) exits;
* on every platform, a thread of the worker watching the process it serves (a pidfd
  where the system has them, else a poll every half second) that kills the worker
  when that process has gone; clingo releases the interpreter's lock while it grounds
  and solves, so the thread runs during a long call too.

A terminal's Ctrl-C goes to every process of its foreground group: a worker ignores
SIGINT, and its owner, which gets it too, ends it.
"""

from __future__ import annotations

import contextlib
import ctypes
import ctypes.util
import os
import select
import signal
import sys
import threading
import time

#: prctl's option that sets the parent-death signal (linux/prctl.h)
_PR_SET_PDEATHSIG = 1


def parent_death_signal(sig: int = signal.SIGKILL) -> bool:
    """Ask the kernel to send ``sig`` to this process when its parent exits (Linux);
    False where the platform has no such thing."""
    if not sys.platform.startswith("linux"):
        return False
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6", use_errno=True)
        return libc.prctl(_PR_SET_PDEATHSIG, int(sig), 0, 0, 0) == 0
    except (OSError, AttributeError):
        return False


def _gone(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return True
    except PermissionError:  # alive, another user's (cannot be ours)
        return False
    return False


def _kill_self() -> None:
    """End now, as SIGKILL would: nothing of this process's state is needed."""
    with contextlib.suppress(OSError):
        os.kill(os.getpid(), signal.SIGKILL)
    os._exit(1)


def _watch(pid: int) -> None:
    """Block until process ``pid`` has ended, then end this process."""
    fd = None
    with contextlib.suppress(AttributeError, OSError):
        fd = os.pidfd_open(pid)  # Linux 5.3: readable once the process has ended
    if fd is not None:
        with contextlib.suppress(OSError, ValueError):
            select.select([fd], [], [])
    else:
        parent = os.getppid()
        while not _gone(pid) and os.getppid() == parent:
            time.sleep(0.5)
    _kill_self()


def end_with(owner: int) -> None:
    """Make this process (a worker) end when process ``owner`` ends, and when its own
    parent does; ignore a terminal's Ctrl-C, which ``owner`` handles."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    parent_death_signal()
    if _gone(owner):  # it ended before the watch was set
        _kill_self()
    threading.Thread(target=_watch, args=(owner,), name="knotasp-end-with",
                     daemon=True).start()
