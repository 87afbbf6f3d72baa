"""An earlier commit's files for the benchmarks that run it beside this tree (bench_long_run.py, check_tree.py)."""
from __future__ import annotations

import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def export_tree(rev: str, parent: Path) -> Path:
    """parent/src-{rev}: commit rev's files by `git archive` (no worktree left registered in the repository), made
    once and kept for the next call."""
    out = Path(parent) / f"src-{rev}"
    if not out.exists():
        out.mkdir(parents=True)
        tar = subprocess.run(["git", "-C", str(ROOT), "archive", rev], check=True, capture_output=True).stdout
        subprocess.run(["tar", "-x", "-C", str(out)], input=tar, check=True)
    return out
