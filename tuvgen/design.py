"""Linearisation and gain design: LQ, Lyapunov P, LQI, Kalman, high-gain observer.

All matrices SI / rad (model.md, Readings 7-8): states rad, rad/s; inputs rad; y1 m, y2 rad.
Gains are computed with SciPy's Riccati / Lyapunov solvers; the tests check them against
python-control's own ``lqr`` / ``lqe``.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import control
import numpy as np
import scipy.linalg as sla

from tuvgen.equilibrium import Equilibrium
from tuvgen.model import load_model
from tuvgen.params import Params


class DesignError(ValueError):
    """Weights that are not positive (semi)definite, or a plant that cannot be stabilised."""


@dataclass
class Linearization:
    """w_dot = A w + B v, p = C w (D = 0) about an equilibrium; ``sys`` is a control.StateSpace."""

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    eq: Equilibrium

    @property
    def D(self):
        return np.zeros((self.C.shape[0], self.B.shape[1]))

    @property
    def sys(self) -> control.StateSpace:
        return control.ss(self.A, self.B, self.C, self.D,
                          inputs=["v1", "v2"], outputs=["y1", "y2"],
                          states=[f"w{i + 1}" for i in range(self.A.shape[0])])


def linearize(eq: Equilibrium, params: Params) -> Linearization:
    """Exact Jacobians of the generated code at the equilibrium."""
    m = load_model(eq.n)
    p = params.vector()
    A, B = m.ode_jac(eq.x, eq.u, p)
    C = m.output_jac(eq.x, p)
    return Linearization(np.asarray(A), np.asarray(B), np.asarray(C), eq)


def _check_weight(M, name, definite=True):
    M = np.atleast_2d(np.asarray(M, dtype=float))
    if M.shape[0] != M.shape[1] or not np.allclose(M, M.T):
        raise DesignError(f"weight {name} must be a symmetric square matrix, got shape {M.shape}")
    ev = np.linalg.eigvalsh(M)
    if definite and ev.min() <= 0:
        raise DesignError(f"weight {name} must be positive definite (smallest eigenvalue {ev.min():.3g})")
    if not definite and ev.min() < -1e-12:
        raise DesignError(f"weight {name} must be positive semidefinite (smallest eigenvalue {ev.min():.3g})")
    return M


def lq(A, B, Q=None, R=None):
    """K = R^-1 B^T S, S the stabilising solution of A^T S + S A - S B R^-1 B^T S + Q = 0."""
    n, m = B.shape
    Q = _check_weight(np.eye(n) if Q is None else Q, "Q", definite=False)
    R = _check_weight(np.eye(m) if R is None else R, "R")
    if Q.shape[0] != n or R.shape[0] != m:
        raise DesignError(f"weights must be Q {n}x{n} and R {m}x{m}, got {Q.shape} and {R.shape}")
    try:
        S = sla.solve_continuous_are(A, B, Q, R)
    except (np.linalg.LinAlgError, ValueError) as exc:
        raise DesignError(f"Riccati equation has no stabilising solution: {exc}") from None
    K = np.linalg.solve(R, B.T @ S)
    return K, S


def lyapunov_P(A_cl):
    """P with P A_cl + A_cl^T P = -I (the Lyapunov matrix of the closed loop)."""
    return sla.solve_continuous_lyapunov(A_cl.T, -np.eye(A_cl.shape[0]))


def lqi(A, B, C, Q_I=None, R_I=None):
    """LQI on w_I = (w, w_e), w_e_dot = r - y: A_I = [[A, 0], [-C, 0]], B_I = [B; 0]."""
    n, m = B.shape
    p = C.shape[0]
    A_I = np.block([[A, np.zeros((n, p))], [-C, np.zeros((p, p))]])
    B_I = np.vstack([B, np.zeros((p, m))])
    Q_I = np.eye(n + p) if Q_I is None else Q_I
    R_I = np.diag([40.0, 1.0]) if R_I is None else R_I
    K_I, S_I = lq(A_I, B_I, Q_I, R_I)
    return K_I, A_I, B_I


def kalman(A, B, C, Q_l=None, R_l=None):
    """Steady-state Kalman gain with the process noise on the inputs (G = B): L = P_l C^T R_l^-1."""
    m = B.shape[1]
    p = C.shape[0]
    Q_l = _check_weight(np.eye(m) if Q_l is None else Q_l, "Q_l", definite=False)
    R_l = _check_weight(np.eye(p) if R_l is None else R_l, "R_l")
    try:
        P_l = sla.solve_continuous_are(A.T, C.T, B @ Q_l @ B.T, R_l)
    except (np.linalg.LinAlgError, ValueError) as exc:
        raise DesignError(f"filter Riccati equation has no stabilising solution: {exc}") from None
    return P_l @ C.T @ np.linalg.inv(R_l), P_l


def hgo_gain(eps=0.01, a1=1.4, a2=1.0):
    """Gamma (4x2) of the high-gain observer in z = (y1, y2, y1dot, y2dot)."""
    if not (eps > 0 and a1 > 0 and a2 > 0):
        raise DesignError(f"high-gain observer needs eps, a1, a2 > 0, got {eps}, {a1}, {a2}")
    return np.array([[a1 / eps, 0], [0, a1 / eps], [a2 / eps ** 2, 0], [0, a2 / eps ** 2]])


BRUNOVSKY_A = np.block([[np.zeros((2, 2)), np.eye(2)], [np.zeros((2, 4))]])
BRUNOVSKY_B = np.vstack([np.zeros((2, 2)), np.eye(2)])
BRUNOVSKY_C = np.hstack([np.eye(2), np.zeros((2, 2))])


@dataclass
class Design:
    """Everything the linear design gives at one equilibrium (n = 1 is the controller model)."""

    lin: Linearization
    K: np.ndarray
    S: np.ndarray
    P: np.ndarray
    K_I: np.ndarray
    L: np.ndarray
    Gamma: np.ndarray
    eig_A_BK: np.ndarray
    eig_A_LC: np.ndarray
    eig_AI_BKI: np.ndarray
    eig_hgo: np.ndarray
    weights: dict = field(default_factory=dict)


def design(eq: Equilibrium, params: Params, *, Q=None, R=None, Q_I=None, R_I=None, Q_l=None, R_l=None,
           eps=0.01, a1=1.4, a2=1.0) -> Design:
    lin = linearize(eq, params)
    A, B, C = lin.A, lin.B, lin.C
    K, S = lq(A, B, Q, R)
    Acl = A - B @ K
    P = lyapunov_P(Acl)
    K_I, A_I, B_I = lqi(A, B, C, Q_I, R_I)
    L, _ = kalman(A, B, C, Q_l, R_l)
    G = hgo_gain(eps, a1, a2)
    srt = lambda ev: ev[np.lexsort((ev.imag, ev.real))]
    return Design(
        lin=lin, K=K, S=S, P=P, K_I=K_I, L=L, Gamma=G,
        eig_A_BK=srt(np.linalg.eigvals(Acl)),
        eig_A_LC=srt(np.linalg.eigvals(A - L @ C)),
        eig_AI_BKI=srt(np.linalg.eigvals(A_I - B_I @ K_I)),
        eig_hgo=srt(np.linalg.eigvals(BRUNOVSKY_A - G @ BRUNOVSKY_C)),
        weights={"eps": eps, "a1": a1, "a2": a2},
    )
