"""Successor rules run elsewhere (knotasp.rules.executor): in local processes
(--jobs N) and across a Dask cluster (--executor dask://HOST:PORT), with the same
answers as one process."""

import json
import sys
from pathlib import Path

import pytest

from knotasp import parse
from knotasp.rules.encoding import Encoding
from knotasp.rules.executor import Call, Executor, Processes, executor, run
from knotasp.search.networks import network
from knotasp.search.planner import plan

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "bench"))
from network_bench import random_state  # noqa: E402

RA = Encoding(("raveling", "arranging"))


def without_time(out: str) -> dict:
    d = json.loads(out)
    d.pop("time", None)
    return d


@pytest.mark.parametrize("args", [
    ("network", "overhand", "--ops", "all", "--max-crossings", "4"),
    ("network", "--state", random_state(10, 2).notation(), "--ops", "raveling,arranging"),
    ("network", "overhand", "--from", "goal", "--ops", "crossing", "--max-crossings", "3"),
])
def test_a_network_in_two_processes_is_the_same(cli, args):
    one = cli(*args, "-q", "--format", "json")
    two = cli(*args, "-q", "--format", "json", "--jobs", "2")
    assert one.code == two.code == 0, two.err
    assert one.out == two.out  # the same states, numbered alike, and transitions


@pytest.mark.parametrize("task", ["overhand", "stevedore", "tie-overhand", "granny"])
def test_a_plan_in_two_processes_is_the_same(cli, task):
    one = cli("solve", task, "-q", "--format", "json", "--plans", "2")
    two = cli("solve", task, "-q", "--format", "json", "--plans", "2", "--jobs", "2")
    assert one.code == two.code == 0, two.err
    assert without_time(one.out) == without_time(two.out)


def test_the_explicit_search_in_two_processes_grows_the_same_network():
    s = random_state(12, 3)
    one = plan(s, parse("E_l-E_r"), encoding=RA, grasps=False, method="explicit")
    two = plan(s, parse("E_l-E_r"), encoding=RA, grasps=False, method="explicit", jobs=2)
    assert one.horizon == two.horizon
    assert one.plans[0].operations == two.plans[0].operations


def test_calls_come_back_in_order_with_their_work():
    states = [random_state(n, 1) for n in (4, 6, 8, 5)]
    calls = [Call((s,), RA, want="keys") for s in states]
    here = [run(c)[0] for c in calls]
    with Processes(jobs=2) as ex:
        there = list(ex.map(calls))
    assert [out for out, _ in there] == here
    assert all(work["atoms"] > 0 and work["calls"] == 1 for _, work in there)


def test_executor_choices(cli):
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
