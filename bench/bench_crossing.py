"""Benchmark of the adaptive engine's steps at sea (issue 24, item 1): steps that cross the heave's nodes (this
tree) against steps that land on every node (the integrator of an earlier commit, --old), side by side in one
process on the same runs: C2, n = 1 (--n), controllers A (lqi-hgo) and B (lqi-kalman), 8 runs of 300 s in a
JONSWAP sea (Hs 2 m, Tp 8 s) with a 0.3 m/s current. For each rtol (atol = rtol / 100): Rodas4's steps a run and
the largest relative error of the Monte-Carlo metrics against a tight run (rtol 1e-7, atol 1e-9, with landing;
wing-rate RMS / the others, as in tests/test_montecarlo.py), and the thread CPU time of a run (the minimum of
--reps, both integrators interleaved). Equal accuracy is the comparison: the steps are accuracy-limited at sea.

Usage: python bench/bench_crossing.py [--old 74841dd] [--rtol 3e-3,2e-3,1.5e-3] [--n 1] [--reps 3]
"""
from __future__ import annotations

import argparse
import hashlib
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "bench"))

from bench_stiff import errors  # noqa: E402

from tuvgen.loop import adaptive  # noqa: E402
from tuvgen.loop.engine import Simulator  # noqa: E402
from tuvgen.loop.setup import setup  # noqa: E402
from tuvgen.loop.simulate import simulate_batch  # noqa: E402
from tuvgen.model.ccache import cache_source, compile_library, open_library  # noqa: E402
from tuvgen.model.params import case  # noqa: E402
from tuvgen.sea import Current, SeaState  # noqa: E402

SEA = SeaState(Current(0.3, 0.0), None, (2.0, 8.0, 3.3), 1)
T = 300.0


def old_driver(rev: str | None, cflags: str = ""):
    """The integrator of commit rev (None: this tree's source), compiled like this tree's at -O2 with cflags added
    (e.g. "-g" for line-level profiles), its functions typed as this tree's driver's."""
    if rev is None and not cflags:
        return adaptive.driver()
    if rev is None:
        read = lambda path: (ROOT / path).read_text()
    else:
        read = lambda path: subprocess.run(["git", "show", f"{rev}:{path}"], cwd=ROOT, check=True,
                                           capture_output=True, text=True).stdout
    src = read("tuvgen/loop/native/adaptive.c").replace('#include "tableau.h"', read("tuvgen/loop/native/tableau.h"))
    cc = os.environ.get("CC", "cc")
    if cflags:  # the cache's compile line plus cflags, through a wrapper whose path is the flags' (the cache key)
        wrapper = Path(tempfile.gettempdir()) / f"tuvgen-cc-{hashlib.sha256((cc + cflags).encode()).hexdigest()[:12]}"
        wrapper.write_text(f'#!/bin/sh\nexec {cc} "$@" {cflags}\n')
        wrapper.chmod(0o755)
        os.environ["CC"] = str(wrapper)
    try:
        lib = open_library(compile_library(cache_source(f"tuv_adaptive_{rev or 'tree'}", src), "-O2"))
    finally:
        os.environ["CC"] = cc
    new = adaptive.driver()
    for name in ("tuv_integrate", "tuv_harmonic_nodes", "tuv_call_ns"):
        mine, theirs = getattr(lib, name), getattr(new, name)
        mine.restype, mine.argtypes = theirs.restype, theirs.argtypes
    return lib


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--old", default="74841dd", help="the commit whose integrator lands on the nodes (default 74841dd)")
    ap.add_argument("--rtol", default="3e-3,2e-3,1.5e-3", help="relative tolerances, comma-separated")
    ap.add_argument("--n", type=int, default=1, help="cable segments (default 1)")
    ap.add_argument("--runs", type=int, default=8, help="runs of 300 s (default 8)")
    ap.add_argument("--reps", type=int, default=3, help="timed repetitions (default 3; the minimum is shown)")
    a = ap.parse_args(argv)
    libs = {"landing": old_driver(a.old), "crossing": adaptive.driver()}
    nom = case("C2")
    heaves = [SEA.heave(k) for k in range(1, a.runs + 1)]
    W0 = np.zeros((len(heaves), 4))
    print(f"`python bench/bench_crossing.py --old {a.old} --rtol {a.rtol} --n {a.n} --runs {a.runs}` (load average "
          f"{os.getloadavg()[0]:.1f} on 2 cores at the start)\n")
    for ctrl in ("lqi-hgo", "lqi-kalman"):
        ls = setup(nom, a.n, ctrl, plant=nom.perturbed(current=SEA.current))
        tight = Simulator(a.n, ctrl, method="rodas4", rtol=1e-7, atol=1e-9)
        tight.native.drv = libs["landing"]
        ref = simulate_batch(tight, ls, W0, T, heave=heaves)
        tight.native.drv = libs["crossing"]
        both = errors(simulate_batch(tight, ls, W0, T, heave=heaves), ref)[0]
        print(f"## {ctrl}, n = {a.n}\n\ntight runs, crossing against landing: wing-rate error {both:.1e}\n")
        print("| integrator | rtol | steps / run | rate error | other error | thread CPU / run [ms] |")
        print("|---|---|---|---|---|---|")
        for rtol in (float(v) for v in a.rtol.split(",")):
            sim = Simulator(a.n, ctrl, method="rodas4", rtol=rtol, atol=rtol / 100)
            best, res = {k: np.inf for k in libs}, {}
            for _ in range(a.reps):
                for k, lib in libs.items():
                    sim.native.drv = lib
                    t = time.thread_time()
                    res[k] = simulate_batch(sim, ls, W0, T, heave=heaves, workers=1)
                    best[k] = min(best[k], time.thread_time() - t)
            for k in libs:
                rate, other = errors(res[k], ref)
                steps = np.mean([r.integration["steps"] for r in res[k]])
                cpu = 1e3 * best[k] / len(heaves)
                print(f"| {k} | {rtol:g} | {steps:.0f} | {rate:.1e} | {other:.1e} | {cpu:.1f} |")
        print()


if __name__ == "__main__":
    main()
