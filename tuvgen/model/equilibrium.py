"""Equilibria ("central equilibrium points") of the generated model, for any n.

n = 1: the attitude is 0 and the cable angle is fixed by the depth (x1 = -arccos((d - L_v)/L));
the unknowns are the wing angles u* (2 equations qdd = 0).
n > 1: x_{n+1} = 0 and the depth y1 = d are imposed; the unknowns are x_1..x_n and u*
(n + 1 equations qdd = 0 plus the depth). Both by Newton's method on the generated Jacobians.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from tuvgen import defaults
from tuvgen.errors import EquilibriumError
from tuvgen.model.loader import load_model
from tuvgen.model.params import Params


@dataclass
class Equilibrium:
    """Result of an equilibrium solve (unpacks as ``x, u = eq``).

    x : state, shape (2n+2,) [rad, rad/s]; u : wing angles, shape (2,) [rad];
    depth : y1 at x [m]; residual : max |xdot| at (x, u) [rad/s^2]; iterations : Newton steps.
    """

    n: int
    x: np.ndarray
    u: np.ndarray
    depth: float
    residual: float
    success: bool
    message: str
    iterations: int = 0
    params: Params | None = None  # the parameter set it was found for (a design uses exactly these)

    def __iter__(self):
        return iter((self.x, self.u))

    @property
    def u_deg(self):
        return np.degrees(self.u)

    @property
    def x_deg(self):
        return np.degrees(self.x)


def design_depth(params: Params) -> float:
    """Depth of the dissertation's design point (n = 1, x1 = -60 deg): L cos 60 deg + L_v [m]."""
    return params["L"] * math.cos(defaults.CEP_CABLE_ANGLE) + params["L_v"]


def cable_angle_for_depth(params: Params, depth: float) -> float:
    """x1 [rad] of the n = 1 model at depth d (x2 = 0); raises for an unreachable depth."""
    L, Lv = params["L"], params["L_v"]
    c = (depth - Lv) / L
    if not (0.0 < c < 1.0) or not math.isfinite(depth):
        raise EquilibriumError(
            f"no equilibrium exists at depth {depth:g} m: unreachable with cable length L = {L:g} m; the "
            f"reachable range is {Lv:g} m to {L + Lv:g} m (exclusive; the wing limit narrows it further)")
    return -math.acos(c)


def find_equilibrium(params: Params, n: int = 1, depth: float | None = None, *,
                     tol: float = 1e-11, max_iter: int = 60, wing_limit: float = defaults.WING_LIMIT) -> Equilibrium:
    """Equilibrium of the order-n model at `depth` [m] (default: the design depth).

    Never raises for a non-convergent solve: returns success=False with the reason; raises
    EquilibriumError for an unreachable depth (a question with no answer).
    """
    m = load_model(n)
    p = params.vector()
    d = design_depth(params) if depth is None else float(depth)
    x1 = cable_angle_for_depth(params, d)
    N = n + 1
    # unknowns w = (x_1..x_n, u1, u2) for n > 1, (u1, u2) for n = 1
    x = np.zeros(2 * N)
    x[:n] = x1
    u = np.zeros(2)

    def residual_and_jac(xv, uv):
        xdot = m.ode(xv, uv, p)
        A, B = m.ode_jac(xv, uv, p)
        r = xdot[N:]
        if n == 1:
            return r, B[N:, :]
        y1 = m.output(xv, p)[0]
        C = m.output_jac(xv, p)
        r = np.concatenate([r, [y1 - d]])
        J = np.zeros((N + 1, n + 2))
        J[:N, :n] = A[N:, :n]
        J[:N, n:] = B[N:, :]
        J[N, :n] = C[0, :n]
        return r, J

    it = 0
    ok = False
    res_norm = np.inf
    for it in range(1, max_iter + 1):
        r, J = residual_and_jac(x, u)
        res_norm = float(np.max(np.abs(r)))
        if not np.all(np.isfinite(r)):
            break
        if res_norm < tol:
            ok = True
            break
        try:
            step = np.linalg.lstsq(J, -r, rcond=None)[0]
        except np.linalg.LinAlgError:
            break
        # damped Newton: halve the step until the residual decreases (robust far from the solution)
        lam = 1.0
        for _ in range(30):
            xt, ut = x.copy(), u.copy()
            if n == 1:
                ut = u + lam * step
            else:
                xt[:n] = x[:n] + lam * step[:n]
                ut = u + lam * step[n:]
            rt, _ = residual_and_jac(xt, ut)
            if np.all(np.isfinite(rt)) and np.max(np.abs(rt)) < res_norm:
                break
            lam *= 0.5
        x, u = xt, ut
    xdot = m.ode(x, u, p)
    residual = float(np.max(np.abs(xdot)))
    depth_now = float(m.output(x, p)[0])
    if ok and residual < 1e-8:
        if np.max(np.abs(u)) > wing_limit:
            msg = (f"equilibrium at depth {d:g} m needs wing angles ({math.degrees(u[0]):.3f}, "
                   f"{math.degrees(u[1]):.3f}) deg, beyond the +-{math.degrees(wing_limit):g} deg wing limit")
            return Equilibrium(n, x, u, depth_now, residual, False, msg, it, params)
        return Equilibrium(n, x, u, depth_now, residual, True,
                           f"converged in {it} Newton steps, residual {residual:.1e} rad/s^2", it, params)
    return Equilibrium(n, x, u, depth_now, residual, False,
                       f"equilibrium solve did not converge at depth {d:g} m after {it} steps "
                       f"(residual {res_norm:.2e}): the depth may be unreachable for this vehicle", it, params)
