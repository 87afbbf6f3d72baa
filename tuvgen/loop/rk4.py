"""The fixed-step RK4 engine's pieces: its default steps, its words, and one RK4 step of the loop as a CasADi
function (tuvgen.loop.engine.Simulator unrolls it into compiled chunks).

RK4: the loop is non-smooth (saturation) and mildly stiff; |lambda h| <= 0.5 at h = 5 ms is well inside
RK4's stability region. The observer's peaking needs 1 ms for accuracy, so observer runs take 1 ms for the
first 1 s (default_steps).
"""
from __future__ import annotations

import math

import casadi as ca

from tuvgen import defaults
from tuvgen.errors import ParameterError
from tuvgen.loop import controllers as _controllers
from tuvgen.loop.vectors import Layout, accumulator

MAX_RK4_STEPS = 2000  # RK4 steps per sample (each is unrolled into the compiled chunk: memory and compile time)


def check_rk4_step(h: float, sample: float = defaults.SAMPLE, name: str = "h") -> None:
    """Refuse an RK4 step so small that a sample needs more than MAX_RK4_STEPS of them (before anything is built)."""
    if isinstance(h, (int, float)) and math.isfinite(h) and h > 0 and sample / h > MAX_RK4_STEPS:
        raise ParameterError(f"step {name} = {h:g} s gives {sample / h:.3g} RK4 steps per {sample:g} s sample: at "
                             f"most {MAX_RK4_STEPS} ({name} >= {sample / MAX_RK4_STEPS:g} s)", field=name)


def default_steps(controller) -> tuple[float, float, float]:
    """(h_start [s], t_start [s], h [s]): the RK4 step for the first t_start seconds and after.

    The high-gain observer's peaking (attitude ~45 deg at 0.27 s from the C2 id_max deviation) needs
    a fine step: its peak is 42.45 deg at h = 5 ms, 44.83 at 2.5 ms, 45.01 at 1 ms against 45.09 in
    an independent reimplementation. Once the estimation error has decayed (real part of the error
    poles -70/s: a factor e^-70 after 1 s) the loop is smooth and 5 ms is as accurate as the plant
    needs (|lambda h| = 0.5 for the observer poles, well inside RK4's stability region). So observers
    with a peaking start run 1 ms for 1 s, then 5 ms; the others 5 ms throughout. tests/test_simulate.py
    checks both against a tight reference."""
    if _controllers.get(controller).observer.fine_start:
        return defaults.STEP_OBSERVER_START, defaults.OBSERVER_START_S, defaults.STEP
    return defaults.STEP, 0.0, defaults.STEP


def steps_text(h_start: float, t_start: float, h: float) -> str:
    if t_start > 0 and h_start != h:
        return f"RK4 h = {h_start * 1e3:g} ms for {t_start:g} s, then {h * 1e3:g} ms"
    return f"RK4 h = {h * 1e3:g} ms"


def engine_text(method: str | None = None, rtol: float | None = None, atol: float | None = None,
                controller=None) -> str:
    """The integration of a Simulator built with these options (defaults: defaults.METHOD, RTOL, ATOL), in words."""
    method = defaults.METHOD if method is None else method
    if method == "rk4":
        return steps_text(*default_steps(_controllers.get(controller or "lq-state")))
    name = {"rodas4": "Rodas4", "rodasp": "RODASP", "ros34pw2": "ROS34PW2", "dp5": "DP5", "tsit5": "Tsit5"}[method]
    return (f"{name} error-controlled, rtol {defaults.RTOL if rtol is None else rtol:g}, "
            f"atol {defaults.ATOL if atol is None else atol:g}")


def rk4_step(rhs: ca.Function, ns: int, h: float, aux_l: Layout) -> ca.Function:
    """One RK4 step of the loop, carrying t and the running extremes (attitude and flow at the step's
    end, link tensions at its start, where they share the first stage's accelerations):

    step(acc, pp, pc, c, e) -> acc_next, acc in the layout vectors.accumulator(ns)."""
    acc_l = accumulator(ns)
    acc, A = acc_l.sym("acc")
    pp = ca.SX.sym("pp", rhs.size1_in(2))
    pc = ca.SX.sym("pc", rhs.size1_in(3))
    c = ca.SX.sym("c", rhs.size1_in(4))
    e = ca.SX.sym("e", rhs.size1_in(5))
    s, t = A["s"], A["t"]
    f = lambda ss, tt: rhs(ss, tt, pp, pc, c, e)[0]
    k1, _, _, aux0 = rhs(s, t, pp, pc, c, e)
    ten = aux_l.unpack(aux0)["tension"]
    k2 = f(s + h / 2 * k1, t + h / 2)
    k3 = f(s + h / 2 * k2, t + h / 2)
    k4 = f(s + h * k3, t + h)
    s_next = s + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    _, _, _, aux = rhs(s_next, t + h, pp, pc, c, e)
    X = aux_l.unpack(aux)
    nxt = ca.vertcat(s_next, t + h, ca.fmax(A["peak_attitude"], ca.fabs(X["attitude"])), ca.fmin(A["min_vx"], X["min_vx"]),
                     ca.fmin(A["min_tension"], ca.mmin(ten)), ca.fmax(A["max_tension"], ca.mmax(ten)),
                     ca.fmax(A["max_tow_tension"], ten[0]))
    # common-subexpression elimination across the four stages and the inlined model functions (ode,
    # lie, T^-1 share most of their terms): 20-30 % fewer operations per step
    return ca.Function("rk4_step", [acc, pp, pc, c, e], [ca.cse(nxt)], ["acc", "pp", "pc", "c", "e"], ["acc_next"])


__all__ = ["MAX_RK4_STEPS", "check_rk4_step", "default_steps", "engine_text", "rk4_step", "steps_text"]
