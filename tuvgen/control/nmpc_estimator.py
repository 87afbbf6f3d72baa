"""The NMPC's state estimate: a discrete extended Kalman filter on its own model (nmpc-kalman; issue 23 item 3).

Why not controller B's filter: B's steady-state Kalman filter is a continuous-time design (its error poles
-3.6 .. -15.7 1/s, process noise on the wing channels only); run at 10 Hz with the reading held over the sample
it does not know what a sample of this plant does. From the id_max perturbation (-0.5, 0.5, 0.5, 0.5) deg its
attitude-rate estimate after one sample was -22.8 deg/s where the truth's was +86 deg/s (the cable-rate term of
the attitude acceleration, 3124 1/s^2, turns 0.5 deg/s of cable rate into ~120 deg/s of attitude rate within
0.1 s), and 8 of the 16 sign patterns at 0.5 deg failed at 10 Hz; the same NMPC fed the true state held all 16
(peak 6.8 deg). This filter predicts with the NMPC's model over the sample, so after two readings its estimate
is the state (measured: within 0.05 deg and 1 deg/s from the third sample on in the same run).

The sample k (the loop's convention, tuvgen.hardware.discrete: the command at t_k uses the readings before t_k):

    x_hat_k|k   = x_hat_k|k-1 + K_k (y_k - output(x_hat_k|k-1)),  K_k = P C' (C P C' + R)^-1  (Joseph form)
    x_hat_k+1|k = F(x_hat_k|k, u_k),  P <- F_x P F_x' + Q_d

with F the RK4 (substeps) flow of the generated n = 1 ode over the sample with the command u_k held, F_x its
Jacobian, C the output's. R = diag(sigma_y^2) the readings' noise (NMPCOptions.est_sigma_y: 0.5 m, 2 deg),
Q_d = h diag(q^2) the model's error per sample (white accelerations on the two rates), P_0 = diag(sigma_0^2) the
state's uncertainty when the loop closes (x_hat_0 = x*: the design equilibrium).
"""
from __future__ import annotations

import casadi as ca
import numpy as np


def rk4_flow(model, pc, h: float, substeps: int, servo_tau: float = 0.0) -> ca.Function:
    """F(x (4,), u (2,), delta (2,)) -> (x_next (4,), dF/dx (4, 4)): RK4 over h [s] in `substeps` sub-steps, the
    command u held; the plant feels u (servo_tau 0) or the servo's wing angles from delta at the sample's start,
    delta' = (u - delta) / servo_tau."""
    x, u, d = ca.SX.sym("x", 4), ca.SX.sym("u", 2), ca.SX.sym("delta", 2)
    if servo_tau > 0:
        f = lambda v: ca.vertcat(model["ode"](v[:4], v[4:], pc), (u - v[4:]) / servo_tau)
        v0 = ca.vertcat(x, d)
    else:
        f = lambda v: model["ode"](v, u, pc)
        v0 = x
    hs, vv = h / substeps, v0
    for _ in range(substeps):
        k1 = f(vv)
        k2 = f(vv + hs / 2 * k1)
        k3 = f(vv + hs / 2 * k2)
        k4 = f(vv + hs * k3)
        vv = vv + hs / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    xx = vv[:4]
    return ca.Function("nmpc_ekf_flow", [x, u, d], [xx, ca.jacobian(xx, x)], ["x", "u", "delta"], ["x_next", "F_x"])


class NMPCEstimator:
    """The extended Kalman filter of one NMPC (module docstring). x_star (4,) [rad, rad/s] its start; pc the
    model's parameters; h [s] the sample period; sigma_y (2,) [m, rad]; q (2,) [rad/s^2 / sqrt(Hz)] the rates'
    process noise; sigma_0 (4,) [rad, rad/s]; substeps of RK4 per sample; servo_tau [s] the wings' servo lag
    (0: ideal wings)."""

    def __init__(self, model, pc, x_star, h: float, *, sigma_y, q, sigma_0, substeps: int = 4,
                 servo_tau: float = 0.0):
        pc = ca.DM(np.asarray(pc, float))
        self.flow = rk4_flow(model, pc, h, substeps, servo_tau)
        x = ca.SX.sym("x", 4)
        y = model["output"](x, pc)
        self.out = ca.Function("nmpc_ekf_output", [x], [y, ca.jacobian(y, x)])
        self.x_star = np.asarray(x_star, float)
        self.R = np.diag(np.square(np.asarray(sigma_y, float)))
        self.Qd = h * np.diag(np.r_[0.0, 0.0, np.square(np.asarray(q, float))]) + 1e-12 * np.eye(4)
        self.P0 = np.diag(np.square(np.asarray(sigma_0, float)))
        self.reset()

    def reset(self, x0=None):
        """Start again from x0 (default x*) with the covariance P_0."""
        self.x = self.x_star.copy() if x0 is None else np.asarray(x0, float).copy()
        self.P = self.P0.copy()

    def update(self, y, u, delta=None) -> np.ndarray:
        """Take the reading y (2,) [m, rad] at t_k and the command u (2,) [rad] held over the sample (delta (2,)
        [rad] the servos' wing angles at t_k, with a servo); return x_hat_k+1|k (4,), the estimate the command
        at t_k+1 uses. A non-finite reading is not taken (the estimate is only predicted)."""
        y = np.asarray(y, float)
        yh, C = (np.array(v) for v in self.out(self.x))
        if np.all(np.isfinite(y)):
            S = C @ self.P @ C.T + self.R
            K = np.linalg.solve(S, C @ self.P).T
            x_u = self.x + K @ (y - yh.ravel())
            IKC = np.eye(4) - K @ C
            P_u = IKC @ self.P @ IKC.T + K @ self.R @ K.T  # Joseph: stays symmetric positive definite
        else:
            x_u, P_u = self.x, self.P
        u = np.asarray(u, float)
        xn, F = (np.array(v) for v in self.flow(x_u, u, u if delta is None else np.asarray(delta, float)))
        self.x, self.P = xn.ravel(), F @ P_u @ F.T + self.Qd
        return self.x.copy()

    def steady_error_eigs(self, u_star, h: float) -> np.ndarray:
        """The continuous-time equivalents log(lambda) / h [1/s] of the steady filter's error dynamics at the
        design point, (I - K C) F_x's eigenvalues with K from the filter's discrete Riccati equation."""
        from scipy.linalg import solve_discrete_are
        _, F = (np.array(v) for v in self.flow(self.x_star, np.asarray(u_star, float), np.asarray(u_star, float)))
        _, C = (np.array(v) for v in self.out(self.x_star))
        P = solve_discrete_are(F.T, C.T, self.Qd, self.R)  # the predicted covariance's fixed point
        K = P @ C.T @ np.linalg.inv(C @ P @ C.T + self.R)
        lam = np.linalg.eigvals((np.eye(4) - K @ C) @ F)
        return np.log(lam.astype(complex)) / h
