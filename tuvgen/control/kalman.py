"""Steady-state Kalman gain of controller B (process noise on the input channels, G = B)."""
from __future__ import annotations

import numpy as np

from tuvgen import defaults
from tuvgen.control.lq import check_weight
from tuvgen.errors import DesignError


def kalman(A, B, C, Q_l=None, R_l=None):
    """(L, P_l): L = P_l C^T R_l^-1, P_l A^T + A P_l - P_l C^T R_l^-1 C P_l + B Q_l B^T = 0.

    The convention of python-control's lqe(A, G, C, QN, RN) with G = B (model.md, Reading 10);
    Q_l (2, 2) and R_l (2, 2) default I."""
    Q_l = check_weight(defaults.Q_L() if Q_l is None else Q_l, "Q_l", definite=False)
    R_l = check_weight(defaults.R_L() if R_l is None else R_l, "R_l")
    import scipy.linalg as sla  # on first use (a cached design never imports it)
    try:
        P_l = sla.solve_continuous_are(A.T, C.T, B @ Q_l @ B.T, R_l)
    except (np.linalg.LinAlgError, ValueError) as exc:
        raise DesignError(f"filter Riccati equation has no stabilising solution: {exc}") from None
    return P_l @ C.T @ np.linalg.inv(R_l), P_l
