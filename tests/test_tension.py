"""The generated `tension` function (link tensions T, tow-point force F_tow, hinge force F_vehicle)
against force balances computed here, in numpy, from the model's force laws (not from generated code):

* at the C2 equilibrium, the static balance of everything below the towing point and below each link;
* at random dynamic states, the Newton-Euler balance of everything below each link, with the
  generated accelerations qdd (cable nodes: (m_c + a_c) L/n times their acceleration; vehicle: the
  rate of its linear impulse R_b (M nu)_{u,w}, M with the added mass).
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np
import pytest

from tuvgen.model import load_model
from tuvgen.model.equilibrium import find_equilibrium
from tuvgen.model.params import case

C2 = case("C2")


def Xv(a):
    return np.array([np.cos(a), -np.sin(a)])


def Zv(a):
    return np.array([np.sin(a), np.cos(a)])


def hydro(v, a_frame):
    """Angle of attack (atan, as derived), V^2, unit drag and lift directions of a body whose frame
    is rotated by a_frame, for a velocity v relative to water (X0, Z0)."""
    Xf, Zf = Xv(a_frame), Zv(a_frame)
    vx, vz = v @ Xf, v @ Zf
    alpha = np.arctan(vz / vx)
    drag = -(np.cos(alpha) * Xf + np.sin(alpha) * Zf)
    lift = np.sin(alpha) * Xf - np.cos(alpha) * Zf
    return alpha, vx * vx + vz * vz, drag, lift


def kinematics(n, x, P):
    """Velocities relative to water of the nodes, the vehicle centre and the tail-wing centre."""
    q, qd = x[:n + 1], x[n + 1:]
    ell, v0 = P["L"] / n, P["v0"]
    v = np.array([v0, 0.0])
    v_nodes = []
    for i in range(n):
        v = v + ell * qd[i] * Xv(q[i])
        v_nodes.append(v)
    th, thd = q[n], qd[n]
    v_v = v + P["L_v"] * thd * Xv(th)
    v_t = v_v + P["L_t"] * thd * Zv(th)
    return v_nodes, v_v, v_t


def external_forces(n, x, u, P):
    """External forces (X0, Z0) [N]: on each cable node (drag, weight - buoyancy) and the sum on the
    vehicle (main wing, body lift, tail wing, weight, buoyancy)."""
    q = x[:n + 1]
    ell, th = P["L"] / n, q[n]
    v_nodes, v_v, v_t = kinematics(n, x, P)
    nodes = []
    for i in range(n):
        al, V2, drag, _ = hydro(v_nodes[i], q[i])
        h_c = ell * (P["CD_c1"] * al ** 2 + P["CD_c2"]) * V2
        nodes.append(h_c * drag + np.array([0.0, (P["m_c"] * P["g"] - P["B_c"]) * ell]))
    al_v, V2v, drag_v, lift_v = hydro(v_v, th)
    am = al_v + u[0] + P["CL_m2"]
    main = (P["CD_m1"] * am ** 2 + P["CD_m2"]) * V2v * drag_v + P["CL_m1"] * am * V2v * lift_v
    body = P["CL_v1"] * al_v * V2v * lift_v
    al_t, V2t, drag_t, lift_t = hydro(v_t, th)
    at = al_t + u[1]
    tail = (P["CD_t1"] * at ** 2 + P["CD_t2"]) * V2t * drag_t + P["CL_t1"] * at * V2t * lift_t
    weight = np.array([0.0, P["m_v"] * P["g"] - P["B_v"]])
    return np.array(nodes), main + body + tail + weight



def vehicle_momentum_rate(P, v_v, a_v, thd, thdd, Xb, Zb):
    """d/dt of the vehicle's linear momentum (rigid body + added mass) in earth axes [N], from the body-axis
    velocity nu = (v.X_b, v.Z_b, theta_dot) and its rate in the rotating frame: Newton-Euler in numpy, an
    independent restatement of the Lagrangian T_v = 1/2 nu^T M nu."""
    nu = np.array([v_v @ Xb, v_v @ Zb, thd])
    nu_dot = np.array([a_v @ Xb - thd * (v_v @ Zb), a_v @ Zb + thd * (v_v @ Xb), thdd])
    mv, xg, zg = P["m_v"], P["x_g"], P["z_g"]
    M = np.array([[mv + P["a_v11"], 0.0, mv * zg + P["a_v13"]],
                  [0.0, mv + P["a_v22"], -mv * xg + P["a_v23"]],
                  [mv * zg + P["a_v13"], -mv * xg + P["a_v23"], P["J_v"] + P["a_v33"]]])
    pm, pm_dot = M @ nu, M @ nu_dot
    return pm_dot[0] * Xb + pm_dot[1] * Zb + thd * (pm[1] * Xb - pm[0] * Zb)

def inertial_forces(n, x, qdd, P, v0dot):
    """m a of each cable node and dP/dt of the vehicle's linear impulse (X0, Z0) [N]."""
    q, qd = x[:n + 1], x[n + 1:]
    ell, th, thd, thdd = P["L"] / n, q[n], qd[n], qdd[n]
    m_node = (P["m_c"] + P["a_c"]) * ell
    a = np.array([v0dot, 0.0])
    nodes = []
    for i in range(n):
        a = a + ell * (qdd[i] * Xv(q[i]) - qd[i] ** 2 * Zv(q[i]))
        nodes.append(m_node * a)
    Xb, Zb = Xv(th), Zv(th)
    a_v = a + P["L_v"] * (thdd * Xb - thd ** 2 * Zb)
    _, v_v, _ = kinematics(n, x, P)
    dP = vehicle_momentum_rate(P, v_v, a_v, thd, thdd, Xb, Zb)
    return np.array(nodes), dP


def generated(n, x, u, p):
    T, F_tow, F_veh = load_model(n).f["tension"](x, u, p)
    return np.array(T).ravel(), np.array(F_tow).ravel(), np.array(F_veh).ravel()


@lru_cache(maxsize=None)
def equilibrium(n):
    eq = find_equilibrium(C2, n)
    assert eq.success, eq.message
    return eq


@pytest.mark.parametrize("n", [1, 2, 5])
def test_static_balance_at_equilibrium(n):
    eq = equilibrium(n)
    x, u = eq.x, eq.u
    T, F_tow, F_veh = generated(n, x, u, C2.vector())
    nodes, vehicle = external_forces(n, x, u, C2)
    total = nodes.sum(axis=0) + vehicle
    scale = np.linalg.norm(total)
    assert np.linalg.norm(F_tow - total) <= 1e-9 * scale, f"n={n}: F_tow {F_tow} vs sum of forces {total}"
    assert np.linalg.norm(F_veh + vehicle) <= 1e-9 * scale, f"n={n}: F_vehicle {F_veh} vs -{vehicle}"
    for k in range(n):
        below = nodes[k:].sum(axis=0) + vehicle  # everything below link k+1
        Zk = Zv(x[k])
        perp = below @ Xv(x[k])
        assert abs(perp) <= 1e-9 * np.linalg.norm(below), f"n={n} link {k + 1}: force not along the link ({perp} N)"
        assert abs(T[k] - np.linalg.norm(below)) <= 1e-9 * scale, \
            f"n={n} link {k + 1}: T {T[k]} N vs |sum of forces below| {np.linalg.norm(below)} N"
        assert abs(T[k] - below @ Zk) <= 1e-9 * scale


def random_state(n, rng, p, m):
    """A dynamic state with forward flow at every force point (atan needs v_x > 0)."""
    while True:
        x = np.concatenate([rng.uniform(-1.3, -0.25, n), rng.uniform(-0.4, 0.4, 1),
                            rng.uniform(-0.05, 0.05, n), rng.uniform(-0.3, 0.3, 1)])
        if np.min(np.array(m.f["flow"](x, p))) > 0.5:
            return x, rng.uniform(-0.5, 0.5, 2)


@pytest.mark.parametrize("n", [1, 2, 3, 5])
def test_dynamic_newton_euler_balance(n):
    """Below link k, sum of (external force - inertial force) = T_k Z_k (massless link: its pull on
    node k is along it); the component along X_k vanishing checks the generated qdd and this
    module's force model against each other, the component along Z_k is the tension."""
    m = load_model(n)
    rng = np.random.default_rng(40 + n)
    for _ in range(10):
        v0dot = rng.uniform(-0.5, 0.5)
        p = C2.replace(v0dot=v0dot).vector()
        x, u = random_state(n, rng, p, m)
        qdd = m.ode(x, u, p)[n + 1:]
        T, F_tow, F_veh = generated(n, x, u, p)
        nodes, vehicle = external_forces(n, x, u, C2)
        inert_nodes, dP = inertial_forces(n, x, qdd, C2, v0dot)
        net = nodes - inert_nodes
        S = [net[k:].sum(axis=0) + vehicle - dP for k in range(n)]
        scale = max(np.abs(S).max(), np.abs(T).max())
        for k in range(n):
            assert abs(S[k] @ Xv(x[k])) <= 1e-8 * scale, f"n={n} link {k + 1}: Newton-Euler and qdd disagree"
            assert abs(T[k] - S[k] @ Zv(x[k])) <= 1e-8 * scale, \
                f"n={n} link {k + 1}: T {T[k]:.6f} N vs Newton-Euler {S[k] @ Zv(x[k]):.6f} N"
        assert np.abs(F_tow - S[0]).max() <= 1e-8 * scale, f"n={n}: F_tow {F_tow} vs {S[0]}"
        assert np.abs(F_veh - (dP - vehicle)).max() <= 1e-8 * scale, f"n={n}: F_vehicle {F_veh} vs {dP - vehicle}"


@pytest.mark.parametrize("n", [1, 2, 3, 5])
def test_tension_positive_at_equilibrium(n):
    eq = equilibrium(n)
    T, F_tow, _ = generated(n, eq.x, eq.u, C2.vector())
    msg = (f"C2, n={n}: tow-point tension |F_tow| = {np.linalg.norm(F_tow) / 1e3:.4f} kN, "
           f"links T = {np.round(T / 1e3, 4).tolist()} kN")
    assert np.all(T > 0), msg
    assert abs(np.linalg.norm(F_tow) - T[0]) <= 1e-12 * T[0], msg
    # tension falls down the cable (each node adds weight and drag below the link above it)
    assert np.all(np.diff(T) < 0), msg
    print(msg)
