"""The README's set-up, as a newcomer follows it: an editable install reads the rules
from the checkout, so an edit to encodings/ is seen at the next run."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


def _readme_install_command() -> str:
    """The README's first set-up line: the install, before ``&&``."""
    text = (ROOT / "README.md").read_text()
    block = text.split("## Set-up", 1)[1].split("```sh", 1)[1].split("```", 1)[0]
    first = block.strip().splitlines()[0]
    return first.split("&&", 1)[0].strip()


def test_the_readme_installs_editable():
    """The README's install is editable: what the reader edits is what runs."""
    cmd = _readme_install_command()
    assert cmd.startswith("pip install -e ") or cmd.startswith("pip install --editable ")


def _venv(tmp_path: Path, packages: str) -> tuple[Path, dict]:
    """A new virtual environment under ``tmp_path`` that also sees the folder
    ``packages`` (a path file): its python, and the environment to run it in."""
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    py = venv / "bin" / "python"
    site = subprocess.run([str(py), "-c", "import sysconfig; print(sysconfig.get_paths()"
                           "['purelib'])"], check=True, capture_output=True,
                          text=True).stdout.strip()
    Path(site, "outer.pth").write_text(packages + "\n")
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    return py, env


@pytest.mark.slow
def test_a_fresh_install_sees_an_edit_to_the_realizability_table(tmp_path):
    """A copy of the checkout, installed as the README says (editable, in a new
    virtual environment that sees this one's dependencies), then edited as
    docs/criteria.md tells: the case study's first grasp changes from T_c- to T_p-,
    and --version names the copy's encodings folder."""
    copy = tmp_path / "knotasp"
    shutil.copytree(ROOT, copy, ignore=shutil.ignore_patterns(
        ".git", "*.egg-info", "__pycache__", "build", ".hypothesis"))
    # the dependencies (clingo, networkx, pyyaml) from this environment, after its own
    py, env = _venv(tmp_path, sysconfig.get_paths()["purelib"])
    install = _readme_install_command().split()[1:]  # ["install", "-e", "'.[test]'"]
    args = [a.strip("'\"").replace(".[test]", ".") for a in install]
    subprocess.run([str(py), "-m", "pip", "install", "--quiet", "--no-deps", *args],
                   cwd=copy, check=True, env=env)
    knotasp = [str(py), "-m", "knotasp"]
    elsewhere = tmp_path / "elsewhere"  # not the checkout: the install must be what runs
    elsewhere.mkdir()

    def run(*a):
        return subprocess.run([*knotasp, *a], cwd=elsewhere, capture_output=True, text=True,
                              env=env, check=True).stdout

    assert str(copy / "encodings") in run("--version")
    assert "grasp: T_c- of L_{3b,r}   (realizability 1)" in run("solve", "overhand")
    table = copy / "encodings" / "grasp" / "realizability.lp"
    old = 'realizability("IV",raveling,tail,t_c,"-",100).'
    assert old in table.read_text()
    table.write_text(table.read_text().replace(old, 'realizability("IV",raveling,tail,'
                                                    't_c,"-",  0).'))
    out = run("solve", "overhand", "--verbose")
    assert "grasp: T_p- of L_{3b,r}   (realizability 0.5)" in out
    assert f"encodings: {copy / 'encodings'}" in out


#: the core planner's dependencies (pyproject.toml's dependencies, and theirs), by the
#: names they are imported under
CORE = ("clingo", "networkx", "yaml", "_yaml", "cffi", "_cffi_backend", "pycparser")


@pytest.mark.slow
def test_the_core_install_runs_without_the_extras(tmp_path):
    """knotasp installed with its core dependencies alone (clingo, networkx, pyyaml: no
    numpy, no matplotlib, no MuJoCo), in a new virtual environment that sees only
    those of this one: the planner's commands run, and a command that needs an extra
    says which, in one line, with exit status 2 and no traceback."""
    import importlib.util
    deps = tmp_path / "core"
    deps.mkdir()
    for name in CORE:   # each package (or module) and its metadata, linked
        spec = importlib.util.find_spec(name)
        if spec is None or spec.origin is None:
            continue
        origin = Path(spec.origin)
        path = origin.parent if origin.name == "__init__.py" else origin
        (deps / path.name).symlink_to(path)
        for meta in path.parent.glob(f"{name}-*.dist-info"):
            (deps / meta.name).symlink_to(meta)
    py, env = _venv(tmp_path, str(deps))
    copy = tmp_path / "knotasp"   # a copy: a build leaves files in the tree it builds
    shutil.copytree(ROOT, copy, ignore=shutil.ignore_patterns(
        ".git", "*.egg-info", "__pycache__", "build", ".hypothesis"))
    subprocess.run([str(py), "-m", "pip", "install", "--quiet", "--no-deps", str(copy)],
                   check=True, env=env, cwd=tmp_path)
    gone = subprocess.run([str(py), "-c", "import numpy"], capture_output=True, env=env)
    assert gone.returncode != 0, "numpy is importable: not a core install"

    def run(*a):
        return subprocess.run([str(py), "-m", "knotasp", *a], cwd=tmp_path,
                              capture_output=True, text=True, env=env, timeout=300)

    for args in (("show", "kink"), ("identify", "overhand"),
                 ("solve", "overhand", "--manipulators", "3"), ("network", "fig2", "-q"),
                 ("calibrate", "--help")):
        r = run(*args)
        assert r.returncode == 0 and "Traceback" not in r.stderr, (args, r.stderr[-800:])
    for args, extra in ((("draw", "kink", "-o", str(tmp_path / "k.png")), "draw"),
                        (("simulate", "kink"), "sim"), (("calibrate",), "sim")):
        r = run(*args)
        assert r.returncode == 2 and "Traceback" not in r.stderr, (args, r.stderr[-800:])
        assert r.stderr.strip().count("\n") == 0 and f"knotasp[{extra}]" in r.stderr, \
            (args, r.stderr)
