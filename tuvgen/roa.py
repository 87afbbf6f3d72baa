"""Region-of-attraction estimates (chapter 4): python -m tuvgen.roa.

Slow system: w_dot = f_c(w) = f(x* + w, u* - K w) (LQ state feedback, n = 1, no saturation), W = w^T P w
with P (A - BK) + (A - BK)^T P = -I. D1 is a hyper-rhombus Rh(p) = {sum |w_i| / p_i <= 1} on which
W_dot <= -beta3 |w|^2 must hold. Estimates (control.md):
  conventional  r_w = 1/sqrt(sum 1/p_i^2), mu0 = lambda_min(P) r_w^2
  scaled        mu0' = min over the 16 facets a^T w = 1 of 1/(a^T P^-1 a)  (the largest W level set in D1)
  Omega_1' = {W <= 0.9 mu0}, shown by its axis intercepts sqrt(0.9 mu0 / P_ii) (deg, deg/s).

The D1 check, two ways:
  coarse  our reading of the dissertation's search: the condition on a lattice of the rhombus's boundary
          (s_i multiples of 1/10, sum |s_i| = 1); it misses interior violations
  dense   the condition on 8 axis rays x 400 radii plus random rays (uniform on the l1 sphere) x 40 radii
          throughout the rhombus; the honest D1 shrinks the printed one axis by axis until it holds

Beyond the dissertation: a sampled, simulation-checked level c_sim: the largest W level (bisection)
whose boundary samples (N random directions) all converge in the nonlinear, saturated closed loop;
with N successes the failing fraction of that boundary is below 3/N at 95 % confidence (rule of three).
"""
from __future__ import annotations

import argparse
import itertools
import math
import sys

import casadi as ca
import numpy as np

from tuvgen.cli import add_model_options, dump_json, resolve_params, run
from tuvgen.design import design
from tuvgen.equilibrium import EquilibriumError, find_equilibrium
from tuvgen.model import load_model
from tuvgen.params import CASES, ParameterError

PROG = "python -m tuvgen.roa"
DEG = np.array([math.pi / 180] * 4)
D1_PUBLISHED_C2_DEG = [28.3, 7.6, 0.4, 28.3]


class SlowSystem:
    """The LQ state-feedback closed loop about the CEP and its Lyapunov function W = w^T P w."""

    def __init__(self, params, beta3=1e-4):
        eq = find_equilibrium(params, 1)
        if not eq.success:
            raise EquilibriumError(eq.message)
        self.params, self.eq = params, eq
        self.d = design(eq, params)
        self.P, self.K = self.d.P, self.d.K
        ev = np.linalg.eigvalsh(self.P)
        self.beta1, self.beta2 = float(ev[0]), float(ev[-1])
        self.beta3, self.beta4 = beta3, 2 * float(ev[-1])
        f = load_model(1, backend="vm").f["ode"]
        w = ca.SX.sym("w", 4)
        p = ca.DM(params.vector())
        xdot = f(eq.x + w, eq.u - ca.mtimes(ca.DM(self.K), w), p)
        wdot = 2 * ca.mtimes(w.T, ca.mtimes(ca.DM(self.P), xdot))
        g = wdot + beta3 * ca.sumsqr(w)  # must be <= 0 on D1
        self._g = ca.Function("g", [w], [g])
        self._maps = {}

    def g(self, W):
        """W_dot + beta3 |w|^2 at the points W (N, 4) [rad, rad/s]."""
        W = np.atleast_2d(W)
        n = W.shape[0]
        if n not in self._maps:
            self._maps[n] = self._g.map(n)
        return np.array(self._maps[n](W.T)).ravel()


def rhombus_boundary_lattice(p, div=10):
    """Points of Rh(p)'s boundary with s_i multiples of 1/div and sum |s_i| = 1."""
    pts = []
    for k in itertools.product(range(div + 1), repeat=3):
        if sum(k) <= div:
            s = np.array([*k, div - sum(k)]) / div
            for sg in itertools.product((1, -1), repeat=4):
                pts.append(s * sg)
    return np.unique(np.array(pts), axis=0) * p


def rhombus_dense(p, n_rays=3000, n_radii=40, axis_radii=400, seed=0):
    rng = np.random.default_rng(seed)
    e = rng.exponential(size=(n_rays, 4))
    s = e / e.sum(1, keepdims=True) * rng.choice([-1, 1], size=(n_rays, 4))
    r = np.linspace(1 / n_radii, 1, n_radii)
    pts = (s[:, None, :] * r[None, :, None]).reshape(-1, 4)
    axes = np.vstack([np.eye(4), -np.eye(4)])
    ra = np.linspace(1 / axis_radii, 1, axis_radii)
    pts = np.vstack([pts, (axes[:, None, :] * ra[None, :, None]).reshape(-1, 4)])
    return pts * p


def check(sys_, p, how="dense"):
    pts = rhombus_boundary_lattice(p) if how == "coarse" else rhombus_dense(p)
    g = sys_.g(pts)
    k = int(np.argmax(g))
    return {"ok": bool(g[k] <= 0), "points": int(len(pts)), "worst_g": float(g[k]), "worst_w": pts[k]}


def honest_D1(sys_, p0, shrink=0.8, max_iter=60):
    """Shrink the rhombus axis by axis (the axis dominating the worst violation) until the dense check holds."""
    p = np.array(p0, float)
    for _ in range(max_iter):
        c = check(sys_, p)
        if c["ok"]:
            return p, c
        i = int(np.argmax(np.abs(c["worst_w"]) / p))
        p[i] *= shrink
    return None, c


def estimates(P, p):
    """(r_w, mu0 conventional, mu0' scaled) for D1 = Rh(p) [rad, rad/s]."""
    beta1 = float(np.linalg.eigvalsh(P)[0])
    r_w = 1 / math.sqrt(float(np.sum(1 / np.asarray(p) ** 2)))
    Pi = np.linalg.inv(P)
    mu_s = min(1 / float(a @ Pi @ a) for a in (np.array(sg) / p for sg in itertools.product((1, -1), repeat=4)))
    return r_w, beta1 * r_w ** 2, mu_s


def intercepts_deg(P, mu, frac=0.9):
    return [math.degrees(math.sqrt(frac * mu / P[i, i])) for i in range(4)]


def simulated_level(params, P, n_dir=32, levels=7, seed=1, c_hi=None):
    """Largest W level c whose boundary samples (n_dir directions) all converge (LQ state feedback, saturated)."""
    from tuvgen.simulate import Simulator, setup, simulate_batch
    sim, ls = Simulator(1, "lq-state"), setup("lq-state", params)
    rng = np.random.default_rng(seed)
    u = rng.normal(size=(n_dir, 4))
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    L = np.linalg.cholesky(P)  # W = |L^T w|^2
    Linv_T = np.linalg.inv(L.T)
    dirs = (Linv_T @ u.T).T  # W(dirs) = 1

    def ok(c):
        res = simulate_batch(sim, ls, math.sqrt(c) * dirs)
        return all(r.success for r in res)

    lo, hi = 0.0, c_hi or 1.0
    while ok(hi):
        lo, hi = hi, hi * 4
    for _ in range(levels):
        mid = math.sqrt(lo * hi) if lo > 0 else hi / 4
        if ok(mid):
            lo = mid
        else:
            hi = mid
    return lo, n_dir * (levels + 1)


def analyse(params, label="", d1_deg=None, simulate_region=False) -> dict:
    s = SlowSystem(params)
    out = {"case": label, "P": s.P, "beta": [s.beta1, s.beta2, s.beta3, s.beta4],
           "lambda_min_P": s.beta1, "lambda_max_P": s.beta2}
    res = {}
    candidates = {}
    if d1_deg is not None:
        candidates["printed"] = np.radians(d1_deg)
    # honest D1 from the printed C2 shape (or a generic one) shrunk until the dense check holds
    start = np.radians(d1_deg if d1_deg is not None else D1_PUBLISHED_C2_DEG)
    p_h, c_h = honest_D1(s, start)
    if p_h is not None:
        candidates["dense"] = p_h
    for name, p in candidates.items():
        r_w, mu0, mus = estimates(s.P, p)
        res[name] = {"D1_deg": [math.degrees(v) for v in p], "coarse_check": check(s, p, "coarse")["ok"],
                     "dense_check": check(s, p, "dense")["ok"], "r_w": r_w, "mu0_conventional": mu0, "mu0_scaled": mus,
                     "omega1_conventional_deg": intercepts_deg(s.P, mu0), "omega1_scaled_deg": intercepts_deg(s.P, mus)}
    main = res.get("printed") or res.get("dense")
    if main is None:
        raise ParameterError(f"{label}: no D1 found on which W_dot <= -beta3 |w|^2 holds (dense check); the estimate is empty")
    out.update({k: main[k] for k in ("D1_deg", "r_w", "mu0_conventional", "mu0_scaled", "omega1_conventional_deg",
                                       "omega1_scaled_deg")})
    out["D1_source"] = "printed (dissertation)" if "printed" in res else "dense search"
    out["estimates"] = res
    # fast system: the scaled observer error eta' = A_e eta, Lyapunov P_e
    a1, a2 = 1.4, 1.0
    I2 = np.eye(2)
    Ae = np.block([[-a1 * I2, I2], [-a2 * I2, np.zeros((2, 2))]])
    from scipy.linalg import solve_continuous_lyapunov
    Pe = solve_continuous_lyapunov(Ae.T, -np.eye(4))
    out["fast"] = {"A_e": Ae, "P_e": Pe, "eig_A_e": np.linalg.eigvals(Ae),
                   "note": "A_e Hurwitz: for eps small enough the singular-perturbation theorem gives asymptotic "
                           "stability of the output-feedback loop; beta5/beta6 bounds are not computed here"}
    if simulate_region:
        c, nruns = simulated_level(params, s.P)
        out["simulated"] = {"c_sim": c, "runs": nruns, "omega_deg": intercepts_deg(s.P, c, 1.0),
                            "confidence": f"all boundary samples converged; failing fraction < {3 / 32:.2f} at 95 %"}
    return out


def plot(results, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    r = results[0]
    P = np.asarray(r["P"])
    fig, ax = plt.subplots(figsize=(6, 5))
    th = np.linspace(0, 2 * math.pi, 400)
    P2 = P[:2, :2]  # projection on (w1, w2) with w3 = w4 = 0: the section {w^T P w <= c}
    L = np.linalg.cholesky(P2)
    for key, lab, st in (("mu0_conventional", "conventional", "-"), ("mu0_scaled", "scaled (Theorem 2)", "--")):
        c = 0.9 * r[key]
        pts = np.linalg.solve(L.T, np.vstack([np.cos(th), np.sin(th)]) * math.sqrt(c))
        ax.plot(np.degrees(pts[0]), np.degrees(pts[1]), st, label=f"{lab}: W <= 0.9 mu0 = {c:.2e}")
    if "simulated" in r:
        c = r["simulated"]["c_sim"]
        pts = np.linalg.solve(L.T, np.vstack([np.cos(th), np.sin(th)]) * math.sqrt(c))
        ax.plot(np.degrees(pts[0]), np.degrees(pts[1]), ":", label=f"simulation-checked: W <= {c:.2e}")
    d = r["D1_deg"]
    ax.plot([d[0], 0, -d[0], 0, d[0]], [0, d[1], 0, -d[1], 0], color="0.6", lw=0.8, label="D1 section")
    ax.set(xlabel="w1 [deg]", ylabel="w2 [deg]", title=f"{r['case']}: region-of-attraction estimates (w3 = w4 = 0)")
    ax.set_xscale("symlog", linthresh=0.01)
    ax.set_yscale("symlog", linthresh=0.01)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def build_parser():
    ap = argparse.ArgumentParser(prog=PROG, description=(
        "Lyapunov region-of-attraction estimates of the LQ loop (conventional and state-space-scaled), the D1 "
        "check (coarse and dense), and a simulation-checked level. Angles in deg, rates in deg/s at the edges."))
    add_model_options(ap)
    ap.add_argument("--d1", default=None,
                    help="D1 vertex extents p1..p4 (deg, deg, deg/s, deg/s); default: the dissertation's C2 "
                         "(28.3,7.6,0.4,28.3) for C2, a dense search otherwise")
    ap.add_argument("--simulate", action="store_true", help="also the simulation-checked level (~300 runs)")
    ap.add_argument("--plot", default=None, help="write the (w1, w2) projection of the estimates to this PNG")
    return ap


def main(argv=None) -> int:
    a = build_parser().parse_args(argv)

    def body():
        cases = CASES if a.case == "all" else [a.case]
        results = []
        for c in cases:
            a.case = c
            p = resolve_params(a)
            d1 = [float(v) for v in a.d1.split(",")] if a.d1 else (D1_PUBLISHED_C2_DEG if c == "C2" else None)
            if d1 is not None and (len(d1) != 4 or min(d1) <= 0):
                raise ParameterError(f"--d1 needs 4 positive extents (deg, deg, deg/s, deg/s), got {a.d1!r}")
            results.append(analyse(p, c, d1, a.simulate))
        if a.plot:
            plot(results, a.plot)
        if a.format == "json":
            dump_json(results if len(results) > 1 else results[0])
            return 0
        for r in results:
            print(f"{r['case']}: lambda_min(P) = {r['lambda_min_P']:.4g}, lambda_max(P) = {r['lambda_max_P']:.5g}, "
                  f"beta3 = {r['beta'][2]:g}, beta4 = {r['beta'][3]:.5g}")
            for name, e in r["estimates"].items():
                print(f"  D1 {name:7} Rh({', '.join(f'{v:.3g}' for v in e['D1_deg'])}) deg, deg/s: coarse check "
                      f"{'holds' if e['coarse_check'] else 'FAILS'}, dense check {'holds' if e['dense_check'] else 'FAILS'}")
                print(f"     r_w = {e['r_w']:.3g}, mu0 = {e['mu0_conventional']:.3g} -> Omega1' Rh("
                      f"{', '.join(f'{v:.3g}' for v in e['omega1_conventional_deg'])}); scaled mu0' = {e['mu0_scaled']:.3g} "
                      f"-> Rh({', '.join(f'{v:.3g}' for v in e['omega1_scaled_deg'])}) deg, deg/s")
            if "simulated" in r:
                s = r["simulated"]
                print(f"  simulation-checked: W <= {s['c_sim']:.3g} -> Rh({', '.join(f'{v:.3g}' for v in s['omega_deg'])}) "
                      f"deg, deg/s ({s['runs']} runs; {s['confidence']})")
        return 0

    return run(body, PROG)


if __name__ == "__main__":
    sys.exit(main())
