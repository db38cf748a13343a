"""A first hour with no traceback and no lost output: output paths, pipes, full disks,
numbers at the boundary, one set of spellings of an operation, and a goal that no
plan reaches at any length."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from knotasp import loads
from knotasp.errors import NoPlanError

ROOT = Path(__file__).resolve().parent.parent
KINK = "E_l-C1+a-C1+b-E_r"


def run(*args, **kw):
    """The knotasp program as a user runs it: a process of its own."""
    return subprocess.run([sys.executable, "-m", "knotasp", *map(str, args)],
                          capture_output=True, text=True, **kw)


# -- output paths -------------------------------------------------------------------------

@pytest.mark.parametrize("argv", [
    ("draw", "--state", KINK, "-o", "{missing}/x.png"),
    ("solve", "granny", "--draw", "{missing}/x.png", "-q"),
    ("network", "fig2", "--draw", "{missing}/x.png", "-q"),
    ("draw-plan", "overhand", "{plan}", "-o", "{missing}/x.png"),
])
def test_an_unwritable_output_is_one_line_and_exit_2(cli, tmp_path, argv):
    """A directory that does not exist: one line naming the option and the directory,
    exit 2, checked before the work starts."""
    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps({"states": ["E_l-C1+a-C1+b-E_r", "E_l-E_r"],
                                "steps": [{"operation": "RO_I(C1)"}]}))
    missing = tmp_path / "no" / "such"
    r = cli(*[a.format(missing=missing, plan=plan) for a in argv])
    assert r.code == 2, r.err
    assert "no such directory" in r.err and str(missing) in r.err
    assert "Traceback" not in r.err and len(r.err.strip().splitlines()) == 1


def test_a_directory_as_output_or_knot_file(cli, tmp_path):
    r = cli("draw", "--state", KINK, "-o", tmp_path)
    assert r.code == 2  # no picture suffix
    (tmp_path / "d.png").mkdir()
    r = cli("draw", "--state", KINK, "-o", tmp_path / "d.png")
    assert r.code == 2 and "is a directory" in r.err
    r = cli("show", tmp_path)
    assert r.code == 2 and "is a directory, expected a knot file" in r.err


def test_a_missing_path_is_not_a_bundled_knot(cli):
    """Only a bare name is looked up among the bundled knots."""
    r = cli("show", "/nonexistent/kink.yaml")
    assert r.code == 2 and "no such knot file" in r.err
    assert "bare name: kink" in r.err
    assert cli("show", "kink").code == 0 and cli("show", "kink.yaml").code == 0


@pytest.mark.parametrize("command", [("solve", "granny", "--draw", "{out}/g.png"),
                                     ("network", "fig2", "--draw", "{out}/n.png")])
def test_a_closed_pipe_loses_no_picture(tmp_path, command):
    """``... --draw OUT | head -1``: the picture is written all the same, and the
    program ends quietly with status 0."""
    argv = " ".join(f"'{a.format(out=tmp_path)}'" for a in command)
    proc = subprocess.run(f"{sys.executable} -m knotasp {argv} | head -1", shell=True,
                          capture_output=True, text=True,
                          executable="/bin/bash")
    assert proc.stdout.count("\n") == 1 and "Traceback" not in proc.stderr
    out = Path(command[-1].format(out=tmp_path))
    assert out.is_file() and out.read_bytes()[:4] == b"\x89PNG"


@pytest.mark.skipif(not Path("/dev/full").exists(), reason="no /dev/full here")
def test_a_full_disk_is_one_line_and_exit_2():
    with open("/dev/full", "w") as full:
        proc = subprocess.run([sys.executable, "-m", "knotasp", "draw", "--state", KINK],
                              stdout=full, stderr=subprocess.PIPE, text=True)
    assert proc.returncode == 2
    assert proc.stderr.strip() == "knotasp: error: cannot write the output: No space left " \
                                  "on device"


def test_a_failure_part_way_leaves_the_file_that_was_there(tmp_path, monkeypatch):
    """An error while a picture is written: the earlier file is intact and no
    temporary file is left."""
    import matplotlib.figure

    from knotasp.drawing.picture import draw_state, save
    from knotasp import parse
    out = tmp_path / "x.svg"
    out.write_text("the earlier picture")

    def broken(self, f, **kw):
        f.write(b"<svg half")
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(matplotlib.figure.Figure, "savefig", broken)
    with pytest.raises(OSError):
        save(draw_state(parse(KINK)), out)
    assert out.read_text() == "the earlier picture"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["x.svg"]


def test_draw_json_goes_to_o_and_goal_needs_a_file(cli, tmp_path):
    out = tmp_path / "rope.json"
    r = cli("draw", "--state", KINK, "-o", out)
    assert r.code == 0 and r.out == ""
    assert json.loads(out.read_text())["state"] == KINK
    r = cli("draw", "--state", KINK, "--format", "json", "-o", tmp_path / "x.svg")
    assert r.code == 2 and "expected a .json file" in r.err
    r = cli("draw", "--state", KINK, "--goal")
    assert r.code == 2 and "--goal draws a knot file's goal state" in r.err
    r = cli("draw", "overhand", "--goal", "--format", "json")
    assert r.code == 0 and r.json()["state"] == "E_l-E_r"


def test_dpi_sets_the_size_of_a_png(cli, tmp_path):
    import matplotlib.image
    sizes = []
    for dpi in (50, 100):
        out = tmp_path / f"k{dpi}.png"
        assert cli("draw", "--state", KINK, "-o", out, "--dpi", dpi).code == 0
        sizes.append(matplotlib.image.imread(out).shape[1])
    assert abs(sizes[1] / sizes[0] - 2) < 0.1
    assert cli("draw", "--state", KINK, "--dpi", "0").code == 2


def test_ctrl_c_while_the_imports_run_is_no_traceback():
    """SIGINT once the program has begun importing clingo: "interrupted", status 130
    (or the run's own result, had it finished), never a traceback."""
    proc = subprocess.Popen([sys.executable, "-m", "knotasp", "solve", "overhand", "-q"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    maps = Path(f"/proc/{proc.pid}/maps")
    for _ in range(20000):  # until knotasp's imports have reached clingo's library
        try:
            if "clingo" in maps.read_text():
                break
        except OSError:
            pass
        time.sleep(0.0005)
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=60)
    assert "Traceback" not in err, err
    assert proc.returncode in (0, 130)
    if proc.returncode == 130:
        assert err.strip() == "knotasp: interrupted"


# -- numbers at the boundary --------------------------------------------------------------

@pytest.mark.parametrize("argv,expected", [
    (("solve", "overhand", "--max-crossings", "2147483647"), "--max-crossings: expected 0 to"),
    (("solve", "overhand", "--manipulators", "2147483648"), "--manipulators: expected 0 to"),
    (("solve", "overhand", "--manipulators", "4294967297"), "--manipulators: expected 0 to"),
    (("solve", "overhand", "--rank-time", "nan"), "--rank-time: expected a finite number"),
    (("solve", "overhand", "--rank-time", "inf"), "--rank-time: expected a finite number"),
    (("solve", "overhand", "--plans", "0"), "--plans: expected 1 to"),
    (("solve", "overhand", "--max-steps", "x"), "--max-steps: expected a whole number"),
    (("explain", "overhand", "--why-optimal", "--manipulators", "-3"),
     "--manipulators: expected 0 to"),
    (("check-plan", "overhand", "p.json", "--manipulators", "-3"),
     "--manipulators: expected 0 to"),
    (("convert", "--from", "gauss", "--to", "paper", "O1-U1-", "--cut", "-1"),
     "--cut: expected 0 to"),
])
def test_every_number_is_checked_at_the_boundary(cli, argv, expected):
    r = cli(*argv)
    assert r.code == 2 and expected in r.err, r.err


def test_an_unknown_option_shows_its_command_s_usage(cli):
    r = cli("solve", "overhand", "--frobnicate")
    assert r.code == 2
    assert "usage: knotasp solve" in r.err and "unrecognized arguments: --frobnicate" in r.err


def test_many_plans_end_within_the_rank_time(cli):
    """--plans 1000 with one second to rank: the plans ranked by then, said to be so
    (it had ranked each longer horizon for a second of its own, 100 s in all)."""
    start = time.perf_counter()
    r = cli("solve", "overhand", "--plans", "1000", "--rank-time", "1", "-q",
            "--format", "json")
    assert r.code == 0
    doc = r.json()
    assert doc["ranking_stopped"] and 1 <= len(doc["plans"]) < 1000
    # the work after the limit is one solve call at most: far less than ranking all
    assert time.perf_counter() - start < 60


def test_a_time_limit_on_the_whole_command_stops_the_ranking(cli):
    """--time-limit 1 with no --rank-time: ranking stops a second after the command
    started, and the plans ranked by then are given, said to be so."""
    r = cli("solve", "overhand", "--plans", "1000", "--rank-time", "0", "--time-limit", "1",
            "-q", "--format", "json")
    assert r.code == 0
    doc = r.json()
    assert doc["ranking_stopped"] and 1 <= len(doc["plans"]) < 1000


# -- one spelling of an operation's name --------------------------------------------------

@pytest.mark.parametrize("name", ["RO_IV(C3)", "ro_iv(c3)", "Ro_Iv(C3)", " RO_IV ( C3 ) "])
def test_explain_reads_every_spelling_of_a_name(cli, name):
    r = cli("explain", "overhand", "--op", name, "--format", "json")
    assert r.code == 0 and r.json()["applies"] and r.json()["operation"] == "RO_IV(C3)"


def test_a_crossing_named_by_a_bare_number_is_refused(cli, tmp_path):
    r = cli("explain", "overhand", "--op", "RO_IV(3)")
    assert r.code == 2 and "a crossing is written C3, not 3" in r.err
    plan = tmp_path / "p.json"
    plan.write_text(json.dumps({"operations": ["RO_IV(3)", "RO_IV(C2)", "RO_I(C1)"]}))
    r = cli("check-plan", "overhand", plan)
    assert r.code == 2 and "a crossing is written C3, not 3" in r.err


def test_check_plan_reads_every_spelling(cli, tmp_path):
    plan = tmp_path / "p.json"
    plan.write_text(json.dumps({"operations": ["ro_iv(c3)", "Ro_Iv(C2)", "RO_I( C1 )"]}))
    r = cli("check-plan", "overhand", plan)
    assert r.code == 0 and r.out.startswith("plan is valid")


# -- a goal that no plan reaches ----------------------------------------------------------

def test_both_ends_fixed_keep_the_knot_type(cli, tmp_path):
    """The overhand with both ends fixed cannot become the straight rope at any
    length: the message says so and why, for any --max-steps."""
    f = tmp_path / "both.yaml"
    f.write_text("initial: E_l-C1+a-C2+b-C3+a-C1+b-C2+a-C3+b-E_r\ngoal: E_l-E_r\n"
                 "fixed: [left, right]\n")
    for steps in ("3", "20", "200"):
        r = cli("solve", f, "--max-steps", steps, "--format", "json")
        assert r.code == 1 and r.json()["reason"] == "impossible-goal"
        assert "both ends are fixed" in r.err and "keep the knot type" in r.err
        assert "within" not in r.err


def test_a_search_that_reaches_every_state_says_no_plan_at_any_length(tmp_path):
    """With an extension loaded nothing is concluded in advance; the explicit search
    then reaches every state it can and says that no plan exists at any length."""
    task = loads("initial: E_l-C1+a-C2+b-C3+a-C1+b-C2+a-C3+b-E_r\ngoal: E_l-E_r\n"
                 "fixed: [left, right]\n")
    from knotasp import plan
    from knotasp.rules.encoding import KINDS, Encoding
    with pytest.raises(NoPlanError) as e:
        plan(task.initial, task.goal, fixed=task.fixed, max_steps=50,
             encoding=Encoding(KINDS, (str(ROOT / "docs" / "examples" / "two_loops.lp"),)))
    assert e.value.kind == "unreachable"
    assert "no plan at any length through states of at most 3 crossings" in e.value.message


# -- small things -------------------------------------------------------------------------

def test_gauss_codes_are_stable_under_a_round_trip():
    """paper -> gauss -> paper -> gauss gives the same code, also for ropes whose ends
    lie in different faces (the closing arc's crossings numbered along the code)."""
    sys.path.insert(0, str(ROOT / "bench"))
    from network_bench import random_state

    from knotasp.model.formats import from_code, to_code
    for n in range(3, 9):
        for seed in range(8):
            s = random_state(n, seed)
            g = to_code(s, "gauss")
            assert to_code(from_code(g, "gauss"), "gauss") == g, s.notation()


def test_the_knots_table_is_aligned_and_cut_at_words(cli):
    r = cli("knots")
    lines = r.out.splitlines()
    start = lines[0].index("description")
    knot = lines[0].index("knot ")
    for line in lines[1:]:
        assert line[start - 2:start] == "  " and line[start] != " ", line
        assert line[knot - 2:knot] == "  ", line
        desc = line[start:]
        assert len(desc) <= 60
        assert not desc.endswith("\u2026") or desc[-2].isalnum() or desc[-2] in ").", desc


def test_an_empty_code_is_no_empty_line(cli):
    r = cli("convert", "--from", "paper", "--to", "pd", "E_l-E_r")
    assert r.code == 0 and r.out == "[]\n"
    r = cli("convert", "--from", "paper", "--to", "gauss", "E_l-E_r")
    assert r.code == 0 and r.out == "" and "is empty" in r.err
    assert cli("convert", "--from", "pd", "--to", "paper", "[]").out == "E_l-E_r\n"


def test_one_manipulator_is_singular(cli, tmp_path):
    plan = tmp_path / "p.json"
    doc = cli("solve", "overhand", "--format", "json").json()
    plan.write_text(json.dumps(doc))
    r = cli("check-plan", "overhand", plan, "--manipulators", "0")
    assert r.code == 1 and "needs 1 manipulator, the task has 0" in r.out


# -- from-curve reads what draw writes, and what simulators give --------------------------

def _drawn(cli, tmp_path, name="overhand"):
    out = tmp_path / f"{name}.json"
    assert cli("draw", name, "-o", out).code == 0
    doc = json.loads(out.read_text())
    return out, doc["state"], doc["points"]


def test_from_curve_reads_draw_s_json_and_stdin(cli, tmp_path):
    out, state, _ = _drawn(cli, tmp_path)
    assert cli("from-curve", out).out.strip() == state
    proc = subprocess.run([sys.executable, "-m", "knotasp", "from-curve", "-"],
                          input=out.read_text(), capture_output=True, text=True)
    assert proc.returncode == 0 and proc.stdout.strip() == state


def test_repeated_points_and_vertical_steps_are_passed_over(cli, tmp_path):
    _, state, pts = _drawn(cli, tmp_path, "figure-eight")
    more = []
    for i, p in enumerate(pts):
        more.append(p)
        if i % 5 == 0:
            more.append(list(p))                    # the same point again
        if i % 7 == 0:
            more.append([p[0], p[1], p[2] + 1e-3])  # one above the other
    f = tmp_path / "sim.json"
    f.write_text(json.dumps(more))
    r = cli("from-curve", f)
    assert r.code == 0 and r.out.strip() == state
    f.write_text(json.dumps([(0, 0, 0), (1, 0, 0), (1, 0, 1), (2, 0, 1)]))
    assert cli("from-curve", f).out.strip() == "E_l-E_r"


@pytest.mark.parametrize("view,turn", [("x", [[0, 0, 1], [1, 0, 0], [0, 1, 0]]),
                                       ("y", [[0, 1, 0], [0, 0, 1], [1, 0, 0]]),
                                       ("0,0,-1", [[1, 0, 0], [0, -1, 0], [0, 0, -1]])])
def test_a_curve_seen_along_another_direction(cli, tmp_path, view, turn):
    """The drawn rope turned so that its z axis points along the view: seen along it,
    it is the same state (every crossing keeps its handedness)."""
    import numpy as np
    _, state, pts = _drawn(cli, tmp_path)
    f = tmp_path / "turned.npy"
    np.save(f, np.array(pts) @ np.array(turn, dtype=float).T)
    r = cli("from-curve", f, "--view", view)
    assert r.code == 0 and r.out.strip() == state, r.err
    assert cli("from-curve", f, "--view", "0,0,0").code == 2


# -- rule files -------------------------------------------------------------------------

def test_a_script_in_a_rule_file_gets_clingo_s_reason(cli, tmp_path):
    f = tmp_path / "script.lp"
    f.write_text("#script (python)\ndef f(): return 1\n#end.\n#program step(t).\n")
    r = cli("network", "overhand", "--encoding", f)
    assert r.code == 2 and f"{f}:1: cannot parse the rules: python support not available" \
        in r.err


@pytest.mark.parametrize("command", [("network", "overhand"),
                                     ("explain", "overhand", "--op", "RO_IV(C3)"),
                                     ("solve", "overhand", "-q")])
def test_an_include_of_a_device_is_refused_not_waited_on(tmp_path, command):
    """#include "/dev/stdin" would make clingo read the terminal: refused with its
    line, while standard input stays open and empty."""
    f = tmp_path / "inc.lp"
    f.write_text('% reads the terminal\n#include "/dev/stdin".\n')
    proc = subprocess.Popen([sys.executable, "-m", "knotasp", *command, "--encoding", str(f)],
                            stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    try:
        out, err = proc.communicate(timeout=60)  # stdin is never closed by the test...
    except subprocess.TimeoutExpired:          # ... communicate closes it: so check
        proc.kill()
        raise
    assert proc.returncode == 2 and f"{f}:2: #include \"/dev/stdin\": not a regular file" \
        in err


def test_ctrl_c_ends_a_long_grounding_at_once(tmp_path):
    """A rule that grounds 9 million atoms a state runs for minutes; Ctrl-C during its
    grounding ends the program with "interrupted" and status 130 at once (it had taken
    47 s: clingo's interrupt does not reach its grounder)."""
    f = tmp_path / "big.lp"
    f.write_text("#program step(t).\nbig(t,X,Y) :- X=1..3000, Y=1..3000, len(t,_).\n")
    proc = subprocess.Popen([sys.executable, "-m", "knotasp", "network", "overhand", "-q",
                             "--encoding", str(f)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    time.sleep(3)  # well inside the grounding
    assert proc.poll() is None
    start = time.perf_counter()
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=60)
    took = time.perf_counter() - start
    *warnings, last = err.strip().splitlines()  # big/3 is used by nothing: a warning
    assert proc.returncode == 130 and last == "knotasp: interrupted" and out == ""
    assert all(": warning: big/3 is defined but nothing uses it" in w for w in warnings)
    assert took < 10  # far above the milliseconds it takes, far below the grounding


# -- documented limits where the cost grows fast ------------------------------------------

def _many(n: int, layers: bool) -> str:
    first = " ".join(f"C{i}+" + ("a" if layers else "") for i in range(1, n + 1))
    second = " ".join(f"C{i}+" + ("b" if layers else "") for i in range(1, n + 1))
    return f"E_l {first} {second} E_r"


def test_layers_are_inferred_up_to_the_documented_limit(cli):
    from knotasp import limits
    r = cli("show", "--state", _many(limits.INFER_CROSSINGS + 2, False))
    assert r.code == 2 and "write the layers (a/b)" in r.err
    assert f"at most {limits.INFER_CROSSINGS} crossings" in r.err


def test_ground_refuses_a_state_past_its_limit(cli):
    from knotasp import limits
    s = "E_l-" + "-".join(f"C{i}+a-C{i}+b" for i in range(1, limits.GROUND_CROSSINGS + 2)) \
        + "-E_r"
    r = cli("ground", "--state", s)
    assert r.code == 2 and f"at most {limits.GROUND_CROSSINGS} crossings" in r.err


def test_identify_simplifies_before_it_counts(cli):
    """A rope of 20 kinks closes to 20 crossings, past the Jones polynomial's limit,
    but simplifies to the unknot."""
    s = "E_l-" + "-".join(f"C{i}+a-C{i}+b" for i in range(1, 21)) + "-E_r"
    r = cli("identify", "--state", s)
    assert r.code == 0 and r.out.splitlines()[0] == "unknot"


def test_from_curve_does_not_test_planarity_of_a_curve_s_projection(cli, tmp_path,
                                                                    monkeypatch):
    """The projection of a curve in space is planar by construction: from-curve reads
    10^4 points without the planarity test that had taken most of its time."""
    import knotasp.model.planarity
    out, state, _ = _drawn(cli, tmp_path)

    def refuse(*a, **k):
        raise AssertionError("planarity tested")
    monkeypatch.setattr(knotasp.model.planarity, "is_realizable", refuse)
    import knotasp.cli
    monkeypatch.setattr(knotasp.cli, "is_realizable", refuse, raising=False)
    r = cli("from-curve", out, "--format", "json")
    assert r.code == 0 and r.json()["state"] == state and r.json()["realizable"] is True
