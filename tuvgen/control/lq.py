"""LQ and LQI gains (continuous Riccati equation) and the closed loop's Lyapunov matrix P."""
from __future__ import annotations

import numpy as np

from tuvgen import defaults
from tuvgen.errors import DesignError

MAX_WEIGHT = 1e12  # the largest entry of a design weight


def check_weight(M, name, definite=True) -> np.ndarray:
    """M as a symmetric positive (semi)definite matrix, or DesignError naming it."""
    M = np.atleast_2d(np.asarray(M, dtype=float))
    if M.shape[0] != M.shape[1] or not np.all(np.isfinite(M)) or not np.allclose(M, M.T):
        raise DesignError(f"weight {name} must be a finite symmetric square matrix, got shape {M.shape}")
    big = float(np.max(np.abs(M))) if M.size else 0.0
    if big > MAX_WEIGHT:  # the Riccati solver's Schur form fails with a warning, not a word about the weight
        raise DesignError(f"weight {name} has an entry {big:g}, beyond {MAX_WEIGHT:g}: no Riccati solution in double "
                          f"precision; scale the weights (only their ratios matter)")
    ev = np.linalg.eigvalsh(M)
    if definite and ev.min() <= 0:
        raise DesignError(f"weight {name} must be positive definite (smallest eigenvalue {ev.min():.3g})")
    if not definite and ev.min() < -1e-12:
        raise DesignError(f"weight {name} must be positive semidefinite (smallest eigenvalue {ev.min():.3g})")
    return M


def lq(A, B, Q=None, R=None):
    """(K, S): K = R^-1 B^T S, S the stabilising solution of A^T S + S A - S B R^-1 B^T S + Q = 0.

    A (nx, nx), B (nx, m); Q (nx, nx) default I, R (m, m) default I."""
    n, m = B.shape
    Q = check_weight(defaults.Q(n) if Q is None else Q, "Q", definite=False)
    R = check_weight(np.eye(m) if R is None else R, "R")
    if Q.shape[0] != n or R.shape[0] != m:
        raise DesignError(f"weights must be Q {n}x{n} and R {m}x{m}, got {Q.shape} and {R.shape}")
    import scipy.linalg as sla  # on first use: its import is ~0.2 s of a cached run's start (the design cache)
    try:
        S = sla.solve_continuous_are(A, B, Q, R)
    except (np.linalg.LinAlgError, ValueError) as exc:
        raise DesignError(f"Riccati equation has no stabilising solution: {exc}") from None
    K = np.linalg.solve(R, B.T @ S)
    return K, S


def lyapunov_P(A_cl):
    """P with P A_cl + A_cl^T P = -I (the Lyapunov matrix of the closed loop)."""
    import scipy.linalg as sla
    return sla.solve_continuous_lyapunov(A_cl.T, -np.eye(A_cl.shape[0]))


def lqi_augment(A, B, C):
    """(A_I, B_I) of the LQI's augmented system w_I = (w, w_e), w_e_dot = r - y:
    A_I = [[A, 0], [-C, 0]], B_I = [B; 0]."""
    n, m = B.shape
    p = C.shape[0]
    return np.block([[A, np.zeros((n, p))], [-C, np.zeros((p, p))]]), np.vstack([B, np.zeros((p, m))])


def lqi(A, B, C, Q_I=None, R_I=None):
    """(K_I, A_I, B_I): LQI on w_I = (w, w_e), w_e_dot = r - y: A_I = [[A, 0], [-C, 0]], B_I = [B; 0].

    Q_I default I (nx + 2), R_I default diag(40, 1) (defaults.R_I)."""
    n = B.shape[0]
    A_I, B_I = lqi_augment(A, B, C)
    Q_I = defaults.Q_I(n) if Q_I is None else Q_I
    R_I = defaults.R_I() if R_I is None else R_I
    K_I, _ = lq(A_I, B_I, Q_I, R_I)
    return K_I, A_I, B_I
