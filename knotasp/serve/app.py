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
import contextlib
import json
import os
import shutil
import tempfile
import time
from pathlib import Path

import yaml

from fastapi import Depends, FastAPI, Query, Request
from fastapi.responses import FileResponse, JSONResponse, Response, StreamingResponse
from fastapi.staticfiles import StaticFiles

from .answers import Answers
from .answers import key as answer_key
from .first import draw_argv, identify_argv, next_argv, show_argv, warm_up
from .runner import Answer, Limits, Runner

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


def value(option: str, text: str) -> str:
    """``--option=TEXT``: a value joined to its option, so that the command line reads
    it as data even when it begins with ``-`` (never as an option of its own)."""
    return f"{option}={text}"


def unflagged(text: str) -> str:
    """A value given on its own (not joined to an option): one that begins with
    ``-`` gets a leading space, which every reader of a code ignores, so that the
    command line does not read it as an option."""
    return " " + text if text.startswith("-") else text


class Knots:
    """The knot files a request may name: the bundled ones, and the ``.yaml`` files of
    the folder the server was started with (``--knots DIR``); never another path."""

    def __init__(self, folder: str | None = None):
        self.folder = Path(folder).resolve() if folder else None

    def names(self) -> list[str]:
        """The knot files of the folder (not the bundled ones), by name."""
        if self.folder is None:
            return []
        return sorted(p.stem for p in self.folder.glob("*.yaml") if p.is_file())

    def path(self, name: str) -> str:
        """The command-line argument of the knot file ``name`` (a bare name, with or
        without ``.yaml``)."""
        from ..resources import bundled_knots
        stem = name[:-5] if name.endswith(".yaml") else name
        if self.folder is not None and stem and "/" not in stem and "\\" not in stem \
                and not stem.startswith("."):
            path = (self.folder / f"{stem}.yaml").resolve()
            if path.parent == self.folder and path.is_file():
                return str(path)
        if stem in bundled_knots():
            return stem
        where = " or of the server's knots folder" if self.folder else ""
        raise BadRequest(f"knot names a bundled knot{where}, not {name[:60]!r} (the "
                         "bundled knots are listed at /api/knots)", "missing-file")


def state_args(state: str | None, code: str | None, code_format: str | None,
               knot: str | None, knots: Knots | None = None) -> list[str]:
    """The command-line arguments that give a command its state; every value is data
    (:func:`value`), and ``knot`` names a knot file of ``knots``."""
    from ..model.formats import FORMATS
    given = [x is not None for x in (state, code, knot)]
    if sum(given) != 1:
        raise BadRequest("give a state as one of state, code (with code_format) or knot")
    if state is not None:
        return [value("--state", _bounded("state", state))]
    if code is not None:
        if code_format not in FORMATS:
            raise BadRequest(f"a code needs its code_format: {', '.join(FORMATS)}"
                             + (f", not {code_format[:40]!r}" if code_format else ""))
        return ["--code", code_format, unflagged(_bounded("code", code))]
    return [(knots or Knots()).path(_bounded("knot", knot))]


def _answer(a: Answer) -> JSONResponse:
    """A command's answer as HTTP: its JSON (200; exit status 1, nothing found, is an
    answer too), or its error message (400 for bad input, 500 otherwise); a command
    stopped at a bound of the server's is 413, with the bound named."""
    if a.limit is not None:
        return _error(a.limit, LIMIT_MESSAGES.get(a.limit, a.limit),
                      503 if a.limit == "server-stopping" else 413)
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


#: what a command stopped at one of the server's bounds is told
LIMIT_MESSAGES = {
    "time-limit": "the request took longer than this server gives one request "
                  "(knotasp serve --time); ask for less: a smaller state, fewer operations",
    "memory-limit": "the request needed more memory than this server gives one request "
                    "(knotasp serve --memory); ask for less: a smaller state, fewer operations",
    "client-gone": "the client went away before the answer",
    "server-stopping": "the server is stopping",
}

#: the largest curve a page may upload (bytes): 100 000 points of text
MAX_CURVE = 4_000_000
#: the curve formats ``from-curve`` reads, by the suffix it reads them by
CURVE_SUFFIX = {"csv": ".csv", "json": ".json"}

#: the ends of a rope, as a knot file names them
ENDS = ("left", "right")


def plan_task(state: str, goal: str | None, fixed: list[str] | None,
              grasped: list[str] | None, manipulators: int | None,
              name: str | None = None, via: list[str] | None = None) -> str:
    """A knot file for a plan the page asks for, as YAML text (the command line checks
    it as it checks any knot file)."""
    for which, ends in (("fixed", fixed), ("grasped", grasped)):
        bad = [e for e in ends or [] if e not in ENDS]
        if bad:
            raise BadRequest(f"{which} ends are left or right, not {bad[0]!r}")
    doc = {"name": name or "state", "initial": _bounded("state", state),
           "goal": _bounded("goal", goal) or "E_l-E_r", "fixed": list(fixed or []),
           "grasped": list(grasped or [])}
    if manipulators is not None:
        doc["manipulators"] = manipulators
    if via:
        if len(via) > MAX_VIA:
            raise BadRequest(f"via: at most {MAX_VIA} states")
        doc["via"] = [_bounded("via", v) for v in via]
    return yaml.safe_dump(doc, sort_keys=False)


#: the most via states a plan request may give (an exercise's moves so far)
MAX_VIA = 40


def _event(kind: str, data) -> bytes:
    return f"event: {kind}\ndata: {json.dumps(data)}\n\n".encode()


#: a light request (a state's facts, drawing or next states) with a state of at most
#: this many characters runs on the light workers (about 30 crossings), its answer
#: kept (:mod:`.answers`); others run on the heavy ones
LIGHT_TEXT = 400


#: the share of a proof's time limit after which its ranking by grasps stops (the rest
#: names, checks and draws the plans found)
RANKING_SHARE = 0.5


def create_app(rules_dir: str | None = None, workers: int = 2, solves: int = 2,
               solve_seconds: float = 120.0, knots_dir: str | None = None,
               limits: Limits = Limits(), light_workers: int = 2,
               exercises=(), warm: bool = False) -> FastAPI:
    """The application; ``rules_dir`` holds the extension rules a request may name and
    ``knots_dir`` the knot files, beside the bundled ones; at most ``solves`` plans are
    proven at once, each for at most ``solve_seconds``; every other command runs on
    one of ``workers`` worker processes (``light_workers`` more for a small state's
    facts and drawing) within ``limits``.  ``exercises`` are the Exercises page's
    (:mod:`.exercises`).  With ``warm``, the page's first answers of every knot file
    and of the states one operation makes from each are made when the server starts
    (:mod:`.first`; ``/api/status`` says when they are)."""
    rules = Path(rules_dir).resolve() if rules_dir else None
    knot_files = Knots(knots_dir)
    runner: dict = {}

    @contextlib.asynccontextmanager
    async def lifespan(app):
        runner["run"] = Runner(workers, light_workers, limits)
        runner["solves"] = asyncio.Semaphore(solves)
        runner["answers"] = app.state.answers = Answers()
        if warm:
            runner["warm"] = asyncio.ensure_future(warm_up(_ask, _starts(), _state_given))
        try:
            yield
        finally:
            if "warm" in runner:
                runner["warm"].cancel()
            await runner["run"].aclose()

    def _ask(argv: list[str], suffix: str | None):
        pool = runner["run"].light
        return runner["answers"](answer_key(argv, suffix),
                                 lambda gone: pool(argv, suffix, gone=gone))

    def _starts() -> list[list[str]]:
        from ..resources import bundled_knots
        return [state_args(None, None, None, name, knot_files)
                for name in [*bundled_knots(), *knot_files.names()]]

    def _state_given(notation: str) -> list[str]:
        return state_args(notation, None, None, None)

    app = FastAPI(title="knotasp", description=__doc__, lifespan=lifespan,
                  openapi_url="/api/openapi.json", docs_url=None, redoc_url=None)

    def stop() -> None:
        """Stop every command and proof at once (the server is stopping: a Ctrl-C);
        safe to call from a signal handler."""
        if "run" in runner:
            runner["run"].stop()

    app.state.stop = stop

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
                raise BadRequest(f"no rule file {name[:60]!r} in the server's rules "
                                 "directory")
            out += ["--encoding", str(path)]
        return out

    async def run(request: Request, argv: list[str], suffix: str | None = None,
                  light: bool = False) -> Answer:
        """``knotasp ARGV`` on a worker: a light one for a light request of a small
        state, stopped when the client goes."""
        small = all(len(a) <= LIGHT_TEXT for a in argv)
        if not (light and small):
            return await runner["run"].heavy(argv, suffix, gone=request.is_disconnected)
        pool = runner["run"].light
        return await runner["answers"](answer_key(argv, suffix),
                                       lambda gone: pool(argv, suffix, gone=gone),
                                       gone=request.is_disconnected)

    def given(state: str | None = Query(None, description="a state in the paper's notation"),
              code: str | None = Query(None, description="a knot code (with code_format)"),
              code_format: str | None = Query(None, description="the code's format"),
              knot: str | None = Query(None, description="a bundled knot file's name")
              ) -> list[str]:
        """The state a request gives, as the command line's arguments."""
        return state_args(state, code, code_format, knot, knot_files)

    Given = Depends(given)

    @app.get("/", include_in_schema=False)
    @app.get("/network", include_in_schema=False)
    @app.get("/plan", include_in_schema=False)
    @app.get("/rules", include_in_schema=False)
    @app.get("/exercises", include_in_schema=False)
    async def index():
        """The page, at the address of each of its tabs (the tab and its state are in
        the address: a link opens them)."""
        return FileResponse(STATIC / "index.html")

    listed = [e.to_json() for e in exercises]

    @app.get("/api/exercises", summary="the exercises the server was started with "
                                       "(knotasp serve --exercises FILE)")
    async def exercise_list():
        return {"exercises": listed}

    app.mount("/static", StaticFiles(directory=STATIC), name="static")

    @app.get("/api/status", summary="whether the page's first answers of the knot files "
                                    "are made yet (knotasp serve makes them as it starts)")
    async def status():
        task = runner.get("warm")
        if task is None:
            return {"first_answers": "not made ahead"}
        if not task.done():
            return {"first_answers": "being made"}
        if task.cancelled() or task.exception() is not None:
            return {"first_answers": "stopped"}
        return {"first_answers": "made", "asked": task.result()}

    @app.get("/api/knots", summary="the bundled knot files (knotasp knots)")
    async def knots(request: Request):
        return _answer(await run(request, ["knots", "--format", "json"], light=True))

    @app.get("/api/show", summary="a state's segments, faces and closure (knotasp show)")
    async def show(request: Request, given_state: list[str] = Given):
        return _answer(await run(request, show_argv(given_state), light=True))

    @app.get("/api/identify", summary="the knot of the rope's closure (knotasp identify)")
    async def identify(request: Request, given_state: list[str] = Given):
        return _answer(await run(request, identify_argv(given_state), light=True))

    async def drawing(request: Request, given_state: list[str], segments: bool) -> Answer:
        return await run(request, draw_argv(given_state, segments), ".svg", light=True)

    @app.get("/api/draw", summary="the drawing as SVG (knotasp draw -o OUT.svg)")
    async def draw(request: Request, given_state: list[str] = Given, segments: bool = True):
        a = await drawing(request, given_state, segments)
        if a.status == 0 and a.file is not None:
            return JSONResponse({"svg": a.file})
        return _answer(a)

    @app.get("/api/next", summary="the states one operation makes "
                                  "(knotasp network --depth 1)")
    async def next_states(request: Request, given_state: list[str] = Given,
                          ops: str = "all", rules: list[str] | None = Query(None)):
        return _answer(await run(request, next_argv(given_state, value(
            "--ops", _bounded("ops", ops)), encoding_args(rules)), light=True))

    @app.get("/api/network", summary="the state transition network from the state "
                                     "(knotasp network)")
    async def network(request: Request, given_state: list[str] = Given,
                      ops: str = "raveling",
                      max_crossings: int | None = Query(None, ge=0, le=40),
                      depth: int | None = Query(None, ge=1, le=40),
                      rules: list[str] | None = Query(None)):
        argv = ["network", *given_state, value("--ops", _bounded("ops", ops)),
                *encoding_args(rules), "--jobs", "1", "-q", "--format", "json"]
        if max_crossings is not None:
            argv += ["--max-crossings", str(max_crossings)]
        if depth is not None:
            argv += ["--depth", str(depth)]
        return _answer(await run(request, argv))

    @app.get("/api/draw.svg", summary="the drawing as an SVG image, for an <img> "
                                      "(knotasp draw -o OUT.svg)")
    async def draw_image(request: Request, given_state: list[str] = Given,
                         segments: bool = False):
        a = await drawing(request, given_state, segments)
        if a.status == 0 and a.file is not None:
            return Response(a.file, media_type="image/svg+xml")
        return _answer(a)

    @app.get("/api/explain", summary="whether an operation applies, and why "
                                     "(knotasp explain --op)")
    async def explain(request: Request, op: str, given_state: list[str] = Given,
                      rules: list[str] | None = Query(None)):
        return _answer(await run(request, [
            "explain", *given_state, value("--op", _bounded("op", op)),
            *encoding_args(rules), "--format", "json"]))

    @app.get("/api/ground", summary="the rules and their ground instances for the state "
                                    "(knotasp ground)")
    async def ground(request: Request, given_state: list[str] = Given, ops: str = "all",
                     rules: list[str] | None = Query(None)):
        return _answer(await run(request, [
            "ground", *given_state, value("--ops", _bounded("ops", ops)),
            *encoding_args(rules), "--format", "json"]))

    def solve_argv(path: str, goal_knot, ops, plans, rules_) -> list[str]:
        argv = [path, value("--ops", _bounded("ops", ops)), "--plans", str(plans),
                *encoding_args(rules_)]
        if goal_knot:
            argv.append(value("--goal-knot", _bounded("goal_knot", goal_knot)))
        return argv

    Plan = dict(state=Query(..., description="the initial state, in the paper's notation"),
                goal=Query(None, description="the goal state (default: the straight rope)"),
                goal_knot=Query(None, description="or any opening of this knot, e.g. 3_1 left"),
                fixed=Query(None, description="ends held by a fixture: left, right"),
                grasped=Query(None, description="ends grasped at the start: left, right"),
                manipulators=Query(None, ge=1, le=10),
                name=Query(None, max_length=40, pattern=r"^[A-Za-z0-9_ -]+$",
                           description="the task's name, as plans and storyboards show it "
                                       "(default: state)"),
                via=Query(None, description="states the plan passes through, in order "
                                            "(an exercise's moves, to grade them)"))

    @app.get("/api/solve", summary="a plan, proven and ranked, streamed as server-sent "
                                   "events: progress lines, then the result (knotasp solve)")
    async def solve(request: Request, state: str = Plan["state"],
                    goal: str | None = Plan["goal"], goal_knot: str | None = Plan["goal_knot"],
                    fixed: list[str] | None = Plan["fixed"],
                    grasped: list[str] | None = Plan["grasped"],
                    manipulators: int | None = Plan["manipulators"], ops: str = "all",
                    plans: int = Query(3, ge=1, le=20), rules: list[str] | None = Query(None),
                    name: str | None = Plan["name"], via: list[str] | None = Plan["via"],
                    max_steps: int | None = Query(None, ge=0, le=60)):
        text = plan_task(state, goal, fixed, grasped, manipulators, name, via)
        folder = tempfile.mkdtemp(prefix="knotasp-plan-")
        path = os.path.join(folder, "classroom.yaml")
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
        board = os.path.join(folder, "storyboard.svg")
        # ranking stops short of the server's limit, so that the page gets the best
        # plan found by then (marked as not proven) rather than nothing
        argv = ["solve", *solve_argv(path, goal_knot, ops, plans, rules), "--draw", board,
                "--rope", "drawn", "--format", "json",
                "--time-limit", f"{RANKING_SHARE * solve_seconds:g}"]
        if max_steps is not None:
            argv += ["--max-steps", str(max_steps)]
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
                if runner["run"].stopping:
                    return
                proc = await runner["run"].start_proof(
                    argv, {**os.environ, "KNOTASP_PROGRESS": "lines"})
                out = asyncio.ensure_future(proc.stdout.read())
                err_lines = []
                while True:
                    left = solve_seconds - (time.monotonic() - t0)
                    if runner["run"].stopping:
                        yield _event("error", {"error": {
                            "kind": "server-stopping",
                            "message": LIMIT_MESSAGES["server-stopping"]}})
                        return
                    if left <= 0:
                        runner["run"].end_proof(proc)
                        out.cancel()
                        yield _event("error", {"error": {
                            "kind": "time-limit",
                            "message": f"the plan took more than {solve_seconds:.0f} s, "
                                       "this server's limit for one proof"}})
                        return
                    try:
                        raw = await asyncio.wait_for(proc.stderr.readline(), min(left, 0.25))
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
            if proc is not None:
                runner["run"].end_proof(proc)
            shutil.rmtree(folder, ignore_errors=True)

    @app.get("/api/why-optimal", summary="why the best plan is optimal "
                                         "(knotasp explain --why-optimal)")
    async def why_optimal(request: Request, state: str = Plan["state"], goal: str | None = Plan["goal"],
                          fixed: list[str] | None = Plan["fixed"],
                          grasped: list[str] | None = Plan["grasped"],
                          manipulators: int | None = Plan["manipulators"], ops: str = "all",
                          rules: list[str] | None = Query(None)):
        text = plan_task(state, goal, fixed, grasped, manipulators)
        with tempfile.TemporaryDirectory(prefix="knotasp-plan-") as folder:
            path = os.path.join(folder, "classroom.yaml")
            with open(path, "w", encoding="utf-8") as f:
                f.write(text)
            a = await run(request, ["explain", path, "--why-optimal",
                                    value("--ops", _bounded("ops", ops)),
                                    *encoding_args(rules), "--format", "json"])
        return _answer(Answer(a.status, a.out.replace(path, "the plan"),
                              a.err.replace(path, "the plan")))

    @app.post("/api/from-curve", summary="an uploaded curve read as a state "
                                         "(knotasp from-curve)")
    async def from_curve(request: Request, points_format: str = "csv"):
        if points_format not in CURVE_SUFFIX:
            raise BadRequest(f"points_format is csv or json, not {points_format!r}")
        length = request.headers.get("content-length") or "0"
        if not (length.isascii() and length.isdigit()):
            raise BadRequest(f"content-length is a number of bytes, not {length[:20]!r}")
        size = int(length[:20])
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
            a = await run(request, ["from-curve", path, "--format", "json"])
        return _answer(Answer(a.status, a.out.replace(path, "the curve"),
                              a.err.replace(path, "the curve")))

    @app.get("/api/rules", summary="the extension rule files this server may use")
    async def rule_files():
        names = sorted(p.name for p in rules.glob("*.lp")) if rules else []
        return JSONResponse({"directory": str(rules) if rules else None, "files": names})

    return app
