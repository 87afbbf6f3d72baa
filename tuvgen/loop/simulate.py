"""Closed-loop runs: simulate one, or a batch on both cores, and assemble their SimResults."""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from tuvgen import defaults
from tuvgen.errors import ParameterError
from tuvgen.loop.adaptive import environment_signal
from tuvgen.loop.engine import Simulator
from tuvgen.loop.record import (
    RunRecord,
    Segments,
    criterion_text,  # (re-exported too: its home was here)
    result,
    segment_data,
)
from tuvgen.loop.result import SimResult
from tuvgen.loop.setup import LoopSetup, initial_state
from tuvgen.loop.vectors import CONTROLLER_DATA, ENVIRONMENT
from tuvgen.model.state import attitude_index, deviation_index, state_size

ON_SLACK = {
    "stop": "end the run at the first slack cable link (status 'invalid physics')",
    "continue": "integrate the rigid-link equations on, as the dissertation does, and flag the run invalid",
}


def check_horizon(T: float) -> float:
    T = float(T)
    if not (math.isfinite(T) and 0 < T <= defaults.HORIZON_MAX):
        raise ParameterError(f"--T must be a horizon > 0 s and at most {defaults.HORIZON_MAX:g} s, got {T:g}")
    return T


RULES = {"tol": defaults.CONVERGENCE_TOL, "finish": "simulate", "stop_on_failure": False, "on_slack": "stop"}


def _rules(given: dict) -> tuple:
    """(tol, finish, stop_on_failure, on_slack) from simulate's keyword rules (RULES: their defaults), an unknown
    name refused."""
    unknown = sorted(set(given) - set(RULES))
    if unknown:
        raise ParameterError(f"simulate: unknown option(s) {', '.join(unknown)}; known: schedule, workers, x_plant, "
                             f"progress, heave, gusts, series, {', '.join(RULES)}")
    r = {**RULES, **given}
    return r["tol"], r["finish"], r["stop_on_failure"], r["on_slack"]


def simulate(sim: Simulator, ls: LoopSetup, w0, T: float | None = None, *, schedule=(), x_plant=None,
             progress=None, heave=None, gusts=None, **rules) -> SimResult:
    """Run one closed loop from w0 (4,) [rad, rad/s] to T [s] (default ls.T_default); schedule: Switch
    events. Never raises for a diverging run (it is a failed result with its reason).
    rules (keywords, RULES their defaults): tol, the convergence tolerance on max|x(T) - x_eq| (rad, rad/s);
    finish: "simulate" integrates to T; "predict" ends the integration near the end equilibrium and
    predicts the state at T linearly (studies). stop_on_failure: end the run once the attitude limit
    is passed (the outcome is the same, the series shorter). on_slack: "stop" ends the
    run at the first slack cable link (status "invalid physics": a rigid-link cable cannot represent
    it); "continue" integrates the rigid-link equations on (the dissertation's model, which ignores
    tension) and flags the result invalid (valid False, the slack in `validity`).
    x_plant: the plant's starting state before w0 (default the setup's). progress: callable(seconds integrated).
    heave: None (a steady
    tow point) or a tuvgen.sea.Heave, the tow point's vertical motion (a steady current is the plant's:
    its parameters c0, c1, e.g. Params.perturbed(current=...)). gusts: None (a steady current) or a
    tuvgen.sea.Gusts, slow fluctuations g(t) added to the plant's surface current c0 (quasi-steadily: no
    dc0/dt force; the caller may refuse gusts that reach the towing speed, Gusts.check_against_tow). A
    heave or gusts (even of zero amplitude) make it a run at sea: success is holding on to T ("held at sea"),
    the metrics are taken after the longer build-up, and it needs finish "simulate" and an error-controlled
    method (the adaptive engine drives them as its time signal)."""
    return simulate_batch(sim, ls, [w0], T, schedule=schedule, x_plant=x_plant, progress=progress,
                          heave=None if heave is None else [heave], gusts=None if gusts is None else [gusts],
                          **rules)[0]


def simulate_batch(sim: Simulator, ls: LoopSetup, W0, T: float | None = None, *, schedule=(),
                   workers: int | None = None, x_plant=None, progress=None, heave=None, gusts=None,
                   series: bool = True, **rules) -> list[SimResult]:
    """Many runs of one loop on both cores: initial deviations W0 (B, 4) [rad, rad/s]; heave: None or one
    tuvgen.sea.Heave per run (a list of B; None entries: a steady tow point); gusts: None or one
    tuvgen.sea.Gusts per run (a list of B; None entries: a steady current). series False: each result keeps
    only the last sample of its time series (every summary number the same: status, metrics, to_dict), so that
    a large batch does not hold ~3.6 MB a 431 s run; the series are what a CSV, a plot or a data set needs.
    rules: simulate's (tol, finish, stop_on_failure, on_slack; RULES); workers: threads (default all cores).
    The same as run_plan(plan(sim, ls, T, schedule=schedule, x_plant=x_plant, **rules), W0, ...)."""
    return run_plan(plan(sim, ls, T, schedule=schedule, x_plant=x_plant, **rules), W0, workers=workers,
                    progress=progress, heave=heave, gusts=gusts, series=series)


@dataclass(frozen=True, eq=False)
class Plan:
    """What every batch of one loop shares, checked and made once (plan), for run_plan: the simulator and setup,
    the horizon T [s], the rules (tol, finish, stop_on_failure, on_slack), the schedule and the starting state
    x_plant (None: the setup's), the segments (segments) as the engine and the record pass take them, the
    linear tail's finish (None: to T), the plant and design vectors, the runs' inputs template, and in made (filled
    by the runs): the criterion in words by at_sea (True / False), the still water's inputs ("still": water_inputs
    without a heave) and the starting accumulator of a zero w0 ("acc0")."""

    sim: Simulator
    ls: LoopSetup
    T: float
    rules: tuple
    schedule: tuple
    x_plant: object
    segs: list
    run_segs: list
    seg_data: Segments
    fin: tuple | None
    pp: np.ndarray
    pc: np.ndarray
    template: dict
    made: dict = field(default_factory=dict, compare=False, repr=False)


def plan(sim: Simulator, ls: LoopSetup, T: float | None = None, *, schedule=(), x_plant=None, **rules) -> Plan:
    """The checked Plan of batches of one loop (simulate_batch's arguments but the runs' own: W0, heave, gusts,
    and how they are run); a study makes it once per loop and runs each level's batch on it (run_plan)."""
    tol, finish, stop_on_failure, on_slack = _rules(rules)
    if finish not in ("simulate", "predict"):
        raise ParameterError(f"finish must be simulate or predict, got {finish!r}")
    if isinstance(tol, bool) or not isinstance(tol, (int, float)) or not (math.isfinite(tol) and tol > 0):
        raise ParameterError(f"tol (the convergence tolerance on max|w(T)| [rad, rad/s]) must be > 0, got {tol!r} "
                             f"(default {defaults.CONVERGENCE_TOL:g})")
    if on_slack not in ON_SLACK:
        raise ParameterError(f"on_slack must be one of {', '.join(ON_SLACK)}, got {on_slack!r}", field="on_slack")
    if sim.controller is not ls.controller or sim.n != ls.n or sim.cable != ls.cable:
        raise ParameterError(f"the simulator is for n = {sim.n}, {sim.controller.name}, cable {sim.cable}; the setup for "
                             f"n = {ls.n}, {ls.controller.name}, cable {ls.cable}")
    T = check_horizon(ls.T_default if T is None else T)
    check_schedule(ls, schedule, T)
    segs = segments(sim, ls, schedule)
    return Plan(sim, ls, T, (tol, finish, stop_on_failure, on_slack), tuple(schedule), x_plant, segs,
                [(t, c, r) for t, c, r, _ in segs],  # one list for every batch: the engine derives its events once
                segment_data(segs), _finish(sim, segs) if finish == "predict" else None, ls.plant_params.vector(),
                ls.design_params.vector(), inputs_template(ls, T, schedule, finish, x_plant, on_slack))


def run_plan(p: Plan, W0, *, workers: int | None = None, progress=None, heave=None, gusts=None,
             series: bool = True) -> list[SimResult]:
    """simulate_batch's runs of W0 (B, 4) [rad, rad/s] (heave, gusts: one per run or None) on a Plan."""
    sim, ls, T, x_plant, pp, pc = p.sim, p.ls, p.T, p.x_plant, p.pp, p.pc
    tol, finish, stop_on_failure, on_slack = p.rules
    W0 = np.atleast_2d(np.asarray(W0, float))
    if W0.size == 0:  # no runs asked: no results
        return []
    heaves = [None] * len(W0) if heave is None else list(heave)
    if len(heaves) != len(W0):
        raise ParameterError(f"heave: one per run, got {len(heaves)} for {len(W0)} runs")
    gustss = [None] * len(W0) if gusts is None else list(gusts)
    if len(gustss) != len(W0):
        raise ParameterError(f"gusts: one per run, got {len(gustss)} for {len(W0)} runs")
    check_build_up(T, heaves, gustss)
    if finish == "predict" and any(h is not None for h in heaves):
        raise ParameterError("a heaving tow point never lets the loop settle: integrate to T (finish='simulate')")
    if finish == "predict" and any(g is not None for g in gustss):
        raise ParameterError("gusts of the current never let the loop settle: integrate to T (finish='simulate')")
    signals = {}  # one node set per distinct (heave, gusts): a batch often shares one (a record, a swell)

    waters = {}  # (pp, wave channels, radius check) per distinct heave: a batch often shares one (2.8 MB a 431 s run)

    def water(h):
        if h is None:  # the still water's: the plan's, made once for its batches
            if "still" not in p.made:
                p.made["still"] = water_inputs(sim, ls, pp, None, T)
            return p.made["still"]
        if id(h) not in waters:
            waters[id(h)] = water_inputs(sim, ls, pp, h, T)
        return waters[id(h)]

    def signal(h, g, waves):
        key = (id(h), id(g))
        if key not in signals:
            signals[key] = environment_signal(T, h, g, waves=waves)
        return signals[key]
    if "acc0" not in p.made:  # the starting accumulator but the plant's deviation: once for the plan's batches
        p.made["acc0"] = _acc0(sim, ls, np.zeros(4), x_plant)
    acc0 = _acc0s(sim, ls, W0, x_plant, p.made["acc0"])
    jobs = [{"acc0": acc0[i], "pp": wi[0], "pc": pc, "e": ls.e, "segments": p.run_segs,
             "finish": p.fin, "signal": signal(h, g, wi[1])}
            for i, h, g, wi in ((i, h, g, water(h)) for i, (h, g) in enumerate(zip(heaves, gustss)))]
    seg_data, template, described, crits = p.seg_data, p.template, {}, p.made  # crits: the criterion by at_sea

    def post(i, traj, samp, pred, info):
        rec = run_record(sim, seg_data, traj, samp, T, tol, pred,
                         run_inputs(template, W0[i], heaves[i], gustss[i], described), info)
        sea = rec.at_sea
        if sea not in crits:
            crits[sea] = criterion_text(tol, T, sim.steps, on_slack, sea)
        check = water(heaves[i])[2]
        if check is None:
            return result(rec, series=series, criterion=crits[sea])
        # the water's series radius is checked on the whole run, also when the batch keeps its last sample only
        note = check(result(rec, criterion=crits[sea]))
        res = result(rec, series=series, criterion=crits[sea])
        if note:  # the water's series left the radius it is bounded for: outside the model's validity, as a slack link
            res.validity = note if res.validity is None else f"{res.validity}; {note}"
        return res
    return sim.run_many(jobs, T, stop_on_failure=stop_on_failure, workers=workers, post=post, progress=progress,
                        stop_on_slack=on_slack == "stop")


def water_inputs(sim: Simulator, ls: LoopSetup, pp: np.ndarray, heave, T: float):
    """(the loop's plant vector, the wave channels' signal or None, a check of the run's result or None:
    series_radius_check) of one run: pp itself for a loop without the
    water's motion; for a water loop (model option water=moving) pp with the heading's sign and the groups'
    reference points after it (the points at the plant's starting state), and the groups' series coefficients on
    the heave's node grid (tuvgen.sea.kinematics.series_nodes: the same realisation as the heave; None, the water
    at rest, without a sea). A heave asking for its kinematics on a loop without them is refused (its water would
    silently stay at rest), and so is a sea whose series the truncation bound refuses."""
    from tuvgen.model.options import has_water_inputs
    from tuvgen.sea import kinematics as kin
    if not has_water_inputs(sim.cable):
        if getattr(heave, "kinematics", None) is not None:
            raise ParameterError("the sea's water motion needs a plant of the water's motion (model option "
                                 "water=moving, which kinematics adds to cable)", field=("kinematics", "cable"))
        return pp, None, None
    from tuvgen.model.loader import load_model
    m = load_model(ls.n, cable=ls.cable, functions=["water_points"], generate=True)
    x = ls.x_start if ls.x_start is not None else ls.plant_eq
    r = m.call("water_points", np.asarray(x, float), ls.plant_params.vector())[0]
    groups = kin.point_groups(r.shape[1] - 2, ls.cable.split(",")[1] == "lumped")
    refs = kin.group_references(r, groups)
    field = kin.field_of(heave, float(ls.plant_params.values["g"]))
    s = kin.HEADINGS[field.heading] if field is not None else -1.0
    out = np.concatenate([pp, [s], refs.ravel()])
    if field is None:
        return out, None, None
    radius = kin.series_radius(heave, T)
    deepest = float(refs[:, 1].max()) + radius
    if deepest >= field.depth:  # below the seabed the cosh/sinh law mirrors the field: no water there
        raise ParameterError(f"[sea] depth {field.depth:g} m: the run's force points reach {deepest:.3g} m (the deepest "
                             f"at {refs[:, 1].max():.3g} m and the run's radius {radius:.3g} m), at or below the "
                             f"seabed; give the water's depth, deeper than the cable and vehicle, or leave it out "
                             f"for deep water")
    bound = kin.series_bound(field, refs, radius)
    if not bound <= kin.SERIES_TOL:  # NaN refused too
        raise ParameterError(f"kinematics: the water's series about the force points (the shallowest at "
                             f"{refs[:, 1].min():.3g} m) is bounded by {bound:.2g} of its motion within {radius:.3g} m "
                             f"(the heave, surge and {kin.SERIES_MARGIN:g} m), at most {kin.SERIES_TOL:g}: cable nodes "
                             f"near the surface need fewer segments (n), a longer period (irregular HS:TP or regular A:T) or "
                             f"a deeper vehicle", field=("kinematics", "n", "irregular", "regular"))
    dt = heave.node_dt()
    return out, (dt, kin.series_nodes(field, refs, T, dt)), lambda res: series_radius_check(
        m, ls, refs, groups, res, lambda offset: kin.series_bound(field, refs, radius - kin.SERIES_MARGIN + offset))


def series_radius_check(m, ls: LoopSetup, refs, groups, res, bound_at) -> str | None:
    """None, or how a run's force points moved further from their references (every 0.1 s) than the water's series
    is bounded for: beyond SERIES_MARGIN (checked before the run) the bound is taken again at the offset they
    reached, bound_at(offset [m]) (the heave and surge beside it), against SERIES_TOL: a depth change of metres
    keeps a bounded series, which the margin alone would flag."""
    from tuvgen.sea.kinematics import SERIES_MARGIN, SERIES_TOL
    if res.x is None or len(res.t) == 0:
        return None
    X = np.asarray(res.x, float)[::5]  # every 0.1 s (the points move smoothly beside a margin of metres)
    fn = m.f["water_points"].map(X.shape[0])
    r = np.array(fn(X.T, ls.plant_params.vector())).reshape(2, X.shape[0], len(groups))
    g = np.asarray(groups)
    d = np.hypot(r[0] - refs[g, 0][None, :], r[1] - refs[g, 1][None, :])
    k = np.unravel_index(int(np.argmax(d)), d.shape)
    if d[k] <= SERIES_MARGIN:
        return None
    bound = bound_at(float(d[k]))
    if bound <= SERIES_TOL:
        return None
    return (f"the water's motion: a force point moved {d[k]:.3g} m from its series reference at t = "
            f"{res.t[5 * k[0]]:.4g} s, where the wave kinematics' series is bounded by {bound:.2g} of the motion "
            f"only (at most {SERIES_TOL:g})")


def check_schedule(ls: LoopSetup, schedule, T: float) -> None:
    """A schedule means what it says within the horizon T [s]: a switch or reference change at or after T, or a
    reference ramp (or towing-speed ramp) ending after T, would be judged as if it had happened; refused."""
    for sw in schedule:
        if sw.t >= T:
            raise ParameterError(f"schedule event at t = {sw.t:g} s is at or after the horizon T = {T:g} s (it would "
                                 f"never happen, and the run would be judged against it); make T longer than "
                                 f"{sw.t:g} s or the event earlier")
    for one in [ls] + [sw.ls for sw in schedule]:
        t_r1 = float(CONTROLLER_DATA.get(one.c, "t_r1"))
        if t_r1 > T:
            raise ParameterError(f"a reference ramp ends at t = {t_r1:g} s, after the horizon T = {T:g} s (its target "
                                 f"would never be reached); make T longer or the ramp shorter")
    t2 = float(ENVIRONMENT.get(ls.e, "t2"))
    if t2 > T:
        raise ParameterError(f"the towing-speed profile ends at t = {t2:g} s, after the horizon T = {T:g} s; make T "
                             f"longer than {t2:g} s")


def check_build_up(T: float, heaves=(), gustss=()) -> None:
    """A sea whose build-up [s] reaches the horizon T [s] never arrives: the run would be judged 'held at sea' in
    a sea it never met; refused."""
    for sig in [*heaves, *gustss]:
        if sig is not None and float(getattr(sig, "build_up", 0.0)) >= T:
            raise ParameterError(f"the sea's build-up of {sig.build_up:g} s reaches the horizon T = {T:g} s: the run "
                                 f"would end before the sea arrived; give a build-up shorter than T (e.g. two periods)")


def segments(sim: Simulator, ls: LoopSetup, schedule) -> list:
    """[(start time [s], controller data, reset?, LoopSetup)] from the schedule, the first at 0."""
    segs = [(0.0, ls.c, False, ls)]
    for sw in sorted(schedule, key=lambda s: s.t):
        if not (math.isfinite(sw.t) and sw.t > 0):  # (RK4's chunk grid is checked by its engine, run_one)
            raise ParameterError(f"switch time {sw.t:g} s must be > 0")
        if sw.ls.controller is not ls.controller or sw.ls.n != ls.n:
            raise ParameterError("a schedule switches gains of one controller type on one plant")
        segs.append((float(sw.t), sw.ls.c, sw.reset_integrator, sw.ls))
    return segs


def _acc0(sim, ls, w0, x_plant):
    s0 = initial_state(ls, w0, x_plant)
    return sim.acc.pack(s=s0, t=0.0, peak_attitude=abs(s0[attitude_index(ls.n)]), min_vx=np.inf,
                        min_tension=np.inf, max_tension=-np.inf, max_tow_tension=-np.inf)


def _acc0s(sim, ls, W0, x_plant, base=None) -> np.ndarray:
    """[_acc0(sim, ls, w, x_plant) for w in W0] as one (B, accumulator size) array, the same numbers: the first
    run's made by _acc0 (initial_state's checks, the controller's own states, the same for every run), the others
    its copies with their own plant state (initial_state's sum, start + w0 on the deviated states, row by row).
    base: None or _acc0 of a zero w0 (a Plan's: every row of a batch of several is its copy with its own plant
    state, the first too)."""
    if W0.ndim != 2 or W0.shape[1] != 4 or not np.isfinite(W0).all():
        return np.array([_acc0(sim, ls, w, x_plant) for w in W0]).reshape(len(W0), sim.acc.size)  # its errors
    A = np.repeat((_acc0(sim, ls, W0[0], x_plant) if base is None or len(W0) == 1 else base)[None, :], len(W0), 0)
    if len(W0) > 1:
        start = ls.x_start if ls.x_start is not None else ls.plant_eq
        x = np.array(start if x_plant is None else x_plant, float)
        s, nx = sim.acc.slice("s"), x.size
        X = np.repeat(x[None, :], len(W0), axis=0)
        X[:, deviation_index(ls.n)] += W0
        A[:, s.start:s.start + nx] = X
        A[:, sim.acc.slice("peak_attitude")] = np.abs(X[:, [attitude_index(ls.n)]])
    return A


def _finish(sim, segs):
    """(x_end, t_quiet) for predict_tail: the end equilibrium, and the time after which nothing changes
    (the last switch, the end of the towing-speed ramp and of a reference ramp)."""
    end_ls = segs[-1][3]
    t_quiet = max([segs[-1][0]] + [s[3].t_quiet for s in segs])
    return end_ls.end_equilibrium, t_quiet


def inputs_template(ls: LoopSetup, T, schedule, finish, x_plant, on_slack) -> dict:
    """What a batch of runs was asked, the same for each (run_inputs adds a run's own w0, heave, gusts): echoed in
    its JSON (README, "JSON output")."""
    p = ls.design_params
    pl = ls.plant_params.values
    E = ENVIRONMENT.unpack(ls.e)
    d = ls.design.weights if ls.design else {}
    return {"params": p.label, "params_digest": p.digest(), "case": p.case,
            "plant_params_digest": ls.plant_params.digest(), "plant_notes": list(ls.plant_params.notes),
            "n": ls.n, "controller": ls.controller.name, "w0_deg": None, "T": float(T),
            "design_depth": float(CONTROLLER_DATA.get(ls.c, "y_star")[0]),
            "u_limit_deg": math.degrees(float(CONTROLLER_DATA.get(ls.c, "u_limit"))),
            "towing": ({"v0a": E["v0a"], "v0b": E["v0b"], "t1": E["t1"], "t2": E["t2"]}
                       if E["t2"] > E["t1"] else {"v0": float(E["v0a"])}),
            "schedule": [{"t": sw.t, "target_depth": sw.ls.depth, "reset_integrator": sw.reset_integrator}
                         for sw in sorted(schedule, key=lambda s: s.t)],
            "design": {k: (np.asarray(v).tolist() if not np.isscalar(v) else v) for k, v in d.items()},
            "design_digest": ls.design_digest,
            "initial": ls.initial if x_plant is None else "given", "finish": finish, "on_slack": on_slack,
            "cable": ls.cable, "current": {"c0": float(pl.get("c0", 0.0)), "c1": float(pl.get("c1", 0.0))},
            "heave": None, "gusts": None}


def run_inputs(template: dict, w0, heave=None, gusts=None, described=None) -> dict:
    """One run's inputs: the batch's template (inputs_template) with its w0 (4,) [rad, rad/s], heave and gusts
    (described: a dict id -> describe() shared by a batch, so that a shared record is described once)."""
    d = dict(template)
    d["w0_deg"] = [math.degrees(v) for v in np.asarray(w0, float).tolist()]
    if heave is None and gusts is None:  # still water (a study's run)
        return d
    for k, sig in (("heave", heave), ("gusts", gusts)):
        if sig is not None:
            if described is None:
                d[k] = sig.describe()
            else:
                if id(sig) not in described:
                    described[id(sig)] = sig.describe()
                d[k] = dict(described[id(sig)])  # a run's own copy
    return d


def run_record(sim: Simulator, segs: Segments, traj, samp, T, tol, predicted, inputs, info) -> RunRecord:
    """The RunRecord of one run of sim (tuvgen.loop.record: every engine's, judged by its classify and metrics)."""
    return RunRecord(traj, samp, sim.acc, sim.samples, info, segs, float(T), tol, sim.t_tol, sim.steps, segs.u_limit,
                     state_size(sim.n), inputs, predicted)
