"""Benchmark of the studies (make bench): Table 5.1 (six cases, LQ state and output feedback; linear
search serial and on Dask, bisection serial, and the linear search on the RK4 engine for comparison) and
the full tuvgen.reproduce, serial (threads in one process) vs a Dask LocalCluster of 2 workers, each on a
fresh results store (so nothing is reused).

Usage: python bench/bench_studies.py [--reproduce-args=--quick] [--out BENCHMARKS_STUDIES.md]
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
    ap.add_argument("--reproduce-args", default="", help="extra arguments of tuvgen.reproduce, e.g. '--quick'")
    ap.add_argument("--out", default=str(ROOT / "BENCHMARKS_STUDIES.md"))
    a = ap.parse_args(argv)
    rows, tables = [], {}
    execs = (("serial (2 threads, one process)", []), ("Dask LocalCluster, 2 workers", ["--scheduler", "local"]))
    with tempfile.TemporaryDirectory() as tmp:
        t51 = [sys.executable, "-m", "tuvgen.idmax", "--case", "all", "--controller", "lq-state,lq-hgo", "--format",
               "json", "--no-progress"]
        for search, ex_list in (("linear", execs), ("bisect", execs[:1])):
            for label, extra in ex_list:
                store = str(Path(tmp) / f"t51-{len(rows)}.sqlite")
                t, out = timed(t51 + ["--search", search, "--store", store, *extra])
                tables[(search, label)] = json.loads(out)
                rows.append((f"Table 5.1, 6 cases x 2 controllers, {search} search", label, t))
        # the same study on the fixed-step RK4 engine (the default before the adaptive one), side by side
        store = str(Path(tmp) / "t51-rk4.sqlite")
        rk4 = [sys.executable, "-c", "import sys, tuvgen.defaults as d; d.METHOD = 'rk4'; from tuvgen.idmax import main; "
               "sys.exit(main(sys.argv[1:]))", *t51[3:], "--search", "linear", "--store", store]
        t, out = timed(rk4)
        tables[("linear-rk4", execs[0][0])] = json.loads(out)
        rows.append(("Table 5.1, 6 cases x 2 controllers, linear search, RK4 engine (--method rk4)", execs[0][0], t))
        for label, extra in execs:
            store = str(Path(tmp) / f"rep-{len(rows)}.sqlite")
            t, _ = timed([sys.executable, "-m", "tuvgen.reproduce", *a.reproduce_args.split(), "--out", str(Path(tmp) / "rep"),
                          "--no-progress", "--store", store, *extra])
            rows.append((f"tuvgen.reproduce {a.reproduce_args}".strip(), label, t))
    lin = [v for (srch, _), v in tables.items() if srch == "linear"]
    rk4_tab = tables[("linear-rk4", execs[0][0])]
    first = lin[0]
    same = all(json.dumps(v, sort_keys=True) == json.dumps(first, sort_keys=True) for v in lin)
    bis = next(v for (srch, _), v in tables.items() if srch == "bisect")
    agree = all(x["id_max_deg"] == y["id_max_deg"] for x, y in zip(first, bis))
    lines = ["# tuvgen study benchmarks", "", "Produced by `python bench/bench_studies.py` (part of `make bench`), "
             "fresh results stores, 2 cores.", "", "| study | executor | wall time [s] |", "|---|---|---|"]
    lines += [f"| {s} | {e} | {t:.1f} |" for s, e, t in rows]
    lines += ["", f"Serial and Dask Table 5.1 results identical: {same}. Bisection finds the same id_max as the "
              f"linear search in every row: {agree}.", "",
              "| case | controller | id_max [deg, deg/s] (linear) | runs (linear) | id_max (bisect) | runs (bisect) | id_max, RK4 engine |",
              "|---|---|---|---|---|---|---|"]
    lines += [f"| {r['params']} | {r['controller']} | ({r['id_max_deg'][0]:.1f}, {r['id_max_deg'][1]:.1f}) | {r['runs']} | "
              f"({b['id_max_deg'][0]:.1f}, {b['id_max_deg'][1]:.1f}) | {b['runs']} | "
              f"({k['id_max_deg'][0]:.1f}, {k['id_max_deg'][1]:.1f}) |" for r, b, k in zip(first, bis, rk4_tab)]
    text = "\n".join(lines) + "\n"
    print(text)
    Path(a.out).write_text(text)


if __name__ == "__main__":
    main()
