"""The integration engines of the closed loop: error-controlled (default) or fixed-step RK4, both compiled C.

Default: Rodas4 (tuvgen/loop/native/adaptive.c, tuvgen.loop.adaptive), an L-stable Rosenbrock method with the
loop's exact generated Jacobian, error control (rtol, atol), events at the real discontinuities (gain
switches, ramp ends) and 20 ms samples by dense output; a whole run is one C call. Why: the loop is mildly
stiff (observer poles -70 +- 71i rad/s, plant poles to -45/s), so explicit methods are limited by stability,
not accuracy; Rodas4 takes a few hundred to a few thousand steps for a 431 s run where RK4 takes 86 000
(BENCHMARKS_SIM.md). DP5 and Tsit5 (explicit pairs, same driver) and RK4 (method "rk4", below) stay for
comparison.

RK4: the loop is non-smooth (saturation) and mildly stiff; |lambda h| <= 0.5 at h = 5 ms is well inside
RK4's stability region. The observer's peaking needs 1 ms for accuracy, so observer runs take 1 ms for the
first 1 s (default_steps). RK4 steps, samples (20 ms) and chunks (1 s) are one CasADi function generated as
C, compiled once (cached by hash) and called through ctypes (tuvgen.loop.cfunc); Python only loops over
chunks, which gives early exit, gain / reference schedules and progress.

Either way a batch of runs goes to a thread pool: the compiled call releases the GIL, so both cores work.
"""
from __future__ import annotations

import gc
import math
import os
import threading
from concurrent.futures import ThreadPoolExecutor

import casadi as ca
import numpy as np

from tuvgen import defaults
from tuvgen.errors import ParameterError
from tuvgen.loop import controllers as _controllers
from tuvgen.loop.adaptive import METHODS, STATUS, NativeLoop
from tuvgen.loop.cfunc import CFunction
from tuvgen.loop.closedloop import build
from tuvgen.loop.vectors import (CONTROLLER_DATA, ENVIRONMENT, SIGNAL_SLOTS, Layout, accumulator, aux_layout,
                                 sample_layout)
from tuvgen.model.ccache import upgraded
from tuvgen.model.loader import DEFAULT_CABLE, compile_functions, parse_cable
from tuvgen.model.state import attitude_index, state_size

_UPGRADE = threading.Lock()
MAX_RK4_STEPS = 2000  # RK4 steps per sample (each is unrolled into the compiled chunk: memory and compile time)


def check_rk4_step(h: float, sample: float = defaults.SAMPLE, name: str = "--h") -> None:
    """Refuse an RK4 step so small that a sample needs more than MAX_RK4_STEPS of them (before anything is built)."""
    if isinstance(h, (int, float)) and math.isfinite(h) and h > 0 and sample / h > MAX_RK4_STEPS:
        raise ParameterError(f"step {name} = {h:g} s gives {sample / h:.3g} RK4 steps per {sample:g} s sample: at "
                             f"most {MAX_RK4_STEPS} (h >= {sample / MAX_RK4_STEPS:g} s)")


def default_steps(controller) -> tuple[float, float, float]:
    """(h_start [s], t_start [s], h [s]): the RK4 step for the first t_start seconds and after.

    The high-gain observer's peaking (attitude ~45 deg at 0.27 s from the C2 id_max deviation) needs
    a fine step: its peak is 42.45 deg at h = 5 ms, 44.83 at 2.5 ms, 45.01 at 1 ms against 45.09 in
    an independent reimplementation. Once the estimation error has decayed (real part of the error
    poles -70/s: a factor e^-70 after 1 s) the loop is smooth and 5 ms is as accurate as the plant
    needs (|lambda h| = 0.5 for the observer poles, well inside RK4's stability region). So observers
    with a peaking start run 1 ms for 1 s, then 5 ms; the others 5 ms throughout. tests/test_simulate.py
    checks both against a tight reference."""
    if _controllers.get(controller).observer.fine_start:
        return defaults.STEP_OBSERVER_START, defaults.OBSERVER_START_S, defaults.STEP
    return defaults.STEP, 0.0, defaults.STEP


def steps_text(h_start: float, t_start: float, h: float) -> str:
    if t_start > 0 and h_start != h:
        return f"RK4 h = {h_start * 1e3:g} ms for {t_start:g} s, then {h * 1e3:g} ms"
    return f"RK4 h = {h * 1e3:g} ms"


def engine_text(method: str | None = None, rtol: float | None = None, atol: float | None = None,
                controller=None) -> str:
    """The integration of a Simulator built with these options (defaults: defaults.METHOD, RTOL, ATOL), in words."""
    method = defaults.METHOD if method is None else method
    if method == "rk4":
        return steps_text(*default_steps(_controllers.get(controller or "lq-state")))
    name = {"rodas4": "Rodas4", "ros34pw2": "ROS34PW2", "dp5": "DP5", "tsit5": "Tsit5"}[method]
    return (f"{name} error-controlled, rtol {defaults.RTOL if rtol is None else rtol:g}, "
            f"atol {defaults.ATOL if atol is None else atol:g}")


def rk4_step(rhs: ca.Function, ns: int, h: float, aux_l: Layout) -> ca.Function:
    """One RK4 step of the loop, carrying t and the running extremes (attitude and flow at the step's
    end, link tensions at its start, where they share the first stage's accelerations):

    step(acc, pp, pc, c, e) -> acc_next, acc in the layout vectors.accumulator(ns)."""
    acc_l = accumulator(ns)
    acc, A = acc_l.sym("acc")
    pp = ca.SX.sym("pp", rhs.size1_in(2))
    pc = ca.SX.sym("pc", rhs.size1_in(3))
    c = ca.SX.sym("c", rhs.size1_in(4))
    e = ca.SX.sym("e", rhs.size1_in(5))
    s, t = A["s"], A["t"]
    f = lambda ss, tt: rhs(ss, tt, pp, pc, c, e)[0]
    k1, _, _, aux0 = rhs(s, t, pp, pc, c, e)
    ten = aux_l.unpack(aux0)["tension"]
    k2 = f(s + h / 2 * k1, t + h / 2)
    k3 = f(s + h / 2 * k2, t + h / 2)
    k4 = f(s + h * k3, t + h)
    s_next = s + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    _, _, _, aux = rhs(s_next, t + h, pp, pc, c, e)
    X = aux_l.unpack(aux)
    nxt = ca.vertcat(s_next, t + h, ca.fmax(A["peak_attitude"], ca.fabs(X["attitude"])), ca.fmin(A["min_vx"], X["min_vx"]),
                     ca.fmin(A["min_tension"], ca.mmin(ten)), ca.fmax(A["max_tension"], ca.mmax(ten)),
                     ca.fmax(A["max_tow_tension"], ten[0]))
    # common-subexpression elimination across the four stages and the inlined model functions (ode,
    # lie, T^-1 share most of their terms): 20-30 % fewer operations per step
    return ca.Function("rk4_step", [acc, pp, pc, c, e], [ca.cse(nxt)], ["acc", "pp", "pc", "c", "e"], ["acc_next"])


class Simulator:
    """Compiled closed loop for (plant order n, controller). Build once, run many.

    n plant order; controller a registered name (tuvgen.loop.controllers); cable the plant's cable model.
    method: "rodas4" (default), "dp5", "tsit5", "ros34pw2" (a Rosenbrock-W method that may reuse its Jacobian,
    adaptive.JAC_EVERY; for comparison, BENCHMARKS_STIFF.md) (error-controlled, tuvgen.loop.adaptive; rtol, atol the
    per-step tolerances, defaults.RTOL / ATOL) or "rk4" (fixed step, implied by h: h [s], default 5 ms; h_start,
    t_start a finer step for the first t_start seconds, default 1 ms for 1 s with the high-gain observer,
    see default_steps; an explicit h alone means one step throughout). sample the spacing of stored
    samples [s] (20 ms); samples_per_chunk samples per chunk (1 s): the grid on which a schedule may switch
    gains, the linear-tail prediction is tried, and RK4 runs hand back to Python.
    """

    def __init__(self, n: int, controller, h: float | None = None, *, method: str | None = None,
                 rtol: float | None = None, atol: float | None = None, h_start: float | None = None,
                 t_start: float | None = None, sample: float = defaults.SAMPLE,
                 samples_per_chunk: int = defaults.CHUNK_SAMPLES, compiled: bool = True,
                 cable: str = DEFAULT_CABLE):
        self.controller = _controllers.get(controller)
        self.cable = parse_cable(cable)
        if method is None:  # a fixed step asked for is RK4's
            method = "rk4" if (h is not None or h_start is not None) else defaults.METHOD
        method = str(method)
        if method not in (*METHODS, "rk4"):
            raise ParameterError(f"--method must be one of {', '.join([*METHODS, 'rk4'])}, got {method!r}")
        if method != "rk4":
            if h is not None or h_start is not None or t_start is not None:
                raise ParameterError(f"--h {h} s is the step of --method rk4; the {method} engine chooses its own "
                                     f"steps (set its accuracy with --rtol / --atol)")
            rtol = defaults.RTOL if rtol is None else float(rtol)
            atol = defaults.ATOL if atol is None else float(atol)
            if not (math.isfinite(rtol) and 0 < rtol < 1):
                raise ParameterError(f"--rtol must be in (0, 1), got {rtol:g} (e.g. 1e-6)")
            if not (math.isfinite(atol) and atol > 0):
                raise ParameterError(f"--atol must be > 0 (rad, rad/s), got {atol:g} (e.g. 1e-8)")
            if not compiled:
                raise ParameterError(f"the {method} engine is compiled C; compiled=False needs method='rk4'")
        elif rtol is not None or atol is not None:
            raise ParameterError("--rtol / --atol set the error control of the adaptive methods; --method rk4 "
                                 "takes a fixed step --h")
        self.method, self.rtol, self.atol = method, rtol, atol
        if method == "rk4":
            d_hs, d_ts, d_h = default_steps(self.controller)
            if h is None:
                h = d_h
                h_start = d_hs if h_start is None else h_start
                t_start = d_ts if t_start is None else t_start
            else:
                h_start = h if h_start is None else h_start
                t_start = 0.0 if t_start is None else t_start
            for name, v in (("--h", h), ("h_start", h_start)):
                check_rk4_step(v, sample, name)
                if not (math.isfinite(v) and v > 0) or abs(sample / v - round(sample / v)) > 1e-9:
                    raise ParameterError(f"step {name} = {v} s must be > 0 and divide the sample spacing {sample} s "
                                         f"(e.g. 0.005, 0.002, 0.001)")
        else:
            t_start = 0.0
        self.n, self.h, self.h_start, self.sample = n, h, h_start, sample
        self.samples_per_chunk = samples_per_chunk
        self.rhs = build(n, self.controller, self.cable)
        self.ns = state_size(n) + self.controller.extra_states
        self.acc = accumulator(self.ns)
        self.samples = sample_layout(n)
        k_start = t_start / self.chunk_seconds
        if abs(k_start - round(k_start)) > 1e-9:
            raise ParameterError(f"t_start = {t_start} s must be a multiple of the chunk {self.chunk_seconds} s")
        self.k_start = int(round(k_start)) if method == "rk4" and h_start != h else 0
        self.backend = "c" if compiled else "vm"
        self._last_events = None  # (segments, e, T, events) of the last adaptive run (_run_adaptive)
        self.native = None
        if method != "rk4":
            try:
                self.native = NativeLoop(self.rhs, self.ns, attitude_index(n), state_size(n), self.samples,
                                         "-O2" if n <= 3 else "-O1")
            except OSError as exc:
                raise ParameterError(f"{exc}; the {method} engine needs a C compiler (or use --method rk4, which "
                                     f"falls back to CasADi's virtual machine)") from None
        # the loop's Jacobians (predict_tail) and outputs at a single state (the t = 0 sample), compiled
        # too: in the VM they cost ~0.4 ms a call and hold the GIL against the other threads. The adaptive
        # engine's library already has the Jacobian and the sample row; only du/ds is compiled beside it.
        sx = [ca.SX.sym(nm, self.rhs.size1_in(i)) for i, nm in enumerate(["s", "t", "pp", "pc", "c", "e"])]
        sdot, u_app, y_, aux_ = self.rhs(*sx)
        tag = self.rhs.name()
        du = ca.Function(f"loop_du_{tag}", sx, [ca.densify(ca.jacobian(u_app, sx[0])), u_app])
        if self.native is not None:
            jac, out = self.native.compiled("jac"), self.native.compiled("out")
            de0 = np.zeros(SIGNAL_SLOTS.stop - SIGNAL_SLOTS.start)  # a steady environment (the tail's)
            self._jac = lambda *a: (lambda r: (r[0], r[2]))(jac(*a, de0))  # (J, df/dt, sdot) -> (J, sdot)
            self._out = out
            self._du = self._compiled(du, du.name())
        else:
            loop_fns = (ca.Function(f"loop_jac_{tag}", sx, [ca.densify(ca.jacobian(sdot, sx[0])), sdot]), du,
                        ca.Function(f"loop_out_{tag}", sx, [u_app, y_, aux_]))
            self._jac, self._du, self._out = loop_fns
            if compiled:
                try:
                    self._jac, self._du, self._out = self._compiled(loop_fns[0], loop_fns[0].name(), loop_fns[1:])
                except (OSError, RuntimeError):
                    pass  # the VM versions stay (a missing compiler is reported once, by the chunks below)
            self.chunk = self._chunk(h)
            self.chunk_start = self._chunk(h_start) if self.k_start else self.chunk

    @property
    def steps(self) -> str:
        """The integration in words, for criteria and reports."""
        if self.method != "rk4":
            return engine_text(self.method, self.rtol, self.atol)
        return steps_text(self.h_start, self.k_start * self.chunk_seconds, self.h)

    @property
    def t_tol(self) -> float:
        """How close to T [s] a run's last sample must be to count as reaching T (RK4 accumulates t)."""
        return 0.5 * self.h if self.method == "rk4" else 1e-9

    @property
    def chunk_seconds(self) -> float:
        """Duration of one compiled chunk [s]: the grid on which schedules may switch."""
        return self.sample * self.samples_per_chunk

    def _chunk(self, h):
        """One compiled chunk: samples_per_chunk samples of sample/h RK4 steps each, with the sample
        layout (vectors.sample_layout(n)) at each."""
        M = int(round(self.sample / h))
        step = rk4_step(self.rhs, self.ns, h, aux_layout(self.n))
        syms = [ca.MX.sym(nm, step.size1_in(i)) for i, nm in enumerate(["acc", "pp", "pc", "c", "e"])]
        acc, pp, pc, c, e = syms
        last = step.mapaccum("inner", M)(*syms)[:, -1]
        # the applied input, outputs and estimate at each stored sample, so that no Python (and no
        # CasADi VM) evaluation is needed afterwards
        _, u_s, y_s, aux_s = self.rhs(last[:self.ns], last[self.ns], pp, pc, c, e)
        macro = ca.Function("macro", syms, [last, ca.vertcat(u_s, y_s, aux_s)])
        chunk = macro.mapaccum("chunk", self.samples_per_chunk)
        name = f"sim_{self.rhs.name()}_h{int(round(h * 1e6))}us"
        traj, samp = chunk(*syms)
        fn = ca.Function(name, syms, [traj, samp], ["acc", "pp", "pc", "c", "e"], ["traj", "samples"])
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
        lib = compile_functions(name, (fn, *extra), "-O2" if self.n <= 3 else "-O1")
        if not extra:
            return CFunction(lib, name, fn)
        return tuple(CFunction(lib, f.name(), f) for f in (fn, *extra))

    def outputs(self, s, t, pp, pc, c, e) -> np.ndarray:
        """The sample layout (vectors.sample_layout(n)) at one loop state: u, y, attitude, min v_x, x_hat, tensions."""
        return np.concatenate([np.array(v).ravel() for v in self._out(s, t, pp, pc, c, e)])

    def run_one(self, acc0, pp, pc, segments, T, e, stop_on_failure=True, finish=None, progress=None,
                stop_on_slack=True, signal=None):
        """Integrate one run to T [s] from acc0 (layout self.acc).

        segments: [(start time [s], controller data c, reset integrator?), ...] sorted, the first at 0. At
        a segment start c is replaced and, if asked, the LQI integrator state is set to 0 (RK4: starts
        on the chunk grid). e: the environment vector (vectors.ENVIRONMENT). finish: None, or (x_end
        (2n+2,), t_quiet [s]) to end the run by linear prediction once, after t_quiet (no more events),
        the plant is within PREDICT_RADIUS of x_end at a chunk boundary (see predict_tail). progress:
        None or a callable(seconds done). Returns (traj (acc.size, N), samples (samples.size, N),
        predicted, info): the accumulator and the sample at the N stored samples (t = 0, every `sample` s,
        T, and where the run stopped), None or the predicted loop state at T, and what the integrator did
        (info: method, steps, rejected, status, ...). A state that is no longer finite always ends the
        run; stop_on_slack ends it at a slack cable link (tension <= 0: outside the rigid-link model;
        without it the rigid-link equations are integrated on, as the dissertation does, and the result
        flags the run invalid); stop_on_failure also ends it once the attitude limit is passed. signal: None
        or the moving environment (the tow point's heave, a gust of the current) as (t0, dt, nodes (K, 3 m),
        first e slot) (tuvgen.loop.adaptive.environment_signal), written into e's z0, z0dot, z0ddot and / or
        gust, gust_dot, gust_ddot along the run (adaptive methods only)."""
        if self.method != "rk4":
            return self._run_adaptive(acc0, pp, pc, segments, T, e, stop_on_failure, finish, progress, stop_on_slack,
                                      signal)
        if signal is not None:
            raise ParameterError("a heaving tow point (--heave, --sea) or gusts of the current need an error-controlled "
                                 "--method (rodas4, dp5, tsit5): the RK4 engine's compiled chunks take a constant "
                                 "environment")
        chunk_segments = []
        for t_k, c, reset in segments:
            k = t_k / self.chunk_seconds
            if abs(k - round(k)) > 1e-9:
                raise ParameterError(f"switch time {t_k:g} s must be a multiple of {self.chunk_seconds:g} s with "
                                     f"--method rk4 (the compiled chunk)")
            chunk_segments.append((int(round(k)), c, reset))
        traj, samp, predicted = self._run_rk4(acc0, pp, pc, chunk_segments, T, e, stop_on_failure, finish, progress,
                                              stop_on_slack)
        # the t = 0 column (the adaptive engine writes its own): acc0, and the sample from the loop function
        samp0 = self.outputs(np.asarray(acc0)[self.acc.slice("s")], 0.0, pp, pc, chunk_segments[0][1], e)
        traj = np.concatenate([np.asarray(acc0, float)[:, None], traj], axis=1)
        samp = np.concatenate([samp0[:, None], samp], axis=1)
        t_end = float(traj[self.acc.slice("t").start, -1])
        steps = int(round(min(t_end, self.k_start * self.chunk_seconds) / self.h_start
                          + max(0.0, t_end - self.k_start * self.chunk_seconds) / self.h))
        return traj, samp, predicted, {"method": "rk4", "steps": steps, "rejected": 0, "status": "fixed step"}

    def _run_rk4(self, acc0, pp, pc, segments, T, e, stop_on_failure, finish, progress, stop_on_slack):
        """run_one for RK4: segments [(first chunk index, c, reset)]; returns (traj, samples, predicted)."""
        starts = {k: (c, reset) for k, c, reset in segments}
        n_chunks = max(1, int(math.ceil(T / self.chunk_seconds - 1e-9)))
        trajs, samps = [], []
        acc = np.array(acc0, float)
        c = segments[0][1]
        nx = state_size(self.n)
        s_sl = self.acc.slice("s")
        i_t, i_peak = self.acc.slice("t").start, self.acc.slice("peak_attitude").start
        i_slack = self.acc.slice("min_tension").start
        law_sl = slice(self.ns - self.controller.law.size, self.ns)
        predicted = None
        next_try = 0  # after a failed prediction, simulate 10 more chunks before trying again
        for k in range(n_chunks):
            if k in starts:
                c, reset = starts[k]
                if reset and self.controller.law.integral:
                    acc = acc.copy()
                    acc[law_sl] = 0.0
            traj, samp = (self.chunk_start if k < self.k_start else self.chunk)(acc, pp, pc, c, e)
            trajs.append(traj)
            samps.append(samp)
            acc = traj[:, -1]
            if progress is not None:
                progress((k + 1) * self.chunk_seconds)
            if not np.all(np.isfinite(acc[s_sl])) or (stop_on_slack and acc[i_slack] <= 0):
                break
            if stop_on_failure and acc[i_peak] > defaults.ATTITUDE_LIMIT:
                break
            t = acc[i_t]
            # strictly after t_quiet: the chunk that starts at the last event must have run with it
            if (finish is not None and k + 1 < n_chunks and k >= next_try and t > finish[1] + 1e-6
                    and np.max(np.abs(acc[:nx] - finish[0])) < defaults.PREDICT_RADIUS):
                predicted = self.predict_tail(acc[s_sl], t, pp, pc, c, e, T)
                if predicted is not None:
                    break
                next_try = k + 10
        return np.concatenate(trajs, axis=1), np.concatenate(samps, axis=1), predicted

    def events(self, segments, e, T):
        """The segments and the kinks of the loop's time dependence, as the adaptive engine's events:
        (times (k,), controller data (k, nc), reset (k,)). Kinks: the ends of the towing-speed ramp
        (environment e) and of each segment's reference ramp (its c); a restart there keeps the error
        control from stepping blindly across a jump in a derivative."""
        E = ENVIRONMENT.unpack(np.asarray(e, float))
        ramp = [float(E["t1"]), float(E["t2"])] if E["t2"] > E["t1"] else []
        out = [(float(t), np.asarray(c, float), bool(r), 0) for t, c, r in segments]
        for i, (t0, c, _) in enumerate(segments):
            t_next = segments[i + 1][0] if i + 1 < len(segments) else T
            C = CONTROLLER_DATA.unpack(np.asarray(c, float))
            kinks = ramp + ([float(C["t_r0"]), float(C["t_r1"])] if C["t_r1"] > C["t_r0"] else [])
            out += [(tk, np.asarray(c, float), False, 1) for tk in kinks if t0 + 1e-9 < tk < min(t_next, T) - 1e-9]
        out.sort(key=lambda v: (v[0], v[3]))
        return (np.array([v[0] for v in out]), np.array([v[1] for v in out]), np.array([v[2] for v in out]))

    def _upgrade_native(self) -> None:
        """Use the optimised build of the loop once its background build is done, when the first build was the
        quick one (tuvgen.model.ccache.compile_library: the same arithmetic, ~5x faster a call)."""
        if self.native is not None and upgraded(self.native.lib_path) is not None:
            with _UPGRADE:
                if upgraded(self.native.lib_path) is not None:
                    self.native = NativeLoop(self.rhs, self.ns, attitude_index(self.n), state_size(self.n),
                                             self.samples, "-O2" if self.n <= 3 else "-O1")

    def _run_adaptive(self, acc0, pp, pc, segments, T, e, stop_on_failure, finish, progress, stop_on_slack, signal):
        """run_one for the error-controlled methods: one C call per run (progress watches it from Python without
        cutting it, so a watched run is the unwatched one bit for bit; a second call only after a failed tail
        prediction)."""
        self._upgrade_native()
        A, ns = self.acc, self.ns
        last = self._last_events  # a batch's runs share their segments and e: their events are derived once
        if last is not None and last[0] is segments and last[2] == T and np.array_equal(last[1], e):
            seg_t, seg_c, seg_r = last[3]
        else:
            seg_t, seg_c, seg_r = self.events(segments, e, T)
            self._last_events = (segments, np.array(e, float), T, (seg_t, seg_c, seg_r))
        law = self.controller.law
        reset_range = (ns - law.size, ns) if law.integral else (0, 0)
        acc0 = np.asarray(acc0, float)
        s, t = acc0[A.slice("s")].copy(), float(acc0[A.slice("t").start])
        # the running extremes start from acc0's (the accumulator layout's names for them)
        ext = {k: float(acc0[A.slice(a).start]) for k, a in (
            ("peak", "peak_attitude"), ("min_vx", "min_vx"), ("min_ten", "min_tension"), ("max_ten", "max_tension"),
            ("max_tow", "max_tow_tension"))}
        ext["t_peak"] = t
        quiet = None
        if finish is not None:
            quiet = [self.samples_per_chunk, float(finish[1]), 0.0, defaults.PREDICT_RADIUS,
                     np.asarray(finish[0], float)]
        trajs, rows, predicted, h0 = [], [], None, 0.0
        info = {"method": self.method, "steps": 0, "rejected": 0, "forced": 0, "f_evals": 0, "jacobians": 0,
                "status": "reached T", "t_stop": None}
        while True:  # one call to T (progress is watched, not cut into pieces); again only after a failed tail
            t_to = T
            # a segment that starts exactly where this call starts (a restart after a tail): its reset is due now
            at = np.where((np.abs(seg_t - t) <= 1e-9 * max(1.0, t)) & seg_r)[0]
            if t > 0 and at.size:
                s[reset_range[0]:reset_range[1]] = 0.0
            traj, row, st = self.native.integrate(
                s, t, t_to, pp, pc, e, seg_t, seg_c, seg_r, reset_range, method=self.method, rtol=self.rtol,
                atol=self.atol, dt=self.sample, hmin=defaults.HMIN, h0=h0, att_limit=defaults.ATTITUDE_LIMIT,
                stop_attitude=stop_on_failure, stop_slack=stop_on_slack, max_steps=defaults.MAX_STEPS - info["steps"],
                quiet=quiet, extremes=ext, emit_start=not trajs,
                signal=signal, watch=progress)
            trajs.append(traj)
            rows.append(row)
            info["steps"] += st.nsteps
            info["rejected"] += st.nreject
            info["forced"] += st.nforced
            info["f_evals"] += st.nfev
            info["jacobians"] += st.njev
            info["status"], info["t_stop"] = STATUS[st.status], float(st.t_end)
            ext, h0 = st.extremes(), st.h_last
            if traj.shape[0]:
                s, t = traj[-1, :ns].copy(), float(traj[-1, ns])
            if st.status == 7:  # quiet: try the linear tail
                c_now = seg_c[np.searchsorted(seg_t, t, side="right") - 1]
                predicted = self.predict_tail(s, t, pp, pc, c_now, e, T)
                if predicted is not None:
                    info["status"] = "predicted"
                    break
                quiet[2] = t + 10 * self.chunk_seconds  # simulate 10 more chunks before the next try
                continue
            if st.status != 0 or t >= T - 1e-9 * max(1.0, T):
                break
        if progress is not None:
            progress(min(t, T))
        traj = trajs[0] if len(trajs) == 1 else np.concatenate(trajs, axis=0)
        row = rows[0] if len(rows) == 1 else np.concatenate(rows, axis=0)
        return traj.T, row.T, predicted, info

    def predict_tail(self, s, t, pp, pc, c, e, T):
        """The loop state at T from s at t by the loop's exact linearisation about its equilibrium:
        s(T) = s_eq + expm(J (T - t)) (s - s_eq), with s_eq found by Newton from s and J the Jacobian
        of the compiled loop there. The neglected terms are O(|s - s_eq|^2); tests compare this
        with the full simulation. None when Newton fails, J is not Hurwitz or its eigenbasis is near-defective
        (cond >= 1e8; then we simulate on)."""
        se = np.array(s, float)
        for _ in range(10):
            J, f = (np.array(v) for v in self._jac(se, t, pp, pc, c, e))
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
        nx = state_size(self.n)  # the equilibrium Newton found must be the plant's nearby one
        if np.max(np.abs(se[:nx] - s[:nx])) > 10 * defaults.PREDICT_RADIUS:
            return None
        lam, V = np.linalg.eig(J)  # s(tau) - s_eq = V exp(lam tau) V^-1 (s - s_eq)
        if np.max(lam.real) >= 0 or np.linalg.cond(V) >= 1e8:  # unstable, or a near-defective basis: simulate on
            return None
        # the prediction is linear only if the wings stay off their limit along it: check the applied
        # input u(s) ~ u(s_eq) + Du (s - s_eq) on a time grid of the remaining horizon (90 % of the limit)
        Du, u_eq = (np.array(v) for v in self._du(se, t, pp, pc, c, e))
        lim = 0.9 * float(CONTROLLER_DATA.get(c, "u_limit"))
        h = max(T - t, 1e-9)
        taus = np.concatenate([[0.0], np.geomspace(min(0.01, h / 2), h, 60)])  # ends at T - t exactly
        a = np.linalg.solve(V, (s - se).astype(complex))  # on the whole grid at once
        ds = (np.exp(np.outer(taus, lam)) * a) @ V.T
        if np.max(np.abs(u_eq.ravel()[None, :] + ds.real @ Du.T)) > lim:
            return None
        # x(T) on the same eigenbasis: the grid's last point is T - t (scipy's expm of J (T - t) cost ~10 ms here)
        return {"t": float(t), "s_T": se + ds[-1].real, "s_eq": se}

    def run_many(self, jobs, T, stop_on_failure=True, workers: int | None = None, post=None, progress=None,
                 stop_on_slack=True):
        """Several runs, jobs = [dict(acc0, pp, pc, segments, e, finish)], on `workers` threads
        (default: all cores). The compiled call releases the GIL, so the threads run in parallel.
        post(i, traj, samples, predicted, info), if given, is applied in the worker (the result assembly
        runs in parallel too)."""
        workers = workers or os.cpu_count() or 1
        post = post or (lambda i, traj, samp, pred, info: (traj, samp, pred, info))

        def work(i):
            j = jobs[i]
            return post(i, *self.run_one(j["acc0"], j["pp"], j["pc"], j["segments"], T, j["e"],
                                         stop_on_failure, j.get("finish"), progress if len(jobs) == 1 else None,
                                         stop_on_slack, j.get("signal")))

        # a batch makes no reference cycles, but its results (dicts, lists) are enough new objects to set off the
        # cyclic collector's full traversals of the heap mid-batch (~2.5 ms a run measured in a 100-run batch);
        # it is paused for the batch and left as it was
        paused = gc.isenabled() and len(jobs) > 1
        if paused:
            gc.disable()
        try:
            if self.backend != "c" or workers == 1 or len(jobs) == 1:
                return [work(i) for i in range(len(jobs))]
            with ThreadPoolExecutor(min(workers, len(jobs))) as ex:
                return list(ex.map(work, range(len(jobs))))
        finally:
            if paused:
                gc.enable()


__all__ = ["Simulator", "default_steps", "engine_text", "steps_text", "rk4_step"]
