"""Bad input that once gave a traceback or took unbounded time or memory: each is one
line of message and exit 2 (docs/limits.md)."""

from __future__ import annotations

import os

import pytest

HUGE = "9" * 4400  # past Python's own 4,300 digits for int()
KINKS = "E_l-C1+a-C1+b-E_r"


def _one_line_exit_2(r, *words):
    assert r.code == 2, (r.code, r.err)
    assert "Traceback" not in r.err and r.err.strip(), r.err
    for w in words:
        assert w in r.err, r.err


def test_a_crossing_number_of_thousands_of_digits(cli):
    _one_line_exit_2(cli("show", "--state", f"E_l-C{HUGE}+a-C{HUGE}+b-E_r"), "9 digits")
    _one_line_exit_2(cli("explain", "kink", "--op", f"RO_IV(C{HUGE})"), "9 digits")


@pytest.mark.parametrize("text", ["٥", "1_0", "²", "1e400", "nan"])
def test_numbers_are_ascii_digits(cli, text):
    option = "--rank-time" if "e" in text or text == "nan" else "--manipulators"
    _one_line_exit_2(cli("solve", "kink", option, text), option)


def test_digits_of_other_scripts_are_no_crossing_number(cli):
    _one_line_exit_2(cli("show", "--state", "E_l-C٥+a-C٥+b-E_r"), "not state notation")


@pytest.mark.parametrize("code", ["~" * 50000 + "1", "[" * 50000, "[(1,2,3,4)] + 1",
                                  "__import__('os')"])
def test_a_pd_or_twisted_code_is_not_python(cli, code):
    for fmt in ("pd", "twisted"):
        _one_line_exit_2(cli("convert", "--from", fmt, "--to", "paper", code), "expected")


def test_pd_codes_as_python_writes_them_still_read(cli):
    r = cli("convert", "--from", "pd", "--to", "paper", "[(1,5,2,4),(3,1,4,6),(5,3,6,2),]")
    assert r.code == 0 and r.out.strip() == "E_l-C1-a-C2-b-C3-a-C1-b-C2-a-C3-b-E_r"


def test_a_letter_outside_ascii_in_a_rule(cli, tmp_path):
    bad = tmp_path / "e.lp"
    bad.write_bytes("p :- é.\n".encode())
    _one_line_exit_2(cli("network", "kink", "--encoding", bad, "--depth", "1"),
                     "e.lp:1", "not ASCII")
    ok = tmp_path / "ok.lp"
    ok.write_text('% é in a comment\nq("é").\n', encoding="utf-8")
    assert cli("network", "kink", "--encoding", ok, "--depth", "1").code == 0


def test_a_rule_file_that_includes_itself_twice(cli, tmp_path):
    f = tmp_path / "self.lp"
    f.write_text('#include "self.lp".\n#include "self.lp".\n')
    from knotasp.rules.control import check_includes
    check_includes(f)  # each file read once: returns at once
    assert cli("network", "kink", "--encoding", f, "--depth", "1").code == 0


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no named pipes")
def test_a_pipe_as_a_plan_or_curve_file(cli, tmp_path):
    fifo = tmp_path / "plan.json"
    os.mkfifo(fifo)
    _one_line_exit_2(cli("check-plan", "kink", fifo), "not a regular file")
    curve = tmp_path / "curve.csv"
    os.mkfifo(curve)
    _one_line_exit_2(cli("from-curve", curve), "not a regular file")


def test_npy_headers_that_lie(cli, tmp_path):
    pytest.importorskip("numpy")
    unclosed = tmp_path / "a.npy"
    unclosed.write_bytes(b"\x93NUMPY\x01\x00\x36\x00{'descr': '<f8', 'fortran_order': False, "
                         b"'shape': (3,")
    _one_line_exit_2(cli("from-curve", unclosed), "not a NumPy array file")
    header = b"{'descr': '<f8', 'fortran_order': False, 'shape': (100000000000, 3), }"
    header += b" " * (128 - 10 - len(header) - 1) + b"\n"
    huge = tmp_path / "b.npy"
    huge.write_bytes(b"\x93NUMPY\x01\x00" + len(header).to_bytes(2, "little") + header)
    _one_line_exit_2(cli("from-curve", huge), "more than the", "bytes of the file hold")


def test_options_are_never_abbreviated_and_solve_takes_a_state(cli):
    r = cli("solve", "--state", KINKS)
    assert r.code == 0 and "RO_I(C1)" in r.out
    _one_line_exit_2(cli("solve", "kink", "--manip", "2"), "unrecognized arguments")
    r = cli("solve", "overhand", "--goal", KINKS)
    assert r.code == 0 and "3 -> 1 crossings" in r.out
    _one_line_exit_2(cli("solve"), "knot FILE or --state")
    _one_line_exit_2(cli("solve", "kink", "--state", KINKS), "one of them")


@pytest.mark.parametrize("region", [5, [[1, 2, 3]], [{"role": 1, "segment": "x"}], "tail"])
def test_a_plan_file_whose_step_is_of_the_wrong_shape(cli, tmp_path, region):
    import json
    r = cli("solve", "overhand", "--format", "json")
    doc = json.loads(r.out)
    doc["plans"][0]["steps"][0]["region"] = region
    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps(doc))
    _one_line_exit_2(cli("draw-plan", "overhand", plan, "-o", tmp_path / "x.svg"),
                     "plan.json", '"region"')
    assert not (tmp_path / "x.svg").exists()


LABEL_OF_NO_CROSSING = """#program step(t).
op(t,xx(K),"X",crossing) :- seg(t,K), K = 0.
ins(t,xx(K),K,1,new(1),a)  :- op(t,xx(K),"X",crossing).
ins(t,xx(K),K,2,new(1),b) :- op(t,xx(K),"X",crossing).
new_sign(t,xx(K),new(1),"+") :- op(t,xx(K),"X",crossing).
#program name(t).
label(t,xx(K),xx(new(2))) :- op(t,xx(K),"X",crossing).
"""


def test_an_extension_label_of_a_crossing_it_does_not_insert(cli, tmp_path):
    f = tmp_path / "label.lp"
    f.write_text(LABEL_OF_NO_CROSSING)
    _one_line_exit_2(cli("network", "straight", "--ops", "crossing", "--encoding", f,
                         "--depth", "1"), "names the new crossing new(2)")
    _one_line_exit_2(cli("solve", "--state", "E_l-E_r", "--goal", KINKS, "--encoding", f),
                     "names the new crossing new(2)")


def test_a_state_past_the_crossing_limit_is_refused_at_once(cli, tmp_path):
    from knotasp import limits
    n = limits.STATE_CROSSINGS + 1
    kinks = "E_l-" + "".join(f"C{i}+a-C{i}+b-" for i in range(1, n + 1)) + "E_r"
    _one_line_exit_2(cli("show", "--state", kinks), f"at most {limits.STATE_CROSSINGS}")
    f = tmp_path / "many.yaml"
    f.write_text(f"initial: {kinks}\ngoal: E_l-E_r\n")
    _one_line_exit_2(cli("show", f), "many.yaml", "crossings")
    gauss = ",".join(f"{i}+c,{i}-c" for i in range(1, n + 1))
    _one_line_exit_2(cli("show", "--code", "ext-gauss", gauss), "crossings")


def test_a_large_crossing_network_is_announced(cli):
    r = cli("network", "overhand", "--ops", "crossing", "--max-crossings", "4")
    assert r.code == 0 and "warning" not in r.err
    import subprocess
    import sys
    proc = subprocess.Popen([sys.executable, "-m", "knotasp", "network", "overhand", "--ops",
                             "crossing", "--max-crossings", "99", "-q"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    try:
        first = proc.stderr.readline()  # said before the work starts
    finally:
        proc.kill()
        proc.wait()
    assert first.startswith("knotasp: warning: crossing operations from 3 crossings up to 99")


def test_an_output_through_a_symlink_keeps_the_link(cli, tmp_path):
    target = tmp_path / "real.svg"
    target.write_text("old")
    link = tmp_path / "link.svg"
    link.symlink_to(target)
    assert cli("draw", "kink", "-o", link).code == 0
    assert link.is_symlink() and target.read_text().startswith("<?xml")


def test_a_device_or_a_place_with_no_files_is_no_output(cli, tmp_path):
    if os.path.exists("/dev/null"):
        dev = tmp_path / "null.svg"
        try:
            os.symlink("/dev/null", dev)
        except OSError:
            pytest.skip("no symlinks")
        _one_line_exit_2(cli("draw", "kink", "-o", dev), "device or pipe")
        assert os.path.exists("/dev/null") and not os.path.isfile("/dev/null")
    if os.path.isdir("/proc/self"):
        _one_line_exit_2(cli("draw", "kink", "-o", "/proc/x.svg"), "/proc/x.svg",
                         "no file can be written")
