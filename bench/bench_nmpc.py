"""Benchmark of the NMPC's solve time (issue 23's target: the 99th percentile <= half the sample period at >= 10 Hz).

On C2, n = 1, nmpc-kalman at RATE Hz (N = 20 intervals x 100 ms, RK4 2 x 50 ms, one Gauss-Newton SQP iteration
per sample, DAQP): a closed-loop run of T s with a 5 m reference step shallower (the solves' hardest case), the
wall-clock solve times measured in the loop (the in-process CasADi solver); then the same sequence of solver
inputs replayed through (a) the in-process step, (b) the exported C step (CasADi code generation, cc -O1), and
(c) IPOPT to convergence (the reference; fewer samples: it is slow), side by side in one process.

Usage: python bench/bench_nmpc.py [--T 40] [--rate 10] [--ipopt 40] [--out BENCHMARKS_NMPC.md]
Timings are noisy (a shared machine): the ratios in one run are what to compare.
"""
from __future__ import annotations

import argparse
import platform
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from tuvgen.control.nmpc import NMPC
from tuvgen.hardware import nmpc_export as X
from tuvgen.hardware.nmpc_loop import run_nmpc
from tuvgen.loop.setup import setup, with_reference
from tuvgen.model.params import case


def stats(t) -> tuple[float, float, float]:
    t = np.asarray(t, float)
    return float(t.mean()), float(np.percentile(t, 99)), float(t.max())


def record_inputs(mpc, res, ls, target):
    """The solver inputs (w0, p, lam_x0, lam_g0) of every warm sample of a run, rebuilt by re-running the NMPC
    on the run's own estimates (x_hat) and commands (the loop's integral w_e recomputed from its readings)."""
    cases, h = [], 1.0 / mpc.opts.rate
    mpc.reset()
    w_e = np.zeros(2)
    u_prev = np.asarray(ls.u_star, float)
    r = np.full(mpc.opts.N + 1, target)
    for k in range(len(res.t) - 1):
        z0 = np.concatenate([res.x_hat[k], w_e])
        if k > 0:
            cases.append((mpc.shifted(mpc.w_guess), mpc.parameters(z0, u_prev, r), mpc.shifted(mpc.lam_x),
                          mpc._shift_lam_g(mpc.lam_g)))
        u_prev = mpc.step(z0, u_prev, r).u
        w_e = w_e + h * (np.array([target, 0.0]) - res.y[k])
    return cases


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--T", type=float, default=40.0, help="the run's horizon [s] (default 40)")
    ap.add_argument("--rate", type=float, default=10.0, help="the NMPC's rate [Hz] (default 10)")
    ap.add_argument("--ipopt", type=int, default=40, help="samples replayed through IPOPT (default 40)")
    ap.add_argument("--out", default=None, help="also write the table to this Markdown file")
    a = ap.parse_args(argv)
    ls = setup(case("C2"), 1, "nmpc-kalman")
    opts = ls.controller.law.opts.replace(rate=a.rate)
    mpc = NMPC(ls, opts)  # CasADi's solver in this process (nmpc_for would give the loops' compiled step)
    target = ls.depth - 5.0
    from tuvgen.hardware.spec import Hardware
    t0 = time.perf_counter()
    res = run_nmpc(with_reference(ls, target), Hardware(rate=a.rate), np.zeros(4), a.T, mpc=mpc)
    wall = time.perf_counter() - t0
    loop = res.solve_time[1:][np.isfinite(res.solve_time[1:])]
    cases = record_inputs(mpc, res, ls, target)
    ref = X.step_function(mpc)
    py = []
    for c in cases:
        t = time.perf_counter()
        ref(*c)
        py.append(time.perf_counter() - t)
    rows = [("in the loop (in-process sqpmethod + DAQP, 1 iteration)", loop), ("replayed: in-process step", py)]
    with tempfile.TemporaryDirectory() as tmp:
        t = time.perf_counter()
        paths = X.export_nmpc(mpc, tmp, flags=("-O1",))
        build = time.perf_counter() - t
        step = X.load_step(paths["so"])
        cc = []
        for c in cases:
            t = time.perf_counter()
            step(*c)
            cc.append(time.perf_counter() - t)
        worst = X.check_export(mpc, step, cases[:20])
        rows.append((f"replayed: exported C step (cc -O1, built in {build:.0f} s)", cc))
        # the loop again with the exported step solving (the program a vehicle would run)
        mpc_c = NMPC(ls, opts).use_compiled(step)
        res_c = run_nmpc(with_reference(ls, target), Hardware(rate=a.rate), np.zeros(4), a.T, mpc=mpc_c)
        loop_c = res_c.solve_time[1:][np.isfinite(res_c.solve_time[1:])]
        rows.append(("in the loop with the exported C step", loop_c))
        du = float(np.max(np.abs(res_c.u_cmd - res.u_cmd[:len(res_c.u_cmd)])))
    ip = NMPC(ls, opts.replace(solver="ipopt"))
    it = []
    for c in cases[:a.ipopt]:
        t = time.perf_counter()
        ip.solver(x0=c[0], p=c[1], lbx=ip.lbw, ubx=ip.ubw, lbg=ip.lbg, ubg=ip.ubg)
        it.append(time.perf_counter() - t)
    rows.append(("replayed: IPOPT to convergence (reference)", it))
    h = 1.0 / a.rate
    head = (f"NMPC solve times on C2, n = 1, nmpc-kalman: {opts.text()}; a {a.T:g} s run with a 5 m step "
            f"({res.status.value}; {wall:.1f} s wall, {res.nmpc['overruns']} overruns of the {h * 1e3:g} ms period); "
            f"{platform.processor() or platform.machine()}, Python {platform.python_version()}")
    lines = [head, "",
             "| solver | samples | mean [ms] | p99 [ms] | max [ms] | p99 / (h/2) |", "|---|---|---|---|---|---|"]
    for name, t in rows:
        m, p, x = stats(t)
        lines.append(f"| {name} | {len(t)} | {m * 1e3:.2f} | {p * 1e3:.2f} | {x * 1e3:.2f} | {p / (h / 2):.2f} |")
    tail = (f"exported C step against the in-process one: max |u_C - u| = {worst:.1e} rad over 20 samples; "
            f"the two loops' commands differ by at most {du:.1e} rad (late commands differ where the timing did)")
    lines += ["", tail]
    print("\n".join(lines))
    if a.out:
        Path(a.out).write_text("\n".join(lines) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
