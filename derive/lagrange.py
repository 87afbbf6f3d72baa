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
tuvgen/data/parameters.toml; its runtime entries, fed at run time without re-derivation: the towing
speed v0 [m/s] and v0dot [m/s^2], then the sea: current c0 [m/s], shear c1 [1/s], tow-point heave
z0 [m], z0dot [m/s], z0ddot [m/s^2]).

Sea (issue 15). Earth frame X0 Z0 (Z down, depth z = 0 the tow point's mean depth). The water flows along
X0, the towing direction, at c(z) = c0 + c1 z (a current with the tow makes the flow past the cable slower);
the tow point moves at v0 e_X + z0dot e_Z (v0 > 0 forward, z0 the heave, down positive), so a point P at
r_P from the tow point is at depth z_P = z0 + r_P.e_Z and its velocity relative to the water is

    v_P = (v0 - c(z_P)) e_X + z0dot e_Z + dr_P/dt.

This is the velocity of every hydrodynamic force (cable load points, main wing, body lift, tail wing) under
either drag law and placement; through z_P a sheared current makes the forces depend on q. The inertia
(rigid body and added mass) is written in the frame W0 of the water at depth 0, moving at c0 e_X (inertial
while c0 is steady: the current is taken steady, c0dot = 0), where the tow point moves at
w0 = (v0 - c0) e_X + z0dot e_Z with acceleration (v0dot, z0ddot); the kinetic energy is relative to W0.
So a uniform current c0 with towing speed v0 is still water at v0 - c0 exactly (Galilean invariance), and in
a steady shear flow (whose fluid acceleration vanishes) the cable's added mass acts on its acceleration as
Morison's form has it; the vehicle's added-mass (Munk) terms see the flow relative to W0, not the local
(v0 - c(z_v)) (option added-mass=local, below): a relative error c1 z_v / (v0 - c0) in their velocity, whose
effect on the pitch dynamics is larger (C2, c1 = 0.01 1/s: the open-loop pitch pole 4.49 against 2.99 1/s). A time-varying current is taken
quasi-steadily (no Froude-Krylov or added-mass force of an accelerating flow).

The derivation is Lagrange's equations with the tow point's motion (v0(t), z0(t)) a function of time
(so the derivatives appear through the chain rule as the symbols ``v0dot``, ``z0ddot``), and the
hydrodynamic generalised forces by virtual work Q_k = sum_P (dr_P/dq_k) . F_P. It returns

    E(q) qdd + F(q, qd, v0 - c0, z0dot, v0dot, z0ddot) = tau_bg(q) + tau_h(q, qd, u, v0, c0, c1, z0, z0dot)

with E kept separate from the right-hand side: E^-1 is never formed symbolically (the
generated code solves E qdd = rhs numerically), which is what keeps n = 20 tractable.

Forces at work (the one definition of each is below: ``_points``, ``_potential``,
``_hydrodynamic_forces``), in X0 Z0 components, velocities v relative to the water (v_P above; v0 e_X + dr/dt
in still water with a steady tow point), each resolved in the local frame (X_f, Z_f) of its body (cable node i:
link i, X_i = (cos x_i, -sin x_i), Z_i = (sin x_i, cos x_i); vehicle: X_b, Z_b of x_{n+1}), angle of attack
alpha = atan(v_z / v_x) (or atan2), V^2 = v_x^2 + v_z^2, unit drag direction
-(cos alpha X_f + sin alpha Z_f), unit lift direction sin alpha X_f - cos alpha Z_f:

  cable node i (at the lower end of link i): drag L/n (CD_c1 alpha_i^2 + CD_c2) V_i^2,
      weight minus buoyancy (m_c g - B_c) L/n (down), inertia (m_c + a_c) L/n;
  main wing at O_{n+1}: drag (CD_m1 a_m^2 + CD_m2) V_v^2, lift CL_m1 a_m V_v^2, a_m = alpha_v + u1 + CL_m2;
  body lift at CM ahead of O_{n+1} along X_b: CL_v1 alpha_v V_v^2 (velocity of O_{n+1});
  tail wing at L_t behind O_{n+1}: drag (CD_t1 a_t^2 + CD_t2) V_t^2, lift CL_t1 a_t V_t^2, a_t = alpha_t + u2;
  vehicle weight m_v g at G = O_{n+1} + x_g X_b + z_g Z_b, buoyancy B_v (up) at O_{n+1} + x_b X_b;
  vehicle inertia: T_v = 1/2 nu^T M nu with the added-mass matrix M, nu = (v.X_b, v.Z_b, xd_{n+1}).

Cable options (``cable = "drag,placement"``; the default ``dissertation,lumped`` is the model above):

  drag ``dissertation``: the law above; ``crossflow``: the Morison cross-flow form of MoorDyn and OrcaFlex
      from the velocity v relative to the water resolved along the link (v_t = v.Z_i) and normal to it
      (v_n = v.X_i), per unit length  -1/2 rho d_c (Cd_n |v_n| v_n X_i + pi Cd_t |v_t| v_t Z_i);
  placement ``lumped``: the loads of link i (mass and added mass, weight minus buoyancy, drag) at its
      lower node, as above (the link lies along the continuous cable's tangent at its upper end: first
      order in 1/n); ``distributed``: the same loads per unit length integrated over each link by two-point
      Gauss-Legendre quadrature (exact for the rigid link's kinetic and potential energy, so each link's
      rotational inertia is kept; fourth order for the drag of a rotating link), which puts half of a link's
      load on each of its ends (second order in 1/n).

Physics options (issue 26; ``key=value`` words of the same option string, tuvgen/model/options.py, all off by
default, so the default is the model above and its code):

  ``aoa=atan2``: every angle of attack atan2(v_z, v_x), the forces along the true flow; ``aoa=atan-dir``: each
      drag along -v/|v| (against the true relative velocity) with its coefficient on the printed acute angle
      atan(v_z / v_x), the lift (angle and direction) as printed;
  ``added-mass=local``: the vehicle's kinetic energy split into its rigid body (relative to W0) and its added
      mass relative to a uniform stream of the current at O_{n+1}, s = c1 (z0 + z_v) - the current there less
      c0 - held frozen while Lagrange's equations are formed (a steady uniform stream) and substituted after:
      the Munk terms of a uniform current c(z_v); in a uniform current (c1 = 0) the default model exactly;
  ``water=moving``: every force point's velocity relative to the water less the water's own motion u_w there
      (the waves' orbital velocity, X0 Z0), and the inertia force of the water's acceleration a_w
      (``_water_inertia``: Froude-Krylov plus added mass); u_w and a_w are symbols (``_water_symbols``), the
      input w of emit's *_w functions, zero in its standard functions (the still-water model);
  ``wing=stall``: the main- and tail-wing lift angle a (a_m, a_t) replaced by the stall curve ``_stall_lift``
      (linear to stall_alpha, C2 there, peak stall_lift_ratio x the lift at stall_alpha; derive-time constants
      of parameters.toml [foil]); the drag keeps its quadratic law.

Constraint forces (``tension``, ``F_tow``, ``F_vehicle``) by Lagrange multipliers: see
``_constraint_forces``.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from tuvgen.model.options import CABLE_DRAG_LAWS, CABLE_PLACEMENTS, DEFAULT_CABLE, MODEL_OPTIONS, combine, split

ANGLE_OF_ATTACK_OPTIONS = tuple(MODEL_OPTIONS["aoa"])
# two-point Gauss-Legendre rule on a link: fractions of the link from its upper end, weights
GAUSS_2 = ((sp.Rational(1, 2) - sp.sqrt(3) / 6, sp.Rational(1, 2)), (sp.Rational(1, 2) + sp.sqrt(3) / 6, sp.Rational(1, 2)))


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
    y: sp.Matrix  # (2) outputs: depth of O_{n+1} below the mean tow point (z0 included) [m], attitude [rad]
    kinetic: sp.Expr  # kinetic energy relative to W0, the water at depth 0 (the water in a uniform current) [J]
    potential: sp.Expr  # potential energy, heights from the mean tow point (z0 included) [J]
    qdd: list = field(default_factory=list)  # acceleration symbols (the constraint forces are linear in them)
    tension: sp.Matrix = None  # (n) tension of each link [N], linear in qdd (> 0: the link pulls)
    F_tow: sp.Matrix = None  # (2) force of the cable on the ship at the towing point (X0, Z0) [N]
    F_vehicle: sp.Matrix = None  # (2) force of node n on the vehicle at the hinge (X0, Z0) [N]
    vx: list = field(default_factory=list)  # local x-velocity of each force point (reversed flow check)
    cable: str = DEFAULT_CABLE  # the model option string (tuvgen/model/options.py), "drag,placement[,key=value...]"
    # water=moving: {force point: (u_x, u_z, a_x, a_z) symbols} in the order of w, and each point's position
    water: dict = field(default_factory=dict)
    points: dict = field(default_factory=dict)

    @property
    def x(self):
        return list(self.q) + list(self.qd)


def _aoa(vz, vx, aoa):
    """The angle of attack of a force point: the angle its coefficients and its lift direction see (atan-dir
    keeps the printed atan for both; only its drag direction follows the true flow, _hydrodynamic_forces)."""
    if aoa in ("atan", "atan-dir"):
        return sp.atan(vz / vx)
    if aoa == "atan2":
        return sp.atan2(vz, vx)
    raise ValueError(f"unknown angle-of-attack option {aoa!r}: use one of {ANGLE_OF_ATTACK_OPTIONS}")


def _Xv(a):
    """Unit X axis of a frame rotated by a (nose up / towards the towing direction)."""
    return sp.Matrix([sp.cos(a), -sp.sin(a)])


def _Zv(a):
    return sp.Matrix([sp.sin(a), sp.cos(a)])


def _points(q, lengths, hinge, P, placement="lumped", origin=None):
    """Positions (X0, Z0 coordinates, Z down, origin at the towing point) of every point of the model.

    lengths : the n link lengths (L/n in the model; symbols for the constraint forces);
    hinge : offset (2x1) of the vehicle's hinge from node n (zero in the model; symbols likewise);
    placement : "distributed" adds the Gauss points of each link (a link's extra length l_i - L/n, for
    the constraint forces, is inserted at its upper end, so every point of link i moves with l_i);
    origin : offset (2x1) of the towing point (None: zero; symbols for the force on the ship).
    Returns {name: 2x1 Matrix}: node1..node{n}, seg{i}g{j} (distributed), O_v (vehicle centre O_{n+1}),
    O_t (tail-wing centre), CM (point of action of the body lift), G (centre of gravity), B (centre of
    buoyancy).
    """
    n = len(lengths)
    ell = P["L"] / n
    pts = {}
    r = sp.zeros(2, 1) if origin is None else origin
    for i in range(n):
        if placement == "distributed":
            extra = lengths[i] - ell
            for j, (xi, _) in enumerate(GAUSS_2):
                pts[f"seg{i + 1}g{j + 1}"] = r + (xi * ell if extra == 0 else extra + xi * ell) * _Zv(q[i])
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


def _cable_loads(n, P, placement):
    """Where the cable's loads act: [(point name, link index, share of the cable length at the point)].

    lumped: node i carries link i (share L/n); distributed: the two Gauss points of link i, L/(2n) each.
    Mass and added mass (m_c + a_c) share, weight minus buoyancy (m_c g - B_c) share, drag share x the
    per-length law, all at these points.
    """
    ell = P["L"] / n
    if placement == "lumped":
        return [(f"node{i + 1}", i, ell) for i in range(n)]
    return [(f"seg{i + 1}g{j + 1}", i, w * ell) for i in range(n) for j, (_, w) in enumerate(GAUSS_2)]


def _potential(pts, n, P, placement="lumped"):
    """Potential energy of gravity and buoyancy (height = -Z); cable weights fixed at (m_c g - B_c) x the
    length share of each load point (``_cable_loads``)."""
    w_len = P["m_c"] * P["g"] - P["B_c"]
    if placement == "lumped":
        w_node = w_len * (P["L"] / n)
        V = sum((w_node * (-pts[f"node{i + 1}"][1]) for i in range(n)), sp.S.Zero)
    elif placement == "vehicle":  # the vehicle's part alone
        V = sp.S.Zero
    else:
        V = sum((w_len * share * (-pts[name][1]) for name, _, share in _cable_loads(n, P, placement)), sp.S.Zero)
    return V + P["m_v"] * P["g"] * (-pts["G"][1]) - P["B_v"] * (-pts["B"][1])


def stall_constants() -> dict:
    """{"main" | "tail": (stall_alpha [rad], stall_lift_ratio [-])} of the wing=stall option: derive-time constants
    from tuvgen/data/parameters.toml's [foil] table (its sources there)."""
    import tomllib
    from importlib import resources
    with resources.files("tuvgen.data").joinpath("parameters.toml").open("rb") as fh:
        foil = tomllib.load(fh)["foil"]
    return {k: (float(v["stall_alpha"]["value"]), float(v["stall_lift_ratio"]["value"])) for k, v in foil.items()}


def _stall_lift(a, alpha_s, ratio):
    """The stall curve's lift angle (the lift is CL_x1 times it, times V^2): a itself for |a| <= alpha_s, beyond
    it a - e^3 / (w^2 + e^2) with e = a - clip(a, -alpha_s, alpha_s) and w = 2 alpha_s (ratio - 1): equal to the
    linear law below alpha_s with two continuous derivatives there, a peak ratio x alpha_s at |a| = alpha_s + w,
    then back towards alpha_s (parameters.toml, [foil])."""
    a_s, w = sp.Float(alpha_s), sp.Float(2 * alpha_s * (ratio - 1))
    e = a - sp.Min(sp.Max(a, -a_s), a_s)
    return a - e ** 3 / (w ** 2 + e ** 2)


def _hydrodynamic_forces(q, v_cable, nu, v_t, u, P, n, aoa, drag="dissertation", placement="lumped", wing="linear"):
    """Every hydrodynamic force of the model, as [(point name, 2x1 force in X0 Z0)], and the
    local x-velocities of the force points whose law needs forward flow (reversed-flow check): the
    cable's load points under the dissertation's drag law (none under cross-flow drag, which holds for
    any direction), then the vehicle and the tail.

    v_cable : {load point name: velocity relative to the local water (X0 Z0)} of the cable's load points
    (``_cable_loads``); nu : body-axis velocity (u, w, q) of the vehicle, (u, w) of O_{n+1} relative to the
    local water; v_t : velocity relative to the local water of the tail-wing centre (X0 Z0) [m/s].
    """

    def force_dirs(vloc_x, vloc_z, Xf, Zf):
        a = _aoa(vloc_z, vloc_x, aoa)
        v2 = vloc_x ** 2 + vloc_z ** 2
        if aoa == "atan-dir":  # against the true relative velocity: -(cos, sin) of atan2, whatever the sign of v_x
            drag_dir = -(vloc_x * Xf + vloc_z * Zf) / sp.sqrt(v2)
        else:  # the printed direction -(cos a, sin a): with the flow when v_x < 0 under atan
            drag_dir = -(sp.cos(a) * Xf + sp.sin(a) * Zf)
        lift_dir = sp.sin(a) * Xf - sp.cos(a) * Zf
        return a, drag_dir, lift_dir, v2

    forces = []
    vx_list = []
    for name, i, share in _cable_loads(n, P, placement):
        Xi, Zi = _Xv(q[i]), _Zv(q[i])
        vx_i = (v_cable[name].T * Xi)[0, 0]  # normal to the link
        vz_i = (v_cable[name].T * Zi)[0, 0]  # along the link
        if drag == "dissertation":
            vx_list.append(vx_i)
            a, dd, _, v2 = force_dirs(vx_i, vz_i, Xi, Zi)
            h_c = share * (P["CD_c1"] * a ** 2 + P["CD_c2"]) * v2
            forces.append((name, h_c * dd))
        else:
            k = share * P["rho"] * P["d_c"] / 2
            # unevaluated |.|: SymPy would query the sign of the whole velocity expression
            an, at = sp.Abs(vx_i, evaluate=False), sp.Abs(vz_i, evaluate=False)
            forces.append((name, -k * (P["Cd_n"] * an * vx_i * Xi + sp.pi * P["Cd_t"] * at * vz_i * Zi)))
    # vehicle (main wing and body lift use the velocity of O_{n+1})
    th = q[n]
    Xb, Zb = _Xv(th), _Zv(th)
    vx_v, vz_v = nu[0], nu[1]
    vx_list.append(vx_v)
    a_v, dd_v, ll_v, v2_v = force_dirs(vx_v, vz_v, Xb, Zb)
    am = a_v + u[0] + P["CL_m2"]
    h_mD = (P["CD_m1"] * am ** 2 + P["CD_m2"]) * v2_v
    stall = stall_constants() if wing == "stall" else None
    h_mL = P["CL_m1"] * (am if stall is None else _stall_lift(am, *stall["main"])) * v2_v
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
    h_tL = P["CL_t1"] * (at if stall is None else _stall_lift(at, *stall["tail"])) * v2_t
    forces.append(("O_t", h_tD * dd_t + h_tL * ll_t))
    return forces, vx_list


def _water_symbols(cable_points) -> dict:
    """{force point: [u_x, u_z, a_x, a_z]} (water=moving): the water's velocity [m/s] and acceleration [m/s^2] in
    X0 Z0 at every force point, the cable's load points (``_cable_loads`` order) then O_v (main wing, body lift,
    the vehicle's inertia) and O_t (tail wing): the order of the input w of the *_w functions, 4 per point."""
    names = list(cable_points) + ["O_v", "O_t"]
    return {nm: [sp.Symbol(f"w_{nm}_{k}", real=True) for k in ("ux", "uz", "ax", "az")] for nm in names}


def _water_inertia(water, loads, th, P):
    """The inertia forces of the water's acceleration a_w (water=moving): [(point, 2x1 force X0 Z0)] and the
    vehicle's pitch couple [N m]. The form (Morison's inertia term, a body small against the wavelength):

      cable load point: (B_c / g + a_c) share a_w at the point (Froude-Krylov of the displaced water plus the
          added mass, the cable's isotropic a_c as in its inertia);
      vehicle: Froude-Krylov (B_v / g) a_w at the centre of buoyancy B, and the added mass M_a (body axes, about
          O_{n+1}) times the water's acceleration there, alpha = (a_w.X_b, a_w.Z_b, 0): the force
          (a_v11 alpha_u) X_b + (a_v22 alpha_w) Z_b at O_{n+1} and the couple a_v13 alpha_u + a_v23 alpha_w.

    With the added mass already on the vehicle's own acceleration (its kinetic energy), the total is
    (m_displaced + M_a) a_w - M_a a_body, the added mass acting on the relative acceleration. The Munk
    (velocity) terms of the added mass keep the velocity relative to W0 (the current's frame), as in still water."""
    g = P["g"]
    aw = lambda name: sp.Matrix(water[name][2:])
    out = [(name, (P["B_c"] / g + P["a_c"]) * share * aw(name)) for name, _, share in loads]
    Xb, Zb = _Xv(th), _Zv(th)
    a_v = aw("O_v")
    al_u, al_w = (a_v.T * Xb)[0, 0], (a_v.T * Zb)[0, 0]
    out.append(("B", P["B_v"] / g * a_v))
    out.append(("O_v", P["a_v11"] * al_u * Xb + P["a_v22"] * al_w * Zb))
    return out, P["a_v13"] * al_u + P["a_v23"] * al_w


def _sum_matrices(mats, rows, cols) -> sp.Matrix:
    """The sum of SymPy matrices, each entry one Add of all its terms."""
    return sp.Matrix(rows, cols, lambda i, j: sp.Add(*[m_[i, j] for m_ in mats]))


def _distributed_E_F(q, qd, P, n, a_tow):
    """The cable's part of E and F for the distributed placement, sum_p m_p J_p^T J_p and sum_p m_p J_p^T a0_p,
    in closed form. With m_p = (m_c + a_c) L/n w_p and the columns c_pi X_i of J_p (c_pi = L/n f_pi: f = 1 for a
    link above the point's, its fraction xi_p for its own), the Gauss sums over the points of links k >= i, j
    are C_ij = sum_p w_p f_pi f_pj = (n - 1 - max(i, j)) + (1/3 if i = j else 1/2) and B_i = sum_p w_p f_pi =
    (n - 1 - i) + 1/2 (0-based; the rule integrates xi and xi^2 exactly), so
        E_ij = mu l^3 C_ij X_i.X_j,  F_i = mu l^2 B_i X_i.a_tow - mu l^3 sum_j C_ij qd_j^2 X_i.Z_j,
    a_tow = (v0dot, z0ddot) the tow point's acceleration (2x1, X0 Z0) [m/s^2]."""
    mu, ell = P["m_c"] + P["a_c"], P["L"] / n
    N = n + 1
    X = [_Xv(a) for a in q[:n]]
    Z = [_Zv(a) for a in q[:n]]
    C = lambda i, j: (n - 1 - max(i, j)) + (sp.Rational(1, 3) if i == j else sp.Rational(1, 2))
    E = sp.zeros(N, N)
    F = sp.zeros(N, 1)
    for i in range(n):
        for j in range(i, n):
            E[i, j] = E[j, i] = mu * ell ** 3 * C(i, j) * (X[i].T * X[j])[0, 0]
        F[i] = (mu * ell ** 2 * (n - 1 - i + sp.Rational(1, 2)) * (X[i].T * a_tow)[0, 0]
                - mu * ell ** 3 * sp.Add(*[C(i, j) * qd[j] ** 2 * (X[i].T * Z[j])[0, 0] for j in range(n)]))
    return E, F


def _gauss_kinematics(q, qd, P, n, w0, a_tow):
    """Jacobians J_p (2 x (n+1)), velocities relative to W0 v_p and accelerations at qdd = 0 a0_p of the
    Gauss points of every link (``_cable_loads`` order), written down: a point at the fraction xi of link k
    is node_{k-1} + xi L/n Z_k, so column j < k of J_p is L/n X_j, column k is xi L/n X_k (dZ/dq = X,
    dX/dq = -Z), v_p = w0 + J_p qd and a0_p = a_tow - sum_j J_p[:, j]-coefficient qd_j^2 Z_j; w0 and a_tow
    (2x1) the tow point's velocity relative to W0 [m/s] and its acceleration [m/s^2]."""
    ell = P["L"] / n
    N = n + 1
    Js, vs, a0s = [], [], []
    for k in range(n):
        for xi, _ in GAUSS_2:
            coef = [ell] * k + [xi * ell]
            J = sp.zeros(2, N)
            v = w0
            a0 = a_tow
            for j, cj in enumerate(coef):
                Xj, Zj = _Xv(q[j]), _Zv(q[j])
                J[:, j] = cj * Xj
                v = v + cj * qd[j] * Xj
                a0 = a0 - cj * qd[j] ** 2 * Zj
            Js.append(J)
            vs.append(v)
            a0s.append(a0)
    return Js, vs, a0s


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


def _added_mass_matrix(P):
    """The vehicle's added-mass part of ``_mass_matrix`` (the rest is its rigid body)."""
    return sp.Matrix([[P["a_v11"], 0, P["a_v13"]], [0, P["a_v22"], P["a_v23"]], [P["a_v13"], P["a_v23"], P["a_v33"]]])


def derive(n: int, param_names: list[str], aoa: str | None = None, cable: str = DEFAULT_CABLE) -> TUVModel:
    """Derive the equations of motion of the order-n model.

    Parameters
    ----------
    n : int >= 1, number of cable segments.
    param_names : names of the parameter vector p, in order (parameters.toml).
    aoa : "atan" (as printed in the dissertation), "atan2" (forces along the true flow) or "atan-dir" (drag
        against the true flow, coefficients and lift as printed); None: the option string's (default atan).
    cable : the model option string (tuvgen/model/options.py): "drag,placement" (drag law dissertation |
        crossflow, placement lumped | distributed, module docstring) and the physics options aoa=...,
        added-mass=depth0 | local, wing=linear | stall; the default is the dissertation's model.
    """
    if not isinstance(n, int) or isinstance(n, bool) or n < 1:
        raise ValueError(f"n must be an integer >= 1, got {n!r}")
    if aoa is not None and aoa not in ANGLE_OF_ATTACK_OPTIONS:
        raise ValueError(f"unknown angle-of-attack option {aoa!r}: use one of {ANGLE_OF_ATTACK_OPTIONS}")
    cable = combine(cable, aoa=aoa)
    cab, opts = split(cable)
    aoa = opts["aoa"]
    drag, placement = cab.split(",")
    assert drag in CABLE_DRAG_LAWS and placement in CABLE_PLACEMENTS
    P = {name: sp.Symbol(name, real=True) for name in param_names}
    L = P["L"]
    m_c, a_c = P["m_c"], P["a_c"]
    v0, v0dot = P["v0"], P["v0dot"]
    c0, c1 = P["c0"], P["c1"]
    z0, z0dot, z0ddot = P["z0"], P["z0dot"], P["z0ddot"]
    N = n + 1
    q = [sp.Symbol(f"x{i + 1}", real=True) for i in range(N)]
    qd = [sp.Symbol(f"xd{i + 1}", real=True) for i in range(N)]
    qdd = [sp.Symbol(f"xdd{i + 1}", real=True) for i in range(N)]
    u = [sp.Symbol("u1", real=True), sp.Symbol("u2", real=True)]
    ell = L / n
    m_node = (m_c + a_c) * ell
    # the tow point's velocity relative to W0 (the water at depth 0) and its acceleration (module docstring)
    w0 = sp.Matrix([v0 - c0, z0dot])
    a_tow = sp.Matrix([v0dot, z0ddot])

    # --- positions (inertial X0 Z0 coordinates, Z down): rigid links of length L/n, vehicle pinned ---
    pts = _points(q, [ell] * n, sp.zeros(2, 1), P, placement)
    loads = _cable_loads(n, P, placement)  # the cable's load points (mass, weight, drag)
    cable_pts = [pts[name] for name, _, _ in loads]
    # mass of each load point: (m_c + a_c) x its length share (m_node = (m_c + a_c) L/n when lumped)
    m_pts = [m_node if placement == "lumped" else (m_c + a_c) * share for _, _, share in loads]
    th = q[n]
    r_v = pts["O_v"]

    # --- kinetic energy relative to W0 ---
    # Velocities relative to W0 are linear in (qd, w0):  v_P = w0 + J_P(q) qd.
    if placement == "lumped":
        J_nodes = [rk.jacobian(q) for rk in cable_pts]
        v_nodes = [w0 + Jk * sp.Matrix(qd) for Jk in J_nodes]
    else:
        J_nodes, v_nodes, a0_gauss = _gauss_kinematics(q, qd, P, n, w0, a_tow)
    T_cable = sum((sp.Rational(1, 2) * mk * (vk.T * vk)[0, 0] for mk, vk in zip(m_pts, v_nodes)), sp.S.Zero)
    J_v = r_v.jacobian(q)
    v_v = w0 + J_v * sp.Matrix(qd)
    # body-axis velocities nu = (u, w, q) = A(q) qd + d(q, w0)
    nu = _body_velocity(v_v, th, qd[n])
    M = _mass_matrix(P)
    # the vehicle's inertia parts [(matrix, body velocity nu it sees)]: the whole M relative to W0, or (added
    # mass local) the rigid body relative to W0 and the added mass relative to a uniform stream of the current
    # at O_{n+1}: its speed a symbol s frozen in every derivative (a steady uniform stream, so the Munk terms
    # are exactly a uniform current's of that speed), replaced by c1 (z0 + z_v) after differentiation
    s_stream = sp.Symbol("s_stream", real=True)
    at_vehicle = {s_stream: c1 * (z0 + r_v[1])}
    if opts["added-mass"] == "local":
        M_a = _added_mass_matrix(P)
        parts = [(M - M_a, nu), (M_a, _body_velocity(v_v - sp.Matrix([s_stream, 0]), th, qd[n]))]
    else:
        parts = [(M, nu)]
    T_vehicle = sp.Add(*[sp.Rational(1, 2) * (nu_k.T * M_k * nu_k)[0, 0] for M_k, nu_k in parts]).xreplace(at_vehicle)
    T = T_cable + T_vehicle

    # --- potential energy (height = -Z) ---
    V = _potential(pts, n, P, placement)

    # --- Lagrange's equations with v0 = v0(t), z0dot = z0dot(t) (c0 steady) ---
    # d/dt f(q, qd, w0) = sum_i df/dq_i qd_i + sum_i df/dqd_i qdd_i + df/dv0 v0dot + df/dz0dot z0ddot. We split
    # d/dt(dT/dqd) - dT/dq = E qdd + F and build E and F directly, never expanding T (the
    # literal expansion is the expression swell that makes n = 20 intractable):
    #  * cable load points (point masses): d/dt(dT/dqd) - dT/dq = sum_k m J_k^T a_k exactly, because
    #    dJ_k[:, j]/dq_i = d2 r_k/dq_i dq_j is symmetric; a_k = J_k qdd + a0_k.
    #  * vehicle (body-axis M with added mass, so the Munk moment appears): literal Lagrange on
    #    T_v = 1/2 nu^T M nu with nu = A qd + d(q, w0):
    #    dT_v/dqd = A^T M nu, d/dt(.) - dT_v/dq with nu_dot = A qdd + nu0_dot.
    def ddt0(expr):
        """Time derivative with qdd = 0 (the qdd part is collected in E)."""
        return (sum((sp.diff(expr, q[i]) * qd[i] for i in range(N)), sp.S.Zero) + sp.diff(expr, v0) * v0dot
                + sp.diff(expr, z0dot) * z0ddot)

    E = sp.zeros(N, N)
    F = sp.zeros(N, 1)
    a0_nodes = []
    if placement == "lumped":
        for mk, Jk, vk in zip(m_pts, J_nodes, v_nodes):
            a0 = vk.applyfunc(ddt0)
            a0_nodes.append(a0)
            E += mk * (Jk.T * Jk)
            F += mk * (Jk.T * a0)
    else:
        a0_nodes = a0_gauss
        E, F = _distributed_E_F(q, qd, P, n, a_tow)
    A_nu = nu.jacobian(qd)  # 3 x N, a function of q only (the same for every part: the stream is frozen)
    E += A_nu.T * M * A_nu
    A_dot = A_nu.applyfunc(ddt0)
    nu_dots = []
    for M_k, nu_k in parts:
        Mnu = M_k * nu_k
        nu_dot0 = nu_k.applyfunc(ddt0)
        nu_dots.append(nu_dot0)
        dnu_dq = nu_k.jacobian(q)
        F += (A_dot.T * Mnu + A_nu.T * (M_k * nu_dot0) - dnu_dq.T * Mnu).xreplace(at_vehicle)
    if placement == "lumped":
        tau_bg = sp.Matrix([-sp.diff(V, q[k]) for k in range(N)])
    else:  # -dV/dq: the virtual work of the cable's weights at their points, and the vehicle's potential
        w_len = m_c * P["g"] - P["B_c"]
        V_veh = _potential(pts, n, P, "vehicle")
        tau_bg = _sum_matrices([Jk.T * sp.Matrix([0, w_len * share]) for Jk, (_, _, share) in zip(J_nodes, loads)]
                               + [sp.Matrix([-sp.diff(V_veh, q[k]) for k in range(N)])], N, 1)

    # --- hydrodynamic forces by virtual work ---
    # relative to the local water: v_P - (c(z_P) - c0) e_X = v_P - c1 z_P e_X, z_P = z0 + r_P.e_Z the depth
    def shear(name):
        return sp.Matrix([c1 * (z0 + pts[name][1]), 0])

    # water=moving: each force point's water velocity u_w and acceleration a_w (X0 Z0, relative to the current's
    # frame) are symbols, inputs of the *_w functions (emit), zero in the standard ones (_water_symbols)
    water = _water_symbols([name for name, _, _ in loads]) if opts["water"] == "moving" else None
    if water:  # the local water's velocity less its own motion there
        shear0 = shear
        shear = lambda name: shear0(name) + sp.Matrix(water[name][:2])  # noqa: E731
    v_t = w0 + pts["O_t"].jacobian(q) * sp.Matrix(qd) - shear("O_t")
    v_cable = {name: vk - shear(name) for (name, _, _), vk in zip(loads, v_nodes)}
    nu_h = _body_velocity(v_v - shear("O_v"), th, qd[n])  # main wing and body lift: the flow at O_{n+1}
    forces, vx_list = _hydrodynamic_forces(q, v_cable, nu_h, v_t, u, P, n, aoa, drag, placement, opts["wing"])
    if water:
        more, couple = _water_inertia(water, loads, th, P)
        forces += more
    if placement == "lumped":
        tau_h = sp.zeros(N, 1)
        for name, Fvec in forces:
            tau_h += pts[name].jacobian(q).T * Fvec
    else:
        J_of = {name: Jk for (name, _, _), Jk in zip(loads, J_nodes)}
        tau_h = _sum_matrices([(J_of[name] if name in J_of else pts[name].jacobian(q)).T * Fvec
                               for name, Fvec in forces], N, 1)
    if water:
        tau_h[n] += couple  # the added mass's pitch couple of the water's acceleration

    # --- constraint forces (link tensions, hinge force, force on the ship) ---
    lam = _constraint_forces(
        q, qd, qdd, P, n, forces=forces, J_nodes=J_nodes, a0_nodes=a0_nodes, A_nu=A_nu,
        parts=[(M_k, nu_k, nd_k) for (M_k, nu_k), nd_k in zip(parts, nu_dots)], ddt0=ddt0,
        placement=placement, m_pts=m_pts, w0=w0, stream=(s_stream, at_vehicle[s_stream]))
    tension = -lam[:n, 0]
    F_vehicle = lam[n:n + 2, 0]
    if placement == "lumped":
        F_tow = tension[0] * _Zv(q[0])  # massless links carry their pull along them
    else:
        F_tow = -lam[n + 2:, 0]  # a loaded link also carries shear: the ship's own multiplier

    # the depth a pressure gauge reads (the earth frame's, z0 included) and the potential of the heaved
    # points: z0 moves everything by the same depth, so neither changes tau_bg
    y = sp.Matrix([z0 + r_v[1], q[n]])
    weight = (m_c * P["g"] - P["B_c"]) * L + P["m_v"] * P["g"] - P["B_v"]
    V_earth = V - weight * z0
    return TUVModel(n=n, aoa=aoa, q=q, qd=qd, u=u, p=[P[k] for k in param_names],
                    E=E, F=F, tau_bg=tau_bg, tau_h=tau_h, y=y, kinetic=T, potential=V_earth,
                    qdd=qdd, tension=tension, F_tow=F_tow, F_vehicle=F_vehicle, vx=vx_list, cable=cable,
                    water=water or {}, points={k: pts[k] for k in water} if water else {})


def _constraint_forces(q, qd, qdd, P, n, *, forces, J_nodes, a0_nodes, A_nu, parts, ddt0,
                       placement="lumped", m_pts=None, w0=None, stream=None):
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
    (as in E, F); the vehicle, literal Lagrange on each of its inertia parts (M_k, nu_k, nu_k's rate at
    qdd = 0) of derive (the whole M; or the rigid body and the added mass in the frozen local stream, whose
    symbol and value are ``stream``), T_v = 1/2 nu^T M nu with nu(q, qd, c, cd, v0):
    A_c^T M nu_dot + (d/dt A_c)^T M nu - (dnu/dc)^T M nu, A_c = dnu/dcd, w0 the tow point's velocity relative
    to W0 (2x1, derive's; None: still water, v0 e_X), which carries the added
    mass consistently (a Newton-Euler balance would need the vehicle's impulse, not m a).
    Distributed loads (``placement="distributed"``): the loads of link k sit at its Gauss points,
    which move with l_k (the extra length enters at the link's upper end), so lambda_{l_k} = -T_k is
    the axial force at the upper end of link k; the link's pins also carry shear, so the force on the
    ship is not T_1 Z_1: the towing point's offset o (X0 Z0) joins c, everything moves with it, and
    lambda_o is the force of the ship on the cable (F_tow = -lambda_o).
    Returns lambda (n + 2, or n + 4 when distributed) as a SymPy matrix, linear in the symbols qdd.
    """
    ell = P["L"] / n
    m_node = (P["m_c"] + P["a_c"]) * ell
    lsym = [sp.Symbol(f"l{k + 1}", real=True) for k in range(n)]
    ssym = [sp.Symbol("s_X", real=True), sp.Symbol("s_Z", real=True)]
    c = lsym + ssym
    cd = [sp.Symbol(f"ld{k + 1}", real=True) for k in range(n)] + [sp.Symbol("sd_X", real=True),
                                                                    sp.Symbol("sd_Z", real=True)]
    origin = None
    if placement == "distributed":
        osym = [sp.Symbol("o_X", real=True), sp.Symbol("o_Z", real=True)]
        c = c + osym
        cd = cd + [sp.Symbol("od_X", real=True), sp.Symbol("od_Z", real=True)]
        origin = sp.Matrix(osym)
    on_model = {**{lk: ell for lk in lsym}, **{ck: 0 for ck in c[n:]}, **{ck: 0 for ck in cd}}
    pts_c = _points(q, lsym, sp.Matrix(ssym), P, placement, origin)
    loads = _cable_loads(n, P, placement)
    qdd_v = sp.Matrix(qdd)
    # virtual displacements dr_P/dc on the model (functions of q only: the points are linear in c)
    if placement == "lumped":
        Jc = {name: r.jacobian(c).xreplace(on_model) for name, r in pts_c.items()}
        lam = sp.zeros(len(c), 1)
        # cable load points: sum_i m (dr_i/dc)^T a_i
        for i, (name, _, _) in enumerate(loads):
            a_i = J_nodes[i] * qdd_v + a0_nodes[i]
            lam += m_node * (Jc[name].T * a_i)
    else:
        # a Gauss point of link k moves with l_j along Z_j for j <= k and with o: written down
        Jc = {name: r.jacobian(c).xreplace(on_model) for name, r in pts_c.items()
              if not name.startswith(("seg", "node"))}
        for name, k, _ in loads:
            J = sp.zeros(2, len(c))
            for j in range(k + 1):
                J[:, j] = _Zv(q[j])
            J[0, n + 2], J[1, n + 3] = 1, 1
            Jc[name] = J
        lam = _sum_matrices([m_pts[i] * (Jc[name].T * (J_nodes[i] * qdd_v + a0_nodes[i]))
                             for i, (name, _, _) in enumerate(loads)], len(c), 1)
    # vehicle: literal Lagrange on T_v = 1/2 nu^T M nu in the augmented coordinates
    r_v = pts_c["O_v"]
    w0 = sp.Matrix([P["v0"], 0]) if w0 is None else w0
    v_v = w0 + r_v.jacobian(q) * sp.Matrix(qd) + r_v.jacobian(c) * sp.Matrix(cd)
    for k, (M, nu, nu_dot0) in enumerate(parts):
        # the added mass's part (the second) sees the frozen local stream, as in derive
        v_k = v_v if k == 0 else v_v - sp.Matrix([stream[0], 0])
        nu_c = _body_velocity(v_k, q[n], qd[n])
        A_c = nu_c.jacobian(cd).xreplace(on_model)  # 3 x (n+2), a function of q only
        dnu_dc = nu_c.jacobian(c).xreplace(on_model)
        Mnu = M * nu
        nu_dot = A_nu * qdd_v + nu_dot0
        term = A_c.T * (M * nu_dot) + A_c.applyfunc(ddt0).T * Mnu - dnu_dc.T * Mnu
        lam += term if k == 0 and len(parts) == 1 else term.xreplace({stream[0]: stream[1]})
    # gravity and buoyancy: + dV/dc
    if placement == "lumped":
        V_c = _potential(pts_c, n, P, placement)
        lam += sp.Matrix([sp.diff(V_c, ck) for ck in c]).xreplace(on_model)
    else:  # the cable's weights by their virtual work, the vehicle's potential by differentiation
        w_len = P["m_c"] * P["g"] - P["B_c"]
        V_veh = _potential(pts_c, n, P, "vehicle")
        lam = lam - _sum_matrices([Jc[name].T * sp.Matrix([0, w_len * share]) for name, _, share in loads], len(c), 1)
        lam += sp.Matrix([sp.diff(V_veh, ck) for ck in c]).xreplace(on_model)
    # hydrodynamic forces: - Q_c
    if placement == "lumped":
        for name, Fvec in forces:
            lam -= Jc[name].T * Fvec
    else:
        lam = lam - _sum_matrices([Jc[name].T * Fvec for name, Fvec in forces], len(c), 1)
    return lam
