"""The experiment designer: a wing-angle sequence that makes chosen parameters identifiable in a record length.

The vehicle is open-loop unstable in pitch, so the experiment is a closed-loop tow: the nominal LQ state
feedback holds the design point and a multisine d(t) is added to both wing commands (what a user adds to the
controller's output at sea). Each wing's multisine has equal-amplitude harmonics of 1/T over a band, Schroeder
phases (low crest factor), scaled so that |d| <= amplitude, and the total angle is saturated at the wing limit.
For each candidate band the tow is simulated (RK4 on the generated ode, the nominal parameters) and the
expected Fisher information of the chosen parameters computed from its noise-free record with the fit's own
windows (fit.py, stats.py) for the given sensor noise; the band that leaves the fewest parameters undetermined,
and among those the smallest worst relative 95 % interval, is proposed, with the intervals it predicts.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from tuvgen.identify.record import Record
from tuvgen.model.loader import DEFAULT_CABLE

BANDS = ((0.05, 0.5), (0.1, 1.0), (0.2, 2.0), (0.5, 3.0))  # [Hz] candidate bands


@dataclass
class InputDesign:
    """t (N,) [s]; d (N, 2) the wing-angle dither [rad] added to the controller's command; band [Hz];
    amplitude [rad]; predicted {name: relative 95 % half-width} (inf: not identifiable) per band tried."""

    t: np.ndarray
    d: np.ndarray
    band: tuple
    amplitude: float
    predicted: dict
    tried: dict
    record: Record

    def to_dict(self) -> dict:
        """JSON form: an undeterminable parameter's relative half-width is null (not Infinity)."""
        def rel(d):
            return {k: (float(v) if math.isfinite(v) else None) for k, v in d.items()}
        return {"band_hz": list(self.band), "amplitude_deg": math.degrees(self.amplitude),
                "T": float(self.t[-1]), "predicted_relative_ci95": rel(self.predicted),
                "tried": {f"{a:g}-{b:g} Hz": rel(v) for (a, b), v in self.tried.items()}}


def multisine(T: float, h: float, band, amplitude: float, seed: int = 0) -> tuple:
    """(t (N,), d (N, 2)): two multisines of the harmonics k/T in band [Hz], Schroeder phases (the second wing's
    harmonics interleaved with the first's, so that the two are uncorrelated), peak |d| = amplitude [rad]."""
    t = np.arange(0.0, T + 1e-9, h)
    ks = [k for k in range(1, int(band[1] * T) + 1) if k / T >= band[0]]
    if len(ks) < 2:
        ks = [1, 2]
    d = np.zeros((t.size, 2))
    for c in range(2):
        mine = ks[c::2] or ks
        M = len(mine)
        for i, k in enumerate(mine):
            phase = -math.pi * i * (i + 1) / M + seed
            d[:, c] += np.cos(2 * math.pi * k / T * t + phase)
        d[:, c] *= amplitude / max(np.max(np.abs(d[:, c])), 1e-12)
    return t, d


def dithered_record(params, n: int, t, d, *, u_limit: float = math.radians(30.0), cable=DEFAULT_CABLE) -> tuple:
    """The tow under the nominal LQ state feedback with d added to the wings: (Record, states X (N, nx)),
    RK4 with two steps per sample."""
    import casadi as ca

    from tuvgen.control.design import design
    from tuvgen.model.equilibrium import find_equilibrium
    from tuvgen.model.loader import derive_on_first_use, load_model
    eq1 = find_equilibrium(params, 1)
    K = design(eq1).K
    eq = (find_equilibrium(params, n, cable=cable, generate=derive_on_first_use(cable))
          if (n != 1 or cable != DEFAULT_CABLE) else eq1)
    f = load_model(n, backend="vm", cable=cable, functions=("ode", "output"), generate=derive_on_first_use(cable)).f
    p = params.vector()
    x, dd = ca.SX.sym("x", eq.x.size), ca.SX.sym("d", 2)
    # the n = 1 design's feedback on the vehicle's (last segment, attitude) deviations
    nx = eq.x.size
    idx = [n - 1, n, nx - 2, nx - 1]
    w = ca.vertcat(*[x[i] - eq.x[i] for i in idx])
    u = ca.fmin(ca.fmax(ca.DM(eq.u) - ca.DM(K) @ w + dd, -u_limit), u_limit)
    uf = ca.Function("u", [x, dd], [u])
    h = float(t[1] - t[0])
    xk, da, db = ca.SX.sym("xk", nx), ca.SX.sym("da", 2), ca.SX.sym("db", 2)
    xs = xk
    for i in range(2):
        a0, a1 = i / 2, (i + 1) / 2
        g = lambda xx, a: f["ode"](xx, uf(xx, (1 - a) * da + a * db), p)
        k1 = g(xs, a0)
        k2 = g(xs + h / 4 * k1, (a0 + a1) / 2)
        k3 = g(xs + h / 4 * k2, (a0 + a1) / 2)
        k4 = g(xs + h / 2 * k3, a1)
        xs = xs + h / 12 * (k1 + 2 * k2 + 2 * k3 + k4)
    step = ca.Function("step", [xk, da, db], [xs]).mapaccum("steps", t.size - 1)
    X = np.array(step(eq.x, d[:-1].T, d[1:].T)).T
    X = np.vstack([eq.x, X])
    U = np.array(uf.map(t.size)(X.T, d.T)).T
    Y = np.array(f["output"].map(t.size)(X.T, ca.repmat(p, 1, t.size))).T
    return Record(t, U, Y, name="designed input"), X


def expected_intervals(params, n: int, rec: Record, X, names, sigma, *, window: float = 1.0,
                       cable=DEFAULT_CABLE) -> dict:
    """{name: relative 95 % half-width} the fit of `names` would give on rec with white noise sigma (depth [m],
    attitude [rad]) (inf where the record cannot determine it)."""
    from tuvgen.identify import fit as _fit
    from tuvgen.identify import stats as _stats
    prob = _fit.make_problem(params, n, [rec], names, window_s=window, cable=cable)
    K = prob.win.K
    S = [X[j * (K + 1)] for j in range(len(prob.U))]
    th = prob.p0[list(prob.fit)]
    an = _stats.analyse(names, th, prob.scale, _stats.information(prob, th, S, _fit.weights(prob, sigma)))
    return {k: (math.inf if an["ci95"][k] is None else _stats.Z95 * an["std"][k] / max(abs(v), 1e-300))
            for k, v in zip(names, th)}


DITHER = math.radians(5.0)             # [rad] default peak dither
NOISE = (0.02, math.radians(0.1))      # default sensor noise (depth [m], attitude [rad])


def design_input(params, n: int, names, *, T: float = 60.0, amplitude: float = DITHER, sigma=NOISE, bands=BANDS,
                 window: float = 1.0, h: float = 0.02, cable=DEFAULT_CABLE) -> InputDesign:
    """Propose the multisine band (of `bands` [Hz]) that best determines `names` in a T-second closed-loop
    tow with a dither of `amplitude` [rad] on both wings; sigma the sensor noise (depth [m], attitude [rad])."""
    best, tried = None, {}
    for band in bands:
        t, d = multisine(T, h, band, amplitude)
        rec, X = dithered_record(params, n, t, d, cable=cable)
        if not np.all(np.isfinite(X)) or np.max(np.abs(X[:, n])) > math.radians(45):
            tried[band] = {k: math.inf for k in names}  # the tow does not hold: not an experiment to run
            continue
        pred = expected_intervals(params, n, rec, X, names, sigma, window=window, cable=cable)
        tried[band] = pred
        # fewest undeterminable parameters first, then the smallest worst interval among the others
        finite = [v for v in pred.values() if math.isfinite(v)]
        worst = (len(pred) - len(finite), max(finite, default=0.0))
        if best is None or worst < best[0]:
            best = (worst, band, t, d, pred, rec)
    if best is None:
        from tuvgen.errors import ParameterError
        raise ParameterError("no band holds the vehicle within +-45 deg at this amplitude; give a smaller one",
                             field="amplitude")
    _, band, t, d, pred, rec = best
    return InputDesign(t, d, band, amplitude, pred, tried, rec)
