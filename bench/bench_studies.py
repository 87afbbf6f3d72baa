"""Benchmark of the studies (make bench): Table 5.1 (six cases, LQ state and output feedback; linear
search serial and on Dask, bisection serial, and the linear search on the RK4 engine for comparison) and
the full tuvgen.reproduce, serial (threads in one process) vs a Dask LocalCluster of 2 workers, each on a
fresh results store (so nothing is reused).

Usage: python bench/bench_studies.py [--reproduce-args=--quick] [--out BENCHMARKS_STUDIES.md]
       python bench/bench_studies.py --table-only [--repeat 3]   (Table 5.1 against one plain CVODES id_max study,
                                                                  bench/cvodes_idmax.py, whole processes side by side)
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


TABLE_SECTION = "## Table 5.1 against a plain CVODES id_max study (issues 21, 24)"
KEPT_SECTION = "### Analysis (by hand; kept by --table-only)"  # from it to the end, a --table-only run keeps the text


def table_vs_cvodes(repeat: int) -> list[str]:
    """Table 5.1 (12 linear id_max searches, a fresh store each time, whole process) and one plain CVODES id_max
    study (bench/cvodes_idmax.py: C2 lq-state), interleaved, median of `repeat`, wall and CPU time: Markdown lines."""
    import os
    import resource
    import statistics
    env = dict(os.environ)
    env.pop("PYTHONDONTWRITEBYTECODE", None)  # like an installed package (bench_simulate.py: the same)

    def child(cmd):
        r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        t = time.perf_counter()
        r = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT, env=env)
        if r.returncode != 0:
            raise SystemExit(f"{' '.join(cmd)} failed: {r.stderr[-500:]}")
        wall = time.perf_counter() - t
        r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        return wall, (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime), r.stdout, r.stderr
    cv = str(ROOT / "bench" / "cvodes_idmax.py")
    got = {"t51": [], "cv": []}
    load0 = os.getloadavg()[0]
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run([sys.executable, cv, "--prepare", f"{tmp}/cv"], check=True, cwd=ROOT, env=env,
                       capture_output=True)
        for i in range(repeat + 1):  # the first of each warms the caches (compiled code, the OS's files)
            # tuvgen.idmax itself, with the thread CPU of the engine's C calls counted (bench/idmax_engine_cpu.py)
            t51 = [sys.executable, str(ROOT / "bench" / "idmax_engine_cpu.py"), "--case", "all", "--controller", "lq-state,lq-hgo",
                   "--format", "json", "--no-progress", "--search", "linear", "--store", f"{tmp}/t51-{i}.sqlite"]
            a, b = child(t51), child([sys.executable, cv, f"{tmp}/cv"])
            if i:
                got["t51"].append(a)
                got["cv"].append(b)
    load1 = os.getloadavg()[0]
    med = {k: (statistics.median(v_[0] for v_ in v), statistics.median(v_[1] for v_ in v)) for k, v in got.items()}
    t51_out, cv_out = json.loads(got["t51"][-1][2]), json.loads(got["cv"][-1][2])
    eng = [json.loads(v_[3].strip().splitlines()[-1]) for v_ in got["t51"]]
    e_cpu = statistics.median(g["engine_cpu_s"] for g in eng)
    t_cpu = statistics.median(g["tail_cpu_s"] for g in eng)
    c2 = next(r for r in t51_out if r["params"] == "C2" and r["controller"] == "lq-state")
    return ["", TABLE_SECTION, "",
            f"Produced by `python bench/bench_studies.py --table-only` (interleaved, median of {repeat}, fresh stores). "
            "Table 5.1: `python -m tuvgen.idmax --case all --controller lq-state,lq-hgo --search linear` (run by "
            "bench/idmax_engine_cpu.py, which also counts the engine's C calls' thread CPU; 12 searches, "
            f"{sum(r['runs'] for r in t51_out)} runs, two side by side on the 2 cores). CVODES: bench/cvodes_idmax.py, the "
            f"same two-step linear search for C2 lq-state on casadi.integrator('cvodes') over the same SX loop to the "
            f"design's T, states on the 20 ms grid, one thread ({cv_out['runs']} runs, id_max {tuple(cv_out['id_max_deg'])}; "
            f"tuvgen's {tuple(c2['id_max_deg'])}). CPU = user + sys of the process.", "",
            "| process | wall [s] | CPU [s] |", "|---|---|---|",
            f"| Table 5.1, 12 studies, tuvgen | {med['t51'][0]:.2f} | {med['t51'][1]:.2f} |",
            f"| one plain CVODES id_max study (C2 lq-state) | {med['cv'][0]:.2f} | {med['cv'][1]:.2f} |", "",
            f"- Table 5.1 takes {med['t51'][0] / med['cv'][0]:.2f}x the CVODES study's wall time "
            f"({med['t51'][1] / med['cv'][1]:.2f}x its CPU time); targets: <= 2.5x and <= 15 s",
            f"- Of Table 5.1's CPU: the engine's C calls {e_cpu:.2f} s ({eng[-1]['engine_calls']} calls, thread CPU "
            f"time, bench/idmax_engine_cpu.py), the linear tails {t_cpu:.2f} s ({eng[-1]['tails']}), the rest (keying, "
            f"storing, result assembly, start-up) {med['t51'][1] - e_cpu - t_cpu:.2f} s",
            f"- The floor, the engine's C calls alone on the 2 cores: {e_cpu / 2:.2f} s = "
            f"{e_cpu / 2 / med['cv'][0]:.2f}x the CVODES study's wall time",
            f"- Load average (1 min) {load0:.1f} at the start, {load1:.1f} at the end, on {os.cpu_count()} cores"]


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--reproduce-args", default="", help="extra arguments of tuvgen.reproduce, e.g. '--quick'")
    ap.add_argument("--out", default=str(ROOT / "BENCHMARKS_STUDIES.md"))
    ap.add_argument("--table-only", action="store_true", help="only Table 5.1 against the CVODES study (replaced in "
                    "--out)")
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args(argv)
    if a.table_only:
        lines = table_vs_cvodes(a.repeat)
        old = Path(a.out).read_text() if Path(a.out).exists() else ""
        text = old.split("\n" + TABLE_SECTION)[0].rstrip("\n") + "\n" + "\n".join(lines) + "\n"
        if KEPT_SECTION in old:  # the analysis written by hand below the measured lines stays
            text += "\n" + KEPT_SECTION + old.split(KEPT_SECTION, 1)[1]
        print("\n".join(lines))
        Path(a.out).write_text(text)
        return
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
    old = Path(a.out).read_text() if Path(a.out).exists() else ""
    kept = ("\n" + TABLE_SECTION + old.split("\n" + TABLE_SECTION, 1)[1]) if TABLE_SECTION in old else ""
    text = "\n".join(lines) + "\n" + kept
    print(text)
    Path(a.out).write_text(text)


if __name__ == "__main__":
    main()
