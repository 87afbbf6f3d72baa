"""Output-error fit of chosen parameters to records by multiple shooting on the generated model.

Each record is cut into windows of K sample intervals (``window`` seconds); each window has its own free
initial state s_j (nx = 2n + 2 unknowns) and is predicted from it by the compiled window (shooting.py) under the
recorded wing angles. The unknowns are the fitted parameters theta (shared by every window and record) and the
s_j; the cost is the sum over every sample of ((y_pred - y_meas) / sigma)^2 with sigma the per-channel sensor noise.
The windows are not tied to each other: a vehicle that is open-loop unstable in pitch (pole about +3.45 1/s on
C2) cannot be replayed over a long record from one initial state, while a 1 s window (the default) amplifies a
state error by e^3.45 ~ 30 only; and unmodelled disturbances (waves, gusts, a richer cable) only cost each
window its own state. Adjacent windows do not share a sample (each sample is used once). The fit starts on the
first quarter of every window and then takes all of it (a continuation in the horizon: a short replay is
nearly linear in its state, so a start 15 % off converges).

Gauss-Newton with Levenberg-Marquardt damping on the exact Jacobians; the block-arrow structure (each window's
state enters its own residuals only) is eliminated window by window, so a step solves one m x m system
(m fitted parameters) whatever the number of windows. The reduced normal matrix at the optimum is the Fisher
information of theta with the window states as nuisance parameters (stats.py).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from tuvgen.errors import ParameterError
from tuvgen.identify.record import Record
from tuvgen.identify.shooting import ENV_INDEX, ENV_NAMES, window
from tuvgen.model import params as _params

COUNT = [0]  # window evaluations (for measuring the cost of a fit)


@dataclass
class Problem:
    """The windows of the records for one fit: every array per window j."""

    n: int
    names: list
    fit: tuple                    # indices into p of the fitted parameters
    p0: np.ndarray                # the starting parameter vector (np,)
    scale: np.ndarray             # theta = p0[fit] + scale * delta
    lower: np.ndarray             # bounds on theta (SI)
    upper: np.ndarray
    win: object                   # the compiled shooting.Window
    U: list = field(default_factory=list)      # (2, K+1) wing angles [rad]
    E: list = field(default_factory=list)      # (5, K+1) environment
    Ym: list = field(default_factory=list)     # (2(K+1),) measured y, sample by sample
    T: list = field(default_factory=list)      # (K+1,) times [s]
    owner: list = field(default_factory=list)  # the record index of each window
    records: list = field(default_factory=list)

    @property
    def m(self) -> int:
        return len(self.fit)

    def p_of(self, theta: np.ndarray) -> np.ndarray:
        p = self.p0.copy()
        p[list(self.fit)] = theta
        return p


def default_bounds(name: str, value: float) -> tuple:
    """A positive parameter stays within 1/5 .. 5 times its start (a sign it cannot change); one that may be
    negative or zero is free."""
    spec = next(e for e in _params.SPEC if e["name"] == name)
    if spec.get("allow_negative") or value == 0:
        return (-math.inf, math.inf)
    return (0.2 * value, 5.0 * value) if value > 0 else (5.0 * value, 0.2 * value)


def make_problem(params, n: int, records, names, *, bounds=None, window_s: float = 1.0, cable="dissertation,lumped",
                 substeps: int = 1, tension: bool = False) -> Problem:
    """The windows of `records` (tuvgen.identify.Record) for fitting `names` (parameter names) of the model of
    order n, starting from `params` (tuvgen.Params); bounds {name: (low, high)} in SI (default_bounds);
    tension: also fit the records' tension of the cable's link 1 at the tow point [N] (a third channel)."""
    if not records:
        raise ParameterError("a fit needs at least one record")
    names = list(names)
    unknown = [k for k in names if k not in _params.INDEX]
    if unknown:
        raise ParameterError(f"unknown parameter(s) to fit: {', '.join(unknown)}; known: {', '.join(_params.NAMES)}")
    driven = [k for k in names if k in ENV_NAMES]
    if driven:
        raise ParameterError(f"{', '.join(driven)} are the run's conditions (the record's towing speed and heave), "
                             f"not vehicle parameters: leave them out of the fit")
    if len(set(names)) != len(names):
        raise ParameterError(f"a parameter is named twice in the fit: {', '.join(names)}")
    h = records[0].h
    for r in records:
        if abs(r.h - h) > 1e-9:
            raise ParameterError(f"records {records[0].name} and {r.name} have sample intervals {h:g} s and {r.h:g} s; "
                                 f"resample them to one interval")
    K = round(window_s / h)
    if K < 5:
        raise ParameterError(f"window {window_s:g} s is {K} sample(s) of {h:g} s; give a window of at least 5 samples",
                             field="window")
    p0 = params.vector()
    fit = tuple(_params.INDEX[k] for k in names)
    th0 = p0[list(fit)]
    scale = np.where(th0 != 0, np.abs(th0), 1.0)
    bounds = dict(bounds or {})
    lo, hi = zip(*[bounds.get(k, default_bounds(k, v)) for k, v in zip(names, th0)]) if names else ((), ())
    lo, hi = np.array(lo, float), np.array(hi, float)
    bad = [k for k, a, b, v in zip(names, lo, hi, th0) if not (a <= v <= b)]
    if bad:
        raise ParameterError(f"the starting value of {', '.join(bad)} is outside its bounds; widen them or start inside")
    if tension:
        lacking = [r.name for r in records if r.tension is None]
        if lacking:
            raise ParameterError(f"record(s) {', '.join(lacking)} have no tension1_N column; fit without the tension")
    prob = Problem(int(n), names, fit, p0, scale, lo, hi,
                   window(int(n), K, h, fit, cable=cable, substeps=substeps, tension=tension), records=list(records))
    for ri, r in enumerate(records):
        E = r.env(p0)
        M = (r.t.size - 1) // (K + 1) + (1 if (r.t.size - 1) % (K + 1) >= K else 0)
        if M < 1:
            raise ParameterError(f"window {K * h:g} s is longer than record {r.name} ({r.duration:g} s); "
                                 f"give a shorter window or a longer record", field="window")
        for j in range(M):
            k0 = j * (K + 1)
            sl = slice(k0, k0 + K + 1)
            prob.U.append(r.u[sl].T.copy())
            prob.E.append(E[:, sl].copy())
            Y = np.column_stack([r.y[sl], r.tension[sl]]) if tension else r.y[sl]
            prob.Ym.append(Y.ravel())
            prob.T.append(r.t[sl])
            prob.owner.append(ri)
    return prob


def initial_states(prob: Problem, theta: np.ndarray) -> list:
    """A first state for each window from its measurements: every cable segment at the one angle that gives
    the measured depth, the attitude as measured, rates from central differences (refined by the fit)."""
    from tuvgen.model.loader import derive_on_first_use, load_model
    n = prob.n
    out = load_model(n, backend="vm", cable=prob.win.cable, functions=("ode", "output"),
                     generate=derive_on_first_use(prob.win.cable)).f["output"]
    p = prob.p_of(theta)
    h = prob.win.h
    S = []
    for Ym, E in zip(prob.Ym, prob.E):
        Y = Ym.reshape(-1, prob.win.ny)[:, :2]
        pe = p.copy()
        pe[ENV_INDEX] = E[:, 0]

        def depth(a, att, pe=pe):
            x = np.r_[np.full(n, a), att, np.zeros(n + 1)]
            return float(np.array(out(x, pe))[0, 0])

        def depth_angle(y0):
            a = -1.0
            for _ in range(30):  # Newton on the cable angle
                d0 = depth(a, y0[1])
                dd = (depth(a + 1e-6, y0[1]) - d0) / 1e-6
                if dd == 0:
                    break
                step = (y0[0] - d0) / dd
                a = float(np.clip(a + step, -1.55, 1.55))
                if abs(step) < 1e-12:
                    break
            return a

        # value and slope at the window's start from a quadratic through its first samples (noise-robust)
        j = min(max(8, round(0.3 / h)), Y.shape[0] - 1)
        tt = np.arange(j + 1) * h
        c = np.polyfit(tt, Y[:j + 1], 2)
        ydot = c[1]
        Y = Y.copy()
        Y[0] = c[2]
        a = depth_angle(Y[0])
        dd = (depth(a + 1e-6, Y[0, 1]) - depth(a, Y[0, 1])) / 1e-6
        S.append(np.r_[np.full(n, a), Y[0, 1], np.full(n, ydot[0] / dd if dd else 0.0), ydot[1]])
    return S


def evaluate(prob: Problem, theta, S, w, *, jac: bool = True):
    """Weighted residuals of every window at (theta, S): list of (r_j, Js_j, Jt_j) with Jt by delta (scaled)."""
    p = prob.p_of(theta)
    out = []
    with np.errstate(over="ignore", invalid="ignore"):  # a diverging trial is an infinite cost, rejected
        for j, s in enumerate(S):
            COUNT[0] += 1
            Y, Ys, Yp = prob.win(s, p, prob.U[j], prob.E[j])
            r = w * (Y.ravel() - prob.Ym[j])
            out.append((r, w[:, None] * Ys, w[:, None] * Yp * prob.scale[None, :]) if jac else (r,))
    return out


def reduced_normal(ev, mu: float = 0.0, free=None):
    """The reduced Gauss-Newton system of the windows' residuals ev (window states eliminated): H (m, m), g (m,),
    and per window (A_j^-1, B_j, a_j) for the back-substitution; mu the Levenberg-Marquardt damping."""
    m = ev[0][2].shape[1]
    H, g, blocks = np.zeros((m, m)), np.zeros(m), []
    for r, Js, Jt in ev:
        A = Js.T @ Js
        A = A + mu * np.diag(np.diag(A)) + 1e-14 * np.trace(A) * np.eye(A.shape[0])
        Ai = np.linalg.inv(A)
        B, a = Js.T @ Jt, Js.T @ r
        H += Jt.T @ Jt - B.T @ Ai @ B
        g += Jt.T @ r - B.T @ Ai @ a
        blocks.append((Ai, B, a))
    if free is not None:  # parameters held (e.g. at a bound, or profiled) do not move
        fixed = ~free
        H[fixed, :] = 0
        H[:, fixed] = 0
        H[fixed, fixed] = 1.0
        g[fixed] = 0
    return H, g, blocks


def solve(prob: Problem, theta, S, w, *, max_iter: int = 60, tol: float = 1e-10, hold=None):
    """Levenberg-Marquardt on theta by variable projection: at every trial theta the windows' states are refitted
    (warm-started from the linearised prediction), so each outer step sees the cost with the best states, and
    the reduced system (the states eliminated by their Schur complement) is its Gauss-Newton model; the
    start S must be fitted states (solve_states). hold: boolean mask (m,) of parameters kept fixed.
    Returns theta, S, cost (sum of squared weighted residuals), iterations, converged."""
    theta = np.array(theta, float)
    S = [np.array(s, float) for s in S]
    free = np.ones(prob.m, bool) if hold is None else ~np.asarray(hold, bool)
    ev = evaluate(prob, theta, S, w)
    cost = sum(float(e[0] @ e[0]) for e in ev)
    mu, it, converged = 1e-4, 0, False
    if not free.any():
        return theta, S, cost, 0, True
    for it in range(1, max_iter + 1):
        H, g, blocks = reduced_normal(ev, 0.0, free)
        H = H + mu * np.diag(np.diag(H))
        try:
            d = -np.linalg.solve(H, g)
        except np.linalg.LinAlgError:
            d = -np.linalg.lstsq(H, g, rcond=None)[0]
        d[~free] = 0
        new_theta = np.clip(theta + prob.scale * d, prob.lower, prob.upper)
        d = (new_theta - theta) / prob.scale
        new_S = [s - Ai @ (a + B @ d) for s, (Ai, B, a) in zip(S, blocks)]
        try:
            new_S = solve_states(prob, new_theta, new_S, w, max_iter=2, continuation=False)
            new_ev = evaluate(prob, new_theta, new_S, w)
            with np.errstate(over="ignore", invalid="ignore"):
                new_cost = sum(float(e[0] @ e[0]) for e in new_ev)
        except (RuntimeError, np.linalg.LinAlgError):
            new_cost = math.inf
        if math.isfinite(new_cost) and new_cost <= cost:
            rel, old = (cost - new_cost) / max(cost, 1e-300), cost
            theta, S, ev, cost = new_theta, new_S, new_ev, new_cost
            mu = max(mu / 10, 1e-9)
            # a fall of the cost below 1e-4 (chi^2 units) moves the estimates by ~1 % of their standard deviation
            if rel < tol or old - cost <= 1e-4:
                converged = True
                break
        else:
            mu *= 10
            if mu > 1e8:
                converged = True  # no direction lowers the cost: a (local) minimum to working precision
                break
    return theta, S, cost, it, converged


def solve_states(prob: Problem, theta, S, w, *, max_iter: int = 60, continuation: bool = True) -> list:
    """Each window's state fitted alone with the parameters held (Levenberg-Marquardt window by window: a
    window whose replay is far off does not hold back the others). Returns the states."""
    p = prob.p_of(theta)
    out = []
    K = prob.win.K
    for j, s in enumerate(S):
        s = np.array(s, float)
        # continuation in the horizon: the first quarter of the window, then all of it, so that an
        # unstable replay from a rough start cannot lead the state astray before the near samples have fixed it
        for frac in ((0.25, 1.0) if continuation else (1.0,)):
            mask = np.repeat(np.arange(K + 1) <= frac * K, prob.win.ny)
            s = _window_lm(prob, j, p, s, w * mask, max_iter)
        out.append(s)
    return out


def _window_lm(prob: Problem, j: int, p, s, w, max_iter: int):
    """Levenberg-Marquardt on window j's state s alone (weights w, zero outside the horizon)."""
    def res(s):
        COUNT[0] += 1
        Y, Ys, _ = prob.win(s, p, prob.U[j], prob.E[j])
        return w * (Y.ravel() - prob.Ym[j]), w[:, None] * Ys
    r, Js = res(s)
    cost, mu = float(r @ r), 1e-3
    for _ in range(max_iter):
        A = Js.T @ Js
        A = A + mu * np.diag(np.diag(A)) + 1e-14 * np.trace(A) * np.eye(A.shape[0])
        try:
            with np.errstate(over="ignore", invalid="ignore"):  # a diverging trial: an infinite cost, rejected
                s_new = s - np.linalg.solve(A, Js.T @ r)
                r_new, Js_new = res(s_new)
                c_new = float(r_new @ r_new)
        except (RuntimeError, np.linalg.LinAlgError):
            c_new = math.inf
        if math.isfinite(c_new) and c_new <= cost:
            done = cost - c_new <= 1e-4  # chi^2 units
            s, r, Js, cost, mu = s_new, r_new, Js_new, c_new, max(mu / 5, 1e-9)
            if done:
                break
        else:
            mu *= 10
            if mu > 1e10:
                break
    return s


def noise_from_differences(records, tension: bool = False) -> np.ndarray:
    """A first per-channel noise level [m, rad (, N)] from the records' second differences (a smooth signal's
    are negligible at the sample rate: var(d2 y) = 6 sigma^2 for white noise); refined from the fit's residuals."""
    ys = [np.column_stack([r.y, r.tension]) if tension else r.y for r in records]
    d2 = np.vstack([np.diff(y, 2, axis=0) for y in ys])
    mad = np.median(np.abs(d2 - np.median(d2, axis=0)), axis=0) / 0.6745
    return np.maximum(mad / math.sqrt(6.0), np.array([1e-4, 1e-5, 1.0])[:d2.shape[1]])


def channel_rms(prob: Problem, theta, S) -> np.ndarray:
    """(records, ny) RMS of the unweighted residuals per record and channel [m, rad (, N)]."""
    ny = prob.win.ny
    ev = evaluate(prob, theta, S, np.ones(ny * (prob.win.K + 1)), jac=False)
    acc = np.zeros((len(prob.records), ny))
    cnt = np.zeros(len(prob.records))
    for (r,), o in zip(ev, prob.owner):
        R = r.reshape(-1, ny)
        acc[o] += (R ** 2).sum(axis=0)
        cnt[o] += R.shape[0]
    return np.sqrt(acc / np.maximum(cnt, 1)[:, None])


def horizon_mask(prob: Problem, frac: float) -> np.ndarray:
    """(ny(K+1),) 1 on the samples within the first frac of a window, else 0."""
    K = prob.win.K
    return np.repeat(np.arange(K + 1) <= frac * K, prob.win.ny).astype(float)


def weights(prob: Problem, sigma) -> np.ndarray:
    return np.tile(1.0 / np.asarray(sigma, float), prob.win.K + 1)


def residual_sigma(prob: Problem, theta, S) -> np.ndarray:
    """Per-channel noise level from the residuals, corrected for the unknowns fitted (each channel charged
    its share of the degrees of freedom)."""
    ny = prob.win.ny
    ev = evaluate(prob, theta, S, np.ones(ny * (prob.win.K + 1)), jac=False)
    R = np.vstack([e[0].reshape(-1, ny) for e in ev])
    dof = R.shape[0] - (prob.m + len(S) * prob.win.nx) / ny
    return np.sqrt((R ** 2).sum(axis=0) / max(dof, 1.0))


def records_or_one(records) -> list:
    """A list of records from one record, one path (str or os.PathLike: a single file, not its characters) or
    an iterable of them."""
    import os
    return [records] if isinstance(records, (Record, str, os.PathLike)) else list(records)
