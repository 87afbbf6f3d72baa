"""The compiled sampled-data loop (SampledSimulator): one controller sample of sensors, controller step and plant
sub-steps as CasADi functions, grouped into chunks compiled to C (tuvgen.hardware.sampled runs it).

One sample k, from t_k to t_{k+1} = t_k + h (h = 1/f_c), compiled to C with no Python inside:

  1. the sensors read the plant: y_read = quantise(y(x) + bias + noise_k) (tuvgen.hardware.sensors); with a
     delay of D samples the controller gets the reading of D samples ago (a shift register in the state);
  2. the controller's step (tuvgen.hardware.discrete.controller_step) gives the command u_k from its state
     and advances that state with the reading and the reference r(t_k);
  3. the plant (and the wing servos, tuvgen.hardware.servo, as extra continuous states) is integrated
     over the sample by M RK4 sub-steps of h/M <= 1 ms with u_k held (zero-order hold); the running
     extremes (attitude, flow, link tensions) are taken at every sub-step, as in tuvgen.loop.engine.

The loop state s = (x plant (2n+2), wing angles (2, with servos), controller state (observer, then integrator),
the delay line (2 D)).
"""
from __future__ import annotations

import math
from functools import lru_cache

import casadi as ca
import numpy as np

from tuvgen.hardware.discrete import check_output_feedback, controller_step, resolve
from tuvgen.hardware.sensors import SENSOR, reading
from tuvgen.hardware.servo import NO_RATE_LIMIT, SERVO, servo_rate
from tuvgen.hardware.spec import PLANT_STEP_MAX, Hardware, parse_discretisation
from tuvgen.loop.cfunc import CFunction
from tuvgen.loop.closedloop import plant_params_at
from tuvgen.loop.controllers.registry import reference
from tuvgen.loop.vectors import CONTROLLER_DATA, ENVIRONMENT, Layout, accumulator
from tuvgen.model.loader import DEFAULT_CABLE, derive_on_first_use, load_model, parse_cable
from tuvgen.model.options import option_tag
from tuvgen.model.recipes import compile_recipe, package_text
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
        self.plant_acc = accumulator(self.nx + self.nsv)
        self.backend, self._built = "vm", False
        if compiled:
            try:
                self._compile()
                self.backend = "c"
            except (OSError, RuntimeError) as exc:
                import warnings
                warnings.warn(f"{exc}; simulating in the CasADi virtual machine (much slower)", stacklevel=2)
        if self.backend == "vm" and not self._built:
            self._build()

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

    def _plant(self) -> dict:
        return load_model(self.n, backend="vm", cable=self.cable, generate=derive_on_first_use(self.cable)).f

    def _build(self):
        n, nx, nsv = self.n, self.nx, self.nsv
        plant = self._plant()
        self._built = True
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
        """The chunk, outputs, sensor and plant sample compiled in one library, found by its recipe when compiled
        before (tuvgen.model.recipes; the pieces are not built then): the controller's step and the plant's
        functions serialised, the structure, every tuvgen module's source (the pieces come from many)."""
        names = [f"hw_chunk_{self.tag}_K{self.samples_per_chunk}", f"hw_out_{self.tag}", f"hw_sensor_{self.tag}",
                 f"hw_plant_{self.tag}"]
        model = self._plant()
        parts = (self.step.serialize(), *(model[k].serialize() for k in ("ode", "output", "tension", "flow")),
                 repr((self.n, self.cable, self.discretisation.text, self.servo, self.delay, self.M,
                       self.samples_per_chunk)), package_text())

        def make():
            self._build()
            return [self.chunk_fn, self.outputs_fn, self.sensor, self.plant_sample]
        lib, fns = compile_recipe(names[0], parts, make, "-O2" if self.n <= 3 else "-O1")
        chunk, out, sensor, plant = (CFunction(lib, nm, f) for nm, f in zip(names, fns or [None] * 4))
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


__all__ = ["HARDWARE_DATA", "SIGNAL_ROWS", "SampledSimulator", "chunk_samples", "hardware_vector", "hermite5",
           "plant_substeps", "sample_fields", "sampled_simulator", "simulator_for"]
