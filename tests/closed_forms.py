"""The closed-form equations of motion of the dissertation (README, "Model notes"), typed in independently of
derive/lagrange.py (which derives them by Lagrange / virtual work). Tests compare the two.

Everything is SymPy, in the symbols of a derived TUVModel (same q, qd, u, p symbols).

The sea (current c(z) = c0 + c1 z, tow-point heave z0) is not in the dissertation: its terms are written here
from the rotation covariance of the kinetic energy. The inertia sees the tow point move at w0 = (a, b) =
(v0 - c0, z0dot) relative to the water at depth 0 and accelerate at (v0dot, z0ddot); the dissertation's
terms in a flow U e_X become those of a flow U X(phi), X(phi) = (cos phi, -sin phi), by turning every angle
by phi (x -> x - phi), and e_Z = X(-pi/2); the hydrodynamic velocities are relative to the local water,
(v0 - c(z_P), z0dot) at the depth z_P = z0 + r_P.e_Z of each force point.
"""
from __future__ import annotations

import sympy as sp


def closed_forms(m, names):
    n = m.n
    N = n + 1
    P = dict(zip(names, m.p))
    q, qd, u = m.q, m.qd, m.u
    L, Lv, Lt = P["L"], P["L_v"], P["L_t"]
    ell = L / n
    m_node = (P["m_c"] + P["a_c"]) * ell
    mv = P["m_v"]
    M11 = mv + P["a_v11"]
    M22 = mv + P["a_v22"]
    M13 = mv * P["z_g"] + P["a_v13"]
    M23 = -mv * P["x_g"] + P["a_v23"]
    M33 = P["J_v"] + P["a_v33"]
    D = M11 - M22
    v0, v0d, g = P["v0"], P["v0dot"], P["g"]
    c0, c1, z0, z0d, z0dd = P["c0"], P["c1"], P["z0"], P["z0dot"], P["z0ddot"]
    wa, wb = v0 - c0, z0d  # the tow point's velocity relative to the water at depth 0 (X0, Z0)
    th = q[n]
    k = lambda i, j: n + 1 - max(i, j)  # 1-based i, j
    a = lambda i, j: M11 + M22 + 2 * k(i, j) * m_node
    S = lambda i, j: q[i - 1] + q[j - 1] - 2 * th
    x = lambda i: q[i - 1]
    xd = lambda i: qd[i - 1]

    E = sp.zeros(N, N)
    for i in range(1, n + 1):
        for j in range(1, n + 1):
            E[i - 1, j - 1] = sp.Rational(1, 2) * ell ** 2 * (a(i, j) * sp.cos(x(i) - x(j)) + D * sp.cos(S(i, j)))
        E[i - 1, n] = E[n, i - 1] = ell * ((M13 + Lv * M11) * sp.cos(x(i) - th) - M23 * sp.sin(x(i) - th))
    E[n, n] = M33 + Lv * (Lv * M11 + 2 * M13)

    F = sp.zeros(N, 1)
    for i in range(1, n + 1):
        s = sum((sp.Rational(1, 2) * ell ** 2 * (a(i, j) * sp.sin(x(i) - x(j)) - D * sp.sin(S(i, j))) * xd(j) ** 2
                 + ell ** 2 * D * sp.sin(S(i, j)) * xd(j) * qd[n] for j in range(1, n + 1)), sp.S.Zero)
        s += ell * (M23 * sp.cos(x(i) - th) + (M13 + Lv * M11) * sp.sin(x(i) - th)) * qd[n] ** 2
        # dissertation: ell D sin(x_i - 2 th) v0 qd_{n+1}; in the flow U X(phi): sin(x_i - 2 th + phi) U
        s += ell * D * (sp.sin(x(i) - 2 * th) * wa - sp.cos(x(i) - 2 * th) * wb) * qd[n]
        s += sp.Rational(1, 2) * ell * (D * sp.cos(x(i) - 2 * th) + a(1, i) * sp.cos(x(i))) * v0d
        s += sp.Rational(1, 2) * ell * (D * sp.sin(x(i) - 2 * th) - a(1, i) * sp.sin(x(i))) * z0dd
        F[i - 1] = s
    s = sp.S.Zero
    for i in range(1, n + 1):
        s += -sum((sp.Rational(1, 2) * ell ** 2 * D * sp.sin(S(i, j)) * xd(i) * xd(j) for j in range(1, n + 1)), sp.S.Zero)
        s += -ell * (M23 * sp.cos(x(i) - th) + (M13 + Lv * M11) * sp.sin(x(i) - th)) * xd(i) ** 2
        s += -ell * D * (sp.sin(x(i) - 2 * th) * wa - sp.cos(x(i) - 2 * th) * wb) * xd(i)
    # the Munk moment 1/2 D sin(2 th) v0^2; in the flow U X(phi): 1/2 D sin(2 th - 2 phi) U^2
    s += sp.Rational(1, 2) * D * (sp.sin(2 * th) * (wa ** 2 - wb ** 2) + 2 * sp.cos(2 * th) * wa * wb)
    s += (M23 * sp.sin(th) + (M13 + Lv * M11) * sp.cos(th)) * v0d
    s += (M23 * sp.cos(th) - (M13 + Lv * M11) * sp.sin(th)) * z0dd
    F[n] = s

    tau_bg = sp.zeros(N, 1)
    for i in range(1, n + 1):
        tau_bg[i - 1] = ell * (ell * k(1, i) * (P["B_c"] - P["m_c"] * g) + P["B_v"] - mv * g) * sp.sin(x(i))
    tau_bg[n] = ((P["B_v"] * Lv - mv * g * (Lv + P["z_g"])) * sp.sin(th)
                 + (P["B_v"] * P["x_b"] - mv * g * P["x_g"]) * sp.cos(th))

    # velocities relative to water, local frames (model.md "Kinematics"); the flow past a point at depth z,
    # (v0 - c(z), z0dot) in X0 Z0, resolved on the axes (cos a, -sin a), (sin a, cos a) of a frame at angle a
    def flow(z, ang):
        fa = v0 - (c0 + c1 * z)
        return fa * sp.cos(ang) - wb * sp.sin(ang), fa * sp.sin(ang) + wb * sp.cos(ang)

    def depth(i):  # of node i
        return z0 + ell * sum((sp.cos(x(j)) for j in range(1, i + 1)), sp.S.Zero)

    def node_v(i):
        fx, fz = flow(depth(i), x(i))
        vx = fx + sum((ell * xd(j) * sp.cos(x(j) - x(i)) for j in range(1, i + 1)), sp.S.Zero)
        vz = fz + sum((ell * xd(j) * sp.sin(x(i) - x(j)) for j in range(1, i + 1)), sp.S.Zero)
        return vx, vz

    z_v = depth(n) + Lv * sp.cos(th)
    fvx, fvz = flow(z_v, th)
    ftx, ftz = flow(z_v + Lt * sp.sin(th), th)  # the tail at L_t behind O_{n+1}: O_v - L_t X_b
    rel_x = sum((ell * xd(j) * sp.cos(x(j) - th) for j in range(1, n + 1)), sp.S.Zero) + Lv * qd[n]
    rel_z = sum((ell * xd(j) * sp.sin(th - x(j)) for j in range(1, n + 1)), sp.S.Zero)
    vvx, vvz = fvx + rel_x, fvz + rel_z
    vtx, vtz = ftx + rel_x, ftz + rel_z + Lt * qd[n]
    atan = (lambda vz, vx: sp.atan(vz / vx)) if m.aoa == "atan" else (lambda vz, vx: sp.atan2(vz, vx))
    h_c, al = [], []
    for i in range(1, n + 1):
        vx, vz = node_v(i)
        ai = atan(vz, vx)
        al.append(ai)
        h_c.append(ell * (P["CD_c1"] * ai ** 2 + P["CD_c2"]) * (vx ** 2 + vz ** 2))
    av = atan(vvz, vvx)
    at = atan(vtz, vtx)
    V2 = vvx ** 2 + vvz ** 2
    Vt2 = vtx ** 2 + vtz ** 2
    am = av + u[0] + P["CL_m2"]
    hmD = (P["CD_m1"] * am ** 2 + P["CD_m2"]) * V2
    hmL = P["CL_m1"] * am * V2
    htD = (P["CD_t1"] * (at + u[1]) ** 2 + P["CD_t2"]) * Vt2
    htL = P["CL_t1"] * (at + u[1]) * Vt2
    hvL = P["CL_v1"] * av * V2
    CM = P["CM"]
    tau_h = sp.zeros(N, 1)
    for i in range(1, n + 1):
        s = -ell * sum((h_c[j - 1] * sp.cos(al[j - 1] + x(i) - x(j)) for j in range(i, n + 1)), sp.S.Zero)
        s += ell * (-hmD * sp.cos(av + x(i) - th) - htD * sp.cos(at + x(i) - th)
                    + (hvL + hmL) * sp.sin(av + x(i) - th) + htL * sp.sin(at + x(i) - th))
        tau_h[i - 1] = s
    tau_h[n] = ((hvL + hmL) * Lv * sp.sin(av) + CM * hvL * sp.cos(av) - hmD * Lv * sp.cos(av)
                + (htL * Lv - htD * Lt) * sp.sin(at) - (htD * Lv + htL * Lt) * sp.cos(at))
    y = sp.Matrix([z_v, th])
    return {"E": E, "F": F, "tau_bg": tau_bg, "tau_h": tau_h, "y": y}
