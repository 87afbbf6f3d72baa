"""The integration engines of the closed loop: error-controlled (default) or fixed-step RK4, both compiled C.

Default: RODASP (Steinebach's coefficients for Rodas4's scheme; tuvgen/loop/native/adaptive.c, tuvgen.loop.adaptive;
Rodas4 itself is method "rodas4", the default before issue 24), an L-stable Rosenbrock method with the
loop's exact generated Jacobian, error control (rtol, atol), events at the real discontinuities (gain
switches, ramp ends) and 20 ms samples by dense output; a whole run is one C call. Why: the loop is mildly
stiff (observer poles -70 +- 71i rad/s, plant poles to -45/s), so explicit methods are limited by stability,
not accuracy; Rodas4 takes a few hundred to a few thousand steps for a 431 s run where RK4 takes 86 000
(BENCHMARKS_SIM.md). DP5 and Tsit5 (explicit pairs, same driver) and RK4 (method "rk4", below) stay for
comparison.

RK4 (its step, default_steps and one step of the loop: tuvgen.loop.rk4): RK4 steps, samples (20 ms) and chunks
(1 s) are one CasADi function generated as C, compiled once (cached by hash) and called through ctypes
(tuvgen.loop.cfunc); Python only loops over chunks, which gives early exit, gain / reference schedules and
progress.

Near the end equilibrium a study's run may end by the loop's linearisation (tuvgen.loop.tail.predict_tail).
Either way a batch of runs goes to a thread pool: the compiled call releases the GIL, so both cores work.
"""
from __future__ import annotations

import bisect
import functools
import gc
import math
import os
import threading
import time

import casadi as ca
import numpy as np

from tuvgen import defaults
from tuvgen.errors import ParameterError
from tuvgen.loop import controllers as _controllers
from tuvgen.config.integration import Integration
from tuvgen.loop.adaptive import METHODS, STATUS, Call, NativeLoop, Steps
from tuvgen.loop.cfunc import CFunction
from tuvgen.loop.events import KeptEvents, loop_events
from tuvgen.loop.closedloop import build
# the RK4 pieces' home was here: their names are this module's too (__all__)
from tuvgen.loop.rk4 import MAX_RK4_STEPS, check_rk4_step, default_steps, engine_text, rk4_step, steps_text
from tuvgen.loop.tail import NativeTail, predict_tail
from tuvgen.loop.threads import run_then_post
from tuvgen.loop.vectors import SIGNAL_SLOTS, accumulator, aux_layout, sample_layout
from tuvgen.model.ccache import upgraded
from tuvgen.model.loader import DEFAULT_CABLE, compile_functions, parse_cable
from tuvgen.model.recipes import compile_recipe, package_text
from tuvgen.model.state import attitude_index, state_size

_UPGRADE = threading.Lock()  # one thread swaps in the optimised loop library (Simulator._upgrade_native)


class Simulator:
    """Compiled closed loop for (plant order n, controller). Build once, run many.

    n plant order; controller a registered name (tuvgen.loop.controllers); cable the plant's cable model.
    method: "rodasp" (default), "rodas4", "dp5", "tsit5", "ros34pw2" (a Rosenbrock-W method that may reuse its Jacobian,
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
            raise ParameterError(f"method must be one of {', '.join([*METHODS, 'rk4'])}, got {method!r}",
                                 field="method")
        if method != "rk4":
            if h is not None or h_start is not None or t_start is not None:
                raise ParameterError(f"h = {h} s is the step of method rk4; the {method} engine chooses its own "
                                     f"steps (set its accuracy with rtol / atol)",
                                     field=("h", "method", "rtol", "atol"))
            rtol = defaults.RTOL if rtol is None else float(rtol)
            atol = defaults.ATOL if atol is None else float(atol)
            if not (math.isfinite(rtol) and 0 < rtol < 1):
                raise ParameterError(f"rtol must be in (0, 1), got {rtol:g} (e.g. 1e-6)", field="rtol")
            if not (math.isfinite(atol) and atol > 0):
                raise ParameterError(f"atol must be > 0 (rad, rad/s), got {atol:g} (e.g. 1e-8)", field="atol")
            if not compiled:
                raise ParameterError(f"the {method} engine is compiled C; compiled=False needs method='rk4'")
        elif rtol is not None or atol is not None:
            raise ParameterError("rtol / atol set the error control of the adaptive methods; method rk4 takes a fixed "
                                 "step h", field=("rtol", "atol", "method", "h"))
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
            for name, v in (("h", h), ("h_start", h_start)):
                check_rk4_step(v, sample, name)
                if not (math.isfinite(v) and v > 0) or abs(sample / v - round(sample / v)) > 1e-9:
                    raise ParameterError(f"step {name} = {v} s must be > 0 and divide the sample spacing {sample} s "
                                         f"(e.g. 0.005, 0.002, 0.001)", field=name)
        else:
            t_start = 0.0
        self.n, self.h, self.h_start, self.sample = n, h, h_start, sample
        self.samples_per_chunk = samples_per_chunk
        self.rhs = build(n, self.controller, self.cable)
        self._n_e = self.rhs.size1_in(5)  # e's size (a CasADi query costs ~0.1 ms: once, not per run)
        self._upgrade_due = 0.0  # when _upgrade_native looks for the optimised build next (time.monotonic)
        self._integrations: dict = {}  # (method, rtol, atol, stop_on_failure, stop_on_slack) -> Integration; Steps
        self.ns = state_size(n) + self.controller.extra_states
        law = self.controller.law  # a batch's events, kept (with the states a segment's reset zeroes)
        self._events = KeptEvents((self.ns - law.size, self.ns) if law.integral else (0, 0))
        self.acc = accumulator(self.ns)
        self.samples = sample_layout(n)
        k_start = t_start / self.chunk_seconds
        if abs(k_start - round(k_start)) > 1e-9:
            raise ParameterError(f"t_start = {t_start} s must be a multiple of the chunk {self.chunk_seconds} s")
        self.k_start = int(round(k_start)) if method == "rk4" and h_start != h else 0
        self.backend = "c" if compiled else "vm"
        A = self.acc  # where an accumulator holds s, t and the running extremes (_run_adaptive; the layout's names)
        self._acc_ix = (A.slice("s"), A.slice("t").start, [(k, A.slice(a).start) for k, a in (
            ("peak", "peak_attitude"), ("min_vx", "min_vx"), ("min_ten", "min_tension"),
            ("max_ten", "max_tension"), ("max_tow", "max_tow_tension"))])
        self.native = None
        if method != "rk4":
            try:
                self.native = NativeLoop(self.rhs, self.ns, attitude_index(n), state_size(n), self.samples,
                                         "-O2" if n <= 3 else "-O1")
            except OSError as exc:
                raise ParameterError(f"{exc}; the {method} engine needs a C compiler (or use method rk4, which "
                                     f"falls back to CasADi's virtual machine)", field="method") from None
        # the loop's Jacobians (predict_tail) and outputs at a single state (the t = 0 sample), compiled
        # too: in the VM they cost ~0.4 ms a call and hold the GIL against the other threads. The adaptive
        # engine's library already has the Jacobian and the sample row; only du/ds is compiled beside it.
        sx = [ca.SX.sym(nm, self.rhs.size1_in(i)) for i, nm in enumerate(["s", "t", "pp", "pc", "c", "e"])]
        sdot, u_app, y_, aux_ = self.rhs(*sx)
        tag = self.rhs.name()
        du = ca.Function(f"loop_du_{tag}", sx, [ca.densify(ca.jacobian(u_app, sx[0])), u_app])
        if self.native is not None:
            jac, out = self.native.compiled("jac"), self.native.compiled("out")
            de0 = np.zeros(self.rhs.size1_in(5) - SIGNAL_SLOTS.start)  # a steady environment (the tail's)
            self._jac = lambda *a: (lambda r: (r[0], r[2]))(jac(*a, de0))  # (J, df/dt, sdot) -> (J, sdot)
            self._out = out
            self._du = self._compiled(du, du.name())
            # the tail in one C call beside the engine's, built on the first tail (a compiler is there: the engine's
            # library was built with it); a loop of more states than tail.c's arrays hold (32: n of 13 and more) numpy's
            self._tail = NativeTail(jac, self._du, n, (self._jac, self._du)) if NativeTail.fits(jac, self._du) else None
        else:
            loop_fns = (ca.Function(f"loop_jac_{tag}", sx, [ca.densify(ca.jacobian(sdot, sx[0])), sdot]), du,
                        ca.Function(f"loop_out_{tag}", sx, [u_app, y_, aux_]))
            self._jac, self._du, self._out = loop_fns
            self._tail = None  # RK4's loop functions may be the VM's (no compiler): the numpy tail
            if compiled:
                try:
                    self._jac, self._du, self._out = self._compiled(loop_fns[0], loop_fns[0].name(), loop_fns[1:])
                except (OSError, RuntimeError):
                    pass  # the VM versions stay (a missing compiler is reported once, by the chunks below)
            self.chunk = self._chunk(h)
            self.chunk_start = self._chunk(h_start) if self.k_start else self.chunk

    @functools.cached_property
    def steps(self) -> str:
        """The integration in words, for criteria and reports (made once: every run's record carries it, and the
        options it reads are fixed when the Simulator is made)."""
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
        """One compiled chunk: samples_per_chunk samples of sample/h RK4 steps each, with the sample layout at each;
        found by its recipe when compiled before (tuvgen.model.recipes: not built again; mapaccum of 1000 ~1 s)."""
        name = f"sim_{self.rhs.name()}_h{int(round(h * 1e6))}us"
        if self.backend == "c":
            parts = (self.rhs.serialize(), repr((self.n, self.ns, h, self.sample, self.samples_per_chunk)),
                     package_text())
            try:
                opt = "-O2" if self.n <= 3 else "-O1"
                return CFunction(compile_recipe(name, parts, lambda: [self._chunk_function(h, name)], opt)[0], name)
            except (OSError, RuntimeError) as exc:
                import warnings
                warnings.warn(f"{exc}; simulating in the CasADi virtual machine (much slower)", stacklevel=2)
                self.backend = "vm"
        fn = self._chunk_function(h, name)
        return lambda *a: [np.array(o) for o in fn(*a)]

    def _chunk_function(self, h, name) -> ca.Function:
        M = int(round(self.sample / h))
        step = rk4_step(self.rhs, self.ns, h, aux_layout(self.n))
        syms = [ca.MX.sym(nm, step.size1_in(i)) for i, nm in enumerate(["acc", "pp", "pc", "c", "e"])]
        acc, pp, pc, c, e = syms
        last = step.mapaccum("inner", M)(*syms)[:, -1]
        # the applied input, outputs and estimate at each stored sample: no Python (nor VM) evaluation afterwards
        _, u_s, y_s, aux_s = self.rhs(last[:self.ns], last[self.ns], pp, pc, c, e)
        macro = ca.Function("macro", syms, [last, ca.vertcat(u_s, y_s, aux_s)])
        traj, samp = macro.mapaccum("chunk", self.samples_per_chunk)(*syms)
        return ca.Function(name, syms, [traj, samp], ["acc", "pp", "pc", "c", "e"], ["traj", "samples"])

    def _compiled(self, fn, name, extra=()):
        """Generate C for fn (and the functions in extra), compile once into the cache (keyed by the
        source hash), return CFunctions: one, or a tuple when extra is given."""
        lib = compile_functions(name, (fn, *extra), "-O2" if self.n <= 3 else "-O1")
        return tuple(CFunction(lib, f.name(), f) for f in (fn, *extra)) if extra else CFunction(lib, name, fn)

    def outputs(self, s, t, pp, pc, c, e) -> np.ndarray:
        """The sample layout (vectors.sample_layout(n)) at one loop state: u, y, attitude, min v_x, x_hat, tensions."""
        return np.concatenate([np.array(v).ravel() for v in self._out(s, t, pp, pc, c, e)])

    def run_one(self, acc0, pp, pc, segments, T, e, stop_on_failure=True, finish=None, progress=None,
                stop_on_slack=True, signal=None, start=None):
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
        gust, gust_dot, gust_ddot along the run (adaptive methods only). start: None, or the adaptive run's start
        from acc0 and finish made before (run_many's: Simulator._start)."""
        n_e = self._n_e
        if len(e) < n_e:  # a water loop's series channels after ENVIRONMENT: zero (the water at rest) unless signalled
            e = np.concatenate([np.asarray(e, float), np.zeros(n_e - len(e))])
        if self.method != "rk4":
            return self._run_adaptive(acc0, pp, pc, segments, T, e, stop_on_failure, finish, progress, stop_on_slack,
                                      signal, start)
        if signal is not None:
            raise ParameterError("a heaving tow point (heave) or a gusting current (gusts) need an error-controlled "
                                 "method (rodasp, rodas4, dp5, tsit5): the RK4 engine's compiled chunks take a constant "
                                 "environment", field=("heave", "gusts", "method"))
        chunk_segments = []
        for t_k, c, reset in segments:
            k = t_k / self.chunk_seconds
            if abs(k - round(k)) > 1e-9:
                raise ParameterError(f"switch time {t_k:g} s must be a multiple of {self.chunk_seconds:g} s with "
                                     f"method rk4 (the compiled chunk)", field="method")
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
        (times (k,), controller data (k, nc), reset (k,)) (tuvgen.loop.events.loop_events)."""
        return loop_events(segments, e, T)

    def _upgrade_native(self) -> None:
        """Use the optimised build of the loop once its background build is done, when the first build was the
        quick one (tuvgen.model.ccache.compile_library: the same arithmetic, ~5x faster a call). Looked for at most
        every 0.5 s (a look costs ~20 us of the GIL; a study's runs are ~1 ms each)."""
        now = time.monotonic()
        if now < self._upgrade_due:
            return
        self._upgrade_due = now + 0.5
        if self.native is not None and upgraded(self.native.lib_path) is not None:
            with _UPGRADE:
                if upgraded(self.native.lib_path) is not None:
                    self.native = NativeLoop(self.rhs, self.ns, attitude_index(self.n), state_size(self.n),
                                             self.samples, "-O2" if self.n <= 3 else "-O1",
                                             fns=self.native.fns)

    def _start(self, acc0, finish) -> tuple:
        """(s, t, running extremes, quiet) with which a run's first adaptive call starts from acc0 (run_many makes
        a batch's one after another before its runs: after a run's C call they cost ~3x, cold in the caches)."""
        acc0 = np.asarray(acc0, float)
        i_s, i_t, i_ext = self._acc_ix
        t = float(acc0[i_t])
        ext = {k: float(acc0[i]) for k, i in i_ext}  # the running extremes start from acc0's
        ext["t_peak"] = t
        quiet = None if finish is None else [self.samples_per_chunk, float(finish[1]), 0.0, defaults.PREDICT_RADIUS,
                                             np.asarray(finish[0], float)]
        return acc0[i_s].copy(), t, ext, quiet

    def _run_adaptive(self, acc0, pp, pc, segments, T, e, stop_on_failure, finish, progress, stop_on_slack, signal,
                      start=None):
        """run_one for the error-controlled methods: one C call per run (progress watches it from Python without
        cutting it, so a watched run is the unwatched one bit for bit; a second call only after a failed tail
        prediction). start: _start(acc0, finish), if made before."""
        self._upgrade_native()
        ns = self.ns
        events, seg_starts = self._events.get(segments, e, T)
        seg_t, seg_c, seg_r, reset_range = events
        s, t, ext, quiet = self._start(acc0, finish) if start is None else start
        key = (self.method, self.rtol, self.atol, bool(stop_on_failure), bool(stop_on_slack))
        integration = self._integrations.get(key)  # a frozen, validated value: one per option set, not per run
        if integration is None:
            integration = self._integrations[key] = Integration(
                method=self.method, rtol=self.rtol, atol=self.atol, stop_on_failure=bool(stop_on_failure),
                on_slack="stop" if stop_on_slack else "continue")
        trajs, rows, predicted, h0 = [], [], None, 0.0
        info = {"method": self.method, "steps": 0, "rejected": 0, "forced": 0, "f_evals": 0, "jacobians": 0,
                "status": "reached T", "t_stop": None}
        while True:  # one call to T (progress is watched, not cut into pieces); again only after a failed tail
            t_to = T
            # a segment that starts exactly where this call starts (a restart after a tail): its reset is due now
            if t > 0 and np.any((np.abs(seg_t - t) <= 1e-9 * max(1.0, t)) & seg_r):
                s[reset_range[0]:reset_range[1]] = 0.0
            sk = (self.sample, defaults.HMIN, h0, defaults.MAX_STEPS - info["steps"], defaults.ATTITUDE_LIMIT)
            steps = self._integrations.get(sk) or Steps(sk[0], sk[1], h0=h0, max_steps=sk[3], att_limit=sk[4])
            if not trajs:  # a run's first call: one frozen Steps for every run (~2 us each)
                self._integrations[sk] = steps
            traj, row, st = self.native.integrate(s, t, t_to, pp, pc, e, events, integration=integration, steps=steps,
                                                  call=Call(quiet, ext, not trajs, watch=progress), signal=signal)
            trajs.append(traj)
            rows.append(row)
            info["steps"] += st.nsteps
            info["rejected"] += st.nreject
            info["forced"] += st.nforced
            info["f_evals"] += st.nfev
            info["jacobians"] += st.njev
            info["status"], info["t_stop"] = STATUS[st.status], float(st.t_end)
            if traj.shape[0]:
                s, t = traj[-1, :ns].copy(), float(traj[-1, ns])
            if st.status == 7:  # quiet: try the linear tail
                c_now = seg_c[bisect.bisect_right(seg_starts, t) - 1]  # np.searchsorted(seg_t, t, "right") - 1
                predicted = self.predict_tail(s, t, pp, pc, c_now, e, T)
                if predicted is not None:
                    info["status"] = "predicted"
                    break
                quiet[2] = t + 10 * self.chunk_seconds  # simulate 10 more chunks before the next try
            elif st.status != 0 or t >= T - 1e-9 * max(1.0, T):
                break
            ext, h0 = st.extremes(), st.h_last  # what the next call continues
        if progress is not None:
            progress(min(t, T))
        traj = trajs[0] if len(trajs) == 1 else np.concatenate(trajs, axis=0)
        row = rows[0] if len(rows) == 1 else np.concatenate(rows, axis=0)
        return traj.T, row.T, predicted, info

    def predict_tail(self, s, t, pp, pc, c, e, T):
        """The loop state at T [s] from s at t by the loop's exact linearisation (tuvgen.loop.tail.predict_tail);
        None when it does not apply (then we simulate on). The adaptive engine's is tail.c's (NativeTail)."""
        if self._tail is not None:
            return self._tail(s, t, pp, pc, c, e, T)
        return predict_tail(self._jac, self._du, self.n, s, t, (pp, pc, c, e), T)

    def run_many(self, jobs, T, stop_on_failure=True, workers: int | None = None, post=None, progress=None,
                 stop_on_slack=True):
        """Several runs, jobs = [dict(acc0, pp, pc, segments, e, finish)], on `workers` threads (default: all
        cores; the compiled call releases the GIL). post(i, traj, samples, predicted, info), if given, makes run
        i's result, in the worker or after the batch's runs (tuvgen.loop.threads.run_then_post)."""
        workers = workers or os.cpu_count() or 1
        # the runs' starts made one after another here, not each after the previous run's C call (_start)
        starts = [None] * len(jobs) if self.method == "rk4" else [self._start(j["acc0"], j.get("finish")) for j in jobs]

        def run(i):
            j = jobs[i]
            return self.run_one(j["acc0"], j["pp"], j["pc"], j["segments"], T, j["e"], stop_on_failure,
                                j.get("finish"), progress if len(jobs) == 1 else None, stop_on_slack, j.get("signal"),
                                starts[i])

        # a batch makes no reference cycles, but its results (dicts, lists) are enough new objects to set off the
        # cyclic collector's full traversals of the heap mid-batch (~2.5 ms a run measured in a 100-run batch);
        # it is paused for the batch and left as it was
        paused = gc.isenabled() and len(jobs) > 1
        if paused:
            gc.disable()
        try:
            return run_then_post(run, post, len(jobs), workers if self.backend == "c" else 1)
        finally:
            if paused:
                gc.enable()


__all__ = ["MAX_RK4_STEPS", "Simulator", "check_rk4_step", "default_steps", "engine_text", "rk4_step",
           "steps_text"]
