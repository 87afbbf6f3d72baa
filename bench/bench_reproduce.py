"""Benchmark of the full report (issue 24, item 3): `python -m tuvgen.reproduce` on a fresh results store (the
compile cache warm: what a rerun of the report costs), its wall time and each section's, read from the report's
last line; with --baseline DIR (a checkout of another commit), that one's report run side by side (both at once,
so a loaded machine slows both alike).

Usage: python bench/bench_reproduce.py [--baseline /path/to/old/checkout] [--quick] [--out BENCHMARKS_REPRODUCE.md]
"""
from __future__ import annotations

import argparse
import os
import platform
import re
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def report(root: Path, quick: bool, work: Path) -> tuple[float, dict]:
    """(wall time [s], {section: seconds}) of one reproduce of the checkout at root on a fresh store."""
    out, store = work / "out", work / "s.sqlite"
    env = dict(os.environ, PYTHONPATH=str(root), TUVGEN_STORE=str(store))
    t = time.perf_counter()
    r = subprocess.run([sys.executable, "-m", "tuvgen.reproduce", "--out", str(out), "--store", str(store),
                        "--no-progress", *(["--quick"] if quick else [])], env=env, cwd=root, capture_output=True,
                       text=True)
    dt = time.perf_counter() - t
    if r.returncode != 0:
        raise SystemExit(f"reproduce in {root} failed: {r.stderr[-400:]}")
    last = (out / "report.md").read_text().strip().splitlines()[-1]
    sections = {k: float(v) for k, v in re.findall(r"(\w+) ([0-9.]+) s", last.split("per section:")[-1])}
    return dt, sections


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--baseline", help="a checkout of the code to compare with, run at the same time")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", default=str(ROOT / "BENCHMARKS_REPRODUCE.md"))
    ap.add_argument("--keep", help="a folder to keep the reports in (default: a temporary one)")
    a = ap.parse_args(argv)
    roots = {"this": ROOT, **({"baseline": Path(a.baseline).resolve()} if a.baseline else {})}
    load = os.getloadavg()[0]
    with tempfile.TemporaryDirectory(prefix="tuvgen-rep-") as tmp, ThreadPoolExecutor(len(roots)) as pool:
        d = a.keep or tmp
        work = {k: Path(d) / k for k in roots}
        for w in work.values():
            w.mkdir(parents=True, exist_ok=True)
        got = dict(zip(roots, pool.map(lambda k: report(roots[k], a.quick, work[k]), roots)))
        texts = {k: [ln for ln in (w / "out" / "report.md").read_text().splitlines()
                     if not ln.startswith(("Provenance:", "Wall time"))] for k, w in work.items()}
    names = list(dict.fromkeys(n for _, s in got.values() for n in s))
    cols = list(roots)
    lines = ["# The full report's time", "",
             f"`python bench/bench_reproduce.py{' --baseline ' + a.baseline if a.baseline else ''}"
             f"{' --quick' if a.quick else ''}` ({platform.machine()}, {os.cpu_count()} cores shared with other work, "
             f"load average {load:.1f} at the start): `python -m tuvgen.reproduce{' --quick' if a.quick else ''}` on a "
             f"fresh results store, the compile cache warm" + (", both reports at once" if a.baseline else "") + ".", "",
             "| section | " + " | ".join(f"{c} [s]" for c in cols) + (" | this / baseline |" if a.baseline else " |"),
             "|---|" + "---|" * len(cols) + ("---|" if a.baseline else "")]
    for n in names + ["wall"]:
        v = [got[c][0] if n == "wall" else got[c][1].get(n, float("nan")) for c in cols]
        lines.append(f"| {n} | " + " | ".join(f"{x:.1f}" for x in v)
                     + ((f" | {v[0] / v[1]:.2f} |" if v[1] else " | - |") if a.baseline else " |"))
    if a.baseline:
        same = texts["this"] == texts["baseline"]
        lines += ["", f"The two reports' text (all but the provenance and time lines): "
                      f"{'identical' if same else 'DIFFERENT'}."]
    Path(a.out).write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
