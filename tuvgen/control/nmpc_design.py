"""The NMPC's linear design pieces (tuvgen.control.nmpc): the discrete LQI problem of its weights and sample period
(its terminal cost and the law it approaches at the design point), and the equilibrium table of its targets."""
from __future__ import annotations

import math

import casadi as ca
import numpy as np


def discrete_lqi_eigs(A, B, C, Q_I, R_I, h: float) -> np.ndarray:
    """The continuous-time equivalents log(lambda) / h [1/s] of the discrete LQI loop's eigenvalues lambda (the
    NMPC's linearisation at the design point): what sets its run horizon."""
    from scipy.linalg import expm
    K, _ = discrete_lqi(A, B, C, Q_I, R_I, h)
    nx, nu = A.shape[0], B.shape[1]
    AI = np.block([[A, np.zeros((nx, 2))], [-C, np.zeros((2, 2))]])
    BI = np.vstack([B, np.zeros((2, nu))])
    M = np.zeros((nx + 2 + nu, nx + 2 + nu))
    M[:nx + 2, :nx + 2], M[:nx + 2, nx + 2:] = AI, BI
    E = expm(M * h)
    lam = np.linalg.eigvals(E[:nx + 2, :nx + 2] - E[:nx + 2, nx + 2:] @ K)
    return np.log(lam.astype(complex)) / h


def discrete_lqi(A, B, C, Q_I, R_I, h: float):
    """(K_d (2, nx+2), P (nx+2, nx+2)) of the discrete LQI problem: the exact ZOH discretisation over h [s] of
    z' = [[A, 0], [-C, 0]] z + [[B], [0]] v and stage cost h (z' Q_I z + v' R_I v) (SciPy's DARE)."""
    from scipy.linalg import expm, solve_discrete_are
    nx, nu = A.shape[0], B.shape[1]
    AI = np.block([[A, np.zeros((nx, 2))], [-C, np.zeros((2, 2))]])
    BI = np.vstack([B, np.zeros((2, nu))])
    nz = AI.shape[0]
    M = np.zeros((nz + nu, nz + nu))
    M[:nz, :nz], M[:nz, nz:] = AI, BI
    E = expm(M * h)
    Ad, Bd = E[:nz, :nz], E[:nz, nz:]
    Qd, Rd = h * np.asarray(Q_I, float), h * np.asarray(R_I, float)
    P = solve_discrete_are(Ad, Bd, Qd, Rd)
    K = np.linalg.solve(Rd + Bd.T @ P @ Bd, Bd.T @ P @ Ad)
    return K, P


def equilibrium_table(params, u_star, depth: float, span: float = 60.0, step: float = 1.0):
    """(depths (m,), X (m, 4), U (m, 2)) of the n = 1 model's equilibria on a grid of `step` [m] around the
    design depth [m] (+-span, the reachable ones, while the wings stay within 90 deg): the NMPC's targets
    x_ref(d), u_ref(d), interpolated. At depth d the state is (the cable angle for d, attitude 0, rates 0)
    (tuvgen.model.equilibrium.cable_angle_for_depth) and u solves the two accelerations ode(x, u)[2:] = 0: Newton
    on the generated model from the neighbouring depth's u (u_star [rad] at the design depth)."""
    from tuvgen.errors import TuvgenError
    from tuvgen.model.equilibrium import cable_angle_for_depth
    from tuvgen.model.loader import load_model
    m = load_model(1, backend="vm").f
    x, u = ca.SX.sym("x", 4), ca.SX.sym("u", 2)
    acc = m["ode"](x, u, ca.DM(params.vector()))[2:]
    newton = ca.Function("eq_newton", [x, u], [u - ca.solve(ca.jacobian(acc, u), acc), ca.norm_inf(acc)])
    rows = {}
    for sign in (-1, 1):
        u_k = np.asarray(u_star, float)
        for i in range(0 if sign < 0 else 1, int(span / step) + 1):
            d = depth + sign * i * step
            try:
                x_k = np.array([cable_angle_for_depth(params, d), 0.0, 0.0, 0.0])
            except TuvgenError:
                break
            for _ in range(30):
                u_k, res = (np.array(v).ravel() for v in newton(x_k, u_k))
                if res[0] < 1e-11:
                    break
            if not (res[0] < 1e-9 and np.all(np.abs(u_k) < math.pi / 2)):
                break
            rows[d] = (x_k, u_k.copy())
    ds = sorted(rows)
    return np.array(ds), np.array([rows[d][0] for d in ds]), np.array([rows[d][1] for d in ds])


def scaled_weights(design, opts) -> tuple[np.ndarray, np.ndarray]:
    """(Q (6, 6), R (2, 2)): the LQI design's Q_I, R_I with the integral's block scaled by opts.integral_weight."""
    Q = np.asarray(design.weights["Q_I"], float).copy()
    Q[4:, 4:] *= opts.integral_weight
    return Q, np.asarray(design.weights["R_I"], float)


def servo_augmented(A, B, C, tau: float):
    """(A, B, C) of the linearisation with the wings' first-order servo lag tau [s] in the state (x, delta):
    delta' = (u - delta) / tau, the plant driven by delta."""
    nx, nu = A.shape[0], B.shape[1]
    As = np.block([[A, B], [np.zeros((nu, nx)), -np.eye(nu) / tau]])
    Bs = np.vstack([np.zeros((nx, nu)), np.eye(nu) / tau])
    return As, Bs, np.hstack([C, np.zeros((C.shape[0], nu))])
