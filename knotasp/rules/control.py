"""clingo Controls for knotasp: created, loaded and grounded in one place, so that an
error in a rule file is reported as bad input.

clingo reports an error in a rule file (a syntax error, an unsafe variable) as a
message with its location, ``file:line:column: error: ...``, and then raises a bare
``RuntimeError``.  :func:`control` records the messages; :func:`add_files` and
:func:`ground` turn the first error into a :class:`~knotasp.errors.KnotaspInputError`
naming the file and line, with clingo's own words (exit status 2 in the CLI).
"""

from __future__ import annotations

import re
import time
from pathlib import Path

import clingo

from ..errors import KnotaspInputError

#: ``file:line:col[-col]: error: message`` as clingo writes it
_LOCATED = re.compile(r"^(.*?):(\d+):[\d:-]+: (?:error|info|note): ?(.*)$", re.S)


def control(arguments=()) -> clingo.Control:
    """A Control that keeps clingo's messages (``ctl.knotasp_messages``)."""
    messages: list[str] = []
    ctl = clingo.Control(["--warn=none", *arguments],
                         logger=lambda code, text: messages.append(text),
                         message_limit=10)
    ctl.knotasp_messages = messages
    return ctl


def add_files(ctl: clingo.Control, files) -> None:
    """Add rule files to the ``base`` part (each opens its own ``#program`` parts).

    ``files`` holds ``(name, text, path)``: a file with a ``path`` on disk is loaded
    by clingo from there, so that its messages name it; the others are added as
    text."""
    for name, text, path in files:
        if path is not None:  # a user's file (the built-in ones are ASCII, and tested)
            own = check_includes(Path(path))
            if own is not None:
                check_ascii(own, str(path))
        try:
            if path is not None:
                ctl.load(str(path))
            else:
                ctl.add("base", [], text)
        except RuntimeError as e:
            # some errors (a #script where clingo has no Python) come in the exception
            # alone, not through the logger
            getattr(ctl, "knotasp_messages", []).append(str(e))
            raise encoding_error(ctl, name, "cannot parse") from None


#: what clingo reads besides ASCII: comments and strings
_COMMENT_OR_STRING = re.compile(r'%\*.*?\*%|%[^\n]*|"(?:[^"\\\n]|\\.)*"', re.S)


def check_ascii(text: str, source: str) -> None:
    """Rule text is ASCII outside its comments and strings, as clingo reads it: a
    letter such as ``é`` in a rule would make clingo cut it in half in its message
    (and fail in its own message handler), so it is refused here, with its line."""
    code = _COMMENT_OR_STRING.sub(lambda m: re.sub(r"[^\n]", " ", m.group()), text)
    bad = re.search(r"[^\x00-\x7f]", code)
    if bad:
        line = code[:bad.start()].count("\n") + 1
        column = bad.start() - (code.rfind("\n", 0, bad.start()) + 1) + 1
        raise KnotaspInputError(f"{bad.group()!r} (column {column}) is not ASCII: clingo "
                                "reads names, numbers and operators in ASCII only (other "
                                "letters may stand in comments and strings)",
                                kind="bad-encoding", source=source, line=line,
                                token=bad.group())


_INCLUDE = re.compile(r'^\s*#include\s*"([^"]*)"\s*\.', re.M)


def check_includes(path: Path, depth: int = 0, seen: set | None = None) -> str | None:
    """Every ``#include "F".`` of a rule file (and of the files it includes) names a
    regular file: a device or a pipe (``/dev/stdin``) would make clingo wait for
    input, a directory or a missing file is an error with the line.  Each file is read
    once (``seen``): a file that includes itself twice is not read 2^20 times.  Returns
    the file's text (None where it cannot be read: clingo says why when it loads it)."""
    seen = set() if seen is None else seen
    key = path.resolve()
    if key in seen:
        return None
    seen.add(key)
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError):
        return None  # reported when clingo loads it
    code = re.sub(r"%[^\n]*", "", text)  # comments out, lines kept
    for m in _INCLUDE.finditer(code):
        target = Path(m.group(1))
        if not target.is_absolute():
            here = path.parent / target
            target = here if here.exists() else target
        if target.exists() and not target.is_file():
            line = code[:m.start(1)].count("\n") + 1
            raise KnotaspInputError(f'#include "{m.group(1)}": not a regular file (a '
                                    "device, pipe or directory); include a rule file",
                                    kind="bad-encoding", source=str(path), line=line)
        if target.is_file() and depth < 20:
            check_includes(target, depth + 1, seen)
    return text


class _Grounder:
    """One daemon thread that grounds, so that the main thread, waiting on it, takes
    Ctrl-C at once: clingo's interrupt does not reach its grounder, and a rule that
    grounds millions of atoms would otherwise hold the program for as long (clingo's
    calls run without Python's lock, so the wait is the only cost, some microseconds).
    The grounding that was interrupted is left to end in the background; the program
    ends at once (:func:`knotasp.cli.program.main`)."""

    def __init__(self):
        import queue
        import threading
        self._jobs: queue.Queue = queue.Queue()
        self._thread = threading.Thread(target=self._run, name="knotasp-ground", daemon=True)
        self._thread.start()

    def _run(self):
        while True:
            ctl, parts, done, out = self._jobs.get()
            try:
                ctl.ground(parts)
            except BaseException as e:  # handed to the waiting thread
                out.append(e)
            done.set()

    def ground(self, ctl: clingo.Control, parts) -> None:
        import threading
        done, out = threading.Event(), []
        self._jobs.put((ctl, parts, done, out))
        done.wait()  # Ctrl-C interrupts this wait, not the grounding
        if out:
            raise out[0]


_GROUNDER: _Grounder | None = None


def ground(ctl: clingo.Control, parts, interruptible: bool = True) -> None:
    """``ctl.ground(parts)``, interruptible by Ctrl-C (unless ``interruptible`` is
    False: a grounding known to be short); a rule that cannot be grounded is bad
    input."""
    global _GROUNDER
    if _GROUNDER is None and interruptible:
        _GROUNDER = _Grounder()
    try:
        if interruptible:
            _GROUNDER.ground(ctl, parts)
        else:
            ctl.ground(parts)
    except RuntimeError:
        raise encoding_error(ctl, None, "cannot ground") from None


def encoding_error(ctl: clingo.Control, name: str | None, what: str) -> KnotaspInputError:
    """The first error clingo reported, as a KnotaspInputError with file and line."""
    return messages_error(getattr(ctl, "knotasp_messages", []), name, what)


def messages_error(messages: list[str], name: str | None, what: str) -> KnotaspInputError:
    """The first of clingo's ``messages`` that names a place, as a KnotaspInputError
    with file and line (``name`` for text that clingo read as a string)."""
    for text in messages:
        m = _LOCATED.match(text.strip())
        if m:
            source, line, rest = m.group(1), int(m.group(2)), m.group(3)
            if source in ("<block>", "<string>") and name is not None:
                source = name
            # clingo's notes follow on further lines: "(note: ...)", all on one line
            head, *notes = re.split(r"\n\S+?:\d+:[\d:-]+: note: ", rest)
            rest = " ".join(ln.strip() for ln in head.splitlines() if ln.strip())
            rest += "".join(f" (note: {n.strip()})" for n in notes)
            return KnotaspInputError(f"{what} the rules: {rest}", kind="bad-encoding",
                                     source=source, line=line)
    detail = f": {messages[0].strip()}" if messages else ""
    return KnotaspInputError(f"{what} the rules{detail}", kind="bad-encoding", source=name)


def solve_interruptible(ctl: clingo.Control, on_model, deadline: float | None = None,
                        tick=None, until=None):
    """Solve in clingo's own thread and wait here, so that Ctrl-C stops the search at
    once (KeyboardInterrupt, which the CLI reports as "interrupted", status 130).
    At ``deadline`` (``time.perf_counter()``) the search is stopped, but only once
    ``until()`` is true, if given (e.g. once a model is found); the second value
    returned says whether it was stopped.  ``tick()``, if given, is called about
    every 0.2 s while the search runs (a progress line)."""
    with ctl.solve(on_model=on_model, async_=True) as handle:
        try:
            while not handle.wait(0.2):
                if tick is not None:
                    tick()
                if deadline is not None and time.perf_counter() > deadline \
                        and (until is None or until()):
                    handle.cancel()
                    return handle.get(), True
        except BaseException:  # Ctrl-C, or an error in a callback: stop clingo first
            handle.cancel()
            raise
        return handle.get(), False
