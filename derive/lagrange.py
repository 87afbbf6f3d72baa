"""Symbolic derivation of the n-segment towed-cable + two-wing vehicle model (SymPy).

Runs at derive time only (``make derive``); the runtime never imports this module.

Model (see ../shared/spec/model.md)::

        towing point O0 ---> X0 (v0, towing direction)
          \\  x_1 < 0          |
           o node 1            v Z0 (gravity)
            \\
             o node n
             | L_v
           [==O_{n+1}==]--tail at L_t behind
                vehicle, attitude x_{n+1} (nose up +)

Generalised coordinates q = (x_1..x_n, x_{n+1}) [rad], state x = (q, qd) [rad, rad/s],
inputs u = (u1 main wing, u2 tail wing) [rad], parameters p (order of
tuvgen/data/parameters.toml, last two entries v0 [m/s] and v0dot [m/s^2]).

The derivation is Lagrange's equations with the towing speed v0(t) a function of time
(so its derivative appears through the chain rule as the symbol ``v0dot``), and the
hydrodynamic generalised forces by virtual work Q_k = sum_P (dr_P/dq_k) . F_P. It returns

    E(q) qdd + F(q, qd, v0, v0dot) = tau_bg(q) + tau_h(q, qd, u, v0)

with E kept separate from the right-hand side: E^-1 is never formed symbolically (the
generated code solves E qdd = rhs numerically), which is what keeps n = 20 tractable.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

ANGLE_OF_ATTACK_OPTIONS = ("atan", "atan2")


@dataclass
class TUVModel:
    """Symbolic pieces of the model of order n (all SymPy objects)."""

    n: int
    aoa: str
    q: list
    qd: list
    u: list
    p: list  # parameter symbols in parameter-vector order
    E: sp.Matrix  # (n+1)x(n+1) inertia matrix
    F: sp.Matrix  # (n+1) Coriolis / centripetal / towing-speed terms
    tau_bg: sp.Matrix  # (n+1) gravity and buoyancy
    tau_h: sp.Matrix  # (n+1) hydrodynamic generalised forces
    y: sp.Matrix  # (2) outputs: depth of O_{n+1} [m], attitude [rad]
    kinetic: sp.Expr  # kinetic energy relative to the water [J]
    potential: sp.Expr  # potential energy [J]
    vx: list = field(default_factory=list)  # local x-velocity of each force point (reversed flow check)

    @property
    def x(self):
        return list(self.q) + list(self.qd)


def _aoa(vz, vx, aoa):
    if aoa == "atan":
        return sp.atan(vz / vx)
    if aoa == "atan2":
        return sp.atan2(vz, vx)
    raise ValueError(f"unknown angle-of-attack option {aoa!r}: use one of {ANGLE_OF_ATTACK_OPTIONS}")


def derive(n: int, param_names: list[str], aoa: str = "atan") -> TUVModel:
    """Derive the equations of motion of the order-n model.

    Parameters
    ----------
    n : int >= 1, number of cable segments.
    param_names : names of the parameter vector p, in order (parameters.toml).
    aoa : "atan" (as printed in the dissertation) or "atan2" (correct under reversed flow).
    """
    if not isinstance(n, int) or isinstance(n, bool) or n < 1:
        raise ValueError(f"n must be an integer >= 1, got {n!r}")
    if aoa not in ANGLE_OF_ATTACK_OPTIONS:
        raise ValueError(f"unknown angle-of-attack option {aoa!r}: use one of {ANGLE_OF_ATTACK_OPTIONS}")
    P = {name: sp.Symbol(name, real=True) for name in param_names}
    L, Lv, Lt = P["L"], P["L_v"], P["L_t"]
    m_c, a_c, B_c = P["m_c"], P["a_c"], P["B_c"]
    m_v, J_v_, x_g, z_g, x_b, B_v = (P[k] for k in ("m_v", "J_v", "x_g", "z_g", "x_b", "B_v"))
    g, v0, v0dot = P["g"], P["v0"], P["v0dot"]
    N = n + 1
    q = [sp.Symbol(f"x{i + 1}", real=True) for i in range(N)]
    qd = [sp.Symbol(f"xd{i + 1}", real=True) for i in range(N)]
    qdd = [sp.Symbol(f"xdd{i + 1}", real=True) for i in range(N)]
    u = [sp.Symbol("u1", real=True), sp.Symbol("u2", real=True)]
    ell = L / n
    m_node = (m_c + a_c) * ell

    def Xv(a):
        return sp.Matrix([sp.cos(a), -sp.sin(a)])

    def Zv(a):
        return sp.Matrix([sp.sin(a), sp.cos(a)])

    def vel(r):
        """Velocity relative to water of a point r(q): v0 e_X + dr/dt."""
        return sp.Matrix([v0, 0]) + r.jacobian(q) * sp.Matrix(qd)

    # --- positions (inertial X0 Z0 coordinates, Z down) ---
    nodes = []
    r = sp.zeros(2, 1)
    for i in range(n):
        r = r + ell * Zv(q[i])
        nodes.append(r)
    th = q[n]
    Xb, Zb = Xv(th), Zv(th)
    r_v = nodes[-1] + Lv * Zb  # vehicle centre O_{n+1}
    r_t = r_v - Lt * Xb  # tail-wing centre
    r_cm = r_v + P["CM"] * Xb  # point of action of the body lift
    r_G = r_v + x_g * Xb + z_g * Zb
    r_B = r_v + x_b * Xb

    # --- kinetic energy relative to water ---
    # Velocities relative to water are linear in (qd, v0):  v_P = v0 e_X + J_P(q) qd.
    J_nodes = [rk.jacobian(q) for rk in nodes]
    v_nodes = [sp.Matrix([v0, 0]) + Jk * sp.Matrix(qd) for Jk in J_nodes]
    T_cable = sum((sp.Rational(1, 2) * m_node * (vk.T * vk)[0, 0] for vk in v_nodes), sp.S.Zero)
    J_v = r_v.jacobian(q)
    v_v = sp.Matrix([v0, 0]) + J_v * sp.Matrix(qd)
    # body-axis velocities nu = (u, w, q) = A(q) qd + v0 d(q)
    nu = sp.Matrix([(v_v.T * Xb)[0, 0], (v_v.T * Zb)[0, 0], qd[n]])
    M = sp.Matrix([
        [m_v + P["a_v11"], 0, m_v * z_g + P["a_v13"]],
        [0, m_v + P["a_v22"], -m_v * x_g + P["a_v23"]],
        [m_v * z_g + P["a_v13"], -m_v * x_g + P["a_v23"], J_v_ + P["a_v33"]],
    ])
    T_vehicle = sp.Rational(1, 2) * (nu.T * M * nu)[0, 0]
    T = T_cable + T_vehicle

    # --- potential energy (height = -Z) ---
    V = sum(((m_c * g - B_c) * ell * (-rk[1]) for rk in nodes), sp.S.Zero)
    V = V + m_v * g * (-r_G[1]) - B_v * (-r_B[1])

    # --- Lagrange's equations with v0 = v0(t) ---
    # d/dt f(q, qd, v0) = sum_i df/dq_i qd_i + sum_i df/dqd_i qdd_i + df/dv0 v0dot. We split
    # d/dt(dT/dqd) - dT/dq = E qdd + F and build E and F directly, never expanding T (the
    # literal expansion is the expression swell that makes n = 20 intractable):
    #  * cable nodes (point masses): d/dt(dT/dqd) - dT/dq = sum_k m J_k^T a_k exactly, because
    #    dJ_k[:, j]/dq_i = d2 r_k/dq_i dq_j is symmetric; a_k = J_k qdd + a0_k.
    #  * vehicle (body-axis M with added mass, so the Munk moment appears): literal Lagrange on
    #    T_v = 1/2 nu^T M nu with nu = A qd + v0 d:
    #    dT_v/dqd = A^T M nu, d/dt(.) - dT_v/dq with nu_dot = A qdd + nu0_dot.
    def ddt0(expr):
        """Time derivative with qdd = 0 (the qdd part is collected in E)."""
        return sum((sp.diff(expr, q[i]) * qd[i] for i in range(N)), sp.S.Zero) + sp.diff(expr, v0) * v0dot

    E = sp.zeros(N, N)
    F = sp.zeros(N, 1)
    for Jk, vk in zip(J_nodes, v_nodes):
        a0 = vk.applyfunc(ddt0)
        E += m_node * (Jk.T * Jk)
        F += m_node * (Jk.T * a0)
    A_nu = nu.jacobian(qd)  # 3 x N, a function of q only
    E += A_nu.T * M * A_nu
    Mnu = M * nu
    nu_dot0 = nu.applyfunc(ddt0)
    A_dot = A_nu.applyfunc(ddt0)
    dnu_dq = nu.jacobian(q)
    F += A_dot.T * Mnu + A_nu.T * (M * nu_dot0) - dnu_dq.T * Mnu
    tau_bg = sp.Matrix([-sp.diff(V, q[k]) for k in range(N)])

    # --- hydrodynamic forces by virtual work ---
    def force_dirs(vloc_x, vloc_z, Xf, Zf):
        a = _aoa(vloc_z, vloc_x, aoa)
        drag_dir = -(sp.cos(a) * Xf + sp.sin(a) * Zf)
        lift_dir = sp.sin(a) * Xf - sp.cos(a) * Zf
        return a, drag_dir, lift_dir, vloc_x ** 2 + vloc_z ** 2

    tau_h = sp.zeros(N, 1)
    vx_list = []

    def add_force(r_point, Fvec):
        J = r_point.jacobian(q)
        for k in range(N):
            tau_h[k] += (J[:, k].T * Fvec)[0, 0]

    for i in range(n):
        Xi, Zi = Xv(q[i]), Zv(q[i])
        vx_i = (v_nodes[i].T * Xi)[0, 0]
        vz_i = (v_nodes[i].T * Zi)[0, 0]
        vx_list.append(vx_i)
        a, dd, _, v2 = force_dirs(vx_i, vz_i, Xi, Zi)
        h_c = ell * (P["CD_c1"] * a ** 2 + P["CD_c2"]) * v2
        add_force(nodes[i], h_c * dd)
    # vehicle (main wing and body lift use the velocity of O_{n+1})
    vx_v, vz_v = nu[0], nu[1]
    vx_list.append(vx_v)
    a_v, dd_v, ll_v, v2_v = force_dirs(vx_v, vz_v, Xb, Zb)
    am = a_v + u[0] + P["CL_m2"]
    h_mD = (P["CD_m1"] * am ** 2 + P["CD_m2"]) * v2_v
    h_mL = P["CL_m1"] * am * v2_v
    h_vL = P["CL_v1"] * a_v * v2_v
    add_force(r_v, h_mD * dd_v + h_mL * ll_v)
    add_force(r_cm, h_vL * ll_v)
    # tail wing
    v_t = vel(r_t)
    vx_t = (v_t.T * Xb)[0, 0]
    vz_t = (v_t.T * Zb)[0, 0]
    vx_list.append(vx_t)
    a_t, dd_t, ll_t, v2_t = force_dirs(vx_t, vz_t, Xb, Zb)
    at = a_t + u[1]
    h_tD = (P["CD_t1"] * at ** 2 + P["CD_t2"]) * v2_t
    h_tL = P["CL_t1"] * at * v2_t
    add_force(r_t, h_tD * dd_t + h_tL * ll_t)

    y = sp.Matrix([r_v[1], q[n]])
    return TUVModel(n=n, aoa=aoa, q=q, qd=qd, u=u, p=[P[k] for k in param_names],
                    E=E, F=F, tau_bg=tau_bg, tau_h=tau_h, y=y, kinetic=T, potential=V, vx=vx_list)
