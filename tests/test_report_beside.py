"""Report sections computed beside the engine's (tuvgen.studies.report.beside, issue 24 item 3): a spawned process
gives what the function gives in place, and a section's lines land in their place in the report."""
from __future__ import annotations

from tuvgen.cli.reproduce import _taken
from tuvgen.studies import report as R
import os
import zlib


def test_a_function_computed_beside_is_the_function():
    """In another process (its pid), the same value."""
    with R.beside(zlib.crc32, b"tuvgen") as fut, R.beside(os.getpid) as pid:
        assert fut.result(timeout=120) == zlib.crc32(b"tuvgen") and pid.result(timeout=120) != os.getpid()


def test_a_section_beside_appends_its_lines_where_it_is_taken():
    lines = ["# report", "## before"]
    assert _taken((["## hardware", "| row |"], {"cells": 2}), lines) == {"cells": 2}
    assert lines == ["# report", "## before", "## hardware", "| row |"]
