"""The NMPC loop's linear tail (finish="predict"): x(T) from the closed-loop sample map's linearisation.

The NMPC's sampled loop (tuvgen.hardware.nmpc_loop) costs one solve and one compiled sample per sample, and its
run horizon is 20 time constants of its slowest pole (the integral's, -0.0098 1/s on C2: 2050 s, ~20 500 samples
at 10 Hz). Once the run is quiet (after its last event) and near its end equilibrium, the rest of it is
predicted, as the continuous engine's tail does (tuvgen.loop.engine.Simulator.predict_tail), but on the sample map:

  xi = (s, w_e): the compiled sample's loop state s (plant, servos, observer, the held command, delay line) and
  the NMPC's states held in Python (its integral w_e of r - y); one sample is xi_{k+1} = G(xi_k): the command
  u_k = NMPC.step((x_hat(s_k), w_e,k), u_{k-1}, r) (x_hat(s) the sample's stored estimate), one compiled sample
  (no noise, still water) with u_k held, w_e += h (r - y_k), exactly the loop's per-sample body.

With no constraint active (slacks zero, wings within 90 % of their limit, the rate limit and a servo's slew
inactive) G is smooth near its fixed point xi*: Newton on G(xi) - xi = 0 from the run's present state xi_k (forward
differences), J the central-difference Jacobian of G at xi*, then xi_K = xi* + J^K (xi_k - xi*) at the last sample
K (on J's eigenbasis); each evaluation of G is one NMPC step and one compiled sample (~50-80 per attempt). It is
refused (the loop simulates on and tries again RETRY_S later, as the engine does) unless Newton converges near the
run's state, J's spectral radius is < 1 with a well-conditioned eigenbasis (cond < 1e8), every evaluation of G
solved with no slack, the modes faster than the slowest decay by FAST_DECAY by the last sample (the linearisation's
error travels with them), and along the prediction (a grid of k up to K) the command stays within 90 % of the wing
limit (its steps within 90 % of the rate limit, a servo's slew within 90 % of its rate limit) and the attitude
within the NMPC's attitude_max. Only in still water with noiseless, unquantised sensors (a noisy or quantised
reading never lets G be smooth or the loop settle: such runs go to T; a heave or gusts are refused with
finish="predict", as simulate_batch refuses them). Beyond the prediction point every solve is taken as on time
(timing "ideal"; near the equilibrium the measured warm solves are a fraction of the period).

Which NMPC step G uses: the real-time iteration (one SQP iteration) from a frozen warm start, not a converged
solve. The RTI's warm start W (the previous solution, shifted) is itself state: the loop is (xi, W). With the
Gauss-Newton Hessian of a quadratic cost, W enters the QP only through the constraints' linearisation point, so
dW_{k+1}/dW_k is the constraints' curvature times (W* - shift(W*)): zero at a fixed point where the plan is constant
(the nominal plant: w_e* = 0), not zero where it is not (an offset to remove; away from the fixed point, 2e-3 rad
and 0.05 m s off, a random change of W of 1e-5 per element moves u by 4e-6 rad, measured). G freezes W,
self-consistently: each Newton iteration re-freezes at the warm start that the step at the present iterate
returns, so at convergence W* = RTI(shift(W*), xi*) and xi* is the RTI loop's own fixed point, exactly; what the
freeze neglects is W's first-order coupling away from it, which only the transient feels. A converged solve (a
cold SQP to convergence at each evaluation) has the converged law's fixed point instead, which is not the RTI
loop's where the plan is not constant, needs ~6 iterations per evaluation, and its result is smooth only to the
solver's tolerance (1e-10), which central differences amplify. Measured (C2, n = 1, nmpc-kalman at 10 Hz, w0 =
(0.5, 0.5, 0, 0) deg, T = 60 s, max |x_pred(T) - x_sim(T)| in rad, rad/s; BENCHMARKS_NMPC_TAIL.md): the nominal
plant 7.1e-7, 4.6e-7, 6.3e-7 predicted from 12.6 s (the first chance), 25 s and 40 s (the converged solve: the
same 7.1e-7 from 12.6 s); a perturbed plant (hydro_scale 0.9, payload_scale 1.2) 2.9e-5, 2.9e-5, 2.7e-5 with the
frozen RTI against 5.4e-5 with the converged solve (at ~3 times the wall time) and 5.1e-5 with the RTI iterated
to its stationary warm start at each evaluation (a variant tried and dropped).
For the nominal plant the error is second order in the deviation, as the slaved warm start implies: 1.55e-5,
1.54e-7, 1.53e-9 at T = 40 s from w0 = (a, a, 0, 0) deg with a = 0.1, 0.01, 0.001, predicted from 0.1 s; it
hardly changes with a later start because the deviation left is the slow integral mode's, which has hardly
decayed between 12.6 and 40 s. The perturbed plant's, ~1/300 of its transient, is consistent with the warm start's
first-order coupling there. Either decays with the run: the perturbed plant's is 2.1e-6 at T = 200 s (predicted
from 14.1 s), and at T_default (20 time constants of the slowest pole, -0.0098 1/s) x(T) is the fixed point.

The NMPC is a black box here: its mutable numeric state (the warm start and whatever else it holds between
steps) is saved before the attempt and restored after it, so a refused attempt leaves the run exactly as it was.
"""
from __future__ import annotations

import math

import numpy as np

from tuvgen import defaults
from tuvgen.hardware.nmpc_loop import advance, held_slices
from tuvgen.hardware.sampled import SIGNAL_ROWS
from tuvgen.loop.vectors import CONTROLLER_DATA
from tuvgen.model.state import attitude_index

P_SETTLED = 1e-3      # the filter's covariance has settled: within this (relative, largest entry) of the steady
# one of its linearisation at the estimate (the discrete Riccati equation's solution); the prediction freezes it,
# and one frozen early gives another loop (from a 0.01 deg pattern at 1.9 s: faster modes that the settled
# filter's loop does not have)
RETRY_S = 10.0        # simulated seconds between two attempts (the engine's 10 chunks)
FD_STEP = 1e-6        # central differences: the step relative to max(1, |xi_i|) (truncation ~1e-12, rounding ~1e-10)
NEWTON_ITER = 40      # iterations on G(xi) - xi = 0 (each re-freezes the warm start: linear convergence, see _predict)
NEWTON_TOL = 1e-11    # max|G(xi) - xi| (rad, rad/s, m s) at the fixed point
U_MARGIN = 0.9        # the command, its steps and a servo's slew within this fraction of their limits
COND_MAX = 1e8        # J's eigenbasis: a near-defective basis is refused (the engine's bound)
SLACK_TOL = 1e-9      # a solution's soft-constraint slack counted as zero [rad or per unit of T*]
GRID = 60             # points of the check along the prediction (geometric in k)
FAST_DECAY = 1e-3     # the modes faster than the slowest must decay by this factor by the last sample (see _predict)
MIN_LEFT = 100        # samples left at least: an attempt costs ~50-80 evaluations of G, each about one sample


def quiet_time(ls, schedule) -> float:
    """The time [s] after which nothing in the run changes: its last switch and every setup's ramps (the
    engine's tuvgen.loop.simulate._finish). The NMPC previews the reference over its horizon, but after this time
    the preview is the constant final reference too."""
    return max([0.0] + [float(sw.t) for sw in schedule] + [one.t_quiet for one in [ls, *[sw.ls for sw in schedule]]])


def final_setup(ls, schedule):
    """The setup of the run's last segment (whose end equilibrium the run must reach)."""
    return max(schedule, key=lambda s: s.t).ls if schedule else ls


def _snapshot(mpc) -> dict:
    """The NMPC's mutable numeric state (its warm start and anything else it keeps between steps, its own filter's
    estimate and covariance), copied."""
    snap = {k: (v.copy() if isinstance(v, np.ndarray) else v) for k, v in vars(mpc).items()
            if v is None or isinstance(v, (np.ndarray, float, int, bool))}
    if mpc.estimator is not None:
        snap["_estimator"] = (mpc.estimator.x.copy(), mpc.estimator.P.copy())
    return snap


def _restore(mpc, snap: dict) -> None:
    for k, v in snap.items():
        if k == "_estimator":
            mpc.estimator.x, mpc.estimator.P = v[0].copy(), v[1].copy()
        else:
            setattr(mpc, k, v.copy() if isinstance(v, np.ndarray) else v)


def held_state(mpc) -> np.ndarray:
    """The loop's states the NMPC holds in Python besides w_e: its filter's estimate x_hat_k|k-1 (4,) [rad, rad/s]
    (nmpc-kalman) and its servo model's wing angles (2,) [rad] (with a servo); empty for neither."""
    parts = [mpc.estimator.x] if mpc.estimator is not None else []
    return np.concatenate(parts + ([mpc.delta] if mpc.tau > 0 else []) + [np.zeros(0)])


def set_held_state(mpc, v) -> None:
    """held_state's inverse (the filter's covariance stays as it is: frozen, a first-order-exact choice near the
    equilibrium, where its change multiplies an innovation of zero)."""
    i = 0
    if mpc.estimator is not None:
        mpc.estimator.x, i = np.array(v[:4], float), 4
    if mpc.tau > 0:
        mpc.delta = np.array(v[i:i + 2], float)


class Tail:
    """The linear tail of one NMPC run (built by run_nmpc with finish="predict").

    loop: the run's pieces as a dict: ssim (the SampledSimulator), mpc (the NMPC), hw (Hardware), pp, pc, e, hwv
    (its vectors), ref (nmpc_loop.Reference), h [s], u_star (2,) [rad]; ls, schedule the run's setup and its
    events; n_samples the run's samples (the last at n_samples h = T). enabled is False where the tail never
    applies (noisy or quantised sensors: the loop is not smooth, or never settles)."""

    law = "rti"  # G's NMPC step: "rti" (one SQP iteration from the frozen warm start) or "converged" (a cold solve
    # to convergence at each evaluation: the alternative the module docstring measures; bench/bench_nmpc_tail.py)

    def __init__(self, loop: dict, ls, schedule, n_samples: int):
        ssim = loop["ssim"]
        xl, _ = held_slices(ssim, loop["mpc"])
        self.L = dict(loop, xl=xl)  # the held command in s
        hw = loop["hw"]
        self.enabled = not hw.noisy and not any(hw.quantum)
        self.t_quiet = quiet_time(ls, schedule)
        end = final_setup(ls, schedule)
        self.x_end = np.asarray(end.end_equilibrium, float)
        self.n_samples = int(n_samples)
        self.next_try = 0
        self.attempts = []  # (t [s], outcome) of each attempt: what the run's info reports
        self.nx = loop["ssim"].nx

    # ------------------------------------------------------------------ when
    def due(self, k_done: int, acc, pending) -> bool:
        """Whether to try at sample k_done (acc the loop's accumulator at t = k_done h): after the quiet time, not
        before the next retry, with no late command pending, the plant within PREDICT_RADIUS of the end
        equilibrium and at least MIN_LEFT samples left."""
        if not self.enabled:
            return False
        if pending is not None or k_done < self.next_try or self.n_samples - k_done < MIN_LEFT:
            return False
        A = self.L["ssim"].acc
        t = float(acc[A.slice("t").start])
        x = np.asarray(acc[A.slice("s")][:self.nx], float)
        if not (t > self.t_quiet + 1e-9 and bool(np.max(np.abs(x - self.x_end)) < defaults.PREDICT_RADIUS)):
            return False
        return self._filter_settled(acc)

    def _filter_settled(self, acc) -> bool:
        """nmpc-kalman: whether its filter's covariance is its steady one (P_SETTLED), which the prediction freezes
        (its gain is then the one the loop keeps); True for an NMPC without its own filter."""
        from scipy.linalg import solve_discrete_are
        est = self.L["mpc"].estimator
        if est is None:
            return True
        u = self.L["u_star"] + np.asarray(acc[self.L["ssim"].acc.slice("s")], float)[self.L["xl"]]
        _, F = (np.array(v) for v in est.flow(est.x, u, u))
        _, C = (np.array(v) for v in est.out(est.x))
        try:
            P_ss = solve_discrete_are(F.T, C.T, est.Qd, est.R)  # the a-priori covariance's fixed point
        except (ValueError, np.linalg.LinAlgError):
            return False
        return bool(np.max(np.abs(est.P - P_ss)) <= P_SETTLED * np.max(np.abs(P_ss)))

    def report(self, predicted: dict | None) -> dict:
        """What the tail did, for the run's JSON: its attempts (t [s], outcome), and where it predicted, from when
        [s], the plant state x(T) [rad, rad/s] and the figures of the prediction."""
        out = {"attempts": [{"t": t, "outcome": why} for t, why in self.attempts], "predicted_from_s": None}
        if predicted is not None:
            out.update(predicted_from_s=predicted["t"], x_T=predicted["s_T"][:self.nx].tolist(),
                       samples_predicted=predicted["samples_predicted"], spectral_radius=predicted["spectral_radius"],
                       evaluations=predicted["evaluations"])
        return out

    # ------------------------------------------------------------------ the sample map
    def _G(self, xi, t, c, d, snap):
        """One sample from xi = (s, w_e, held_state) with the NMPC's state set to snap: (xi_next, u (2,),
        solution); the loop's per-sample body (nmpc_loop.run_nmpc) without noise or sea."""
        L, ssim, mpc = self.L, self.L["ssim"], self.L["mpc"]
        A, Ls = ssim.acc, ssim.samples
        ns = ssim.ns
        s, w_e, held = xi[:ns], xi[ns:ns + 2], xi[ns + 2:]
        _restore(mpc, snap)
        set_held_state(mpc, held)
        if self.law == "converged":
            mpc.reset(estimator=False)  # the next step is cold: sqp iterations until converged (or first_iter)
        x_hat = (mpc.estimator.x.copy() if mpc.estimator is not None else
                 ssim.outputs(s, t, L["pp"], L["pc"], c, L["e"], L["hwv"], d)[Ls.slice("x_hat")])
        u_prev = L["u_star"] + s[L["xl"]]
        h, N = L["h"], mpc.opts.N
        sol = mpc.step(np.concatenate([x_hat, w_e]), u_prev, L["ref"](t + h * np.arange(N + 1)))
        acc = A.pack(s=s, t=t, peak_attitude=0.0, min_vx=np.inf, min_tension=np.inf, max_tension=-np.inf,
                     max_tow_tension=-np.inf)
        traj, _, _, dw = advance(ssim, mpc, acc, sol.u, x_hat, np.zeros((2, 1)), np.zeros((SIGNAL_ROWS, 1)),
                                 (L["pp"], L["pc"], c, L["e"], L["hwv"], d), L["ref"](t)[0])
        s_next = np.asarray(traj[A.slice("s"), -1], float)
        return np.concatenate([s_next, w_e + dw, held_state(mpc)]), np.asarray(sol.u, float), sol

    def _jacobian(self, xi, t, c, d, snap, g=None, u=None):
        """(J, Du, ok): the Jacobians of G and of the command at xi by central differences (g, u None), or by forward
        differences from g = G(xi), u its command (for Newton's steps: half the evaluations), and whether every
        evaluation solved with no slack."""
        n = xi.size
        J, Du, ok = np.empty((n, n)), np.empty((2, n)), True
        for i in range(n):
            dx = FD_STEP * max(1.0, abs(xi[i]))
            e = np.zeros(n)
            e[i] = dx
            gp, up, sp = self._G(xi + e, t, c, d, snap)
            if g is None:
                gm, um, sm = self._G(xi - e, t, c, d, snap)
                ok, span = ok and self._clean(sm), 2 * dx
            else:
                gm, um, span = g, u, dx
            ok = ok and self._clean(sp)
            J[:, i] = (gp - gm) / span
            Du[:, i] = (up - um) / span
        self.evals += n if g is not None else 2 * n
        return J, Du, ok

    def _clean(self, sol) -> bool:
        lim = U_MARGIN * self.L["mpc"].u_limit
        return (not sol.failed and math.isfinite(sol.slack) and sol.slack <= SLACK_TOL
                and bool(np.all(np.abs(sol.u) <= lim)))

    # ------------------------------------------------------------------ the attempt
    def attempt(self, k_done: int, acc, w_e, c, d) -> dict | None:
        """The predicted loop state at the last sample from the state at sample k_done (acc, w_e (2,)); None when
        refused (the loop simulates on; the next attempt RETRY_S later). The NMPC's state is left as it was."""
        mpc = self.L["mpc"]
        snap0 = _snapshot(mpc)
        try:
            out, why = self._predict(k_done, acc, w_e, c, d, snap0)
        finally:
            _restore(mpc, snap0)
        t = k_done * self.L["h"]
        self.attempts.append((t, "predicted" if out is not None else why))
        if out is None:  # (unless _predict ruled out every later attempt)
            self.next_try = max(self.next_try, k_done + max(1, round(RETRY_S / self.L["h"])))
        return out

    def _predict(self, k_done, acc, w_e, c, d, snap0):
        ssim = self.L["ssim"]
        A, ns = ssim.acc, ssim.ns
        t = float(acc[A.slice("t").start])
        xi0 = np.concatenate([np.asarray(acc[A.slice("s")], float), np.asarray(w_e, float), held_state(self.L["mpc"])])
        xi, snap, self.evals = xi0.copy(), snap0, 0
        refused = (None, "a constraint is active (a slack, or the wings beyond 90 % of their limit)")
        # Newton on G(xi) - xi = 0 with a forward-difference Jacobian, kept while the residual at least halves per
        # step (G is nearly affine here: the frozen step is an equality-constrained QP, affine in its parameters).
        # Each evaluation at an iterate re-freezes the warm start at the one it returns: where the plan at the
        # fixed point is not constant (an offset to remove) the warm start's own contraction (~0.2 per iteration,
        # measured) makes the convergence linear; each such iteration costs one evaluation
        J, r_last = None, np.inf
        for _ in range(NEWTON_ITER):
            g, u, sol = self._G(xi, t, c, d, snap)
            self.evals += 1
            if not self._clean(sol):
                return refused
            snap_next = _snapshot(self.L["mpc"])
            r = g - xi
            if np.max(np.abs(r)) < NEWTON_TOL:
                break
            if J is None or np.max(np.abs(r)) > 0.5 * r_last:
                J, _, ok = self._jacobian(xi, t, c, d, snap, g, u)
                if not ok:
                    return refused
            r_last = np.max(np.abs(r))
            try:
                dxi = np.linalg.solve(J - np.eye(xi.size), -r)
            except np.linalg.LinAlgError:
                return None, "J - I is singular (the fixed point is not isolated)"
            if not np.all(np.isfinite(dxi)):
                return None, "the sample map's Jacobian is not finite"
            xi, snap = xi + dxi, snap_next
        else:
            return None, "Newton on the sample map did not converge"
        snap = snap_next  # at the fixed point: the RTI's own warm start, W* = RTI(shift(W*), xi*)
        J, Du, ok = self._jacobian(xi, t, c, d, snap)  # the prediction's Jacobian: central differences at xi*
        if not ok:
            return refused
        evals = self.evals
        # the fixed point Newton found must be the plant's nearby one
        if np.max(np.abs(xi[:self.nx] - xi0[:self.nx])) > 10 * defaults.PREDICT_RADIUS:
            return None, "the fixed point is not near the run's state"
        lam, V = np.linalg.eig(J)
        rho = float(np.max(np.abs(lam)))
        if rho >= 1.0 or np.linalg.cond(V) >= COND_MAX:
            return None, f"spectral radius {rho:.6g} >= 1 or a near-defective eigenbasis"
        K = self.n_samples - k_done
        # the linearisation's error (second order in the deviation) is made at the start and travels with the loop's
        # modes: the faster ones must have carried theirs away by T (measured after a 0.5 m reference change: 4.9e-5
        # at 11 s after the prediction's start, 3.1e-6 at 16 s); where they cannot, no later attempt can either
        fast = np.abs(lam)[np.abs(lam) < rho * (1 - 1e-6)]
        if fast.size and float(fast.max()) ** K > FAST_DECAY:
            self.next_try = self.n_samples
            return None, (f"the loop's faster modes (|mu| {fast.max():.4f} per sample) would not decay by "
                          f"{1 / FAST_DECAY:g} times in the {K} samples left")
        ks = np.unique(np.concatenate([[0, 1], np.round(np.geomspace(1, K, GRID)).astype(int), [K]]))
        a = np.linalg.solve(V, (xi0 - xi).astype(complex))
        dxi = ((lam[None, :] ** ks[:, None]) * a) @ V.T  # (len(ks), n): J^k (xi0 - xi*)
        dxi = dxi.real
        refused = self._along(xi, dxi, J, Du, c)
        if refused:
            return None, refused
        k_last = len(ks) - 1
        return {"t": t, "s_T": xi[:ns] + dxi[k_last, :ns], "s_eq": xi[:ns], "w_e_T": xi[ns:ns + 2] + dxi[k_last, ns:ns + 2],
                "w_e_eq": xi[ns:ns + 2], "samples_predicted": int(K), "spectral_radius": rho, "evaluations": evals}, ""

    def _along(self, xi, dxi, J, Du, c) -> str:
        """Why the prediction leaves the region where it is linear ("" if it does not): the command (and its
        steps, a servo's slew) and the attitude on the grid ks."""
        L, ssim, mpc = self.L, self.L["ssim"], self.L["mpc"]
        u_eq = L["u_star"] + xi[L["xl"]]  # at the fixed point the held command is the one it keeps commanding
        u = u_eq[None, :] + dxi @ Du.T        # the command from the state at each k
        lim = U_MARGIN * float(CONTROLLER_DATA.get(c, "u_limit"))
        if np.max(np.abs(u)) > lim:
            return f"the wings would pass {U_MARGIN:.0%} of their limit along the prediction"
        att = xi[attitude_index(ssim.n)] + dxi[:, attitude_index(ssim.n)]
        if np.max(np.abs(att)) > mpc.opts.attitude_max:
            return "the attitude would pass the NMPC's attitude_max along the prediction"
        du = np.abs(dxi @ (J - np.eye(J.shape[0])).T @ Du.T)  # one sample's step u_{k+1} - u_k at each k
        rate = mpc.opts.wing_rate
        if math.isfinite(rate) and np.max(du) > U_MARGIN * L["h"] * rate:
            return "the wing-rate limit would act along the prediction"
        hw = L["hw"]
        if hw.servo is not None:
            nx = ssim.nx
            wings = xi[nx:nx + 2][None, :] + dxi[:, nx:nx + 2]
            slew = np.abs(u - wings) / hw.servo.tau
            if np.max(slew) > U_MARGIN * hw.servo.rate_limit:
                return "a servo's rate limit would act along the prediction"
            if hw.servo.limit is not None and np.max(np.abs(u)) > U_MARGIN * hw.servo.limit:
                return f"the servos would pass {U_MARGIN:.0%} of their angle limit along the prediction"
        return ""


__all__ = ["RETRY_S", "Tail", "final_setup", "quiet_time"]
