"""A classroom in the browser (``knotasp serve``, the ``serve`` extra): a local web
server whose page shows a state's drawing, faces and knot, the operations that apply
and why the others do not, and applies one by a click.

Every answer comes from the JSON API under ``/api/`` (:mod:`.app`), and every API
answer is the command line's own ``--format json`` answer: the API runs the command
(:mod:`.runner`) in a pool of worker processes, off the event loop.  The page is plain
HTML, CSS and JavaScript in ``static/``, with nothing fetched from elsewhere.
docs/classroom.md.
"""
