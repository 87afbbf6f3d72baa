"""The linear tail of a run: once the loop is near its end equilibrium and nothing changes any more, its state at
the horizon T from the loop's exact linearisation there, instead of integrating to T (studies' finish
"predict")."""
from __future__ import annotations

import numpy as np

from tuvgen import defaults
from tuvgen.loop.vectors import CONTROLLER_DATA
from tuvgen.model.state import state_size


def predict_tail(jac, du, n: int, s, t, args, T):
    """The loop state at T from s at t by the loop's exact linearisation about its equilibrium:
    s(T) = s_eq + expm(J (T - t)) (s - s_eq), with s_eq found by Newton from s and J the Jacobian
    of the compiled loop there: jac(s, t, *args) -> (J, sdot) and du(s, t, *args) -> (du/ds, u) the loop's
    compiled functions (tuvgen.loop.engine.Simulator's), n the plant order, args = (pp, pc, c, e) the run's
    parameters, controller data and environment, T [s] the horizon. The neglected terms are O(|s - s_eq|^2);
    tests compare this with the full simulation. None when Newton fails, J is not Hurwitz or its eigenbasis is near-defective
    (cond >= 1e8; then we simulate on)."""
    se = np.array(s, float)
    for _ in range(10):
        J, f = (np.array(v) for v in jac(se, t, *args))
        f = f.ravel()
        # 1e-9: the residual stalls at ~1e-10 (rounding through the saturation and arccos clips);
        # its effect on x(T) is below 1e-9 / |slowest pole| ~ 1e-7, far under the 1e-4 criterion
        if np.max(np.abs(f)) < 1e-9:
            break
        try:
            se = se - np.linalg.solve(J, f)
        except np.linalg.LinAlgError:
            return None
    else:
        return None
    nx = state_size(n)  # the equilibrium Newton found must be the plant's nearby one
    if np.max(np.abs(se[:nx] - s[:nx])) > 10 * defaults.PREDICT_RADIUS:
        return None
    lam, V = np.linalg.eig(J)  # s(tau) - s_eq = V exp(lam tau) V^-1 (s - s_eq)
    if np.max(lam.real) >= 0 or np.linalg.cond(V) >= 1e8:  # unstable, or a near-defective basis: simulate on
        return None
    # the prediction is linear only if the wings stay off their limit along it: check the applied
    # input u(s) ~ u(s_eq) + Du (s - s_eq) on a time grid of the remaining horizon (90 % of the limit)
    Du, u_eq = (np.array(v) for v in du(se, t, *args))
    lim = 0.9 * float(CONTROLLER_DATA.get(args[2], "u_limit"))
    h = max(T - t, 1e-9)
    taus = np.concatenate([[0.0], np.geomspace(min(0.01, h / 2), h, 60)])  # ends at T - t exactly
    a = np.linalg.solve(V, (s - se).astype(complex))  # on the whole grid at once
    ds = (np.exp(np.outer(taus, lam)) * a) @ V.T
    if np.max(np.abs(u_eq.ravel()[None, :] + ds.real @ Du.T)) > lim:
        return None
    # x(T) on the same eigenbasis: the grid's last point is T - t (scipy's expm of J (T - t) cost ~10 ms here)
    return {"t": float(t), "s_T": se + ds[-1].real, "s_eq": se}
