"""Under a tow-point heave, tuvgen's cable against MoorDyn's, both driven at both ends.

tuvgen's plant (vehicle and cable, order n) runs from its equilibrium with the tow point heaving (a
tuvgen.sea.Heave), the vehicle under the registered LQ state feedback, through the path every closed-loop run
takes (tuvgen.loop.setup, tuvgen.loop.engine.Simulator, tuvgen.loop.simulate.simulate: the compiled loop under
the error-controlled engine) (tuvgen_heave_response); MoorDyn's cable, both ends coupled, follows the same tow
point and the same displacement of its lower end from its own steady position (moordyn_heave_response);
compare_heave compares their tow tensions.
"""
from __future__ import annotations

import dataclasses
import math
import time

import numpy as np

from tuvgen.errors import ModelError, ParameterError
from tuvgen.model.equilibrium import find_equilibrium
from tuvgen.model.loader import load_model, parse_cable
from tuvgen.model.params import INDEX, Params
from tuvgen.studies.cable.moordyn_peer import MOORDYN, moordyn_available, moordyn_heave_response, moordyn_steady_state
from tuvgen.studies.cable.orders import STUDY_CABLE, _cached, _model_key, solve_order

HEAVE = {"amplitude": 1.0, "period": 8.0, "cycles": 6, "build_up_cycles": 2.0, "dt": 0.002, "sample": 0.01,
         "tol": 1e-8}
CONTROLLER = "lq-state"  # the registered controller the vehicle flies under (tuvgen.loop.controllers)


def heave_of(amplitude: float, period: float, build_up: float):
    """The tow point's heave z0(t) = -amplitude sin(2 pi t / period) [m] (Z0, down: the tow point rises first),
    built up over build_up [s]: tuvgen.sea's regular swell of phase pi / 2 with its build-up ramp."""
    from tuvgen.sea.waves import regular_heave
    return regular_heave(amplitude, period, math.pi / 2).with_build_up(build_up)


def heave_setup(params: Params, n: int, cable: str = STUDY_CABLE, *, depth: float | None = None):
    """The loop of the heave run (a tuvgen.loop.setup.LoopSetup): the registered CONTROLLER on the order-n plant
    of `cable` at `depth` (default: the design depth), its n = 1 design (gain K on the n = 1 state equivalent to
    the measured depth and attitude and their rates, the controller's model in still water with a steady tow
    point) trimmed at the plant's own equilibrium inputs: u = u*_n - K (x_hat - x*_1), clipped to the wing limit.
    Why the trim: the order-n cable holds the design depth with other wing angles than the n = 1 design model
    (C2 on the n = 20 cross-flow cable: 6.0 against 3.9 deg), and a law without integral action would fly at an
    offset; trimmed, the loop starts at rest at the plant's equilibrium (the steady comparison's)."""
    from tuvgen.loop.setup import setup
    from tuvgen.loop.vectors import CONTROLLER_DATA
    cable = parse_cable(cable)
    ls = setup(params, n, CONTROLLER, depth=depth, cable=cable)
    eq = find_equilibrium(params, n, ls.depth, cable=cable, generate=True)  # the equilibrium setup started from
    if not eq.success or np.max(np.abs(eq.x - ls.plant_eq)) > 1e-9:
        raise ModelError(f"no equilibrium of the n = {n} plant ({cable}) at depth {ls.depth:g} m: {eq.message}")
    # the trim is the controller data's u* (what the loop adds the law's v to); ls.u_star stays the n = 1 design's
    return dataclasses.replace(ls, c=CONTROLLER_DATA.replace(ls.c, u_star=eq.u))


def tuvgen_heave_response(params: Params, n: int = 20, cable: str = STUDY_CABLE, *,
                          amplitude: float = HEAVE["amplitude"], period: float = HEAVE["period"],
                          cycles: int = HEAVE["cycles"], build_up_cycles: float = HEAVE["build_up_cycles"],
                          dt: float = HEAVE["dt"], sample: float = HEAVE["sample"], tol: float = HEAVE["tol"],
                          depth: float | None = None) -> dict:
    """The order-n plant (vehicle and cable) from its equilibrium at `depth` (default: the design depth) with
    the tow point heaving by heave_of(amplitude [m], period [s], build_up_cycles x period) for cycles x period
    seconds.

    The vehicle is open-loop unstable in pitch (with the wings held it noses down past -45 deg within 6 s), so
    it flies under the registered LQ state feedback (heave_setup: trimmed at the plant's equilibrium inputs, so
    that it starts at rest). The run is the ordinary closed-loop run (tuvgen.loop.simulate.simulate on a
    tuvgen.loop.engine.Simulator: the compiled loop under the default Rosenbrock method, relative and absolute
    tolerance tol), its samples every dt [s]; the tow tension is the generated ``tension`` function's at the samples.

    Returns a dict of numpy arrays (SI; X0 Z0, z down, origin at the tow point's mean position):
    t (M,) [s] every dt; tow (M, 2), the tow point (0, z0); hinge (M, 2), hinge_velocity (M, 2), the cable's
    lower end (the vehicle's hinge, node n); t_sample (K,) every `sample` s; tow_tension (K,) |F_tow| [N],
    F_tow (K, 2) [N], u (K, 2) [rad], depth (K,) [m] (the gauge's, z0 included), attitude (K,) [rad]; and
    x_eq (2n+2,), u_eq (2,) (the equilibrium's) [rad, rad/s], K (2, 4), period, amplitude, build_up [s],
    controller, status (the run's), integration (what the engine did), wall_s."""
    import casadi as ca

    from tuvgen.loop.engine import Simulator
    from tuvgen.loop.simulate import simulate
    t0 = time.perf_counter()
    cable = parse_cable(cable)
    T = cycles * period
    steps = round(T / dt)
    every = round(sample / dt)
    if (steps < 2 or every < 1 or abs(steps * dt - T) > 1e-9 * T or abs(every * dt - sample) > 1e-9 * sample
            or steps % every):
        raise ParameterError(f"the run of {T:g} s needs whole steps of dt = {dt:g} s and samples every whole "
                             f"number of steps (sample = {sample:g} s)")
    build_up = build_up_cycles * period
    heave = heave_of(amplitude, period, build_up)
    ls = heave_setup(params, n, cable, depth=depth)
    sim = Simulator(n, CONTROLLER, rtol=tol, atol=tol, sample=dt, cable=cable)
    res = simulate(sim, ls, np.zeros(4), T, heave=heave)
    if res.t.size != steps + 1 or abs(res.t_end - T) > 1e-9 * T:
        raise ModelError(f"the heave run of the n = {n} plant ended at t = {res.t_end:g} s of {T:g} s: {res.reason}")
    grid, X = res.t, res.x.T
    z, zdot, zddot = heave.z0(grid), heave.z0dot(grid), heave.z0ddot(grid)
    ell = params["L"] / n
    a, ad = X[:n], X[n + 1:n + 1 + n]
    hinge = np.column_stack([ell * np.sin(a).sum(0), z + ell * np.cos(a).sum(0)])
    hinge_v = np.column_stack([ell * (np.cos(a) * ad).sum(0), zdot - ell * (np.sin(a) * ad).sum(0)])
    ks = np.arange(0, steps + 1, every)
    # the tow force at the samples: the plant's tension function with the tow point's heave in its parameters
    tension = load_model(n, backend="vm", cable=cable, functions=("tension",), generate=True).f["tension"]
    P = np.repeat(ls.plant_params.vector()[:, None], ks.size, axis=1)
    for k, v in (("z0", z), ("z0dot", zdot), ("z0ddot", zddot)):
        P[INDEX[k]] = v[ks]
    F_tow = np.array(tension.map(ks.size)(X[:, ks], res.u[ks].T, ca.DM(P))[1])
    return {"t": grid, "tow": np.column_stack([np.zeros_like(z), z]), "hinge": hinge, "hinge_velocity": hinge_v,
            "t_sample": grid[ks], "tow_tension": np.linalg.norm(F_tow, axis=0), "F_tow": F_tow.T, "u": res.u[ks],
            "depth": res.y[ks, 0], "attitude": X[n, ks], "x_eq": ls.plant_eq,
            "u_eq": np.array(ls.data["u_star"], float).ravel(), "K": ls.design.K, "period": period,
            "amplitude": amplitude, "build_up": build_up, "controller": CONTROLLER, "status": res.status.value, "integration": dict(res.integration),
            "wall_s": time.perf_counter() - t0}


def fundamental(t, y, period: float) -> dict:
    """mean, peak-to-peak (max - min) and the fundamental of y over t: the least-squares
    y ~ c + amplitude cos(2 pi t / period - phase); phase_deg in (-180, 180]."""
    t, y = np.asarray(t, float), np.asarray(y, float)
    w = 2 * math.pi / period
    c, ca_, sa = np.linalg.lstsq(np.column_stack([np.ones_like(t), np.cos(w * t), np.sin(w * t)]), y, rcond=None)[0]
    return {"mean": float(y.mean()), "ptp": float(np.ptp(y)), "amplitude": float(math.hypot(ca_, sa)),
            "phase_deg": float(math.degrees(math.atan2(sa, ca_))), "offset": float(c)}


def compare_heave(ours: dict, md: dict, *, cycles: int = 2) -> dict:
    """tuvgen's tow tension (tuvgen_heave_response) against MoorDyn's (moordyn_heave_response) over the last
    `cycles` periods: each one's fundamental(...) and the differences mean_rel_diff, ptp_rel_diff (relative to
    MoorDyn's), phase_diff_deg (tuvgen's minus MoorDyn's, in (-180, 180])."""
    t = np.asarray(ours["t_sample"], float)
    if not np.allclose(t, md["t"]):
        raise ParameterError("the two tensions are not sampled at the same times")
    P = ours["period"]
    last = t >= t[-1] - cycles * P + 1e-9
    a = fundamental(t[last], np.asarray(ours["tow_tension"])[last], P)
    b = fundamental(t[last], np.asarray(md["tow_tension"])[last], P)
    dphi = (a["phase_deg"] - b["phase_deg"] + 180.0) % 360.0 - 180.0
    return {"window_s": [float(t[last][0]), float(t[last][-1])], "tuvgen": a, "moordyn": b,
            "mean_rel_diff": a["mean"] / b["mean"] - 1, "ptp_rel_diff": a["ptp"] / b["ptp"] - 1,
            "amplitude_rel_diff": a["amplitude"] / b["amplitude"] - 1, "phase_diff_deg": dphi}


def heave_comparison(params: Params, n: int = 20, cable: str = STUDY_CABLE, *, store=None) -> dict | None:
    """The tow-point tension of tuvgen's order-n plant and of MoorDyn's cable under the 1 m, 8 s tow-point heave
    (HEAVE), both driven at both ends (tuvgen_heave_response, moordyn_heave_response): compare_heave's figures,
    through the results store (keyed by the parameters' values, n, the cable and the code); None without
    MoorDyn."""
    if not moordyn_available():
        return None
    spec = {"study": "cable heave vs MoorDyn", "params": params.to_spec(), "n": int(n), "cable": cable,
            "heave": HEAVE, "moordyn": MOORDYN, "model": _model_key()}

    def compute():
        e = solve_order(params, n, cable)
        md = moordyn_steady_state(params, e["F_vehicle"], e["nodes"][-1])
        ours = tuvgen_heave_response(params, n, cable)
        return {**compare_heave(ours, moordyn_heave_response(params, md, ours)), "n": int(n),
                "amplitude": HEAVE["amplitude"], "period": HEAVE["period"]}
    return _cached(store, spec, compute)


def heave_lines(h: dict | None) -> list[str]:
    if not h:
        return ["The heave comparison needs MoorDyn (pip install moordyn)."]
    a, b = h["tuvgen"], h["moordyn"]
    return [(f"Under a {h['amplitude']:g} m, {h['period']:g} s tow-point heave both cables are driven at both ends (the "
             f"tow point by the heave, the vehicle end by tuvgen's n = {h['n']} vehicle under its LQ state feedback); "
             f"the tow-point tension over the last two cycles ({h['window_s'][0]:.0f}-{h['window_s'][1]:.0f} s):"), "",
            "| tow-point tension | tuvgen | MoorDyn | difference |", "|---|---|---|---|",
            f"| mean [N] | {a['mean']:.1f} | {b['mean']:.1f} | {100 * h['mean_rel_diff']:+.2f} % |",
            f"| peak-to-peak [N] | {a['ptp']:.1f} | {b['ptp']:.1f} | {100 * h['ptp_rel_diff']:+.2f} % |",
            (f"| phase of the fundamental [deg] | {a['phase_deg']:.2f} | {b['phase_deg']:.2f} | "
            f"{h['phase_diff_deg']:+.2f} deg |")]

