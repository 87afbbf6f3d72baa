"""The linear tail of a run: once the loop is near its end equilibrium and nothing changes any more, its state at
the horizon T from the loop's exact linearisation there, instead of integrating to T (studies' finish
"predict").

It runs once per study run (Table 5.1: ~7 800 times), on 8 x 8 matrices where numpy's per-call overhead is the
cost: the time grid of the input check is made once per horizon, the eigenbasis's condition number is decided by
a bound from its inverse (exact: the SVD only where the bound cannot decide), and the inverse then gives the
modal coordinates (issue 24: 0.39 -> ~0.2 ms a call, every decision as before)."""
from __future__ import annotations

import math
import threading

import numpy as np

from tuvgen import defaults
from tuvgen.loop.vectors import CONTROLLER_DATA
from tuvgen.model.state import state_size

COND_MAX = 1e8  # an eigenbasis at least this ill-conditioned (2-norm) is near-defective: simulate on
_U_LIMIT = CONTROLLER_DATA.slice("u_limit").start
_GRIDS: dict = {}  # horizon h [s] -> the input check's time grid (a study's tails share a few horizons)
_GRIDS_LOCK = threading.Lock()


def time_grid(h: float) -> np.ndarray:
    """The input check's grid over the remaining horizon h [s]: 0, then 60 points geometric from min(10 ms, h/2)
    to h (ends at h exactly); cached by h (read-only)."""
    g = _GRIDS.get(h)
    if g is None:
        g = np.concatenate([[0.0], np.geomspace(min(0.01, h / 2), h, 60)])
        g.flags.writeable = False
        with _GRIDS_LOCK:
            if len(_GRIDS) >= 4096:  # a study's horizons are a few; anything else is bounded
                _GRIDS.clear()
            _GRIDS[h] = g
    return g


def near_defective(V: np.ndarray, Vi: np.ndarray) -> bool:
    """cond_2(V) >= COND_MAX, decided from V and its inverse Vi (both (m, m)): cond_1 = |V|_1 |Vi|_1 bounds
    cond_2 within a factor m either way (|A|_2 <= sqrt(m) |A|_1 and |A|_1 <= sqrt(m) |A|_2), so the SVD
    (np.linalg.cond) is needed only when cond_1 is within that factor of COND_MAX."""
    m = V.shape[0]
    c1 = float(np.abs(V).sum(axis=0).max()) * float(np.abs(Vi).sum(axis=0).max())
    if not math.isfinite(c1):
        return True
    if c1 * m < COND_MAX:
        return False
    if c1 >= COND_MAX * m:
        return True
    return bool(np.linalg.cond(V) >= COND_MAX)


def predict_tail(jac, du, n: int, s, t, args, T):
    """The loop state at T from s at t by the loop's exact linearisation about its equilibrium:
    s(T) = s_eq + expm(J (T - t)) (s - s_eq), with s_eq found by Newton from s and J the Jacobian
    of the compiled loop there: jac(s, t, *args) -> (J, sdot) and du(s, t, *args) -> (du/ds, u) the loop's
    compiled functions (tuvgen.loop.engine.Simulator's), n the plant order, args = (pp, pc, c, e) the run's
    parameters, controller data and environment, T [s] the horizon. The neglected terms are O(|s - s_eq|^2);
    tests compare this with the full simulation. None when Newton fails, J is not Hurwitz or its eigenbasis is near-defective
    (cond >= 1e8; then we simulate on)."""
    se = np.array(s, float)
    solve = np.linalg.solve
    for _ in range(10):
        J, f = jac(se, t, *args)  # new arrays (CFunction), J (ns, ns)
        f = f.ravel()
        # 1e-9: the residual stalls at ~1e-10 (rounding through the saturation and arccos clips);
        # its effect on x(T) is below 1e-9 / |slowest pole| ~ 1e-7, far under the 1e-4 criterion
        if np.abs(f).max() < 1e-9:
            break
        try:
            se = se - solve(J, f)
        except np.linalg.LinAlgError:
            return None
    else:
        return None
    nx = state_size(n)  # the equilibrium Newton found must be the plant's nearby one
    if np.abs(se[:nx] - s[:nx]).max() > 10 * defaults.PREDICT_RADIUS:
        return None
    lam, V = np.linalg.eig(J)  # s(tau) - s_eq = V exp(lam tau) V^-1 (s - s_eq)
    if lam.real.max() >= 0:  # unstable: simulate on
        return None
    try:
        Vi = np.linalg.inv(V)
    except np.linalg.LinAlgError:  # a singular basis: defective
        return None
    if near_defective(V, Vi):  # a near-defective basis: simulate on
        return None
    # the prediction is linear only if the wings stay off their limit along it: check the applied
    # input u(s) ~ u(s_eq) + Du (s - s_eq) on a time grid of the remaining horizon (90 % of the limit)
    Du, u_eq = du(se, t, *args)
    lim = 0.9 * float(np.asarray(args[2])[_U_LIMIT])
    taus = time_grid(max(T - t, 1e-9))
    a = Vi @ (s - se)  # the modal coordinates, on the whole grid at once
    ds = (np.exp(np.outer(taus, lam)) * a) @ V.T
    if np.abs(u_eq.ravel() + ds.real @ Du.T).max() > lim:
        return None
    # x(T) on the same eigenbasis: the grid's last point is T - t (scipy's expm of J (T - t) cost ~10 ms here)
    return {"t": float(t), "s_T": se + ds[-1].real, "s_eq": se}
