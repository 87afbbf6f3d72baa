"""Bit-for-bit check of the adaptive engine against the integrator of an earlier commit (--old, default main),
both compiled like this tree's and run side by side in one process on the same runs: still water (the runs every
published outcome rests on: Table 5.1's id_max studies, the figures) for C1 lq-hgo, C2 lqi-hgo, C5 lq-state at
n = 1 and C2 lqi-hgo at n = 2 and 3 (12 and 14 states: the integrator's fixed-size and any-size solves), --runs
runs each from initial deviations like the id_max search's (a random sign pattern of (+-a, +-a, +-b, +-b), a and
b drawn within 0.5-8 deg and deg/s: some fail, so the attitude limit's stop is checked too; a slack link
continues, as in the studies), to --T (default: the case's horizon) at the engine's default accuracy and at the
Monte-Carlo study's; and --sea runs of C2 lqi-hgo and lqi-kalman at sea at the study's accuracy (reported, not
required: a change may move the last bits of sea runs only; --strict-sea: required), the sea's nodes
(tuv_harmonic_nodes) from the same library as the integrator under test. Both integrators call this tree's loop
functions (a change there is checked against the earlier tree's whole code instead). Every array and scalar of
every result is compared as bytes. Prints one line per group and the thread CPU time of each integrator; exit 1
when a still-water group differs.

Usage: python bench/check_bits.py [--old main] [--runs 20] [--T SECONDS] [--sea 4]
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "bench"))

from bench_crossing import SEA, old_driver  # noqa: E402

from tuvgen import defaults  # noqa: E402
from tuvgen.loop import adaptive  # noqa: E402
from tuvgen.loop.engine import Simulator  # noqa: E402
from tuvgen.loop.setup import setup  # noqa: E402
from tuvgen.loop.simulate import simulate_batch  # noqa: E402
from tuvgen.model.params import case  # noqa: E402

STILL = [("C1", 1, "lq-hgo"), ("C2", 1, "lqi-hgo"), ("C5", 1, "lq-state"), ("C2", 2, "lqi-hgo"),
         ("C2", 3, "lqi-hgo")]
ARRAYS = ("t", "x", "x_hat", "u", "y", "W", "tension")
SCALARS = ("status", "t_end", "peak_attitude", "final_error", "min_vx", "tension_min", "tension_max",
           "tow_tension_max", "t_fail", "t_reversed_flow")


def fingerprint(results) -> bytes:
    """Every array's bytes and every scalar's, metric's and integration count's repr, of every run."""
    parts = []
    for r in results:
        parts += [np.ascontiguousarray(getattr(r, a)).tobytes() for a in ARRAYS]
        parts.append(repr([getattr(r, k) for k in SCALARS] + sorted(r.metrics.items())
                          + sorted(r.integration.items())).encode())
    return b"".join(parts)


def statuses(results) -> str:
    """How the runs ended, counted."""
    from collections import Counter
    return ", ".join(f"{k} {v}" for k, v in sorted(Counter(r.status.value for r in results).items()))


def side_by_side(libs, sim, ls, W0, T, heave=None):
    """{name: (fingerprint, thread CPU [s])} of the same runs under each integrator."""
    out = {}
    for name, lib in libs.items():
        sim.native.drv = lib
        adaptive._DRIVER = lib  # the sea's nodes (tuv_harmonic_nodes) from the same library as the integrator
        try:
            t = time.thread_time()
            res = simulate_batch(sim, ls, W0, T, heave=heave, workers=1, on_slack="continue")
            out[name] = (fingerprint(res), time.thread_time() - t, res)
        finally:
            adaptive._DRIVER = libs["new"]
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--old", default="main", help="the commit whose integrator is the reference (default main)")
    ap.add_argument("--runs", type=int, default=20, help="still-water runs per controller (default 20)")
    ap.add_argument("--T", type=float, default=None, help="horizon of the still-water runs [s] (default: the case's)")
    ap.add_argument("--sea", type=int, default=4, help="sea runs per controller, 431 s each (default 4; 0: none)")
    ap.add_argument("--strict-sea", action="store_true",
                    help="a sea run that differs from the reference fails too (a change meant to keep the sea's bits)")
    a = ap.parse_args(argv)
    libs = {"old": old_driver(a.old), "new": adaptive.driver()}
    rng = np.random.default_rng(24)
    bad = 0
    print(f"`python bench/check_bits.py --old {a.old} --runs {a.runs}{'' if a.T is None else f' --T {a.T:g}'} "
          f"--sea {a.sea}`")
    for cname, n, ctrl in STILL:
        ls = setup(case(cname), n, ctrl)
        signs = rng.choice([-1.0, 1.0], (a.runs, 4))
        amp = rng.uniform(0.5, 8.0, (a.runs, 2))
        W0 = np.radians(signs * amp[:, [0, 0, 1, 1]])
        T = ls.T_default if a.T is None else a.T
        for label, kw in (("default accuracy", {}),
                          ("study accuracy", {"rtol": defaults.MC_RTOL, "atol": defaults.MC_ATOL})):
            got = side_by_side(libs, Simulator(n, ctrl, **kw), ls, W0, T)
            same = got["old"][0] == got["new"][0]
            bad += not same
            print(f"still water {cname} {ctrl} n = {n}, {label}, {a.runs} runs of {T:g} s: "
                  f"{'bit for bit' if same else 'DIFFERENT'} (thread CPU old {got['old'][1]:.2f} s, "
                  f"new {got['new'][1]:.2f} s; {statuses(got['new'][2])})")
    if a.sea:
        nom = case("C2")
        heaves = [SEA.heave(k) for k in range(1, a.sea + 1)]
        for ctrl in ("lqi-hgo", "lqi-kalman"):
            ls = setup(nom, 1, ctrl, plant=nom.perturbed(current=SEA.current))
            sim = Simulator(1, ctrl, method=defaults.MC_METHOD, rtol=defaults.MC_RTOL, atol=defaults.MC_ATOL)
            got = side_by_side(libs, sim, ls, np.zeros((a.sea, 4)), 431.0, heave=heaves)
            same = got["old"][0] == got["new"][0]
            bad |= a.strict_sea and not same
            print(f"sea C2 {ctrl} n = 1, study accuracy, {a.sea} runs of 431 s: "
                  f"{'bit for bit' if same else 'different in the last bits'} "
                  f"(thread CPU old {got['old'][1]:.2f} s, new {got['new'][1]:.2f} s)")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
