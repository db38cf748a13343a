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

import clingo

from .errors import KnotaspInputError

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
        try:
            if path is not None:
                ctl.load(str(path))
            else:
                ctl.add("base", [], text)
        except RuntimeError:
            raise encoding_error(ctl, name, "cannot parse") from None


def ground(ctl: clingo.Control, parts) -> None:
    """``ctl.ground(parts)``; a rule that cannot be grounded is bad input."""
    try:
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
                        tick=None):
    """Solve in clingo's own thread and wait here, so that Ctrl-C stops the search at
    once (KeyboardInterrupt, which the CLI reports as "interrupted", status 130).
    At ``deadline`` (``time.perf_counter()``) the search is stopped; the second value
    returned says whether it was.  ``tick()``, if given, is called about every 0.2 s
    while the search runs (a progress line)."""
    with ctl.solve(on_model=on_model, async_=True) as handle:
        try:
            while not handle.wait(0.2):
                if tick is not None:
                    tick()
                if deadline is not None and time.perf_counter() > deadline:
                    handle.cancel()
                    return handle.get(), True
        except BaseException:  # Ctrl-C, or an error in a callback: stop clingo first
            handle.cancel()
            raise
        return handle.get(), False
