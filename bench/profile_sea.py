"""The Monte-Carlo study's runs at sea, for a profiler: --runs runs of C2, n = 1, 431 s in the study's sea (JONSWAP Hs
2 m, Tp 8 s, a 0.3 m/s current; run k from seed k) at the study's accuracy, on one thread, on this tree's integrator
and, with --old REV, on the integrator of commit REV too (in that order, each compiled with --cflags added: "-g"
for line-level profiles). Prints each integrator's thread CPU a run (the least of --reps) and whether the two
gave the same results bit for bit. Where a run's CPU goes (BENCHMARKS_SEA.md):

    perf record -F 4999 -o perf.data python bench/profile_sea.py --old main --reps 3
    perf report -i perf.data --sort dso,symbol
    valgrind --tool=callgrind python bench/profile_sea.py --old main --runs 1 --reps 1 --cflags=-g
    callgrind_annotate callgrind.out.PID

Usage: python bench/profile_sea.py [--controller lqi-hgo] [--runs 4] [--reps 3] [--old REV] [--cflags FLAGS]
"""
from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "bench"))

from bench_crossing import old_driver  # noqa: E402
from bench_sea import SEA, T_RUN  # noqa: E402
from check_bits import fingerprint  # noqa: E402

from tuvgen import defaults  # noqa: E402
from tuvgen.loop.engine import Simulator  # noqa: E402
from tuvgen.loop.setup import setup  # noqa: E402
from tuvgen.loop.simulate import simulate_batch  # noqa: E402
from tuvgen.model.params import case  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--controller", default="lqi-hgo", help="the loop's controller (default lqi-hgo, A)")
    ap.add_argument("--runs", type=int, default=4, help="runs of 431 s (default 4)")
    ap.add_argument("--reps", type=int, default=3, help="repetitions, interleaved (default 3; the least is shown)")
    ap.add_argument("--old", default=None, help="also the integrator of this commit (default: none)")
    ap.add_argument("--cflags", default="", help="flags added to the integrator's compile line (default none)")
    a = ap.parse_args(argv)
    libs = {"this tree": old_driver(None, a.cflags)}
    if a.old:
        libs[a.old] = old_driver(a.old, a.cflags)
    nom = case("C2")
    ls = setup(nom, 1, a.controller, plant=nom.perturbed(current=SEA.current))
    sim = Simulator(1, a.controller, method=defaults.MC_METHOD, rtol=defaults.MC_RTOL, atol=defaults.MC_ATOL)
    heaves = [SEA.heave(k) for k in range(1, a.runs + 1)]
    best, prints = {k: np.inf for k in libs}, {}
    for _ in range(a.reps):
        for k, lib in libs.items():
            sim.native.drv = lib
            t = time.thread_time()
            res = simulate_batch(sim, ls, np.zeros((a.runs, 4)), T_RUN, heave=heaves, workers=1)
            best[k] = min(best[k], time.thread_time() - t)
            prints[k] = fingerprint(res)
    for k in libs:
        print(f"{a.controller}, {k}'s integrator: {1e3 * best[k] / a.runs:.1f} ms of thread CPU a run "
              f"({res[0].integration['steps']} steps in run 1)")
    if a.old:
        print("bit for bit the same results" if len(set(prints.values())) == 1 else "the results differ")
    print(f"load average {os.getloadavg()[0]:.1f}")


if __name__ == "__main__":
    main()
