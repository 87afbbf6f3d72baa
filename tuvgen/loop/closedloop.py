"""The closed loop (plant, observer, feedback law, saturation) as one CasADi SX expression.

The generated model functions are SX functions: calling them on SX symbols inlines their
expressions, so the whole loop becomes one expression graph that the engine integrates in
generated C with no Python per step.

Loop state s = (x_plant (2n+2), observer states, law states) in that order (the controller's
declaration, tuvgen.loop.controllers). The controller runs the nominal n = 1 design (its x*, u*,
gains: the controller data c, tuvgen.loop.vectors.CONTROLLER_DATA) with its own parameter vector
pc; the plant has its own parameters pp (a steady current among them), whose v0 and dv0/dt, the
tow point's heave z0, z0dot, z0ddot and a slow gust g(t) of the current follow the environment e
(tuvgen.loop.vectors.ENVIRONMENT): the plant's surface current is c0 + g(t), taken quasi-steadily (the
derivation has no dc0/dt term, the added mass and pressure force of accelerating water: the gusts of
tuvgen.sea.Gusts are slow, periods of minutes against the vehicle's seconds). The controller's model sees
still water and a steady tow point. u = sat(u* + v) clips the total wing angle
to +-u_limit; the observer is fed the input actually applied.

The waves' own water motion (a plant of model option water=moving, --wave-kinematics): the water's velocity and
acceleration at every force point enter the plant's ode_w, tension_w and flow_w, from a series about a reference
point per rigid group of points (the vehicle's three share one) whose time coefficients are signal channels of
the adaptive engine after ENVIRONMENT in e (tuvgen.sea.kinematics: series_nodes, series_expression), the
heading's sign and the references after the plant's parameters in pp. Why this way: the sum over the sea's
harmonics is done once per run, on the signal's node grid, in numpy (all 200 harmonics), so a right-hand side
evaluates only the interpolated coefficients and a short polynomial in each point's offset from its reference
(its depth and position from the state, the heave and surge: an exact Jacobian through the points), instead of
an exponential, a sine and a cosine per harmonic and point (that direct sum cost 11-22x a 300 s run of C2, the
series about 2x: BENCHMARKS_WAVES.md); the
series of the entire function is exact to 1e-10 within metres (tests/test_wave_kinematics.py), its truncation
bounded (series_bound). One realisation drives the heave and the water, the same signal machinery.
"""
from __future__ import annotations

import casadi as ca

from tuvgen.loop import controllers as _controllers
from tuvgen.loop.observers.base import LoopContext
from tuvgen.loop.vectors import CONTROLLER_DATA, ENVIRONMENT, with_parameters
from tuvgen.model.loader import (DEFAULT_CABLE, FUNCTION_GROUPS, WATER_FUNCTIONS, derive_on_first_use, load_model,
                                 parse_cable)
from tuvgen.model.options import design_option, has_water_inputs, option_tag
from tuvgen.sea.kinematics import loop_sizes as water_sizes
from tuvgen.sea.kinematics import point_groups, series_expression
from tuvgen.model.params import INDEX
from tuvgen.model.state import attitude_index, state_size


def v0_profile(t, v0a, v0b, t1, t2):
    """Smooth ramp v0a -> v0b on [t1, t2] (C1 cubic), and its derivative; v0a before, v0b after."""
    T = ca.fmax(t2 - t1, 1e-9)
    s = ca.fmin(ca.fmax((t - t1) / T, 0), 1)
    v = v0a + (v0b - v0a) * (3 * s ** 2 - 2 * s ** 3)
    inside = ca.logic_and(t > t1, t < t2)
    dv = ca.if_else(inside, (v0b - v0a) * (6 * s - 6 * s ** 2) / T, 0)
    return v, dv


def plant_params_at(pp, t, E, z=None, g=None):
    """The plant's parameters at t (SX): pp with the towing profile v0(t), dv0/dt of the environment E, the
    tow point's heave z = (z0, z0dot, z0ddot) and the gust g [m/s] of the surface current (default: E's).

    The gust is added to the surface current c0 quasi-steadily: the derivation has no dc0/dt (added-mass or
    Froude-Krylov force of accelerating water) term, so gust_dot and gust_ddot do not enter; the gusts are
    slow (tuvgen.sea.Gusts: periods of minutes) against the vehicle's dynamics (seconds). The continuous loop
    (build) and the sampled one (tuvgen.hardware.sampled) both take the plant's parameters from here."""
    v0, dv0 = v0_profile(t, E["v0a"], E["v0b"], E["t1"], E["t2"])
    # the ship's surge at the tow point is a towing-speed signal: v0 + dx_s/dt, dv0/dt + d2x_s/dt2
    v0, dv0 = v0 + E["surge_dot"], dv0 + E["surge_ddot"]
    z = (E["z0"], E["z0dot"], E["z0ddot"]) if z is None else z
    g = E["gust"] if g is None else g
    return with_parameters(pp, v0=v0, v0dot=dv0, z0=z[0], z0dot=z[1], z0ddot=z[2], c0=pp[INDEX["c0"]] + g)


def build(n: int, controller, cable: str = DEFAULT_CABLE) -> ca.Function:
    """The closed-loop right-hand side of an order-n plant with the cable model `cable` (the dissertation's
    by default; tuvgen.model.loader.parse_cable) under `controller` (name or Controller):

    rhs(s, t, pp, pc, c, e) -> (sdot, u_applied, y, aux), aux = (attitude [rad], min local v_x over
    the plant's force points [m/s], x_hat (4), link tensions (n) [N]): the layout
    vectors.sample_layout(n) without u and y. The tensions share the model's accelerations with
    sdot (common subexpressions), so they cost little beside it."""
    ctrl_def = _controllers.get(controller)
    cable = parse_cable(cable)
    # SX functions: calling them on SX inlines the expressions; another cable option is derived on demand
    # the model's functions only (not its Jacobians: derived on demand, those of n = 20 are ~3x the model's code;
    # T^-1 exists for n = 1 only, and the loop takes it from the controller's model)
    water = has_water_inputs(cable)
    plant = load_model(n, backend="vm", cable=cable, functions=[f for f in FUNCTION_GROUPS["model"] if f != "Tinv"]
                       + (list(WATER_FUNCTIONS) if water else []), generate=derive_on_first_use(cable)).f
    design = design_option(cable)  # the observer's n = 1 model shares the plant's physics options
    ctrl = load_model(1, backend="vm", cable=design, generate=derive_on_first_use(design)).f
    nx = state_size(n)
    ns = nx + ctrl_def.extra_states
    s = ca.SX.sym("s", ns)
    t = ca.SX.sym("t")
    n_p = plant["ode"].size1_in(2)
    # water=moving: the heading's sign and the groups' reference points follow the plant's parameters in pp, the
    # groups' series coefficients (signal channels) follow the environment in e (tuvgen.sea.kinematics)
    n_loads = plant["water_points"].size2_out(0) - 2 if water else 0
    lumped = cable.split(",")[1] == "lumped"
    n_pp, n_e = water_sizes(n_loads, lumped) if water else (0, 0)
    pp = ca.SX.sym("pp", n_p + n_pp)
    pc = ca.SX.sym("pc", n_p)
    c, C = CONTROLLER_DATA.sym("c")
    e = ca.SX.sym("e", ENVIRONMENT.size + n_e)
    E = ENVIRONMENT.unpack(e[:ENVIRONMENT.size])
    x = s[:nx]
    xo = s[nx:nx + ctrl_def.observer.size]
    xl = s[nx + ctrl_def.observer.size:]
    pp_t = plant_params_at(pp[:n_p], t, E)
    y = plant["output"](x, pp_t)
    ctx = LoopContext(n, x, y, t, pp_t, pc, C, plant, ctrl)
    x_hat = ctrl_def.observer.estimate(xo, ctx)
    ctx.x_hat = x_hat
    lim = C["u_limit"]
    u = ca.fmin(ca.fmax(C["u_star"] + ctrl_def.law.input(x_hat, xl, ctx), -lim), lim)
    if water:  # the water's motion at every force point, from the state's point positions and t (module docstring)
        w = series_expression(plant["water_points"](x, pp_t), E["z0"], E["surge"], pp[n_p], pp[n_p + 1:],
                              e[ENVIRONMENT.size:], point_groups(n_loads, lumped))
        ode, ten, flow = (plant["ode_w"](x, u, pp_t, w), plant["tension_w"](x, u, pp_t, w)[0],
                          plant["flow_w"](x, pp_t, w))
    else:
        ode, ten, flow = plant["ode"](x, u, pp_t), plant["tension"](x, u, pp_t)[0], plant["flow"](x, pp_t)
    sdot = ca.vertcat(ode, ctrl_def.observer.derivative(xo, x_hat, u, ctx), ctrl_def.law.derivative(xl, ctx))
    tension = ten
    aux = ca.vertcat(x[attitude_index(n)], ca.mmin(flow), x_hat, tension)
    tag = ctrl_def.name.replace("-", "_") + option_tag(cable)
    return ca.Function(f"cl_n{n}_{tag}_rhs", [s, t, pp, pc, c, e], [sdot, u, y, aux],
                       ["s", "t", "pp", "pc", "c", "e"], ["sdot", "u", "y", "aux"])
