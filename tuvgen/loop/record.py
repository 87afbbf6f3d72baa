"""One run record for every engine, and the one judgement of it: metrics() and classify().

Every engine (the adaptive one and RK4 in tuvgen.loop.engine, the sampled-data loop in tuvgen.hardware.sampled)
hands back the same RunRecord: its accumulator series (vectors.accumulator: s, t, running extremes) and its sample
series (vectors.sample_layout or the sampled loop's: u, y, aux), one column per stored sample from t = 0, with what
the engine did (info) and, for a study's linear tail, the predicted state at T. One pass in C over the record
(native/record.c: where it ends, the last finite sample, W, the metrics, the first events) replaces the numpy
passes over its ~21 550 samples, which cost more than the integration; metrics() and classify() read that pass,
and result() makes the SimResult.
"""
from __future__ import annotations

import ctypes
import math
import operator
from dataclasses import dataclass, field

import numpy as np

from tuvgen import defaults
from tuvgen.loop.result import SimResult, Status
from tuvgen.loop.vectors import CONTROLLER_DATA

_dp = ctypes.POINTER(ctypes.c_double)
_ll = ctypes.c_longlong


_vp = ctypes.c_void_p  # the series' and segments' addresses (ints: cheaper per run than data_as pointers)


class _In(ctypes.Structure):
    _fields_ = [("N", _ll), ("tr", _vp), ("tr_k", _ll), ("tr_j", _ll), ("sm", _vp), ("sm_k", _ll), ("sm_j", _ll),
                ("i_s", ctypes.c_int), ("n_s", ctypes.c_int), ("i_t", ctypes.c_int), ("i_peak", ctypes.c_int),
                ("i_minten", ctypes.c_int), ("i_u", ctypes.c_int), ("i_y", ctypes.c_int), ("i_xhat", ctypes.c_int),
                ("i_minvx", ctypes.c_int), ("i_ten", ctypes.c_int), ("n_ten", ctypes.c_int), ("nseg", ctypes.c_int),
                ("seg_t", _vp), ("seg_x", _vp), ("seg_P", _vp), ("seg_depth", _vp), ("T", ctypes.c_double),
                ("u_limit", ctypes.c_double), ("t_from", ctypes.c_double), ("att_limit", ctypes.c_double),
                ("W", _vp)]


class _Out(ctypes.Structure):
    _fields_ = [("end", _ll), ("last", _ll), ("diverged", _ll), ("k_over", _ll), ("k_slack", _ll),
                ("k_slack_sample", _ll), ("slack_link", _ll), ("k_rev", _ll), ("slack_sample_tension", ctypes.c_double),
                ("k0", _ll), ("n_metric", _ll), ("t_from", ctypes.c_double), ("dz_rms", ctypes.c_double),
                ("dz_max", ctypes.c_double), ("att_rms", ctypes.c_double), ("att_max", ctypes.c_double),
                ("rate_rms", ctypes.c_double * 2), ("sat", ctypes.c_double * 2), ("tow_min", ctypes.c_double),
                ("tow_max", ctypes.c_double), ("veh_min", ctypes.c_double), ("veh_max", ctypes.c_double)]


_LIB = None


def _lib():
    """The compiled record pass (one shared library per source content, in the cache)."""
    global _LIB
    if _LIB is None:
        from importlib import resources

        from tuvgen.model.loader import cache_source, compile_library
        src = resources.files("tuvgen.loop.native").joinpath("record.c").read_text()
        # -O3: 14 % faster than -O2 on a 431 s record (872 -> 750 us), the same bits (no reassociation, no FMA
        # contraction without -march; tests/test_record.py compares with numpy)
        lib = ctypes.CDLL(str(compile_library(cache_source("tuv_record", src), "-O3")))
        lib.tuv_record.restype = ctypes.c_int
        lib.tuv_record.argtypes = [ctypes.POINTER(_In), ctypes.POINTER(_Out)]
        _LIB = lib
    return _LIB


@dataclass(frozen=True)
class Segments:
    """A run's schedule as the record pass reads it: start times [s] (k,), the target state W measures from
    (k, 4) [rad, rad/s], the Lyapunov matrices P (k, 4, 4), the target depths [m] (k,), the setup of the last
    segment (where the run must end) and its wing limit u_limit [rad]. Made once per batch (segment_data)."""

    t: np.ndarray
    x: np.ndarray
    P: np.ndarray
    depth: np.ndarray
    final: object
    u_limit: float
    # the record pass's arguments but the run's own (_scan): one per pair of layouts, made on the batch's first run
    _args: dict = field(default_factory=dict, init=False, repr=False, compare=False)


def segment_data(segs) -> Segments:
    """Segments from [(start time [s], c, reset?, LoopSetup)] (tuvgen.loop.simulate.segments)."""
    return Segments(np.ascontiguousarray([float(s[0]) for s in segs]),
                    np.ascontiguousarray([s[3].target_state for s in segs], float),
                    np.ascontiguousarray([s[3].P for s in segs], float),
                    np.ascontiguousarray([float(s[3].depth) for s in segs]), segs[-1][3],
                    float(CONTROLLER_DATA.get(segs[-1][3].c, "u_limit")))


@dataclass
class RunRecord:
    """What an engine hands back for one run, and what it is judged by.

    traj (acc.size, N): the accumulator at each stored sample (acc: its Layout, vectors.accumulator); samples
    (layout.size, N): the sample rows (layout: u, y, x_hat, min_vx, tension at least); info: what the engine did
    (method, steps, status, t_stop); predicted: None or a study's linear tail ({"t", "s_T"}); segments: the
    schedule (segment_data); T [s] the horizon; tol the convergence tolerance (rad, rad/s); t_tol [s] how close
    to T the last sample must be to count as reaching it; steps the integration in words; u_limit [rad] the
    wings' limit; nx the plant state size; inputs what was asked (its heave / gusts make it a run at sea)."""

    traj: np.ndarray
    samples: np.ndarray
    acc: object
    layout: object
    info: dict
    segments: Segments
    T: float
    tol: float
    t_tol: float
    steps: str
    u_limit: float
    nx: int
    inputs: dict = field(default_factory=dict)
    predicted: dict | None = None
    _pass: tuple | None = field(default=None, repr=False)

    @property
    def at_sea(self) -> bool:
        """Whether the environment moves (a heave or gusts given): it never settles, success is holding on."""
        return self.inputs.get("heave") is not None or self.inputs.get("gusts") is not None

    @property
    def t_from(self) -> float:
        """From when the metrics are taken [s]: after the sea's and the gusts' build-up."""
        inp = self.inputs
        if not inp.get("heave") and not inp.get("gusts"):  # still water (a study's run): from t = 0
            return 0.0
        return max([0.0] + [float(inp[k].get("build_up_s", 0.0)) for k in ("heave", "gusts") if inp.get(k)])

    def scan(self) -> tuple:
        """(_Out, W (last + 1,)): the one C pass over the record (made once)."""
        if self._pass is None:
            self._pass = _scan(self)
        return self._pass


@dataclass(frozen=True)
class _Index:
    """Where the record pass and the result read a record: positions in the accumulator (acc) and sample (layout)
    layouts, looked up once per pair of layouts (an engine's, for all its runs)."""

    s: slice
    t: int
    peak: int
    min_vx: int
    min_ten: int
    max_ten: int
    max_tow: int
    u: slice
    y: slice
    x_hat: slice
    s_min_vx: int
    ten: slice


_INDEX: dict = {}


def _index(A, L) -> _Index:
    got = _INDEX.get((id(A), id(L)))
    if got is None or got[0] is not A or got[1] is not L:
        ix = _Index(A.slice("s"), A.slice("t").start, A.slice("peak_attitude").start, A.slice("min_vx").start,
                    A.slice("min_tension").start, A.slice("max_tension").start, A.slice("max_tow_tension").start,
                    L.slice("u"), L.slice("y"), L.slice("x_hat"), L.slice("min_vx").start, L.slice("tension"))
        got = _INDEX[(id(A), id(L))] = (A, L, ix)
    return got[2]


def _args(ix: _Index, S: Segments) -> _In:
    """The record pass's arguments that a batch's runs share: the layouts' positions and the schedule (its arrays'
    addresses: S holds them, ~1.5 us a lookup)."""
    got = S._args.get(id(ix))
    if got is None or got[0] is not ix:
        a = _In(0, None, 0, 0, None, 0, 0, ix.s.start, ix.s.stop - ix.s.start, ix.t, ix.peak, ix.min_ten, ix.u.start,
                ix.y.start, ix.x_hat.start, ix.s_min_vx, ix.ten.start, ix.ten.stop - ix.ten.start, S.t.size,
                S.t.ctypes.data, S.x.ctypes.data, S.P.ctypes.data, S.depth.ctypes.data)
        got = S._args[id(ix)] = (ix, a)
    return got[1]


def _address(a: np.ndarray) -> int:
    """a.ctypes.data, by the buffer of a (or of a.T) where it is contiguous and writable: ~4x cheaper a lookup."""
    try:
        return ctypes.addressof(_BYTE.from_buffer(a if a.flags.c_contiguous else a.T))
    except (TypeError, ValueError, BufferError):  # read-only, not contiguous either way, empty
        return a.ctypes.data


_BYTE = ctypes.c_char


def _scan(rec: RunRecord):
    tr = np.asarray(rec.traj, float)
    sm = np.asarray(rec.samples, float)
    N = tr.shape[1]
    if sm.shape[1] < N:
        raise ValueError(f"the record has {N} accumulator columns but {sm.shape[1]} sample columns")
    W = np.empty(N)
    a = _In.from_buffer_copy(_args(_index(rec.acc, rec.layout), rec.segments))  # the batch's part, then the run's
    a.N, a.tr, a.sm, a.W = N, _address(tr), _address(sm), _address(W)
    (t0, t1), (s0, s1) = tr.strides, sm.strides
    a.tr_k, a.tr_j, a.sm_k, a.sm_j = t1 // 8, t0 // 8, s1 // 8, s0 // 8
    a.T, a.u_limit, a.t_from, a.att_limit = float(rec.T), float(rec.u_limit), rec.t_from, defaults.ATTITUDE_LIMIT
    o = _Out()
    if _lib().tuv_record(ctypes.byref(a), ctypes.byref(o)):
        raise ValueError("the record has no finite sample (not even at t = 0)")
    return o, W[: o.last + 1]


def metrics(rec: RunRecord) -> dict:
    """What an engineer reads off a run (SI, degrees where _deg): RMS and max depth error [m] against the target
    active at each sample, RMS and max |attitude| [deg], wing activity (RMS wing rate [deg/s] from the stored
    samples, fraction of samples at the wing limit), min and max tension at the tow point (link 1) and at the
    vehicle end (link n) [N], over the samples from the sea's build-up on ("metrics_from_s" says from when; the
    whole record if it ended before)."""
    o, _ = rec.scan()
    return {"depth_error_rms_m": o.dz_rms, "depth_error_max_m": o.dz_max, "attitude_rms_deg": o.att_rms,
            "attitude_max_deg": o.att_max, "wing_rate_rms_deg_s": [o.rate_rms[0], o.rate_rms[1]],
            "wing_saturated_fraction": [o.sat[0], o.sat[1]], "tow_tension_min_N": o.tow_min,
            "tow_tension_max_N": o.tow_max, "vehicle_tension_min_N": o.veh_min, "vehicle_tension_max_N": o.veh_max,
            "metrics_from_s": o.t_from}


@dataclass(frozen=True)
class Verdict:
    """How a run ended (classify): status, reason, t_fail [s] (None), validity (None, or how it left the
    rigid-link model), t_reversed_flow [s] (None), final_error (rad, rad/s)."""

    status: Status
    reason: str
    t_fail: float | None
    validity: str | None
    t_reversed_flow: float | None
    final_error: float


def classify(rec: RunRecord) -> Verdict:
    """The one judgement of a run record, whichever engine made it (README, "JSON output"; criterion_text)."""
    o, _ = rec.scan()
    ix, info, T = _index(rec.acc, rec.layout), rec.info, float(rec.T)
    tr, sm, last = rec.traj, rec.samples, o.last
    it = ix.t
    t_at = lambda k: float(tr[it, k])
    peak = float(tr[ix.peak, last])
    min_ten = float(tr[ix.min_ten, last])
    t_rev = t_at(o.k_rev) if o.k_rev >= 0 else None
    final_ls = rec.segments.final
    x_T = tr[ix.s, last][:rec.nx] if rec.predicted is None else rec.predicted["s_T"][:rec.nx]
    diverged = bool(o.diverged)
    final_err = _final_error(x_T, final_ls.end_equilibrium) if not diverged else math.inf
    t_last = t_at(last)
    reached_T = rec.predicted is not None or t_last >= T - rec.t_tol
    t_over = t_at(o.k_over) if o.k_over >= 0 else None
    lim_deg = defaults.ATTITUDE_LIMIT_DEG
    slack_text = t_fail_slack = None
    if o.k_slack >= 0:
        t_fail_slack = t_at(o.k_slack)
        if o.k_slack_sample >= 0:  # which link and when: the first stored sample with a link at or below zero
            u1, u2 = (math.degrees(v) for v in sm[ix.u, o.k_slack_sample].tolist())  # numpy's degrees: x (180 / pi)
            slack_text = (f"cable segment {o.slack_link} slack (tension {o.slack_sample_tension:.0f} N) at t = "
                          f"{t_at(o.k_slack_sample):.2f} s, wings at ({u1:.1f}, {u2:.1f}) deg")
        else:  # else the step-level running minimum (slack between two samples)
            slack_text = f"a cable segment slack (tension {min_ten:.0f} N) before t = {t_fail_slack:.2f} s"
        slack_text += ": outside the rigid-link model"
    stopped_at_slack = o.k_slack >= 0 and rec.inputs.get("on_slack", "stop") == "stop"
    # the adaptive engine's step size collapses where the solution blows up (beyond the attitude limit): a divergence
    blew_up = info.get("status") == "step size underflow" and peak > defaults.ATTITUDE_LIMIT
    if diverged or blew_up:
        events = []  # (time, text): what preceded the divergence, in the order it happened: a slack link (the
        if slack_text:  # rigid-link model's end), reversed flow (the angle of attack's), the attitude
            events.append((t_fail_slack, slack_text.split(": outside")[0]))
        if t_rev is not None:
            events.append((t_rev, f"reversed flow at a force point from t = {t_rev:.2f} s"))
        before = [txt for _, txt in sorted(events, key=lambda e: e[0])]
        before.append(f"peak attitude {math.degrees(peak):.1f} deg")
    if stopped_at_slack:
        status, t_fail, reason = Status.INVALID_PHYSICS, t_fail_slack, slack_text
    elif diverged:
        status, t_fail = Status.NON_FINITE, t_last
        reason = f"non-finite state after t = {t_last:.2f} s (the loop diverged; before it: {'; '.join(before)})"
    elif blew_up:
        status, t_fail = Status.NON_FINITE, info["t_stop"]
        reason = (f"the loop diverged at t = {info['t_stop']:.2f} s (the integrator's step size underflowed as the "
                  f"state blew up; before it: {'; '.join(before)})")
    elif info.get("status") in ("step size underflow", "too many steps"):
        status, t_fail = Status.INTEGRATOR_FAILURE, info["t_stop"]
        reason = (f"integrator failure: {info['status']} at t = {info['t_stop']:.3f} s after {info['steps']} steps "
                  f"({rec.steps}; try the rk4 method or looser tolerances rtol, atol)")
    elif peak > defaults.ATTITUDE_LIMIT:
        status, t_fail = Status.ATTITUDE_LIMIT, t_over
        reason = f"attitude beyond +-{lim_deg:g} deg (peak {math.degrees(peak):.2f} deg, first at t = {t_over:.2f} s)"
    elif not reached_T:
        status, t_fail = Status.STOPPED_EARLY, t_last
        reason = f"integration stopped early at t = {t_last:.2f} s"
    elif rec.at_sea:
        # a moving tow point or current never lets the loop settle: success is holding on over the horizon
        status, t_fail = Status.HELD, None
        reason = (f"held at sea to T = {T:g} s: depth error RMS {o.dz_rms:.3f} m (max {o.dz_max:.3f} m), attitude "
                  f"RMS {o.att_rms:.2f} deg (max {o.att_max:.2f} deg)"
                  + ("; REVERSED FLOW at a force point" if t_rev is not None else ""))
    elif final_err >= rec.tol and np.max(np.abs(x_T[_rates(rec.nx)])) < 1e-3 * final_err:
        # a steady state, but not the plant's equilibrium: LQ without integral action on a plant that
        # differs from the design (n > 1, perturbed coefficients) keeps an offset
        status, t_fail = Status.SETTLED_WITH_OFFSET, None
        depth_end = float(sm[ix.y.start, last])
        reason = (f"not converged to the plant's equilibrium: settled with an offset (max|w(T)| = "
                  f"{final_err:.2e} rad, depth {depth_end - final_ls.depth:+.3f} m from the target; "
                  f"rates ~ 0) at T = {T:g} s")
    elif final_err >= rec.tol:
        status, t_fail = Status.NOT_CONVERGED, None
        reason = f"not converged: max|w(T)| = {final_err:.2e} >= {rec.tol:g} (rad, rad/s) at T = {T:g} s"
    else:
        status, t_fail, reason = Status.CONVERGED, None, "converged"
    if status not in (Status.CONVERGED, Status.HELD) and t_over is not None and status is not Status.ATTITUDE_LIMIT:
        reason += f"; attitude beyond +-{lim_deg:g} deg from t = {t_over:.2f} s"
    return Verdict(status, reason, t_fail, slack_text, t_rev, final_err)


def _final_error(x_T, x_end) -> float:
    """max|x_T - x_end| (rad, rad/s), inf unless x_T is finite: numpy's, on the few floats of a state in Python when
    both are finite (the same subtraction and abs; a NaN of x_end left to numpy's max, which propagates it)."""
    a, b = np.asarray(x_T, float).tolist(), np.asarray(x_end, float).tolist()
    if not all(map(math.isfinite, a)):
        return math.inf
    if len(a) != len(b) or not all(map(math.isfinite, b)):
        return float(np.abs(x_T - x_end).max())
    return max(map(abs, map(operator.sub, a, b)))


def _rates(nx: int) -> slice:
    return slice(nx // 2, nx)  # the plant state is (angles (n + 1), rates (n + 1)): tuvgen.model.state


def result(rec: RunRecord, cls=SimResult, *, series: bool = True, criterion: str | None = None, **extra) -> SimResult:
    """The SimResult of a record (cls a SimResult subclass with extra fields given by name): its series up to the
    last finite sample within [0, T] (views of the record, no copies), W, the running extremes, metrics() and
    classify(). series False: each series keeps only that last sample (copies: the record's ~3.6 MB a run of
    431 s go back at once; what a JSON summary or a study reads: every number of to_dict is the same).
    criterion: criterion_text of the record's options, when the caller has it (a batch makes it once)."""
    o, W = rec.scan()
    v = classify(rec)
    ix, tr, sm, k = _index(rec.acc, rec.layout), rec.traj, rec.samples, o.last + 1
    col = lambda i: float(tr[i, o.last])
    k0 = 0 if series else o.last  # the first sample kept
    t = tr[ix.t, k0:k]
    S, smp = tr[ix.s, k0:k].T, sm[:, k0:k].T
    if not series:
        t, S, smp, W = t.copy(), S.copy(), smp.copy(), W[k0:].copy()
    crit = criterion if criterion is not None else criterion_text(rec.tol, rec.T, rec.steps,
                                                                  rec.inputs.get("on_slack", "stop"), rec.at_sea)
    if rec.predicted is not None:
        crit += (f"; simulated to t = {rec.predicted['t']:g} s, then x(T) from the loop's linearisation "
                 f"(within {defaults.PREDICT_RADIUS:g} of the equilibrium)")
    t_end = float(rec.T) if rec.predicted is not None else float(t[-1])
    return cls(v.status, v.reason, float(rec.T), t_end, t, S[:, :rec.nx], smp[:, ix.x_hat], smp[:, ix.u],
               smp[:, ix.y], W, col(ix.peak), v.final_error, col(ix.min_vx), crit, v.t_fail, rec.inputs,
               smp[:, ix.ten], col(ix.min_ten), col(ix.max_ten), col(ix.max_tow), v.validity, v.t_reversed_flow,
               dict(rec.info), metrics(rec), **extra)


def criterion_text(tol=defaults.CONVERGENCE_TOL, T=None, steps="", on_slack="continue", at_sea=False) -> str:
    """The success criterion in words (every result and study table states it); at_sea: under a heaving
    tow point, where the loop never settles, success is holding on to T."""
    horizon = (f"T = {T:g} s" if T is not None else
               f"T = max({defaults.HORIZON_MIN:g} s, {defaults.HORIZON_TIME_CONSTANTS:g}/|slowest closed-loop pole|)")
    cable = ("every cable link in tension, " if on_slack == "stop" else "")
    tail = "" if on_slack == "stop" else "; cable tension reported (a slack link flags the run invalid)"
    if at_sea:
        return (f"at sea: |attitude| <= {defaults.ATTITUDE_LIMIT_DEG:g} deg and a finite state throughout, {cable}"
                f"to {horizon}{tail}" + (f"; {steps}" if steps else ""))
    return (f"|attitude| <= {defaults.ATTITUDE_LIMIT_DEG:g} deg throughout, finite state, {cable}max|x(T) - x_eq| "
            f"< {tol:g} (rad, rad/s), {horizon}{tail}" + (f"; {steps}" if steps else ""))


__all__ = ["RunRecord", "Segments", "Verdict", "classify", "criterion_text", "metrics", "result", "segment_data"]
