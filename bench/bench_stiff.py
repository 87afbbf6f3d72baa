"""Benchmark of the stiff step at sea (issue 24, item 1): Rodas4 (the exact Jacobian at every step) against the
Rosenbrock-W method ROS34PW2 with its Jacobian evaluated every k accepted steps (a W-method keeps its order with
a stale Jacobian), on the Monte-Carlo study's runs: C2, n = 1, controller A (lqi-hgo) and B (lqi-kalman), 300 s in
a JONSWAP sea (Hs 2 m, Tp 8 s) with a 0.3 m/s current, four realisations. Each configuration's work (steps,
right-hand sides, Jacobians) and its accuracy (the largest relative error of the study's metrics against a tight
Rodas4 run, rtol 1e-7, atol 1e-9: the wing-rate RMS apart, as in tests/test_montecarlo.py) beside its wall time,
interleaved repetitions in one process (the minimum of each), as ratios to Rodas4 at the study's accuracy.

Usage: python bench/bench_stiff.py [--reps 3] [--out BENCHMARKS_STIFF.md]
       python bench/bench_stiff.py --seas 1:6,2:8,4:10 [--configs rodas4:2e-3,ros34pw2:5e-4] [--controllers
       lqi-hgo,lqi-kalman]   (controller A, or those given, in several seas: each configuration's calls a run and its errors, printed; on a shared machine the calls, not the
       wall time, are the comparison: a run's cost is its f and Jacobian calls at their measured cost)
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
from tuvgen.loop import adaptive  # noqa: E402
from tuvgen.loop.engine import Simulator  # noqa: E402
from tuvgen.loop.setup import setup  # noqa: E402
from tuvgen.loop.simulate import simulate_batch  # noqa: E402
from tuvgen.model.params import case  # noqa: E402
from tuvgen.sea import Current, SeaState  # noqa: E402
from tuvgen.studies.montecarlo import METRICS  # noqa: E402

SEA = SeaState(Current(0.3, 0.0), None, (2.0, 8.0, 3.3), 1)
T = 300.0
# (method, rtol (atol = rtol / 100), Jacobian every k accepted steps)
CONFIGS = [("rodas4", defaults.MC_RTOL, 1), ("ros34pw2", 3e-3, 1), ("ros34pw2", 1e-3, 1), ("ros34pw2", 1e-3, 3),
           ("ros34pw2", 1e-3, 10), ("ros34pw2", 5e-4, 1), ("ros34pw2", 5e-4, 5)]


def errors(got, ref):
    """(largest relative error of the wing-rate RMS metrics, of every other metric) over the runs."""
    rate = other = 0.0
    for g, r in zip(got, ref):
        for name, key, idx, _, unit in METRICS:
            vg, vr = (float(x.metrics[key] if idx is None else x.metrics[key][idx]) for x in (g, r))
            e = abs(vg - vr) / (1.0 if unit == "-" else abs(vr))
            if "rate" in name:
                rate = max(rate, e)
            else:
                other = max(other, e)
    return rate, other


def seas(spec: str, configs: str, controllers: str = "lqi-hgo") -> None:
    """Each controller (A lqi-hgo, B lqi-kalman), 4 runs of T in each sea Hs:Tp (JONSWAP, gamma 3.3, the 0.3 m/s
    current) for each method:rtol (atol = rtol / 100): steps, f and Jacobian calls a run and the errors against a
    tight Rodas4 run, printed."""
    print("| controller | sea | method | rtol | steps / run | rhs / run | Jacobians / run | rate error | other error |")
    print("|---|---|---|---|---|---|---|---|---|")
    for ctrl in controllers.split(","):
        _seas(spec, configs, ctrl)


def _seas(spec: str, configs: str, ctrl: str) -> None:
    nom = case("C2")
    for sea in spec.split(","):
        hs, tp = (float(v) for v in sea.split(":"))
        state = SeaState(Current(0.3, 0.0), None, (hs, tp, 3.3), 1)
        heaves, W0 = [state.heave(k) for k in (1, 2, 3, 4)], np.zeros((4, 4))
        ls = setup(nom, 1, ctrl, plant=nom.perturbed(current=state.current))
        ref = simulate_batch(Simulator(1, ctrl, method="rodas4", rtol=1e-7, atol=1e-9), ls, W0, T, heave=heaves)
        for conf in configs.split(","):
            method, rtol = conf.split(":")
            res = simulate_batch(Simulator(1, ctrl, method=method, rtol=float(rtol), atol=float(rtol) / 100), ls, W0,
                                 T, heave=heaves)
            st = lambda k: np.mean([r.integration[k] for r in res])
            rate, other = errors(res, ref)
            print(f"| {ctrl} | Hs {hs:g} m, Tp {tp:g} s | {method} | {float(rtol):g} | {st('steps'):.0f} | "
                  f"{st('f_evals'):.0f} | {st('jacobians'):.0f} | {rate:.1e} | {other:.1e} |")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--reps", type=int, default=3, help="interleaved repetitions (default 3; the minimum is shown)")
    ap.add_argument("--out", default=str(ROOT / "BENCHMARKS_STIFF.md"), help="the Markdown table to write")
    ap.add_argument("--seas", help="Hs:Tp[,Hs:Tp...] [m, s]: controller A's calls and errors in these seas (printed)")
    ap.add_argument("--configs", default="rodas4:2e-3,ros34pw2:5e-4,ros34pw2:3e-4", help="method:rtol, with --seas")
    ap.add_argument("--controllers", default="lqi-hgo", help="with --seas: lqi-hgo (A), lqi-kalman (B) or both")
    a = ap.parse_args(argv)
    if a.seas:
        return seas(a.seas, a.configs, a.controllers)
    nom = case("C2")
    heaves = [SEA.heave(k) for k in (1, 2, 3, 4)]
    W0 = np.zeros((len(heaves), 4))
    lines = ["# The stiff step at sea: Rodas4 against a Rosenbrock-W method with Jacobian reuse", "",
             f"`python bench/bench_stiff.py` ({platform.processor() or platform.machine()}, one thread). C2, n = 1, "
             f"{len(heaves)} runs of {T:g} s in a JONSWAP sea (Hs 2 m, Tp 8 s) with a 0.3 m/s current; atol = rtol / 100; "
             f"error: the largest relative error of the Monte-Carlo metrics against Rodas4 at rtol 1e-7 (wing-rate "
             f"RMS / the others; the study's test allows 3e-3 / 1e-3 for A). Wall time: the minimum of {a.reps} "
             f"interleaved repetitions, as a ratio to Rodas4 at the study's accuracy (rtol {defaults.MC_RTOL:g}).", ""]
    for ctrl in ("lqi-hgo", "lqi-kalman"):
        ls = setup(nom, 1, ctrl, plant=nom.perturbed(current=SEA.current))
        ref = simulate_batch(Simulator(1, ctrl, method="rodas4", rtol=1e-7, atol=1e-9), ls, W0, T, heave=heaves,
                             workers=1)
        sims = {c: Simulator(1, ctrl, method=c[0], rtol=c[1], atol=c[1] / 100) for c in CONFIGS}
        walls = {c: [] for c in CONFIGS}
        out = {}
        for _ in range(a.reps):
            for c, sim in sims.items():
                adaptive.JAC_EVERY = c[2]
                t0 = time.perf_counter()
                out[c] = simulate_batch(sim, ls, W0, T, heave=heaves, workers=1)
                walls[c].append(time.perf_counter() - t0)
        adaptive.JAC_EVERY = 1
        base = min(walls[CONFIGS[0]])
        lines += [f"## {ctrl}", "", "| method | rtol | Jacobian every | steps / run | rhs / run | Jacobians / run | "
                  "rate error | other error | wall [s] | wall / Rodas4 |", "|---|---|---|---|---|---|---|---|---|---|"]
        for c in CONFIGS:
            res = out[c]
            rate, other = errors(res, ref)
            st = lambda k: np.mean([r.integration[k] for r in res])
            lines.append(f"| {c[0]} | {c[1]:g} | {c[2]} | {st('steps'):.0f} | {st('f_evals'):.0f} | {st('jacobians'):.0f} | "
                         f"{rate:.1e} | {other:.1e} | {min(walls[c]):.3f} | {min(walls[c]) / base:.2f} |")
            print(lines[-1], file=sys.stderr)
        lines.append("")
    Path(a.out).write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
