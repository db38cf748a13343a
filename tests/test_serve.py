"""The classroom (knotasp serve, docs/classroom.md): its JSON API answers as the command
line's --format json does, bad input is a 400 with the command line's message, and the
page works in a real headless Chromium."""

from __future__ import annotations

import json
import shutil
import sys
from pathlib import Path

import pytest

pytest.importorskip("fastapi")
from fastapi.testclient import TestClient  # noqa: E402

from knotasp.serve.app import create_app  # noqa: E402
from knotasp.serve.local import plan_task, show_knot  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "bench"))
sys.path.insert(0, str(ROOT / "tests"))
FIG2 = "E_l-C1+a-C2+b-C3-b-C4-a-C5+a-C1+b-C2+a-C5+b-C4-b-C3-a-E_r"


@pytest.fixture(scope="module")
def client(tmp_path_factory):
    rules = tmp_path_factory.mktemp("rules")
    (rules / "nothing.lp").write_text("% no rule\n", encoding="utf-8")
    with TestClient(create_app(str(rules), workers=1)) as c:
        yield c


def _cli_json(cli, *args):
    r = cli(*args, "--format", "json")
    return json.loads(r.out)


def test_the_api_answers_as_the_command_line(client, cli):
    for path, args in (("show", ("show", "fig2")), ("identify", ("identify", "fig2"))):
        r = client.get(f"/api/{path}", params={"knot": "fig2"})
        assert r.status_code == 200 and r.json() == _cli_json(cli, *args)
    r = client.get("/api/next", params={"state": FIG2, "ops": "raveling"})
    assert r.json() == _cli_json(cli, "network", "--state", FIG2, "--depth", "1", "-q")
    r = client.get("/api/explain", params={"state": FIG2, "op": "RO_IV(C3)"})
    assert r.json() == _cli_json(cli, "explain", "--state", FIG2, "--op", "RO_IV(C3)")
    assert r.json()["applies"] is True
    svg = client.get("/api/draw", params={"knot": "kink"}).json()["svg"]
    assert svg.lstrip().startswith("<?xml") and "<svg" in svg
    assert "openapi" in client.get("/api/openapi.json").json()


@pytest.mark.parametrize("params, message", [
    ({"path": "show", "state": "E_l-C1+a-E_r"}, "met once"),
    ({"path": "show", "state": "E_l-C1+a-C1+a-E_r"}, "two 'a' layers"),
    ({"path": "show", "code": "X[1,2,3]", "code_format": "pd"}, "4 arcs"),
    ({"path": "show", "code": "X[1,2,3]"}, "code_format"),
    ({"path": "show"}, "give a state"),
    ({"path": "show", "knot": "../etc/passwd"}, "knot names a bundled knot"),
    ({"path": "show", "knot": "no-such-knot"}, "knot names a bundled knot"),
    ({"path": "explain", "knot": "fig2", "op": "RO_IV(3)"}, "written C3"),
    ({"path": "next", "knot": "fig2", "ops": "frobnicate"}, "frobnicate"),
    ({"path": "next", "knot": "fig2", "rules": "../x.lp"}, "no rule file"),
    ({"path": "show", "state": "E_l-" + "C1+a-" * 2000 + "E_r"}, "more than the"),
])
def test_bad_input_is_a_400_with_the_command_lines_message(client, params, message):
    path = params.pop("path")
    r = client.get(f"/api/{path}", params=params)
    assert r.status_code == 400, r.text
    err = r.json()["error"]
    assert message in err["message"] and "Traceback" not in r.text


def _events(text: str) -> list[tuple[str, dict]]:
    out = []
    for block in text.strip().split("\n\n"):
        kind = next(x[7:] for x in block.splitlines() if x.startswith("event: "))
        data = next(x[6:] for x in block.splitlines() if x.startswith("data: "))
        out.append((kind, json.loads(data)))
    return out


def test_a_plan_streams_its_progress_then_the_solve_answer(client, cli, tmp_path):
    overhand = "E_l-C1+a-C2+b-C3+a-C1+b-C2+a-C3+b-E_r"
    r = client.get("/api/solve", params={"state": overhand, "fixed": "left",
                                         "grasped": "right", "manipulators": 3})
    events = _events(r.text)
    assert [k for k, _ in events[:-1]] == ["progress"] * (len(events) - 1) and events[:-1]
    kind, doc = events[-1]
    assert kind == "result" and doc["storyboard"].lstrip().startswith("<?xml")
    want = _cli_json(cli, "solve", "overhand", "--plans", "3")
    assert [p["operations"] for p in doc["plans"]] == [p["operations"] for p in want["plans"]]
    assert [[g["segment"] for st in p["steps"] for g in st["grasps"]] for p in doc["plans"]] \
        == [[g["segment"] for st in p["steps"] for g in st["grasps"]] for p in want["plans"]]
    why = client.get("/api/why-optimal", params={"state": overhand, "fixed": "left",
                                                 "grasped": "right", "manipulators": 3})
    assert why.json()["separated_by"] == "realizability"
    bad = _events(client.get("/api/solve", params={"state": overhand,
                                                   "goal": "E_l-C1+a-E_r"}).text)
    assert bad[-1][0] == "error" and "met once" in bad[-1][1]["error"]["message"]
    assert client.get("/api/solve", params={"state": overhand,
                                            "fixed": "middle"}).status_code == 400


def test_a_proof_past_the_time_limit_is_stopped(tmp_path):
    """One proof may not hold a solver longer than the server's limit: it is killed and
    the page told why."""
    from network_bench import random_state
    big = random_state(14, 7).notation()
    with TestClient(create_app(workers=1, solve_seconds=1.0)) as c:
        events = _events(c.get("/api/solve", params={"state": big}).text)
    assert events[-1][0] == "error"
    assert events[-1][1]["error"]["kind"] == "time-limit"


def test_the_bad_knot_states_of_the_command_lines_tests_are_400s(client):
    """The knot-file cases of tests/test_cli_show.py whose states are bad, sent as the
    plan page sends a task: each is refused with the command line's message."""
    import yaml
    from test_cli_show import BAD
    sent = 0
    for case, (text, message, _) in BAD.items():
        try:
            doc = yaml.safe_load(text)
        except yaml.YAMLError:
            continue
        if set(doc) - {"name", "initial", "goal"}:
            continue  # a knot file's own keys: the page writes those itself
        r = client.get("/api/show", params={"state": doc["initial"]})
        events = _events(client.get("/api/solve", params={"state": doc["initial"],
                                                          "goal": doc["goal"]}).text)
        kind, err = events[-1]
        assert kind == "error" and message in err["error"]["message"], (case, err)
        assert "Traceback" not in json.dumps(err)
        if r.status_code == 400:  # a bad initial state: show refuses it too
            assert message in r.json()["error"]["message"], case
        sent += 1
    assert sent >= 7


def test_an_uploaded_curve_is_read_as_from_curve_reads_it(client, cli):
    text = (ROOT / "docs" / "examples" / "trefoil-open.csv").read_text()
    r = client.post("/api/from-curve", content=text)
    want = _cli_json(cli, "from-curve", str(ROOT / "docs" / "examples" / "trefoil-open.csv"))
    assert r.status_code == 200 and r.json()["state"] == want["state"]
    r = client.post("/api/from-curve", content="1,2\n3,4\n")
    assert r.status_code == 400 and "Traceback" not in r.text
    r = client.post("/api/from-curve?points_format=npy", content=b"x")
    assert r.status_code == 400


def test_rules_come_from_the_servers_directory_only(client):
    assert client.get("/api/rules").json()["files"] == ["nothing.lp"]
    r = client.get("/api/next", params={"knot": "kink", "rules": "nothing.lp"})
    assert r.status_code == 200


# -- the page in a real browser -------------------------------------------------------
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")


@pytest.fixture(scope="module")
def server():
    from knotasp.serve.local import serving
    with serving() as url:
        yield url


def test_a_page_that_goes_away_stops_its_proof(server):
    """Closing the stream of a plan (the page's Cancel) stops the proof: the server's
    solver process ends and its task folder is removed."""
    import glob
    import socket
    import tempfile
    import time
    import urllib.parse
    from network_bench import random_state
    pattern = str(Path(tempfile.gettempdir()) / "knotasp-plan-*")
    state = random_state(14, 11).notation()  # no other test plans it

    def ours() -> set:  # the task folders of this test's plan (other tests plan too)
        found = set()
        for folder in glob.glob(pattern):
            try:
                if state in (Path(folder) / "classroom.yaml").read_text():
                    found.add(folder)
            except OSError:
                pass
        return found

    q = urllib.parse.urlencode({"state": state})
    host, port = urllib.parse.urlsplit(server).netloc.split(":")
    sock = socket.create_connection((host, int(port)), timeout=120)
    sock.sendall(f"GET /api/solve?{q} HTTP/1.1\r\nHost: {host}\r\n\r\n".encode())
    got = b""
    while b"event: progress" not in got:
        got += sock.recv(4096)
    assert len(ours()) == 1
    sock.close()  # the page goes away
    for _ in range(600):
        if not ours():
            break
        time.sleep(0.1)
    assert not ours()


def test_serving_beyond_this_machine_warns(monkeypatch, capsys):
    import uvicorn
    from knotasp.launch import main
    from knotasp.serve.local import free_port
    seen = {}

    def served(self, sockets=None):
        seen["host"] = sockets[0].getsockname()[0]
        for s in sockets:
            s.close()

    monkeypatch.setattr(uvicorn.Server, "run", served)
    monkeypatch.setattr(sys, "argv", ["knotasp", "serve", "--host", "0.0.0.0",
                                      "--port", str(free_port())])
    assert main() == 0
    err = capsys.readouterr().err
    assert seen["host"] == "0.0.0.0" and "warning: serving on 0.0.0.0" in err
    monkeypatch.setattr(sys, "argv", ["knotasp", "serve", "--port", str(free_port())])
    assert main() == 0 and seen["host"] == "127.0.0.1"
    assert "warning" not in capsys.readouterr().err
    monkeypatch.setattr(sys, "argv", ["knotasp", "serve", "--rules", "/no/such/dir"])
    assert main() == 2 and "no such directory" in capsys.readouterr().err


@pytest.fixture(scope="module")
def browser():
    if CHROMIUM is None:
        pytest.skip("no Chromium on this machine (Debian: apt-get install chromium)")
    sync_api = pytest.importorskip("playwright.sync_api")
    with sync_api.sync_playwright() as p:
        from knotasp.serve.local import CHROMIUM_ARGS
        b = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        yield b
        b.close()


@pytest.mark.parametrize("size", [(1280, 800), (1024, 768)])
def test_the_tutorial_in_a_browser(server, browser, size, tmp_path):
    """Fig. 2 from the bundled knots, its drawing; RO_IV(C3) applied by a click and the
    new drawing; why it applies; undo back to Fig. 2."""
    page = browser.new_page(viewport={"width": size[0], "height": size[1]})
    page.set_default_timeout(60_000)
    page.goto(server)
    show_knot(page, "fig2")
    assert page.inner_text("#notation") == FIG2
    assert "unknot" in page.inner_text("#facts")
    first = page.inner_html("#drawing")
    page.screenshot(path=str(tmp_path / "fig2.png"))
    page.click("button[data-op='RO_IV(C3)']")
    page.wait_for_function("document.querySelectorAll('#breadcrumb li').length == 2")
    after = page.inner_text("#notation")
    assert after != FIG2 and after.count("C") == 8  # four crossings
    assert page.inner_html("#drawing") != first
    page.click("button[aria-label='why RO_II(C3,C4) applies']")
    page.wait_for_function("document.getElementById('why').textContent.includes('applies')")
    assert "ops/ravel_ii.lp" in page.inner_text("#why")
    page.fill("#why-input", "RO_I(C1)")
    page.press("#why-input", "Enter")  # the keyboard works as the button does
    page.wait_for_function("document.getElementById('why').textContent.includes('RO_I(C1)')")
    assert "does not apply" in page.inner_text("#why")
    page.click("#undo-button")
    page.wait_for_function(f"document.getElementById('notation').textContent == '{FIG2}'")
    assert page.is_disabled("#undo-button")
    # the rules page: the rules that derive the operations that apply, marked, with
    # their ground instances for Fig. 2
    page.click("#tab-rules")
    page.wait_for_selector("#rules .rule.derives")
    marked = page.locator("#rules .rule.derives").all_inner_texts()
    assert any(m.startswith("ops/ravel_iv.lp:13") and "ro_iv(right,3)" in m for m in marked)
    assert any(m.startswith("ops/ravel_ii.lp:16") and "ro_ii(4,8)" in m for m in marked)
    # each file opens with its own comment, which says what it defines
    headers = page.locator("#rules pre.header").all_inner_texts()
    assert any(h.startswith("ravel_ii.lp -- RO_II") for h in headers)
    page.close()


def test_the_rules_of_one_operation(server, browser):
    """From an operation on the State page to the rules that derive it: the Rules page
    keeps those alone, its address names the operation, and an operation that does
    not apply shows the rules whose preconditions fail."""
    page = browser.new_page()
    page.set_default_timeout(60_000)
    page.goto(server)
    page.wait_for_function("Number(document.body.dataset.opened || 0) > 0")  # Fig. 2
    page.click("button[aria-label='the rules that derive RO_II(C4,C5)']")
    page.wait_for_function("document.getElementById('rules-summary').textContent"
                           ".includes('RO_II(C4,C5)')")
    assert page.url.split("?")[0].endswith("/rules") and "op=RO_II" in page.url
    assert "applies, by the rules below" in page.inner_text("#rules-summary")
    shown = page.locator("#rules .rule").all_inner_texts()
    assert shown and all(r.startswith("ops/ravel_ii.lp:") for r in shown), shown
    assert any(r.startswith("ops/ravel_ii.lp:16") and "ro_ii(4,8)" in r for r in shown)
    page.fill("#rules-op", "RO_II(C3,C4)")
    page.press("#rules-op", "Enter")
    page.wait_for_function("document.getElementById('rules-summary').textContent"
                           ".includes('RO_II(C3,C4)')")
    assert "does not apply" in page.inner_text("#rules-summary")
    assert page.locator("#rules .rule").count() >= 1
    page.go_back()
    page.wait_for_function("document.getElementById('rules-op').value == 'RO_II(C4,C5)'")
    page.close()


def test_the_network_and_a_plan_in_a_browser(server, browser):
    """The network of Fig. 2 drawn in rows, a node clicked opens its state; the overhand
    planned with its fixture, its grasped end and 3 manipulators shows the paper's
    Table 2 plan 1 first, its storyboard, and why it is optimal."""
    page = browser.new_page(viewport={"width": 1280, "height": 800})
    page.set_default_timeout(90_000)
    page.goto(server)
    show_knot(page, "fig2")
    page.click("#tab-network")
    page.click("#network-button")
    page.wait_for_selector("#network g.node")
    assert page.inner_text("#network-summary").startswith("14 states")
    # Fig. 6's layout: rows by crossing count, every edge an arrow coloured by its
    # operation's type, routed around the boxes it does not join, and a legend
    layout = page.evaluate("""() => {
        const box = (g) => { const r = g.querySelector('rect');
            return {x: +r.getAttribute('x'), y: +r.getAttribute('y'),
                    w: +r.getAttribute('width'), h: +r.getAttribute('height'),
                    n: +g.querySelector('text.name').textContent.match(/\\((\\d+)\\)/)[1],
                    id: g.querySelector('text.name').textContent.split(' ')[0]}; };
        const nodes = [...document.querySelectorAll('#network g.node')].map(box);
        const edges = [...document.querySelectorAll('#network polyline.edge')].map((e) => ({
            pts: e.getAttribute('points').split(' ').map((p) => p.split(',').map(Number)),
            stroke: e.getAttribute('stroke'), marker: e.getAttribute('marker-end'),
            ends: e.querySelector('title').textContent.split(':')[0].split(' → ')}));
        const legend = [...document.querySelectorAll('#network-legend li')].map((l) => l.textContent);
        const labels = document.querySelectorAll('#network text.edge-label').length;
        return {nodes, edges, legend, labels};
    }""")
    rows = {}
    for n in layout["nodes"]:
        rows.setdefault(n["n"], set()).add(n["y"])
    assert all(len(ys) == 1 for ys in rows.values()), rows          # one row per count
    ys = [min(rows[n]) for n in sorted(rows, reverse=True)]
    assert ys == sorted(ys)                                          # more crossings higher
    assert len(layout["edges"]) >= 13 and layout["labels"] >= 13
    assert all(e["marker"] and e["marker"].startswith("url(#arrow-") for e in layout["edges"])
    assert len({e["stroke"] for e in layout["edges"]}) >= 2
    assert any("type II" in x for x in layout["legend"]) and \
        any("type IV" in x for x in layout["legend"])

    def crosses(p, q, b):   # an axis-parallel piece of an edge through a box's inside
        (x1, y1), (x2, y2) = p, q
        return (min(x1, x2) < b["x"] + b["w"] - 1 and max(x1, x2) > b["x"] + 1
                and min(y1, y2) < b["y"] + b["h"] - 1 and max(y1, y2) > b["y"] + 1)
    for e in layout["edges"]:
        for b in layout["nodes"]:
            if b["id"] in e["ends"]:
                continue
            assert not any(crosses(p, q, b) for p, q in zip(e["pts"], e["pts"][1:])), (e, b)
    node = page.locator("#network g.node").nth(3)
    target = node.get_attribute("data-state")
    node.click()
    page.wait_for_function("document.querySelectorAll('#breadcrumb li').length == 2")
    assert page.is_visible("#page-state") and page.inner_text("#notation") == target
    show_knot(page, "overhand")
    plan_task(page, fixed="left", grasped="right", manipulators=3)
    page.wait_for_selector("#plan-result:not([hidden])")
    first = page.inner_text("#plan-table tr:nth-child(2)")
    steps = [x for x in first.split() if x.startswith("L_")]
    assert steps == ["L_{3b,r}", "L_{2a,r}", "L_{1b,r}"], first  # Table 2, plan 1
    assert "T_c-" in first and "T_c+" in first
    assert page.locator("#storyboard svg").count() == 1
    page.wait_for_function("document.getElementById('why-optimal').textContent"
                           ".includes('separated by')")
    assert "proven optimal" in page.inner_text("#plan-progress")
    page.close()


def test_bad_input_in_the_page_is_a_message(server, browser):
    page = browser.new_page()
    page.set_default_timeout(60_000)
    page.goto(server)
    page.wait_for_function("Number(document.body.dataset.opened || 0) > 0")  # Fig. 2
    page.fill("#state-input", "E_l-C1+a-E_r")
    page.press("#state-input", "Enter")
    page.wait_for_function("document.getElementById('message').textContent.length > 0")
    assert "met once" in page.inner_text("#message")
    # a knot code, and an uploaded curve, open as their states
    page.fill("#state-input", "X[1,5,2,4] X[3,1,4,6] X[5,3,6,2]")
    page.select_option("#code-format", "pd")
    page.click("#show-button")
    page.wait_for_function("document.querySelectorAll('#breadcrumb li').length == 2")
    assert page.inner_text("#notation").count("C") == 6 and page.inner_text("#message") == ""
    assert "3_1" in page.inner_text("#facts")
    page.set_input_files("#curve-file", str(ROOT / "docs" / "examples" / "trefoil-open.csv"))
    page.wait_for_function("document.querySelectorAll('#breadcrumb li').length == 3")
    assert page.inner_text("#notation") == "E_l-C1+b-C2+a-C3+b-C1+a-C2+b-C3+a-E_r"
    page.close()


def test_every_page_s_state_is_in_its_address(server, browser, tmp_path):
    """A teacher's link opens what it names: the start page opens on Fig. 2, drawn; a
    knot's link opens it drawn; an operation applied is a new address that Back and
    Forward return to; the plan page takes the knot file's fixed and grasped ends and
    its manipulators; a network's link draws it."""
    page = browser.new_page(viewport={"width": 1280, "height": 900})
    page.set_default_timeout(90_000)
    errors = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto(server)
    page.wait_for_selector("#drawing svg")
    assert page.inner_text("#notation") == FIG2 and page.is_visible("#state-view")
    assert page.url.endswith("/?knot=fig2")
    page.goto(server + "?knot=overhand")
    overhand = "E_l-C1+a-C2+b-C3+a-C1+b-C2+a-C3+b-E_r"
    page.wait_for_function(f"document.getElementById('notation').textContent == '{overhand}'")
    page.wait_for_selector("#drawing svg")
    page.click("#operations li button")
    page.wait_for_function(f"document.getElementById('notation').textContent != '{overhand}'")
    after = page.inner_text("#notation")
    assert "state=" in page.url
    page.go_back()
    page.wait_for_function(f"document.getElementById('notation').textContent == '{overhand}'")
    assert page.url.endswith("?knot=overhand")
    page.go_forward()
    page.wait_for_function(f"document.getElementById('notation').textContent == '{after}'")
    page.goto(server + "plan?knot=overhand")
    page.wait_for_selector("#page-plan:not([hidden])")
    page.wait_for_function("document.getElementById('fixed-left').checked")
    assert [page.is_checked(f"#{x}") for x in ("fixed-left", "fixed-right", "grasped-left",
                                               "grasped-right")] == [True, False, False, True]
    assert page.input_value("#manipulators") == "3"
    assert "fixed=left" in page.url and "grasped=right" in page.url
    assert page.is_hidden("#plan-result")   # a link to the form does not plan by itself
    page.screenshot(path=str(tmp_path / "plan-link.png"))
    # once planned, the address plans again when it is opened: "plan this"
    page.click("#plan-button")
    page.wait_for_selector("#plan-result:not([hidden])")
    assert "go=1" in page.url
    link = page.url
    other = browser.new_page()
    other.set_default_timeout(90_000)
    other.goto(link)
    other.wait_for_selector("#plan-result:not([hidden])")
    assert "proven optimal" in other.inner_text("#plan-progress")
    other.close()
    page.goto(server + "network?knot=fig2&ops=raveling")
    page.wait_for_selector("#network g.node")
    assert page.inner_text("#network-summary").startswith("14 states")
    assert errors == []
    page.close()


def test_a_goal_left_empty_is_asked_for(server, browser):
    """A knot goal (or a goal state) chosen with its field empty is asked for; it does
    not plan to the straight rope instead."""
    page = browser.new_page()
    page.set_default_timeout(60_000)
    page.goto(server + "plan?knot=kink")
    page.wait_for_function("Number(document.body.dataset.opened || 0) > 0")
    for kind, words in (("knot", "type the knot to tie"), ("state", "type the goal state")):
        page.check(f"input[name=goal-kind][value={kind}]")
        page.click("#plan-button")
        page.wait_for_function("document.getElementById('message').textContent.length > 0")
        assert words in page.inner_text("#message")
        assert page.is_hidden("#plan-result") and page.is_enabled("#plan-button")
    page.close()


def test_a_network_without_a_bound_is_told_in_the_page_s_words(server, browser):
    """Crossing operations with no bound: the page's message names its own fields, the
    stale summary is cleared; with a depth the network is drawn."""
    page = browser.new_page()
    page.set_default_timeout(90_000)
    page.goto(server + "network?knot=fig2&ops=raveling")
    page.wait_for_selector("#network g.node")
    page.select_option("#net-ops", "all")
    # first a warning of the size; declined, nothing is asked of the server
    asked = []
    page.on("request", lambda r: asked.append(r.url) if "/api/network" in r.url else None)
    page.once("dialog", lambda d: (asked.append(d.message), d.dismiss()))
    page.click("#network-button")
    page.wait_for_timeout(500)
    assert len(asked) == 1 and "can take minutes" in asked[0]
    page.once("dialog", lambda d: d.accept())
    page.click("#network-button")
    page.wait_for_function("document.getElementById('message').textContent.length > 0")
    message = page.inner_text("#message")
    assert "'at most N crossings'" in message and "'at most K operations away'" in message
    assert "--" not in message and page.inner_text("#network-summary") == ""
    page.fill("#net-depth", "1")
    page.click("#network-button")
    page.wait_for_selector("#network g.node")
    assert "depth=1" in page.url and page.inner_text("#message") == ""
    # a long network shows the time gone by, and Cancel ends it
    page.fill("#net-depth", "")
    page.fill("#net-max", "7")
    page.once("dialog", lambda d: d.accept())
    page.click("#network-button")
    page.wait_for_function("document.getElementById('network-progress').textContent"
                           ".includes('working out')")
    assert page.is_disabled("#network-button") and page.is_enabled("#network-cancel")
    page.click("#network-cancel")
    page.wait_for_function("document.getElementById('network-progress').textContent"
                           " == 'cancelled'")
    assert page.is_enabled("#network-button") and page.is_disabled("#network-cancel")
    assert page.inner_text("#message") == ""
    page.close()


def test_a_plan_of_a_bundled_knot_is_titled_by_its_name(client):
    """The page names the task by the bundled knot it shows (its storyboard's title is
    "overhand, plan 1", not a placeholder); a name that is not a plain word is refused."""
    import yaml
    assert yaml.safe_load(plan_task_text("E_l-E_r", "overhand"))["name"] == "overhand"
    assert yaml.safe_load(plan_task_text("E_l-E_r", None))["name"] == "state"
    r = client.get("/api/solve", params={"state": "E_l-E_r", "name": "a/b; c"})
    assert 400 <= r.status_code < 500


def plan_task_text(state, name):
    from knotasp.serve.app import plan_task as task_text
    return task_text(state, None, None, None, None, name)


def test_the_tab_list_takes_the_arrow_keys(server, browser):
    page = browser.new_page()
    page.set_default_timeout(60_000)
    page.goto(server)
    page.wait_for_function("Number(document.body.dataset.opened || 0) > 0")
    page.focus("#tab-state")
    page.keyboard.press("ArrowRight")
    assert page.get_attribute("#tab-network", "aria-selected") == "true"
    assert page.is_visible("#page-network") and page.url.split("?")[0].endswith("/network")
    page.keyboard.press("End")
    assert page.get_attribute("#tab-exercises", "aria-selected") == "true"
    page.keyboard.press("ArrowRight")  # round to the first
    assert page.get_attribute("#tab-state", "aria-selected") == "true"
    page.close()



def test_at_1024_by_768_the_operations_are_above_the_fold(server, browser):
    """On a small projector the operations that apply, what a lesson clicks, are in
    view beside the drawing when the page opens."""
    page = browser.new_page(viewport={"width": 1024, "height": 768})
    page.set_default_timeout(60_000)
    page.goto(server)
    page.wait_for_function("Number(document.body.dataset.opened || 0) > 0")  # Fig. 2
    first = page.locator("#operations button").first.bounding_box()
    drawing = page.locator("#drawing").bounding_box()
    assert first["y"] + first["height"] <= 768, first
    assert first["x"] > drawing["x"] + drawing["width"] / 2   # beside it, not below
    page.close()


@pytest.fixture(scope="module")
def exercise_server():
    from knotasp.serve.local import serving
    with serving("--exercises", str(ROOT / "docs" / "examples" / "exercises.yaml")) as url:
        yield url


def _judged(page, k: int) -> None:
    page.wait_for_function(f"document.body.dataset.judged == '{k}'")


def test_an_exercise_in_a_browser(exercise_server, browser):
    """The student plans the overhand's untying by hand: after each move the page gives
    the optimum from there (proven); a move off every optimal plan is said to be so,
    with the state the optimal plans go to instead; at the goal the plan is graded by
    the paper's criteria against the best.  The address holds the moves, and a link
    to it replays them."""
    page = browser.new_page(viewport={"width": 1280, "height": 900})
    page.set_default_timeout(90_000)
    page.goto(exercise_server + "exercises")
    page.wait_for_selector("#exercise-list button[data-exercise='1']")
    assert page.locator("#exercise-list li").count() == 4
    page.click("#exercise-list button[data-exercise='1']")     # the overhand, left fixed
    _judged(page, 0)
    assert "From here the optimum takes 3 steps (proven" in page.inner_text("#exercise-status")
    page.click("#hint-button")
    assert "free" in page.inner_text("#hint")
    # RO_IV(C3) is the first step of an optimal plan
    page.click("button[data-move='RO_IV(C3)']")
    _judged(page, 1)
    status = page.inner_text("#exercise-status")
    assert "takes 2 steps" in status and "kept an optimal plan possible" in status
    assert "n=1" in page.url and "to=E_l" in page.url
    assert page.is_enabled("#exercise-undo")
    # on to the goal by the optimal plan's steps, each said to keep the optimum
    while "You are at the goal" not in page.inner_text("#exercise-status"):
        k = page.evaluate("ex.moves.length")
        op = page.evaluate("ex.best[ex.path.length - 1].plans[0].operations[0]")
        page.locator(f"button[data-move='{op}']").first.click()
        _judged(page, k + 1)
    page.wait_for_function("document.getElementById('exercise-verdict').textContent"
                           ".includes('N_t (transitions): yours')")
    verdict = page.inner_text("#exercise-verdict")
    assert "N_t (transitions): yours 3, best 3" in verdict
    url = page.url
    page.close()
    # the link replays the moves
    page = browser.new_page()
    page.set_default_timeout(90_000)
    page.goto(url)
    page.wait_for_function("document.getElementById('exercise-verdict').textContent"
                           ".includes('N_t (transitions): yours 3')")
    assert page.locator("#exercise-moves li").count() == 3
    page.close()


def test_a_move_off_every_optimal_plan_is_said_to_be_so(exercise_server, browser):
    """Exercise 2 (three crossings, two steps to the straight rope): RO_I(C3) removes a
    crossing but leaves two steps to go, and the page says the move lost the optimum,
    where the optimal plans go instead, and how long the plan is now at least; taking
    it back returns to the optimum."""
    page = browser.new_page()
    page.set_default_timeout(90_000)
    page.goto(exercise_server + "exercises?n=2")
    _judged(page, 0)
    assert "takes 2 steps" in page.inner_text("#exercise-status")
    page.click("button[data-move='RO_I(C3)']")
    _judged(page, 1)
    status = page.inner_text("#exercise-status")
    assert "did not keep an optimal plan possible" in status, status
    assert "the optimum was 2 steps" in status and "at least 3 steps where 2" in status
    page.click("#exercise-undo")
    _judged(page, 0)
    assert page.locator("#exercise-moves li").all_inner_texts() == ["none yet"]
    page.close()


def test_an_exercise_file_that_is_wrong_stops_the_server_with_its_line(tmp_path):
    bad = tmp_path / "lesson.yaml"
    bad.write_text("exercises:\n  - name: x\n    initial: E_l-E_r\n    colour: red\n")
    import subprocess
    from knotasp.serve.local import free_port
    r = subprocess.run([sys.executable, "-m", "knotasp", "serve", "--exercises", str(bad),
                        "--port", str(free_port())], capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 2
    assert f"{bad}:4" in r.stderr and "unknown key 'colour'" in r.stderr
    assert "Traceback" not in r.stderr


#: the rules of WCAG 2.1, levels A and AA, that axe-core checks
WCAG = {"runOnly": {"type": "tag", "values": ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa"]}}


def test_every_page_has_no_wcag_a_or_aa_violation(exercise_server, browser):
    """axe-core (Deque's engine) on each page, its content there: the State page, the
    network of Fig. 2, a plan's result, the rules of an operation and an exercise."""
    axe = pytest.importorskip("axe_playwright_python.sync_playwright").Axe()
    page = browser.new_page(viewport={"width": 1280, "height": 900})
    page.set_default_timeout(90_000)
    pages = [
        ("", "Number(document.body.dataset.opened || 0) > 0"),
        ("network?knot=fig2&ops=raveling", "document.querySelector('#network g.node')"),
        ("rules?knot=fig2&op=RO_II(C4,C5)",
         "document.getElementById('rules-summary').textContent.includes('RO_II')"),
        ("exercises?n=1", "document.body.dataset.judged == '0'"),
    ]
    found = {}
    for path, ready in pages:
        page.goto(exercise_server + path)
        page.wait_for_function(ready)
        found[path] = axe.run(page, options=WCAG).response["violations"]
    page.goto(exercise_server + "plan?knot=overhand")
    page.wait_for_function("Number(document.body.dataset.opened || 0) > 0")
    page.click("#plan-button")
    page.wait_for_selector("#plan-result:not([hidden])")
    found["plan"] = axe.run(page, options=WCAG).response["violations"]
    page.close()
    bad = {p: [(v["id"], v["nodes"][0]["target"]) for v in vs] for p, vs in found.items() if vs}
    assert not bad, bad
