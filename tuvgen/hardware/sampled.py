"""The sampled-data closed loop: the controller runs at f_c, the plant stays continuous between samples.

One sample k, from t_k to t_{k+1} = t_k + h (h = 1/f_c), compiled to C with no Python inside:

  1. the sensors read the plant: y_read = quantise(y(x) + bias + noise_k) (tuvgen.hardware.sensors); with a
     delay of D samples the controller gets the reading of D samples ago (a shift register in the state);
  2. the controller's step (tuvgen.hardware.discrete.controller_step) gives the command u_k from its state
     and advances that state with the reading and the reference r(t_k);
  3. the plant (and the wing servos, tuvgen.hardware.servo, as extra continuous states) is integrated
     over the sample by M RK4 sub-steps of h/M <= 1 ms with u_k held (zero-order hold); the running
     extremes (attitude, flow, link tensions) are taken at every sub-step, as in tuvgen.loop.engine.

Samples are grouped into compiled chunks (a CasADi mapaccum of the sample, in turn a mapaccum of the
plant's sub-step), generated as C, compiled once into the cache and called through ctypes (the path
tuvgen.loop.engine takes); Python only loops over chunks of about 1 s, feeding each its slab of noise
(numpy, seeded). The loop state s = (x plant (2n+2), wing angles (2, with servos), controller state
(observer, then integrator), the delay line (2 D)); the run ends in a tuvgen.loop.result.SimResult with
the loop's status taxonomy (SampledResult: plus the commands and the readings).

The plant's sub-step of at most 1 ms is checked against 0.25 ms in tests/test_hardware.py.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import lru_cache

import casadi as ca
import numpy as np

from tuvgen import defaults
from tuvgen.errors import ParameterError
from tuvgen.hardware.discrete import check_output_feedback, check_rate, controller_step, discrete_data, resolve
from tuvgen.hardware.sensors import SENSOR, NoiseStream, reading
from tuvgen.hardware.servo import NO_RATE_LIMIT, SERVO, servo_rate
from tuvgen.hardware.spec import PLANT_STEP_MAX, Hardware, parse_discretisation
from tuvgen.hardware.spec import hardware as make_hardware
from tuvgen.loop.cfunc import CFunction
from tuvgen.loop.closedloop import plant_params_at
from tuvgen.loop.controllers.registry import reference
from tuvgen.loop.result import SimResult
from tuvgen.loop.vectors import CONTROLLER_DATA, ENVIRONMENT, Layout, accumulator
from tuvgen.model.loader import DEFAULT_CABLE, compile_functions, derive_on_first_use, load_model, parse_cable
from tuvgen.model.options import option_tag
from tuvgen.model.state import attitude_index, state_size


def hermite5(y, s, h):
    """(z, dz/dt, d2z/dt2) at s = (t - t_a) / h in [0, 1] of the quintic Hermite interpolant of
    y = (z, z', z'') at t_a and at t_a + h (h [s]): the interpolant of the adaptive engine's signal
    (tuvgen/loop/native/adaptive.c, signal_at), here over one controller sample. Its error on a harmonic of
    frequency w is about (w h)^6 / 46080 of its amplitude: below 1e-4 for w h < 1.3 (e.g. a 4 s wave at 5 Hz)."""
    s2, s3 = s * s, s * s * s
    s4, s5 = s3 * s, s3 * s2
    H = [1 - 10 * s3 + 15 * s4 - 6 * s5, s - 6 * s3 + 8 * s4 - 3 * s5, 0.5 * s2 - 1.5 * s3 + 1.5 * s4 - 0.5 * s5,
         10 * s3 - 15 * s4 + 6 * s5, -4 * s3 + 7 * s4 - 3 * s5, 0.5 * s3 - s4 + 0.5 * s5]
    D = [-30 * s2 + 60 * s3 - 30 * s4, 1 - 18 * s2 + 32 * s3 - 15 * s4, s - 4.5 * s2 + 6 * s3 - 2.5 * s4,
         30 * s2 - 60 * s3 + 30 * s4, -12 * s2 + 28 * s3 - 15 * s4, 1.5 * s2 - 4 * s3 + 2.5 * s4]
    E = [-60 * s + 180 * s2 - 120 * s3, -36 * s + 96 * s2 - 60 * s3, 1 - 9 * s + 18 * s2 - 10 * s3,
         60 * s - 180 * s2 + 120 * s3, -24 * s + 84 * s2 - 60 * s3, 3 * s - 12 * s2 + 10 * s3]
    w = [y[0], h * y[1], h * h * y[2], y[3], h * y[4], h * h * y[5]]
    dot = lambda B: sum(b * v for b, v in zip(B, w))
    return dot(H), dot(D) / h, dot(E) / (h * h)


SIGNAL_ROWS = 12  # per sample: heave (z0, z0dot, z0ddot) at its start and end, then the gust (g, g', g'') likewise

HARDWARE_DATA = Layout("hardware data", SENSOR.fields + SERVO.fields)
"""hw, the hardware's numbers in the compiled loop: bias, quantum (sensors), tau, rate_limit, limit (servos)."""


def hardware_vector(hw: Hardware, u_limit: float) -> np.ndarray:
    """hw (HARDWARE_DATA) of a Hardware; the servo limit defaults to the controller's u_limit [rad]."""
    s = hw.servo
    return HARDWARE_DATA.pack(bias=hw.bias, quantum=hw.quantum, tau=s.tau if s else 1.0,
                              rate_limit=min(s.rate_limit, NO_RATE_LIMIT) if s else NO_RATE_LIMIT,
                              limit=(s.limit if s and s.limit is not None else u_limit))


def sample_fields(n: int) -> list:
    """What the compiled chunk stores at every sample: the fields of tuvgen.loop.vectors.sample_layout(n)
    (u = the wing angles the plant feels [rad], y the true output [m, rad], attitude, min v_x, x_hat,
    tensions) and u_cmd, the controller's command at that state [rad]."""
    return [("u", (2,)), ("y", (2,)), ("attitude", ()), ("min_vx", ()), ("x_hat", (4,)), ("tension", (n,)),
            ("u_cmd", (2,))]


def plant_substeps(rate: float, plant_step: float = PLANT_STEP_MAX) -> int:
    """M, the RK4 sub-steps of the plant per sample: the fewest with h / M <= plant_step [s]."""
    return max(1, math.ceil((1.0 / rate) / plant_step - 1e-9))


class SampledSimulator:
    """The compiled sampled-data loop of (plant order n, controller, observer discretisation, servos or not,
    measurement delay [samples], M plant sub-steps per sample, cable). Build once, run many (any rate
    with the same M, any noise, bias, quantisation, servo constants: those are run-time data).

    The pieces are CasADi functions the export's verification calls one by one: sensor, plant_sample
    (M sub-steps with the command held), step (the controller) and outputs."""

    def __init__(self, n: int, controller, *, discretisation="zoh", servo: bool = False, delay: int = 0,
                 substeps: int = 20, samples_per_chunk: int = 50, cable: str = DEFAULT_CABLE,
                 compiled: bool = True):
        self.controller = check_output_feedback(controller)
        self.n, self.cable = int(n), parse_cable(cable)
        self.discretisation = parse_discretisation(discretisation)
        self.servo, self.delay, self.M = bool(servo), int(delay), int(substeps)
        self.samples_per_chunk = int(samples_per_chunk)
        self.nx = state_size(self.n)
        self.nsv = 2 if self.servo else 0
        self.nc = self.controller.extra_states
        self.nb = 2 * self.delay
        self.ns = self.nx + self.nsv + self.nc + self.nb
        self.acc = accumulator(self.ns)
        self.samples = Layout("sampled sample", sample_fields(self.n))
        self.step = controller_step(self.controller, self.discretisation)
        self._build()
        self.backend = "vm"
        if compiled:
            try:
                self._compile()
                self.backend = "c"
            except (OSError, RuntimeError) as exc:
                import warnings
                warnings.warn(f"{exc}; simulating in the CasADi virtual machine (much slower)", stacklevel=2)

    # ---- slices of the loop state
    @property
    def plant_slice(self) -> slice:
        """(x, wing angles) within s."""
        return slice(0, self.nx + self.nsv)

    @property
    def ctrl_slice(self) -> slice:
        return slice(self.nx + self.nsv, self.nx + self.nsv + self.nc)

    @property
    def buffer_slice(self) -> slice:
        return slice(self.nx + self.nsv + self.nc, self.ns)

    @property
    def tag(self) -> str:
        c = option_tag(self.cable)
        return (f"n{self.n}_{self.controller.name.replace('-', '_')}_{self.discretisation.text.replace(':', '')}"
                f"_sv{int(self.servo)}_d{self.delay}_M{self.M}{c}")

    def _build(self):
        n, nx, nsv = self.n, self.nx, self.nsv
        plant = load_model(n, backend="vm", cable=self.cable, generate=derive_on_first_use(self.cable)).f
        npp = plant["ode"].size1_in(2)
        pp = ca.SX.sym("pp", npp)
        e, E = ENVIRONMENT.sym("e")
        hwv, H = HARDWARE_DATA.sym("hw")

        def pp_at(t, z=None, g=None):
            """The plant's parameters at t (the continuous loop's, closedloop.plant_params_at): e's heave and
            gust are those the sample writes at its instants; within it, the quintic's (env)."""
            return plant_params_at(pp, t, E, z, g)

        def applied(p, u_cmd):
            """The wing angles the plant feels: the servos' (clipped to their limit) or the held command."""
            if not self.servo:
                return u_cmd
            return ca.fmin(ca.fmax(p[nx:nx + 2], -H["limit"]), H["limit"])

        # -- sensors: what the controller reads at this sample, and the delay line's next content
        s = ca.SX.sym("s", self.ns)
        t = ca.SX.sym("t")
        noise = ca.SX.sym("noise", 2)
        x = s[:nx]
        y = plant["output"](x, pp_at(t))
        y_read = reading(y, noise, H)
        buf = s[self.buffer_slice]
        y_used = buf[:2] if self.nb else y_read
        buf_next = ca.vertcat(buf[2:], y_read) if self.nb else ca.SX(0, 1)
        self.sensor = ca.Function(f"hw_sensor_{self.tag}", [s, t, noise, pp, e, hwv], [y_used, buf_next, y_read],
                                  ["s", "t", "noise", "pp", "e", "hw"], ["y_used", "buf_next", "y_read"])

        # -- the plant (and servos) over one sub-step of RK4 with the command held, carrying t and the extremes
        pl = accumulator(nx + nsv)
        pacc, P = pl.sym("pacc")
        u_cmd = ca.SX.sym("u_cmd", 2)
        hp = ca.SX.sym("hp")
        # the environment over the sample: the heave (z0, z0dot, z0ddot) at its start and its end, then the gust
        # (g, g', g'') at its start and its end
        hv = ca.SX.sym("signal", SIGNAL_ROWS)
        tk, hk = ca.SX.sym("tk"), ca.SX.sym("hk")  # the sample's start [s] and length [s]

        def env(tt):
            """(z0, z0dot, z0ddot) and g at tt within the sample: the quintic Hermite of its end values."""
            s_ = (tt - tk) / hk
            return hermite5(hv[:6], s_, hk), hermite5(hv[6:], s_, hk)[0]

        def rhs(p, tt):
            ua = applied(p, u_cmd)
            xdot = plant["ode"](p[:nx], ua, pp_at(tt, *env(tt)))
            return ca.vertcat(xdot, servo_rate(p[nx:nx + 2], u_cmd, H)) if self.servo else xdot

        p0, t0 = P["s"], P["t"]
        k1 = rhs(p0, t0)
        k2 = rhs(p0 + hp / 2 * k1, t0 + hp / 2)
        k3 = rhs(p0 + hp / 2 * k2, t0 + hp / 2)
        k4 = rhs(p0 + hp * k3, t0 + hp)
        p1 = p0 + hp / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        # tensions at the sub-step's start (the first stage's accelerations), attitude and flow at its end
        ten = plant["tension"](p0[:nx], applied(p0, u_cmd), pp_at(t0, *env(t0)))[0]
        vx = ca.mmin(plant["flow"](p1[:nx], pp_at(t0 + hp, *env(t0 + hp))))
        nxt = ca.vertcat(p1, t0 + hp, ca.fmax(P["peak_attitude"], ca.fabs(p1[attitude_index(n)])),
                         ca.fmin(P["min_vx"], vx), ca.fmin(P["min_tension"], ca.mmin(ten)),
                         ca.fmax(P["max_tension"], ca.mmax(ten)), ca.fmax(P["max_tow_tension"], ten[0]))
        sub = ca.Function("hw_substep", [pacc, u_cmd, pp, e, hwv, hp, hv, tk, hk], [ca.cse(nxt)])
        m_args = [ca.MX.sym(sub.name_in(i), sub.size1_in(i)) for i in range(8)]
        m_args[5] = ca.MX.sym("h")
        pacc_M = sub.mapaccum("hw_substeps", self.M)(*m_args[:5], m_args[5] / self.M, m_args[6], m_args[7],
                                                       m_args[5])[:, -1]
        self.plant_sample = ca.Function(f"hw_plant_{self.tag}", m_args, [pacc_M],
                                        ["pacc", "u_cmd", "pp", "e", "hw", "h", "signal", "tk"], ["pacc_next"])
        self.plant_acc = pl

        # -- what is stored at a sample: the sample fields at a loop state
        pc = ca.SX.sym("pc", npp)
        c = ca.SX.sym("c", CONTROLLER_DATA.size)
        d = ca.SX.sym("d", self.step.size1_in(5))
        xc = s[self.ctrl_slice]
        # u, x_hat from xc and the reference at t (the LQ / LQI command reads xc alone; feedback linearisation's
        # reads the reference too, so the stored command must see it)
        _, u_c, x_hat = self.step(xc, ca.SX.zeros(2), reference(CONTROLLER_DATA.unpack(c), t), c, pc, d)
        ua = applied(s[:nx + nsv], u_c)
        pt = pp_at(t)
        out = ca.vertcat(ua, y, x[attitude_index(n)], ca.mmin(plant["flow"](x, pt)), x_hat,
                         plant["tension"](x, ua, pt)[0], u_c)
        self.outputs_fn = ca.Function(f"hw_out_{self.tag}", [s, t, pp, pc, c, e, hwv, d], [out],
                                      ["s", "t", "pp", "pc", "c", "e", "hw", "d"], ["sample"])

        # -- one sample, then a chunk of samples (MX: the pieces above are called, not copied)
        acc_l = self.acc
        names = ["acc", "noise", "signal", "pp", "pc", "c", "e", "hw", "d"]
        sizes = [acc_l.size, 2, SIGNAL_ROWS, npp, npp, CONTROLLER_DATA.size, ENVIRONMENT.size, HARDWARE_DATA.size,
                 self.step.size1_in(5)]
        A = [ca.MX.sym(nm, sz) for nm, sz in zip(names, sizes)]
        acc_s, noise_s, hv_s, pp_s, pc_s, c_s, e_s, hw_s, d_s = A
        ss, ts = acc_s[acc_l.slice("s")], acc_s[acc_l.slice("t").start]
        zi, gi = ENVIRONMENT.slice("z0").start, ENVIRONMENT.slice("gust").start
        assert gi == zi + 3  # e's signal slots: z0, z0dot, z0ddot, gust, gust_dot, gust_ddot
        e_at = lambda z, g: ca.vertcat(e_s[:zi], z, g, e_s[gi + 3:])  # e holding heave and gust at one instant
        y_u, b_n, _ = self.sensor(ss, ts, noise_s, pp_s, e_at(hv_s[0:3], hv_s[6:9]), hw_s)
        r_t = reference(CONTROLLER_DATA.unpack(c_s), ts)
        xc_n, u_k, _ = self.step(ss[self.ctrl_slice], y_u, r_t, c_s, pc_s, d_s)
        ext = ca.vertcat(*[acc_s[acc_l.slice(k)] for k in ("t", "peak_attitude", "min_vx", "min_tension",
                                                            "max_tension", "max_tow_tension")])
        pa = self.plant_sample(ca.vertcat(ss[self.plant_slice], ext), u_k, pp_s, e_s, hw_s,
                               d_s[0], hv_s, ts)  # d[0] = h (discrete_layout)
        s_n = ca.vertcat(pa[:nx + nsv], xc_n, b_n)
        acc_n = ca.vertcat(s_n, pa[nx + nsv:])
        smp = self.outputs_fn(s_n, acc_n[acc_l.slice("t").start], pp_s, pc_s, c_s, e_at(hv_s[3:6], hv_s[9:12]), hw_s,
                              d_s)
        macro = ca.Function("hw_sample", A, [acc_n, smp, ca.vertcat(y_u, u_k)])
        chunk = macro.mapaccum("hw_chunk", self.samples_per_chunk)
        # the noise and the environment's signal are the mapped inputs: one column per sample of the chunk
        K = self.samples_per_chunk
        B = [A[0], ca.MX.sym("noise", 2, K), ca.MX.sym("signal", SIGNAL_ROWS, K), *A[3:]]
        self.chunk_fn = ca.Function(f"hw_chunk_{self.tag}_K{self.samples_per_chunk}", B, chunk(*B), names,
                                    ["traj", "samples", "read"])
        self.chunk = lambda *a: [np.array(o) for o in self.chunk_fn(*a)]
        self._out = self.outputs_fn
        self.sensor_call, self.plant_call = self.sensor, self.plant_sample

    def _compile(self):
        fns = [self.chunk_fn, self.outputs_fn, self.sensor, self.plant_sample]
        lib = compile_functions(self.chunk_fn.name(), fns, "-O2" if self.n <= 3 else "-O1")
        chunk, out, sensor, plant = (CFunction(lib, f.name(), f) for f in fns)
        self.chunk = chunk
        self._out = out
        self.sensor_call, self.plant_call = sensor, plant

    def outputs(self, s, t, pp, pc, c, e, hw, d) -> np.ndarray:
        """The stored sample (self.samples) at one loop state."""
        return np.array(self._out(s, t, pp, pc, c, e, hw, d)[0]).ravel()

    def steps_text(self, hw: Hardware) -> str:
        return (f"sampled at {hw.rate:g} Hz ({hw.discretisation.text} observer, zero-order hold), plant RK4 "
                f"h = {hw.h / self.M * 1e3:.4g} ms between samples")


@lru_cache(maxsize=16)
def sampled_simulator(n: int, controller: str, discretisation: str, servo: bool, delay: int, substeps: int,
                      cable: str = DEFAULT_CABLE, samples_per_chunk: int = 50) -> SampledSimulator:
    """A cached SampledSimulator (compiled once per process and per structure)."""
    return SampledSimulator(n, controller, discretisation=discretisation, servo=servo, delay=delay,
                            substeps=substeps, cable=cable, samples_per_chunk=samples_per_chunk)


def chunk_samples(rate: float) -> int:
    """Samples per compiled chunk: 1 s at an integer rate [Hz] (the engine's grid for schedules), else 50."""
    return round(rate) if abs(rate - round(rate)) < 1e-9 and 1 <= rate <= 10_000 else 50


def simulator_for(ls, hw: Hardware, plant_step: float = PLANT_STEP_MAX) -> SampledSimulator:
    """The (cached) SampledSimulator a run of setup `ls` on hardware `hw` needs."""
    hw = resolve(hw, ls.controller)
    return sampled_simulator(ls.n, ls.controller.name, hw.discretisation.text, hw.servo is not None, hw.delay,
                             plant_substeps(hw.rate, plant_step), ls.cable, chunk_samples(hw.rate))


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


def run_sampled(ssim: SampledSimulator, ls, hw: Hardware, w0, T: float | None = None, *,
                tol: float = defaults.CONVERGENCE_TOL, seed: int | None = None, x_plant=None,
                on_slack: str = "stop", stop_on_failure: bool = False, check: bool = True,
                noise: np.ndarray | None = None, schedule=(), heave=None, gusts=None) -> SampledResult:
    """One sampled-data run of setup `ls` on hardware `hw` from w0 (4,) [rad, rad/s] to T [s] (default
    ls.T_default), on the SampledSimulator `ssim` (simulator_for(ls, hw)). seed: of the noise (default
    hw.seed); noise: the per-sample noise (2, K) [m, rad] itself instead (tests). check: refuse a rate at
    which the sampled loop is unstable (tuvgen.hardware.discrete.check_rate), for every design of the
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
        raise ParameterError(f"--on-slack must be one of {', '.join(ON_SLACK)}, got {on_slack!r}")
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
        raise ParameterError("the sampled loop (--hardware) does not take the waves' water motion yet: drop "
                             "--wave-kinematics, or simulate the continuous loop")
    if getattr(heave, "surge", None) is not None and not heave.surge.is_still:
        raise ParameterError("the sampled loop (--hardware) does not take the ship's surge yet: drop [ship] surge_rao "
                             "or run the continuous loop")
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
    stream = NoiseStream(hw.sigma, hw.seed if seed is None else seed)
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
        nz = stream.take(K) if noise is None else _slab(noise, k * K, K)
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
                                                         "status": "fixed step"}, seg_data, T, tol,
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


def _slab(noise, start, k):
    """Columns start .. start + k of the given noise (2, K) [m, rad], zero-padded past its end."""
    out = np.zeros((2, k))
    part = np.asarray(noise, float)[:, start:start + k]
    out[:, :part.shape[1]] = part
    return out


def simulate_sampled(params, n: int = 1, controller="lqi-hgo", w0=(0.0, 0.0, 0.0, 0.0), *, hardware=None,
                     T: float | None = None, seed: int | None = None, plant=None, depth=None, profile=None,
                     u_limit: float = defaults.WING_LIMIT, eps: float = defaults.HGO_EPS, initial: str = "equilibrium",
                     cable: str | None = None, on_slack: str = "stop", stop_on_failure: bool = False,
                     plant_step: float = PLANT_STEP_MAX, reference_depth: float | None = None,
                     switches=(), references=(), heave=None, gusts=None, **weights) -> SampledResult:
    """One sampled-data closed-loop run: the nominal n = 1 design of `params` (tuvgen.loop.setup.setup
    with plant, depth, profile, u_limit [rad], eps, initial, cable and the weights) as a controller at
    the hardware's rate on an order-n plant, from w0 (4,) [rad, rad/s] to T [s].

    hardware: a Hardware (tuvgen.hardware.spec.hardware(...) builds one from a file and options), a
    hardware file's path, or None (50 Hz, ideal sensors and wings); seed overrides its noise seed;
    plant_step [s] the plant's largest RK4 step between samples; reference_depth [m]: an LQI reference step
    at t = 0; switches [(t [s], depth [m], reset)] and references [(t [s], depth [m], ramp [s])] as
    tuvgen.loop.setup.build_schedule; heave, gusts: the tow point's motion and the current's (run_sampled).
    Raises ParameterError for a rate at which the sampled loop is unstable
    (naming the smallest stable one); returns a SampledResult (a SimResult: .status, .to_dict(), plot_run,
    write_csv work)."""
    from tuvgen.loop.setup import build_schedule, setup, with_reference
    hw = make_hardware(hardware) if not isinstance(hardware, Hardware) else hardware
    check_output_feedback(controller)
    ls = setup(params, n, controller, plant=plant, depth=depth, profile=profile, u_limit=u_limit, eps=eps,
               initial=initial, cable=cable, **weights)
    if reference_depth is not None:
        ls = with_reference(ls, reference_depth)
    schedule = build_schedule(ls, switches, references, profile=profile, u_limit=u_limit, eps=eps, **weights)
    for seg_ls in [ls] + [sw.ls for sw in schedule]:
        check_rate(seg_ls, hw)  # before the compile
    if T is None and schedule:
        T = max(sw.t for sw in schedule) + schedule[-1].ls.T_default
    ssim = simulator_for(ls, hw, plant_step)
    return run_sampled(ssim, ls, hw, np.asarray(w0, float), T, seed=seed, on_slack=on_slack,
                       stop_on_failure=stop_on_failure, check=False, schedule=schedule, heave=heave, gusts=gusts)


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
