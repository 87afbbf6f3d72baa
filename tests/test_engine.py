"""The adaptive engine (tuvgen/loop/native/adaptive.c) against independent references.

References: SciPy's DOP853 at rtol 1e-10 / atol 1e-12 on the same compiled right-hand side (state
feedback, observer, gain switching with an integrator reset, a reference ramp, a towing-speed ramp),
SciPy's own RK45 coefficients for the DP5 tableau, the fixed-step RK4 engine, and the serial run for
the threaded batch. Tolerances are stated per test; they are what rtol 1e-6 / atol 1e-8 buys.
"""
from __future__ import annotations

import math
import re
from importlib import resources

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from tuvgen import defaults
from tuvgen.loop import Simulator, Switch, setup, simulate, simulate_batch, with_reference
from tuvgen.loop.result import Status
from tuvgen.loop.setup import initial_state
from tuvgen.model import params

C2 = params.case("C2")
W0 = np.radians([-2.3, 2.3, 2.4, 2.4])   # the C2 lq-hgo id_max deviation: the observer peaks near 45 deg
W3 = np.radians([3.0, 3.0, 3.0, 3.0])


@pytest.fixture(scope="module")
def sims():
    return {c: Simulator(1, c) for c in ("lq-state", "lq-hgo", "lqi-kalman")}


def reference(sim, ls, w0, T, pieces=None, t_eval=None):
    """DOP853 (rtol 1e-10, atol 1e-12) on the compiled loop, restarted at every piece start: pieces =
    [(t0 [s], controller data c, reset the LQI integrator?)] as the test itself states them (default: the
    setup's own data from 0), not the engine's event list, which is what the engine tests check. Returns
    (t, S (K, ns))."""
    f = sim.native.compiled("f")
    pp, pc = ls.plant_params.vector(), ls.design_params.vector()
    pieces = [(0.0, ls.c, False)] if pieces is None else list(pieces)
    s = initial_state(ls, w0)
    ts, Ss = [], []
    bounds = [p[0] for p in pieces] + [T]
    law = sim.controller.law
    for k, (_, c, reset) in enumerate(pieces):
        if reset and law.integral:
            s = s.copy()
            s[sim.ns - law.size:] = 0.0
        a, b = bounds[k], bounds[k + 1]
        sol = solve_ivp(lambda t, x, c=c: f(x, t, pp, pc, c, ls.e)[0].ravel(), (a, b), s,
                        method="DOP853", rtol=1e-10, atol=1e-12, dense_output=True)
        assert sol.success
        te = sol.t if t_eval is None else t_eval[(t_eval >= a) & (t_eval <= b)]
        ts.append(te)
        Ss.append(sol.sol(te).T)
        s = sol.y[:, -1]
    return np.concatenate(ts), np.concatenate(Ss)


def _compare(res, ref_t, ref_S, nx):
    """max |x - x_ref| over the common samples, relative to the largest excursion of each state."""
    idx = np.searchsorted(res.t, ref_t)
    ok = (idx < res.t.size) & (np.abs(res.t[np.minimum(idx, res.t.size - 1)] - ref_t) < 1e-9)
    x, xr = res.x[idx[ok]], ref_S[ok, :nx]
    scale = np.max(np.abs(xr - xr[-1]), axis=0) + 1e-12
    return float(np.max(np.abs(x - xr) / scale))


def test_dp5_coefficients_are_scipys():
    """tableau.h's Dormand-Prince pair is SciPy's RK45 (an independent transcription)."""
    from scipy.integrate._ivp.rk import RK45
    text = resources.files("tuvgen.loop.native").joinpath("tableau.h").read_text()
    arr = {m.group(1): np.array([float(v) for v in m.group(2).split(",")])
           for m in re.finditer(r"static const double (\w+)\[\d+\] = \{([^}]*)\}", text)}
    A = arr["DP5_A"].reshape(7, 7)
    assert np.array_equal(A[:6, :5], RK45.A) and np.array_equal(A[6, :6], RK45.B)
    assert np.array_equal(arr["DP5_C"][:6], RK45.C) and np.array_equal(arr["DP5_E"], RK45.E)
    assert np.array_equal(arr["DP5_P"].reshape(7, 4), RK45.P)
    # Rodas4, applied exactly as adaptive.c does to y' = lambda y (one step h = 1, z = lambda): its stability
    # function R(z) matches e^z to 4th order (error ~ z^5), its error estimate is ~ z^4 (the embedded 3rd
    # order), and R(-inf) = 0 (L-stable)
    def rodas_step(z):
        A, C, M, E, g = arr["RO4_A"], arr["RO4_C"], arr["RO4_M"], arr["RO4_E"], arr["RO4_GAMMA"][0]
        K = []
        for st in range(6):
            y = 1.0 + sum(A[st * (st - 1) // 2 + j] * K[j] for j in range(st))
            rhs = z * y + sum(C[st * (st - 1) // 2 + j] * K[j] for j in range(st))
            K.append(rhs / (1.0 / g - z))
        return 1.0 + float(np.dot(M, K)), float(np.dot(E, K))
    (r1, e1), (r2, e2) = rodas_step(-0.1), rodas_step(-0.05)
    assert abs(r1 - math.exp(-0.1)) / abs(r2 - math.exp(-0.05)) == pytest.approx(32, rel=0.1)
    assert abs(e1) / abs(e2) == pytest.approx(16, rel=0.15)
    assert abs(rodas_step(-1e8)[0]) < 1e-6


def _rk_order_defects(A, b, c, order):
    """The Butcher order conditions (rooted trees up to `order`, 17 at order 5) of the explicit tableau (A, b,
    c): the largest |b . Phi(tree) - 1 / gamma(tree)|."""
    one = np.ones_like(c)
    Ac, c2 = A @ c, c * c
    conds = [(b @ one, 1), (b @ c, 1 / 2), (b @ c2, 1 / 3), (b @ Ac, 1 / 6), (b @ c ** 3, 1 / 4),
             (b @ (c * Ac), 1 / 8), (b @ (A @ c2), 1 / 12), (b @ (A @ Ac), 1 / 24)]
    if order >= 5:
        conds += [(b @ c ** 4, 1 / 5), (b @ (c2 * Ac), 1 / 10), (b @ (Ac * Ac), 1 / 20), (b @ (c * (A @ c2)), 1 / 15),
                  (b @ (A @ c ** 3), 1 / 20), (b @ (c * (A @ Ac)), 1 / 30), (b @ (A @ (c * Ac)), 1 / 40),
                  (b @ (A @ (A @ c2)), 1 / 60), (b @ (A @ (A @ Ac)), 1 / 120)]
    return max(abs(v - g) for v, g in conds)


@pytest.mark.parametrize("name", ["DP5", "TS5"])
def test_explicit_tableaus_have_their_orders(name):
    """tableau.h's explicit pairs from the Butcher order conditions themselves (an independent source): the
    row sums are c, the solution is 5th order, the embedded solution b - E 4th order (and not 5th), the dense
    output reaches the step's end at theta = 1 and is 4th order in between (Tsit5 is otherwise untested)."""
    text = resources.files("tuvgen.loop.native").joinpath("tableau.h").read_text()
    arr = {m.group(1): np.array([float(v) for v in m.group(2).split(",")])
           for m in re.finditer(r"static const double (\w+)\[\d+\] = \{([^}]*)\}", text)}
    A, c, E, P = arr[f"{name}_A"].reshape(7, 7), arr[f"{name}_C"], arr[f"{name}_E"], arr[f"{name}_P"].reshape(7, 4)
    b = A[6]  # FSAL: the last stage is the solution
    assert np.allclose(A.sum(axis=1), c, atol=1e-14)
    assert _rk_order_defects(A, b, c, 5) < 1e-12
    bh = b - E
    assert _rk_order_defects(A, bh, c, 4) < 1e-12 and _rk_order_defects(A, bh, c, 5) > 1e-6
    assert np.allclose(P.sum(axis=1), b, atol=1e-13)
    for th in (0.3, 0.7):  # b(theta) . Phi = theta^k / gamma for the trees up to order 4
        bt = P @ th ** np.arange(1, 5)
        scaled = [(bt @ np.ones(7), th), (bt @ c, th ** 2 / 2), (bt @ c ** 2, th ** 3 / 3), (bt @ (A @ c), th ** 3 / 6),
                  (bt @ c ** 3, th ** 4 / 4), (bt @ (c * (A @ c)), th ** 4 / 8), (bt @ (A @ c ** 2), th ** 4 / 12),
                  (bt @ (A @ (A @ c)), th ** 4 / 24)]
        assert max(abs(v - g) for v, g in scaled) < 1e-10, (name, th)


@pytest.mark.parametrize("controller, w0, T, bound", [
    ("lq-state", W3, 60.0, 2e-4),     # saturating wings (42.8 deg peak attitude), then settling
    ("lq-hgo", W0 * 0.5, 10.0, 2e-4),  # the observer's peaking, reversed flow in its model
])
def test_agrees_with_dop853(sims, controller, w0, T, bound):
    sim, ls = sims[controller], setup(C2, 1, controller)
    res = simulate(sim, ls, w0, T, on_slack="continue")
    t_ref, S_ref = reference(sim, ls, w0, T, t_eval=res.t)
    assert _compare(res, t_ref, S_ref, 4) < bound


def test_switching_and_ramps_agree_with_dop853(sims):
    """Gain switches (one off the 1 s grid, with an integrator reset), an LQI reference ramp and a
    towing-speed ramp: the engine lands on each event and restarts there."""
    sim = sims["lqi-kalman"]
    ls = setup(C2, 1, "lqi-kalman", profile=(4.0, 4.5, 30.0, 40.0))
    deeper = with_reference(ls, 52.205)
    ramp = with_reference(ls, 52.205, slope=-0.1, t0=25.0, t1=45.0)
    sched = [Switch(10.5, deeper, reset_integrator=True), Switch(20.0, ramp)]
    res = simulate(sim, ls, np.radians([1, -1, 0.5, 0.5]), 80.0, schedule=sched, on_slack="continue")
    # the reference's pieces from the schedule as written here (and restarts at the two ramps' kinks: 25, 45 s
    # for the reference ramp, 30, 40 s for the towing speed), independent of Simulator.events
    pieces = [(0.0, ls.c, False), (10.5, deeper.c, True), (20.0, ramp.c, False), (25.0, ramp.c, False),
              (30.0, ramp.c, False), (40.0, ramp.c, False), (45.0, ramp.c, False)]
    t_ref, S_ref = reference(sim, ls, np.radians([1, -1, 0.5, 0.5]), 80.0, pieces, t_eval=res.t)
    assert _compare(res, t_ref, S_ref, 4) < 2e-4
    assert res.integration["steps"] < 5000


def test_observer_peak_within_0_02_deg_of_the_tight_value(sims):
    """Issue 13: the C2 HGO peak at w0 = (-2.3, 2.3, 2.4, 2.4) within 0.02 deg of 45.09 deg, and within
    1e-3 deg of DOP853's dense-output maximum (RK4 at 1 ms gives 45.01)."""
    sim, ls = sims["lq-hgo"], setup(C2, 1, "lq-hgo")
    res = simulate(sim, ls, W0, 2.0, on_slack="continue")
    assert abs(res.peak_attitude_deg - 45.09) <= 0.02
    t = np.linspace(0.0, 1.0, 20001)
    _, S = reference(sim, ls, W0, 1.0, t_eval=t)
    assert res.peak_attitude_deg == pytest.approx(math.degrees(np.max(np.abs(S[:, 1]))), abs=1e-3)


def test_error_falls_with_the_tolerance(sims):
    """Tighter rtol/atol, smaller error against DOP853 (the error control works), more steps."""
    ls = setup(C2, 1, "lq-state")
    errs, steps = [], []
    for rtol in (1e-4, 1e-6, 1e-8):
        sim = Simulator(1, "lq-state", rtol=rtol, atol=rtol * 1e-2)
        res = simulate(sim, ls, W3, 20.0, on_slack="continue")
        t_ref, S_ref = reference(sim, ls, W3, 20.0, t_eval=res.t)
        errs.append(_compare(res, t_ref, S_ref, 4))
        steps.append(res.steps)
    assert errs[0] > 10 * errs[1] > 100 * errs[2] and steps[0] < steps[1] < steps[2]


def test_rk4_and_rodas4_agree_on_the_outcome_and_state(sims):
    ls = setup(C2, 1, "lq-state")
    a = simulate(sims["lq-state"], ls, W3, 431.0, on_slack="continue")
    b = simulate(Simulator(1, "lq-state", method="rk4"), ls, W3, 431.0, on_slack="continue")
    assert a.status is b.status is Status.CONVERGED
    # RK4 at 5 ms carries its own error (~3e-4 rad on the saturating transient); DOP853 judges the engine above
    assert a.t.shape == b.t.shape and np.max(np.abs(a.x - b.x)) < 1e-3
    assert a.steps < b.steps / 100  # 86 200 RK4 steps against a few hundred


def test_batch_on_threads_equals_serial(sims):
    sim, ls = sims["lq-hgo"], setup(C2, 1, "lq-hgo")
    W = np.radians([[-2.3, 2.3, 2.4, 2.4], [1, 1, 1, 1], [3, 3, 3, 3], [-1, 0.5, 0, 0]])
    par = simulate_batch(sim, ls, W, 100.0, workers=2, on_slack="continue")
    ser = [simulate(sim, ls, w, 100.0, on_slack="continue") for w in W]
    for p, s in zip(par, ser):
        assert p.status is s.status and np.array_equal(p.x, s.x) and p.peak_attitude == s.peak_attitude


def test_linear_tail_on_the_adaptive_engine(sims):
    """finish='predict' stops near the end equilibrium and predicts x(T); same outcome, same x(T) to the
    prediction's accuracy (its neglected terms are quadratic in the 2e-2 radius)."""
    sim, ls = sims["lq-hgo"], setup(C2, 1, "lq-hgo")
    full = simulate(sim, ls, W3, 431.0, on_slack="continue")
    pred = simulate(sim, ls, W3, 431.0, finish="predict", on_slack="continue")
    assert full.status is pred.status is Status.CONVERGED
    assert pred.integration["status"] == "predicted" and pred.t[-1] < 100.0
    assert pred.final_error == pytest.approx(full.final_error, abs=1e-8)


def test_too_many_steps_is_a_failed_result_with_reason_and_time(sims, monkeypatch):
    monkeypatch.setattr(defaults, "MAX_STEPS", 40)
    res = simulate(sims["lq-hgo"], setup(C2, 1, "lq-hgo"), W0, 10.0, on_slack="continue")
    assert res.status is Status.INTEGRATOR_FAILURE and not res.success
    assert "too many steps" in res.reason and res.t_fail is not None and 0 < res.t_fail < 10.0


def test_options_are_honoured_or_refused():
    from tuvgen.errors import ParameterError
    for kw in ({"rtol": 0.0}, {"rtol": 1.0}, {"atol": -1.0}, {"method": "euler"}, {"method": "rodas4", "h": 0.001},
               {"method": "rk4", "rtol": 1e-6}):
        with pytest.raises(ParameterError):
            Simulator(1, "lq-state", **kw)
    assert Simulator(1, "lq-state", h=0.001).method == "rk4"
    assert "rtol 1e-07" in Simulator(1, "lq-state", rtol=1e-7).steps


def test_a_watched_run_is_the_unwatched_one(sims):
    """Progress reports (the CLI's) do not change the integration: the same steps and states bit for bit, and
    the reports advance to T."""
    sim, ls = sims["lq-hgo"], setup(C2, 1, "lq-hgo")
    a = simulate(sim, ls, W3 * 0.2, 431.0)
    seen = []
    b = simulate(sim, ls, W3 * 0.2, 431.0, progress=seen.append)
    assert a.integration["steps"] == b.integration["steps"] and np.array_equal(a.x, b.x) and np.array_equal(a.u, b.u)
    assert seen and seen[-1] == pytest.approx(431.0) and all(x <= y for x, y in zip(seen, seen[1:]))


def test_ros34pw2_is_a_w_method_of_order_3():
    """tableau.h's ROS34PW2, applied exactly as adaptive.c does (transformed stages) to y' = L y with a matrix W
    in place of the Jacobian: the local error falls 16x when h halves (order 3) and its error estimate 8x
    (the embedded order 2) with W = L, with a wrong W = L + B (B random, not commuting with L) and with W = 0 -
    the W-method property the Jacobian reuse relies on - against the exact e^(L h) y; and R(-inf) = 0 (L-stable)."""
    from scipy.linalg import expm
    text = resources.files("tuvgen.loop.native").joinpath("tableau.h").read_text()
    arr = {m.group(1): np.array([float(v) for v in m.group(2).split(",")])
           for m in re.finditer(r"static const double (\w+)\[\d+\] = \{([^}]*)\}", text)}
    A, C, M, E, g = arr["RW3_A"], arr["RW3_C"], arr["RW3_M"], arr["RW3_E"], arr["RW3_GAMMA"][0]

    def step(L, W, y, h):
        G = np.eye(len(y)) / (h * g) - W
        K = []
        for s in range(4):
            ys = y + sum(A[s * (s - 1) // 2 + j] * K[j] for j in range(s))
            K.append(np.linalg.solve(G, L @ ys + sum(C[s * (s - 1) // 2 + j] / h * K[j] for j in range(s))))
        return y + sum(M[q] * K[q] for q in range(4)), sum(E[q] * K[q] for q in range(4))

    rng = np.random.default_rng(0)
    L, B, y = rng.normal(size=(3, 3)), rng.normal(size=(3, 3)), rng.normal(size=3)
    for W in (L, L + B, np.zeros((3, 3))):
        (y1, e1), (y2, e2) = step(L, W, y, 0.02), step(L, W, y, 0.01)
        ratio = np.linalg.norm(y1 - expm(0.02 * L) @ y) / np.linalg.norm(y2 - expm(0.01 * L) @ y)
        assert ratio == pytest.approx(16, rel=0.05)
        assert np.linalg.norm(e1) / np.linalg.norm(e2) == pytest.approx(8, rel=0.05)
    assert abs(step(np.array([[-1e9]]), np.array([[-1e9]]), np.array([1.0]), 1.0)[0][0]) < 1e-8


def _rosenbrock_back(arr, p, s=6):
    """A transformed tableau of tableau.h (A, C, M, E, gamma) back in the form of Hairer & Wanner IV.7: alpha,
    Gamma (gamma_ij, its diagonal gamma), b and the embedded b^ (Gamma^-1 = diag(1/gamma) - C, alpha = A Gamma,
    b = M Gamma, b^ = (M - E) Gamma)."""
    A, C, M, E, g = (arr[f"{p}_{k}"] for k in ("A", "C", "M", "E", "GAMMA"))
    g = g[0]
    Al, Cl = np.zeros((s, s)), np.zeros((s, s))
    for i in range(s):
        for j in range(i):
            Al[i, j], Cl[i, j] = A[i * (i - 1) // 2 + j], C[i * (i - 1) // 2 + j]
    G = np.linalg.inv(np.eye(s) / g - Cl)
    return Al @ G, G, M @ G, (M - E) @ G, g


@pytest.mark.parametrize("p", ["RO4", "RP4"])
def test_rosenbrock_tableaus_have_order_4_3(p):
    """Rodas4 and RODASP from the order conditions themselves (Hairer & Wanner II, Table IV.7.1: with beta_ij =
    alpha_ij + gamma_ij, the 8 conditions of order 4 on b, the 4 of order 3 on the embedded b^); RODASP's alphas
    (back from tableau.h's transformed form) against an independent transcription of its untransformed
    coefficients (Steinebach 1995, alpha_21 .. alpha_54); and, applied exactly as adaptive.c does (transformed
    stages, the exact J and df/dt) to the non-autonomous y' = -2 t y^2 (y = 1/(1 + t^2)), its local error falls
    32x when h halves from 10 ms (order 4), its error estimate 16x (order 3), and R(-inf) = 0 (L-stable)."""
    text = resources.files("tuvgen.loop.native").joinpath("tableau.h").read_text()
    arr = {m.group(1): np.array([float(v) for v in m.group(2).split(",")])
           for m in re.finditer(r"static const double (\w+)\[\d+\] = \{([^}]*)\}", text)}
    alpha, G, b, bh, g = _rosenbrock_back(arr, p)
    beta = alpha + G - np.diag(np.diag(G))
    a, bp = alpha.sum(1), beta.sum(1)
    order4 = [b.sum() - 1, b @ bp - (0.5 - g), b @ a ** 2 - 1 / 3, b @ beta @ bp - (1 / 6 - g + g * g),
              b @ a ** 3 - 1 / 4, b @ (a * (alpha @ bp)) - (1 / 8 - g / 3), b @ beta @ a ** 2 - (1 / 12 - g / 3),
              b @ beta @ beta @ bp - (1 / 24 - g / 2 + 1.5 * g * g - g ** 3)]
    order3 = [bh.sum() - 1, bh @ bp - (0.5 - g), bh @ a ** 2 - 1 / 3, bh @ beta @ bp - (1 / 6 - g + g * g)]
    assert np.max(np.abs(order4)) < 1e-13 and np.max(np.abs(order3)) < 1e-13
    assert np.allclose(a, arr[f"{p}_ALPHA"], atol=1e-14) and np.allclose(G.sum(1), arr[f"{p}_GAMMA"], atol=1e-13)
    if p == "RP4":
        published = [[0.75], [8.6120400814152190e-2, 0.1238795991858478],
                     [0.7749345355073236, 0.1492651549508680, -0.2941996904581916],
                     [5.308746682646142, 1.330892140037269, -5.374137811655562, -0.2655010110278497]]
        for i, row in enumerate(published, start=1):
            assert np.allclose(alpha[i, :i], row, rtol=1e-13, atol=1e-14), i
    A, C, M, E = (arr[f"{p}_{k}"] for k in ("A", "C", "M", "E"))
    RAL, RG = arr[f"{p}_ALPHA"], arr[f"{p}_GAMMA"]

    def step(t, y, h, f=lambda t, y: -2 * t * y * y, jac=lambda t, y: -4 * t * y, ft=lambda t, y: -2 * y * y):
        J, K = jac(t, y), []
        for s in range(6):
            ys = y + sum(A[s * (s - 1) // 2 + j] * K[j] for j in range(s))
            r = f(t + RAL[s] * h, ys) + sum(C[s * (s - 1) // 2 + j] / h * K[j] for j in range(s)) + h * RG[s] * ft(t, y)
            K.append(r / (1 / (h * g) - J))
        return y + float(np.dot(M, K)), float(np.dot(E, K))

    exact = lambda t: 1 / (1 + t * t)
    (y1, e1), (y2, e2) = step(0.5, exact(0.5), 0.01), step(0.5, exact(0.5), 0.005)  # above round-off, asymptotic
    assert abs(y1 - exact(0.51)) / abs(y2 - exact(0.505)) == pytest.approx(32, rel=0.1)
    assert abs(e1) / abs(e2) == pytest.approx(16, rel=0.1)
    lin = lambda z: step(0.0, 1.0, 1.0, f=lambda t, y: z * y, jac=lambda t, y: z, ft=lambda t, y: 0.0)[0]
    assert abs(lin(-1e8)) < 1e-6


def test_ros34pw2_with_a_reused_jacobian_agrees_with_dop853(monkeypatch):
    """The W-method in C, its Jacobian fresh at every step or reused over 5: the HGO loop's peaking (the stiff
    observer) within the Rodas4 bound of DOP853 either way, with fewer Jacobians than steps when reused."""
    from tuvgen.loop import adaptive
    sim, ls = Simulator(1, "lq-hgo", method="ros34pw2"), setup(C2, 1, "lq-hgo")
    ref = None
    for jac_every in (1, 5):
        monkeypatch.setattr(adaptive, "JAC_EVERY", jac_every)
        res = simulate(sim, ls, W0 * 0.5, 10.0, on_slack="continue")
        ref = ref or reference(sim, ls, W0 * 0.5, 10.0, t_eval=res.t)
        assert _compare(res, *ref, 4) < 2e-4, jac_every
        assert (res.integration["jacobians"] < res.integration["steps"] / 2) == (jac_every > 1)


@pytest.mark.parametrize("n", [4, 6, 8, 10, 12, 14])
def test_fixed_size_solve_is_the_any_size_one_bit_for_bit(n):
    """The integrator's LU and solve at a size fixed when compiled (4-12 states: unrolled, the loop's right-hand
    side in registers) give the same bytes (factors and solution) as its any-size loops, and both solve
    (1/(h gamma) I - J) x = b as numpy does, on a matrix with a Jacobian's exact zeros and row pivoting."""
    import ctypes

    from tuvgen.loop.adaptive import driver
    rng = np.random.default_rng(n)
    J = rng.normal(size=(n, n)) * (rng.random((n, n)) < 0.5)  # about half the entries exactly zero, as the loop's
    G = 3.0 * np.eye(n) - J
    G[[0, n - 1]] = G[[n - 1, 0]]  # a row swap the partial pivoting has to undo
    b = rng.normal(size=n)
    dp = ctypes.POINTER(ctypes.c_double)
    out, factors = {}, {}
    for fixed in (1, 0):
        a, x = np.asfortranarray(G).copy(order="F"), b.copy()
        assert driver().tuv_lu_solve(n, a.ctypes.data_as(dp), x.ctypes.data_as(dp), fixed) == 0
        out[fixed], factors[fixed] = x, a
    assert out[1].tobytes() == out[0].tobytes()
    assert factors[1].tobytes() == factors[0].tobytes()
    assert np.allclose(out[1], np.linalg.solve(G, b), rtol=1e-12, atol=1e-12)
