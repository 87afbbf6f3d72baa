"""Report sections computed beside the engine's (tuvgen.studies.report.beside, issue 24 item 3): a spawned process
gives what the function gives in place, and a section's lines land in their place in the report."""
from __future__ import annotations

import os
import zlib

from tuvgen.cli.reproduce import _taken
from tuvgen.studies import report as R


def test_a_function_computed_beside_is_the_function():
    """In another process (its pid), the same value."""
    with R.beside(zlib.crc32, b"tuvgen") as fut, R.beside(os.getpid) as pid:
        assert fut.result(timeout=120) == zlib.crc32(b"tuvgen") and pid.result(timeout=120) != os.getpid()


def test_a_section_beside_appends_its_lines_where_it_is_taken():
    lines = ["# report", "## before"]
    assert _taken((["## hardware", "| row |"], {"cells": 2}), lines) == {"cells": 2}
    assert lines == ["# report", "## before", "## hardware", "| row |"]


def test_sections_on_an_executor_beside_are_the_sections_in_place(tmp_path):
    """Table 7.1 (n = 1, bisection) computed in place, then by engine_sections in a process of its own on the same
    store: the same lines and result, every run reused from the store (none computed again)."""
    from tuvgen.studies.executor import Executor
    store = tmp_path / "s.sqlite"
    lines: list = []
    with Executor(store, None, progress=False) as ex:
        res = R.table71(ex, "bisect", lines, [1])
        computed = ex.computed
    assert computed > 0
    with R.beside(R.engine_sections, str(store), [("table71", ("bisect",), ([1],))]) as fut:
        (got_lines, got_res, secs), (n_computed, n_reused) = (lambda r: (r[0][0], r[1]))(fut.result(timeout=300))
    assert got_lines == lines and got_res == res and secs >= 0
    assert n_computed == 0 and n_reused >= computed  # (a search asks for some runs more than once)
