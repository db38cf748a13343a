"""The classroom server under a class's load (docs/classroom.md, "Limits"): a light
answer is computed once for identical requests, kept until a file it read changes, and
never kept when it broke a bound; heavy workers and proofs run nicer than the server,
so light requests get the cores first."""

from __future__ import annotations

import asyncio
import contextlib
import os
import sys
import threading
import time
from pathlib import Path

import pytest

from conftest import long_state

from knotasp.serve.answers import Answers, key
from knotasp.serve.worker import Answer

sys.path.insert(0, str(Path(__file__).resolve().parent))


def _slow(answer: Answer, calls: list, seconds: float = 0.2):
    async def run(gone):
        calls.append(gone)
        await asyncio.sleep(seconds)
        return answer
    return run


def test_identical_requests_under_way_share_one_run():
    answers, calls = Answers(), []

    async def main():
        run = _slow(Answer(0, "one", ""), calls)
        got = await asyncio.gather(*(answers(("a",), run) for _ in range(5)),
                                   answers(("b",), _slow(Answer(0, "two", ""), calls)))
        again = await answers(("a",), _slow(Answer(0, "three", ""), calls))
        return got, again

    got, again = asyncio.run(main())
    assert [a.out for a in got] == ["one"] * 5 + ["two"]
    assert again.out == "one"  # kept
    assert answers.runs == len(calls) == 2


def test_an_answer_that_broke_a_bound_is_asked_again():
    answers, calls = Answers(), []

    async def main():
        first = await answers(("a",), _slow(Answer(2, "", "", limit="time-limit"), calls, 0))
        second = await answers(("a",), _slow(Answer(0, "done", ""), calls, 0))
        return first, second

    first, second = asyncio.run(main())
    assert first.limit == "time-limit" and second.out == "done"
    assert answers.runs == 2


def test_the_run_is_stopped_only_when_every_waiting_client_has_gone():
    answers = Answers()
    seen: list[bool] = []

    async def main():
        state = {"first": False, "second": False}

        async def run(all_gone):
            seen.append(await all_gone())
            state["first"] = True
            seen.append(await all_gone())  # the second still waits
            state["second"] = True
            seen.append(await all_gone())
            return Answer(0, "x", "")

        async def gone_first():
            return state["first"]

        async def gone_second():
            return state["second"]

        await asyncio.gather(answers(("k",), run, gone_first),
                             answers(("k",), run, gone_second))

    asyncio.run(main())
    assert seen == [False, False, True]


def test_the_least_recently_asked_answer_is_dropped_first():
    answers, calls = Answers(size=2), []

    async def main():
        for k in ["a", "b", "a", "c", "a", "b"]:
            await answers((k,), _slow(Answer(0, k, ""), calls, 0))

    asyncio.run(main())
    assert answers.runs == 4  # a, b, c, then b again (dropped when c came)


def test_a_file_named_by_the_arguments_is_part_of_the_key(tmp_path):
    f = tmp_path / "lesson.yaml"
    f.write_text("initial: E_l-E_r\n")
    before = key(["show", str(f)], None)
    assert key(["show", str(f)], None) == before
    f.write_text("initial: E_l-C1+a-C1+b-E_r\n")
    assert key(["show", str(f)], None) != before
    assert key(["show", "--state", "E_l-E_r"], None) != key(["show", "--state", "E_l-E_r"],
                                                         ".svg")


pytest.importorskip("fastapi")

from knotasp.serve.local import serving  # noqa: E402
from test_lifetime import descendants  # noqa: E402
from test_serve_limits import _sse, get  # noqa: E402


def test_an_edited_knot_file_is_read_again(tmp_path):
    knots = tmp_path / "knots"
    knots.mkdir()
    lesson = knots / "lesson.yaml"
    lesson.write_text("name: lesson\ninitial: E_l-E_r\ngoal: E_l-E_r\n")
    with serving("--knots", str(knots)) as url:
        first = get(url, "show", {"knot": "lesson"})
        assert first[0] == 200 and '"E_l-E_r"' in first[1]
        assert get(url, "show", {"knot": "lesson"}) == first
        lesson.write_text("name: lesson\ninitial: E_l-C1+a-C1+b-E_r\ngoal: E_l-E_r\n")
        later = get(url, "show", {"knot": "lesson"})
        assert later[0] == 200 and "E_l-C1+a-C1+b-E_r" in later[1]


def _nice(pid: int) -> int | None:
    try:
        return os.getpriority(os.PRIO_PROCESS, pid)
    except OSError:
        return None


def _cmdline(pid: int) -> list[str]:
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes().decode().split("\0")
    except OSError:
        return []


@pytest.mark.skipif(not Path("/proc").is_dir(), reason="reads /proc")
def test_heavy_work_runs_nicer_than_the_light_workers():
    server: dict = {}
    with serving("--solve-time", "60", server=server) as url:
        pid = server["proc"].pid
        assert get(url, "show", {"knot": "kink"})[0] == 200  # a light worker
        assert get(url, "network", {"knot": "kink", "ops": "raveling"})[0] == 200  # heavy
        def plan():
            with contextlib.suppress(OSError):  # the server ends under it
                _sse(url, {"state": long_state(), "plans": 1})

        proof = threading.Thread(target=plan, daemon=True)
        proof.start()
        niceness: dict[str, set] = {"light": set(), "heavy": set(), "proof": set()}
        deadline = time.monotonic() + 60
        while not niceness["proof"] and time.monotonic() < deadline:
            for p in descendants(pid):
                argv, n = _cmdline(p), _nice(p)
                if n is None or not argv:
                    continue
                if "knotasp.serve.worker" in argv:
                    kind = "light" if argv[argv.index("--nice") + 1] == "0" else "heavy"
                    niceness[kind].add(n)
                elif "solve" in argv:
                    niceness["proof"].add(n)
            time.sleep(0.1)
        base = _nice(pid)
    assert niceness["light"] == {base}
    assert niceness["heavy"] == {min(19, base + 5)}
    assert niceness["proof"] == {min(19, base + 10)}


def _opened(c, params: dict) -> list[dict]:
    """What the page asks on opening a state (its four light questions), each answer
    checked; the states one operation makes from it."""
    for route in ("show", "identify", "draw"):
        assert c.get(f"/api/{route}", params=params).status_code == 200, route
    r = c.get("/api/next", params={**params, "ops": "raveling,arranging"})
    assert r.status_code == 200
    return [s for s in r.json()["states"] if s["id"] != 1]


def test_a_warm_server_has_the_first_answers_of_every_knot_file_before_a_class(tmp_path):
    """Started warm (as knotasp serve starts), the server makes the page's first answers
    of every knot file, the bundled ones and its folder's, and of every state one
    operation makes from each: once they are made (/api/status), a class opening any
    of them, and applying any operation the page offers, runs no command at all."""
    from starlette.testclient import TestClient

    from knotasp.resources import bundled_knots
    from knotasp.serve.app import create_app
    (tmp_path / "mine.yaml").write_text("initial: E_l-C1+a-C1+b-E_r\ngoal: E_l-E_r\n",
                                        encoding="utf-8")
    app = create_app(workers=1, light_workers=1, knots_dir=str(tmp_path), warm=True)
    with TestClient(app) as c:
        end = time.monotonic() + 600
        while c.get("/api/status").json()["first_answers"] == "being made":
            assert time.monotonic() < end, "the first answers were not made"
            time.sleep(0.2)
        status = c.get("/api/status").json()
        assert status["first_answers"] == "made" and status["asked"] > 4 * len(bundled_knots())
        runs = app.state.answers.runs
        assert runs == status["asked"]
        for name in [*bundled_knots(), "mine"]:
            for s in _opened(c, {"knot": name}):
                _opened(c, {"state": s["notation"]})
        assert app.state.answers.runs == runs


def test_a_server_started_cold_makes_each_answer_when_it_is_first_asked():
    from starlette.testclient import TestClient

    from knotasp.serve.app import create_app
    app = create_app(workers=1, light_workers=1)
    with TestClient(app) as c:
        assert c.get("/api/status").json() == {"first_answers": "not made ahead"}
        assert app.state.answers.runs == 0
        _opened(c, {"knot": "kink"})
        assert app.state.answers.runs == 4


def test_serve_is_warm_unless_told_not_to_be():
    import subprocess
    r = subprocess.run([sys.executable, "-m", "knotasp", "serve", "--help"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and "--no-warm" in r.stdout
