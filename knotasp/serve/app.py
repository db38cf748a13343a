"""The web application: the page, and the JSON API under ``/api/`` that it reads.

Each API route names the ``knotasp`` command it runs, and answers with that command's
``--format json`` answer (:mod:`.runner`).  A state is given as ``state`` (the paper's
notation), ``code`` with ``code_format`` (docs/formats.md), or ``knot`` (a bundled knot
file's name).  Bad input is HTTP 400 with the command line's own message; every value
is bounded in size.  Extension rules (``rules``) are only the ``.lp`` files of the
directory the server was started with, never uploaded text: clingo runs any
``#script`` in a rule file.  The OpenAPI description is at ``/api/openapi.json``.
"""

from __future__ import annotations

import json
from contextlib import asynccontextmanager
from pathlib import Path

from fastapi import FastAPI, Query, Request
from fastapi.responses import FileResponse, JSONResponse
from fastapi.staticfiles import StaticFiles

from .runner import Answer, Runner

STATIC = Path(__file__).resolve().parent / "static"
#: the longest value a request may give (characters): a state of 250 crossings
MAX_TEXT = 4000


class BadRequest(Exception):
    """A request the API refuses before running anything (HTTP 400)."""

    def __init__(self, message: str, kind: str = "usage"):
        super().__init__(message)
        self.kind, self.message = kind, message


def _error(kind: str, message: str, status: int = 400) -> JSONResponse:
    return JSONResponse({"error": {"kind": kind, "message": message}}, status_code=status)


def _bounded(name: str, value: str | None) -> str | None:
    if value is not None and len(value) > MAX_TEXT:
        raise BadRequest(f"{name} has {len(value)} characters, more than the {MAX_TEXT} "
                         "this server reads", "too-large")
    return value


def state_args(state: str | None, code: str | None, code_format: str | None,
               knot: str | None) -> list[str]:
    """The command-line arguments that give a command its state."""
    given = [x is not None for x in (state, code, knot)]
    if sum(given) != 1:
        raise BadRequest("give a state as one of state, code (with code_format) or knot")
    if state is not None:
        return ["--state", _bounded("state", state)]
    if code is not None:
        if not code_format:
            raise BadRequest("a code needs its code_format: paper, ext-gauss, gauss, pd, "
                             "dt or twisted")
        return ["--code", _bounded("code_format", code_format), _bounded("code", code)]
    if "/" in knot or "\\" in knot or knot.startswith("."):
        raise BadRequest(f"knot is the name of a bundled knot, not a path: {knot!r}")
    return [_bounded("knot", knot)]


def _answer(a: Answer) -> JSONResponse:
    """A command's answer as HTTP: its JSON (200; exit status 1, nothing found, is an
    answer too), or its error message (400 for bad input, 500 otherwise)."""
    doc = None
    try:
        doc = json.loads(a.out) if a.out.strip() else None
    except json.JSONDecodeError:
        doc = None
    if a.status in (0, 1) and doc is not None:
        return JSONResponse(doc)
    if isinstance(doc, dict) and "error" in doc:
        return JSONResponse(doc, status_code=400 if a.status == 2 else 500)
    lines = [x for x in a.err.splitlines() if x.strip()]
    message = lines[-1].removeprefix("knotasp: error: ").removeprefix("knotasp: ") \
        if lines else "the command gave no answer"
    return _error("usage" if a.status == 2 else "error", message,
                  400 if a.status == 2 else 500)


def create_app(rules_dir: str | None = None, workers: int = 2) -> FastAPI:
    """The application; ``rules_dir`` holds the extension rules a request may name."""
    rules = Path(rules_dir).resolve() if rules_dir else None
    runner: dict = {}

    @asynccontextmanager
    async def lifespan(app):
        runner["run"] = Runner(workers)
        yield
        runner["run"].close()

    app = FastAPI(title="knotasp", description=__doc__, lifespan=lifespan,
                  openapi_url="/api/openapi.json", docs_url=None, redoc_url=None)

    @app.exception_handler(BadRequest)
    async def _bad(request: Request, e: BadRequest):
        return _error(e.kind, e.message)

    @app.exception_handler(Exception)
    async def _internal(request: Request, e: Exception):  # never a stack trace
        return _error("internal", f"internal error: {type(e).__name__}", 500)

    def encoding_args(names: list[str] | None) -> list[str]:
        out = []
        for name in names or []:
            if rules is None:
                raise BadRequest("this server was started without a rules directory "
                                 "(knotasp serve --rules DIR)")
            path = (rules / name).resolve()
            if path.parent != rules or path.suffix != ".lp" or not path.is_file():
                raise BadRequest(f"no rule file {name!r} in the server's rules directory")
            out += ["--encoding", str(path)]
        return out

    async def run(argv: list[str], suffix: str | None = None) -> Answer:
        return await runner["run"](argv, suffix)

    State = dict(state=Query(None, description="a state in the paper's notation"),
                 code=Query(None, description="a knot code (with code_format)"),
                 code_format=Query(None, description="the code's format"),
                 knot=Query(None, description="a bundled knot file's name"))

    @app.get("/", include_in_schema=False)
    async def index():
        return FileResponse(STATIC / "index.html")

    app.mount("/static", StaticFiles(directory=STATIC), name="static")

    @app.get("/api/knots", summary="the bundled knot files (knotasp knots)")
    async def knots():
        return _answer(await run(["knots", "--format", "json"]))

    @app.get("/api/show", summary="a state's segments, faces and closure (knotasp show)")
    async def show(state: str | None = State["state"], code: str | None = State["code"],
                   code_format: str | None = State["code_format"],
                   knot: str | None = State["knot"]):
        return _answer(await run(["show", *state_args(state, code, code_format, knot),
                                  "--format", "json"]))

    @app.get("/api/identify", summary="the knot of the rope's closure (knotasp identify)")
    async def identify(state: str | None = State["state"], code: str | None = State["code"],
                       code_format: str | None = State["code_format"],
                       knot: str | None = State["knot"]):
        return _answer(await run(["identify", *state_args(state, code, code_format, knot),
                                  "--format", "json"]))

    @app.get("/api/draw", summary="the drawing as SVG (knotasp draw -o OUT.svg)")
    async def draw(state: str | None = State["state"], code: str | None = State["code"],
                   code_format: str | None = State["code_format"],
                   knot: str | None = State["knot"], segments: bool = True):
        argv = ["draw", *state_args(state, code, code_format, knot)]
        a = await run(argv + (["--segments"] if segments else []), ".svg")
        if a.status == 0 and a.file is not None:
            return JSONResponse({"svg": a.file})
        return _answer(a)

    @app.get("/api/next", summary="the states one operation makes "
                                  "(knotasp network --depth 1)")
    async def next_states(state: str | None = State["state"],
                          code: str | None = State["code"],
                          code_format: str | None = State["code_format"],
                          knot: str | None = State["knot"], ops: str = "all",
                          rules: list[str] | None = Query(None)):
        return _answer(await run(["network", *state_args(state, code, code_format, knot),
                                  "--depth", "1", "--ops", _bounded("ops", ops),
                                  *encoding_args(rules), "-q", "--format", "json"]))

    @app.get("/api/explain", summary="whether an operation applies, and why "
                                     "(knotasp explain --op)")
    async def explain(op: str, state: str | None = State["state"],
                      code: str | None = State["code"],
                      code_format: str | None = State["code_format"],
                      knot: str | None = State["knot"], rules: list[str] | None = Query(None)):
        return _answer(await run(["explain", *state_args(state, code, code_format, knot),
                                  "--op", _bounded("op", op), *encoding_args(rules),
                                  "--format", "json"]))

    @app.get("/api/ground", summary="the rules and their ground instances for the state "
                                    "(knotasp ground)")
    async def ground(state: str | None = State["state"], code: str | None = State["code"],
                     code_format: str | None = State["code_format"],
                     knot: str | None = State["knot"], ops: str = "all",
                     rules: list[str] | None = Query(None)):
        return _answer(await run(["ground", *state_args(state, code, code_format, knot),
                                  "--ops", _bounded("ops", ops), *encoding_args(rules),
                                  "--format", "json"]))

    @app.get("/api/rules", summary="the extension rule files this server may use")
    async def rule_files():
        names = sorted(p.name for p in rules.glob("*.lp")) if rules else []
        return JSONResponse({"directory": str(rules) if rules else None, "files": names})

    return app
