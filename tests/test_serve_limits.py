"""The classroom server under outside use (docs/classroom.md, "Limits"): every value
is data, never an option; only bundled knots and the server's own knot folder are
read; every command has a time limit and a memory bound and is served beside the
light requests; a Ctrl-C stops it at once with no traceback; a proof past its limit
frees its solver and leaves no process behind."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.parse
import urllib.request
from pathlib import Path

import pytest

from conftest import long_state

pytest.importorskip("fastapi")

from knotasp.serve.local import free_port, serving  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_lifetime import alive, descendants, ended_within  # noqa: E402

#: 199 kinks: 2.6 KB of notation, under the server's 4,000 characters, whose
#: network, explanation and drawing take gigabytes without a bound
KINKS = "E_l-" + "".join(f"C{i}+a-C{i}+b-" for i in range(1, 200)) + "E_r"


def get(url: str, path: str, params: dict, timeout: float = 300):
    """(status, JSON answer) of a GET."""
    q = urllib.parse.urlencode(params, doseq=True)
    try:
        with urllib.request.urlopen(f"{url}api/{path}?{q}", timeout=timeout) as r:
            return r.status, r.read().decode()
    except urllib.error.HTTPError as e:
        return e.code, e.read().decode()


def no_traceback(log: Path) -> None:
    text = log.read_text(errors="replace")
    assert "Traceback" not in text and "Exception in ASGI" not in text, text


@pytest.fixture(scope="module")
def limited(tmp_path_factory):
    """A server started in a folder holding a secret file, with a knots folder of its
    own, short bounds, and its log kept."""
    folder = tmp_path_factory.mktemp("cwd")
    (folder / "secret.yaml").write_text("initial: E_l-E_r\napi_key: hunter2\n")
    (folder / "notes.txt").write_text("api_key: hunter2\n")
    knots = tmp_path_factory.mktemp("knots")
    (knots / "lesson.yaml").write_text("name: lesson\ninitial: E_l-C1+a-C1+b-E_r\n"
                                       "goal: E_l-E_r\n")
    log = folder / "server.log"
    with open(log, "w") as f, serving("--knots", str(knots), "--time", "20", "--memory",
                                      "1536", log=f, cwd=folder) as url:
        yield url, log


#: the values of the fuzzed query parameters: options, paths, a huge state
HOSTILE = ["-h", "--help", "--version", "-o/tmp/x.svg", "--encoding=/etc/passwd",
           "secret.yaml", "notes.txt", "../secret.yaml", "/etc/passwd", "secret"]


def _routes(url: str) -> dict:
    """The GET routes of the OpenAPI description, each with its query parameters."""
    doc = json.loads(urllib.request.urlopen(url + "api/openapi.json").read())
    out = {}
    for path, item in doc["paths"].items():
        if "get" in item:
            out[path[len("/api/"):]] = [p["name"] for p in item["get"].get("parameters", [])]
    return out


#: a valid value of each parameter, so that one value at a time is hostile
VALID = {"knot": "fig2", "op": "RO_I(C1)", "ops": "raveling", "state": "E_l-C1+a-C1+b-E_r",
         "code_format": "pd", "code": "X[1,2,2,1]", "goal": "E_l-E_r", "goal_knot": "3_1"}


def test_every_value_of_every_route_is_data(limited):
    """Values that look like options or paths, sent as each parameter of each documented
    route: a 4xx with a message, never a 500, and nothing of the secret file."""
    url, log = limited
    routes = _routes(url)
    assert {"show", "identify", "draw", "next", "network", "explain", "ground", "solve",
            "why-optimal", "draw.svg"} <= set(routes)
    sent = 0
    for route, params in routes.items():
        for name in params:
            if name not in VALID:
                continue
            for bad in HOSTILE:
                base = {"state": VALID["state"]} if name not in ("state", "knot", "code",
                                                                "code_format") else {}
                if name == "code_format":
                    base = {"code": VALID["code"]}
                if name == "code":
                    base = {"code_format": "pd"}
                if "op" in params and name != "op":
                    base["op"] = VALID["op"]
                status, text = get(url, route, {**base, name: bad})
                assert status < 500, (route, name, bad, text)
                assert "hunter2" not in text, (route, name, bad)
                if route != "solve":
                    assert 400 <= status < 500 or name in ("ops", "goal_knot"), \
                        (route, name, bad, status)
                sent += 1
    assert sent > 100
    no_traceback(log)


def test_knot_names_a_bundled_knot_or_the_servers_knot_folder(limited):
    url, _ = limited
    for name in ("secret.yaml", "secret", "notes.txt", "../cwd/secret", "/etc/hostname"):
        status, text = get(url, "show", {"knot": name})
        assert status == 400 and "bundled knot" in text and "hunter2" not in text
    status, text = get(url, "show", {"knot": "lesson"})
    assert status == 200 and json.loads(text)["notation"] == "E_l-C1+a-C1+b-E_r"
    assert get(url, "show", {"knot": "overhand"})[0] == 200


def test_heavy_requests_are_bounded_and_light_ones_served_beside_them(tmp_path):
    """Two heavy requests of 199 kinks each end with a 413 that names the bound it
    broke; while both run, light requests are answered (no clock: the heavy ones are
    seen still running when each light answer comes)."""
    log = tmp_path / "server.log"
    with open(log, "w") as f, serving("--time", "60", "--memory", "1024", log=f) as url:
        heavy = {}

        def ask(route):
            heavy[route] = get(url, route, {"state": KINKS, "op": "RO_I(C1)"})

        threads = [threading.Thread(target=ask, args=(r,)) for r in ("next", "explain")]
        for t in threads:
            t.start()
        served = 0
        while served < 3 and any(t.is_alive() for t in threads):
            status, text = get(url, "show", {"knot": "kink"})
            assert status == 200
            if any(t.is_alive() for t in threads):
                served += 1
        for t in threads:
            t.join()
        assert served >= 1, "no light request was answered while the heavy ones ran"
        for route, (status, text) in heavy.items():
            assert status == 413, (route, text)
            kind = json.loads(text)["error"]["kind"]
            assert kind in ("memory-limit", "time-limit"), text
        status, text = get(url, "draw", {"state": KINKS})
        assert status in (200, 413)
        assert get(url, "show", {"knot": "kink"})[0] == 200  # served after them
    no_traceback(log)


def test_a_request_past_its_time_limit_is_stopped(tmp_path):
    log = tmp_path / "server.log"
    with open(log, "w") as f, serving("--time", "1", log=f) as url:
        status, text = get(url, "network", {"knot": "overhand", "ops": "all",
                                            "max_crossings": 6})
        assert status == 413 and json.loads(text)["error"]["kind"] == "time-limit"
        assert get(url, "show", {"knot": "kink"})[0] == 200
    no_traceback(log)


def _sse(url: str, params: dict, timeout: float = 300) -> list:
    q = urllib.parse.urlencode(params)
    with urllib.request.urlopen(f"{url}api/solve?{q}", timeout=timeout) as r:
        text = r.read().decode()
    events = []
    for block in text.split("\n\n"):
        lines = dict(x.split(": ", 1) for x in block.splitlines() if ": " in x)
        if "event" in lines:
            events.append((lines["event"], json.loads(lines["data"])))
    return events


def test_a_proof_past_the_limit_frees_its_solver_and_leaves_no_process(tmp_path):
    """One solver, a proof with its pool forced: at the limit the page is told, the
    proof and its pool are gone, and the next proof gets the solver."""
    log = tmp_path / "server.log"
    info = {}
    with open(log, "w") as f, serving("--solves", "1", "--solve-time", "6", log=f,
                                      server=info, env={"KNOTASP_WARM_ATOMS": "0"}) as url:
        server = info["proc"].pid
        before = descendants(server)
        seen: set = set()
        watching = True

        def watch():
            while watching:
                seen.update(descendants(server))
                time.sleep(0.1)

        watcher = threading.Thread(target=watch)
        watcher.start()
        events = _sse(url, {"state": long_state(), "plans": 1})
        watching = False
        watcher.join()
        assert events[-1][0] == "error" and events[-1][1]["error"]["kind"] == "time-limit"
        started = seen - before
        assert len(started) >= 3  # the proof, its forkserver and workers
        assert ended_within(started, 5.0) == set()
        events = _sse(url, {"state": "E_l-C1+a-C1+b-E_r"})
        assert events[-1][0] == "result"
    no_traceback(log)


def test_ctrl_c_stops_the_server_at_once_with_no_traceback(tmp_path):
    """Ctrl-C (SIGINT to the server's process group) while heavy requests and a proof
    run: the server ends (status 130), its requests are answered, nothing it started
    is left."""
    log = tmp_path / "server.log"
    info = {}
    answers = []
    with open(log, "w") as f, serving("--time", "120", log=f, server=info) as url:
        proc = info["proc"]

        def ask(route):
            answers.append(get(url, route, {"state": KINKS, "op": "RO_I(C1)"})[0])

        def plan():
            try:
                answers.append(_sse(url, {"state": long_state()})[-1][0])
            except OSError as e:
                answers.append(str(e))

        threads = [threading.Thread(target=ask, args=(r,)) for r in ("next", "explain")]
        threads.append(threading.Thread(target=plan))
        for t in threads:
            t.start()
        deadline = time.monotonic() + 60
        while len(descendants(proc.pid)) < 4:  # two workers, a proof, a light worker
            assert time.monotonic() < deadline, descendants(proc.pid)
            time.sleep(0.1)
        time.sleep(1.0)
        started = descendants(proc.pid)
        os.killpg(proc.pid, signal.SIGINT)
        proc.wait(timeout=30)
        for t in threads:
            t.join(timeout=30)
    assert proc.returncode == 130
    assert ended_within(started, 5.0) == set()
    assert sorted(map(str, answers))[:2] == ["503", "503"], answers
    text = log.read_text()
    assert "KeyboardInterrupt" not in text
    no_traceback(log)


def test_a_port_in_use_or_a_bad_host_is_bad_input():
    import socket
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen()
        port = s.getsockname()[1]
        r = subprocess.run([sys.executable, "-m", "knotasp", "serve", "--port", str(port)],
                           capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and "Address already in use" in r.stderr
    assert "classroom is at" not in r.stderr and "Traceback" not in r.stderr
    r = subprocess.run([sys.executable, "-m", "knotasp", "serve", "--host", "no.such.invalid",
                        "--port", str(free_port())], capture_output=True, text=True,
                       timeout=60)
    assert r.returncode == 2 and "--host no.such.invalid" in r.stderr
    assert not alive([])


def test_a_client_that_goes_away_stops_its_command(tmp_path):
    """A heavy request whose client closes the connection: its worker is killed (the
    command does not run on to its time limit), and the server answers the next."""
    import socket
    log = tmp_path / "server.log"
    info = {}
    with open(log, "w") as f, serving("--time", "600", log=f, server=info) as url:
        server = info["proc"].pid
        host, port = urllib.parse.urlsplit(url).netloc.split(":")
        q = urllib.parse.urlencode({"state": KINKS, "op": "RO_I(C1)"})
        sock = socket.create_connection((host, int(port)), timeout=60)
        sock.sendall(f"GET /api/explain?{q} HTTP/1.1\r\nHost: {host}\r\n\r\n".encode())
        deadline = time.monotonic() + 60
        while not descendants(server) and time.monotonic() < deadline:
            time.sleep(0.1)
        time.sleep(2.0)  # the worker is at work
        workers = descendants(server)
        assert workers
        sock.close()  # the client goes away
        assert ended_within(workers, 30.0) == set()
        assert get(url, "show", {"knot": "kink"})[0] == 200
    no_traceback(log)


def test_past_the_limit_a_proof_gives_the_best_plans_ranked_by_then(tmp_path):
    """A proof whose ranking by grasps outlasts the server's limit (a 14-crossing state,
    20 plans, a 40 s limit, and a rule on the grasps, so that #minimize ranks them: it
    takes more than a minute): the ranking stops at
    half the limit, and the answer is the plans ranked by then, marked so (the page
    says "not proven best"), not an error."""
    from knotasp.rules.sampling import random_state
    state = random_state(14, 2).notation()
    rules = tmp_path / "rules"
    rules.mkdir()
    # a rule on the grasps (that rules out nothing): the ranking is #minimize's
    (rules / "grasp_rule.lp").write_text(":- use(S,one(K,_,_)), K < 0.\n")
    with serving("--solve-time", "40", "--rules", str(rules)) as url:
        events = _sse(url, {"state": state, "ops": "raveling", "plans": 20,
                            "rules": "grasp_rule.lp"})
    kind, doc = events[-1]
    assert kind == "result", doc
    assert doc["ranking_stopped"] and 1 <= len(doc["plans"]) < 20
