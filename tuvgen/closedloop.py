"""The closed loop (plant, observer, controller, saturation) as one CasADi SX expression.

The generated model functions are SX functions: calling them on SX symbols inlines their
expressions, so the whole loop becomes one expression graph that is integrated by a fixed-step
RK4 in generated C (tuvgen.simulate) with no Python per step.

Loop state s = (x_plant (2n+2), [z_hat (4)], [w_hat (4)], [w_e (2)]) by controller:

  lq-state    v = -K (x - x*) with x the plant state (n = 1) or, for n > 1, the n = 1 state
              T1^-1(T_n(x)) equivalent to the plant's measured (y, y_dot) ("equivalent state feedback")
  lq-hgo      z_hat' = A_z z_hat + B_z phi1(T1^-1 z_hat, u) + Gamma (y - C_z z_hat);  v = -K (T1^-1 z_hat - x*)
  lqi-hgo     as lq-hgo plus w_e' = r - y;  v = -K_I (T1^-1 z_hat - x*, w_e)          (controller A)
  lqi-kalman  w_hat' = A w_hat + B v + L (y - y* - C w_hat), w_e' = r - y;  v = -K_I (w_hat, w_e)  (controller B)

u = sat(u* + v) with the limit on the total wing angle; phi1 is the n = 1 model's and is fed the
input actually applied (control.md). The controller uses the nominal n = 1 design (its x*, u*, gains)
and its own parameter vector pc; the plant has its own parameters pp, whose v0 and dv0/dt follow a
towing-speed profile v0(t): constant v0a before t1, a smooth (cubic) ramp to v0b between t1 and t2.

Controller data vector c (one layout for every controller, unused entries ignored):
  c = (x*(4), u*(2), y*(2), r(2), K(2x4, row-major), K_I(2x6), L(4x2), A(4x4), B(4x2), C(2x4),
       Gamma(4x2), u_limit, v0a, v0b, t1, t2, r_slope, t_r0, t_r1)
The LQI reference is r(t) = r + (r_slope * clip(t - t_r0, 0, t_r1 - t_r0), 0): a constant depth, or a
ramp of the depth between t_r0 and t_r1.
"""
from __future__ import annotations

import math

import casadi as ca

from tuvgen.model import load_model

CONTROLLERS = ("lq-state", "lq-hgo", "lqi-hgo", "lqi-kalman")
C_LAYOUT = [("x_star", (4,)), ("u_star", (2,)), ("y_star", (2,)), ("r", (2,)), ("K", (2, 4)), ("K_I", (2, 6)),
            ("L", (4, 2)), ("A", (4, 4)), ("B", (4, 2)), ("C", (2, 4)), ("Gamma", (4, 2)), ("u_limit", ()),
            ("v0a", ()), ("v0b", ()), ("t1", ()), ("t2", ()), ("r_slope", ()), ("t_r0", ()), ("t_r1", ())]


def offsets() -> dict:
    """name -> (start index, shape) of each piece of the controller data vector c."""
    out, i = {}, 0
    for name, shp in C_LAYOUT:
        out[name] = (i, shp)
        i += math.prod(shp)
    return out


def c_size() -> int:
    return sum(math.prod(shp) for _, shp in C_LAYOUT)


def unpack_c(c):
    """Split the controller data vector (SX or numpy) into named pieces (matrices row-major)."""
    out = {}
    for name, (i, shp) in offsets().items():
        seg = c[i:i + math.prod(shp)]
        if len(shp) == 2:
            rows, cols = shp
            seg = ca.reshape(seg, cols, rows).T if isinstance(seg, (ca.SX, ca.MX)) else seg.reshape(rows, cols)
        elif len(shp) == 0:
            seg = seg[0]
        out[name] = seg
    return out


def state_size(n: int, controller: str) -> int:
    nx = 2 * (n + 1)
    return nx + {"lq-state": 0, "lq-hgo": 4, "lqi-hgo": 6, "lqi-kalman": 6}[controller]


def v0_profile(t, v0a, v0b, t1, t2):
    """Smooth ramp v0a -> v0b on [t1, t2] (C1 cubic), and its derivative; v0a before, v0b after."""
    T = ca.fmax(t2 - t1, 1e-9)
    s = ca.fmin(ca.fmax((t - t1) / T, 0), 1)
    v = v0a + (v0b - v0a) * (3 * s ** 2 - 2 * s ** 3)
    inside = ca.logic_and(t > t1, t < t2)
    dv = ca.if_else(inside, (v0b - v0a) * (6 * s - 6 * s ** 2) / T, 0)
    return v, dv


def reference(C, t):
    """LQI reference at time t: (depth [m], attitude [rad]) = r + (r_slope clip(t - t_r0, 0, t_r1 - t_r0), 0)."""
    ramp = ca.fmin(ca.fmax(t - C["t_r0"], 0), ca.fmax(C["t_r1"] - C["t_r0"], 0))
    return C["r"] + ca.vertcat(C["r_slope"] * ramp, 0)


def build(n: int, controller: str):
    """Return the closed-loop functions for an order-n plant under `controller`.

    rhs(s, t, pp, pc, c) -> (sdot, u_applied, y, aux) as a casadi.Function (SX), where aux =
    (attitude [rad], min local v_x over the plant's force points [m/s], x_hat estimate (4)).
    """
    if controller not in CONTROLLERS:
        raise ValueError(f"unknown controller {controller!r}; known: {', '.join(CONTROLLERS)}")
    plant = load_model(n, backend="vm").f  # SX functions: calling them on SX inlines the expressions
    ctrl = load_model(1, backend="vm").f
    nx = 2 * (n + 1)
    ns = state_size(n, controller)
    s = ca.SX.sym("s", ns)
    t = ca.SX.sym("t")
    pp = ca.SX.sym("pp", plant["ode"].size1_in(2))
    pc = ca.SX.sym("pc", plant["ode"].size1_in(2))
    c = ca.SX.sym("c", c_size())
    C = unpack_c(c)
    x = s[:nx]
    v0, dv0 = v0_profile(t, C["v0a"], C["v0b"], C["t1"], C["t2"])
    npar = pp.shape[0]
    # plant parameters with the towing-speed profile substituted (v0, v0dot are the last two)
    pp_t = ca.vertcat(pp[:npar - 2], v0, dv0)
    y = plant["output"](x, pp_t)
    lim = C["u_limit"]
    sat = lambda uu: ca.fmin(ca.fmax(uu, -lim), lim)
    extra = []
    if controller == "lq-state":
        x1 = x if n == 1 else ctrl["Tinv"](plant["T"](x, pp_t), pc)
        u = sat(C["u_star"] - ca.mtimes(C["K"], x1 - C["x_star"]))
        xhat = x1
    elif controller in ("lq-hgo", "lqi-hgo"):
        zh = s[nx:nx + 4]
        xhat = ctrl["Tinv"](zh, pc)
        if controller == "lq-hgo":
            u = sat(C["u_star"] - ca.mtimes(C["K"], xhat - C["x_star"]))
        else:
            we = s[nx + 4:nx + 6]
            u = sat(C["u_star"] - ca.mtimes(C["K_I"], ca.vertcat(xhat - C["x_star"], we)))
            extra_we = reference(C, t) - y
        _, _, phi = ctrl["lie"](xhat, u, pc)
        zdot = ca.vertcat(zh[2:4], phi) + ca.mtimes(C["Gamma"], y - zh[:2])
        extra.append(zdot)
        if controller == "lqi-hgo":
            extra.append(extra_we)
    else:  # lqi-kalman
        wh = s[nx:nx + 4]
        we = s[nx + 4:nx + 6]
        u = sat(C["u_star"] - ca.mtimes(C["K_I"], ca.vertcat(wh, we)))
        v_applied = u - C["u_star"]
        whdot = ca.mtimes(C["A"], wh) + ca.mtimes(C["B"], v_applied) + ca.mtimes(C["L"], y - C["y_star"] - ca.mtimes(C["C"], wh))
        extra += [whdot, reference(C, t) - y]
        xhat = C["x_star"] + wh
    xdot = plant["ode"](x, u, pp_t)
    sdot = ca.vertcat(xdot, *extra)
    vx = plant["flow"](x, pp_t)
    aux = ca.vertcat(x[n], ca.mmin(vx), xhat)
    rhs = ca.Function(f"cl_n{n}_{controller.replace('-', '_')}_rhs", [s, t, pp, pc, c], [sdot, u, y, aux],
                      ["s", "t", "pp", "pc", "c"], ["sdot", "u", "y", "aux"])
    return rhs


def rk4_step(rhs: ca.Function, ns: int, h: float):
    """One RK4 step of the loop, carrying t, the running max |attitude| and the min v_x:

    step(acc, pp, pc, c) -> acc_next with acc = (s (ns), t, max|attitude|, min v_x).
    """
    acc = ca.SX.sym("acc", ns + 3)
    pp = ca.SX.sym("pp", rhs.size1_in(2))
    pc = ca.SX.sym("pc", rhs.size1_in(3))
    c = ca.SX.sym("c", rhs.size1_in(4))
    s, t = acc[:ns], acc[ns]
    f = lambda ss, tt: rhs(ss, tt, pp, pc, c)[0]
    k1 = f(s, t)
    k2 = f(s + h / 2 * k1, t + h / 2)
    k3 = f(s + h / 2 * k2, t + h / 2)
    k4 = f(s + h * k3, t + h)
    s_next = s + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    _, _, _, aux = rhs(s_next, t + h, pp, pc, c)
    nxt = ca.vertcat(s_next, t + h, ca.fmax(acc[ns + 1], ca.fabs(aux[0])), ca.fmin(acc[ns + 2], aux[1]))
    # common-subexpression elimination across the four stages and the inlined model functions (ode,
    # lie, T^-1 share most of their terms): 20-30 % fewer operations per step
    return ca.Function("rk4_step", [acc, pp, pc, c], [ca.cse(nxt)], ["acc", "pp", "pc", "c"], ["acc_next"])
