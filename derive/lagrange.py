"""Symbolic derivation of the n-segment towed-cable + two-wing vehicle model (SymPy).

Runs at derive time only (``make derive``); the runtime never imports this module.

Model (see README.md, Model notes)::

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

Forces at work (the one definition of each is below: ``_points``, ``_potential``,
``_hydrodynamic_forces``), in X0 Z0 components, velocities v relative to the water
(v0 e_X + dr/dt), each resolved in the local frame (X_f, Z_f) of its body (cable node i: link i,
X_i = (cos x_i, -sin x_i), Z_i = (sin x_i, cos x_i); vehicle: X_b, Z_b of x_{n+1}), angle of attack
alpha = atan(v_z / v_x) (or atan2), V^2 = v_x^2 + v_z^2, unit drag direction
-(cos alpha X_f + sin alpha Z_f), unit lift direction sin alpha X_f - cos alpha Z_f:

  cable node i (at the lower end of link i): drag L/n (CD_c1 alpha_i^2 + CD_c2) V_i^2,
      weight minus buoyancy (m_c g - B_c) L/n (down), inertia (m_c + a_c) L/n;
  main wing at O_{n+1}: drag (CD_m1 a_m^2 + CD_m2) V_v^2, lift CL_m1 a_m V_v^2, a_m = alpha_v + u1 + CL_m2;
  body lift at CM ahead of O_{n+1} along X_b: CL_v1 alpha_v V_v^2 (velocity of O_{n+1});
  tail wing at L_t behind O_{n+1}: drag (CD_t1 a_t^2 + CD_t2) V_t^2, lift CL_t1 a_t V_t^2, a_t = alpha_t + u2;
  vehicle weight m_v g at G = O_{n+1} + x_g X_b + z_g Z_b, buoyancy B_v (up) at O_{n+1} + x_b X_b;
  vehicle inertia: T_v = 1/2 nu^T M nu with the added-mass matrix M, nu = (v.X_b, v.Z_b, xd_{n+1}).

Constraint forces (``tension``, ``F_tow``, ``F_vehicle``) by Lagrange multipliers: see
``_constraint_forces``.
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
    qdd: list = field(default_factory=list)  # acceleration symbols (the constraint forces are linear in them)
    tension: sp.Matrix = None  # (n) tension of each link [N], linear in qdd (> 0: the link pulls)
    F_tow: sp.Matrix = None  # (2) force of the cable on the ship at the towing point (X0, Z0) [N]
    F_vehicle: sp.Matrix = None  # (2) force of node n on the vehicle at the hinge (X0, Z0) [N]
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


def _Xv(a):
    """Unit X axis of a frame rotated by a (nose up / towards the towing direction)."""
    return sp.Matrix([sp.cos(a), -sp.sin(a)])


def _Zv(a):
    return sp.Matrix([sp.sin(a), sp.cos(a)])


def _points(q, lengths, hinge, P):
    """Positions (X0, Z0 coordinates, Z down, origin at the towing point) of every point of the model.

    lengths : the n link lengths (L/n in the model; symbols for the constraint forces);
    hinge : offset (2x1) of the vehicle's hinge from node n (zero in the model; symbols likewise).
    Returns {name: 2x1 Matrix}: node1..node{n}, O_v (vehicle centre O_{n+1}), O_t (tail-wing
    centre), CM (point of action of the body lift), G (centre of gravity), B (centre of buoyancy).
    """
    n = len(lengths)
    pts = {}
    r = sp.zeros(2, 1)
    for i in range(n):
        r = r + lengths[i] * _Zv(q[i])
        pts[f"node{i + 1}"] = r
    th = q[n]
    Xb, Zb = _Xv(th), _Zv(th)
    r_v = r + hinge + P["L_v"] * Zb
    pts["O_v"] = r_v
    pts["O_t"] = r_v - P["L_t"] * Xb
    pts["CM"] = r_v + P["CM"] * Xb
    pts["G"] = r_v + P["x_g"] * Xb + P["z_g"] * Zb
    pts["B"] = r_v + P["x_b"] * Xb
    return pts


def _potential(pts, n, P):
    """Potential energy of gravity and buoyancy (height = -Z); node weights fixed at (m_c g - B_c) L/n."""
    w_node = (P["m_c"] * P["g"] - P["B_c"]) * (P["L"] / n)
    V = sum((w_node * (-pts[f"node{i + 1}"][1]) for i in range(n)), sp.S.Zero)
    return V + P["m_v"] * P["g"] * (-pts["G"][1]) - P["B_v"] * (-pts["B"][1])


def _hydrodynamic_forces(q, v_nodes, nu, v_t, u, P, n, aoa):
    """Every hydrodynamic force of the model, as [(point name, 2x1 force in X0 Z0)], and the
    local x-velocities of the force points [node1..node{n}, vehicle, tail] (reversed-flow check).

    v_nodes : velocities relative to water of the nodes (X0 Z0); nu : body-axis velocity of the
    vehicle (u, w, q); v_t : velocity relative to water of the tail-wing centre (X0 Z0).
    """
    ell = P["L"] / n

    def force_dirs(vloc_x, vloc_z, Xf, Zf):
        a = _aoa(vloc_z, vloc_x, aoa)
        drag_dir = -(sp.cos(a) * Xf + sp.sin(a) * Zf)
        lift_dir = sp.sin(a) * Xf - sp.cos(a) * Zf
        return a, drag_dir, lift_dir, vloc_x ** 2 + vloc_z ** 2

    forces = []
    vx_list = []
    for i in range(n):
        Xi, Zi = _Xv(q[i]), _Zv(q[i])
        vx_i = (v_nodes[i].T * Xi)[0, 0]
        vz_i = (v_nodes[i].T * Zi)[0, 0]
        vx_list.append(vx_i)
        a, dd, _, v2 = force_dirs(vx_i, vz_i, Xi, Zi)
        h_c = ell * (P["CD_c1"] * a ** 2 + P["CD_c2"]) * v2
        forces.append((f"node{i + 1}", h_c * dd))
    # vehicle (main wing and body lift use the velocity of O_{n+1})
    th = q[n]
    Xb, Zb = _Xv(th), _Zv(th)
    vx_v, vz_v = nu[0], nu[1]
    vx_list.append(vx_v)
    a_v, dd_v, ll_v, v2_v = force_dirs(vx_v, vz_v, Xb, Zb)
    am = a_v + u[0] + P["CL_m2"]
    h_mD = (P["CD_m1"] * am ** 2 + P["CD_m2"]) * v2_v
    h_mL = P["CL_m1"] * am * v2_v
    h_vL = P["CL_v1"] * a_v * v2_v
    forces.append(("O_v", h_mD * dd_v + h_mL * ll_v))
    forces.append(("CM", h_vL * ll_v))
    # tail wing
    vx_t = (v_t.T * Xb)[0, 0]
    vz_t = (v_t.T * Zb)[0, 0]
    vx_list.append(vx_t)
    a_t, dd_t, ll_t, v2_t = force_dirs(vx_t, vz_t, Xb, Zb)
    at = a_t + u[1]
    h_tD = (P["CD_t1"] * at ** 2 + P["CD_t2"]) * v2_t
    h_tL = P["CL_t1"] * at * v2_t
    forces.append(("O_t", h_tD * dd_t + h_tL * ll_t))
    return forces, vx_list


def _body_velocity(v_v, th, thd):
    """nu = (v.X_b, v.Z_b, xd_{n+1}): body-axis velocity of the vehicle from v of O_{n+1} (X0 Z0)."""
    return sp.Matrix([(v_v.T * _Xv(th))[0, 0], (v_v.T * _Zv(th))[0, 0], thd])


def _mass_matrix(P):
    """Vehicle rigid-body plus added-mass matrix in body axes (u, w, q), about O_{n+1}."""
    m_v, x_g, z_g = P["m_v"], P["x_g"], P["z_g"]
    return sp.Matrix([
        [m_v + P["a_v11"], 0, m_v * z_g + P["a_v13"]],
        [0, m_v + P["a_v22"], -m_v * x_g + P["a_v23"]],
        [m_v * z_g + P["a_v13"], -m_v * x_g + P["a_v23"], P["J_v"] + P["a_v33"]],
    ])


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
    L = P["L"]
    m_c, a_c = P["m_c"], P["a_c"]
    v0, v0dot = P["v0"], P["v0dot"]
    N = n + 1
    q = [sp.Symbol(f"x{i + 1}", real=True) for i in range(N)]
    qd = [sp.Symbol(f"xd{i + 1}", real=True) for i in range(N)]
    qdd = [sp.Symbol(f"xdd{i + 1}", real=True) for i in range(N)]
    u = [sp.Symbol("u1", real=True), sp.Symbol("u2", real=True)]
    ell = L / n
    m_node = (m_c + a_c) * ell
    e_X = sp.Matrix([v0, 0])

    # --- positions (inertial X0 Z0 coordinates, Z down): rigid links of length L/n, vehicle pinned ---
    pts = _points(q, [ell] * n, sp.zeros(2, 1), P)
    nodes = [pts[f"node{i + 1}"] for i in range(n)]
    th = q[n]
    r_v = pts["O_v"]

    # --- kinetic energy relative to water ---
    # Velocities relative to water are linear in (qd, v0):  v_P = v0 e_X + J_P(q) qd.
    J_nodes = [rk.jacobian(q) for rk in nodes]
    v_nodes = [e_X + Jk * sp.Matrix(qd) for Jk in J_nodes]
    T_cable = sum((sp.Rational(1, 2) * m_node * (vk.T * vk)[0, 0] for vk in v_nodes), sp.S.Zero)
    J_v = r_v.jacobian(q)
    v_v = e_X + J_v * sp.Matrix(qd)
    # body-axis velocities nu = (u, w, q) = A(q) qd + v0 d(q)
    nu = _body_velocity(v_v, th, qd[n])
    M = _mass_matrix(P)
    T_vehicle = sp.Rational(1, 2) * (nu.T * M * nu)[0, 0]
    T = T_cable + T_vehicle

    # --- potential energy (height = -Z) ---
    V = _potential(pts, n, P)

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
    a0_nodes = []
    for Jk, vk in zip(J_nodes, v_nodes):
        a0 = vk.applyfunc(ddt0)
        a0_nodes.append(a0)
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
    v_t = e_X + pts["O_t"].jacobian(q) * sp.Matrix(qd)
    forces, vx_list = _hydrodynamic_forces(q, v_nodes, nu, v_t, u, P, n, aoa)
    tau_h = sp.zeros(N, 1)
    for name, Fvec in forces:
        tau_h += pts[name].jacobian(q).T * Fvec

    # --- constraint forces (link tensions, hinge force) ---
    lam = _constraint_forces(
        q, qd, qdd, P, n, forces=forces, J_nodes=J_nodes, a0_nodes=a0_nodes, nu=nu, A_nu=A_nu,
        nu_dot0=nu_dot0, M=M, ddt0=ddt0)
    tension = -lam[:n, 0]
    F_vehicle = lam[n:, 0]
    F_tow = tension[0] * _Zv(q[0])

    y = sp.Matrix([r_v[1], q[n]])
    return TUVModel(n=n, aoa=aoa, q=q, qd=qd, u=u, p=[P[k] for k in param_names],
                    E=E, F=F, tau_bg=tau_bg, tau_h=tau_h, y=y, kinetic=T, potential=V,
                    qdd=qdd, tension=tension, F_tow=F_tow, F_vehicle=F_vehicle, vx=vx_list)


def _constraint_forces(q, qd, qdd, P, n, *, forces, J_nodes, a0_nodes, nu, A_nu, nu_dot0, M, ddt0):
    """Constraint forces of the rigid links and of the vehicle's hinge, by Lagrange multipliers.

    Method. The generalised coordinates are augmented by c = (l_1..l_n, s_X, s_Z): the length
    l_k of each link (node k = sum_{j<=k} l_j Z_j) and the offset s (X0 Z0) of the vehicle's hinge
    from node n; the model is the constraint c = c0 = (L/n, ..., L/n, 0, 0). Everything else is the
    Lagrangian above: the same points (``_points``), node masses fixed at (m_c + a_c) L/n and node
    weights at (m_c g - B_c) L/n (lumped masses do not move with l_k), the same potential and the
    same hydrodynamic forces, whose virtual work in c is Q_c = sum_P (dr_P/dc)^T F_P. Lagrange's
    equation in each c_k with its multiplier lambda_k,

        d/dt(dT/dcd_k) - dT/dc_k + dV/dc_k - Q_{c_k} = lambda_k,

    is evaluated on the constrained motion (c = c0, cd = cdd = 0) with the model's qdd, so the
    forces hold in any dynamic state, not only at equilibrium. lambda_k is the generalised
    constraint force: under d l_k everything below link k translates by Z_k d l_k and only the
    link's pull -T_k Z_k on node k works, so lambda_{l_k} = -T_k (T_k > 0: the link is in tension);
    under d s only the vehicle moves, so lambda_s = the force that node n exerts on the vehicle.

    Kinetic terms: cable nodes (point masses) give sum_i m (dr_i/dc)^T a_i, a_i = J_i qdd + a0_i
    (as in E, F); the vehicle, literal Lagrange on T_v = 1/2 nu^T M nu with nu(q, qd, c, cd, v0):
    A_c^T M nu_dot + (d/dt A_c)^T M nu - (dnu/dc)^T M nu, A_c = dnu/dcd, which carries the added
    mass consistently (a Newton-Euler balance would need the vehicle's impulse, not m a).
    Returns lambda (n + 2) as a SymPy matrix, linear in the symbols qdd.
    """
    ell = P["L"] / n
    m_node = (P["m_c"] + P["a_c"]) * ell
    lsym = [sp.Symbol(f"l{k + 1}", real=True) for k in range(n)]
    ssym = [sp.Symbol("s_X", real=True), sp.Symbol("s_Z", real=True)]
    c = lsym + ssym
    cd = [sp.Symbol(f"ld{k + 1}", real=True) for k in range(n)] + [sp.Symbol("sd_X", real=True),
                                                                    sp.Symbol("sd_Z", real=True)]
    on_model = {**{lk: ell for lk in lsym}, **{sk: 0 for sk in ssym}, **{ck: 0 for ck in cd}}
    pts_c = _points(q, lsym, sp.Matrix(ssym), P)
    # virtual displacements dr_P/dc on the model (functions of q only: the points are linear in c)
    Jc = {name: r.jacobian(c).xreplace(on_model) for name, r in pts_c.items()}
    qdd_v = sp.Matrix(qdd)

    lam = sp.zeros(n + 2, 1)
    # cable nodes: sum_i m (dr_i/dc)^T a_i
    for i in range(n):
        a_i = J_nodes[i] * qdd_v + a0_nodes[i]
        lam += m_node * (Jc[f"node{i + 1}"].T * a_i)
    # vehicle: literal Lagrange on T_v = 1/2 nu^T M nu in the augmented coordinates
    r_v = pts_c["O_v"]
    v_v = sp.Matrix([P["v0"], 0]) + r_v.jacobian(q) * sp.Matrix(qd) + r_v.jacobian(c) * sp.Matrix(cd)
    nu_c = _body_velocity(v_v, q[n], qd[n])
    A_c = nu_c.jacobian(cd).xreplace(on_model)  # 3 x (n+2), a function of q only
    dnu_dc = nu_c.jacobian(c).xreplace(on_model)
    Mnu = M * nu
    nu_dot = A_nu * qdd_v + nu_dot0
    lam += A_c.T * (M * nu_dot) + A_c.applyfunc(ddt0).T * Mnu - dnu_dc.T * Mnu
    # gravity and buoyancy: + dV/dc
    V_c = _potential(pts_c, n, P)
    lam += sp.Matrix([sp.diff(V_c, ck) for ck in c]).xreplace(on_model)
    # hydrodynamic forces: - Q_c
    for name, Fvec in forces:
        lam -= Jc[name].T * Fvec
    return lam
