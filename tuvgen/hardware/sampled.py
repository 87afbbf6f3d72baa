"""The sampled-data closed loop: the controller runs at f_c, the plant stays continuous between samples.

Each sample (the sensors' reading, the controller's step, the plant's RK4 sub-steps with the command held) is
compiled to C with no Python inside: tuvgen.hardware.sampled_loop says how.

Samples are grouped into compiled chunks (a CasADi mapaccum of the sample, in turn a mapaccum of the
plant's sub-step), generated as C, compiled once into the cache and called through ctypes (the path
tuvgen.loop.engine takes); Python only loops over chunks of about 1 s, feeding each its slab of noise
(numpy, seeded). The loop state s = (x plant (2n+2), wing angles (2, with servos), controller state
(observer, then integrator), the delay line (2 D)); the run ends in a tuvgen.loop.result.SimResult with
the loop's status taxonomy (SampledResult: plus the commands and the readings).

The plant's sub-step of at most 1 ms is checked against 0.25 ms in tests/test_hardware.py. The compiled loop is
tuvgen.hardware.sampled_loop (SampledSimulator; its names are this module's too); this module runs it.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from tuvgen import defaults
from tuvgen.errors import ParameterError
from tuvgen.hardware.discrete import check_output_feedback, check_rate, discrete_data, resolve
from tuvgen.hardware.sampled_loop import (  # noqa: F401 (the simulator's names are this module's too)
    HARDWARE_DATA,
    SIGNAL_ROWS,
    SampledSimulator,
    chunk_samples,
    hardware_vector,
    hermite5,
    plant_substeps,
    sample_fields,
    sampled_simulator,
    simulator_for,
)
from tuvgen.hardware.sensors import NoiseStream
from tuvgen.hardware.spec import PLANT_STEP_MAX, Hardware
from tuvgen.hardware.spec import hardware as make_hardware
from tuvgen.loop.result import SimResult
from tuvgen.loop.vectors import CONTROLLER_DATA, ENVIRONMENT
from tuvgen.model.state import attitude_index


@dataclass
class SampledResult(SimResult):
    """A sampled-data run: a SimResult (samples at every controller sample t_k = k h, u the wing angles the
    plant feels) plus u_cmd (K, 2) the controller's commands [rad], y_read (K, 2) the readings it used at
    t_k [m, rad] (NaN at the last sample, which no step used), xc (K, nc) its state, and the hardware."""

    u_cmd: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    y_read: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    xc: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    hardware: dict = field(default_factory=dict)

    def to_dict(self) -> dict:
        out = super().to_dict()
        out["hardware"] = self.hardware
        return out


def initial_loop_state(ssim: SampledSimulator, ls, hw: Hardware, w0, x_plant=None) -> np.ndarray:
    """s at t = 0: the plant at its starting state plus w0 (4,) [rad, rad/s], the servos at u*, the
    controller at the CEP (integrator 0), the delay line full of the noiseless reading of y(0)."""
    from tuvgen.loop.setup import initial_state
    s_cont = initial_state(ls, w0, x_plant)  # (x, controller state) as the continuous loop starts
    x0, xc0 = s_cont[:ssim.nx], s_cont[ssim.nx:]
    wings = np.asarray(ls.u_star, float) if ssim.servo else np.zeros(0)
    s = np.concatenate([x0, wings, xc0, np.zeros(ssim.nb)])
    if ssim.nb:
        hwv = hardware_vector(hw, float(CONTROLLER_DATA.get(ls.c, "u_limit")))
        y0 = np.array(ssim.sensor_call(s, 0.0, np.zeros(2), ls.plant_params.vector(), ls.e, hwv)[2]).ravel()
        s[ssim.buffer_slice] = np.tile(y0, hw.delay)
    return s


def run_sampled(ssim: SampledSimulator, ls, hw: Hardware, w0, T: float | None = None, *, x_plant=None,
                on_slack: str = "stop", stop_on_failure: bool = False, check: bool = True, schedule=(),
                heave=None, gusts=None) -> SampledResult:
    """One sampled-data run of setup `ls` on hardware `hw` from w0 (4,) [rad, rad/s] to T [s] (default
    ls.T_default), on the SampledSimulator `ssim` (simulator_for(ls, hw)). The sensor noise is hw's, from its
    seed (hw.replace(seed=...) for another realisation); a run converges as tuvgen.loop.simulate's do
    (defaults.CONVERGENCE_TOL). x_plant: the plant's state before w0 (default the setup's). check: refuse a
    rate at which the sampled loop is unstable (tuvgen.hardware.discrete.check_rate), for every design of the
    schedule. schedule: tuvgen.loop.setup.Switch events (gain switching, LQI reference changes; times on the
    compiled chunk's grid, 1 s at an integer rate). on_slack, stop_on_failure as tuvgen.loop.simulate.
    heave: None or the tow point's motion (a tuvgen.sea.Heave or HeaveRecord; a steady current is the
    plant's parameters): its value and two derivatives at every sample, the quintic Hermite between them
    (hermite5) for the plant's sub-steps; gusts: None or a tuvgen.sea.Gusts of the surface current, the same
    way; with either the run succeeds by holding on (status "held at sea").
    Never raises for a diverging run (a failed result with its reason)."""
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
    if ssim.controller is not ls.controller or ssim.n != ls.n or ssim.cable != ls.cable:
        raise ParameterError(f"the sampled simulator is for n = {ssim.n}, {ssim.controller.name}, cable {ssim.cable}; "
                             f"the setup for n = {ls.n}, {ls.controller.name}, cable {ls.cable}")
    hw = resolve(hw, ls.controller)
    if (ssim.servo != (hw.servo is not None) or ssim.delay != hw.delay
            or ssim.discretisation != hw.discretisation):
        raise ParameterError("the sampled simulator was built for other hardware (servos, delay or discretisation)")
    if hw.h / ssim.M > PLANT_STEP_MAX * (1 + 1e-9):
        raise ParameterError(f"the plant step {hw.h / ssim.M * 1e3:g} ms exceeds {PLANT_STEP_MAX * 1e3:g} ms: "
                             f"build the simulator with simulator_for(ls, hw)")
    segs = _segments(ssim, ls, hw, schedule)
    if check:
        for seg in segs:
            check_rate(seg[3], hw)
    T = check_horizon(ls.T_default if T is None else T)
    check_schedule(ls, schedule, T)
    check_build_up(T, [heave], [gusts])
    if heave is not None and not heave.is_still:
        heave.nodes(T)  # validates: a record shorter than the run is a one-line refusal
    from tuvgen.model.options import has_water_inputs
    if getattr(heave, "kinematics", None) is not None or has_water_inputs(ls.cable):  # its plant: still water only
        raise ParameterError("the sampled loop (hardware) does not take the waves' water motion yet: drop "
                             "kinematics, or simulate the continuous loop", field=("hardware", "kinematics"))
    if getattr(heave, "surge", None) is not None and not heave.surge.is_still:
        raise ParameterError("the sampled loop (the vehicle's computer) does not take the ship's surge yet: drop "
                             "[ship] surge_rao or run the continuous loop")
    pp, pc, c, e = ls.plant_params.vector(), ls.design_params.vector(), ls.c, ls.e
    hwv = hardware_vector(hw, float(CONTROLLER_DATA.get(c, "u_limit")))
    d = segs[0][4]
    s0 = initial_loop_state(ssim, ls, hw, w0, x_plant)
    A = ssim.acc
    acc = A.pack(s=s0, t=0.0, peak_attitude=abs(s0[attitude_index(ls.n)]), min_vx=np.inf, min_tension=np.inf,
                 max_tension=-np.inf, max_tow_tension=-np.inf)
    acc0 = acc.copy()
    K = ssim.samples_per_chunk
    n_samples = max(1, math.ceil(T * hw.rate - 1e-9))
    n_chunks = math.ceil(n_samples / K)
    stream = NoiseStream(hw.sigma, hw.seed)
    hz = np.vstack([_signal_samples(heave, hw.h, n_chunks * K), _signal_samples(gusts, hw.h, n_chunks * K)])
    zi, gi = ENVIRONMENT.slice("z0").start, ENVIRONMENT.slice("gust").start
    e0 = e.copy()
    e0[zi:zi + 3], e0[gi:gi + 3] = hz[0:3, 0], hz[6:9, 0]  # the t = 0 sample sees the environment at 0
    trajs, samps, reads = [], [], []
    i_peak, i_slack = A.slice("peak_attitude").start, A.slice("min_tension").start
    starts = {seg[0]: seg for seg in segs}
    law = A.slice("s").start + ssim.ctrl_slice.stop - ls.controller.law.size  # the LQI integrator in acc
    for k in range(n_chunks):
        if k in starts:
            _, c, reset, _, d = starts[k]
            if reset and ls.controller.law.integral:
                acc = acc.copy()
                acc[law:law + ls.controller.law.size] = 0.0
        nz = stream.take(K)
        traj, samp, rd = ssim.chunk(acc, nz, hz[:, k * K:(k + 1) * K], pp, pc, c, e, hwv, d)
        trajs.append(traj)
        samps.append(samp)
        reads.append(rd)
        acc = traj[:, -1]
        if not np.all(np.isfinite(acc[A.slice("s")])) or (on_slack == "stop" and acc[i_slack] <= 0):
            break
        if stop_on_failure and acc[i_peak] > defaults.ATTITUDE_LIMIT:
            break
    traj, samp, rd = (np.concatenate(v, axis=1) for v in (trajs, samps, reads))
    c0, d0 = segs[0][1], segs[0][4]
    inputs = run_inputs(inputs_template(ls, T, schedule, "simulate", x_plant, on_slack), w0, heave, gusts)
    inputs["hardware"] = hw.to_dict()
    # the run record every engine hands back: columns from t = 0, segments by their start times [s]
    full_all = np.concatenate([acc0[:, None], traj], axis=1)
    smp_all = np.concatenate([ssim.outputs(s0, 0.0, pp, pc, c0, e0, hwv, d0)[:, None], samp], axis=1)
    steps = int(round(float(full_all[A.slice("t").start, -1]) / hw.h)) * ssim.M
    seg_data = segment_data([(k * ssim.samples_per_chunk * hw.h, *seg[:3]) for k, *seg in segs])
    rec = RunRecord(full_all, smp_all, A, ssim.samples, {"method": "sampled", "steps": steps, "rejected": 0,
                                                         "status": "fixed step"}, seg_data, T, defaults.CONVERGENCE_TOL,
                    0.5 * hw.h, ssim.steps_text(hw), seg_data.u_limit, ssim.nx, inputs)  # t_tol: t is accumulated
    K_out = rec.scan()[0].last + 1
    y_read = np.full((K_out, 2), np.nan)
    m = min(K_out, rd.shape[1])
    y_read[:m] = rd[:2, :m].T
    return result(rec, SampledResult, u_cmd=smp_all[ssim.samples.slice("u_cmd"), :K_out].T, y_read=y_read,
                  xc=full_all[A.slice("s"), :K_out][ssim.ctrl_slice].T, hardware=hw.to_dict())


def _segments(ssim: SampledSimulator, ls, hw: Hardware, schedule) -> list:
    """[(first chunk, controller data c, reset?, LoopSetup, discrete data d)] of the schedule, the first at chunk 0
    (a switch to another design changes the observer's linearisation, so d too)."""
    chunk = ssim.samples_per_chunk * hw.h
    segs = [(0, ls.c, False, ls, discrete_data(ls, hw.rate, hw.discretisation))]
    for sw in sorted(schedule, key=lambda s: s.t):
        k = sw.t / chunk
        if not (sw.t > 0) or abs(k - round(k)) > 1e-9:
            raise ParameterError(f"switch time {sw.t:g} s must be a positive multiple of {chunk:g} s (the sampled "
                                 f"loop's compiled chunk of {ssim.samples_per_chunk} samples)")
        if sw.ls.controller is not ls.controller or sw.ls.n != ls.n:
            raise ParameterError("a schedule switches gains of one controller type on one plant")
        segs.append((round(k), sw.ls.c, sw.reset_integrator, sw.ls, discrete_data(sw.ls, hw.rate, hw.discretisation)))
    return segs


def _signal_samples(sig, h: float, count: int) -> np.ndarray:
    """(6, count): for sample j (t_j = j h [s]) a signal's value and two derivatives (the heave: z0 [m], z0dot
    [m/s], z0ddot [m/s^2]; the gusts: g [m/s], g', g'') at t_j and at t_j + h; zeros for a still one. Beyond the
    signal's own nodes (a record's end, past the run's T) it is held."""
    out = np.zeros((6, count))
    if sig is None or sig.is_still:
        return out
    T = count * h
    if hasattr(sig, "duration"):  # a record: it must last the run (checked there); held past it
        T = min(T, sig.duration)
    _, dt, nodes = sig.nodes(T, dt=h)
    if abs(dt - h) > 1e-12 * h:
        raise ParameterError(f"the signal's nodes are {dt:g} s apart, not the sample's {h:g} s")
    if nodes.shape[0] < count + 1:
        nodes = np.vstack([nodes, np.repeat(nodes[-1:], count + 1 - nodes.shape[0], axis=0)])
    out[:3] = nodes[:count].T
    out[3:] = nodes[1:count + 1].T
    return out


def simulate_sampled(params, n: int = 1, controller="lqi-hgo", w0=(0.0, 0.0, 0.0, 0.0), *, hardware=None,
                     T: float | None = None, schedule=None, sea=None, on_slack: str = "stop",
                     stop_on_failure: bool = False, plant_step: float = PLANT_STEP_MAX, **setup_kw) -> SampledResult:
    """One sampled-data closed-loop run: the nominal n = 1 design of `params` (tuvgen.loop.setup.setup with the
    options setup_kw: plant, depth, profile, u_limit [rad], eps, initial, cable, design and the weights) as a
    controller at the hardware's rate on an order-n plant, from w0 (4,) [rad, rad/s] to T [s].

    hardware: a Hardware (tuvgen.hardware.spec.hardware(...) builds one from a file and options; its seed is the
    noise's), a hardware file's path, or None (50 Hz, ideal sensors and wings); schedule: None or a
    tuvgen.config.Schedule (gain switches and LQI reference changes, tuvgen.loop.setup.build_schedule); sea: None
    or a tuvgen.sea.SeaState (its current in the plant's water, its heave and gusts realised from its seed, as
    run_sampled takes them); plant_step [s] the plant's largest RK4 step between samples. A run of a setup made
    otherwise (an LQI reference step at t = 0: tuvgen.loop.setup.with_reference) is run_sampled's.
    Raises ParameterError for a rate at which the sampled loop is unstable (naming the smallest stable one);
    returns a SampledResult (a SimResult: .status, .to_dict(), plot_run, write_csv work)."""
    from tuvgen.config import Schedule
    from tuvgen.loop.setup import build_schedule, setup
    hw = make_hardware(hardware) if not isinstance(hardware, Hardware) else hardware
    check_output_feedback(controller)
    schedule = Schedule() if schedule is None else schedule
    if not isinstance(schedule, Schedule):
        raise ParameterError(f"schedule must be a tuvgen.config.Schedule, got {type(schedule).__name__}",
                             field="schedule")
    heave = gusts = None
    if sea is not None:
        heave, gusts = sea.heave(), sea.gust()
        if sea.current.c0 or sea.current.c1:
            setup_kw["plant"] = (setup_kw.get("plant") or params).perturbed(current=sea.current)
    ls = setup(params, n, controller, **setup_kw)
    bank = {k: v for k, v in setup_kw.items() if k not in ("plant", "depth", "initial", "cable", "design")}
    sched = build_schedule(ls, schedule.switches, schedule.references, design=setup_kw.get("design"), **bank)
    for seg_ls in [ls] + [sw.ls for sw in sched]:
        check_rate(seg_ls, hw)  # before the compile
    if T is None and sched:
        T = max(sw.t for sw in sched) + sched[-1].ls.T_default
    ssim = simulator_for(ls, hw, plant_step)
    return run_sampled(ssim, ls, hw, np.asarray(w0, float), T, on_slack=on_slack, stop_on_failure=stop_on_failure,
                       check=False, schedule=sched, heave=heave, gusts=gusts)


__all__ = [
    "HARDWARE_DATA",
    "SampledResult",
    "SampledSimulator",
    "hardware_vector",
    "initial_loop_state",
    "plant_substeps",
    "run_sampled",
    "sampled_simulator",
    "simulate_sampled",
    "simulator_for",
]
