"""What a run needs before it starts: the nominal design, the plant, schedules and the initial state.

setup(params, n, controller) designs the nominal n = 1 controller at a depth and finds the order-n
plant's equilibrium there (LoopSetup); with_reference and Switch make LQI reference changes and
gain-switching schedules; initial_state puts the deviation w0 on the plant.
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from tuvgen import defaults
from tuvgen.control.design import Design
from tuvgen.control.design import design as _design
from tuvgen.errors import EquilibriumError, ParameterError
from tuvgen.loop import controllers as _controllers
from tuvgen.loop.vectors import CONTROLLER_DATA, ENVIRONMENT, constant_environment
from tuvgen.model.equilibrium import find_equilibrium
from tuvgen.model.loader import DEFAULT_CABLE, check_derivable, derive_on_first_use, parse_cable
from tuvgen.model.params import Params
from tuvgen.model.state import with_deviation


@dataclass
class LoopSetup:
    """Everything a run needs: the nominal n = 1 design and the plant (its params and equilibrium).

    controller a registered Controller; x_star (4,) [rad, rad/s] and u_star (2,) [rad] the design's
    CEP; plant_eq (2n+2,) the plant's own equilibrium at the target (the final-error reference);
    c the controller data (vectors.CONTROLLER_DATA); e the environment (vectors.ENVIRONMENT: the
    towing-speed profile); P (4, 4) the Lyapunov matrix of W(w) = w^T P w; T_default [s] the
    horizon the slowest closed-loop pole needs; depth [m] the target; final_eq the plant's
    equilibrium after a towing-speed change (None: plant_eq); design the n = 1 Design.
    """

    n: int
    controller: _controllers.Controller
    design_params: Params
    plant_params: Params
    x_star: np.ndarray
    u_star: np.ndarray
    plant_eq: np.ndarray
    c: np.ndarray
    e: np.ndarray
    P: np.ndarray
    T_default: float
    depth: float = float("nan")
    final_eq: np.ndarray | None = None
    design: Design | None = None
    initial: str = "equilibrium"
    x_start: np.ndarray | None = None  # the plant's state before the deviation w0 (None: plant_eq)
    cable: str = DEFAULT_CABLE  # the plant's cable model (tuvgen.model.loader.parse_cable)

    @property
    def end_equilibrium(self) -> np.ndarray:
        """Where a run of this setup must end: after a towing-speed change, the plant's equilibrium
        for the new speed (for n > 1 the cable shape depends on v0)."""
        return self.plant_eq if self.final_eq is None else self.final_eq

    @property
    def target_state(self) -> np.ndarray:
        """The n = 1 state (4,) at the target depth (attitude and rates 0): the point W(w) measures from,
        for a reference change as for a switch to another design."""
        from tuvgen.model.equilibrium import cable_angle_for_depth
        return np.array([cable_angle_for_depth(self.design_params, self.depth), 0.0, 0.0, 0.0])

    @property
    def design_digest(self) -> str | None:
        """The identity of the n = 1 design the loop runs (tuvgen.control.design.Design.digest)."""
        return None if self.design is None else self.design.digest

    @property
    def data(self) -> dict:
        return CONTROLLER_DATA.unpack(self.c)

    @property
    def t_quiet(self) -> float:
        """The time after which nothing in this setup changes (end of the towing ramp and of a reference ramp)."""
        return max(float(ENVIRONMENT.get(self.e, "t2")), float(CONTROLLER_DATA.get(self.c, "t_r1")))


def check_u_limit(u_limit: float) -> float:
    if not (math.isfinite(u_limit) and 0 < u_limit < math.pi / 2):
        raise ParameterError(f"u_limit must be a wing angle in (0, 90) deg, got {math.degrees(u_limit):g} deg",
                             field="u_limit")
    return float(u_limit)


INITIAL_STATES = {
    "equilibrium": "the plant's own equilibrium at the design depth",
    "cep": "the straight cable of the dissertation (reading 11): every segment at the n = 1 design's CEP angle, "
           "attitude and rates at the CEP; for n = 1 and the nominal plant the same as equilibrium",
}


def starting_state(initial: str, n: int, plant_eq: np.ndarray, x_star: np.ndarray) -> np.ndarray:
    """The plant's state before the deviation: its equilibrium, or the straight cable at the n = 1 CEP
    (x_1..x_n = x1*, x_{n+1} = x2*, rates 0; not an equilibrium of an order-n plant, which a run must
    leave for the plant's true equilibrium)."""
    if initial == "equilibrium":
        return np.array(plant_eq, float)
    if initial == "cep":
        x = np.zeros(2 * (n + 1))
        x[:n] = x_star[0]
        x[n] = x_star[1]
        return x
    raise ParameterError(f"initial must be one of {', '.join(INITIAL_STATES)}, got {initial!r}", field="initial")


def check_profile(profile):
    """None, or (v0a [m/s], v0b [m/s], t1 [s], t2 [s]) with positive speeds and 0 <= t1 < t2."""
    if profile is None:
        return None
    v = tuple(float(x) for x in profile)
    if (len(v) != 4 or not all(math.isfinite(x) for x in v) or v[0] <= 0 or v[1] <= 0 or v[2] < 0
            or v[3] <= v[2]):
        raise ParameterError(f"towing-speed profile must be V0A:V0B:T1:T2 with speeds > 0 m/s and 0 <= T1 < T2 s, "
                             f"got {':'.join(f'{x:g}' for x in v)}")
    return v


DESIGN_OPTIONS = ("Q", "R", "Q_I", "R_I", "Q_l", "R_l", "eps", "a1", "a2")  # setup's options for tuvgen.design


def setup(params: Params, n: int = 1, controller="lq-state", *, plant: Params | None = None,
          depth: float | None = None, profile=None, u_limit: float | None = None, initial: str = "equilibrium",
          cable: str | None = None, design=None, **options) -> LoopSetup:
    """Design the nominal n = 1 controller for `params` at `depth` [m] (default: the CEP) and find the
    order-n plant's equilibrium there. plant: the plant's own parameters (default: params; e.g.
    perturbed); profile = (v0a [m/s], v0b [m/s], t1 [s], t2 [s]) or None; u_limit [rad] on the
    total wing angle; options (DESIGN_OPTIONS, by name; None: the default) go to tuvgen.design: the weights Q, R,
    Q_I, R_I, Q_l, R_l and the high-gain observer's eps, a1, a2; another name is refused;
    initial: the plant's starting state before w0, one of INITIAL_STATES; cable: the plant's cable model
    (default the dissertation's; the controller's n = 1 design model is always the dissertation's).
    design: a design file's tuvgen.control.design_file.SavedDesign (Design.load(path)): its gains are used as
    given at its depth, its inputs (weights, eps, a1, a2, wing limit) for a bank member designed at another
    depth (depth=...); it must have been made for `params` and serve `controller`; eps, a1, a2, u_limit and
    weights other than the design's are refused. Raises EquilibriumError when the depth is out of reach."""
    unknown = sorted(set(options) - set(DESIGN_OPTIONS))
    if unknown:
        raise ParameterError(f"setup: unknown option(s) {', '.join(unknown)}; known: {', '.join(DESIGN_OPTIONS)}")
    eps, a1, a2 = (options.pop(k, None) for k in ("eps", "a1", "a2"))
    weights = options
    ctrl = _controllers.get(controller)
    cable = parse_cable(cable)
    gen = derive_on_first_use(cable)
    if gen:  # the plant's dynamics, derived on first use: a size that cannot be is refused before any derivation
        check_derivable(n, cable)
    plant = plant or params
    if initial not in INITIAL_STATES:
        raise ParameterError(f"initial must be one of {', '.join(INITIAL_STATES)}, got {initial!r}", field="initial")
    profile = check_profile(profile)
    if design is not None:
        d_in = _design_inputs(design, ctrl.name, params, u_limit, eps, a1, a2, weights)
        same = depth is None or abs(float(depth) - design.depth) <= 1e-9 * max(1.0, design.depth)
        eq1 = find_equilibrium(params, 1, design.depth if same else depth)
        if not eq1.success:
            raise EquilibriumError(eq1.message)
        d = (design.to_design(eq1) if same else
             _design(eq1, **d_in.weights(), u_limit_deg=d_in.u_limit_deg, requested_depth=depth,
                     controllers=design.controllers))
        u_limit = d_in.u_limit
    else:
        u_limit = check_u_limit(defaults.WING_LIMIT if u_limit is None else u_limit)
        eq1 = find_equilibrium(params, 1, depth)
        if not eq1.success:
            raise EquilibriumError(eq1.message)
        hgo = {k: v for k, v in (("eps", eps), ("a1", a1), ("a2", a2)) if v is not None}
        d = _design(eq1, **hgo, **weights, u_limit_deg=math.degrees(u_limit), requested_depth=depth)
    peq = find_equilibrium(plant, n, eq1.depth, cable=cable, generate=gen)
    if not peq.success:
        raise EquilibriumError(f"plant (n = {n}): {peq.message}")
    y_star = np.array([eq1.depth, 0.0])
    c = CONTROLLER_DATA.pack(x_star=eq1.x, u_star=eq1.u, y_star=y_star, r=y_star, K=d.K, K_I=d.K_I, L=d.L,
                             A=d.lin.A, B=d.lin.B, C=d.lin.C, Gamma=d.Gamma, u_limit=u_limit,
                             **ctrl.law.data(d))
    e = (ENVIRONMENT.pack(v0a=profile[0], v0b=profile[1], t1=profile[2], t2=profile[3]) if profile
         else constant_environment(plant["v0"]))
    T_default = _horizon(ctrl, d)
    final = _final_equilibrium(plant, n, eq1.depth, profile, cable) if profile else None
    return LoopSetup(n, ctrl, params, plant, eq1.x, eq1.u, peq.x, c, e, d.P, T_default, float(eq1.depth), final, d,
                     initial, starting_state(initial, n, peq.x, eq1.x), cable)


def _horizon(ctrl, d) -> float:
    """[s] the settling horizon of controller ctrl's design d: HORIZON_TIME_CONSTANTS of its slowest pole."""
    ev = ctrl.law.closed_loop_eigs(d)
    return max(defaults.HORIZON_MIN, defaults.HORIZON_TIME_CONSTANTS / abs(ev.real.max()))


def _design_inputs(saved, controller: str, params: Params, u_limit, eps, a1, a2, weights):
    """The design file's inputs, after refusing a vehicle or controller it was not made for and options that
    would contradict it (an option equal to the design's value is harmless)."""
    saved.check_for(params, controller)
    d_in = saved.inputs
    given = {"eps": (eps, d_in.eps), "a1": (a1, d_in.a1), "a2": (a2, d_in.a2),
             "u_limit": (u_limit, d_in.u_limit)}
    for name, (v, mine) in given.items():
        if v is not None and abs(float(v) - mine) > 1e-12 * max(1.0, abs(mine)):
            raise ParameterError(f"{name} is part of the design file ({saved.digest}: {mine:g}); make a design with "
                                 f"another {name} with python -m tuvgen.linearize ... --save-design, or leave it out")
    for name, M in weights.items():
        if M is not None and not np.array_equal(np.asarray(M, float), np.array(getattr(d_in, name))):
            raise ParameterError(f"weight {name} is part of the design file ({saved.digest}); leave it out")
    return d_in


def _final_equilibrium(plant: Params, n: int, depth: float, profile, cable: str = DEFAULT_CABLE):
    """The plant's equilibrium at `depth` after the towing speed has changed to profile[1] (for n > 1
    the cable shape depends on v0, so that, not the initial equilibrium, is where a run must end)."""
    peq = find_equilibrium(plant.perturbed(v0=profile[1]), n, depth, cable=cable,
                           generate=derive_on_first_use(cable))
    if not peq.success:
        raise EquilibriumError(f"plant (n = {n}) at v0 = {profile[1]:g} m/s: {peq.message}")
    return peq.x


def with_reference(ls: LoopSetup, depth: float, slope: float = 0.0, t0: float = 0.0, t1: float = 0.0) -> LoopSetup:
    """The same LQI controller with the depth reference r1 = depth [m], ramped by slope [m/s] between
    t0 and t1 [s] (so it ends at depth + slope (t1 - t0)).
    The plant equilibrium at the new depth becomes the final-error reference; EquilibriumError
    when the plant cannot hold that depth (e.g. beyond the cable's reach). For a law that carries its reference at
    a limited rate (FeedbackLaw.reference_time), the horizon T_default becomes at least the design's settling plus
    the traverse from the last reference's end (and never shorter than ls's): enough when each change finds the
    law's reference settled; a change in mid-traverse may need a longer T."""
    if not ls.controller.law.integral:
        lqi = [k for k, v in _controllers.REGISTRY.items() if v.law.integral]
        raise ParameterError(f"a reference schedule needs an integral (LQI) controller ({', '.join(lqi)}), "
                             f"not {ls.controller.name}")
    target = depth + slope * max(t1 - t0, 0.0)
    peq = find_equilibrium(ls.plant_params, ls.n, target, cable=ls.cable, generate=derive_on_first_use(ls.cable))
    if not peq.success:
        raise EquilibriumError(f"reference depth {target:.3f} m: {peq.message}")
    C0 = CONTROLLER_DATA.unpack(ls.c)
    r = C0["r"]
    c = CONTROLLER_DATA.replace(ls.c, r=[depth, r[1]], r_slope=slope, t_r0=t0, t_r1=t1)
    # a law that carries its reference at a limited rate needs the traverse from the last reference's end on top
    # of its design's settling (a law that takes r as given: 0, the horizon unchanged)
    was = float(r[0] + C0["r_slope"] * max(C0["t_r1"] - C0["t_r0"], 0.0))
    extra = ls.controller.law.reference_time(was, target)
    if extra > 0:  # a ramp slower than the law's rate limit: the reference itself takes its ramp's time
        extra = max(extra, t1 - t0)
    base = _horizon(ls.controller, ls.design) if ls.design is not None else ls.T_default
    T_default = max(ls.T_default, base + extra) if extra > 0 else ls.T_default
    E = ENVIRONMENT.unpack(ls.e)
    profile = (E["v0a"], E["v0b"], E["t1"], E["t2"]) if E["t2"] > E["t1"] else None
    final = _final_equilibrium(ls.plant_params, ls.n, target, profile, ls.cable) if profile else None
    return dataclasses.replace(ls, c=c, plant_eq=peq.x, depth=float(target), final_eq=final, T_default=T_default)


@dataclass
class Switch:
    """From time t [s] on, the loop runs the controller of `ls` (a bank member designed at another
    depth, or the same design with another reference); reset_integrator zeroes the LQI state w_e."""

    t: float
    ls: LoopSetup
    reset_integrator: bool = False


def build_schedule(ls: LoopSetup, switches=(), references=(), **setup_kw) -> list[Switch]:
    """Switch events in time order from switches [(t [s], depth [m], reset)] (a bank member designed at
    that depth, same controller, parameters and plant) and references [(t [s], depth [m], ramp [s])]
    (an LQI reference change, applied to the design active at that time: after a switch, to the new
    controller). setup_kw: the options of setup() for the bank members (u_limit, eps, profile ...)."""
    timeline = sorted([(float(t), 0, float(d), r) for t, d, r in switches]
                      + [(float(t), 1, float(d), float(rp)) for t, d, rp in references])
    events, current = [], ls
    for t, kind, d, extra in timeline:
        if not (math.isfinite(t) and math.isfinite(d)):
            raise ParameterError(f"schedule entries need finite times [s] and depths [m], got t = {t}, depth = {d}")
        if kind == 0:
            current = setup(ls.design_params, ls.n, ls.controller, plant=ls.plant_params, depth=d, cable=ls.cable,
                            **setup_kw)
            events.append(Switch(t, current, bool(extra)))
        else:
            if not (math.isfinite(extra) and extra >= 0):
                raise ParameterError(f"a reference ramp must last >= 0 s, got {extra}")
            # the reference's value at t (a ramp still running, or ended, counts): a chained ramp starts where
            # the previous one is, not at its start
            C = CONTROLLER_DATA.unpack(current.c)
            start = float(C["r"][0] + C["r_slope"] * min(max(t - C["t_r0"], 0.0), max(C["t_r1"] - C["t_r0"], 0.0)))
            current = (with_reference(current, start, (d - start) / extra, t, t + extra) if extra > 0
                       else with_reference(current, d))
            events.append(Switch(t, current))
    return events


def initial_state(ls: LoopSetup, w0, x_plant: np.ndarray | None = None) -> np.ndarray:
    """Loop state at t = 0: the plant at x_plant (default: the setup's starting state) plus w0 (4,) [rad, rad/s]
    on (x_n, x_{n+1}, xd_n, xd_{n+1}); the controller's own states as it declares them (observer at
    the CEP, integrator at 0)."""
    w0 = np.asarray(w0, float)
    if w0.shape != (4,):
        raise ParameterError(f"w0 needs 4 values (x_n, x_n+1 [deg], xd_n, xd_n+1 [deg/s]), got {w0.size}")
    if not np.all(np.isfinite(w0)):
        raise ParameterError(f"w0 must be finite, got {np.degrees(w0).tolist()} (deg, deg/s)")
    start = ls.x_start if ls.x_start is not None else ls.plant_eq
    x = with_deviation(start if x_plant is None else x_plant, ls.n, w0)
    return np.concatenate([x, ls.controller.initial(ls.data)])
