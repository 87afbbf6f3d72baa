"""Benchmark of the closed-loop simulation (make bench): a 400 s C2 run, side by side.

  compiled RK4 (tuvgen)  - the loop generated as C, fixed step (5 ms state feedback, 1 ms HGO)
  solve_ivp + CasADi     - SciPy RK45 on the same generated closed-loop RHS called from Python
  python-control         - nlsys / input_output_response on that RHS (RK45 underneath)
  lambdify + solve_ivp   - what a user writes by hand: sympy.lambdify of E, rhs, numpy solve, RK45
                           (n = 1, state feedback; measured on 20 s and scaled to 400 s)
  batch                  - 16 sign patterns in one threaded call vs 16 single runs

Usage: python bench/bench_simulate.py [--out BENCHMARKS_SIM.md]
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from tuvgen.loop import Simulator, initial_state, setup, simulate, simulate_batch  # noqa: E402
from tuvgen.model.params import case  # noqa: E402

W0 = np.radians([-1.15, 1.15, 1.2, 1.2])  # half the published id_max: succeeds for both controllers (the
# cable goes slack at once, so the runs integrate the rigid-link equations on, as the dissertation's do)


def timed(fn, repeat=3):
    ts = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t)
    return float(np.median(ts))


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default=str(ROOT / "BENCHMARKS_SIM.md"))
    a = ap.parse_args(argv)
    p = case("C2")
    rows = []
    res = {}
    for ctrl in ("lq-state", "lq-hgo"):
        sim, ls = Simulator(1, ctrl), setup(p, 1, ctrl)
        t = timed(lambda: simulate(sim, ls, W0, 400.0, on_slack="continue"))
        res[ctrl] = t
        rows.append((f"compiled RK4, {ctrl} ({sim.steps})", t))
    # SciPy RK45 on the generated closed-loop RHS through CasADi calls from Python (20 s, scaled)
    sim, ls = Simulator(1, "lq-state"), setup(p, 1, "lq-state")
    pp, pc = ls.plant_params.vector(), ls.design_params.vector()
    s0 = initial_state(ls, W0)
    f = lambda t, s: np.array(sim.rhs(s, t, pp, pc, ls.c, ls.e)[0]).ravel()
    t_ivp = timed(lambda: solve_ivp(f, (0, 20), s0, rtol=1e-6, atol=1e-9), repeat=1) * 20
    rows.append(("SciPy RK45 on the generated RHS (CasADi call per step), lq-state", t_ivp))
    # python-control: nlsys + input_output_response on the same generated closed-loop RHS (20 s, scaled)
    import control as ct
    upd = lambda t, x, u, params: np.array(sim.rhs(x, t, pp, pc, ls.c, ls.e)[0]).ravel()
    sys_nl = ct.nlsys(upd, None, inputs=0, states=len(s0), outputs=len(s0), name="tuv_cl")
    t_eval = np.linspace(0, 20, 1001)
    t_ct = timed(lambda: ct.input_output_response(sys_nl, t_eval, 0, s0, solve_ivp_kwargs={"rtol": 1e-6, "atol": 1e-9}),
                 repeat=1) * 20
    rows.append(("python-control nlsys + input_output_response (RK45, generated RHS), lq-state", t_ct))
    # lambdify: the hand-written path
    import sympy as sp

    from derive.emit import param_names
    from derive.lagrange import derive
    m = derive(1, param_names())
    args = m.q + m.qd + m.u + m.p
    fE = sp.lambdify(args, m.E, "numpy")
    fr = sp.lambdify(args, m.tau_bg - m.F + m.tau_h, "numpy")
    K, xs, us = ls.data["K"], ls.x_star, ls.u_star
    lim = np.radians(30)

    def f_lam(t, x):
        u = np.clip(us - K @ (x - xs), -lim, lim)
        vals = list(x) + list(u) + list(pp)
        qdd = np.linalg.solve(np.asarray(fE(*vals), float), np.asarray(fr(*vals), float).ravel())
        return np.concatenate([x[2:], qdd])
    t_lam = timed(lambda: solve_ivp(f_lam, (0, 20), s0, rtol=1e-6, atol=1e-9), repeat=1) * 20
    rows.append(("sympy.lambdify + numpy solve + SciPy RK45, lq-state (what a user writes)", t_lam))
    # batch
    W = np.array([[s1 * 2.3, s2 * 2.3, s3 * 2.4, s4 * 2.4] for s1 in (1, -1) for s2 in (1, -1)
                  for s3 in (1, -1) for s4 in (1, -1)])
    W = np.radians(W)
    sim_h, ls_h = Simulator(1, "lq-state"), setup(p, 1, "lq-state")
    tb = timed(lambda: simulate_batch(sim_h, ls_h, W, 400.0, on_slack="continue"), repeat=1)
    ts = timed(lambda: [simulate(sim_h, ls_h, w, 400.0, on_slack="continue") for w in W], repeat=1)
    lines = ["# tuvgen simulation benchmarks", "", "Produced by `python bench/bench_simulate.py` (part of `make bench`). "
             "C2, n = 1, 400 s from w(0) = (-1.15, 1.15, 1.2, 1.2) deg, deg/s (batch: the 16 sign patterns of (2.3, 2.4)).", "",
             "| path | wall time [s] | vs compiled lq-state |", "|---|---|---|"]
    for name, t in rows:
        lines.append(f"| {name} | {t:.3f} | {t / res['lq-state']:.1f}x |")
    lines += ["", f"HGO run / state-feedback run: {res['lq-hgo'] / res['lq-state']:.2f}x", "",
              f"Batch of 16 (lq-state, 400 s): {tb:.2f} s in one threaded call vs {ts:.2f} s as 16 single runs "
              f"({ts / tb:.2f}x per run); {16 / tb:.1f} simulations/s."]
    text = "\n".join(lines) + "\n"
    print(text)
    Path(a.out).write_text(text)


if __name__ == "__main__":
    main()
