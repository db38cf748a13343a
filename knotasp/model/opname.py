"""How an operation's name may be written: one set of spellings for every command.

Plans print an operation as its type's name and its crossings, ``RO_IV(C3)`` or
``RO_II(C4,C5)``.  Wherever a user writes one (``explain --op``, a plan's
``"operations"`` for ``check-plan``), the name is read the same way:

* letters in any case (``ro_iv(c3)``, ``Ro_Iv(C3)``), spaces anywhere ignored;
* a crossing is ``C`` and its number (``C3`` or ``c3``); a bare number (``RO_IV(3)``)
  is refused, since it could be read as another argument of an extension's name.

:func:`op_key` gives the form two spellings of one name share.
"""

from __future__ import annotations

import re

from .. import limits
from ..errors import KnotaspInputError

_NAME = re.compile(r"^([A-Za-z][A-Za-z0-9_]*)(?:\((.*)\))?$")
_CROSSING = re.compile(r"[Cc](\d+)", re.ASCII)


def op_key(text: str, source: str | None = None) -> str:
    """The spelling-free form of an operation's name: ``"ro_iv( c3 )"`` and
    ``"RO_IV(C3)"`` both give ``"RO_IV(C3)"``.  Bad input when ``text`` is no
    operation name, or names a crossing by a bare number."""
    compact = re.sub(r"\s+", "", str(text))
    m = _NAME.match(compact)
    if not m:
        raise KnotaspInputError(f"cannot read the operation {text!r}: expected a name such "
                                "as RO_II(C4,C5) or RO_I(C1)", kind="bad-operation",
                                source=source, token=str(text))
    functor, args = m.group(1).upper(), m.group(2)
    if args is None:
        return functor
    out = []
    for a in args.split(","):
        if not a:
            raise KnotaspInputError(f"cannot read the operation {text!r}: an empty argument",
                                    kind="bad-operation", source=source, token=str(text))
        if a.isascii() and a.isdigit():
            raise KnotaspInputError(f"cannot read the operation {text!r}: a crossing is "
                                    f"written C{a}, not {a}", kind="bad-operation",
                                    source=source, token=str(text))
        c = _CROSSING.fullmatch(a)
        if c and len(c.group(1)) > limits.NUMBER_DIGITS:
            raise KnotaspInputError(f"cannot read the operation {str(text)[:40]!r}...: the "
                                    f"crossing number has more than {limits.NUMBER_DIGITS} "
                                    "digits", kind="bad-operation", source=source,
                                    token=a[:20])
        out.append(f"C{int(c.group(1))}" if c else a.upper())
    return f"{functor}({','.join(out)})"


def label_key(label: str) -> str:
    """:func:`op_key` of a name that the rules print (an extension's label may be any
    text: it is then compared as it is, without spaces)."""
    try:
        return op_key(label)
    except KnotaspInputError:
        return re.sub(r"\s+", "", label)
