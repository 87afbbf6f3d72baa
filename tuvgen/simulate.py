"""Closed-loop simulation, compiled: python -m tuvgen.simulate.

The loop of tuvgen.closedloop is integrated by a fixed-step RK4 (default h = 5 ms). Why fixed
step: the loop is non-smooth (saturation), mildly stiff (observer poles -70 +- 71i, plant poles
down to -45/s for C6), and its cost must not depend on the input; |lambda h| <= 0.5 at h = 5 ms
is well inside RK4's stability region (the observer's peaking needs 1 ms for accuracy, see default_step) and the test suite shows the 4th-order error decay and the
agreement with SciPy's solve_ivp at tight tolerances. The RK4 step, M substeps per output sample
and K samples per chunk are one CasADi function generated as C and compiled once (cached by
hash); Python only loops over chunks (1 s each), which gives early exit and progress. A batch of
runs goes through ``Function.map(B, "thread", 2)`` on both cores.
"""
from __future__ import annotations

import argparse
import csv
import hashlib
import math
import sys
from dataclasses import dataclass, field
from pathlib import Path

import casadi as ca
import numpy as np

from tuvgen import closedloop as cl
from tuvgen.cli import add_model_options, dump_json, parse_n, resolve_params, run
from tuvgen.design import design
from tuvgen.equilibrium import EquilibriumError, find_equilibrium
from tuvgen.model import ModelError, _compile, cache_dir
from tuvgen.params import ParameterError, Params, case, load_params_file

ATTITUDE_LIMIT = math.radians(45.0)
PROFILES = {"none": None, "a": (4.0, 2.0, 20.0, 30.0), "b": (4.0, 6.0, 20.0, 30.0)}


def default_step(controller: str) -> float:
    """RK4 step [s]: 1 ms with the high-gain observer, whose peaking (attitude ~45 deg at 0.27 s)
    needs it (peak 42.45 deg at 5 ms, 44.83 at 2.5 ms, 45.01 at 1 ms vs 45.09 in an independent
    reimplementation); 5 ms otherwise."""
    return 0.001 if controller.endswith("hgo") else 0.005


@dataclass
class SimResult:
    """One closed-loop run. Time series sampled every h*M seconds; SI / rad inside.

    t (K,) [s]; x (K, 2n+2) plant state; x_hat (K, 4) the controller's n = 1 state estimate;
    u (K, 2) applied wing angles [rad]; y (K, 2) outputs [m, rad]; W (K,) = w^T P w of the
    n = 1 deviation (estimate for observers, true state for n = 1 state feedback).
    """

    success: bool
    reason: str
    T: float
    t: np.ndarray
    x: np.ndarray
    x_hat: np.ndarray
    u: np.ndarray
    y: np.ndarray
    W: np.ndarray
    peak_attitude_deg: float
    final_error: float
    reversed_flow: bool
    min_vx: float
    criterion: str
    meta: dict = field(default_factory=dict)

    def summary(self) -> dict:
        return {"success": self.success, "reason": self.reason, "peak_attitude_deg": self.peak_attitude_deg,
                "final_error": self.final_error, "T": self.T, "reversed_flow": self.reversed_flow,
                "min_vx_m_s": self.min_vx, "criterion": self.criterion, **self.meta}


class Simulator:
    """Compiled closed loop for (plant order n, controller). Build once, run many.

    Parameters: n plant order; controller one of closedloop.CONTROLLERS; h RK4 step [s];
    M substeps per stored sample; K samples per compiled chunk.
    """

    def __init__(self, n: int, controller: str, h: float | None = None, M: int | None = None, K: int = 50,
                 compiled: bool = True):
        if controller not in cl.CONTROLLERS:
            raise ParameterError(f"unknown controller {controller!r}; known: {', '.join(cl.CONTROLLERS)}")
        if h is None:
            h = default_step(controller)
        if M is None:
            M = max(1, int(round(0.02 / h)))  # one stored sample every 20 ms
        if not (h > 0):
            raise ParameterError(f"step h must be > 0 s, got {h}")
        self.n, self.controller, self.h, self.M, self.K = n, controller, h, M, K
        self.rhs = cl.build(n, controller)
        self.ns = cl.state_size(n, controller)
        step = cl.rk4_step(self.rhs, self.ns, h)
        acc = ca.MX.sym("acc", self.ns + 3)
        pp = ca.MX.sym("pp", self.rhs.size1_in(2))
        pc = ca.MX.sym("pc", self.rhs.size1_in(3))
        c = ca.MX.sym("c", self.rhs.size1_in(4))
        inner = step.mapaccum("inner", M)
        last = inner(acc, pp, pc, c)[:, -1]
        macro = ca.Function("macro", [acc, pp, pc, c], [last])
        chunk = macro.mapaccum("chunk", K)
        name = f"sim_n{n}_{controller.replace('-', '_')}"
        fn = ca.Function(name, [acc, pp, pc, c], [chunk(acc, pp, pc, c)], ["acc", "pp", "pc", "c"], ["traj"])
        self.backend = "vm"
        self.chunk = fn
        if compiled:
            try:
                self.chunk = self._compiled(fn, name)
                self.backend = "c"
            except (OSError, RuntimeError) as exc:
                import warnings
                warnings.warn(f"{exc}; simulating in the CasADi virtual machine (much slower)", stacklevel=2)

    def _compiled(self, fn, name):
        cg = ca.CodeGenerator(f"{name}.c", {"with_header": False})
        cg.add(fn)
        src_text = cg.dump()
        key = hashlib.sha256(src_text.encode()).hexdigest()[:16]
        src = cache_dir() / f"{name}-{key}.c"
        src.parent.mkdir(parents=True, exist_ok=True)
        if not src.exists():
            src.write_text(src_text)
        lib = _compile(src, "-O2" if self.n <= 3 else "-O1")
        return ca.external(name, str(lib))

    def run_chunks(self, acc0, pp, pc, c, T, early_exit=True):
        """Integrate to T [s]; acc0 (ns+3,) or (ns+3, B) for a batch. Returns the (ns+3, K_total[, B]) samples."""
        acc0 = np.asarray(acc0, float)
        batch = acc0.ndim == 2
        n_chunks = max(1, int(math.ceil(T / (self.h * self.M * self.K) - 1e-9)))
        if batch:
            B = acc0.shape[1]
            f = self.chunk.map(B, "thread", 2)
            PP = np.repeat(np.asarray(pp, float).reshape(-1, 1), B, 1) if np.ndim(pp) == 1 else pp
            PC = np.repeat(np.asarray(pc, float).reshape(-1, 1), B, 1)
            Cc = np.repeat(np.asarray(c, float).reshape(-1, 1), B, 1) if np.ndim(c) == 1 else c
        out = []
        acc = acc0
        for _ in range(n_chunks):
            if batch:
                # casadi map concatenates horizontally: B blocks of K columns
                traj = np.array(f(acc, PP, PC, Cc)).reshape(self.ns + 3, B, self.K)
                out.append(traj)
                acc = traj[:, :, -1]
                if early_exit and np.all((acc[self.ns + 1] > ATTITUDE_LIMIT) | ~np.isfinite(acc).all(0)):
                    break
            else:
                traj = np.array(self.chunk(acc, pp, pc, c))
                out.append(traj)
                acc = traj[:, -1]
                if early_exit and (acc[self.ns + 1] > ATTITUDE_LIMIT or not np.all(np.isfinite(acc))):
                    break
        return np.concatenate(out, axis=-1)


@dataclass
class LoopSetup:
    """Everything a run needs: the nominal n = 1 design and the plant (its params and equilibrium)."""

    n: int
    controller: str
    design_params: Params
    plant_params: Params
    x_star: np.ndarray
    u_star: np.ndarray
    plant_eq: np.ndarray
    c: np.ndarray
    P: np.ndarray
    T_default: float


def setup(controller: str, design_params: Params, plant_params: Params | None = None, n: int = 1, *,
          depth: float | None = None, profile=None, u_limit_deg: float = 30.0, eps: float = 0.01,
          a1: float = 1.4, a2: float = 1.0) -> LoopSetup:
    plant_params = plant_params or design_params
    eq1 = find_equilibrium(design_params, 1, depth)
    if not eq1.success:
        raise EquilibriumError(eq1.message)
    d = design(eq1, design_params, eps=eps, a1=a1, a2=a2)
    peq = find_equilibrium(plant_params, n, eq1.depth)
    if not peq.success:
        raise EquilibriumError(f"plant (n = {n}): {peq.message}")
    v0 = plant_params["v0"]
    v0a, v0b, t1, t2 = profile if profile else (v0, v0, 1e9, 1e9 + 1)
    y_star = np.array([eq1.depth, 0.0])
    parts = {"x_star": eq1.x, "u_star": eq1.u, "y_star": y_star, "r": y_star, "K": d.K, "K_I": d.K_I, "L": d.L,
             "A": d.lin.A, "B": d.lin.B, "C": d.lin.C, "Gamma": d.Gamma, "u_limit": math.radians(u_limit_deg),
             "v0a": v0a, "v0b": v0b, "t1": t1, "t2": t2}
    c = np.concatenate([np.ravel(np.asarray(parts[k], float)) for k, _ in cl.C_LAYOUT])
    ev = d.eig_A_BK if controller.startswith("lq-") else d.eig_AI_BKI
    T_default = max(300.0, 20.0 / abs(ev.real.max()))
    return LoopSetup(n, controller, design_params, plant_params, eq1.x, eq1.u, peq.x, c, d.P, T_default)


def initial_state(ls: LoopSetup, w0) -> np.ndarray:
    """Loop state at t = 0: plant at its equilibrium plus w0 (rad, rad/s) on (x_n, x_{n+1}, xd_n, xd_{n+1});
    the observer at the CEP (z_hat(0) = (depth*, 0, 0, 0), w_hat(0) = 0), integrator at 0."""
    n = ls.n
    w0 = np.asarray(w0, float)
    if w0.shape != (4,):
        raise ParameterError(f"w0 needs 4 values (x_n, x_n+1 [deg], xd_n, xd_n+1 [deg/s]), got {w0.size}")
    x = ls.plant_eq.copy()
    x[[n - 1, n, 2 * n, 2 * n + 1]] += w0
    depth = cl.unpack_c(ls.c)["y_star"][0]
    extra = {"lq-state": [], "lq-hgo": [depth, 0, 0, 0], "lqi-hgo": [depth, 0, 0, 0, 0, 0],
             "lqi-kalman": [0] * 6}[ls.controller]
    return np.concatenate([x, extra])


def simulate(sim: Simulator, ls: LoopSetup, w0, T: float | None = None, *, tol: float = 1e-4) -> SimResult:
    """Run one closed loop from w0 [rad, rad/s]; never raises for a diverging run."""
    T = ls.T_default if T is None else float(T)
    if not (T > 0):
        raise ParameterError(f"horizon T must be > 0 s, got {T}")
    s0 = initial_state(ls, w0)
    acc0 = np.concatenate([s0, [0.0, abs(s0[ls.n]), 1e30]])
    traj = sim.run_chunks(acc0, ls.plant_params.vector(), ls.design_params.vector(), ls.c, T)
    return _result(sim, ls, acc0, traj, T, tol)


def simulate_batch(sim: Simulator, ls: LoopSetup, W0, T: float | None = None, *, tol: float = 1e-4) -> list[SimResult]:
    """Many initial deviations W0 (B, 4) in one compiled, threaded call."""
    T = ls.T_default if T is None else float(T)
    S0 = np.stack([initial_state(ls, w) for w in np.asarray(W0, float)], axis=1)
    acc0 = np.vstack([S0, np.zeros((1, S0.shape[1])), np.abs(S0[ls.n])[None], np.full((1, S0.shape[1]), 1e30)])
    traj = sim.run_chunks(acc0, ls.plant_params.vector(), ls.design_params.vector(), ls.c, T)
    return [_result(sim, ls, acc0[:, b], traj[:, b, :], T, tol) for b in range(acc0.shape[1])]


def _result(sim, ls, acc0, traj, T, tol) -> SimResult:
    ns, n = sim.ns, ls.n
    full = np.concatenate([acc0[:, None], traj], axis=1)
    t = full[ns]
    S = full[:ns].T
    finite = np.all(np.isfinite(full), axis=0)
    peak = float(np.nanmax(full[ns + 1][finite])) if finite.any() else float("nan")
    min_vx = float(np.nanmin(full[ns + 2][finite])) if finite.any() else float("nan")
    nx = 2 * (n + 1)
    last = np.where(finite)[0][-1]
    S = S[: last + 1]
    t = t[: last + 1]
    # u, y, x_hat by evaluating the loop function on the samples (vectorised)
    m = sim.rhs.map(S.shape[0])
    _, U, Y, AUX = m(S.T, t[None], ls.plant_params.vector(), ls.design_params.vector(), ls.c)
    U, Y, AUX = np.array(U).T, np.array(Y).T, np.array(AUX).T
    xhat = AUX[:, 2:6]
    wh = xhat - ls.x_star
    W = np.einsum("ki,ij,kj->k", wh, ls.P, wh)
    final_err = float(np.max(np.abs(S[-1, :nx] - ls.plant_eq))) if np.all(np.isfinite(S[-1])) else float("inf")
    reached_T = t[-1] >= T - 0.5 * sim.h  # t is accumulated in floating point
    if not finite.all():
        ok, reason = False, "non-finite state (the integration blew up)"
    elif peak > ATTITUDE_LIMIT:
        ok, reason = False, f"attitude beyond +-45 deg (peak {math.degrees(peak):.2f} deg)"
    elif not reached_T:
        ok, reason = False, "integration stopped early"
    elif final_err >= tol:
        ok, reason = False, f"not converged: max|w(T)| = {final_err:.2e} >= {tol:g} (rad, rad/s) at T = {T:g} s"
    else:
        ok, reason = True, "converged"
    criterion = (f"|attitude| <= 45 deg throughout, finite state, max|x(T) - x_eq| < {tol:g} (rad, rad/s), "
                 f"T = {T:g} s; RK4 h = {sim.h * 1e3:g} ms")
    return SimResult(ok, reason, float(T), t, S[:, :nx], xhat, U, Y, W, math.degrees(peak), final_err,
                     bool(min_vx <= 0), min_vx, criterion,
                     meta={"n": n, "controller": ls.controller, "case": ls.design_params.label})


# ------------------------------------------------------------------------------------------ CLI
PROG = "python -m tuvgen.simulate"


def _parse_profile(text):
    if text in PROFILES:
        return PROFILES[text]
    try:
        v = [float(s) for s in text.split(":")]
        assert len(v) == 4 and v[3] > v[2]
        return tuple(v)
    except (ValueError, AssertionError):
        raise ParameterError(f"--v0-profile must be none, a, b or V0A:V0B:T1:T2 (m/s, m/s, s, s), got {text!r}") from None


def build_parser():
    ap = argparse.ArgumentParser(prog=PROG, description=(
        "Simulate the closed loop of a towed underwater vehicle: the nominal n = 1 design (LQ or LQI, "
        "state feedback or high-gain / Kalman observer, wings saturated) on a plant of order n."))
    add_model_options(ap)
    ap.add_argument("--controller", default="lq-hgo", help=f"one of {', '.join(cl.CONTROLLERS)} (default: lq-hgo)")
    ap.add_argument("--w0", default="-2.3,2.3,2.4,2.4",
                    help="initial deviation of (x_n, x_n+1 [deg], xd_n, xd_n+1 [deg/s]) (default: -2.3,2.3,2.4,2.4)")
    ap.add_argument("--T", type=float, default=None, help="horizon [s] (default: max(300, 20/|slowest closed-loop pole|))")
    ap.add_argument("--v0-profile", default="none",
                    help="towing speed change: none, a (4->2 m/s on 20-30 s), b (4->6 m/s), or V0A:V0B:T1:T2")
    ap.add_argument("--u-limit", type=float, default=30.0, help="wing saturation on the total angle [deg] (default: 30)")
    ap.add_argument("--eps", type=float, default=0.01, help="high-gain observer epsilon (default: 0.01)")
    ap.add_argument("--h", type=float, default=None,
                    help="RK4 step [s] (default: 0.001 with the high-gain observer, 0.005 otherwise)")
    ap.add_argument("--csv", default=None, help="write the time series to this CSV file (deg, deg/s, m)")
    ap.add_argument("--plot", default=None, help="write the dissertation's figure set to this PNG")
    return ap


def write_csv(res: SimResult, path):
    n = res.meta["n"]
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["t_s", "depth_m", "attitude_deg", "u1_deg", "u2_deg", "W"]
                   + [f"x{i + 1}_deg" for i in range(n + 1)] + [f"xd{i + 1}_deg_s" for i in range(n + 1)]
                   + ["xhat1_deg", "xhat2_deg", "xhatd1_deg_s", "xhatd2_deg_s"])
        for k in range(res.t.size):
            w.writerow([f"{res.t[k]:.4f}", f"{res.y[k, 0]:.6f}", f"{math.degrees(res.y[k, 1]):.6f}",
                        *[f"{math.degrees(v):.6f}" for v in res.u[k]], f"{res.W[k]:.6e}",
                        *[f"{math.degrees(v):.6f}" for v in res.x[k]], *[f"{math.degrees(v):.6f}" for v in res.x_hat[k]]])


def plot(res: SimResult, ls: LoopSetup, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(3, 2, figsize=(11, 9))
    t = res.t
    ax[0, 0].plot(t, res.y[:, 0])
    ax[0, 0].set(xlabel="t [s]", ylabel="depth [m]", title="depth of the vehicle centre")
    ax[0, 1].plot(t, np.degrees(res.y[:, 1]))
    ax[0, 1].set(xlabel="t [s]", ylabel="attitude [deg]", title="attitude")
    for j, lab in enumerate(["main wing u1", "tail wing u2"]):
        ax[1, 0].plot(t, np.degrees(res.u[:, j]), label=lab)
        sel = t <= 1.0
        ax[1, 1].plot(t[sel], np.degrees(res.u[sel, j]), label=lab)
    ax[1, 0].set(xlabel="t [s]", ylabel="wing angle [deg]", title="wing inputs")
    ax[1, 1].set(xlabel="t [s]", ylabel="wing angle [deg]", title="wing inputs, first second")
    ax[1, 0].legend()
    if ls.n == 1:
        err = np.degrees(res.x_hat - res.x)
        for j, lab in enumerate(["x1 [deg]", "x2 [deg]", "xd1 [deg/s]", "xd2 [deg/s]"]):
            ax[2, 0].plot(t, err[:, j], label=lab)
        ax[2, 0].legend()
        ax[2, 0].set(xlabel="t [s]", ylabel="estimate - true", title="estimation errors", xlim=(0, min(5, t[-1])))
    else:
        ax[2, 0].text(0.1, 0.5, "estimation error: n > 1 plant has no n = 1 state", transform=ax[2, 0].transAxes)
    ax[2, 1].semilogy(t, np.maximum(res.W, 1e-300))
    ax[2, 1].set(xlabel="t [s]", ylabel="W(w) = w'Pw", title="Lyapunov function")
    fig.suptitle(f"{ls.design_params.label}, n = {ls.n}, {ls.controller}: {res.reason}")
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def main(argv=None) -> int:
    a = build_parser().parse_args(argv)

    def body():
        n = parse_n(a.n)
        if a.controller not in cl.CONTROLLERS:
            raise ParameterError(f"unknown controller {a.controller!r}; known: {', '.join(cl.CONTROLLERS)}")
        try:
            w0 = [float(v) for v in a.w0.split(",")]
        except ValueError:
            raise ParameterError(f"--w0 must be 4 comma-separated numbers (deg, deg, deg/s, deg/s), got {a.w0!r}") from None
        if len(w0) != 4:
            raise ParameterError(f"--w0 needs 4 values (x_n, x_n+1 [deg], xd_n, xd_n+1 [deg/s]), got {len(w0)}")
        if a.T is not None and not a.T > 0:
            raise ParameterError(f"--T must be > 0 s, got {a.T}")
        # the controller is the nominal design; the plant carries the perturbations (and a v0 from the start)
        nominal = load_params_file(a.params) if a.params else case(a.case)
        plant = resolve_params(a)
        prof = _parse_profile(a.v0_profile)
        ls = setup(a.controller, nominal, plant, n, profile=prof, u_limit_deg=a.u_limit, eps=a.eps)
        print(f"compiling / loading the closed loop (n = {n}, {a.controller}) ...", file=sys.stderr, flush=True)
        sim = Simulator(n, a.controller, h=a.h)
        res = simulate(sim, ls, np.radians(w0), a.T)
        if a.csv:
            write_csv(res, a.csv)
        if a.plot:
            plot(res, ls, a.plot)
        if a.format == "json":
            dump_json(res.summary())
        else:
            print(f"{res.meta['case']}, n = {n}, {a.controller}, w0 = {a.w0} (deg, deg/s): "
                  f"{'SUCCESS' if res.success else 'FAILURE'} ({res.reason})")
            print(f"peak |attitude| {res.peak_attitude_deg:.2f} deg; final error {res.final_error:.2e} rad; "
                  f"T = {res.T:g} s; reversed flow seen: {res.reversed_flow}")
            print(f"criterion: {res.criterion}")
        return 0

    return run(body, PROG)


if __name__ == "__main__":
    sys.exit(main())
