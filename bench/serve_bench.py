"""Benchmark: the classroom server (knotasp serve, docs/classroom.md), on 127.0.0.1 only.

    python bench/serve_bench.py              # both parts, Markdown tables
    python bench/serve_bench.py --clients 20

* **First answer.**  In headless Chromium, for each bundled knot: a link to it
  (``/?knot=NAME``) is opened, and the time until its drawing and its operations are
  on the page is taken.  Side by side, the naive way to the same answers: the four
  commands the page asks for (show, identify, draw, network --depth 1), each run as a
  process of its own, one after the other.
* **Load.**  N clients at once each plan a bundled knot through the streaming solve
  route, while a prober asks for a state's facts every 0.2 s.  Reported: the longest
  solve alone, each client's time, and the prober's longest wait, which must stay below
  the longest solve (a long proof does not block the others).
* **Light beside heavy.**  show, draw and identify of bundled knots while a network and
  an explanation of 199 kinks run, against the same requests alone.
* **Lesson.**  30 students at once, each opening a bundled knot, applying an operation,
  planning the knot and opening the network: every request answered or counted lost,
  and the light requests' median and 95th percentile.
* **Stop.**  Ctrl-C while two heavy requests and a proof run: the seconds until the
  server has ended.
"""

from __future__ import annotations

import argparse
import inspect
import json
import shutil
import statistics
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.parse
import urllib.request

import knotasp
from knotasp.lifetime import parent_death_signal  # a child ends with the bench
from knotasp.resources import bundled_knots
from knotasp.serve.local import CHROMIUM_ARGS, serving


def first_answers(url: str) -> list[tuple[str, float, float]]:
    from playwright.sync_api import sync_playwright
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    rows = []
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=chromium, args=CHROMIUM_ARGS)
        page = browser.new_page(viewport={"width": 1280, "height": 800})
        page.set_default_timeout(120_000)
        page.goto(url)
        page.wait_for_selector("#knot-select option[value=fig2]", state="attached")
        for name in ["kink"] + bundled_knots():  # the first one warms the workers
            notation = knotasp.load(name).initial.notation()
            t0 = time.perf_counter()
            page.goto(f"{url}?knot={name}")  # a link to the knot: it opens drawn
            page.wait_for_function(
                "Number(document.body.dataset.opened || 0) > 0 && "
                f"document.getElementById('notation').textContent == '{notation}' && "
                "document.querySelector('#drawing svg') !== null")
            page_s = time.perf_counter() - t0
            rows.append((name, page_s, naive(name)))
        browser.close()
    return rows[1:]


def naive(name: str) -> float:
    """The same four answers, one process per command."""
    t0 = time.perf_counter()
    for argv in (["show", name, "--format", "json"], ["identify", name, "--format", "json"],
                 ["draw", name, "--segments", "-o", "/tmp/knotasp-bench.svg"],
                 ["network", name, "--depth", "1", "--ops", "raveling,arranging", "-q",
                  "--format", "json"]):
        subprocess.run([sys.executable, "-m", "knotasp", *argv], check=True,
                       stdout=subprocess.DEVNULL, preexec_fn=parent_death_signal)
    return time.perf_counter() - t0


def solve_once(url: str, task) -> float:
    q = urllib.parse.urlencode({"state": task.initial.notation(), "goal": task.goal.notation(),
                                **({"manipulators": task.manipulators}
                                   if task.manipulators else {})}
                               | {}, doseq=True)
    q += "".join(f"&fixed={e}" for e in task.fixed) + "".join(f"&grasped={e}"
                                                              for e in task.grasped)
    t0 = time.perf_counter()
    with urllib.request.urlopen(f"{url}api/solve?{q}", timeout=600) as r:
        text = r.read().decode()
    if "event: result" not in text:
        raise RuntimeError(text[-300:])
    return time.perf_counter() - t0


def at_once(fn, n: int) -> float:
    """``fn(k)`` for k = 0 .. n-1, each in a thread of its own, all at once: the wall
    time until every one has ended."""
    threads = [threading.Thread(target=fn, args=(k,)) for k in range(n)]
    t0 = time.perf_counter()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return time.perf_counter() - t0


def load(url: str, clients: int) -> None:
    names = ["overhand", "fig2", "figure-eight", "kink"]
    tasks = [knotasp.load(names[k % len(names)]) for k in range(clients)]
    alone = {n: solve_once(url, knotasp.load(n)) for n in names}
    longest = max(alone.values())
    times: list = [None] * clients
    waits: list[float] = []
    stop = threading.Event()

    def prober():
        q = urllib.parse.urlencode({"knot": "fig2"})
        while not stop.is_set():
            t0 = time.perf_counter()
            with urllib.request.urlopen(f"{url}api/show?{q}", timeout=600) as r:
                json.loads(r.read())
            waits.append(time.perf_counter() - t0)
            time.sleep(0.2)

    def client(k):
        times[k] = solve_once(url, tasks[k])

    probe = threading.Thread(target=prober)
    probe.start()
    wall = at_once(client, clients)
    stop.set()
    probe.join()
    print(f"\n### {clients} clients planning at once\n")
    print("| | seconds |\n|---|---|")
    for n, s in alone.items():
        print(f"| {n} solved alone | {s:.2f} |")
    print(f"| every client answered, wall time | {wall:.2f} |")
    print(f"| a client's time: median / longest | {statistics.median(times):.2f} / "
          f"{max(times):.2f} |")
    print(f"| the prober's longest wait (of {len(waits)} requests) | {max(waits):.2f} |")
    verdict = "below" if max(waits) < longest else "NOT below"
    print(f"\nThe prober's longest wait is {verdict} the longest solve alone "
          f"({longest:.2f} s).")


#: the light routes of a lesson (a state's facts, knot, drawing and next operations)
LIGHT = ("show", "identify", "draw", "next")


def lesson(url: str, clients: int) -> None:
    """``clients`` students at once, each doing a lesson's mix: open a bundled knot (its
    facts, knot, drawing and operations), apply an operation (the same for the state
    it reaches), plan the knot (the streaming solve), then open the network of the
    state reached.  Every request is counted, answered or not; the light ones' times
    give the percentiles."""
    names = ["overhand", "fig2", "figure-eight", "kink", "granny"]
    light: list[float] = []
    by_route: dict[str, list[float]] = {r: [] for r in LIGHT}
    heavy_s: dict[str, list[float]] = {"solve": [], "network": []}
    lost: list[str] = []
    lock = threading.Lock()

    def ask(route, params):
        status, secs = _get(url, route, params)
        with lock:
            if status != 200:
                lost.append(f"{route} {status}")
            elif route in LIGHT:
                light.append(secs)
                by_route[route].append(secs)
            else:
                heavy_s[route].append(secs)
        return status

    def student(k):
        name = names[k % len(names)]
        for route in LIGHT:
            ask(route, {"knot": name} if route != "next" else
                {"knot": name, "ops": "raveling,arranging", "depth": 1})
        q = urllib.parse.urlencode({"knot": name, "ops": "raveling,arranging"})
        with urllib.request.urlopen(f"{url}api/next?{q}", timeout=600) as r:
            net = json.loads(r.read())
        others = [s["notation"] for s in net["states"] if s["id"] != 1]
        # the students of one knot apply different operations, as far as there are
        target = others[(k // len(names)) % len(others)] if others else None
        if target:
            for route in LIGHT:
                ask(route, {"state": target} if route != "next" else
                    {"state": target, "ops": "raveling,arranging"})
        t0 = time.perf_counter()
        try:
            solve_once(url, knotasp.load(name))
            with lock:
                heavy_s["solve"].append(time.perf_counter() - t0)
        except (RuntimeError, OSError) as e:
            with lock:
                lost.append(f"solve {e}"[:80])
        ask("network", {"state": target or knotasp.load(name).initial.notation(),
                        "ops": "raveling"})

    wall = at_once(student, clients)
    light.sort()
    q = statistics.quantiles(light, n=20)
    print(f"\n### {clients} students at once, a lesson's mix each\n")
    print("| | |\n|---|---|")
    print(f"| requests answered / lost | {len(light) + sum(map(len, heavy_s.values()))} "
          f"/ {len(lost)} |")
    print(f"| light requests ({len(light)}): median / 95th percentile / longest (s) | "
          f"{statistics.median(light):.2f} / {q[18]:.2f} / {light[-1]:.2f} |")
    for route, xs in by_route.items():
        if len(xs) >= 2:
            print(f"| {route} ({len(xs)}): median / 95th percentile (s) | "
                  f"{statistics.median(xs):.2f} / {statistics.quantiles(xs, n=20)[18]:.2f} |")
    for route, xs in heavy_s.items():
        if xs:
            print(f"| {route} ({len(xs)}): median / longest (s) | "
                  f"{statistics.median(xs):.2f} / {max(xs):.2f} |")
    print(f"| wall time (s) | {wall:.1f} |")
    for x in lost:
        print(f"- lost: {x}")


#: 199 kinks: a state of 2.6 KB whose network, explanation and drawing are heavy
KINKS = "E_l-" + "".join(f"C{i}+a-C{i}+b-" for i in range(1, 200)) + "E_r"


def _get(url: str, route: str, params: dict) -> tuple[int, float]:
    q = urllib.parse.urlencode(params)
    t0 = time.perf_counter()
    try:
        with urllib.request.urlopen(f"{url}api/{route}?{q}", timeout=600) as r:
            r.read()
            status = r.status
    except urllib.error.HTTPError as e:
        e.read()
        status = e.code
    return status, time.perf_counter() - t0


def heavy(url: str) -> None:
    """Light requests (show and draw of a bundled knot) while two heavy ones (network
    and explanation of 199 kinks) run, against the same light requests alone."""
    light = [("show", {"knot": "fig2"}), ("draw", {"knot": "overhand"}),
             ("identify", {"knot": "kink"})]
    alone = {r: min(_get(url, r, p)[1] for _ in range(3)) for r, p in light}
    answers: dict = {}

    def ask(route):
        answers[route] = _get(url, route, {"state": KINKS, "op": "RO_I(C1)"})

    threads = [threading.Thread(target=ask, args=(r,)) for r in ("next", "explain")]
    for t in threads:
        t.start()
    time.sleep(1.0)
    beside: dict = {r: [] for r, _ in light}
    while any(t.is_alive() for t in threads):
        for r, p in light:
            status, s = _get(url, r, p)
            if any(t.is_alive() for t in threads):
                beside[r].append(s)
        time.sleep(0.2)
    for t in threads:
        t.join()
    print("\n### Light requests while two heavy ones run\n")
    print("| request | alone (s) | beside two heavy: median / longest (s) | ratio | "
          "answers |\n|---|---|---|---|---|")
    for r, _ in light:
        xs = beside[r] or [float("nan")]
        print(f"| {r} | {alone[r]:.2f} | {statistics.median(xs):.2f} / {max(xs):.2f} | "
              f"{max(xs) / alone[r]:.1f} | {len(beside[r])} |")
    for r, (status, s) in answers.items():
        print(f"\nheavy {r} of 199 kinks: HTTP {status} after {s:.1f} s")


def stop() -> None:
    """Ctrl-C (SIGINT to the server's process group) while two heavy requests and a
    proof run: the seconds until the server has ended, five times."""
    import os
    import signal
    times = []
    for _ in range(5):
        info: dict = {}
        with serving(server=info) as url:
            proc = info["proc"]
            threads = [threading.Thread(target=_get, args=(url, r, {"state": KINKS,
                                                                   "op": "RO_I(C1)"}))
                       for r in ("next", "explain")]
            threads.append(threading.Thread(target=_get, args=(url, "solve", {
                "state": "E_l-E_r", "goal_knot": "10_76"})))
            for t in threads:
                t.start()
            time.sleep(3.0)
            t0 = time.perf_counter()
            os.killpg(proc.pid, signal.SIGINT)
            proc.wait(timeout=60)
            times.append(time.perf_counter() - t0)
            for t in threads:
                t.join()
    print("\n### Ctrl-C while two heavy requests and a proof run\n")
    print(f"seconds until the server had ended, 5 runs: min {min(times):.2f}, median "
          f"{statistics.median(times):.2f}, max {max(times):.2f}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--clients", type=int, default=20)
    ap.add_argument("--part", choices=("first", "load", "lesson", "heavy", "stop", "all"),
                    default="all")
    ap.add_argument("--students", type=int, default=30, help="students of --part lesson")
    ap.add_argument("--no-warm", action="store_true",
                    help="start the server --no-warm (by default it makes the page's first "
                         "answers as it starts, and the bench begins once they are made)")
    a = ap.parse_args()
    # a server of an earlier version (PYTHONPATH) has no warm-up to wait for
    warm = {"warm": not a.no_warm} if "warm" in inspect.signature(serving).parameters else {}
    with serving(**warm) as url:
        if a.part in ("first", "all"):
            rows = first_answers(url)
            print("\n### The first answer of the state page, per bundled knot\n")
            print("| knot | page (s) | four commands, one process each (s) | ratio |")
            print("|---|---|---|---|")
            for name, page_s, naive_s in rows:
                print(f"| {name} | {page_s:.2f} | {naive_s:.2f} | {page_s / naive_s:.2f} |")
            print(f"\nLongest first answer: {max(r[1] for r in rows):.2f} s.")
        if a.part in ("load", "all"):
            load(url, a.clients)
        if a.part in ("lesson", "all"):
            lesson(url, a.students)
        if a.part in ("heavy", "all"):
            heavy(url)
    if a.part in ("stop", "all"):
        stop()


if __name__ == "__main__":
    main()
