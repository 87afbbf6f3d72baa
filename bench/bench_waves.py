"""Benchmark of the waves' water motion (--wave-kinematics, issue 26): one 300 s run of C2, n = 1 in a JONSWAP sea
(Hs 2 m, Tp 8 s, seed 1) per controller (A = lqi-hgo, B = lqi-kalman), with and without the kinematics, side by
side in one process: the run's wall time at the single-run accuracy (simulate's rtol 1e-6, atol 1e-8) and at the
Monte-Carlo study's (rtol 3e-3, atol 3e-5), and one call of the loop's right-hand side and Jacobian. Loops compiled
beforehand (the cache), so the times are the integration's.

Usage: python bench/bench_waves.py [--out BENCHMARKS_WAVES.md]
Timings are noisy: run on a quiet machine; the ratios in one run are what to compare.
"""
from __future__ import annotations

import argparse
import platform
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from tuvgen import defaults  # noqa: E402
from tuvgen.loop.engine import Simulator  # noqa: E402
from tuvgen.loop.setup import initial_state, setup  # noqa: E402
from tuvgen.loop.simulate import simulate, water_inputs  # noqa: E402
from tuvgen.model.options import combine  # noqa: E402
from tuvgen.model.params import case  # noqa: E402
from tuvgen.sea.waves import realise_sea  # noqa: E402

T_RUN = 300.0
CONTROLLERS = {"A": "lqi-hgo", "B": "lqi-kalman"}
ACCURACY = {"single run": (None, None), "study": (defaults.MC_RTOL, defaults.MC_ATOL)}


def timed(fn, repeat=3):
    ts = []
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        ts.append(time.perf_counter() - t)
    return float(np.median(ts)), out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", default=str(ROOT / "BENCHMARKS_WAVES.md"))
    a = ap.parse_args(argv)
    p = case("C2")
    heave = realise_sea(2.0, 8.0, seed=1).with_build_up(16.0)
    rows = []
    for key, ctrl in CONTROLLERS.items():
        for acc, (rtol, atol) in ACCURACY.items():
            t = {}
            for water in (False, True):
                cable = combine(None, water="moving") if water else None
                ls = setup(p, 1, ctrl, cable=cable)
                sim = Simulator(1, ctrl, rtol=rtol, atol=atol, cable=ls.cable)
                h = heave.with_kinematics() if water else heave
                t[water], res = timed(lambda: simulate(sim, ls, np.zeros(4), T_RUN, heave=h))
                if acc == "study":
                    pp, waves, _ = water_inputs(sim, ls, ls.plant_params.vector(), h, T_RUN)
                    e = ls.e if waves is None else np.concatenate([ls.e, waves[1][int(20.0 / waves[0])]])
                    s0 = initial_state(ls, np.zeros(4))
                    args = (s0, 20.0, pp, ls.design_params.vector(), ls.c, e)
                    t[(water, "f")] = sim.native.call_ns("f", *args, reps=20000)
                    t[(water, "jac")] = sim.native.call_ns("jac", *args, reps=5000)
                t[(water, "steps")] = res.steps
            rows.append((key, ctrl, acc, t))
            print(key, acc, {k: v for k, v in t.items()}, flush=True)
    lines = ["# The waves' water motion: benchmark", "",
             f"`python bench/bench_waves.py` ({platform.machine()}, 2 cores). C2, n = 1, one {T_RUN:g} s run in a JONSWAP "
             "sea (Hs 2 m, Tp 8 s, seed 1, build-up 16 s), Rodas4, without and with `--wave-kinematics` (deep water, "
             "all 200 harmonics through the series about the vehicle's reference point, tuvgen.sea.kinematics; the "
             "series' coefficients computed per run are in the run's time), loops compiled beforehand; median of 3.", "",
             "| controller | accuracy | still water [s] | with the waves' motion [s] | ratio | steps still / waves "
             "| f call still / waves [ns] | jac call still / waves [ns] |", "|---|---|---|---|---|---|---|---|"]
    calls = {k: t for k, _, acc, t in rows if acc == "study"}
    for key, ctrl, acc, t in rows:
        c = calls[key]
        lines.append(f"| {key} ({ctrl}) | {acc} | {t[False]:.2f} | {t[True]:.2f} | {t[True] / t[False]:.1f} | "
                     f"{t[(False, 'steps')]} / {t[(True, 'steps')]} | "
                     f"{c[(False, 'f')]:.0f} / {c[(True, 'f')]:.0f} | {c[(False, 'jac')]:.0f} / {c[(True, 'jac')]:.0f} |")
    Path(a.out).write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
