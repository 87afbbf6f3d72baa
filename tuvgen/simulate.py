"""Closed-loop simulation, compiled: python -m tuvgen.simulate.

The loop of tuvgen.closedloop is integrated by a fixed-step RK4. Why fixed step: the loop is
non-smooth (saturation), mildly stiff (observer poles -70 +- 71i, plant poles down to -45/s for
C6), and its cost must not depend on the input; |lambda h| <= 0.5 at h = 5 ms is well inside RK4's
stability region. The observer's peaking needs 1 ms for accuracy, so observer runs take 1 ms for
the first 1 s (default_steps). The test suite shows the 4th-order error decay and the agreement with
SciPy's solve_ivp at tight tolerances. RK4 steps, samples (20 ms) and chunks (1 s) are one CasADi
function generated as C, compiled once (cached by hash) and called through ctypes (tuvgen.cfunc);
Python only loops over chunks, which gives early exit, gain / reference schedules and progress.
A batch of runs goes to a thread pool: the compiled call releases the GIL, so both cores work.
"""
from __future__ import annotations

import argparse
import csv
import dataclasses
import hashlib
import math
import os
import sys
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from tuvgen import closedloop as cl
from tuvgen.cfunc import CFunction
from tuvgen.cli import add_model_options, dump_json, parse_n, resolve_params, run
from tuvgen.design import design
from tuvgen.equilibrium import EquilibriumError, find_equilibrium
from tuvgen.model import _compile, cache_dir
from tuvgen.params import ParameterError, Params, case, load_params_file

ATTITUDE_LIMIT = math.radians(45.0)
# finish="predict": once within this distance of the end equilibrium (rad, rad/s) after the last event,
# the rest of the horizon follows from the loop's linearisation (Simulator.predict_tail)
PREDICT_RADIUS = 2e-2
PROFILES = {"none": None, "a": (4.0, 2.0, 20.0, 30.0), "b": (4.0, 6.0, 20.0, 30.0)}


def default_steps(controller: str) -> tuple[float, float, float]:
    """(h_start [s], t_start [s], h [s]): the RK4 step for the first t_start seconds and after.

    The high-gain observer's peaking (attitude ~45 deg at 0.27 s from the C2 id_max deviation) needs
    a fine step: its peak is 42.45 deg at h = 5 ms, 44.83 at 2.5 ms, 45.01 at 1 ms against 45.09 in
    an independent reimplementation. Once the estimation error has decayed (real part of the error
    poles -70/s: a factor e^-70 after 1 s) the loop is smooth and 5 ms is as accurate as the plant
    needs (|lambda h| = 0.5 for the observer poles, well inside RK4's stability region). So observers
    run 1 ms for 1 s, then 5 ms; state feedback 5 ms throughout. tests/test_simulate.py checks both
    against a tight reference."""
    if controller.endswith("hgo"):
        return 0.001, 1.0, 0.005
    return 0.005, 0.0, 0.005


def steps_text(h_start: float, t_start: float, h: float) -> str:
    if t_start > 0 and h_start != h:
        return f"RK4 h = {h_start * 1e3:g} ms for {t_start:g} s, then {h * 1e3:g} ms"
    return f"RK4 h = {h * 1e3:g} ms"


@dataclass
class SimResult:
    """One closed-loop run. Time series sampled every `sample` seconds (20 ms); SI / rad inside.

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

    Parameters: n plant order; controller one of closedloop.CONTROLLERS; h RK4 step [s] (default
    5 ms); h_start, t_start a finer step for the first t_start seconds (default: 1 ms for 1 s with
    the high-gain observer, see default_steps; an explicit h alone means one step throughout);
    sample the spacing of stored samples [s] (20 ms); K samples per compiled chunk (a chunk, 1 s by
    default, is the grid on which a schedule may switch gains and on which Python sees the run).
    """

    def __init__(self, n: int, controller: str, h: float | None = None, *, h_start: float | None = None,
                 t_start: float | None = None, sample: float = 0.02, K: int = 50, compiled: bool = True):
        if controller not in cl.CONTROLLERS:
            raise ParameterError(f"unknown controller {controller!r}; known: {', '.join(cl.CONTROLLERS)}")
        d_hs, d_ts, d_h = default_steps(controller)
        if h is None:
            h = d_h
            h_start = d_hs if h_start is None else h_start
            t_start = d_ts if t_start is None else t_start
        else:
            h_start = h if h_start is None else h_start
            t_start = 0.0 if t_start is None else t_start
        for name, v in (("h", h), ("h_start", h_start)):
            if not (v > 0) or abs(sample / v - round(sample / v)) > 1e-9:
                raise ParameterError(f"step {name} = {v} s must be > 0 and divide the sample spacing {sample} s")
        self.n, self.controller, self.h, self.h_start, self.K, self.sample = n, controller, h, h_start, K, sample
        self.rhs = cl.build(n, controller)
        self.ns = cl.state_size(n, controller)
        k_start = t_start / self.chunk_seconds
        if abs(k_start - round(k_start)) > 1e-9:
            raise ParameterError(f"t_start = {t_start} s must be a multiple of the chunk {self.chunk_seconds} s")
        self.k_start = int(round(k_start)) if h_start != h else 0
        self.backend = "c" if compiled else "vm"
        # the loop's Jacobians (predict_tail) and outputs at a single state (the t = 0 sample), compiled
        # too: in the VM they cost ~0.4 ms a call and hold the GIL against the other threads
        sx = [ca.SX.sym(nm, self.rhs.size1_in(i)) for i, nm in enumerate(["s", "t", "pp", "pc", "c"])]
        sdot, u_app, y_, aux_ = self.rhs(*sx)
        tag = f"n{n}_{controller.replace('-', '_')}"
        loop_fns = (ca.Function(f"loop_jac_{tag}", sx, [ca.densify(ca.jacobian(sdot, sx[0])), sdot]),
                    ca.Function(f"loop_du_{tag}", sx, [ca.densify(ca.jacobian(u_app, sx[0])), u_app]),
                    ca.Function(f"loop_out_{tag}", sx, [u_app, y_, aux_]))
        self._jac, self._du, self._out = loop_fns
        if compiled:
            try:
                self._jac, self._du, self._out = self._compiled(loop_fns[0], loop_fns[0].name(), loop_fns[1:])
            except (OSError, RuntimeError):
                pass  # the VM versions stay (a missing compiler is reported once, by the chunk below)
        self.chunk = self._chunk(h)
        self.chunk_start = self._chunk(h_start) if self.k_start else self.chunk

    @property
    def steps(self) -> str:
        """The step schedule in words, for criteria and reports."""
        return steps_text(self.h_start, self.k_start * self.chunk_seconds, self.h)

    def _chunk(self, h):
        """One compiled chunk: K samples of M = sample/h RK4 steps each, with (u, y, aux) per sample."""
        M = int(round(self.sample / h))
        step = cl.rk4_step(self.rhs, self.ns, h)
        acc = ca.MX.sym("acc", self.ns + 3)
        pp = ca.MX.sym("pp", self.rhs.size1_in(2))
        pc = ca.MX.sym("pc", self.rhs.size1_in(3))
        c = ca.MX.sym("c", self.rhs.size1_in(4))
        inner = step.mapaccum("inner", M)
        last = inner(acc, pp, pc, c)[:, -1]
        # the applied input, outputs and estimate at each stored sample, so that no Python (and no
        # CasADi VM) evaluation is needed afterwards
        _, u_s, y_s, aux_s = self.rhs(last[:self.ns], last[self.ns], pp, pc, c)
        macro = ca.Function("macro", [acc, pp, pc, c], [last, ca.vertcat(u_s, y_s, aux_s)])
        chunk = macro.mapaccum("chunk", self.K)
        name = f"sim_n{self.n}_{self.controller.replace('-', '_')}_h{int(round(h * 1e6))}us"
        traj, samp = chunk(acc, pp, pc, c)
        fn = ca.Function(name, [acc, pp, pc, c], [traj, samp], ["acc", "pp", "pc", "c"], ["traj", "samples"])
        if self.backend == "c":
            try:
                return self._compiled(fn, name)
            except (OSError, RuntimeError) as exc:
                import warnings
                warnings.warn(f"{exc}; simulating in the CasADi virtual machine (much slower)", stacklevel=2)
                self.backend = "vm"
        return lambda *a: [np.array(o) for o in fn(*a)]

    def _compiled(self, fn, name, extra=()):
        """Generate C for fn (and the functions in extra), compile once into the cache (keyed by the
        source hash), return CFunctions: one, or a tuple when extra is given."""
        cg = ca.CodeGenerator(f"{name}.c", {"with_header": False})
        for f in (fn, *extra):
            cg.add(f)
        src_text = cg.dump()
        key = hashlib.sha256(src_text.encode()).hexdigest()[:16]
        src = cache_dir() / f"{name}-{key}.c"
        src.parent.mkdir(parents=True, exist_ok=True)
        if not src.exists():
            tmp = src.with_suffix(f".{os.getpid()}.tmp")
            tmp.write_text(src_text)
            os.replace(tmp, src)
        lib = _compile(src, "-O2" if self.n <= 3 else "-O1")
        if not extra:
            return CFunction(lib, name, fn)
        return tuple(CFunction(lib, f.name(), f) for f in (fn, *extra))

    @property
    def chunk_seconds(self) -> float:
        """Duration of one compiled chunk [s]: the grid on which schedules may switch."""
        return self.sample * self.K

    def run_one(self, acc0, pp, pc, segments, T, early_exit=True, finish=None):
        """Integrate one run to T [s] from acc0 (ns+3,) = (s, t, max|attitude|, min v_x).

        segments: [(first chunk index, controller data c, reset integrator?), ...] sorted, the first
        at chunk 0. At a segment start c is replaced and, if asked, the LQI integrator state w_e is
        set to 0. finish: None, or (x_end (2n+2,), t_quiet [s]) to end the run by linear prediction
        once, after t_quiet (no more events), the plant is within PREDICT_RADIUS of x_end (see
        predict_tail).
        Returns (traj (ns+3, N), samples (10, N), predicted): the accumulator and (u (2), y (2),
        aux (6)) at the N stored samples (every `sample` s), and None or the predicted loop state at T.
        Stops early once the attitude limit is passed or the state is no longer finite (a failed run
        need not be integrated to the end)."""
        starts = {k: (c, reset) for k, c, reset in segments}
        n_chunks = max(1, int(math.ceil(T / self.chunk_seconds - 1e-9)))
        trajs, samps = [], []
        acc = np.array(acc0, float)
        c = segments[0][1]
        nx = 2 * (self.n + 1)
        predicted = None
        next_try = 0  # after a failed prediction, simulate 10 more chunks before trying again
        for k in range(n_chunks):
            if k in starts:
                c, reset = starts[k]
                if reset and self.controller.startswith("lqi"):
                    acc = acc.copy()
                    acc[self.ns - 2:self.ns] = 0.0
            traj, samp = (self.chunk_start if k < self.k_start else self.chunk)(acc, pp, pc, c)
            trajs.append(traj)
            samps.append(samp)
            acc = traj[:, -1]
            if early_exit and (acc[self.ns + 1] > ATTITUDE_LIMIT or not np.all(np.isfinite(acc))):
                break
            t = acc[self.ns]
            # strictly after t_quiet: the chunk that starts at the last event must have run with it
            if (finish is not None and k + 1 < n_chunks and k >= next_try and t > finish[1] + 1e-6
                    and np.max(np.abs(acc[:nx] - finish[0])) < PREDICT_RADIUS):
                predicted = self.predict_tail(acc[:self.ns], t, pp, pc, c, T)
                if predicted is not None:
                    break
                next_try = k + 10
        return np.concatenate(trajs, axis=1), np.concatenate(samps, axis=1), predicted

    def predict_tail(self, s, t, pp, pc, c, T):
        """The loop state at T from s at t by the loop's exact linearisation about its equilibrium:
        s(T) = s_eq + expm(J (T - t)) (s - s_eq), with s_eq found by Newton from s and J the Jacobian
        of the compiled loop there. The neglected terms are O(|s - s_eq|^2); tests compare this
        with the full simulation. None when Newton fails or J is not Hurwitz (then we simulate on)."""
        from scipy.linalg import expm
        se = np.array(s, float)
        for _ in range(10):
            J, f = (np.array(v) for v in self._jac(se, t, pp, pc, c))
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
        nx = 2 * (self.n + 1)  # the equilibrium Newton found must be the plant's nearby one
        if np.max(np.abs(se[:nx] - s[:nx])) > 10 * PREDICT_RADIUS or np.max(np.linalg.eigvals(J).real) >= 0:
            return None
        # the prediction is linear only if the wings stay off their limit along it: check the applied
        # input u(s) ~ u(s_eq) + Du (s - s_eq) on a time grid of the remaining horizon (90 % of the limit)
        Du, u_eq = (np.array(v) for v in self._du(se, t, pp, pc, c))
        lim = 0.9 * float(cl.unpack_c(c)["u_limit"])
        taus = np.concatenate([[0.0], np.geomspace(0.01, max(T - t, 0.02), 60)])
        lam, V = np.linalg.eig(J)  # s(tau) - s_eq = V exp(lam tau) V^-1 (s - s_eq) on the whole grid at once
        a = np.linalg.solve(V, (s - se).astype(complex))
        ds = (np.exp(np.outer(taus, lam)) * a) @ V.T
        if np.max(np.abs(u_eq.ravel()[None, :] + ds.real @ Du.T)) > lim:
            return None
        return {"t": float(t), "s_T": se + expm(J * (T - t)) @ (s - se), "s_eq": se}

    def run_many(self, jobs, T, early_exit=True, workers: int | None = None, post=None):
        """Several runs, jobs = [(acc0, pp, pc, segments, finish), ...], on `workers` threads
        (default: all cores). The compiled call releases the GIL, so the threads run in parallel.
        post(i, traj, samples, predicted), if given, is applied in the worker (the result assembly
        runs in parallel too)."""
        workers = workers or os.cpu_count() or 1
        post = post or (lambda i, traj, samp, pred: (traj, samp, pred))
        work = lambda i: post(i, *self.run_one(*jobs[i][:4], T, early_exit, jobs[i][4]))
        if self.backend != "c" or workers == 1 or len(jobs) == 1:
            return [work(i) for i in range(len(jobs))]
        with ThreadPoolExecutor(min(workers, len(jobs))) as ex:
            return list(ex.map(work, range(len(jobs))))


@dataclass
class LoopSetup:
    """Everything a run needs: the nominal n = 1 design and the plant (its params and equilibrium).

    x_star (4,) [rad, rad/s] and u_star (2,) [rad] the design's CEP; plant_eq (2n+2,) the plant's own
    equilibrium at the target (the final-error reference); c the controller data vector
    (closedloop.C_LAYOUT); P (4, 4) the Lyapunov matrix of W(w) = w^T P w; depth [m] the target.
    """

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
    depth: float = float("nan")
    final_eq: np.ndarray | None = None  # plant equilibrium after the towing-speed change (None: plant_eq)


def setup(controller: str, design_params: Params, plant_params: Params | None = None, n: int = 1, *,
          depth: float | None = None, profile=None, u_limit_deg: float = 30.0, eps: float = 0.01,
          a1: float = 1.4, a2: float = 1.0) -> LoopSetup:
    """Design the nominal n = 1 controller at `depth` [m] (default: the case's CEP) and find the
    order-n plant's equilibrium there. profile = (v0a [m/s], v0b [m/s], t1 [s], t2 [s]) or None.
    Raises EquilibriumError when the depth is out of reach."""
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
             "v0a": v0a, "v0b": v0b, "t1": t1, "t2": t2, "r_slope": 0.0, "t_r0": 0.0, "t_r1": 0.0}
    c = np.concatenate([np.ravel(np.asarray(parts[k], float)) for k, _ in cl.C_LAYOUT])
    ev = d.eig_A_BK if controller.startswith("lq-") else d.eig_AI_BKI
    T_default = max(300.0, 20.0 / abs(ev.real.max()))
    final = _final_equilibrium(plant_params, n, eq1.depth, profile) if profile else None
    return LoopSetup(n, controller, design_params, plant_params, eq1.x, eq1.u, peq.x, c, d.P, T_default,
                     float(eq1.depth), final)


def _final_equilibrium(plant_params, n, depth, profile):
    """The plant's equilibrium at `depth` after the towing speed has changed to profile[1] (for n > 1
    the cable shape depends on v0, so that, not the initial equilibrium, is where a run must end)."""
    peq = find_equilibrium(plant_params.perturbed(v0=profile[1]), n, depth)
    if not peq.success:
        raise EquilibriumError(f"plant (n = {n}) at v0 = {profile[1]:g} m/s: {peq.message}")
    return peq.x


def with_reference(ls: LoopSetup, depth: float, slope: float = 0.0, t0: float = 0.0, t1: float = 0.0) -> LoopSetup:
    """The same LQI controller with the depth reference r1 = depth [m], ramped by slope [m/s] between
    t0 and t1 [s] (so it ends at depth + slope (t1 - t0)).
    The plant equilibrium at the new depth becomes the final-error reference; EquilibriumError
    when the plant cannot hold that depth (e.g. beyond the cable's reach)."""
    if not ls.controller.startswith("lqi"):
        raise ParameterError(f"a reference schedule needs an LQI controller (lqi-hgo, lqi-kalman), not {ls.controller}")
    target = depth + slope * max(t1 - t0, 0.0)
    peq = find_equilibrium(ls.plant_params, ls.n, target)
    if not peq.success:
        raise EquilibriumError(f"reference depth {target:.3f} m: {peq.message}")
    c0 = cl.unpack_c(ls.c)
    profile = (c0["v0a"], c0["v0b"], c0["t1"], c0["t2"]) if c0["t1"] < 1e8 else None
    c = ls.c.copy()
    off = cl.offsets()
    c[off["r"][0]] = depth
    c[off["r_slope"][0]] = slope
    c[off["t_r0"][0]] = t0
    c[off["t_r1"][0]] = t1
    final = _final_equilibrium(ls.plant_params, ls.n, target, profile) if profile else None
    return dataclasses.replace(ls, c=c, plant_eq=peq.x, depth=float(target), final_eq=final)


@dataclass
class Switch:
    """From time t [s] on, the loop runs the controller of `ls` (a bank member designed at another
    depth, or the same design with another reference); reset_integrator zeroes the LQI state w_e."""

    t: float
    ls: LoopSetup
    reset_integrator: bool = False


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


def _segments(sim: Simulator, ls: LoopSetup, schedule) -> list:
    segs = [(0, ls.c, False, ls)]
    for sw in sorted(schedule, key=lambda s: s.t):
        k = sw.t / sim.chunk_seconds
        if not (sw.t > 0) or abs(k - round(k)) > 1e-9:
            raise ParameterError(f"switch time {sw.t:g} s must be a positive multiple of {sim.chunk_seconds:g} s "
                                 f"(the compiled chunk)")
        if sw.ls.controller != ls.controller or sw.ls.n != ls.n:
            raise ParameterError("a schedule switches gains of one controller type on one plant")
        segs.append((int(round(k)), sw.ls.c, sw.reset_integrator, sw.ls))
    return segs


def _acc0(ls, w0):
    s0 = initial_state(ls, w0)
    return np.concatenate([s0, [0.0, abs(s0[ls.n]), 1e30]])


def simulate(sim: Simulator, ls: LoopSetup, w0, T: float | None = None, *, tol: float = 1e-4,
             schedule=(), finish: str = "simulate") -> SimResult:
    """Run one closed loop from w0 (4,) [rad, rad/s]; schedule: Switch events. Never raises for a
    diverging run (it is a failed result with its reason). finish: "simulate" integrates to T;
    "predict" ends the integration near the end equilibrium and predicts the state at T linearly."""
    return simulate_batch(sim, ls, [w0], T, tol=tol, schedule=schedule, finish=finish)[0]


def simulate_batch(sim: Simulator, ls: LoopSetup, W0, T: float | None = None, *, tol: float = 1e-4,
                   schedule=(), plants=None, workers: int | None = None, finish: str = "simulate") -> list[SimResult]:
    """Many runs on both cores: initial deviations W0 (B, 4) [rad, rad/s], optionally each on its own
    plant (plants: B LoopSetups of the same controller and n, e.g. perturbed parameters)."""
    if finish not in ("simulate", "predict"):
        raise ParameterError(f"finish must be simulate or predict, got {finish!r}")
    T = ls.T_default if T is None else float(T)
    if not (T > 0):
        raise ParameterError(f"horizon T must be > 0 s, got {T}")
    W0 = np.atleast_2d(np.asarray(W0, float))
    setups = list(plants) if plants is not None else [ls] * len(W0)
    if len(setups) != len(W0):
        raise ParameterError(f"{len(W0)} initial deviations but {len(setups)} plants")
    segs = _segments(sim, ls, schedule)
    jobs = [(_acc0(L, w), L.plant_params.vector(), L.design_params.vector(), [(k, c, r) for k, c, r, _ in segs],
             _finish(sim, L, segs) if finish == "predict" else None)
            for L, w in zip(setups, W0)]
    post = lambda i, traj, samp, pred: _result(sim, setups[i], segs, jobs[i][0], traj, samp, T, tol, pred)
    return sim.run_many(jobs, T, workers=workers, post=post)


def _finish(sim, ls, segs):
    """(x_end, t_quiet) for predict_tail: the end equilibrium, and the time after which nothing changes
    (the last switch, the end of the towing-speed ramp and of a reference ramp)."""
    end_ls = segs[-1][3] if len(segs) > 1 else ls
    x_end = end_ls.plant_eq if end_ls.final_eq is None else end_ls.final_eq
    t_quiet = segs[-1][0] * sim.chunk_seconds
    for _, c, _, _ in segs:
        C = cl.unpack_c(c)
        if C["t1"] < 1e8:
            t_quiet = max(t_quiet, C["t2"])
        t_quiet = max(t_quiet, C["t_r1"])
    return x_end, t_quiet


def _result(sim, ls, segs, acc0, traj, samp, T, tol, predicted=None) -> SimResult:
    ns, n = sim.ns, ls.n
    nx = 2 * (n + 1)
    # the sample at t = 0 (u, y, estimate) from the loop function itself
    u0, y0, aux0 = (np.array(v).ravel() for v in sim._out(acc0[:ns], 0.0, ls.plant_params.vector(),
                                                          ls.design_params.vector(), segs[0][1]))
    full = np.concatenate([acc0[:, None], traj], axis=1)
    samp = np.concatenate([np.concatenate([u0, y0, aux0])[:, None], samp], axis=1)
    t = full[ns]
    finite = np.all(np.isfinite(full), axis=0)
    peak = float(np.nanmax(full[ns + 1][finite])) if finite.any() else float("nan")
    min_vx = float(np.nanmin(full[ns + 2][finite])) if finite.any() else float("nan")
    last = np.where(finite)[0][-1]
    S, t, samp = full[:ns, : last + 1].T, t[: last + 1], samp[:, : last + 1].T
    U, Y, xhat = samp[:, 0:2], samp[:, 2:4], samp[:, 6:10]
    # W with the design active at each sample (a switch changes the target and its P)
    W = np.empty(t.size)
    bounds = [k * sim.chunk_seconds for k, *_ in segs] + [np.inf]
    final_ls = ls
    for i, (k, c, reset, seg_ls) in enumerate(segs):
        P, xs = (ls.P, ls.x_star) if i == 0 else (seg_ls.P, seg_ls.x_star)
        sel = (t >= bounds[i] - 1e-9) & (t < bounds[i + 1] - 1e-9)
        wh = xhat[sel] - xs
        W[sel] = np.einsum("ki,ij,kj->k", wh, P, wh)
        if i > 0:
            final_ls = seg_ls
    x_end = final_ls.plant_eq if final_ls.final_eq is None else final_ls.final_eq
    x_T = S[-1, :nx] if predicted is None else predicted["s_T"][:nx]
    final_err = float(np.max(np.abs(x_T - x_end))) if np.all(np.isfinite(x_T)) else float("inf")
    reached_T = predicted is not None or t[-1] >= T - 0.5 * sim.h  # t is accumulated in floating point
    rates_T = np.abs(x_T[n + 1:nx])
    if not finite.all():
        ok, reason = False, "non-finite state (the integration blew up)"
    elif peak > ATTITUDE_LIMIT:
        ok, reason = False, f"attitude beyond +-45 deg (peak {math.degrees(peak):.2f} deg)"
    elif not reached_T:
        ok, reason = False, "integration stopped early"
    elif final_err >= tol and np.max(rates_T) < 1e-3 * final_err:
        # a steady state, but not the plant's equilibrium: LQ without integral action on a plant that
        # differs from the design (n > 1, perturbed coefficients) keeps an offset
        ok, reason = False, (f"not converged to the plant's equilibrium: settled with an offset (max|w(T)| = "
                             f"{final_err:.2e} rad, depth {Y[-1, 0] - final_ls.depth:+.3f} m from the target; "
                             f"rates ~ 0) at T = {T:g} s")
    elif final_err >= tol:
        ok, reason = False, f"not converged: max|w(T)| = {final_err:.2e} >= {tol:g} (rad, rad/s) at T = {T:g} s"
    else:
        ok, reason = True, "converged"
    criterion = (f"|attitude| <= 45 deg throughout, finite state, max|x(T) - x_eq| < {tol:g} (rad, rad/s), "
                 f"T = {T:g} s; {sim.steps}")
    if predicted is not None:
        criterion += (f"; simulated to t = {predicted['t']:g} s, then x(T) from the loop's linearisation "
                      f"(within {PREDICT_RADIUS:g} of the equilibrium)")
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


def build_schedule(ls: LoopSetup, nominal: Params, plant: Params, switches=(), references=(), **setup_kw) -> list:
    """Switch events in time order from switches [(t [s], depth [m], reset)] (a bank member designed at
    that depth) and references [(t [s], depth [m], ramp [s])] (an LQI reference change, applied to the
    design active at that time: after a switch, to the new controller)."""
    timeline = sorted([(t, 0, d, r) for t, d, r in switches] + [(t, 1, d, rp) for t, d, rp in references])
    events, current = [], ls
    for t, kind, d, extra in timeline:
        if kind == 0:
            current = setup(ls.controller, nominal, plant, ls.n, depth=d, **setup_kw)
            events.append(Switch(t, current, bool(extra)))
        else:
            start = float(cl.unpack_c(current.c)["r"][0])
            current = (with_reference(current, start, (d - start) / extra, t, t + extra) if extra > 0
                       else with_reference(current, d))
            events.append(Switch(t, current))
    return events


def parse_schedule(a, ls, nominal, plant, n, prof) -> list:
    """--switch and --reference into Switch events (designs at other depths, LQI reference changes)."""
    lists = {"switch": [], "reference": []}
    for text, kind in ((a.switch, "switch"), (a.reference, "reference")):
        for item in filter(None, (s.strip() for s in text.split(","))):
            f = item.split(":")
            try:
                t, depth = float(f[0]), float(f[1])
                extra = f[2] if len(f) > 2 else ""
                if len(f) > 3:
                    raise ValueError
                if kind == "reference":
                    extra = float(extra) if extra else 0.0
            except (ValueError, IndexError):
                raise ParameterError(f"--{kind} entries are T:DEPTH[:{'reset' if kind == 'switch' else 'RAMP'}] "
                                     f"(s, m), got {item!r}") from None
            if kind == "switch" and extra not in ("", "reset"):
                raise ParameterError(f"--switch: the third field may only be 'reset', got {extra!r}")
            lists[kind].append((t, depth, extra == "reset" if kind == "switch" else extra))
    return build_schedule(ls, nominal, plant, lists["switch"], lists["reference"], profile=prof,
                          u_limit_deg=a.u_limit, eps=a.eps)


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
                    help="RK4 step [s] throughout (default: 0.005, with 0.001 for the first 1 s under the "
                         "high-gain observer, whose peaking needs it)")
    ap.add_argument("--csv", default=None, help="write the time series to this CSV file (deg, deg/s, m)")
    ap.add_argument("--plot", default=None, help="write the dissertation's figure set to this PNG")
    ap.add_argument("--switch", default="", metavar="T:DEPTH[:reset],...",
                    help="gain switching: at T [s] switch to the controller designed at DEPTH [m] (reset: zero "
                         "the LQI integrator), e.g. 10:85.205,200:50.205; T a multiple of 1 s")
    ap.add_argument("--reference", default="", metavar="T:DEPTH[:RAMP],...",
                    help="LQI reference schedule: from T [s] the depth reference is DEPTH [m], reached by a ramp "
                         "of RAMP seconds (default 0: a step), e.g. 20:48.205,40:46.205")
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
    ax[2, 1].semilogy(t, np.maximum(res.W, max(float(np.nanmax(res.W)) * 1e-12, 1e-300)))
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
        schedule = parse_schedule(a, ls, nominal, plant, n, prof)
        print(f"compiling / loading the closed loop (n = {n}, {a.controller}) ...", file=sys.stderr, flush=True)
        sim = Simulator(n, a.controller, h=a.h)
        res = simulate(sim, ls, np.radians(w0), a.T, schedule=schedule)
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
