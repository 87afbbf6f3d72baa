"""The controller as it runs on the computer: one sample of observer + feedback law, as a CasADi function.

Once per sample t_k = k h (h = 1/f_c) the controller

  1. computes the wing command from its state alone, u_k = sat(u* + law(x_hat(xo_k), xl_k)) [rad],
     which the zero-order hold keeps on the wings until t_{k+1} (the command never waits for the
     measurement: the computation of a sample fits in the sample, so the loop has no algebraic path);
  2. reads the measurement y_k (depth [m], attitude [rad]) and the reference r_k;
  3. advances its state to t_{k+1} over which y_k and u_k are held: the observer by its discretisation
     (tuvgen.hardware.spec.DISCRETISATIONS), the law's integrator exactly, xl += h (r_k - y_k).

The observer discretisations of xo' = f(xo, y, u):
  zoh    e = xo - xo*: e_{k+1} = Phi e_k + Gam g_k, g = f(xo_k) - A_o e_k, Phi = expm(A_o h),
         Gam = int_0^h expm(A_o s) ds, A_o = df/dxo at the design point (the CEP). For the Kalman filter
         (a linear model) this is its exact ZOH discretisation; for the high-gain observer the stiff
         linear part (the error poles -70 +- 71i at eps = 0.01) is integrated exactly and only the slow
         nonlinear remainder phi - its linearisation is held, so it is stable at every rate.
  rk4:M  M classical RK4 sub-steps of h/M with y and u held (unstable once |lambda| h / M leaves RK4's
         region, about 2.8 for the observer's poles at 135 deg: below ~36 M Hz for eps = 0.01).
  euler:M  M forward-Euler sub-steps (the naive method: unstable below ~71 M Hz).

The same function serves the sampled-data simulation (tuvgen.hardware.sampled: the design data c, pc, d
as inputs) and the exported C (tuvgen.hardware.export: the same expressions with them as constants).
"""
from __future__ import annotations

import math
from functools import cache

import casadi as ca
import numpy as np

from tuvgen.errors import ParameterError
from tuvgen.hardware.spec import OBSERVER_SUBSTEP, Discretisation, Hardware, parse_discretisation
from tuvgen.loop import controllers as _controllers
from tuvgen.loop.observers.base import LoopContext
from tuvgen.loop.vectors import CONTROLLER_DATA, Layout
from tuvgen.model.loader import load_model
from tuvgen.model.params import NAMES

RATE_SCAN = (1.0, 2000.0)  # [Hz] the range in which the smallest stable rate is searched


def discrete_layout(no: int) -> Layout:
    """d, the discretisation's data for an observer of no states: h [s], Phi, Gam, A_o (no, no) and the
    design point xo* (no,) (the zoh method's; rk4 and euler use only h)."""
    return Layout("discrete data", [("h", ()), ("Phi", (no, no)), ("Gam", (no, no)), ("A_o", (no, no)),
                                    ("xo_star", (no,))])


def resolve(hw: Hardware, controller) -> Hardware:
    """hw with its observer discretisation's sub-steps chosen, where not given (M = 0), from the rate: a
    peaking (high-gain) observer takes sub-steps of at most OBSERVER_SUBSTEP (5 ms: at 50 Hz zoh:4, which
    keeps the loop's region of attraction that of the continuous loop, where zoh:1 loses it under the
    observer's peaking); any other observer one (for the Kalman filter zoh is exact)."""
    disc = parse_discretisation(hw.discretisation)
    if disc.substeps:
        return hw
    ctrl = _controllers.get(controller)
    m = max(1, math.ceil(hw.h / OBSERVER_SUBSTEP - 1e-9)) if ctrl.observer.fine_start else 1
    return hw.replace(discretisation=Discretisation(disc.method, m))


def check_output_feedback(controller):
    """The registered controller, if it runs from the measured output alone (an observer with states)."""
    ctrl = _controllers.get(controller)
    if ctrl.observer.size == 0:
        fb = [k for k, v in _controllers.REGISTRY.items() if v.observer.size > 0]
        raise ParameterError(f"controller {ctrl.name} reads the plant's state, which no sensor measures; the sampled "
                             f"controller needs an output-feedback one: {', '.join(fb)}")
    return ctrl


def _concrete(discretisation) -> Discretisation:
    disc = parse_discretisation(discretisation)
    if disc.substeps < 1:
        raise ParameterError(f"discretisation {disc.text}: choose its sub-steps first (tuvgen.hardware.discrete.resolve)")
    return disc


def _context(y, pc, C, model) -> LoopContext:
    # the controller's own n = 1 model is all an observer or a law reads (x is the plant's: unused); t = 0
    # with r_slope = 0 makes the law's reference the input r
    return LoopContext(1, None, y, ca.SX(0), pc, pc, C, model, model)


def _observer_rhs(ctrl, xo, y, u, pc, C, model):
    ctx = _context(y, pc, C, model)
    return ctrl.observer.derivative(xo, ctrl.observer.estimate(xo, ctx), u, ctx)


def observer_update(controller, discretisation: Discretisation | str = "zoh") -> ca.Function:
    """The observer's sample-to-sample map with y and u held over the sample:

    update(xo, y, u, c, pc, d) -> xo_next; xo (no,), y (2,) [m, rad], u (2,) [rad], c, pc, d as in
    controller_step."""
    ctrl = check_output_feedback(controller)
    return _observer_update(ctrl.name, _concrete(discretisation))


@cache
def _observer_update(name: str, disc: Discretisation) -> ca.Function:
    ctrl = _controllers.get(name)
    model = load_model(1, backend="vm").f
    no = ctrl.observer.size
    xo, y, u = ca.SX.sym("xo", no), ca.SX.sym("y", 2), ca.SX.sym("u", 2)
    c, C = CONTROLLER_DATA.sym("c")
    pc = ca.SX.sym("pc", len(NAMES))
    d, D = discrete_layout(no).sym("d")
    f = lambda z: _observer_rhs(ctrl, z, y, u, pc, C, model)
    if disc.method == "zoh":
        # Phi, Gam are those of the sub-step h / M (discrete_data); the remainder is re-evaluated each sub-step
        e = xo - D["xo_star"]
        for _ in range(disc.substeps):
            g = f(D["xo_star"] + e) - ca.mtimes(D["A_o"], e)
            e = ca.mtimes(D["Phi"], e) + ca.mtimes(D["Gam"], g)
        xo_next = D["xo_star"] + e
    else:
        hs = D["h"] / disc.substeps
        z = xo
        for _ in range(disc.substeps):
            if disc.method == "rk4":
                k1 = f(z)
                k2 = f(z + hs / 2 * k1)
                k3 = f(z + hs / 2 * k2)
                k4 = f(z + hs * k3)
                z = z + hs / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
            else:
                z = z + hs * f(z)
        xo_next = z
    return ca.Function("obs_update", [xo, y, u, c, pc, d], [xo_next], ["xo", "y", "u", "c", "pc", "d"], ["xo_next"])


def controller_step(controller, discretisation: Discretisation | str = "zoh") -> ca.Function:
    """One sample of `controller` (an output-feedback one) with the observer discretised by `discretisation`:

    step(xc, y, r, c, pc, d) -> (xc_next, u, x_hat)
      xc (ns,) the controller state: observer (xo), then the law's (the LQI integrator xl);
      y (2,) measured depth [m], attitude [rad]; r (2,) reference depth [m], attitude [rad];
      c the controller data (tuvgen.loop.vectors.CONTROLLER_DATA; its r is replaced by the input r);
      pc the controller's (n = 1) parameter vector; d its discrete data (discrete_layout);
      u (2,) the wing command [rad] (saturated at +-u_limit), from xc alone; x_hat (4,) the estimate."""
    ctrl = check_output_feedback(controller)
    return _controller_step(ctrl.name, _concrete(discretisation))


@cache
def _controller_step(name: str, disc: Discretisation) -> ca.Function:
    ctrl = _controllers.get(name)
    model = load_model(1, backend="vm").f
    no, nl = ctrl.observer.size, ctrl.law.size
    xc = ca.SX.sym("xc", no + nl)
    y, r = ca.SX.sym("y", 2), ca.SX.sym("r", 2)
    c, C = CONTROLLER_DATA.sym("c")
    pc = ca.SX.sym("pc", len(NAMES))
    d, D = discrete_layout(no).sym("d")
    # the reference is an input of the step (the embedded program gets it each sample): a constant r(t) = r
    C = dict(C, r=r, r_slope=ca.SX(0))
    xo, xl = xc[:no], xc[no:]
    ctx = _context(y, pc, C, model)
    x_hat = ctrl.observer.estimate(xo, ctx)
    ctx.x_hat = x_hat
    lim = C["u_limit"]
    u = ca.fmin(ca.fmax(C["u_star"] + ctrl.law.input(x_hat, xl, ctx), -lim), lim)
    xo_next = _observer_update(name, disc)(xo, y, u, c, pc, d)
    # y is held over the sample, so the integrator's update (w_e' = r - y) is exact
    xl_next = xl + D["h"] * ctrl.law.derivative(xl, ctx) if nl else ca.SX(0, 1)
    xc_next = ca.vertcat(xo_next, xl_next)
    tag = ctrl.name.replace("-", "_") + "_" + disc.text.replace(":", "")
    return ca.Function(f"ctrl_step_{tag}", [xc, y, r, c, pc, d], [ca.cse(xc_next), u, x_hat],
                       ["xc", "y", "r", "c", "pc", "d"], ["xc_next", "u", "x_hat"])


def _phi_gam(A: np.ndarray, h: float) -> tuple[np.ndarray, np.ndarray]:
    """(expm(A h), int_0^h expm(A s) ds) from one exponential of the augmented matrix [[A, I], [0, 0]] h."""
    from scipy.linalg import expm
    n = A.shape[0]
    M = np.zeros((2 * n, 2 * n))
    M[:n, :n], M[:n, n:] = A, np.eye(n)
    E = expm(M * h)
    return E[:n, :n], E[:n, n:]


@cache
def _observer_jacobian_fn(name: str):
    ctrl = _controllers.get(name)
    model = load_model(1, backend="vm").f
    xo, y, u = ca.SX.sym("xo", ctrl.observer.size), ca.SX.sym("y", 2), ca.SX.sym("u", 2)
    c, C = CONTROLLER_DATA.sym("c")
    pc = ca.SX.sym("pc", len(NAMES))
    rhs = _observer_rhs(ctrl, xo, y, u, pc, C, model)
    return ca.Function("obs_jac", [xo, y, u, c, pc], [ca.jacobian(rhs, xo), rhs])


def observer_linearisation(ls) -> tuple[np.ndarray, np.ndarray]:
    """(A_o (no, no) [1/s], xo* (no,)): the Jacobian of the observer's ODE at the design point of the setup
    `ls` (observer at the CEP, y = y*, u = u*), and that point."""
    ctrl = ls.controller
    data = ls.data
    xo_star = ctrl.observer.initial(data)
    J, _ = _observer_jacobian_fn(ctrl.name)(xo_star, data["y_star"], data["u_star"], ls.c, ls.design_params.vector())
    return np.array(J), xo_star


def discrete_data(ls, rate: float, discretisation: Discretisation | str) -> np.ndarray:
    """d (discrete_layout) for the setup `ls` at the sample rate f_c = rate [Hz]: h = 1/f_c, and Phi, Gam of
    the zoh method's sub-step h / M."""
    disc = _concrete(discretisation)
    A_o, xo_star = observer_linearisation(ls)
    h = 1.0 / float(rate)
    Phi, Gam = _phi_gam(A_o, h / disc.substeps)
    return discrete_layout(A_o.shape[0]).pack(h=h, Phi=Phi, Gam=Gam, A_o=A_o, xo_star=xo_star)


# ---------------------------------------------------------------------------------- stability
@cache
def _step_jacobian_fn(name: str, discretisation: Discretisation):
    step = _controller_step(name, discretisation)
    xc, y, r, c, pc, d = (ca.SX.sym(step.name_in(i), step.size1_in(i)) for i in range(6))
    xn, u, _ = step(xc, y, r, c, pc, d)
    return ca.Function("step_jac", [xc, y, r, c, pc, d],
                       [ca.jacobian(xn, xc), ca.jacobian(xn, y), ca.jacobian(u, xc)])


def loop_matrix(ls, hw: Hardware) -> np.ndarray:
    """The sample-to-sample matrix of the sampled loop linearised at the design point, on the n = 1
    design model: plant (and servos) discretised exactly under the zero-order hold, the controller's step
    (its exact Jacobian), the measurement delay as a shift register. Its spectral radius < 1 is local
    stability of the sampled loop."""
    from scipy.linalg import expm
    hw = resolve(hw, ls.controller)
    disc = hw.discretisation
    lin = ls.design.lin
    A, B, Cy = lin.A, lin.B, lin.C
    h = hw.h
    data = ls.data
    xc0 = ls.controller.initial(data)
    d = discrete_data(ls, hw.rate, hw.discretisation)
    Jx, Jy, Ju = (np.array(v) for v in _step_jacobian_fn(ls.controller.name, disc)(
        xc0, data["y_star"], data["y_star"], ls.c, ls.design_params.vector(), d))
    nw = A.shape[0]
    if hw.servo is not None:  # the servo's small-signal model: a lag (the rate limit is inactive)
        tau = hw.servo.tau
        A = np.block([[A, B], [np.zeros((2, nw)), -np.eye(2) / tau]])
        B = np.vstack([np.zeros((nw, 2)), np.eye(2) / tau])
        Cy = np.hstack([Cy, np.zeros((2, 2))])
    npl = A.shape[0]
    M = np.zeros((npl + 2, npl + 2))
    M[:npl, :npl], M[:npl, npl:] = A * h, B * h
    E = expm(M)
    Ad, Bd = E[:npl, :npl], E[:npl, npl:]
    nc, nb = Jx.shape[0], 2 * hw.delay
    N = npl + nc + nb
    T = np.zeros((N, N))
    T[:npl, :npl] = Ad
    T[:npl, npl:npl + nc] = Bd @ Ju
    T[npl:npl + nc, npl:npl + nc] = Jx
    if nb == 0:
        T[npl:npl + nc, :npl] = Jy @ Cy
    else:  # the controller reads the oldest entry; the newest measurement enters at the end
        b0 = npl + nc
        T[npl:npl + nc, b0:b0 + 2] = Jy
        for i in range(hw.delay - 1):
            T[b0 + 2 * i:b0 + 2 * i + 2, b0 + 2 * i + 2:b0 + 2 * i + 4] = np.eye(2)
        T[N - 2:N, :npl] = Cy
    return T


def _radius(matrix) -> float:
    """max |eig| of matrix() [-], inf when it overflows (a sample so long that expm(A h) is not finite: a rate far
    too low) instead of a LinAlgError after RuntimeWarnings."""
    import warnings
    with warnings.catch_warnings(), np.errstate(all="ignore"):
        warnings.simplefilter("ignore")
        try:
            T = np.asarray(matrix(), float)
            if not np.all(np.isfinite(T)):
                return math.inf
            return float(np.max(np.abs(np.linalg.eigvals(T))))
        except (np.linalg.LinAlgError, ValueError, OverflowError):
            return math.inf


def spectral_radius(ls, hw: Hardware) -> float:
    """max |eig| of loop_matrix(ls, hw) [-]: < 1 stable (inf where the matrix overflows)."""
    return _radius(lambda: loop_matrix(ls, hw))


def observer_spectral_radius(ls, hw: Hardware) -> float:
    """max |eig| of the observer's own error map, d xo_next / d xo with y and u held [-]: the
    discretisation's stability without the loop around it."""
    hw = resolve(hw, ls.controller)
    data = ls.data
    xo0 = ls.controller.observer.initial(data)
    return _radius(lambda: np.array(_observer_map_jacobian_fn(ls.controller.name, hw.discretisation)(
        xo0, data["y_star"], data["u_star"], ls.c, ls.design_params.vector(),
        discrete_data(ls, hw.rate, hw.discretisation))))


@cache
def _observer_map_jacobian_fn(name: str, disc: Discretisation):
    upd = _observer_update(name, disc)
    args = [ca.SX.sym(upd.name_in(i), upd.size1_in(i)) for i in range(6)]
    return ca.Function("obs_map_jac", args, [ca.jacobian(upd(*args), args[0])])


def smallest_stable_rate(ls, hw: Hardware, lo: float = RATE_SCAN[0], hi: float = RATE_SCAN[1], *,
                         radius=None) -> float:
    """The smallest rate f_min [Hz] such that the sampled loop (loop_matrix; radius=observer_spectral_radius:
    the observer alone) is stable at every rate from f_min to `hi`: scanned down from hi on a logarithmic
    grid, the crossing refined by bisection to 0.1 %. inf when unstable at hi; lo when stable down to lo."""
    radius = radius or spectral_radius

    def stable(f):
        return radius(ls, hw.replace(rate=f)) < 1.0

    if not stable(hi):
        return math.inf
    grid = np.geomspace(hi, lo, 60)
    prev = hi
    for f in grid[1:]:
        if not stable(f):
            a, b = f, prev  # unstable at a, stable at b
            while b / a > 1.001:
                m = math.sqrt(a * b)
                a, b = (a, m) if stable(m) else (m, b)
            return b
        prev = f
    return lo


def check_rate(ls, hw: Hardware) -> float:
    """Refuse (ParameterError, one line) a rate at which the sampled loop with the chosen discretisation is
    unstable, naming the smallest stable rate; else return the spectral radius [-]."""
    rho = spectral_radius(ls, hw)
    if rho < 1.0:
        return rho
    f_min = smallest_stable_rate(ls, hw)
    where = (f"the smallest stable rate is {f_min:.1f} Hz" if math.isfinite(f_min)
             else f"it is unstable up to {RATE_SCAN[1]:g} Hz")
    disc = hw.discretisation.text
    used = resolve(hw, ls.controller).discretisation.text
    disc = disc if disc == used else f"{disc} ({used} at this rate)"
    parts = [f"the {disc} observer discretisation"]
    if hw.servo is not None:
        parts.append(f"servos of {hw.servo.tau:g} s")
    if hw.delay:
        parts.append(f"a {hw.delay}-sample delay")
    raise ParameterError(f"rate {hw.rate:g} Hz: the sampled {ls.controller.name} loop with {', '.join(parts)} is "
                         f"unstable there (spectral radius {rho:.3f} of its linearisation at the design point); {where}",
                         field="rate")


__all__ = [
    "check_output_feedback",
    "check_rate",
    "controller_step",
    "discrete_data",
    "discrete_layout",
    "loop_matrix",
    "observer_linearisation",
    "observer_spectral_radius",
    "observer_update",
    "smallest_stable_rate",
    "spectral_radius",
]
