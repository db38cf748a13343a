"""Successor rules run elsewhere (knotasp.rules.executor): in local processes
(--jobs N) and across a Dask cluster (--executor dask://HOST:PORT), with the same
answers as one process."""

import io
import json
import sys
from pathlib import Path

import pytest

from knotasp import load, parse
from knotasp.rules.encoding import KINDS, Encoding
from knotasp.rules.executor import Call, Executor, Processes, executor, run
from knotasp.search.networks import network, write_json
from knotasp.search.planner import plan

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "bench"))
from network_bench import random_state  # noqa: E402

RA = Encoding(("raveling", "arranging"))


def as_json(g) -> str:
    buf = io.StringIO()
    write_json(g, buf)
    return buf.getvalue()


def without_time(out: str) -> dict:
    d = json.loads(out)
    d.pop("time", None)
    return d


@pytest.mark.parametrize("start, kinds, bound", [
    ("overhand", KINDS, 4),
    (random_state(10, 2).notation(), ("raveling", "arranging"), None),
    ("overhand goal", ("crossing",), 3),
])
def test_a_network_in_two_processes_is_the_same(start, kinds, bound):
    """Every call sent to two processes from the first (``warm=0``): the same JSON."""
    s = load(start.split()[0]).goal if start.endswith("goal") else (
        parse(start) if start.startswith("E_l") else load(start).initial)
    enc = Encoding(kinds)
    with Processes(jobs=2, warm=0) as ex:
        there = network(s, enc, max_crossings=bound, executor=ex)
        assert ex._pool is not None  # it ran there
    assert as_json(there) == as_json(network(s, enc, max_crossings=bound))


def test_the_python_network_takes_jobs_and_an_executor():
    """knotasp.network() runs the rules where it is told, as the command does."""
    import knotasp
    from knotasp.errors import KnotaspInputError
    s = random_state(10, 2).notation()
    with Processes(jobs=2, warm=0) as ex:
        there = knotasp.network(s, "raveling,arranging", executor=ex)
        assert ex._pool is not None
    assert as_json(there) == as_json(knotasp.network(s, "raveling,arranging", jobs=1))
    with pytest.raises(KnotaspInputError, match="--jobs -1"):
        knotasp.network(s, jobs=-1)


def test_the_commands_take_jobs(cli):
    args = ("network", "overhand", "--ops", "all", "--max-crossings", "3", "-q",
            "--format", "json")
    assert cli(*args, "--jobs", "2").out == cli(*args, "--jobs", "1").out


@pytest.mark.parametrize("task", ["overhand", "stevedore", "tie-overhand", "granny"])
def test_a_plan_in_two_processes_is_the_same(cli, task):
    one = cli("solve", task, "-q", "--format", "json", "--plans", "2", "--jobs", "1")
    two = cli("solve", task, "-q", "--format", "json", "--plans", "2", "--jobs", "2")
    assert one.code == two.code == 0, two.err
    assert without_time(one.out) == without_time(two.out)


def test_the_explicit_search_in_two_processes_grows_the_same_network():
    s = random_state(12, 3)
    one = plan(s, parse("E_l-E_r"), encoding=RA, method="explicit", jobs=1)
    with Processes(jobs=2, warm=0) as ex:
        two = plan(s, parse("E_l-E_r"), encoding=RA, method="explicit", executor=ex)
        assert ex._pool is not None
    assert one.horizon == two.horizon
    assert one.plans[0].to_json() == two.plans[0].to_json()


def test_calls_come_back_in_order_with_their_work():
    states = [random_state(n, 1) for n in (4, 6, 8, 5)]
    calls = [Call((s,), RA, want="keys") for s in states]
    here = [run(c)[0] for c in calls]
    with Processes(jobs=2, warm=0) as ex:
        there = list(ex.map(calls))
    assert [out for out, _ in there] == here
    assert all(work["atoms"] > 0 and work["calls"] == 1 for _, work in there)


def test_whole_tasks_run_in_other_processes_and_come_back_in_order():
    """Executor.each, what the benchmark and coverage scripts run their rows on."""
    import os
    texts = [random_state(n, 1).notation() for n in (3, 5, 4, 6, 2)]
    with Processes(jobs=2) as ex:
        states = list(ex.each(parse, texts))
        where = set(ex.each(os.path.realpath, ["/proc/self"] * 6))
    assert [s.notation() for s in states] == texts
    assert list(Executor().each(parse, texts)) == states
    assert where and f"/proc/{os.getpid()}" not in where


def test_executor_choices(cli):
    from knotasp.search.options import Method
    assert Method().jobs == 0  # one process per core by default (docs/parallel.md)
    assert "default: 0, one per core" in " ".join(cli("solve", "--help").out.split())
    assert type(executor()) is Executor and not executor().parallel
    assert isinstance(executor(jobs=3), Processes) and executor(jobs=3).jobs == 3
    assert executor(jobs=0).jobs >= 1
    r = cli("network", "fig2", "--executor", "ray://x:1")
    assert r.code == 2 and "unknown executor 'ray://x:1'" in r.err and "Traceback" not in r.err
    r = cli("network", "fig2", "--jobs", "-1")
    assert r.code == 2 and "--jobs" in r.err


def test_a_network_across_a_local_dask_cluster_is_the_same(cli):
    """A Dask cluster of two worker processes on this machine, started here: the
    network listed across it is the one listed in one process."""
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        address = cluster.scheduler_address.removeprefix("tcp://")
        args = ("network", "overhand", "--ops", "all", "--max-crossings", "4", "-q",
                "--format", "json")
        there = cli(*args, "--executor", f"dask://{address}")
        assert there.code == 0, there.err
        with distributed.Client(cluster.scheduler_address) as client:
            ran = client.run(lambda: __import__("knotasp.rules.successors",
                                                fromlist=["STATS"]).STATS["calls"])
        assert len(ran) == 2 and all(n > 0 for n in ran.values())  # both workers worked
    assert there.out == cli(*args).out
    s = random_state(10, 1)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        with executor(cluster.scheduler_address) as ex:
            g = network(s, RA, executor=ex)
    assert [d["state"].key() for _, d in g.nodes(data=True)] == \
        [d["state"].key() for _, d in network(s, RA).nodes(data=True)]


def test_an_unreachable_scheduler_is_bad_input(cli):
    r = cli("network", "fig2", "--executor", "dask://127.0.0.1:9", "-q")
    assert r.code == 2 and "cannot reach the Dask scheduler at tcp://127.0.0.1:9" in r.err
    assert "Traceback" not in r.err


def test_bad_input_found_in_another_process_is_reported_whole(tmp_path):
    """An error of the rules raised in a worker (here: an extension file that is not
    there) comes back as the same bad-input error, with its kind and file."""
    from knotasp import load
    from knotasp.errors import KnotaspInputError
    missing = str(tmp_path / "gone.lp")
    call = Call((load("fig2").initial,), Encoding(("raveling",), (missing,)))
    with Processes(jobs=2, warm=0) as ex, pytest.raises(KnotaspInputError) as e:
        list(ex.map([call, call]))
    assert e.value.kind == "missing-file" and e.value.source == missing


def test_an_interrupted_pool_ends_without_a_thread_error(monkeypatch):
    """A search interrupted while calls wait in the pool: the generator cancels the
    calls that were still queued, then the pool is terminated (its workers killed).
    The pool's own thread must not fail on the cancelled calls (on Python 3.11 it
    set an exception on each queued call, and a cancelled one raised
    ``InvalidStateError`` in that thread, printed on stderr after Ctrl-C)."""
    import threading
    import time
    errors = []
    monkeypatch.setattr(threading, "excepthook", errors.append)
    ex = Processes(jobs=4, warm=0)  # 8 calls out at once, 5 of them in the pool's queue
    calls = ex.each(time.sleep, [0] + [30] * 11)
    assert next(calls) is None  # the first is back, the others are under way or queued
    manager = ex._pool._executor_manager_thread
    calls.close()  # as a KeyboardInterrupt in the search would: queued calls cancelled
    ex.terminate()
    manager.join(timeout=30)
    assert not manager.is_alive()
    assert errors == [], [f"{e.exc_type.__name__}: {e.exc_value}" for e in errors]
