"""How good is each observer discretisation, and down to which rate: the measurements behind the defaults.

    python -m tuvgen.hardware.measure [--case C2]      # prints the three tables below (units in the headers)

observer_error   the discrete observer against the continuous one, both fed the same measured y(t) and applied
                 u(t) of one continuous closed-loop run (tuvgen.loop.simulate at RK4 h = 0.25 ms): the
                 largest |x_hat - x_hat_cont| after the observer's transient, per rate and discretisation; and
                 the method's own error against the exact solution of the observer's ODE with y and u held
                 (RK4 with 256 sub-steps), which separates the discretisation from the sampling.
stable_rates     the smallest rate at which the sampled loop is stable (its linearisation at the design point,
                 tuvgen.hardware.discrete.smallest_stable_rate), and at which the observer's own error map is.
loop_convergence the sampled-data loop against the continuous loop on the same case as f_c grows: the largest
                 plant-state difference over a run, and the observed order log2(e(f) / e(2 f)).
"""
from __future__ import annotations

import math

import casadi as ca
import numpy as np

from tuvgen.hardware.discrete import (
    RATE_SCAN,
    _context,
    discrete_data,
    observer_spectral_radius,
    observer_update,
    resolve,
    smallest_stable_rate,
)
from tuvgen.hardware.spec import Discretisation, Hardware, parse_discretisation
from tuvgen.loop.vectors import CONTROLLER_DATA
from tuvgen.model.loader import load_model

REFERENCE_STEP = 2.5e-4  # [s] the continuous references' RK4 step


def _continuous_run(ls, w0, T: float, sample: float):
    """A continuous closed-loop run of setup `ls` stored every `sample` s (RK4 h = REFERENCE_STEP)."""
    from tuvgen.loop.engine import Simulator
    from tuvgen.loop.simulate import simulate
    per_chunk = round(1.0 / sample)
    sim = Simulator(ls.n, ls.controller, h=REFERENCE_STEP, sample=sample, samples_per_chunk=per_chunk, cable=ls.cable)
    return simulate(sim, ls, np.asarray(w0, float), T, on_slack="continue")


def _estimates(ls, xo_series: np.ndarray) -> np.ndarray:
    """x_hat (K, 4) of observer states xo (no, K) of the setup's controller."""
    model = load_model(1, backend="vm").f
    ctrl = ls.controller
    xo = ca.SX.sym("xo", ctrl.observer.size)
    C = CONTROLLER_DATA.unpack(ca.DM(ls.c))
    pc = ca.DM(ls.design_params.vector())
    est = ca.Function("est", [xo], [ctrl.observer.estimate(xo, _context(ca.SX.zeros(2), pc, C, model))])
    return np.array(est.map(xo_series.shape[1])(xo_series)).T


def _run_observer(ls, disc: Discretisation, rate: float, Y: np.ndarray, U: np.ndarray) -> np.ndarray:
    """The discrete observer over the samples Y, U (2, K) [m, rad; rad]: its estimates x_hat (K, 4) at t_0..t_{K-1}."""
    upd = observer_update(ls.controller, disc)
    d = discrete_data(ls, rate, disc)
    xo0 = ls.controller.observer.initial(ls.data)
    Z = np.array(upd.mapaccum("acc", Y.shape[1])(xo0, Y, U, ls.c, ls.design_params.vector(), d))
    Z = np.hstack([xo0[:, None], Z[:, :-1]])
    return _estimates(ls, Z)


def observer_error(ls, discretisations=("zoh", "zoh:1", "rk4:1", "rk4:4", "euler:1"),
                   rates=(25, 40, 50, 100, 200, 500, 1000), w0=(-0.0087, 0.0087, 0.0087, 0.0087), T: float = 5.0,
                   t_skip: float = 0.5) -> list[dict]:
    """[{discretisation, rate_hz, error (vs the continuous observer), method_error (vs the exact ODE with y, u
    held)}]: max |x_hat - x_ref| over t in [t_skip, T] [rad and rad/s mixed: the largest component]. Rates must
    divide 1000 Hz (the reference's 1 ms grid). The driving run starts from w0 (4,) [rad, rad/s]."""
    run = _continuous_run(ls, w0, T, 1e-3)
    out, exact_at = [], {}  # the rk4:256 reference depends on the rate only: once per rate
    for text in discretisations:
        for f in rates:
            step = round(1000 / f)
            if abs(1000 / f - step) > 1e-9:
                raise ValueError(f"rate {f} Hz does not divide the 1 ms reference grid")
            K = int(round(T * f))
            idx = np.arange(K) * step
            Y, U = run.y[idx].T, run.u[idx].T
            hw = resolve(Hardware(rate=float(f), discretisation=parse_discretisation(text)), ls.controller)
            xh = _run_observer(ls, hw.discretisation, f, Y, U)
            if f not in exact_at:
                exact_at[f] = _run_observer(ls, Discretisation("rk4", 256), f, Y, U)
            exact = exact_at[f]
            late = run.t[idx] >= t_skip - 1e-12
            err = float(np.max(np.abs(xh[late] - run.x_hat[idx][late])))
            m_err = float(np.max(np.abs(xh[late] - exact[late])))
            out.append({"discretisation": text, "used": hw.discretisation.text, "rate_hz": float(f),
                        "error": err if math.isfinite(err) else math.inf,
                        "method_error": m_err if math.isfinite(m_err) else math.inf})
    return out


def stable_rates(ls, discretisations=("zoh", "zoh:1", "zoh:4", "rk4:1", "rk4:2", "rk4:4", "euler:1", "euler:4"),
                 hardware: Hardware | None = None) -> list[dict]:
    """[{discretisation, loop_hz, observer_hz}]: the smallest stable rate [Hz] of the sampled loop and of the
    observer's own error map (each: stable at every rate from it up to RATE_SCAN[1])."""
    base = hardware or Hardware()
    out = []
    for text in discretisations:
        hw = base.replace(discretisation=parse_discretisation(text))
        loop = smallest_stable_rate(ls, hw)
        obs = smallest_stable_rate(ls, hw, radius=observer_spectral_radius)
        out.append({"discretisation": text, "loop_hz": loop, "observer_hz": obs})
    return out


def loop_convergence(params, controller, rates=(50, 100, 200, 400), w0=(0.0, 0.0, 0.0, 0.0), step: float = 0.5,
                     T: float = 20.0, discretisation: str = "zoh", heave=None, gusts=None) -> list[dict]:
    """[{rate_hz, error, order}]: max |x_sampled - x_cont| over the run on the 20 ms grid [rad, rad/s] of the
    sampled-data loop (noiseless, ideal wings) against tuvgen.loop.simulate at RK4 h = 0.25 ms, and the
    observed order log(e(f_prev) / e(f)) / log(f / f_prev) for successive rates (rates multiples of 50 Hz).

    The run: from w0 (4,) [rad, rad/s] and, for an LQI controller, a reference step of `step` [m] (deeper) at
    t = 0. From w0 = 0 the observer starts at the plant's state (n = 1: the CEP), so the comparison is free of
    the observer's peaking, which is pre-asymptotic below ~1 kHz (its time constant eps = 10 ms).

    heave, gusts: a tow-point motion (tuvgen.sea.Heave) and gusts of the current (tuvgen.sea.Gusts) in both
    loops; the continuous reference is then the adaptive
    engine's (its default Rosenbrock method, rtol 1e-10, atol 1e-12: RK4 takes no heave), an independent implementation of the heave
    (its own node grid and interpolation in C)."""
    from tuvgen.hardware.sampled import run_sampled, simulator_for
    from tuvgen.loop.setup import setup, with_reference
    ls = setup(params, 1, controller)
    target = ls.depth + step if ls.controller.law.integral and step else None
    if target is not None:
        ls = with_reference(ls, target)
    if heave is None and gusts is None:
        ref = _continuous_run(ls, w0, T, 0.02)
    else:
        from tuvgen.loop.engine import Simulator
        from tuvgen.loop.simulate import simulate
        ref = simulate(Simulator(1, ls.controller, rtol=1e-10, atol=1e-12), ls, np.asarray(w0, float), T,
                       on_slack="continue", heave=heave, gusts=gusts)
    out, prev = [], None
    for f in rates:
        hw = Hardware(rate=float(f), discretisation=parse_discretisation(discretisation))
        res = run_sampled(simulator_for(ls, hw), ls, hw, w0, T, on_slack="continue", heave=heave, gusts=gusts)
        k = int(round(f * 0.02))
        xs = res.x[::k]
        m = min(xs.shape[0], ref.x.shape[0])
        err = float(np.max(np.abs(xs[:m] - ref.x[:m])))
        order = None if prev is None else math.log(prev[1] / err) / math.log(f / prev[0])
        out.append({"rate_hz": float(f), "error": err, "order": order, "status": res.status.value})
        prev = (f, err)
    return out


PATTERNS = ((-1, 1, 1, 1), (1, -1, -1, -1), (1, 1, 1, 1), (-1, -1, 1, -1))


def region_counts(params, controller, rate: float, discretisations=("zoh:1", "zoh"), levels_deg=(0.25, 0.5, 0.75),
                  T: float = 30.0) -> list[dict]:
    """How far from the design point each discretisation still brings the loop back: for each level [deg, deg/s]
    the runs (of the four sign patterns of w0) whose attitude stays within the limit and state finite over T [s],
    for the sampled loop at `rate` [Hz] and (discretisation 'continuous') tuvgen.loop.simulate."""
    from tuvgen.hardware.sampled import run_sampled, simulator_for
    from tuvgen.loop.engine import Simulator
    from tuvgen.loop.setup import setup
    from tuvgen.loop.simulate import simulate
    ls = setup(params, 1, controller)
    ok = lambda r: r.peak_attitude_deg < 45 and math.isfinite(r.final_error)
    out = []
    for text in ("continuous", *discretisations):
        if text == "continuous":
            sim = Simulator(1, ls.controller)
            run = lambda w: simulate(sim, ls, w, T, on_slack="continue", stop_on_failure=True)
        else:
            hw = Hardware(rate=float(rate), discretisation=parse_discretisation(text))
            ssim = simulator_for(ls, hw)
            run = lambda w, hw=hw, ssim=ssim: run_sampled(ssim, ls, hw, w, T, on_slack="continue",
                                                          stop_on_failure=True)
        counts = [sum(ok(run(np.radians(lv * np.array(p, float)))) for p in PATTERNS) for lv in levels_deg]
        out.append({"discretisation": text, "levels_deg": list(levels_deg), "ok": counts, "of": len(PATTERNS)})
    return out


def _rate_text(f: float) -> str:
    if f == RATE_SCAN[0]:
        return f"<= {f:g} Hz"
    return "none" if math.isinf(f) else f"{f:.1f} Hz"


def build_parser(prog: str = "python -m tuvgen.hardware.measure"):
    """The tool's options (the documentation's CLI reference reads them from here)."""
    import argparse
    ap = argparse.ArgumentParser(prog=prog, description=__doc__.split("\n\n")[0])
    ap.add_argument("--case", default="C2", help="built-in case (default C2)")
    return ap


def main(argv=None) -> int:
    from tuvgen.loop.setup import setup
    from tuvgen.model.params import case
    a = build_parser().parse_args(argv)
    p = case(a.case)
    for ctrl in ("lqi-hgo", "lqi-kalman"):
        ls = setup(p, 1, ctrl)
        discs = ("zoh", "zoh:1", "rk4:1", "rk4:4", "euler:1") if ctrl == "lqi-hgo" else ("zoh", "euler:1")
        print(f"\n{a.case} {ctrl}: discrete observer vs the continuous one, max |x_hat - x_hat_cont| for t >= 0.5 s "
              f"[rad, rad/s] (method error: vs the exact ODE with y, u held)")
        rows = observer_error(ls, discs)
        rates = sorted({r["rate_hz"] for r in rows})
        print("  discretisation  " + "".join(f"{f:>10.0f} Hz" for f in rates))
        for d in discs:
            sel = [r for r in rows if r["discretisation"] == d]
            print(f"  {d:14s}  " + "".join(f"{r['error']:13.2e}" for r in sel))
            print(f"  {'  (method)':14s}  " + "".join(f"{r['method_error']:13.2e}" for r in sel))
        print(f"{a.case} {ctrl}: smallest stable rate [Hz] of the sampled loop / of the observer alone")
        for r in stable_rates(ls, discs + (("rk4:2", "zoh:4", "euler:4") if ctrl == "lqi-hgo" else ())):
            print(f"  {r['discretisation']:14s}  loop {_rate_text(r['loop_hz']):>9s}   observer "
                  f"{_rate_text(r['observer_hz']):>9s}")
        if ctrl == "lqi-hgo":
            print(f"{a.case} {ctrl} at 50 Hz: runs of 4 (the sign patterns of w0) that stay within the attitude "
                  f"limit over 30 s, per level of w0 [deg, deg/s]")
            for r in region_counts(p, ctrl, 50.0, ("zoh:1", "zoh", "rk4:1", "rk4:2")):
                cells = "  ".join(f"{lv:g}: {k}/{r['of']}" for lv, k in zip(r["levels_deg"], r["ok"]))
                print(f"  {r['discretisation']:14s}  {cells}")
        print(f"{a.case} {ctrl}: sampled-data loop vs the continuous loop, a 0.5 m reference step from the CEP, "
              f"max |x - x_cont| over 20 s [rad, rad/s], order")
        for r in loop_convergence(p, ctrl):
            order = "" if r["order"] is None else f"   order {r['order']:.2f}"
            print(f"  {r['rate_hz']:6.0f} Hz  {r['error']:.3e}{order}   ({r['status']})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
