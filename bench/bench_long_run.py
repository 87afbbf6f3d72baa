"""Benchmark of the long cable's run time (issue 24, item 2's condition): one 431 s n = 20 cross-flow, distributed
lqi-hgo run of C2 from (-0.5, 0.5, 0.5, 0.5) deg on the warm, optimised loop library, on this tree and on an
earlier commit's (--old, its files by `git archive`), interleaved in separate processes (--rounds), each
the best of --reps runs; the final states must be bit for bit the same. The first round of each builds its cache
(--cache-dir/<tag>, kept for the next call; TUVGEN_QUICK_BUILD=0: the optimised library in front).

Usage: python bench/bench_long_run.py [--old af6435e] [--rounds 2] [--reps 3] [--cache-dir /tmp/tuvgen-long-run]
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

from git_tree import export_tree

ROOT = Path(__file__).resolve().parent.parent

RUN = """
import json, sys, time
import numpy as np
from tuvgen.loop import Simulator, setup, simulate
from tuvgen.model import params
n, cable = 20, "crossflow,distributed"
sim, ls = Simulator(n, "lqi-hgo", cable=cable), setup(params.case("C2"), n, "lqi-hgo", cable=cable)
w0 = np.radians([-0.5, 0.5, 0.5, 0.5])
best = 1e9
for _ in range(int(sys.argv[1])):
    t = time.perf_counter(); r = simulate(sim, ls, w0, 431.0); best = min(best, time.perf_counter() - t)
print(json.dumps({"best": best, "steps": r.integration["steps"], "x_end": np.asarray(r.x[-1]).tolist()}))
"""


def one(root: Path, cache: Path, reps: int) -> dict:
    """The best of reps 431 s runs [s] of the code at root, its steps and final state, in a new process."""
    cache.mkdir(parents=True, exist_ok=True)
    env = dict(os.environ, PYTHONPATH=str(root), TUVGEN_CACHE=str(cache), TUVGEN_STORE=str(cache / "r.sqlite"),
               TUVGEN_QUICK_BUILD="0")
    r = subprocess.run([sys.executable, "-c", RUN, str(reps)], env=env, cwd=root, capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"the run at {root} failed: {r.stderr[-400:]}")
    return json.loads(r.stdout.strip().splitlines()[-1])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--old", default="af6435e", help="the earlier commit (default af6435e: issue 24's code)")
    ap.add_argument("--rounds", type=int, default=2)
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--cache-dir", default="/tmp/tuvgen-long-run")
    a = ap.parse_args(argv)
    old = export_tree(a.old, Path(a.cache_dir))
    trees = {a.old: old, "this tree": ROOT}
    caches = {tag: Path(a.cache_dir) / f"cache-{i}" for i, tag in enumerate(trees)}
    for tag, root in trees.items():  # the builds, not timed
        one(root, caches[tag], 1)
    rows = []
    for k in range(a.rounds):
        for tag, root in trees.items():
            load = os.getloadavg()[0]
            rows.append((k + 1, tag, one(root, caches[tag], a.reps), load))
    finals = {tag: r["x_end"] for _, tag, r, _ in rows}
    same = len({json.dumps(v) for v in finals.values()}) == 1
    print(f"`python bench/bench_long_run.py --old {a.old} --rounds {a.rounds} --reps {a.reps}`\n")
    print("| round | code | best of reps [s] | steps | load average |\n|---|---|---|---|---|")
    for k, tag, r, load in rows:
        print(f"| {k} | {tag} | {r['best']:.3f} | {r['steps']} | {load:.1f} |")
    print(f"\nFinal states bit for bit the same: {same}")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
