"""tuvgen.identify(params, n, records, fit): fit parameters to records, with intervals and a validation.

    res = tuvgen.identify(tuvgen.case("C2"), 1, [read_record("tow.csv")], ["CL_m1", "CL_t1", "x_g"])
    res.estimates, res.ci95, res.unidentifiable, res.residual_rms
    res.to_params()                     # a tuvgen.Params for every other tool
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from tuvgen.errors import ParameterError
from tuvgen.identify import fit as _fit
from tuvgen.identify import stats as _stats
from tuvgen.identify.record import Record, read_record
from tuvgen.identify.result import IdentResult, Validation
from tuvgen.identify.shooting import ENV_NAMES
from tuvgen.model import params as _params

# named groups of parameters to fit (the hydrodynamic force coefficients of the vehicle and the cable, the added masses,
# the centres and lever arms, the current)
GROUPS = {
    "hydro": [k for k in _params.HYDRO_FORCE if k not in ("Cd_n", "Cd_t")],
    "wings": ["CD_m1", "CD_m2", "CL_m1", "CL_m2", "CD_t1", "CD_t2", "CL_t1"],
    "added-mass": ["a_v11", "a_v13", "a_v22", "a_v23", "a_v33"],
    "centres": ["x_g", "z_g", "x_b", "CM"],
    "current": ["c0"],
}


def parse_fit(text: str):
    """'CL_m1,CL_t1:100:400,hydro' -> names, bounds {name: (low, high)} (SI; a group expands to its members)."""
    names, bounds = [], {}
    for item in [s.strip() for s in str(text).split(",") if s.strip()]:
        parts = item.split(":")
        if parts[0] in GROUPS and len(parts) == 1:
            names += [k for k in GROUPS[parts[0]] if k not in names]
            continue
        if parts[0] not in _params.INDEX:
            raise ParameterError(f"fit: unknown parameter or group {parts[0]!r}; parameters: "
                                 f"{', '.join(_params.NAMES)}; groups: {', '.join(GROUPS)}", field="fit")
        if parts[0] in ENV_NAMES:
            raise ParameterError(f"fit {parts[0]}: the towing speed and the heave are the run's conditions (the "
                                 f"record's v0_m_s and z0_m columns), not vehicle parameters; leave it out",
                                 field="fit")
        if len(parts) not in (1, 3):
            raise ParameterError(f"fit item {item!r}: give NAME or NAME:LOW:HIGH (SI units)", field="fit")
        if len(parts) == 3:
            try:
                lo, hi = float(parts[1]), float(parts[2])
            except ValueError:
                raise ParameterError(f"fit item {item!r}: the bounds must be numbers (SI units)", field="fit") from None
            if not lo < hi:
                raise ParameterError(f"fit item {item!r}: the low bound must be below the high one", field="fit")
            bounds[parts[0]] = (lo, hi)
        if parts[0] not in names:
            names.append(parts[0])
    if not names:
        raise ParameterError("fit names no parameter; give e.g. CL_m1,CL_t1,x_g or a group: " + ", ".join(GROUPS),
                             field="fit")
    return names, bounds


@dataclass(frozen=True)
class Shooting:
    """How the records are explained (the fit's model of them): windows of `window` seconds, each replayed from its
    own fitted state (multiple shooting); the order-n model of cable option `cable` with `substeps` RK4 steps per
    sample; with `tension`, the records' tension1_N (the cable's link at the tow point [N]) as a third channel."""

    window: float = 1.0
    cable: str = "dissertation,lumped"
    substeps: int = 1
    tension: bool = False


def _records(records) -> list:
    out = []
    for r in _fit.records_or_one(records):
        out.append(r if isinstance(r, Record) else read_record(r))
    return out


def fit_states(params, n: int, records, names, shooting: Shooting = Shooting(), sigma=None):
    """The records explained with the parameters fixed (only each window's state fitted, as `shooting` says):
    (problem, S, rms); sigma the sensor noise (default: estimated from the records)."""
    records = _records(records)
    sh = shooting
    prob = _fit.make_problem(params, n, records, names, window_s=sh.window, cable=sh.cable, substeps=sh.substeps,
                             bounds={k: (-math.inf, math.inf) for k in names}, tension=sh.tension)
    th = prob.p0[list(prob.fit)]
    w = _fit.weights(prob, _fit.noise_from_differences(records, sh.tension) if sigma is None else sigma)
    S = _fit.initial_states(prob, th)
    for frac in (0.25, 1.0):  # the fit's own continuation in the horizon (identify)
        S = _fit.solve_states(prob, th, S, w * _fit.horizon_mask(prob, frac), continuation=False)
    return prob, S, _fit.channel_rms(prob, th, S)


def identify(params, n: int, records, fit, *, bounds=None, shooting: Shooting = Shooting(), sigma=None,
             validate=(), profile="auto", max_iter: int = 60, start: bool = True) -> IdentResult:
    """Fit the parameters `fit` of the order-n model to the records, from `params`.

    Parameters
    ----------
    params : tuvgen.Params, the starting values (every parameter not fitted stays at its value).
    n : the model's cable segments.
    records : a Record, a record CSV path, or a list of them (fitted together, one theta).
    fit : parameter names (or a text: names, NAME:LOW:HIGH, groups of GROUPS, as parse_fit reads it).
    bounds : {name: (low, high)} in SI (default: fit.default_bounds).
    shooting : how the records are explained (Shooting: the window [s], the cable option, the RK4 steps per
        sample, the tension channel).
    sigma : the sensor noise (depth [m], attitude [rad] [, tension [N]]); default: estimated from the residuals.
    validate : held-out records (Records or paths) predicted with the start and with the fitted parameters.
    profile : names to check by the profile likelihood, "auto" (the identifiable ones, at most 4) or None.
    start : also explain the records with the starting parameters (start_rms; one more pass of the windows).
    """
    if isinstance(fit, str):
        fit, more = parse_fit(fit)
        bounds = {**more, **(bounds or {})}
    records = _records(records)
    if not isinstance(shooting, Shooting):
        raise ParameterError(f"shooting must be a tuvgen.identify.Shooting, got {type(shooting).__name__}",
                             field="shooting")
    tension = shooting.tension
    prob = _fit.make_problem(params, n, records, fit, bounds=bounds, window_s=shooting.window, cable=shooting.cable,
                             substeps=shooting.substeps, tension=tension)
    th0 = prob.p0[list(prob.fit)]
    sig = np.asarray(_fit.noise_from_differences(records, tension) if sigma is None else sigma, float)
    if sig.size != prob.win.ny:
        raise ParameterError(f"the noise needs {prob.win.ny} values (depth [m], attitude [rad]"
                             f"{', tension [N]' if tension else ''}), got {sig.size}")
    S0 = _fit.initial_states(prob, th0)
    w = _fit.weights(prob, sig)
    # continuation in the horizon: parameters and states fitted to the first quarter of every window, then to
    # all of it; a short horizon is nearly linear in the state (an unstable replay has not yet grown), so the
    # start need not be close
    th, it, S = th0, 0, S0
    for frac in (0.25, 1.0):
        wf = w * _fit.horizon_mask(prob, frac)
        S = _fit.solve_states(prob, th, S, wf, continuation=False)
        th, S, cost, k, conv = _fit.solve(prob, th, S, wf, max_iter=max_iter)
        it += k
    if sigma is None:  # the noise from the residuals; the fit again with those weights where they changed
        new = _fit.residual_sigma(prob, th, S)
        changed = np.max(np.abs(new / sig - 1)) > 0.1
        sig = new
        if changed:
            th, S, cost, it2, conv = _fit.solve(prob, th, S, _fit.weights(prob, sig), max_iter=max_iter)
            it += it2
    start_rms = None
    if start:  # the starting parameters' own best fit (each window's state), for the report
        _, _, start_rms = fit_states(params, n, records, prob.names, shooting, sigma=sig)
    w = _fit.weights(prob, sig)
    cost = sum(float(e[0] @ e[0]) for e in _fit.evaluate(prob, th, S, w, jac=False))  # with the final weights
    F = _stats.information(prob, th, S, w)
    an = _stats.analyse(prob.names, th, prob.scale, F)
    # an estimate on its bound is not a stationary point: its Fisher interval means nothing, so it has none
    at_bound = [k for k, v, lo, hi in zip(prob.names, th, prob.lower, prob.upper) if v <= lo or v >= hi]
    for k in at_bound:
        an["ci95"][k] = None
    prof = {}
    names_p = ([k for k in prob.names if k not in an["unidentifiable"]][:4] if profile == "auto"
               else list(profile or ()))
    for k in names_p:
        i = prob.names.index(k)
        if an["ci95"].get(k) is None or k in at_bound:
            continue
        ci, at = _stats.profile(prob, th, S, w, cost, i, an["std"][k])
        prof[k] = {"ci95": ci, "delta_chi2_at_fisher": at}
    rms = _fit.channel_rms(prob, th, S)
    res = IdentResult(
        names=prob.names, start={k: float(v) for k, v in zip(prob.names, th0)},
        estimates={k: float(v) for k, v in zip(prob.names, th)}, std=an["std"], ci95=an["ci95"],
        correlation=an["correlation"], unidentifiable=an["unidentifiable"], eigen=an["eigen"],
        condition=an["condition"], residual_rms=[tuple(map(float, r)) for r in rms],
        start_rms=[] if start_rms is None else [tuple(map(float, r)) for r in start_rms], sigma=tuple(map(float, sig)), cost=float(cost),
        iterations=it, converged=bool(conv), windows=len(S), window_s=prob.win.K * prob.win.h, n=int(n),
        records=[r.name for r in records], params=params, profile=prof, residuals=_residuals(prob, th, S),
        at_bound=at_bound, tension=bool(tension))
    for v in _records(validate):
        res.validation.append(validation(res, v, shooting))
    return res


def validation(res: IdentResult, record, shooting: Shooting = Shooting()) -> Validation:
    """The held-out record explained by the starting and by the fitted parameters (window states fitted alone,
    the same way for both, as `shooting` says with the fit's own tension channel): RMS depth [m] and attitude
    [rad] errors."""
    rec = _records(record)[0]
    sh = dataclasses.replace(shooting, tension=res.tension)
    _, _, a = fit_states(res.params, res.n, [rec], res.names, sh, sigma=res.sigma)
    _, _, b = fit_states(res.to_params(), res.n, [rec], res.names, sh, sigma=res.sigma)
    return Validation(rec.name, tuple(map(float, a[0])), tuple(map(float, b[0])))


def _residuals(prob, theta, S) -> list:
    """Per record (t, r (N, ny)) of the windows' unweighted residuals."""
    ny = prob.win.ny
    ev = _fit.evaluate(prob, theta, S, np.ones(ny * (prob.win.K + 1)), jac=False)
    out = [([], []) for _ in prob.records]
    for (r,), o, t in zip(ev, prob.owner, prob.T):
        out[o][0].append(t)
        out[o][1].append(r.reshape(-1, ny))
    return [(np.concatenate(t), np.vstack(r)) for t, r in out]
