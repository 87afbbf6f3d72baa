"""Nonlinear model-predictive control on the generated model (beyond the dissertation; issue 23, item 3).

The optimal control problem solved at every sample t_k = k h of the controller (h = 1 / rate):

    min  sum_{j<N} h [dz_j' Q_I dz_j + du_j' R_I du_j] + dz_N' P dz_N + sum_j (w1 s_j + w2 s_j^2)
    s.t. z_0 = (x_hat_k, w_e,k)                      the estimate (nmpc-kalman: the NMPC's own extended Kalman
                                                      filter, tuvgen.control.nmpc_estimator) and the law's
                                                      conditional integral of r - y
         z_{j+1} = F(z_j, u_j, r_j)                  multiple shooting: RK4 (SUBSTEPS sub-steps of h / SUBSTEPS)
                                                      of x' = ode(x, u, p) (the generated n = 1 model) and
                                                      w_e' = phi(r_j - output(x)), phi(e) = e exp(-(e/c)^2/2)
         |u_j| <= u_limit                             wing-angle limit [rad]
         |u_j - u_{j-1}| <= h wing_rate, u_{-1} = u_{k-1}   wing-rate limit [rad/s] (from the command held now;
                                                      none by default: the ideal wings have none; the loop
                                                      takes a servo's, tuvgen.hardware.nmpc_loop)
         |attitude(x_j)| <= attitude_max + s_j        soft, j = 1..N  [rad]
         T(x_j, u_{j-1}) >= tension_min - s_j         soft, j = 1..N: the cable's tension [N] (wings held to t_j)
         s_j >= 0

with dz = (x - x_ref(r_j), w_e), du = u - u_ref(r_j), Q_I, R_I the LQI design's weights with the integral's
scaled by integral_weight (default 1: the LQI's own), phi the integrand: the plain integral by default, or a
conditional integration (slope 1 at e = 0, so the linearisation is the LQI's; about 0 for |e| >> c,
c = integral_window), (x_ref, u_ref)(d) the n = 1 model's equilibrium at
depth d (a table over depth, interpolated linearly), r_j = r(t_k + j h) the reference's depth (its preview),
and P the Riccati solution of the discrete LQI problem of the same horizon
step (the exact zero-order-hold discretisation of the LQI's augmented linearisation, stage cost h (Q_I, R_I)):
at the design point, with no constraint active, the problem's linearisation is the discrete LQI problem of
infinite horizon, so the law approaches -K_d z there for every N (and, without the terminal cost, as N grows;
tests/test_nmpc.py). The integral w_e makes it offset-free against a plant the model does not match (an
order-n cable, other coefficients), as the LQI's does.

Solvers: "sqp" the real-time scheme, CasADi's sqpmethod with an active-set QP solver (QP_SOLVERS: DAQP by
default; CasADi's qrqp fails on this problem away from the equilibrium), sqp_iter
iteration(s) per sample (real-time iteration: one), warm-started with the previous solution shifted by one
interval (primal and multipliers); the Gauss-Newton Hessian (the cost's: constant and positive definite).
"ipopt" the reference: the same problem solved to convergence by IPOPT (slow; for checks).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import casadi as ca
import numpy as np

from tuvgen.control.nmpc_design import (
    discrete_lqi,
    discrete_lqi_eigs,
    equilibrium_table,
    scaled_weights,
    servo_augmented,
)
from tuvgen.errors import ParameterError
from tuvgen.model.state import attitude_index

__all__ = ["NMPC", "NMPCOptions", "Solution", "discrete_lqi", "discrete_lqi_eigs", "equilibrium_table",
           "scaled_weights"]

SOLVERS = {"sqp": "sqpmethod + the QP solver qp (daqp), warm-started sqp_iter iterations per sample (real-time)",
           "ipopt": "IPOPT to convergence (the reference; not real-time)"}
QP_SOLVERS = {"daqp": "DAQP, a dual active-set solver (strictly convex QPs: the Gauss-Newton Hessian is); CasADi "
                       "generates its calls and links its bundled static library",
              "qrqp": "CasADi's own active-set solver: self-contained C, but on this problem it returns steps that "
                      "leave their bounds away from the equilibrium (a 5 m step: negative slacks, 'Search_Direction_"
                      "Becomes_Too_Small' at a cost of -821 where IPOPT's optimum is +84.9)"}
TERMINALS = {"riccati": "the discrete LQI Riccati solution P", "none": "only the stage cost h Q_I on z_N (positive definite, as DAQP needs): convergence in N (tests)"}


@dataclass(frozen=True)
class NMPCOptions:
    """The NMPC's structure and limits (SI, radians).

    rate [Hz] the controller's sample rate (the horizon's interval is its period h); N intervals;
    substeps RK4 sub-steps per interval; wing_rate [rad/s] the wing-rate limit (inf: none, the default: the
    ideal wings have none, and a limit the actuator does not have costs the loop its region of attraction:
    60 deg/s, with the Kalman filter's initial transient, diverges from w0 = (0.5, 0.5, 0, 0) deg at 10, 20
    and 30 Hz, as does the linear loop -K_d z with the same clip; tuvgen.hardware.nmpc_loop.nmpc_options
    takes a servo's rate limit); attitude_max [rad] the soft
    attitude limit; tension_ratio the soft minimum cable tension as a fraction of the design equilibrium's;
    terminal one of TERMINALS; solver one of SOLVERS; sqp_iter SQP iterations per sample; first_iter those of
    the first (cold) solve; slack (w1, w2) the soft constraints' L1 and L2 weights; qp one of QP_SOLVERS;
    integral_weight the factor on the LQI's weight of the integral w_e (Q_I's last 2 x 2 block);
    integral_window (2,) [m, rad] the conditional integration's widths c: w_e' = e exp(-(e / c)^2 / 2) of the
    error e = (r - depth, -attitude) (inf: the plain integral); est_* the
    extended Kalman filter's (nmpc-kalman; tuvgen.control.nmpc_estimator): est_sigma_y (2,) [m, rad] the readings'
    noise it assumes (10 x the sensor file's 0.05 m, 0.2 deg: with those the wings moved at 104 deg/s RMS in that
    noise, with these 24 deg/s, the depth RMS 1.7 and 1.6 cm, and all 16 id_max patterns at 0.5 deg still hold), est_q (2,) [rad/s^2 / sqrt(Hz)] the rates' process noise, est_sigma_0 (4,) [rad, rad/s] the state's
    uncertainty when the loop closes, est_substeps its RK4 sub-steps per sample; servo_tau [s] the wings' servo
    lag (0: ideal wings; > 0: the plan's state carries the wing angles, delta' = (u - delta) / servo_tau, and the
    wing-rate limit is the servo's, |u - delta| <= servo_tau wing_rate: its rate limit never clips then)."""

    rate: float = 10.0
    N: int = 20
    substeps: int = 2
    wing_rate: float = math.inf
    attitude_max: float = math.radians(10.0)
    tension_ratio: float = 0.25
    terminal: str = "riccati"
    solver: str = "sqp"
    sqp_iter: int = 1
    first_iter: int = 20
    slack: tuple = (1e3, 1e4)
    qp: str = "daqp"
    integral_weight: float = 1.0
    integral_window: tuple = (math.inf, math.inf)
    est_sigma_y: tuple = (0.5, math.radians(2.0))
    est_q: tuple = (0.01, 0.01)
    est_sigma_0: tuple = (math.radians(1.0), math.radians(1.0), math.radians(1.0), math.radians(1.0))
    est_substeps: int = 4
    servo_tau: float = 0.0

    def __post_init__(self):
        if not (math.isfinite(self.rate) and 1.0 <= self.rate <= 1000.0):
            raise ParameterError(f"NMPC rate must be in [1, 1000] Hz, got {self.rate:g} Hz")
        for name, lo in (("N", 1), ("substeps", 1), ("sqp_iter", 1), ("first_iter", 1), ("est_substeps", 1)):
            v = getattr(self, name)
            if not isinstance(v, int) or v < lo:
                raise ParameterError(f"NMPC {name} must be an integer >= {lo}, got {v!r}")
        if self.solver not in SOLVERS:
            raise ParameterError(f"NMPC solver must be one of {', '.join(SOLVERS)}, got {self.solver!r}")
        if self.qp not in QP_SOLVERS:
            raise ParameterError(f"NMPC qp must be one of {', '.join(QP_SOLVERS)}, got {self.qp!r}")
        if not (math.isfinite(self.servo_tau) and self.servo_tau >= 0):
            raise ParameterError(f"NMPC servo_tau must be >= 0 s, got {self.servo_tau:g} s")
        if self.terminal not in TERMINALS:
            raise ParameterError(f"NMPC terminal must be one of {', '.join(TERMINALS)}, got {self.terminal!r}")
        if not (self.wing_rate > 0 and 0 < self.attitude_max < math.pi / 2 and 0 <= self.tension_ratio < 1):
            raise ParameterError("NMPC limits: wing_rate > 0 rad/s, attitude_max in (0, 90) deg, "
                                 f"tension_ratio in [0, 1); got {self.wing_rate:g}, {self.attitude_max:g}, "
                                 f"{self.tension_ratio:g}")

    @property
    def h(self) -> float:
        return 1.0 / self.rate

    def replace(self, **kw) -> NMPCOptions:
        return replace(self, **kw)

    def text(self) -> str:
        rate = "no wing-rate limit" if math.isinf(self.wing_rate) else \
            f"wing rate <= {math.degrees(self.wing_rate):g} deg/s"
        return (f"NMPC at {self.rate:g} Hz: N = {self.N} intervals x {self.h * 1e3:g} ms ({self.N * self.h:g} s), "
                f"RK4 {self.substeps} x {self.h / self.substeps * 1e3:g} ms, {rate}"
                + (f" (a servo of {self.servo_tau:g} s in the plan)" if self.servo_tau > 0 else "") + f", {self.solver}"
                + (f" ({self.sqp_iter} iteration(s) per sample)" if self.solver == "sqp" else ""))


@dataclass
class Solution:
    """One NMPC step: u (2,) the command [rad], its solve time [s] (wall clock), SQP iterations, the solver's
    status text, the cost, and the largest soft-constraint slack [rad or N] the solution needed; failed when the
    solve's result was not finite (then u is the command held, u_prev)."""

    u: np.ndarray
    solve_time: float
    iterations: int
    status: str
    cost: float
    slack: float
    extra: dict = field(default_factory=dict)
    failed: bool = False  # the solve's result was not finite (or its functions were NaN): u is the command held


class NMPC:
    """The NMPC of one n = 1 design (a tuvgen.loop.setup.LoopSetup's): build once, step every sample.

    Decision vector w = (z_0, u_0, s_1, z_1, u_1, s_2, ..., z_{N-1}, u_{N-1}, s_N, z_N) with z (6,) the state
    and integral, u (2,) the wings [rad], s (2,) the attitude and tension slacks. Parameters
    p = (z0 (6,), u_prev (2,), r (N+1,) [m], x_ref (4 (N+1),), u_ref (2 N,))."""

    NZ, NU, NS = 6, 2, 2

    def __init__(self, ls, opts: NMPCOptions | None = None, *, jit: bool = False):
        from tuvgen.model.loader import load_model
        self.opts = opts = opts or NMPCOptions()
        self.jit = bool(jit)
        self.compiled = None  # the exported C step, once use_compiled gives it
        self.ls = ls
        d = ls.design
        self.model = load_model(1, backend="vm").f
        self.pc = np.asarray(ls.design_params.vector(), float)
        self.x_star, self.u_star = np.asarray(ls.x_star, float), np.asarray(ls.u_star, float)
        self.u_limit = float(ls.data["u_limit"])
        self.Q, self.R = scaled_weights(d, opts)
        A, B, C = d.lin.A, d.lin.B, d.lin.C
        self.tau = float(opts.servo_tau)
        if self.tau > 0:  # the wing angles delta in the state (x, delta, w_e), weighted as the wings are
            A, B, C = servo_augmented(A, B, C, self.tau)
            self.Q = np.block([[self.Q[:4, :4], np.zeros((4, 4))], [np.zeros((2, 4)), self.R, np.zeros((2, 2))],
                               [np.zeros((2, 6)), self.Q[4:, 4:]]])
            self.NZ = 8
        # the integral's weight: the LQI's own (integral pole -0.098 1/s, so the run horizon is LoopSetup's
        # minimum, 300 s). Its windup is what made it unsafe before (x1 with the plain integral and controller B's
        # filter: the plan pitched to -44 deg on a 5 m step; the weight was scaled by 0.01: pole -0.0098 1/s, T
        # 2050 s). With its own filter the plain integral is safe (a 5 m step: peak attitude 10.1 deg, converged at
        # 120 s), and it is the one that removes a mismatched plant's offset: with a conditional integration of
        # widths 0.5 m, 2 deg (integral_window) the integral stalls where the offset is wider than the window
        # (hydro x0.9 payload x1.2: max|x - x_eq| 0.30 at 120 s, x0.8 x1.5: 0.075; plain: 2e-9, 6e-8). The targets
        # x_ref(r), u_ref(r) track; the integral removes offsets
        self.eigs = discrete_lqi_eigs(A, B, C, self.Q, self.R, opts.h)
        self.K_d, P = discrete_lqi(A, B, C, self.Q, self.R, opts.h)
        self.P = P if opts.terminal == "riccati" else opts.h * self.Q
        self.T_star = float(self.model["tension"](self.x_star, self.u_star, self.pc)[0])
        self.tension_min = opts.tension_ratio * self.T_star
        self.table = equilibrium_table(ls.design_params, self.u_star, ls.depth)
        self.estimator = None  # nmpc-kalman's filter (the loop runs it); nmpc-hgo's observer is compiled
        if getattr(ls.controller.observer, "held", False):
            from tuvgen.control.nmpc_estimator import NMPCEstimator
            self.estimator = NMPCEstimator(self.model, self.pc, self.x_star, opts.h, sigma_y=opts.est_sigma_y,
                                           q=opts.est_q, sigma_0=opts.est_sigma_0, substeps=opts.est_substeps,
                                           servo_tau=self.tau)
        self._build()
        self.reset()

    # ------------------------------------------------------------------ the problem
    def _build(self):
        o, m, pc = self.opts, self.model, ca.DM(self.pc)
        N, NZ, NU, NS, h = o.N, self.NZ, self.NU, self.NS, o.h
        ia = attitude_index(1)
        z, u, r = ca.SX.sym("z", NZ), ca.SX.sym("u", NU), ca.SX.sym("r")
        sv, tau = self.tau > 0, self.tau
        wings = (lambda zz: zz[4:6]) if sv else (lambda zz: u)  # what the plant feels: the servos' or the command
        f = lambda zz: ca.vertcat(m["ode"](zz[:4], wings(zz), pc), *([(u - zz[4:6]) / tau] if sv else []),
                                  self.integrand(ca.vertcat(r, 0) - m["output"](zz[:4], pc)))
        hs, zz = h / o.substeps, z
        for _ in range(o.substeps):
            k1 = f(zz)
            k2 = f(zz + hs / 2 * k1)
            k3 = f(zz + hs / 2 * k2)
            k4 = f(zz + hs * k3)
            zz = zz + hs / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        self.F = ca.Function("nmpc_interval", [z, u, r], [zz], ["z", "u", "r"], ["z_next"])
        ten = ca.Function("nmpc_tension", [z, u], [m["tension"](z[:4], wings(z), pc)[0]])
        # the problem as an MX graph calling the interval's SX function (F, tension) N times: its derivatives and
        # its generated C hold each once (inlined SX: 25 MB of C for N = 20)
        W, lbw, ubw, G, lbg, ubg = [], [], [], [], [], []
        z0p, up = ca.MX.sym("z0", NZ), ca.MX.sym("u_prev", NU)
        rp, xr, ur = ca.MX.sym("r", N + 1), ca.MX.sym("x_ref", 4, N + 1), ca.MX.sym("u_ref", NU, N)
        Zs = [ca.MX.sym(f"z_{j}", NZ) for j in range(N + 1)]
        Us = [ca.MX.sym(f"u_{j}", NU) for j in range(N)]
        Ss = [ca.MX.sym(f"s_{j + 1}", NS) for j in range(N)]
        inf, lim, du = ca.inf, self.u_limit, h * o.wing_rate
        Q, R, P = ca.DM(self.Q), ca.DM(self.R), ca.DM(self.P)
        w1, w2 = o.slack
        J = 0
        G.append(Zs[0] - z0p)
        lbg += [0] * NZ
        ubg += [0] * NZ
        for j in range(N):
            W += [Zs[j], Us[j], Ss[j]]
            lbw += [-inf] * NZ + [-lim] * NU + [0] * NS
            ubw += [inf] * NZ + [lim] * NU + [inf] * NS
            dz = ca.vertcat(Zs[j][:4] - xr[:, j], *([Zs[j][4:6] - ur[:, max(j - 1, 0)]] if sv else []), Zs[j][-2:])
            dv = Us[j] - ur[:, j]
            J += h * (ca.bilin(Q, dz, dz) + ca.bilin(R, dv, dv))
            J += w1 * ca.sum1(Ss[j]) + w2 * ca.sumsqr(Ss[j])
            G.append(Zs[j + 1] - self.F(Zs[j], Us[j], rp[j]))
            lbg += [0] * NZ
            ubg += [0] * NZ
            # the rate limit: the command's steps, or with a servo its lag's rate (u - delta) / tau
            G.append(Us[j] - Zs[j][4:6] if sv else Us[j] - (up if j == 0 else Us[j - 1]))
            du = tau * o.wing_rate if sv else h * o.wing_rate
            lbg += [-du] * NU
            ubg += [du] * NU
            # soft limits on the interval's end state: attitude both ways (one slack), tension (the second)
            att = Zs[j + 1][ia]
            G += [att - Ss[j][0], att + Ss[j][0]]
            lbg += [-inf, -o.attitude_max]
            ubg += [o.attitude_max, inf]
            # the tension at the interval's end with its wings (held to t_{j+1}: zero-order hold)
            # scaled by the design tension T* (the slack's weights are per unit: rad of attitude, T* of tension)
            G.append((ten(Zs[j + 1], Us[j]) - self.tension_min) / self.T_star + Ss[j][1])
            lbg.append(0.0)
            ubg.append(inf)
        W.append(Zs[N])
        lbw += [-inf] * NZ
        ubw += [inf] * NZ
        dzN = ca.vertcat(Zs[N][:4] - xr[:, N], *([Zs[N][4:6] - ur[:, N - 1]] if sv else []), Zs[N][-2:])
        J += ca.bilin(P, dzN, dzN)
        w, g = ca.vertcat(*W), ca.vertcat(*G)
        p = ca.vertcat(z0p, up, rp, ca.vec(xr), ca.vec(ur))
        self.nw, self.ng, self.np = w.numel(), g.numel(), p.numel()
        self.lbw, self.ubw = np.array(lbw, float), np.array(ubw, float)
        self.lbg, self.ubg = np.array(lbg, float), np.array(ubg, float)
        self.stride = NZ + NU + NS
        self.stride_g = NZ + NU + 2 + 1  # g: the initial condition (NZ), then per interval shooting, rate, attitude, tension
        self.cost_fn = ca.Function("nmpc_cost", [w, p], [J])
        self.nlp = {"x": w, "p": p, "f": J, "g": g}
        # Gauss-Newton: the cost is quadratic in w, so its Hessian (constant, positive definite: every state,
        # wing and slack is weighted) is the Lagrangian's without the constraints' curvature, which the exact
        # Hessian adds and which makes the QP indefinite away from the equilibrium (the real-time iteration's
        # Hessian: Diehl, Bock and Schloeder, SIAM J. Control Optim. 43, 2005)
        lam_f, lam_g = ca.MX.sym("lam_f"), ca.MX.sym("lam_g", g.numel())
        H = ca.hessian(J, w)[0]
        self.hess_gn = ca.Function("nmpc_hess_gn", [w, p, lam_f, lam_g], [lam_f * H],
                                   ["x", "p", "lam_f", "lam_g"], ["hess_gamma_x_x"])
        # one solver (building one takes seconds: the Lagrangian's Hessian): a cold start calls it again from its
        # own result until first_iter iterations or convergence
        self.solver = self._solver(o.sqp_iter if o.solver == "sqp" else 0)

    def _solver(self, iters: int):
        o = self.opts
        if o.solver == "ipopt":
            return ca.nlpsol("nmpc_ipopt", "ipopt", self.nlp, {
                "ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes", "ipopt.tol": 1e-10,
                "ipopt.max_iter": 500})
        qpo = ({"print_iter": False, "print_header": False, "print_info": False} if o.qp == "qrqp" else {})
        return ca.nlpsol("nmpc_sqp", "sqpmethod", self.nlp, {
            "qpsol": o.qp, "qpsol_options": {**qpo, "error_on_fail": False},
            "hessian_approximation": "exact", "hess_lag": self.hess_gn, "max_iter": int(iters),
            "print_header": False, "print_iteration": False, "print_status": False, "print_time": False,
            "error_on_fail": False, "tol_pr": 1e-10, "tol_du": 1e-10,
            # a solve whose functions evaluate to NaN is not an error here: step() holds the command, cold-starts
            # the next and the loop counts it (failed_solves); CasADi's per-evaluation warning would repeat it
            "show_eval_warnings": False, **self._jit()})

    def _jit(self) -> dict:
        """The problem's functions compiled to C for the solver (CasADi's JIT through the system compiler)."""
        if not self.jit:
            return {}
        return {"jit": True, "compiler": "shell", "jit_options": {"flags": ["-O2"], "verbose": False},
                "jit_cleanup": True}

    # ------------------------------------------------------------------ the step
    def use_compiled(self, step) -> NMPC:
        """Solve the warm samples with `step`, the exported C (tuvgen.hardware.nmpc_export.load_step: the same
        problem and solver, compiled), instead of the in-process solver; the cold first solve stays in-process."""
        self.compiled = step
        return self

    def reset(self, estimator: bool = True):
        """Forget the warm start (the next step is a cold, first_iter-iteration solve) and, with estimator, start
        the filter again at x* (a new run)."""
        self.w_guess = None
        if estimator:  # a new run: the servos start at u* (tuvgen.hardware.sampled.initial_loop_state)
            self.delta = self.u_star.copy()
        if estimator and self.estimator is not None:
            self.estimator.reset()
        self.lam_x = np.zeros(self.nw)
        self.lam_g = np.zeros(self.ng)

    def references(self, r_depths) -> tuple[np.ndarray, np.ndarray]:
        """(x_ref (4, N+1), u_ref (2, N)) at the horizon's reference depths r_depths (N+1,) [m]."""
        depths, X, U = self.table
        r = np.clip(np.asarray(r_depths, float), depths[0], depths[-1])
        xr = np.vstack([np.interp(r, depths, X[:, i]) for i in range(4)])
        ur = np.vstack([np.interp(r[:-1], depths, U[:, i]) for i in range(2)])
        return xr, ur

    def full_state(self, z0) -> np.ndarray:
        """The plan's initial state (NZ,) from the loop's (x_hat, w_e) (6,): with a servo its wing angles (the
        servo model's, delta) inserted; a full one is returned as it is."""
        z0 = np.asarray(z0, float)
        if self.NZ == 8 and z0.size == 6:
            return np.concatenate([z0[:4], self.delta, z0[4:]])
        return z0

    def parameters(self, z0, u_prev, r_depths) -> np.ndarray:
        xr, ur = self.references(r_depths)
        return np.concatenate([self.full_state(z0), np.asarray(u_prev, float), np.asarray(r_depths, float),
                               xr.ravel(order="F"), ur.ravel(order="F")])

    def initial_guess(self, z0, u_prev) -> np.ndarray:
        """A cold start: the state held at z0, the wings at u_prev, no slack."""
        z0 = self.full_state(z0)
        blk = np.concatenate([z0, u_prev, np.zeros(self.NS)])
        return np.concatenate([np.tile(blk, self.opts.N), z0])

    def shifted(self, w: np.ndarray) -> np.ndarray:
        """The previous solution moved one interval on (the last interval repeated): the warm start."""
        s = self.stride
        return np.concatenate([w[s:-self.NZ], w[-self.NZ - s:]])

    def _shift_lam_g(self, lam: np.ndarray) -> np.ndarray:
        # one interval's block on, the last interval's multipliers repeated
        b, head, body = self.stride_g, lam[:self.NZ], lam[self.NZ:]
        return np.concatenate([head, body[b:], body[-b:]])

    def step(self, z0, u_prev, r_depths) -> Solution:
        """The command for the estimate z0 = (x_hat (4,) [rad, rad/s], w_e (2,) [m s, rad s]), the command held
        now u_prev (2,) [rad] and the reference depths over the horizon r_depths (N+1,) [m]."""
        import time
        z0, u_prev = np.asarray(z0, float), np.asarray(u_prev, float)
        z0 = self.full_state(z0)
        p = self.parameters(z0, u_prev, r_depths)
        cold = self.w_guess is None
        w0 = self.initial_guess(z0, u_prev) if cold else self.shifted(self.w_guess)
        lx = np.zeros(self.nw) if cold else self.shifted(self.lam_x)
        lg = np.zeros(self.ng) if cold else self._shift_lam_g(self.lam_g)
        solver, its = self.solver, 0
        t0 = time.perf_counter()
        if not cold and self.compiled is not None:
            w, lam_x, lam_g, _ = self.compiled(w0, p, lx, lg)
            sol, st = {"x": w, "lam_x": lam_x, "lam_g": lam_g, "f": None}, {"return_status": "compiled step"}
            its = self.opts.sqp_iter
        while self.compiled is None or cold:
            sol = solver(x0=w0, p=p, lbx=self.lbw, ubx=self.ubw, lbg=self.lbg, ubg=self.ubg, lam_x0=lx, lam_g0=lg)
            st = solver.stats()
            its += int(st.get("iter_count", 0))
            nan = st.get("unified_return_status") == "SOLVER_RET_NAN"  # an evaluation gave NaN: it returns x0
            if nan or not cold or st.get("success") or its >= self.opts.first_iter or self.opts.solver != "sqp":
                break
            w0, lx, lg = sol["x"], sol["lam_x"], sol["lam_g"]
        dt = time.perf_counter() - t0
        w = np.array(sol["x"]).ravel()
        if not np.all(np.isfinite(w)) or st.get("unified_return_status") == "SOLVER_RET_NAN":
            # never a NaN to the servos (nor the untouched warm start CasADi returns when an evaluation gave NaN):
            # hold the command, and forget the warm start (NaN multipliers with it), not the estimate
            self.reset(estimator=False)
            return Solution(u_prev.copy(), dt, its, str(st.get("return_status", "")) + " (not finite: held)",
                            math.nan, math.nan, failed=True)
        self.w_guess, self.lam_x, self.lam_g = w, np.array(sol["lam_x"]).ravel(), np.array(sol["lam_g"]).ravel()
        u = np.clip(w[self.NZ:self.NZ + self.NU], -self.u_limit, self.u_limit)
        slack = max(float(np.max(w[self.NZ + self.NU + j * self.stride:self.NZ + self.NU + j * self.stride + 2]))
                    for j in range(self.opts.N))
        cost = float(self.cost_fn(w, p)) if sol["f"] is None else float(sol["f"])
        return Solution(u, dt, its, str(st.get("return_status", "")), cost, slack)

    def integrand(self, e):
        """w_e' for the error e = (r - depth [m], -attitude [rad]) (2,), numbers or CasADi: the conditional
        integration e exp(-(e / c)^2 / 2), c = opts.integral_window: e near the target (slope 1 at 0: the
        linearisation is the LQI's), about nothing when far from it (a reference step does not wind it up)."""
        c = self.opts.integral_window
        if isinstance(e, (ca.SX, ca.MX, ca.DM)):
            return ca.vertcat(*[e[i] * (1 if math.isinf(c[i]) else ca.exp(-0.5 * (e[i] / c[i]) ** 2))
                                for i in range(2)])
        e = np.asarray(e, float)
        return e * np.exp(-0.5 * (e / np.asarray(c, float)) ** 2)

    def observe(self, y, u, x_hat_compiled) -> np.ndarray:
        """The estimate x_hat (4,) the next sample's command uses: the filter's after the reading y (2,) [m, rad]
        and the command u (2,) [rad] held over the sample (nmpc-kalman), or the compiled observer's
        x_hat_compiled (nmpc-hgo). Called once a sample with the command applied (a late one too): with a servo it
        also advances the servo model's wing angles, the next plan's."""
        delta_k, u = self.delta.copy(), np.asarray(u, float)
        if self.tau > 0:  # the servo model's wing angles over the sample with u held (the exact first-order lag)
            self.delta = u + (self.delta - u) * math.exp(-self.opts.h / self.tau)
        if self.estimator is None:
            return np.asarray(x_hat_compiled, float)
        return self.estimator.update(y, u, delta_k)

    def linear_law(self, z) -> np.ndarray:
        """u* - K_d z (2,) [rad]: the discrete LQI law the NMPC approaches at the design point (tests)."""
        return self.u_star - self.K_d @ np.asarray(z, float)
