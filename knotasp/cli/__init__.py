"""The ``knotasp`` command line, the top floor: one module per command group, each
building its own parser next to its commands.

* :mod:`.program`  -- the parser of every command, and :func:`main` (exit statuses);
* :mod:`.common`   -- what the commands share: checked numbers, the state given, files;
* :mod:`.states`   -- ``show``, ``convert``, ``identify``, ``knots``;
* :mod:`.pictures` -- ``draw``, ``draw-plan``, ``from-curve``;
* :mod:`.explain`  -- ``explain``, ``ground``;
* :mod:`.network`  -- ``network``;
* :mod:`.solve`    -- ``solve``, printed by :mod:`.render`;
* :mod:`.check`    -- ``check-plan``;
* :mod:`.progress` -- the progress line of long runs.
"""

from .program import main

__all__ = ["main"]
