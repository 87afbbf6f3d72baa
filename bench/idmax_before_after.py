"""Table 5.1 on two versions of the code, interleaved in one run, with the CVODES study between rounds (issue 24: a
change to Table 5.1's cost measured on a loaded machine, where only figures of one run compare).

Usage: python bench/idmax_before_after.py BEFORE_DIR AFTER_DIR [--rounds 3]
       (each DIR a copy of the code, e.g. `git archive 5e512ed | tar -x -C /tmp/before`; the CVODES study is
       AFTER_DIR's bench/cvodes_idmax.py; TUVGEN_CACHE is shared, every study gets a fresh store)

One JSON line a process on stdout: wall [s], CPU = user + sys [s], and for Table 5.1 (through bench/idmax_engine_cpu.py)
the engine's C calls' and the tails' thread CPU and the rest; the load average at both ends. Each code's Table 5.1
JSON of the last round is left in AFTER_DIR/../table_{before,after}.json, to diff (only provenance dates differ
when every outcome is the same).
"""
from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ARGS = ["--case", "all", "--controller", "lq-state,lq-hgo", "--search", "linear", "--format", "json", "--no-progress"]


def run(cmd, code, store):
    env = dict(os.environ, PYTHONPATH=str(code), TUVGEN_STORE=store, TUVGEN_PROGRESS="0")
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    r = subprocess.run(cmd, cwd=code, env=env, capture_output=True, text=True, check=False)
    wall = time.perf_counter() - t
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    if r.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} in {code} failed: {r.stderr[-800:]}")
    return wall, (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime), r.stdout, r.stderr


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("before", type=Path)
    ap.add_argument("after", type=Path)
    ap.add_argument("--rounds", type=int, default=3)
    a = ap.parse_args(argv)
    codes = {"before": a.before.resolve(), "after": a.after.resolve()}
    with tempfile.TemporaryDirectory() as tmp:
        cv = [sys.executable, "bench/cvodes_idmax.py", f"{tmp}/cv"]
        subprocess.run(cv[:2] + ["--prepare", cv[2]], check=True, cwd=codes["after"], capture_output=True,
                       env=dict(os.environ, PYTHONPATH=str(codes["after"])))
        for k in range(a.rounds):
            for name, code in codes.items():
                load = os.getloadavg()[0]
                table = [sys.executable, "bench/idmax_engine_cpu.py", *ARGS]
                wall, cpu, out, err = run(table, code, f"{tmp}/{name}{k}.sqlite")
                eng = json.loads(err.strip().splitlines()[-1])
                (codes["after"].parent / f"table_{name}.json").write_text(out)
                print(json.dumps({"round": k + 1, "code": name, "wall_s": round(wall, 2), "cpu_s": round(cpu, 2),
                                  "engine_cpu_s": round(eng["engine_cpu_s"], 2),
                                  "tail_cpu_s": round(eng["tail_cpu_s"], 2),
                                  "rest_cpu_s": round(cpu - eng["engine_cpu_s"] - eng["tail_cpu_s"], 2),
                                  "load": [round(load, 1), round(os.getloadavg()[0], 1)]}), flush=True)
            load = os.getloadavg()[0]
            wall, cpu, _, _ = run(cv, codes["after"], f"{tmp}/cv{k}.sqlite")
            print(json.dumps({"round": k + 1, "code": "cvodes", "wall_s": round(wall, 2), "cpu_s": round(cpu, 2),
                              "load": [round(load, 1), round(os.getloadavg()[0], 1)]}), flush=True)


if __name__ == "__main__":
    main()
