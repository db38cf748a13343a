"""Errors that knotasp reports to a user.

Every problem with the user's input is a :class:`KnotaspInputError`; the CLI prints
its message (with file, line and token where known) and exits with status 2, never
with a traceback.  "No plan" is not an input error: it is a result (exit status 1).
"""

from __future__ import annotations

import re


class KnotaspError(Exception):
    """Base class of all errors knotasp raises on purpose."""


class KnotaspInputError(KnotaspError):
    """Bad input: a malformed file, a bad token, an impossible state.

    ``source`` is the file (or ``"--state"``), ``line`` the 1-based line in it,
    ``token`` the offending piece of text.  ``kind`` is a short, stable identifier
    of the error class (e.g. ``"not-realizable"``), for tests and JSON output.
    """

    def __init__(self, message: str, *, kind: str, source: str | None = None,
                 line: int | None = None, token: str | None = None):
        super().__init__(message)
        self.message = message
        self.kind = kind
        self.source = source
        self.line = line
        self.token = token

    def __reduce__(self):
        # whole, with its keyword fields: an error raised where the rules ran, in
        # another process (knotasp.rules.executor), is reported here as it was there
        return _input_error, (self.message, self.kind, self.source, self.line, self.token)

    def located(self, source: str | None = None, line: int | None = None) -> "KnotaspInputError":
        """Fill in the location if it is not known yet; returns ``self``."""
        if self.source is None:
            self.source = source
        if self.line is None:
            self.line = line
        return self

    def __str__(self) -> str:
        where = ""
        if self.source is not None:
            where = self.source
            if self.line is not None:
                where += f":{self.line}"
            where += ": "
        return where + self.message


class NoPlanError(KnotaspError):
    """The planner found no plan: a result, not bad input (exit status 1).

    ``kind`` is ``"impossible-goal"`` when no plan can exist at any horizon (with a
    proof in the message), ``"unreachable"`` when the search reached every state it
    can reach within the crossing bound and none is on a plan, ``"horizon-exhausted"``
    when none exists within the
    ``max_steps`` given, ``"manipulator-limit"`` when the plans of crossing states
    all need more manipulators at once.  ``horizon`` is the largest horizon searched.
    The message names the Python parameters (``max_steps=20``); the CLI names its
    options instead (:func:`cli_spelling`).
    """

    def __init__(self, message: str, *, kind: str, horizon: int | None = None):
        super().__init__(message)
        self.message = message
        self.kind = kind
        self.horizon = horizon


def _input_error(message, kind, source, line, token) -> KnotaspInputError:
    """A :class:`KnotaspInputError` again, from what :meth:`~KnotaspInputError.__reduce__`
    kept."""
    return KnotaspInputError(message, kind=kind, source=source, line=line, token=token)


#: the planner's parameters that a message may name, and the CLI option of each
CLI_OPTIONS = {"max_steps": "--max-steps", "manipulators": "--manipulators", "ops": "--ops",
               "max_crossings": "--max-crossings", "rank_time": "--rank-time",
               "method": "--method"}
_PARAMETER = re.compile(r"\b(" + "|".join(CLI_OPTIONS) + r")=")


def cli_spelling(message: str) -> str:
    """A message with the Python parameters it names (``max_steps=20``) written as
    the CLI's options (``--max-steps 20``)."""
    return _PARAMETER.sub(lambda m: CLI_OPTIONS[m.group(1)] + " ", message)


#: what malformed data makes Python's own parsing raise: at a parser's boundary each
#: becomes a KnotaspInputError that says what could not be read
MALFORMED = (ValueError, TypeError, KeyError, IndexError, AttributeError, ZeroDivisionError,
             RecursionError, EOFError, SyntaxError, OverflowError, UnicodeError)


def reading(what: str, kind: str, source_arg: int | None = None):
    """Decorate a parser so that malformed input gives "cannot read WHAT: why" as bad
    input (``kind``), never a traceback; ``source_arg`` is the index of the argument
    that names the file, if any.  Errors knotasp raises itself pass unchanged."""
    import functools

    def wrap(fn):
        @functools.wraps(fn)
        def guarded(*args, **kw):
            try:
                return fn(*args, **kw)
            except KnotaspError:
                raise
            except MALFORMED as e:
                why = ("it is nested too deeply" if isinstance(e, RecursionError)
                       else str(e).split("\n")[0] or type(e).__name__)
                source = args[source_arg] if source_arg is not None and \
                    len(args) > source_arg and isinstance(args[source_arg], str) else None
                raise KnotaspInputError(f"cannot read {what}: {why}", kind=kind,
                                        source=source) from None
        return guarded
    return wrap
