"""The NMPC's own sampled-data loop: Python over samples at the NMPC's rate, compiled code between them.

A solver cannot be inlined in the compiled SX loop, so the sample k (t_k = k h, h = 1 / rate) runs as

  1. the NMPC (tuvgen.control.nmpc.NMPC.step, in this process) solves from the observer's estimate x_hat_k
     (the compiled sample's stored x_hat at s_k) and its own integral w_e of r - y, the reference's depths over
     its horizon (the schedule's preview: reference steps and ramps are known in advance) and the command held
     now; its wall-clock solve time tau_k is measured;
  2. timing: tau_k <= h: the command applies at t_k (every sampled controller's convention here: the step's own
     computation is not simulated); tau_k > h, an overrun: the previous command is held, the late command applies
     at the first sample after t_k + tau_k, and no new solve starts while the solver is busy (the samples in
     between hold too). timing="ideal" takes every tau as 0 (reproducible runs: tests);
  3. one compiled sample of tuvgen.hardware.sampled.SampledSimulator (samples_per_chunk 1) with the command
     written into the law's state (tuvgen.loop.controllers.nmpc.NMPCLaw): the sensors read the plant, the
     observer advances over the sample with the reading and the command, the plant (and servos) integrate with
     the command held by RK4 sub-steps of at most 1 ms, the running extremes are taken;
  4. w_e += h (r_k - y_k) with the reading y_k the observer used.

The run ends in the record every engine produces (tuvgen.loop.record.RunRecord), so classify(), metrics() and
every study read it; the result (NMPCResult, a SampledResult) carries the solve times and the overruns.
"""
from __future__ import annotations

import math
import threading
from dataclasses import dataclass, field

import numpy as np

from tuvgen import defaults
from tuvgen.errors import ParameterError
from tuvgen.hardware.sampled import (
    SampledResult,
    hardware_vector,
    initial_loop_state,
    plant_substeps,
    sampled_simulator,
)
from tuvgen.hardware.spec import PLANT_STEP_MAX, Hardware
from tuvgen.loop.vectors import CONTROLLER_DATA, ENVIRONMENT
from tuvgen.model.state import attitude_index

TIMINGS = {"measured": "the measured solve time: an overrun holds the previous command (module docstring)",
           "ideal": "every solve on time (reproducible)"}
_NMPCS: dict = {}
_RUN_LOCK = threading.RLock()


def nmpc_for(ls, opts=None):
    """The (cached per process) tuvgen.control.nmpc.NMPC of the setup's design with options opts (default the
    controller's), solving its warm samples with its compiled step when it can (tuvgen.hardware.nmpc_native:
    the same commands, ~3x faster)."""
    from tuvgen.control.nmpc import NMPC
    from tuvgen.hardware.nmpc_native import native_step
    opts = opts or ls.controller.law.opts
    key = (ls.design_params.digest(), ls.design_digest, float(ls.depth), float(ls.data["u_limit"]), opts)
    if key not in _NMPCS:
        while len(_NMPCS) >= 8:
            _NMPCS.pop(next(iter(_NMPCS)))
        mpc = NMPC(ls, opts)
        step = native_step(mpc)
        _NMPCS[key] = mpc if step is None else mpc.use_compiled(step)
    return _NMPCS[key]


def nmpc_options(opts, hw: Hardware):
    """The NMPC options opts for hardware hw: its rate (the horizon's interval is the sample period) and, with a
    servo, the servo's rate limit as the wing-rate limit (the tighter of the two): the constraint is the
    actuator's, and ideal wings have none (NMPCOptions.wing_rate)."""
    rate = opts.wing_rate if hw.servo is None else min(opts.wing_rate, hw.servo.rate_limit)
    return opts.replace(rate=hw.rate, wing_rate=rate, servo_tau=0.0 if hw.servo is None else hw.servo.tau)


def nmpc_hardware(ls, hw: Hardware | None = None) -> Hardware:
    """The hardware of an NMPC run: hw, or the ideal sensors and wings at the NMPC's own rate."""
    return Hardware(rate=ls.controller.law.opts.rate, source="nmpc default") if hw is None else hw


@dataclass
class NMPCResult(SampledResult):
    """A run of the NMPC's loop: a SampledResult plus solve_time (K,) [s] (NaN where no solve started),
    iterations (K,), late (K,) bool (the sample held an earlier command because a solve overran) and nmpc: the
    summary (rate, horizon, solver, solve times' mean / p99 / max [s], overruns)."""

    solve_time: np.ndarray = field(default_factory=lambda: np.zeros(0))
    late: np.ndarray = field(default_factory=lambda: np.zeros(0, bool))
    nmpc: dict = field(default_factory=dict)

    def to_dict(self) -> dict:
        out = super().to_dict()
        out["nmpc"] = self.nmpc
        return out


class Reference:
    """The reference depth r(t) [m] of a setup and its schedule (each segment's controller data: r + a ramp)."""

    def __init__(self, ls, schedule=()):
        self.segs = [(0.0, CONTROLLER_DATA.unpack(ls.c))] + [(float(sw.t), CONTROLLER_DATA.unpack(sw.ls.c))
                                                              for sw in sorted(schedule, key=lambda s: s.t)]
        self.starts = np.array([s[0] for s in self.segs])

    def __call__(self, t) -> np.ndarray:
        t = np.atleast_1d(np.asarray(t, float))
        out = np.empty_like(t)
        for i, tt in enumerate(t):
            C = self.segs[int(np.searchsorted(self.starts, tt, side="right")) - 1][1]
            ramp = min(max(tt - float(C["t_r0"]), 0.0), max(float(C["t_r1"]) - float(C["t_r0"]), 0.0))
            out[i] = float(np.asarray(C["r"]).ravel()[0]) + float(C["r_slope"]) * ramp
        return out


def summary(solve_times, late, opts, hw, failed=()) -> dict:
    """The run's NMPC figures: rate [Hz], horizon, solver, the warm solve times [s] (mean, p99, max: the first,
    cold one apart), overruns, held samples, failed solves (a result not finite: the command held)."""
    st = np.asarray(solve_times, float)
    cold = float(st[0]) if st.size else None
    st = st[1:][np.isfinite(st[1:])]
    return {"rate_hz": float(hw.rate), "horizon": opts.text(), "solver": opts.solver, "cold_solve_time_s": cold,
            "solves": int(st.size), "solve_time_mean_s": float(st.mean()) if st.size else None,
            "solve_time_p99_s": float(np.percentile(st, 99)) if st.size else None,
            "solve_time_max_s": float(st.max()) if st.size else None,
            "overruns": int(np.sum(st > 1.0 / hw.rate)), "late_samples": int(np.sum(late)),
            "failed_solves": int(np.sum(failed))}  # overruns: measured,
    # whatever the timing; late_samples: those that held an earlier command (none with timing "ideal")


def held_slices(ssim, mpc) -> tuple[slice, slice]:
    """(xl, xo) in the compiled sample's loop state s: the law's held command's deviation from u* (2,) [rad] and
    nmpc-kalman's held estimate's deviation from x* (4,) [rad, rad/s] (empty for an NMPC without its own filter)."""
    cs = ssim.ctrl_slice
    return slice(cs.stop - 2, cs.stop), (slice(cs.start, cs.start + 4) if mpc.estimator is not None else slice(0, 0))


def advance(ssim, mpc, acc, u_cmd, x_hat, noise_k, signal_k, args, r_k: float):
    """One sample with the command u_cmd (2,) [rad] held: the per-sample body the run and its linear tail
    (tuvgen.hardware.nmpc_tail) share. The command and the estimate x_hat (4,) the law used are written into the
    compiled sample's state (held_slices), one compiled sample runs (noise_k (2, 1), signal_k the heave and gust
    rows (., 1), args = (pp, pc, c, e, hwv, d)), the NMPC's observer (and servo model) take the reading, and its
    integrand at the reference r_k [m] now is integrated over the sample. Returns (traj, samp, x_hat_next (4,),
    dw_e (2,) [m s, rad s]); samp's last x_hat is the estimate the next command uses."""
    A, L = ssim.acc, ssim.samples
    xl, xo = held_slices(ssim, mpc)
    acc = acc.copy()
    s = acc[A.slice("s")]  # a view: the writes below are acc's
    s[xl], s[xo] = u_cmd - mpc.u_star, (x_hat - mpc.x_star)[:xo.stop - xo.start]
    traj, samp, rd = ssim.chunk(acc, noise_k, signal_k, *args)
    y = np.asarray(rd[:2, -1], float).ravel()
    x_next = samp[L.slice("x_hat"), -1] = mpc.observe(y, u_cmd, samp[L.slice("x_hat"), -1])
    return traj, samp, np.asarray(x_next, float), mpc.opts.h * mpc.integrand(np.array([r_k, 0.0]) - y)


def run_nmpc(ls, hw: Hardware | None, w0, T: float | None = None, *, schedule=(), heave=None, gusts=None,
             on_slack: str = "stop", stop_on_failure: bool = False,
             timing: str = "measured", mpc=None, finish: str = "simulate") -> NMPCResult:
    """One run of the NMPC controller of setup `ls` (an nmpc-* controller) on hardware hw (None: ideal at the
    NMPC's default rate; otherwise the NMPC is built for hw's rate) from w0 (4,) [rad, rad/s] to T [s] (default ls.T_default).
    schedule: tuvgen.loop.setup.Switch events (reference changes; times on the sample grid); heave, gusts as
    tuvgen.hardware.sampled.run_sampled; timing one of TIMINGS; mpc an NMPC to use (default nmpc_for(ls)); finish
    "simulate" (to T) or "predict" (x(T) from the sample map's linearisation once quiet and near the end
    equilibrium: tuvgen.hardware.nmpc_tail; still water only). Never raises for a diverging run."""
    from tuvgen.hardware import sampled as _sampled
    from tuvgen.hardware.discrete import discrete_data, resolve
    from tuvgen.loop.record import RunRecord, result, segment_data
    from tuvgen.loop.simulate import (
        ON_SLACK,
        check_build_up,
        check_horizon,
        check_schedule,
        inputs_template,
        run_inputs,
    )
    if on_slack not in ON_SLACK:
        raise ParameterError(f"on_slack must be one of {', '.join(ON_SLACK)}, got {on_slack!r}", field="on_slack")
    if timing not in TIMINGS:
        raise ParameterError(f"NMPC timing must be one of {', '.join(TIMINGS)}, got {timing!r}")
    if finish not in ("simulate", "predict"):
        raise ParameterError(f"finish must be simulate or predict, got {finish!r}")
    if finish == "predict" and (heave is not None or gusts is not None):
        raise ParameterError("a heaving tow point or gusts never let the loop settle: integrate to T (finish='simulate')")
    hw = resolve(nmpc_hardware(ls, hw), ls.controller)
    mpc = mpc or nmpc_for(ls, nmpc_options(ls.controller.law.opts, hw))
    if abs(hw.rate - mpc.opts.rate) > 1e-9 * mpc.opts.rate:
        raise ParameterError(f"rate {hw.rate:g} Hz: the NMPC was built for {mpc.opts.rate:g} Hz (its horizon's "
                             f"interval is the sample period); give its rate", field="rate")
    T = check_horizon(ls.T_default if T is None else T)
    check_schedule(ls, schedule, T)
    for sw in schedule:  # a reference change is honoured; another design is not the NMPC's to switch to
        if sw.ls.design_digest != ls.design_digest:
            raise ParameterError(f"switch at {sw.t:g} s: the NMPC has no design to switch to (its targets cover "
                                 f"every depth); give a reference change instead", field="switch")
    check_build_up(T, [heave], [gusts])
    if getattr(heave, "surge", None) is not None and not heave.surge.is_still:
        raise ParameterError("the NMPC loop does not take the ship's surge yet: drop [ship] surge_rao")
    ssim = sampled_simulator(ls.n, ls.controller.name, hw.discretisation.text, hw.servo is not None, hw.delay,
                             plant_substeps(hw.rate, PLANT_STEP_MAX), ls.cable, 1)
    h = hw.h
    starts = {}
    for sw in sorted(schedule, key=lambda s: s.t):
        k = sw.t / h
        if abs(k - round(k)) > 1e-6:
            raise ParameterError(f"switch time {sw.t:g} s must be a multiple of the NMPC's sample period {h:g} s")
        starts[round(k)] = (sw.ls.c, sw.reset_integrator, discrete_data(sw.ls, hw.rate, hw.discretisation))
    ref = Reference(ls, schedule)
    pp, pc, c, e = ls.plant_params.vector(), ls.design_params.vector(), ls.c, ls.e
    hwv = hardware_vector(hw, float(CONTROLLER_DATA.get(c, "u_limit")))
    d = discrete_data(ls, hw.rate, hw.discretisation)
    s0 = initial_loop_state(ssim, ls, hw, w0)
    A, L = ssim.acc, ssim.samples
    acc = A.pack(s=s0, t=0.0, peak_attitude=abs(s0[attitude_index(ls.n)]), min_vx=np.inf, min_tension=np.inf,
                 max_tension=-np.inf, max_tow_tension=-np.inf)
    acc0 = acc.copy()
    n_samples = max(1, math.ceil(T * hw.rate - 1e-9))
    from tuvgen.hardware.sensors import NoiseStream
    noise = NoiseStream(hw.sigma, hw.seed).take(n_samples)  # another noise realisation: hw.replace(seed=...)
    hz = np.vstack([_sampled._signal_samples(heave, h, n_samples), _sampled._signal_samples(gusts, h, n_samples)])
    zi, gi = ENVIRONMENT.slice("z0").start, ENVIRONMENT.slice("gust").start
    e0 = e.copy()
    e0[zi:zi + 3], e0[gi:gi + 3] = hz[0:3, 0], hz[6:9, 0]
    smp0 = ssim.outputs(s0, 0.0, pp, pc, c, e0, hwv, d)
    i_peak, i_slack = A.slice("peak_attitude").start, A.slice("min_tension").start
    u_star = np.asarray(ls.u_star, float)
    N, opts = mpc.opts.N, mpc.opts
    mpc.reset()
    w_e, u_cmd, pending = np.zeros(2), u_star.copy(), None  # pending: (command, the time it is ready [s])
    solve_t, late, failed = np.full(n_samples, np.nan), np.zeros(n_samples, bool), np.zeros(n_samples, bool)
    trajs, samps, x_hat = [], [], np.asarray(smp0[L.slice("x_hat")], float)
    from tuvgen.hardware.nmpc_tail import Tail  # finish "predict": the linear tail, tried after the sample below
    tail = Tail({"ssim": ssim, "mpc": mpc, "hw": hw, "pp": pp, "pc": pc, "e": e, "hwv": hwv, "ref": ref, "h": h,
                 "u_star": u_star}, ls, schedule, n_samples) if finish == "predict" else None
    predicted = None
    for k in range(n_samples):
        t_k = k * h
        if k in starts:
            c, reset, d = starts[k]
            if reset:
                w_e = np.zeros(2)
        if pending is not None and t_k >= pending[1] - 1e-12:
            u_cmd, pending = pending[0], None
        if pending is None:
            sol = mpc.step(np.concatenate([x_hat, w_e]), u_cmd, ref(t_k + h * np.arange(N + 1)))
            # the first (cold) solve is done before the run starts, as a vehicle would before it closes the loop
            tau = 0.0 if (timing == "ideal" or k == 0) else sol.solve_time
            solve_t[k], failed[k] = sol.solve_time, sol.failed
            if tau <= h:
                u_cmd = sol.u
            else:
                pending = (sol.u, t_k + tau)
        late[k] = pending is not None
        traj, samp, x_hat, dw = advance(ssim, mpc, acc, u_cmd, x_hat, noise[:, k:k + 1], hz[:, k:k + 1],
                                        (pp, pc, c, e, hwv, d), ref(t_k)[0])
        trajs.append(traj)
        samps.append(samp)
        acc, w_e = traj[:, -1], w_e + dw
        if not np.all(np.isfinite(acc[A.slice("s")])) or (on_slack == "stop" and acc[i_slack] <= 0):
            break
        if stop_on_failure and acc[i_peak] > defaults.ATTITUDE_LIMIT:
            break
        if tail is not None and tail.due(k + 1, acc, pending):
            predicted = tail.attempt(k + 1, acc, w_e, c, d)
            if predicted is not None:
                break
    traj, samp = np.concatenate(trajs, axis=1), np.concatenate(samps, axis=1)
    inputs = run_inputs(inputs_template(ls, T, schedule, finish, None, on_slack), w0, heave, gusts)
    inputs["hardware"] = hw.to_dict()
    inputs["nmpc"] = {"options": opts.text(), "timing": timing}
    full_all = np.concatenate([acc0[:, None], traj], axis=1)
    smp_all = np.concatenate([smp0[:, None], samp], axis=1)
    steps = round(float(full_all[A.slice("t").start, -1]) / h) * ssim.M
    seg_list = [(0.0, ls.c, False)] + [(k * h, sc[0], sc[1]) for k, sc in sorted(starts.items())]
    seg_data = segment_data([(t0, cc, rs, sw_ls) for (t0, cc, rs), sw_ls in
                             zip(seg_list, [ls] + [sw.ls for sw in sorted(schedule, key=lambda s: s.t)])])
    text = f"{opts.text()}; {ssim.steps_text(hw)}"
    status = "fixed step" if predicted is None else "predicted"
    rec = RunRecord(full_all, smp_all, A, L, {"method": "nmpc", "steps": steps, "rejected": 0, "status": status},
                    seg_data, T, defaults.CONVERGENCE_TOL, 0.5 * h, text, seg_data.u_limit, ssim.nx, inputs, predicted)
    K_out = rec.scan()[0].last + 1
    info = summary(solve_t, late, opts, hw, failed[:K_out])
    if tail is not None:
        info["tail"] = tail.report(predicted)
    return result(rec, NMPCResult, u_cmd=smp_all[L.slice("u_cmd"), :K_out].T, y_read=np.full((K_out, 2), np.nan),
                  xc=full_all[A.slice("s"), :K_out][ssim.ctrl_slice].T, hardware=hw.to_dict(),
                  solve_time=solve_t[:K_out], late=late[:K_out], nmpc=info)


def run_nmpc_batch(ls, W0, T=None, *, schedule=(), heave=None, gusts=None, on_slack="stop",
                   stop_on_failure=False, hw=None, finish="simulate", timing="measured",
                   workers: int | None = None) -> list[NMPCResult]:
    """run_nmpc for each w0 of W0 (B, 4) [rad, rad/s]; heave, gusts: None or one per run; finish, timing as
    run_nmpc. timing "measured": one run after the other in this process (runs side by side would measure each
    other's solve times); "ideal": on `workers` processes (default: every core; tuvgen.hardware.nmpc_pool)."""
    W0 = np.atleast_2d(np.asarray(W0, float))
    if timing not in TIMINGS:
        raise ParameterError(f"NMPC timing must be one of {', '.join(TIMINGS)}, got {timing!r}")
    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int) or workers < 1):
        raise ParameterError(f"workers must be an integer >= 1, got {workers!r}")
    if timing == "measured" and (workers or 1) > 1:
        raise ParameterError(f"workers {workers}: NMPC runs with measured solve times run one at a time (side by side "
                             f"they would measure each other); use timing 'ideal' for parallel runs")
    heaves = [None] * len(W0) if heave is None else list(heave)
    gustss = [None] * len(W0) if gusts is None else list(gusts)
    if len(heaves) != len(W0) or len(gustss) != len(W0):
        raise ParameterError(f"heave, gusts: one per run, got {len(heaves)} and {len(gustss)} for {len(W0)} runs")
    per_run = [{"schedule": schedule, "heave": hv, "gusts": g, "on_slack": on_slack, "stop_on_failure": stop_on_failure,
                "finish": finish} for hv, g in zip(heaves, gustss)]
    if timing == "ideal":
        from tuvgen.hardware.nmpc_pool import default_workers, run_batch
        workers = default_workers() if workers is None else workers
        import multiprocessing
        if multiprocessing.current_process().daemon:  # a Dask worker (daemonic): it may not have children
            workers = 1
        if workers > 1 and len(W0) > 1:
            return run_batch(ls, hw, W0, T, per_run, workers)
    with _RUN_LOCK:  # one NMPC run at a time per process: its warm start is state, and its solve time is measured
        return [run_nmpc(ls, hw, w, T, timing=timing, **kw) for w, kw in zip(W0, per_run)]


__all__ = ["TIMINGS", "NMPCResult", "Reference", "nmpc_for", "nmpc_hardware", "nmpc_options", "run_nmpc", "run_nmpc_batch"]
