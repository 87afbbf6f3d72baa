"""The water current c(z) = c0 + c1 z and the heaving tow point z0(t) in the derivation (derive/lagrange.py,
issue 15): still water reproduces the code before them, a uniform current is still water at v0 - c0
(Galilean invariance), the tow point's work balances the energy when it heaves, and a Newton-Euler balance
computed here in numpy (local relative velocities, tow-point acceleration) holds in a sheared current with
heave for every cable option.
"""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from tests.test_cable import GAUSS, cable_force, cross
from tests.test_tension import Xv, Zv, hydro, vehicle_momentum_rate
from tuvgen.control.linearization import linearize
from tuvgen.model import load_model, params
from tuvgen.model.equilibrium import find_equilibrium
from tuvgen.model.loader import DEFAULT_CABLE, derive_on_first_use
from tuvgen.model.params import case

REFERENCE = Path(__file__).parent / "data" / "zero_sea_reference.json"
C2 = case("C2")
CROSS = "crossflow,distributed"
ALL_CABLES = [DEFAULT_CABLE, "crossflow,lumped", "dissertation,distributed", CROSS]
ADDED_MASS = ["a_c", "a_v11", "a_v13", "a_v22", "a_v23", "a_v33"]


def model(n, cable=DEFAULT_CABLE):
    return load_model(n, cable=cable, generate=derive_on_first_use(cable))


def call(m, name, *args):
    res = m.f[name](*args)
    return [np.array(v).ravel() for v in (res if isinstance(res, (list, tuple)) else [res])]


# ------------------------------------------------------------------- 1. still water: the code before the sea
def test_sea_entries_are_appended_after_the_towing_speed():
    """Existing indices of p stay; the sea's five entries follow v0, v0dot, default 0 (still water)."""
    ref = json.loads(REFERENCE.read_text())
    old = ref["parameters"]
    assert params.NAMES[:len(old)] == old and old[-2:] == ["v0", "v0dot"]
    assert params.NAMES[len(old):] == params.SEA == ["c0", "c1", "z0", "z0dot", "z0ddot"]
    assert all(C2[k] == 0.0 for k in params.SEA)
    assert [params.UNITS[k] for k in params.SEA] == ["m/s", "1/s", "m", "m/s", "m/s^2"]


@pytest.mark.parametrize("case_index", range(4), ids=["n1-dissertation", "n2-dissertation", "n1-cross", "n2-cross"])
def test_still_water_reproduces_the_code_before_the_sea(case_index):
    """ode, output, tension, energy, flow, lie and statics with c0 = c1 = z0 = z0dot = z0ddot = 0 equal the values
    of the generated code of the commit before (tests/data/zero_sea_reference.json) to 1e-12 relative."""
    ref = json.loads(REFERENCE.read_text())
    c = ref["cases"][case_index]
    m = model(c["n"], c["cable"])
    for pt in c["points"]:
        p = np.array(pt["p"] + [params.NOMINAL[k] for k in params.NAMES[len(pt["p"]):]])
        for key, want in pt["values"].items():
            fn, out = key.split(".")
            f = m.f[fn]
            res = f(pt["x"], pt["u"], p) if "u" in f.name_in() else f(pt["x"], p)
            got = np.array(res[f.name_out().index(out)] if f.n_out() > 1 else res).ravel()
            want = np.array(want)
            err = np.max(np.abs(got - want)) / np.max(np.abs(want))
            assert err <= 1e-12, f"n={c['n']} {c['cable']} {key}: {err:.2e} relative (commit {ref['commit'][:8]})"


# ------------------------------------------------------------------- 2. Galilean invariance
@pytest.mark.parametrize("n, cable", [(1, DEFAULT_CABLE), (5, DEFAULT_CABLE), (5, CROSS)])
@pytest.mark.parametrize("v0, c0", [(4.0, 0.75), (3.0, -0.5)])
def test_uniform_current_is_still_water_at_the_relative_speed(n, cable, v0, c0):
    """A uniform current c0 with towing speed v0 gives the equilibrium, the linearisation (A, B) and the
    tensions of still water at v0 - c0, to 1e-10; and it is not still water at v0 (the current acts)."""
    current = C2.replace(v0=v0, c0=c0)
    still = C2.replace(v0=v0 - c0)
    eqs = [find_equilibrium(P, n, cable=cable, generate=True) for P in (current, still)]
    assert all(e.success for e in eqs), [e.message for e in eqs]
    a, b = eqs
    assert np.max(np.abs(a.x - b.x)) <= 1e-10 and np.max(np.abs(a.u - b.u)) <= 1e-10, (a.x - b.x, a.u - b.u)
    la, lb = linearize(a), linearize(b)
    for what, Ma, Mb in (("A", la.A, lb.A), ("B", la.B, lb.B), ("C", la.C, lb.C)):
        assert np.max(np.abs(Ma - Mb)) <= 1e-10 * np.max(np.abs(Mb)), f"{what}: {np.max(np.abs(Ma - Mb)):.2e}"
    m = model(n, cable)
    Ta, Tb = (call(m, "tension", e.x, e.u, P.vector()) for e, P in ((a, current), (b, still)))
    for va, vb in zip(Ta, Tb):
        assert np.max(np.abs(va - vb)) <= 1e-10 * np.max(np.abs(vb))
    towed = find_equilibrium(C2.replace(v0=v0), n, cable=cable, generate=True)
    assert np.max(np.abs(towed.u - a.u)) > 1e-4, "the current changed nothing"


@pytest.mark.parametrize("cable", [DEFAULT_CABLE, CROSS])
def test_steady_tow_point_offset_shifts_the_depth(cable):
    """A tow point held at z0 in a uniform current: the same cable shape, every depth (the output y1, the
    design depth) z0 deeper; unreachable depths are named with the tow point's offset."""
    base = find_equilibrium(C2.replace(c0=0.3), 2, cable=cable, generate=True)
    shifted = find_equilibrium(C2.replace(c0=0.3, z0=3.0), 2, cable=cable, generate=True)
    assert base.success and shifted.success
    assert np.max(np.abs(shifted.x - base.x)) <= 1e-10 and np.max(np.abs(shifted.u - base.u)) <= 1e-10
    assert shifted.depth == pytest.approx(base.depth + 3.0, abs=1e-9)
    from tuvgen.errors import EquilibriumError
    with pytest.raises(EquilibriumError, match="z0 = 3"):
        find_equilibrium(C2.replace(z0=3.0), 2, depth=2.0, cable=cable, generate=True)


def test_current_reaching_the_towing_speed_is_refused():
    from tuvgen.errors import EquilibriumError
    with pytest.raises(EquilibriumError, match="reaching the towing speed"):
        find_equilibrium(C2.replace(c0=4.0), 1)
    with pytest.raises(EquilibriumError, match="at the vehicle"):  # c(50 m) = 1 + 0.07 * 50 > 4
        find_equilibrium(C2.replace(c0=1.0, c1=0.07), 1)


# ------------------------------------------------------------------- 3. energy with a heaving tow point
def _no_hydrodynamics(v0):
    """p with every drag and lift coefficient and every added mass zero (the water exerts only buoyancy)."""
    p = C2.vector()
    for k in params.HYDRO_FORCE + ADDED_MASS:
        p[params.INDEX[k]] = 0.0
    p[params.INDEX["v0"]] = v0
    return p


@pytest.mark.parametrize("n, cable", [(1, DEFAULT_CABLE), (2, DEFAULT_CABLE), (2, CROSS)])
def test_tow_point_work_balances_the_energy_under_heave(n, cable):
    """No hydrodynamics, v0 = 2 m/s constant, z0 = A sin(w t): the work of the ship on the cable,
    int -F_tow . (v0, z0dot) dt (F_tow: the cable's force on the ship), equals the change of kinetic plus
    potential energy (earth frame: the energy function includes the heave) along the generated ode."""
    m = model(n, cable)
    A, w, v0 = 1.5, 2 * math.pi / 6.0, 2.0
    p0 = _no_hydrodynamics(v0)
    iz, izd, izdd = (params.INDEX[k] for k in ("z0", "z0dot", "z0ddot"))
    u = np.zeros(2)

    def p_at(t):
        p = p0.copy()
        p[iz], p[izd], p[izdd] = A * math.sin(w * t), A * w * math.cos(w * t), -A * w * w * math.sin(w * t)
        return p

    def rhs(t, s):
        x, p = s[:-1], p_at(t)
        F_tow = call(m, "tension", x, u, p)[1]
        return np.concatenate([call(m, "ode", x, u, p)[0], [-F_tow @ np.array([v0, p[izd]])]])

    rng = np.random.default_rng(20 + n)
    x0 = np.concatenate([rng.uniform(-1.0, -0.5, n), rng.uniform(-0.2, 0.2, 1), rng.uniform(-0.05, 0.05, n + 1)])
    ts = np.linspace(0.0, 18.0, 37)
    sol = solve_ivp(rhs, (0, ts[-1]), np.concatenate([x0, [0.0]]), method="DOP853", rtol=1e-11, atol=1e-10,
                    t_eval=ts)
    assert sol.success, sol.message
    energy = np.array([sum(call(m, "energy", s[:-1], p_at(t))[k][0] for k in (0, 1)) for t, s in zip(ts, sol.y.T)])
    work = sol.y[-1]
    assert np.ptp(work) > 100.0, f"the heave should do work on the cable ({np.ptp(work):.3g} J)"
    err = np.max(np.abs(energy - energy[0] - work))
    assert err <= 1e-7 * np.ptp(work), f"energy change and tow-point work differ by {err:.3e} J of {np.ptp(work):.3g}"


# ------------------------------------------------------------------- 4. a sheared current and heave, in numpy
SEA = {"c0": 0.4, "c1": 0.006, "z0": -0.8, "z0dot": 0.6, "z0ddot": -0.9}


def sea_points(n, x, qdd, P, placement):
    """The cable's load points as tests/test_cable.py's, the tow point moving at w0 = (v0 - c0, z0dot) relative
    to the water at depth 0 and accelerating at (v0dot, z0ddot): [(link, xi, share, depth, velocity relative to
    the local water, acceleration)]; and the end of the cable (node n): its depth, velocity (relative to the
    water at depth 0) and acceleration."""
    q, qd = x[:n + 1], x[n + 1:]
    ell = P["L"] / n
    r = np.array([0.0, P["z0"]])
    v = np.array([P["v0"] - P["c0"], P["z0dot"]])
    a = np.array([P["v0dot"], P["z0ddot"]])
    out = []
    for k in range(n):
        Xk, Zk = Xv(q[k]), Zv(q[k])
        for xi, share in ([(1.0, ell)] if placement == "lumped" else [(g, ell / 2) for g in GAUSS]):
            rp = r + xi * ell * Zk
            vp = v + xi * ell * qd[k] * Xk - np.array([P["c1"] * rp[1], 0.0])  # the local water: c(z) - c0
            out.append((k, xi, share, vp, a + xi * ell * (qdd[k] * Xk - qd[k] ** 2 * Zk)))
        r, v, a = r + ell * Zk, v + ell * qd[k] * Xk, a + ell * (qdd[k] * Xk - qd[k] ** 2 * Zk)
    return out, (r, v, a)


def vehicle_net_force(n, x, u, qdd, P, end):
    """External minus inertial force on the vehicle (X0, Z0) [N]: main wing and body lift from the flow at
    O_{n+1}, the tail's at O_t, each relative to its local water; the rate of the linear impulse of M nu with
    nu relative to the water at depth 0 (tests/test_tension.py's, with the tow point's acceleration)."""
    r, v, a = end
    th, thd, thdd = x[n], x[2 * n + 1], qdd[n]
    Xb, Zb = Xv(th), Zv(th)
    r_v, v_v = r + P["L_v"] * Zb, v + P["L_v"] * thd * Xb
    a_v = a + P["L_v"] * (thdd * Xb - thd ** 2 * Zb)
    r_t, v_t = r_v - P["L_t"] * Xb, v_v + P["L_t"] * thd * Zb

    def local(rp, vp):
        return vp - np.array([P["c1"] * rp[1], 0.0])

    al_v, V2v, drag_v, lift_v = hydro(local(r_v, v_v), th)
    am = al_v + u[0] + P["CL_m2"]
    main = (P["CD_m1"] * am ** 2 + P["CD_m2"]) * V2v * drag_v + P["CL_m1"] * am * V2v * lift_v
    body = P["CL_v1"] * al_v * V2v * lift_v
    al_t, V2t, drag_t, lift_t = hydro(local(r_t, v_t), th)
    at = al_t + u[1]
    tail = (P["CD_t1"] * at ** 2 + P["CD_t2"]) * V2t * drag_t + P["CL_t1"] * at * V2t * lift_t
    weight = np.array([0.0, P["m_v"] * P["g"] - P["B_v"]])
    dP = vehicle_momentum_rate(P, v_v, a_v, thd, thdd, Xb, Zb)
    return main + body + tail + weight - dP


@pytest.mark.parametrize("cable", ALL_CABLES)
@pytest.mark.parametrize("n", [1, 3])
def test_newton_euler_balance_in_a_sheared_current_with_heave(n, cable):
    """At random states in a sheared current with a heaving, accelerating tow point: the generated qdd makes
    every link's moment about its upper pin vanish, and the tensions, the force on the ship and the force on
    the vehicle are those of the numpy balance (every hydrodynamic force from its local relative velocity)."""
    drag, placement = cable.split(",")
    m = model(n, cable)
    P = C2.replace(v0dot=0.3, **SEA)
    p = P.vector()
    rng = np.random.default_rng(300 + n)
    checked = 0
    while checked < 4:
        x = np.concatenate([rng.uniform(-1.3, -0.25, n), rng.uniform(-0.4, 0.4, 1),
                            rng.uniform(-0.05, 0.05, n), rng.uniform(-0.3, 0.3, 1)])
        u = rng.uniform(-0.5, 0.5, 2)
        if np.min(call(m, "flow", x, p)[0]) < 0.5:
            continue  # the angle of attack (atan) needs forward flow
        qdd = call(m, "ode", x, u, p)[0][n + 1:]
        T, F_tow, F_veh = call(m, "tension", x, u, p)
        pts, end = sea_points(n, x, qdd, P, placement)
        q, ell, mu = x[:n + 1], P["L"] / n, P["m_c"] + P["a_c"]
        net = [(k, xi, cable_force(k, share, v, q, P, drag) - mu * share * a) for k, xi, share, v, a in pts]
        on_vehicle = vehicle_net_force(n, x, u, qdd, P, end)
        S = [sum((f for kk, _, f in net if kk >= k), np.zeros(2)) + on_vehicle for k in range(n)]
        below = S[1:] + [on_vehicle]
        moments = [cross(ell * Zv(q[k]), below[k]) + sum(cross(xi * ell * Zv(q[k]), f) for kk, xi, f in net
                                                         if kk == k) for k in range(n)]
        scale = max(np.abs(S).max(), np.abs(T).max())
        for k in range(n):
            assert abs(moments[k]) <= 1e-8 * scale * P["L"], f"link {k + 1}: moment {moments[k]}: qdd disagrees"
            assert abs(T[k] - S[k] @ Zv(q[k])) <= 1e-8 * scale, f"link {k + 1}: T {T[k]} vs {S[k] @ Zv(q[k])}"
        assert np.abs(F_tow - S[0]).max() <= 1e-8 * scale, f"F_tow {F_tow} vs {S[0]}"
        assert np.abs(F_veh + on_vehicle).max() <= 1e-8 * scale, f"F_vehicle {F_veh} vs {-on_vehicle}"
        checked += 1


@pytest.mark.parametrize("n, cable", [(2, DEFAULT_CABLE), (2, CROSS)])
def test_jacobians_in_a_sheared_current_match_finite_differences(n, cable):
    """The shear makes the forces depend on the depth of their points: ode_jac and statics_jac carry it."""
    m = model(n, cable)
    p = C2.replace(**SEA).vector()
    rng = np.random.default_rng(5)
    x = np.concatenate([rng.uniform(-1.2, -0.4, n), [0.1], rng.uniform(-0.05, 0.05, n + 1)])
    u = np.array([0.05, -0.02])
    uniform = C2.replace(**{**SEA, "c1": 0.0}).vector()
    # statics: the balance at rest, a function of the angles only (the rates in x are ignored)
    for value, jac, cols in (("ode", "ode_jac", 2 * (n + 1)), ("statics", "statics_jac", n + 1)):
        J = np.array(m.f[jac](x, u, p)[0])[:, :cols]
        fd = []
        for k in range(cols):
            h = 1e-6 * max(1.0, abs(x[k]))
            e = np.zeros_like(x)
            e[k] = h
            fd.append((call(m, value, x + e, u, p)[0] - call(m, value, x - e, u, p)[0]) / (2 * h))
        Jfd = np.array(fd).T
        assert np.max(np.abs(J - Jfd)) <= 1e-6 * np.max(np.abs(Jfd)), f"{jac}: {np.max(np.abs(J - Jfd)):.2e}"
        # and the shear is in them: the Jacobian differs from the uniform current's
        J0 = np.array(m.f[jac](x, u, uniform)[0])[:, :cols]
        assert np.max(np.abs(J - J0)) > 1e-6 * np.max(np.abs(J)), f"{jac}: the shear changed nothing"


@pytest.mark.parametrize("cable", [DEFAULT_CABLE, CROSS])
def test_current_with_the_tow_lowers_the_tow_tension(cable):
    """Sanity: a current with the tow (c0 > 0), and one growing with the depth (c1 > 0), slow the flow past
    the cable and vehicle, so the equilibrium's tow-point tension falls; one against it (c1 < 0) raises it."""
    m = model(3, cable)

    def tow_tension(**sea):
        P = C2.replace(**sea)
        eq = find_equilibrium(P, 3, cable=cable, generate=True)
        assert eq.success, eq.message
        return np.linalg.norm(call(m, "tension", eq.x, eq.u, P.vector())[1])

    still = tow_tension()
    assert tow_tension(c0=0.5) < still
    assert tow_tension(c1=0.005) < still < tow_tension(c1=-0.005)


# ------------------------------------------------------------------- the output and its derivatives under heave
def test_output_transform_and_lie_derivatives_follow_the_heave():
    """y1 is the depth below the tow point's mean (z0 included): z = T(x) = (y, ydot) carries z0dot, Tinv undoes
    it, and phi = L_f^2 y + L_g L_f y is d/dt ydot along the motion, z0ddot included (central difference in t)."""
    m = model(1)
    P = C2.replace(c0=0.3, c1=0.004, z0=1.2, z0dot=-0.7, z0ddot=0.9)
    p = P.vector()
    rng = np.random.default_rng(8)
    iz, izd = params.INDEX["z0"], params.INDEX["z0dot"]
    for _ in range(5):
        x = np.array([rng.uniform(-1.3, -0.4), rng.uniform(-0.3, 0.3), rng.uniform(-0.2, 0.2), rng.uniform(-0.5, 0.5)])
        u = rng.uniform(-0.2, 0.2, 2)
        z = call(m, "T", x, p)[0]
        still = call(m, "T", x, C2.replace(c0=0.3, c1=0.004).vector())[0]
        assert z[0] - still[0] == pytest.approx(P["z0"], abs=1e-12)
        assert z[2] - still[2] == pytest.approx(P["z0dot"], abs=1e-12)
        assert np.allclose(call(m, "Tinv", z, p)[0], x, rtol=1e-10, atol=1e-10)
        h = 1e-5
        xdot = call(m, "ode", x, u, p)[0]
        ends = []
        for s in (1, -1):
            ps = p.copy()
            ps[iz] += s * h * P["z0dot"] + 0.5 * h * h * P["z0ddot"]
            ps[izd] += s * h * P["z0ddot"]
            ends.append(call(m, "T", x + s * h * xdot, ps)[0][2:])
        yddot = (ends[0] - ends[1]) / (2 * h)
        phi = call(m, "lie", x, u, p)[2]
        assert np.max(np.abs(phi - yddot)) <= 1e-5 * max(1.0, np.max(np.abs(phi))), (phi, yddot)
