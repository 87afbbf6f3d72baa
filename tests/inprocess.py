"""A tool run in this process as `python -m tuvgen.<tool> argv` would run it (issue 24: the warm suite's time).

A tool's process pays Python's and CasADi's import and the model's loading (~0.4 s of CPU for a refused input)
before the line a test checks. Where a test checks what the tool prints and its exit code, not the process
boundary, run_tool runs tuvgen.<tool>.main(argv) here (tests/test_bad_input.py's call_tool: SystemExit's code,
an uncaught exception's traceback on stderr, Python's default warning filters) with stdout and stderr captured.
Each tool keeps a test of its own that starts a real process (exit code, no traceback).
"""
from __future__ import annotations

import io
import subprocess
from contextlib import redirect_stderr, redirect_stdout


def run_tool(tool: str, argv, limit: float = 120.0) -> subprocess.CompletedProcess:
    """(returncode, stdout, stderr) of tuvgen.<tool>.main(argv) in this process."""
    from tests.test_bad_input import call_tool
    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        rc, _ = call_tool(tool, list(argv), limit)
    return subprocess.CompletedProcess([f"python -m tuvgen.{tool}", *argv], rc, out.getvalue(), err.getvalue())
