"""Benchmark of the studies (make bench): Table 5.1 (six cases, LQ state and output feedback) and
tuvgen.reproduce --quick, serial (threads in one process) vs a Dask LocalCluster of 2 workers, each on a
fresh results store (so nothing is reused).

Usage: python bench/bench_studies.py [--search bisect|linear] [--out BENCHMARKS_STUDIES.md]
"""
from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def timed(cmd):
    t = time.perf_counter()
    r = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
    if r.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} failed: {r.stderr[-500:]}")
    return time.perf_counter() - t, r.stdout


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--search", default="bisect", choices=["bisect", "linear"])
    ap.add_argument("--out", default=str(ROOT / "BENCHMARKS_STUDIES.md"))
    a = ap.parse_args(argv)
    rows, tables = [], {}
    with tempfile.TemporaryDirectory() as tmp:
        for label, extra in (("serial (2 threads, one process)", []), ("Dask LocalCluster, 2 workers", ["--scheduler", "local"])):
            store = str(Path(tmp) / f"t51-{len(rows)}.sqlite")
            t, out = timed([sys.executable, "-m", "tuvgen.idmax", "--case", "all", "--controller", "lq-state,lq-hgo",
                            "--search", a.search, "--format", "json", "--no-progress", "--store", store, *extra])
            tables[label] = json.loads(out)
            rows.append((f"Table 5.1, 6 cases x 2 controllers, {a.search} search", label, t))
        for label, extra in (("serial (2 threads, one process)", []), ("Dask LocalCluster, 2 workers", ["--scheduler", "local"])):
            store = str(Path(tmp) / f"rep-{len(rows)}.sqlite")
            t, _ = timed([sys.executable, "-m", "tuvgen.reproduce", "--quick", "--out", str(Path(tmp) / "rep"),
                          "--no-progress", "--store", store, *extra])
            rows.append(("tuvgen.reproduce --quick", label, t))
    first = next(iter(tables.values()))
    same = all(json.dumps(v, sort_keys=True) == json.dumps(first, sort_keys=True) for v in tables.values())
    lines = ["# tuvgen study benchmarks", "", "Produced by `python bench/bench_studies.py` (part of `make bench`), "
             "fresh results stores, 2 cores.", "", "| study | executor | wall time [s] |", "|---|---|---|"]
    lines += [f"| {s} | {e} | {t:.1f} |" for s, e, t in rows]
    lines += ["", f"Serial and Dask Table 5.1 results identical: {same}.", "", "| case | controller | id_max [deg, deg/s] | runs |",
              "|---|---|---|---|"]
    lines += [f"| {r['case']} | {r['controller']} | ({r['id_max'][0]:.1f}, {r['id_max'][1]:.1f}) | {r['runs']} |" for r in first]
    text = "\n".join(lines) + "\n"
    print(text)
    Path(a.out).write_text(text)


if __name__ == "__main__":
    main()
