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

import asyncio
import json
import os
import shutil
import sys
import tempfile
import time
from contextlib import asynccontextmanager
from pathlib import Path

import yaml

from fastapi import Depends, FastAPI, Query, Request
from fastapi.responses import FileResponse, JSONResponse, Response, StreamingResponse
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


#: the largest curve a page may upload (bytes): 100 000 points of text
MAX_CURVE = 4_000_000
#: the curve formats ``from-curve`` reads, by the suffix it reads them by
CURVE_SUFFIX = {"csv": ".csv", "json": ".json"}

#: the ends of a rope, as a knot file names them
ENDS = ("left", "right")


def plan_task(state: str, goal: str | None, fixed: list[str] | None,
              grasped: list[str] | None, manipulators: int | None) -> str:
    """A knot file for a plan the page asks for, as YAML text (the command line checks
    it as it checks any knot file)."""
    for name, ends in (("fixed", fixed), ("grasped", grasped)):
        bad = [e for e in ends or [] if e not in ENDS]
        if bad:
            raise BadRequest(f"{name} ends are left or right, not {bad[0]!r}")
    doc = {"name": "classroom", "initial": _bounded("state", state),
           "goal": _bounded("goal", goal) or "E_l-E_r", "fixed": list(fixed or []),
           "grasped": list(grasped or [])}
    if manipulators is not None:
        doc["manipulators"] = manipulators
    return yaml.safe_dump(doc, sort_keys=False)


def _event(kind: str, data) -> bytes:
    return f"event: {kind}\ndata: {json.dumps(data)}\n\n".encode()


def create_app(rules_dir: str | None = None, workers: int = 2, solves: int = 2,
               solve_seconds: float = 120.0) -> FastAPI:
    """The application; ``rules_dir`` holds the extension rules a request may name; at
    most ``solves`` plans are proven at once, each for at most ``solve_seconds``."""
    rules = Path(rules_dir).resolve() if rules_dir else None
    runner: dict = {}

    @asynccontextmanager
    async def lifespan(app):
        runner["run"] = Runner(workers)
        runner["solves"] = asyncio.Semaphore(solves)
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

    def given(state: str | None = Query(None, description="a state in the paper's notation"),
              code: str | None = Query(None, description="a knot code (with code_format)"),
              code_format: str | None = Query(None, description="the code's format"),
              knot: str | None = Query(None, description="a bundled knot file's name")
              ) -> list[str]:
        """The state a request gives, as the command line's arguments."""
        return state_args(state, code, code_format, knot)

    Given = Depends(given)

    @app.get("/", include_in_schema=False)
    async def index():
        return FileResponse(STATIC / "index.html")

    app.mount("/static", StaticFiles(directory=STATIC), name="static")

    @app.get("/api/knots", summary="the bundled knot files (knotasp knots)")
    async def knots():
        return _answer(await run(["knots", "--format", "json"]))

    @app.get("/api/show", summary="a state's segments, faces and closure (knotasp show)")
    async def show(given_state: list[str] = Given):
        return _answer(await run(["show", *given_state,
                                  "--format", "json"]))

    @app.get("/api/identify", summary="the knot of the rope's closure (knotasp identify)")
    async def identify(given_state: list[str] = Given):
        return _answer(await run(["identify", *given_state,
                                  "--format", "json"]))

    @app.get("/api/draw", summary="the drawing as SVG (knotasp draw -o OUT.svg)")
    async def draw(given_state: list[str] = Given, segments: bool = True):
        argv = ["draw", *given_state]
        a = await run(argv + (["--segments"] if segments else []), ".svg")
        if a.status == 0 and a.file is not None:
            return JSONResponse({"svg": a.file})
        return _answer(a)

    @app.get("/api/next", summary="the states one operation makes "
                                  "(knotasp network --depth 1)")
    async def next_states(given_state: list[str] = Given, ops: str = "all",
                          rules: list[str] | None = Query(None)):
        return _answer(await run(["network", *given_state,
                                  "--depth", "1", "--ops", _bounded("ops", ops),
                                  *encoding_args(rules), "-q", "--format", "json"]))

    @app.get("/api/network", summary="the state transition network from the state "
                                     "(knotasp network)")
    async def network(given_state: list[str] = Given, ops: str = "raveling",
                      max_crossings: int | None = Query(None, ge=0, le=40),
                      depth: int | None = Query(None, ge=1, le=40),
                      rules: list[str] | None = Query(None)):
        argv = ["network", *given_state, "--ops",
                _bounded("ops", ops), *encoding_args(rules), "-q", "--format", "json"]
        if max_crossings is not None:
            argv += ["--max-crossings", str(max_crossings)]
        if depth is not None:
            argv += ["--depth", str(depth)]
        return _answer(await run(argv))

    @app.get("/api/draw.svg", summary="the drawing as an SVG image, for an <img> "
                                      "(knotasp draw -o OUT.svg)")
    async def draw_image(given_state: list[str] = Given, segments: bool = False):
        argv = ["draw", *given_state]
        a = await run(argv + (["--segments"] if segments else []), ".svg")
        if a.status == 0 and a.file is not None:
            return Response(a.file, media_type="image/svg+xml")
        return _answer(a)

    @app.get("/api/explain", summary="whether an operation applies, and why "
                                     "(knotasp explain --op)")
    async def explain(op: str, given_state: list[str] = Given, rules: list[str] | None = Query(None)):
        return _answer(await run(["explain", *given_state,
                                  "--op", _bounded("op", op), *encoding_args(rules),
                                  "--format", "json"]))

    @app.get("/api/ground", summary="the rules and their ground instances for the state "
                                    "(knotasp ground)")
    async def ground(given_state: list[str] = Given, ops: str = "all",
                     rules: list[str] | None = Query(None)):
        return _answer(await run(["ground", *given_state,
                                  "--ops", _bounded("ops", ops), *encoding_args(rules),
                                  "--format", "json"]))

    def solve_argv(path: str, goal_knot, ops, plans, rules_) -> list[str]:
        argv = [path, "--ops", _bounded("ops", ops), "--plans", str(plans),
                *encoding_args(rules_)]
        if goal_knot:
            argv += ["--goal-knot", _bounded("goal_knot", goal_knot)]
        return argv

    Plan = dict(state=Query(..., description="the initial state, in the paper's notation"),
                goal=Query(None, description="the goal state (default: the straight rope)"),
                goal_knot=Query(None, description="or any opening of this knot, e.g. 3_1 left"),
                fixed=Query(None, description="ends held by a fixture: left, right"),
                grasped=Query(None, description="ends grasped at the start: left, right"),
                manipulators=Query(None, ge=1, le=10))

    @app.get("/api/solve", summary="a plan, proven and ranked, streamed as server-sent "
                                   "events: progress lines, then the result (knotasp solve)")
    async def solve(request: Request, state: str = Plan["state"],
                    goal: str | None = Plan["goal"], goal_knot: str | None = Plan["goal_knot"],
                    fixed: list[str] | None = Plan["fixed"],
                    grasped: list[str] | None = Plan["grasped"],
                    manipulators: int | None = Plan["manipulators"], ops: str = "all",
                    plans: int = Query(3, ge=1, le=20), rules: list[str] | None = Query(None)):
        text = plan_task(state, goal, fixed, grasped, manipulators)
        folder = tempfile.mkdtemp(prefix="knotasp-plan-")
        path = os.path.join(folder, "classroom.yaml")
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
        board = os.path.join(folder, "storyboard.svg")
        argv = ["solve", *solve_argv(path, goal_knot, ops, plans, rules), "--draw", board,
                "--rope", "drawn", "--format", "json"]
        return StreamingResponse(_stream(request, argv, folder, path, board),
                                 media_type="text/event-stream",
                                 headers={"Cache-Control": "no-cache"})

    async def _stream(request, argv, folder, path, board):
        """The proof's progress, then its answer; the proof is stopped when the page
        goes away (closes the stream: cancel) or past the time limit."""
        t0 = time.monotonic()
        proc = None
        try:
            if runner["solves"].locked():
                yield _event("progress", {"line": "waiting for a free solver",
                                          "seconds": 0})
            async with runner["solves"]:
                proc = await asyncio.create_subprocess_exec(
                    sys.executable, "-m", "knotasp", *argv, stdout=asyncio.subprocess.PIPE,
                    stderr=asyncio.subprocess.PIPE,
                    env={**os.environ, "KNOTASP_PROGRESS": "lines"})
                out = asyncio.ensure_future(proc.stdout.read())
                err_lines = []
                while True:
                    left = solve_seconds - (time.monotonic() - t0)
                    if left <= 0:
                        proc.kill()
                        await proc.wait()
                        yield _event("error", {"error": {
                            "kind": "time-limit",
                            "message": f"the plan took more than {solve_seconds:.0f} s, "
                                       "this server's limit for one proof"}})
                        return
                    try:
                        raw = await asyncio.wait_for(proc.stderr.readline(), min(left, 1.0))
                    except asyncio.TimeoutError:
                        if await request.is_disconnected():  # the page went away
                            return
                        continue
                    if not raw:
                        break
                    line = raw.decode("utf-8", "replace").rstrip()
                    if line.startswith("progress: "):
                        yield _event("progress", {"line": line[len("progress: "):],
                                                  "seconds": round(time.monotonic() - t0, 1)})
                    else:
                        err_lines.append(line)
                status = await proc.wait()
                text = (await out).decode("utf-8", "replace")
            a = Answer(status, text.replace(path, "the plan"),
                       "\n".join(err_lines).replace(path, "the plan"))
            response = _answer(a)
            doc = json.loads(response.body)
            if response.status_code != 200:
                yield _event("error", doc)
                return
            if os.path.exists(board):
                with open(board, encoding="utf-8") as f:
                    doc["storyboard"] = f.read()
            doc["seconds"] = round(time.monotonic() - t0, 2)
            yield _event("result", doc)
        finally:
            # nothing awaited here: a stream the page closed is cancelled, and any await
            # would be cancelled again before the clean-up ends
            if proc is not None and proc.returncode is None:
                proc.kill()
            shutil.rmtree(folder, ignore_errors=True)

    @app.get("/api/why-optimal", summary="why the best plan is optimal "
                                         "(knotasp explain --why-optimal)")
    async def why_optimal(state: str = Plan["state"], goal: str | None = Plan["goal"],
                          fixed: list[str] | None = Plan["fixed"],
                          grasped: list[str] | None = Plan["grasped"],
                          manipulators: int | None = Plan["manipulators"], ops: str = "all",
                          rules: list[str] | None = Query(None)):
        text = plan_task(state, goal, fixed, grasped, manipulators)
        with tempfile.TemporaryDirectory(prefix="knotasp-plan-") as folder:
            path = os.path.join(folder, "classroom.yaml")
            with open(path, "w", encoding="utf-8") as f:
                f.write(text)
            a = await run(["explain", path, "--why-optimal", "--ops", _bounded("ops", ops),
                           *encoding_args(rules), "--format", "json"])
        return _answer(Answer(a.status, a.out.replace(path, "the plan"),
                              a.err.replace(path, "the plan")))

    @app.post("/api/from-curve", summary="an uploaded curve read as a state "
                                         "(knotasp from-curve)")
    async def from_curve(request: Request, points_format: str = "csv"):
        if points_format not in CURVE_SUFFIX:
            raise BadRequest(f"points_format is csv or json, not {points_format!r}")
        size = int(request.headers.get("content-length") or 0)
        if size > MAX_CURVE:
            raise BadRequest(f"the curve has {size} bytes, more than the {MAX_CURVE} this "
                             "server reads", "too-large")
        body = await request.body()
        if len(body) > MAX_CURVE:
            raise BadRequest(f"the curve is larger than the {MAX_CURVE} bytes this server "
                             "reads", "too-large")
        with tempfile.TemporaryDirectory(prefix="knotasp-curve-") as folder:
            path = os.path.join(folder, "curve" + CURVE_SUFFIX[points_format])
            with open(path, "wb") as f:
                f.write(body)
            a = await run(["from-curve", path, "--format", "json"])
        return _answer(Answer(a.status, a.out.replace(path, "the curve"),
                              a.err.replace(path, "the curve")))

    @app.get("/api/rules", summary="the extension rule files this server may use")
    async def rule_files():
        names = sorted(p.name for p in rules.glob("*.lp")) if rules else []
        return JSONResponse({"directory": str(rules) if rules else None, "files": names})

    return app
