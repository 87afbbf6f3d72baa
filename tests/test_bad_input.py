"""Bad input to every command-line tool: the contract of README "Conventions".

For every bad input a tool must
  * exit with code 2,
  * write exactly one non-empty line to stderr, containing "error" and naming the offending value
    (each case lists the substrings it must contain: the option as typed and/or the bad value),
  * never print a Python traceback,
  * fail fast: validate before anything heavy (model compile of a closed loop, a simulation, a
    study) runs, so each case has a time limit of seconds.

The tools are called in-process (``tuvgen.<tool>.main(argv)``) for speed; argparse's SystemExit is
caught and its code taken, and an uncaught exception is turned into the traceback a real run would
print. Python warnings are printed to stderr as a real run (default filters) would. Subprocesses are
used only where a real process is the point: a broken pipe, ``python -m tuvgen`` and the console
script. TUVGEN_STORE always points into tmp_path (no test touches ~/.cache); TUVGEN_CACHE (compiled
libraries) is respected if set, else a per-session temporary directory is used.
"""
from __future__ import annotations

import importlib
import os
import re
import shutil
import signal
import sqlite3
import subprocess
import sys
import time
import traceback
import warnings
from contextlib import redirect_stdout
from dataclasses import dataclass
from io import StringIO
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
TOOLS = ["linearize", "simulate", "idmax", "track", "robustness", "roa", "reproduce", "params", "export",
         "hardware", "montecarlo", "cable", "identify", "compare"]
DEFAULT_LIMIT = 10.0  # [s] a bad input is refused within seconds, never after a study


# ------------------------------------------------------------------------------------------ cases
@dataclass(frozen=True)
class Bad:
    tool: str
    name: str
    argv: tuple
    expect: tuple                 # substrings the one stderr line must contain (case-sensitive)
    limit: float = DEFAULT_LIMIT  # [s] wall time allowed until the error
    forbid: tuple = ()            # substrings it must not contain
    pattern: str | None = None    # a regular expression it must match

    @property
    def id(self) -> str:
        return f"{self.tool}-{self.name}"


def _cases() -> list[Bad]:
    """The table of cases, as data: tests/data/bad_inputs.toml."""
    import tomllib
    with open(Path(__file__).parent / "data" / "bad_inputs.toml", "rb") as fh:
        rows = tomllib.load(fh)["case"]
    return [Bad(r["tool"], r["name"], tuple(r["argv"]), tuple(r["expect"]), r.get("limit", DEFAULT_LIMIT),
                tuple(r.get("forbid", ())), r.get("pattern")) for r in rows]


CASES = _cases()

assert len({c.id for c in CASES}) == len(CASES), "case ids must be unique"
assert {c.tool for c in CASES} == set(TOOLS), "every tool has bad-input cases"


# ------------------------------------------------------------------------------------------ fixtures
@pytest.fixture(scope="session")
def cache_env(tmp_path_factory):
    """TUVGEN_CACHE as given, else one temporary directory for the session (never ~/.cache)."""
    return os.environ.get("TUVGEN_CACHE") or str(tmp_path_factory.mktemp("tuvgen-cache"))


@pytest.fixture(autouse=True)
def isolated_env(monkeypatch, tmp_path, cache_env):
    monkeypatch.setenv("TUVGEN_STORE", str(tmp_path / "store" / "results.sqlite"))
    monkeypatch.setenv("TUVGEN_CACHE", cache_env)
    monkeypatch.delenv("TUVGEN_PROGRESS", raising=False)


@pytest.fixture(autouse=True)
def no_stray_nonexistent():
    """Running as root, today's code may create /nonexistent/... (mkdir -p of a bad --out): remove what
    a test created, so later cases still see a missing directory and the machine is left as found."""
    root = Path("/nonexistent")
    existed = root.exists()
    yield
    if not existed and root.exists():
        shutil.rmtree(root, ignore_errors=True)


@pytest.fixture(scope="module")
def params_template() -> str:
    """A complete, valid parameter file for C2, from the tool that writes one."""
    out = StringIO()
    with redirect_stdout(out):
        rc = importlib.import_module("tuvgen.params").main(["--case", "C2"])
    assert rc in (0, None), f"python -m tuvgen.params --case C2 failed (rc {rc})"
    text = out.getvalue()
    assert "[parameters]" in text, text
    return text


def _set_line(text: str, key: str, new: str | None) -> str:
    pat = re.compile(rf"^{re.escape(key)}\s*=.*$", re.M)
    assert pat.search(text), f"{key} not in the template"
    return pat.sub("" if new is None else new, text, count=1)


BIG = "9" * 400  # an integer no float holds
_LAZY = {"w0_million.csv"}


def _hostile_files(template: str) -> dict:
    """Files of issue 22's hostile inputs: shapes, overflow, binary, unknown fields, runaway sizes."""
    return {
        "cond_not_table.toml": "current = 5\n",
        "cond_array.toml": "[[sea]]\nHs = 1\n",
        "cond_bigint.toml": f'[current]\nc0 = {{ value = {BIG}, unit = "m/s" }}\n',
        "cond_typo.toml": '[sea]\nHs = { value = 2.0, unit = "m", typo = 7 }\nTp = { value = 8.0, unit = "s" }\n',
        "cond_empty.toml": "",
        "cond_negdepth.toml": ('[current]\ndepths = { value = [-10, -5], unit = "m" }\n'
                               'speeds = { value = [0.3, 0.2], unit = "m/s" }\n'),
        "cond_fast_heave.toml": '[heave]\namplitude = { value = 1.0, unit = "m" }\nperiod = { value = 1e-6, unit = "s" }\n',
        "cond_rao.toml": ('[sea]\nHs = { value = 2.0, unit = "m" }\nTp = { value = 8.0, unit = "s" }\n[ship]\n'
                          'omega = { value = [1.0, 0.5], unit = "rad/s" }\nrao = { value = [1.0, 0.5], unit = "-" }\n'
                          'phase = { value = [0, 0], unit = "deg" }\n'),
        "params_bigint.toml": _set_line(template, "L", f'L = {{ value = {BIG}, unit = "m" }}'),
        "params_typo.toml": _set_line(template, "m_v", 'm_v = { value = 200.0, unit = "kg", typo = 7 }'),
        "params_huge.toml": _set_line(template, "L", 'L = { value = 1e308, unit = "m" }'),
        "params_tiny.toml": _set_line(template, "m_v", 'm_v = { value = 1e-300, unit = "kg" }'),
        "params_list.json": "[1, 2, 3]\n",
        "hw_bigint.toml": f'[sensors]\nsigma_depth = {{ value = {BIG}, unit = "m" }}\n',
        "binary.csv": bytes(range(128, 256)) * 8,
        "heave_fine.csv": "t_s,z0_m\n" + "".join(f"{i * 1e-9!r},{0.1 * i!r}\n" for i in range(10))
                          + "".join(f"{1 + 50.0 * i!r},{0.1 * i!r}\n" for i in range(10)),
        "heave_nan.csv": "t_s,z0_m\n0,0\n1,nan\n2,0\n3,0\n4,0\n5,0\n6,0\n",
        "w0_million.csv": "0.1,0.1,0,0\n" * 1_000_000,
    }


def write_inputs(tmp: Path, template: str, argv=()) -> None:
    """The files the cases name as {tmp}/...: broken parameter files and stores."""
    files = {
        "unknown_key.toml": template + 'bogus_key = { value = 1.0, unit = "m" }\n',
        "no_value.toml": _set_line(template, "m_v", 'm_v = { unit = "kg" }'),
        "missing_param.toml": _set_line(template, "CD_m1", None),
        "wrong_unit.toml": _set_line(template, "L", 'L = { value = 100.0, unit = "ft" }'),
        "negative_mass.toml": _set_line(template, "m_v", 'm_v = { value = -5.0, unit = "kg" }'),
        "text_value.toml": _set_line(template, "m_v", 'm_v = { value = "heavy", unit = "kg" }'),
        "nan_value.toml": _set_line(template, "m_v", 'm_v = { value = nan, unit = "kg" }'),
        "malformed.toml": "label = \"oops\"\n[parameters\nL = { value = 100.0, unit = \"m\" \n",
        "notes.txt": "my notes about the towed vehicle; this is not a database\n" * 20,
        "notadir": "a regular file where a directory is expected\n",
        "w0_three_columns.csv": "# x_n, x_n+1 [deg], xd_n, xd_n+1 [deg/s]\n1,1,1,1\n1,2,3\n",
        "w0_nan.csv": "1,1,1,1\n0.5,0.5,inf,0.5\n",
        "w0_empty.csv": "# nothing but a comment\n",
        # hardware files (tuvgen.hardware.spec): an unknown key, a value without its unit, a servo that cannot lag
        "hw_unknown_key.toml": '[sensors]\nsigma_depth = { value = 0.05, unit = "m" }\nbogus = 1\n',
        "hw_no_unit.toml": '[sensors]\nsigma_attitude = { value = 0.2 }\n',
        "hw_tau_zero.toml": '[servo]\ntau = { value = 0.0, unit = "s" }\nrate_limit = { value = 60.0, unit = "deg/s" }\n',
        # conditions files of the waves' water motion (--wave-kinematics): a heading that is none, a depth <= 0
        "sea_heading.toml": '[sea]\nHs = { value = 2.0, unit = "m" }\nTp = { value = 8.0, unit = "s" }\nheading = "beam"\n',
        "sea_depth.toml": '[sea]\nHs = { value = 2.0, unit = "m" }\nTp = { value = 8.0, unit = "s" }\n'
                          'depth = { value = -5.0, unit = "m" }\n',
    }
    files.update(_design_and_config_files(template))
    files.update(_hostile_files(template))
    for name, text in files.items():
        if name in _LAZY and not any(name in a for a in argv):
            continue  # a large file, written only for the case that names it
        (tmp / name).write_bytes(text) if isinstance(text, bytes) else (tmp / name).write_text(text)
    for name in ("mem.csv", "mem.toml"):  # an input that exists and cannot be read (EIO, also for root)
        if not (tmp / name).is_symlink():
            (tmp / name).symlink_to("/proc/self/mem")
    from tuvgen.studies.store import Store
    Store(tmp / "other_columns.sqlite").close()
    db = sqlite3.connect(tmp / "other_columns.sqlite")
    with db:
        db.execute("ALTER TABLE results ADD COLUMN comment TEXT")
    db.close()
    db = sqlite3.connect(tmp / "foreign.sqlite")
    with db:
        db.execute("CREATE TABLE songs (title TEXT, artist TEXT)")
        db.execute("INSERT INTO songs VALUES ('Yellow Submarine', 'The Beatles')")
    db.close()


def _design_and_config_files(template: str) -> dict:
    """Design files (issue 21): one for another vehicle (C3), another order (n = 2), one serving only lq-state; a
    malformed, a truncated, an edited and an unknown-keyed one; a configuration with an unknown option and one of
    another tool; a parameter file holding a run-time entry."""
    import json

    import tuvgen
    from tuvgen.control.design_file import SavedDesign
    d = tuvgen.design(tuvgen.find_equilibrium(tuvgen.case("C2"), 1))
    good = json.dumps(d.saved().to_dict(), indent=1)
    c3 = json.dumps(tuvgen.design(tuvgen.find_equilibrium(tuvgen.case("C3"), 1)).saved().to_dict(), indent=1)
    n2 = json.dumps(tuvgen.design(tuvgen.find_equilibrium(tuvgen.case("C2"), 2)).saved().to_dict(), indent=1)
    lq = tuvgen.design(tuvgen.find_equilibrium(tuvgen.case("C2"), 1), controllers=["lq-state"])
    edited = json.loads(good)
    edited["gains"]["K"][0][0] *= 1.001
    unknown = {**json.loads(good), "comment": "mine"}
    assert SavedDesign.from_dict(json.loads(good)).digest == d.digest
    head = '[tuvgen]\nformat = "tuvgen-config/1"\ntool = "simulate"\n'
    return {
        "design_c3.json": c3, "design_n2.json": n2, "design_lq.json": json.dumps(lq.saved().to_dict()),
        "design_malformed.json": good.replace(":", " ", 3), "design_truncated.json": good[: len(good) // 2],
        "design_edited.json": json.dumps(edited), "design_unknown_key.json": json.dumps(unknown),
        "config_unknown.toml": head + "[options]\nbogus_option = 3\n",
        "config_other_tool.toml": '[tuvgen]\nformat = "tuvgen-config/1"\ntool = "idmax"\n',
        "config_truncated.toml": head + "[options]\ncontroller = \"lq-",
        "runtime_entry.toml": template + 'z0 = { value = 1000.0, unit = "m" }\n',
        "base_c2_runtime.toml": 'base = "C2"\n[parameters]\nv0dot = { value = 0.1, unit = "m/s^2" }\n',
        "base_unknown.toml": 'base = "C9"\n[parameters]\n',
    }


# ------------------------------------------------------------------------------------------ running
class _Deadline(BaseException):
    """Raised in the main thread when a case overruns its time limit (BaseException: not swallowed)."""


def _on_alarm(signum, frame):
    raise _Deadline()


def _show_warning(message, category, filename, lineno, file=None, line=None):
    sys.stderr.write(warnings.formatwarning(message, category, filename, lineno, line))


def call_tool(tool: str, argv: list[str], limit: float) -> tuple[object, float]:
    """tuvgen.<tool>.main(argv) as a process would behave: returns (exit code, seconds).

    SystemExit gives its code (a string code is printed, exit 1, as Python does); an uncaught exception
    prints its traceback to stderr (exit 1); overrunning `limit` seconds is interrupted ("timeout")."""
    mod = importlib.import_module(f"tuvgen.{tool}")
    old = signal.signal(signal.SIGALRM, _on_alarm)
    t0 = time.perf_counter()
    try:
        with warnings.catch_warnings():
            # the interpreter's default filters, shown on stderr as a real run shows them
            warnings.resetwarnings()
            warnings.filterwarnings("default", category=DeprecationWarning, module="__main__")
            for cat in (DeprecationWarning, PendingDeprecationWarning, ImportWarning, ResourceWarning):
                warnings.filterwarnings("ignore", category=cat)
            warnings.showwarning = _show_warning
            signal.setitimer(signal.ITIMER_REAL, limit + 1.0)
            try:
                rc = mod.main(list(argv))
            except SystemExit as exc:
                rc = exc.code
                if rc is None:
                    rc = 0
                elif not isinstance(rc, int):
                    print(rc, file=sys.stderr)
                    rc = 1
            except _Deadline:
                rc = "timeout"
            except Exception:  # what the interpreter would print for an uncaught exception
                traceback.print_exc()
                rc = 1
            finally:
                signal.setitimer(signal.ITIMER_REAL, 0)
    finally:
        signal.signal(signal.SIGALRM, old)
    return rc, time.perf_counter() - t0


def check_one_line_error(case: Bad, rc, err: str, elapsed: float) -> list[str]:
    problems = []
    if rc == "timeout":
        problems.append(f"no error within {case.limit:g} s (something heavy ran before validation)")
    elif rc != 2:
        problems.append(f"exit code {rc!r}, expected 2")
    if elapsed > case.limit:
        problems.append(f"took {elapsed:.1f} s, limit {case.limit:g} s")
    if "Traceback" in err:
        problems.append("traceback on stderr")
    lines = err.rstrip("\n").split("\n") if err.strip() else []
    if len(lines) != 1 or not lines[0].strip():
        problems.append(f"stderr has {len(lines)} lines, expected exactly one non-empty line")
    text = lines[-1] if lines else ""  # the last line is where an error, if any, is
    if len(lines) == 1:
        if "error" not in text.lower():
            problems.append("the line does not say 'error'")
        missing = [s for s in case.expect if s not in text]
        if missing:
            problems.append(f"the line does not name {missing}")
        present = [s for s in case.forbid if s in text]
        if present:
            problems.append(f"the line must not say {present}")
        if case.pattern and not re.search(case.pattern, text):
            problems.append(f"the line does not match {case.pattern!r}")
    return problems


@pytest.mark.parametrize("case", CASES, ids=[c.id for c in CASES])
def test_bad_input(case: Bad, tmp_path, capfd, request):
    argv = [a.replace("{tmp}", str(tmp_path)) for a in case.argv]
    if any("{tmp}" in a for a in case.argv):
        write_inputs(tmp_path, request.getfixturevalue("params_template"), argv)
    capfd.readouterr()
    rc, elapsed = call_tool(case.tool, argv, case.limit)
    out, err = capfd.readouterr()
    problems = check_one_line_error(case, rc, err, elapsed)
    if problems:
        shown = err if len(err) < 3000 else err[:1500] + "\n...\n" + err[-1500:]
        pytest.fail(f"python -m tuvgen.{case.tool} {' '.join(argv)}: " + "; ".join(problems)
                    + f"\n--- exit code {rc!r}, {elapsed:.1f} s; stderr:\n{shown}", pytrace=False)


# ------------------------------------------------------------------------------------------ --help
_UNIT = r"(?:m|s|deg|deg/s|m/s|m/s\^2|rad|rad/s|kg|1/s)"
UNIT_IN_BRACKETS = re.compile(rf"\[{_UNIT}(?:,\s*{_UNIT})*\]")  # [m], [s], [deg], [deg, deg/s] ...


@pytest.mark.parametrize("tool", TOOLS)
def test_help(tool, capfd):
    capfd.readouterr()
    rc, elapsed = call_tool(tool, ["--help"], DEFAULT_LIMIT)
    out, err = capfd.readouterr()
    assert rc == 0, f"--help exit code {rc!r}; stderr:\n{err}"
    assert out.strip(), "--help printed nothing on stdout"
    assert "Traceback" not in err, err
    assert "default" in out.lower(), f"--help of {tool} does not give defaults:\n{out}"
    assert UNIT_IN_BRACKETS.search(out), f"--help of {tool} names no unit in brackets ([m], [s], [deg] ...):\n{out}"


# ------------------------------------------------------------------------------------------ processes
def _env(tmp_path, cache_env) -> dict:
    env = dict(os.environ)
    env["TUVGEN_STORE"] = str(tmp_path / "store" / "results.sqlite")
    env["TUVGEN_CACHE"] = cache_env
    env["PYTHONPATH"] = str(ROOT) + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
    return env


@pytest.mark.parametrize("reader", ["head -c 10", "true"], ids=["head-c-10", "reader-gone-before-output"])
def test_broken_pipe(reader, tmp_path, cache_env):
    """Output into a closed pipe: at most one line on stderr, no traceback ("true" closes its end before
    the tool writes anything, so the write certainly fails; "head -c 10" is the everyday case, where it
    fails only when the tool writes after head has gone)."""
    err_file = tmp_path / "stderr.txt"
    cmd = f"{sys.executable} -m tuvgen.linearize --case C2 2>{err_file} | {reader}"  # no pipefail
    p = subprocess.run(cmd, shell=True, cwd=ROOT, env=_env(tmp_path, cache_env), timeout=60,
                       capture_output=True)
    err = err_file.read_text()
    assert "No module named" not in err, f"{cmd}: the tool did not run:\n{err}"
    if reader.startswith("head"):
        assert len(p.stdout) == 10, f"{cmd}: head got {p.stdout!r} (the tool printed nothing?); stderr:\n{err}"
    assert "Traceback" not in err, f"{cmd}\n{err}"
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert len(lines) <= 1, f"{cmd}: {len(lines)} lines on stderr:\n{err}"


def _lists_tools(text: str) -> list[str]:
    return [t for t in TOOLS if not re.search(rf"\b{t}\b", text)]


def test_package_lists_tools(tmp_path, cache_env):
    """python -m tuvgen (no tool) exits 0 and names every tool."""
    p = subprocess.run([sys.executable, "-m", "tuvgen"], cwd=ROOT, env=_env(tmp_path, cache_env),
                       capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, f"python -m tuvgen: exit code {p.returncode}; stderr:\n{p.stderr}"
    assert "Traceback" not in p.stderr, p.stderr
    missing = _lists_tools(p.stdout)
    assert not missing, f"python -m tuvgen does not list {missing}:\n{p.stdout}"


def test_console_script_lists_tools(tmp_path, cache_env):
    """The installed console script `tuvgen` (no tool) behaves as python -m tuvgen."""
    exe = Path(sys.executable).with_name("tuvgen")
    script = str(exe) if exe.is_file() else shutil.which("tuvgen")
    assert script, ("no `tuvgen` console script next to the interpreter or on PATH "
                    "(pyproject [project.scripts]; then pip install -e .)")
    p = subprocess.run([script], cwd=ROOT, env=_env(tmp_path, cache_env), capture_output=True, text=True,
                       timeout=60)
    assert p.returncode == 0, f"tuvgen: exit code {p.returncode}; stderr:\n{p.stderr}"
    assert "Traceback" not in p.stderr, p.stderr
    missing = _lists_tools(p.stdout)
    assert not missing, f"tuvgen does not list {missing}:\n{p.stdout}"


def test_warnings_are_one_line(capsys):
    """A library warning reaches the user as `prog: warning: message`, not Python's file:line and source."""
    import warnings

    from tuvgen.cli.common import run
    from tuvgen.model.ccache import CacheWarning

    saved = warnings.showwarning

    def body():
        warnings.warn("cached library x.so has no recorded SHA-256: rebuilding it", CacheWarning)
        return 0
    try:
        assert run(body, "python -m tuvgen.simulate") == 0
    finally:
        warnings.showwarning = saved
    err = capsys.readouterr().err
    assert err == "python -m tuvgen.simulate: warning: cached library x.so has no recorded SHA-256: rebuilding it\n"
