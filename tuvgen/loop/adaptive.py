"""The adaptive engine's Python side: the loop's C functions for the native integrator, and one run per C call.

The closed loop (tuvgen.loop.closedloop.build) is generated as three C functions of (s, t, pp, pc, c, e):
its right-hand side f, its sample row (u, y, aux: vectors.sample_layout) and its exact Jacobian with
df/dt (Rodas4 needs both). They are compiled once (cached by content) and handed by pointer to the
integrator in tuvgen/loop/native/adaptive.c, which integrates a whole run in one call; ctypes releases the
GIL for it, so a thread pool runs a batch on both cores. Methods, events and output are described there.

The moving environment of a run (the tow point's heave, a slow gust of the current: the signal channels
vectors.SIGNALS) is a time signal of the integrator: nodes of each moving channel's value and two
derivatives on one time grid (environment_signal), interpolated in C and written into e before every call.
"""
from __future__ import annotations

import ctypes
import math
from dataclasses import dataclass
from importlib import resources
from typing import NamedTuple

import casadi as ca
import numpy as np

from tuvgen.loop.vectors import SIGNAL_SLOTS
from tuvgen.model.ccache import cache_source, compile_library, open_library
from tuvgen.model.recipes import compile_recipe, function_source, package_text

METHODS = {"dp5": 0, "tsit5": 1, "rodas4": 2, "ros34pw2": 3, "rodasp": 4}
STATUS = {0: "reached T", 1: "attitude limit", 2: "non-finite state", 3: "step size underflow",
          4: "row buffer full", 5: "too many steps", 6: "slack cable link", 7: "quiet"}

EXTREMES = ("peak", "t_peak", "min_vx", "min_ten", "max_ten", "max_tow")  # [rad, s, m/s, N, N, N]
_cint = ctypes.c_longlong
_dp = ctypes.POINTER(ctypes.c_double)


class _Model(ctypes.Structure):
    _fields_ = [("f", ctypes.c_void_p), ("out", ctypes.c_void_p), ("jac", ctypes.c_void_p),
                ("sz_arg", _cint), ("sz_res", _cint), ("sz_iw", _cint), ("sz_w", _cint),
                ("ns", ctypes.c_int), ("iatt", ctypes.c_int), ("nx", ctypes.c_int),
                ("nout", ctypes.c_int), ("i_minvx", ctypes.c_int), ("i_ten", ctypes.c_int), ("nten", ctypes.c_int),
                ("e_sig", ctypes.c_int), ("n_sig", ctypes.c_int), ("row_in_jac", ctypes.c_int)]


class _Opts(ctypes.Structure):
    _fields_ = [("method", ctypes.c_int), ("rtol", ctypes.c_double), ("atol", _dp), ("h0", ctypes.c_double),
                ("hmax", ctypes.c_double), ("hmin", ctypes.c_double), ("beta", ctypes.c_double),
                ("dt", ctypes.c_double), ("att_limit", ctypes.c_double), ("stop_attitude", ctypes.c_int),
                ("stop_slack", ctypes.c_int), ("peak_refine", ctypes.c_int), ("max_steps", ctypes.c_longlong),
                ("quiet_every", ctypes.c_longlong), ("t_quiet", ctypes.c_double), ("t_try", ctypes.c_double),
                ("radius", ctypes.c_double), ("x_end", _dp), ("sig", _dp), ("sig_n", ctypes.c_longlong),
                ("sig_t0", ctypes.c_double), ("sig_dt", ctypes.c_double), ("sig_e", ctypes.c_int),
                ("sig_m", ctypes.c_int), ("e_size", ctypes.c_int), ("emit_start", ctypes.c_int), ("outputs", ctypes.c_int),
                ("jac_every", ctypes.c_int)]


class Stats(ctypes.Structure):
    """What one call did (counts), the running extremes it carries, and how it ended (status, STATUS)."""
    _fields_ = [("nsteps", ctypes.c_longlong), ("naccept", ctypes.c_longlong), ("nreject", ctypes.c_longlong),
                ("nfev", ctypes.c_longlong), ("njev", ctypes.c_longlong), ("nlu", ctypes.c_longlong),
                ("nout", ctypes.c_longlong), ("nrows", ctypes.c_longlong), ("nforced", ctypes.c_longlong),
                ("peak", ctypes.c_double), ("t_peak", ctypes.c_double), ("min_vx", ctypes.c_double),
                ("min_ten", ctypes.c_double), ("max_ten", ctypes.c_double), ("max_tow", ctypes.c_double),
                ("t_end", ctypes.c_double), ("h_last", ctypes.c_double), ("status", ctypes.c_int),
                ("seconds", ctypes.c_double)]

    def extremes(self) -> dict:
        """The running extremes this call ended with (to continue them in the next)."""
        return {k: getattr(self, k) for k in EXTREMES}


_DRIVER = None


def driver():
    """The compiled integrator (one shared library per source content, in the cache)."""
    global _DRIVER
    if _DRIVER is None:
        pkg = resources.files("tuvgen.loop.native")
        tab, src = pkg.joinpath("tableau.h").read_text(), pkg.joinpath("adaptive.c").read_text()
        text = src.replace('#include "tableau.h"', tab)  # one self-contained file: its hash is the key
        lib = open_library(compile_library(cache_source("tuv_adaptive", text), "-O2"))
        lib.tuv_integrate.restype = ctypes.c_int
        lib.tuv_integrate.argtypes = [ctypes.POINTER(_Model), ctypes.POINTER(_Opts), _dp, ctypes.c_double,
                                      ctypes.c_double, _dp, _dp, _dp, ctypes.c_int, _dp, _dp, ctypes.c_int,
                                      ctypes.POINTER(ctypes.c_int), ctypes.c_int, ctypes.c_int, _dp, _dp,
                                      ctypes.c_longlong, ctypes.POINTER(Stats)]
        lib.tuv_harmonic_nodes.restype = None
        lib.tuv_harmonic_nodes.argtypes = [ctypes.c_int, _dp, _dp, _dp, ctypes.c_double, ctypes.c_double,
                                           ctypes.c_longlong, _dp]
        lib.tuv_call_ns.restype = ctypes.c_double
        lib.tuv_call_ns.argtypes = [ctypes.POINTER(_Model), ctypes.c_int, _dp, ctypes.c_double, _dp, _dp, _dp, _dp,
                                    ctypes.c_longlong]
        lib.tuv_lu_solve.restype = ctypes.c_int
        lib.tuv_lu_solve.argtypes = [ctypes.c_int, _dp, _dp, ctypes.c_int]
        _DRIVER = lib
    return _DRIVER


def node_spacing(sig, dt_max: float) -> float:
    """The node spacing [s] a sum of harmonics sig (a, w, build_up: a Heave or a Gusts) needs for the quintic
    Hermite's relative error (w dt)^6 / 46080 <= 1e-6 at its highest frequency, and 10 nodes over its build-up
    ramp; at most dt_max."""
    w = float(np.max(np.abs(sig.w))) if np.size(sig.w) else 0.0
    dt = min(dt_max, 0.6 / max(w, 1e-9))
    return min(dt, sig.build_up / 10) if sig.build_up > 0 else dt


def ramped_nodes(sig, T, dt):
    """(t0, dt, nodes (K, 3)) on [0, T] of a sum of harmonics sig (a, w, phi) times its build-up ramp r(t)
    (sig.ramp: r, r', r'') and their derivatives (the harmonics in C, tuv_harmonic_nodes)."""
    from tuvgen.sea.waves import ramped
    t0, dt, nodes = harmonic_nodes(sig.a, sig.w, sig.phi, T, dt)
    if sig.build_up > 0:
        nodes = np.column_stack(ramped(sig.ramp(t0 + dt * np.arange(nodes.shape[0])), nodes.T))
    return t0, dt, np.ascontiguousarray(nodes)


def environment_signal(T: float, heave=None, gusts=None, surge=None, waves=None, dt_max: float = math.inf):
    """The adaptive engine's signal of one run on [0, T] [s]: None (a steady tow point in the plant's steady
    current: no channel moves) or (t0, dt, nodes (K, 3 m), first e slot) of the m channels that move, in e's
    order (tuvgen.loop.vectors.SIGNALS: the heave z0, then the gust of the current), on one node grid: the
    finer of the channels' own (their node_dt(); the heave's, where both move, the gusts being slow). heave a
    tuvgen.sea.Heave or HeaveRecord, gusts a tuvgen.sea.Gusts (each: is_still, node_dt(), nodes(T, dt)); either
    None or still: that channel stays still. surge: the ship's surge at the tow point (a tuvgen.sea.Heave of the
    surge x_s [m], forward; default the heave's own, heave.surge), the towing speed's fluctuation. waves: a water
    loop's (dt [s], series nodes) after them, on its grid (dt_max: the other channels' grid at most that fine)."""
    from tuvgen.loop.vectors import SIGNALS, signal_slot
    surge = getattr(heave, "surge", None) if surge is None else surge
    given = {"z0": heave, "gust": gusts, "surge": surge}
    moving = [name for name in SIGNALS if given[name] is not None and not given[name].is_still]
    if waves is not None:  # a water loop's series channels (tuvgen.sea.kinematics.series_nodes), after surge's
        dt_w, nodes_w = waves
        base = environment_signal(T, heave, gusts, surge, dt_max=dt_w) if moving else None  # on the waves' grid
        if base is None:
            base = (0.0, dt_w, np.zeros((nodes_w.shape[0], 0)), SIGNAL_SLOTS.stop)
        t0, dt, nodes, start = base
        if abs(dt - dt_w) > 1e-12 * dt:
            raise ValueError(f"the wave channels' nodes ({dt_w} s) must share the heave's grid ({dt} s)")
        K = min(nodes.shape[0], nodes_w.shape[0])
        pad = np.zeros((K, SIGNAL_SLOTS.stop - start - nodes.shape[1]))  # still channels up to surge's end
        return t0, dt, np.ascontiguousarray(np.hstack([nodes[:K], pad, nodes_w[:K]])), start
    if not moving:
        return None
    # the channels from the first moving one to the last, in e's order (consecutive slots); a still one
    # between two moving ones is written as zeros
    names = list(SIGNALS)[list(SIGNALS).index(moving[0]):list(SIGNALS).index(moving[-1]) + 1]
    dt = min(min(given[name].node_dt() for name in moving), dt_max)
    parts = {name: given[name].nodes(T, dt)[2] for name in moving}
    K = min(p.shape[0] for p in parts.values())
    start = signal_slot(names[0])  # the channels' slots are consecutive in e (vectors.SIGNAL_SLOTS)
    assert [signal_slot(name) for name in names] == list(range(start, start + 3 * len(names), 3))
    cols = [parts[name][:K] if name in parts else np.zeros((K, 3)) for name in names]
    return 0.0, float(dt), np.ascontiguousarray(np.hstack(cols)), start


def harmonic_nodes(a, w, phi, T: float, dt: float):
    """(t0, dt, nodes (K, 3)) of z(t) = sum a cos(w t + phi) and its two derivatives on [0, T] [s] every dt [s]
    (node_spacing gives the accuracy's; computed in C by rotation, tuv_harmonic_nodes)."""
    from tuvgen.sea.waves import signal_nodes
    a, w, phi = (np.ascontiguousarray(np.ravel(v), float) for v in (a, w, phi))
    K = signal_nodes(T, dt)  # bounded before the allocation
    out = np.empty((K, 3))
    driver().tuv_harmonic_nodes(a.size, a.ctypes.data_as(_dp), w.ctypes.data_as(_dp), phi.ctypes.data_as(_dp), 0.0,
                                float(dt), K, out.ctypes.data_as(_dp))
    return 0.0, float(dt), out


def loop_functions(rhs: ca.Function) -> tuple[ca.Function, ca.Function, ca.Function]:
    """(f, out, jac) of the loop rhs(s, t, pp, pc, c, e) -> (sdot, u, y, aux): f -> sdot; out -> the sample row
    vertcat(u, y, aux); jac(s, t, pp, pc, c, e, de) -> (dense d sdot/ds (ns, ns), the total d sdot/dt (ns), sdot,
    out's row): the row too because the integrator evaluates the Jacobian at every step's end, where it needs
    the row for the running extremes, and the row's terms are the Jacobian's own (104 operations more in the C2
    n = 1 lqi-hgo Jacobian, against 612 in out and a call: measured); the same expressions, so the same bits as
    out's (the generated code writes only the outputs asked for: a caller that does not ask pays the 104);
    de (9) the rates of e's signal slots vectors.SIGNAL_SLOTS (z0, z0dot, z0ddot, gust, gust_dot, gust_ddot,
    surge, surge_dot, surge_ddot),
    which the integrator fills from its signal (0 for a channel that does not move), so that df/dt = d f/d t
    + d f/d e_sig . de takes every moving channel's share: one directional derivative, cheaper than the
    (ns, 3) Jacobian d f/d(z0, z0dot, z0ddot) it replaces (5 % fewer operations in the C2 n = 1 lqi-hgo jac).
    Common subexpressions are eliminated in each (the Jacobian shares most of its terms with sdot)."""
    names = ["s", "t", "pp", "pc", "c", "e"]
    sx = [ca.SX.sym(nm, rhs.size1_in(i)) for i, nm in enumerate(names)]
    sdot, u, y, aux = rhs(*sx)
    tag = rhs.name()
    f = ca.Function(f"ad_f_{tag}", sx, [ca.cse(sdot)], names, ["sdot"])
    out = ca.Function(f"ad_out_{tag}", sx, [ca.cse(ca.vertcat(u, y, aux))], names, ["row"])
    # d e[SIGNAL_SLOTS] / dt, and a water loop's series channels after them (e's end: tuvgen.sea.kinematics)
    sig = slice(SIGNAL_SLOTS.start, rhs.size1_in(5))
    de = ca.SX.sym("de", sig.stop - sig.start)
    dfdt = ca.jacobian(sdot, sx[1]) + ca.jtimes(sdot, sx[5][sig], de)
    J_dfdt_f = ca.cse([ca.densify(ca.jacobian(sdot, sx[0])), ca.densify(dfdt), sdot, ca.vertcat(u, y, aux)])
    jac = ca.Function(f"ad_jac_{tag}", [*sx, de], J_dfdt_f, [*names, "de"], ["J", "dfdt", "sdot", "row"])
    return f, out, jac


# Flags of the loop library's compile line: CasADi's generated helpers (casadi_sq, casadi_fmin, casadi_fmax) are
# global functions, which -fPIC calls through the PLT and never inlines (another library could interpose them);
# -fno-semantic-interposition lets gcc inline them, the same operations (x*x, libm's fmin and fmax): the C2 n = 1
# lqi-hgo loop's 92 calls of sq through the PLT gone, a sea run of A 0.93x the thread CPU, bit for bit
# (bench/check_tree.py). A compiler that refuses the flag builds without it.
LOOP_FLAGS = ("-fno-semantic-interposition",)


def build_loop(src, opt: str):
    """The cached library of the loop's C source src (tuvgen.model.ccache.compile_library with LOOP_FLAGS, or
    without them where the compiler refuses them)."""
    try:
        return compile_library(src, opt, link=LOOP_FLAGS)
    except OSError:
        return compile_library(src, opt)


def compile_loop(name: str, fns, opt: str):
    """The cached library of the loop functions fns (one C source, tuvgen.model.recipes.function_source; build_loop)."""
    return build_loop(function_source(name, fns), opt)


class NativeLoop:
    """The loop's f, out and jac compiled into one library and described for the C integrator.

    rhs: the loop (closedloop.build); ns loop state size, iatt attitude index, nx plant state size;
    sample: vectors.sample_layout(n); fns: the loop's (f, out, jac) when already made (loop_functions: the
    common-subexpression pass takes seconds at n = 20); without them the library is found by its recipe
    (tuvgen.model.recipes: rhs serialised, the package's sources) when compiled before, else they are made."""

    def __init__(self, rhs: ca.Function, ns: int, iatt: int, nx: int, sample, opt: str = "-O2", fns=None):
        tag = rhs.name()
        self.names = (f"ad_f_{tag}", f"ad_out_{tag}", f"ad_jac_{tag}")  # loop_functions' names
        if fns is None:  # found by its recipe when compiled before (tuvgen.model.recipes): loop_functions not run
            parts = (rhs.serialize(), package_text())
            self.lib_path, fns = compile_recipe(f"ad_{tag}", parts, lambda: loop_functions(rhs), opt,
                                                build=lambda src: build_loop(src, opt))
        else:
            self.lib_path = compile_loop(f"ad_{tag}", fns, opt)
        self.fns = fns  # (f, out, jac), or None when the library was found by its recipe
        self.lib = open_library(self.lib_path)
        sizes = np.zeros(4, dtype=np.int64)
        for name in self.names:
            work = getattr(self.lib, f"{name}_work")
            work.restype = ctypes.c_int
            sz = [_cint() for _ in range(4)]
            work(*[ctypes.byref(s) for s in sz])
            sizes = np.maximum(sizes, [s.value for s in sz])
        ptr = lambda name: ctypes.cast(getattr(self.lib, name), ctypes.c_void_p).value
        jac_outs = getattr(self.lib, f"{self.names[2]}_n_out")  # the library's own (fns is None on a recipe's hit)
        jac_outs.restype = _cint
        self.ns, self.nout = ns, sample.size
        ten = sample.slice("tension")
        self.model = _Model(*map(ptr, self.names), *map(int, sizes), ns, iatt, nx, sample.size,
                            sample.slice("min_vx").start, ten.start, ten.stop - ten.start, SIGNAL_SLOTS.start,
                            rhs.size1_in(5) - SIGNAL_SLOTS.start, int(jac_outs() > 3))
        self.drv = driver()

    def compiled(self, which: str = "f"):
        """The compiled 'f', 'out' or 'jac' as a Python-callable CFunction (references, tests)."""
        from tuvgen.loop.cfunc import CFunction
        i = ("f", "out", "jac").index(which)
        return CFunction(self.lib_path, self.names[i], None if self.fns is None else self.fns[i])

    def call_ns(self, which: str, s, t, pp, pc, c, e, reps: int = 100000) -> float:
        """Cost of one call of 'f', 'out' or 'jac' [ns] at one point (benchmarks: the floor estimate)."""
        a = [np.ascontiguousarray(v, float) for v in (s, pp, pc, c, e)]
        return self.drv.tuv_call_ns(ctypes.byref(self.model), {"f": 0, "out": 1, "jac": 2}[which],
                                    a[0].ctypes.data_as(_dp), float(t), *[v.ctypes.data_as(_dp) for v in a[1:]],
                                    int(reps))

    def integrate(self, s0, t0: float, T: float, pp, pc, e, events: "Events", *, integration, steps: "Steps",
                  call: "Call | None" = None, signal=None):
        """One call of the integrator from s0 (ns,) at t0 [s] (a sample time) to T [s].

        pp, pc, e: the loop's plant vector (the plant's parameters, then a water loop's sea harmonics), the
        controller's parameters and the environment (vectors.ENVIRONMENT). events: the realised schedule (Events:
        segment start times, their controller data, which reset the integrator states). integration: the run's
        tuvgen.config.Integration: its method (an adaptive one), rtol and atol (None: defaults.RTOL, ATOL),
        stop_on_failure (stop at the attitude limit, steps.att_limit) and on_slack ("stop": at a slack link).
        steps: the step control (Steps). call: what this call continues and reports (Call; default a fresh run
        with sample rows). signal: None or (t0 [s], dt [s], nodes (K, 3 m): each of m channels' value and two
        time derivatives, index in e) (environment_signal): a time signal the integrator interpolates (quintic
        Hermite) and writes into e[index:index + 3 m] before every call of the loop functions, within
        vectors.SIGNAL_SLOTS.
        Returns (traj (K, ns + 6), rows (K, nout), Stats): one row per sample in (t0, T], T itself, and a
        final one where the run stopped."""
        from tuvgen import defaults
        call = Call() if call is None else call
        method = integration.method
        if method not in METHODS:
            raise ValueError(f"the adaptive integrator's method is one of {', '.join(METHODS)}, got {method!r}")
        rtol = defaults.RTOL if integration.rtol is None else integration.rtol
        atol = defaults.ATOL if integration.atol is None else integration.atol
        seg_t, seg_c, seg_reset, reset_range = events
        dt, hmin, hmax, h0, max_steps, jac_every, att_limit = (steps.dt, steps.hmin, steps.hmax, steps.h0,
                                                               steps.max_steps, steps.jac_every, steps.att_limit)
        quiet, extremes, emit_start = call.quiet, call.extremes, call.emit_start
        outputs, watch = call.outputs, call.watch
        stop_attitude, stop_slack = integration.stop_on_failure, integration.on_slack == "stop"
        ns = self.ns
        s0 = np.ascontiguousarray(s0, float)
        atol_v = np.ascontiguousarray(np.broadcast_to(np.asarray(atol, float), (ns,)))
        K = int(math.ceil((T - t0) / dt - 1e-9)) + 3
        traj, rows = np.empty((K, ns + 6)), np.empty((K if outputs else 1, self.nout))
        seg_t = np.ascontiguousarray(seg_t, float)
        seg_c = np.ascontiguousarray(seg_c, float)
        reset = (ctypes.c_int * len(seg_t))(*[int(bool(r)) for r in seg_reset])
        pp, pc, e = (np.ascontiguousarray(v, float) for v in (pp, pc, e))
        x_end = np.ascontiguousarray(quiet[4], float) if quiet else None
        sig = np.ascontiguousarray(signal[2], float) if signal is not None else None
        if sig is not None and (sig.ndim != 2 or sig.shape[1] % 3 or sig.shape[1] == 0 or sig.shape[0] < 2
                                or not SIGNAL_SLOTS.start <= signal[3] <= self.model.e_sig + self.model.n_sig
                                - sig.shape[1]):
            raise ValueError(f"signal nodes must be (K >= 2, 3 m) and fit the signal slots {SIGNAL_SLOTS} of e at "
                             f"{signal[3]}, got {sig.shape}")
        o = _Opts(METHODS[method], rtol, atol_v.ctypes.data_as(_dp), h0, hmax, hmin, 0.04, dt, att_limit,
                  int(bool(stop_attitude)), int(bool(stop_slack)), 1, int(max_steps),
                  int(quiet[0]) if quiet else 0, float(quiet[1]) if quiet else 0.0,
                  float(quiet[2]) if quiet else 0.0, float(quiet[3]) if quiet else 0.0,
                  x_end.ctypes.data_as(_dp) if quiet else None,
                  sig.ctypes.data_as(_dp) if sig is not None else None, sig.shape[0] if sig is not None else 0,
                  float(signal[0]) if sig is not None else 0.0, float(signal[1]) if sig is not None else 1.0,
                  int(signal[3]) if sig is not None else 0, sig.shape[1] // 3 if sig is not None else 0, e.size,
                  int(emit_start), int(outputs), int(jac_every or JAC_EVERY))
        st = Stats()
        if extremes is None:
            st.peak, st.t_peak = abs(float(s0[self.model.iatt])), t0
            st.min_vx, st.min_ten, st.max_ten, st.max_tow = math.inf, math.inf, -math.inf, -math.inf
        else:
            for k in EXTREMES:
                setattr(st, k, float(extremes[k]))
        run = lambda: self.drv.tuv_integrate(
            ctypes.byref(self.model), ctypes.byref(o), s0.ctypes.data_as(_dp), float(t0), float(T),
            pp.ctypes.data_as(_dp), pc.ctypes.data_as(_dp), e.ctypes.data_as(_dp), len(seg_t),
            seg_t.ctypes.data_as(_dp), seg_c.ctypes.data_as(_dp), seg_c.shape[1], reset, int(reset_range[0]),
            int(reset_range[1]), traj.ctypes.data_as(_dp), rows.ctypes.data_as(_dp), K, ctypes.byref(st))
        if watch is None:
            run()
        else:  # the rows written so far (every dt of simulated time) tell where the integration is
            import threading
            runner = threading.Thread(target=run)
            runner.start()
            while runner.is_alive():
                runner.join(PROGRESS_POLL)
                watch(min(T, t0 + dt * max(st.nrows - int(emit_start), 0)))
        k = st.nrows
        return traj[:k], (rows[:k] if outputs else rows[:0]), st


class Events(NamedTuple):
    """The realised schedule of one call: segment start times t (k,) [s] (sorted; the first <= t0), their
    controller data c (k, nc), reset (k,) bool: zero the states reset_range = (lo, hi) when that segment starts."""

    t: np.ndarray
    c: np.ndarray
    reset: np.ndarray
    reset_range: tuple = (0, 0)


@dataclass(frozen=True)
class Steps:
    """The step control of one call: dt [s] the sample spacing, hmin, hmax (0: none), h0 (0: the integrator's
    choice) [s], max_steps, jac_every (ros34pw2's accepted steps between Jacobians; None: JAC_EVERY; Rodas4
    needs it exact at every step), att_limit [rad] the attitude limit (Integration.stop_on_failure)."""

    dt: float
    hmin: float
    hmax: float = 0.0
    h0: float = 0.0
    max_steps: int = 10_000_000
    jac_every: int | None = None
    att_limit: float = math.inf


@dataclass(frozen=True)
class Call:
    """What one call continues and reports. quiet: None or (every [samples], t_quiet [s], t_try [s], radius,
    x_end (nx,)): stop at the first such sample within radius of x_end (status 7). extremes: None or the running
    extremes to continue ({EXTREMES: value}, e.g. Stats.extremes() of the previous call). emit_start: the first
    row is at t0. outputs False: no sample rows (rows is empty; the output function still runs at every step end
    for the extremes and the slack check). watch: None or callable(t [s]) told the simulated time about every
    PROGRESS_POLL seconds of wall time while the call runs (it runs on a thread, which the C call lets go: the
    integration is exactly the unwatched one)."""

    quiet: object = None
    extremes: dict | None = None
    emit_start: bool = False
    outputs: bool = True
    watch: object = None


PROGRESS_POLL = 0.2  # [s] of wall time between progress reports of a watched call
JAC_EVERY = 1  # ros34pw2: accepted steps between evaluations of the loop's Jacobian (BENCHMARKS_STIFF.md)

__all__ = ["Call", "Events", "NativeLoop", "Stats", "Steps", "METHODS", "STATUS", "compile_loop", "driver",
           "environment_signal", "harmonic_nodes", "loop_functions", "node_spacing", "ramped_nodes"]
