"""Maximum allowable initial deviation id_max (Tables 5.1 and 7.1): python -m tuvgen.idmax.

Two steps (control.md): step 1 raises id1 = id2 = 0.1, 0.2, ... deg (deg/s) until one of the sign
patterns of w(0) = (+-id1, +-id1, +-id2, +-id2) fails, id1max being the last level that passed;
step 2 keeps id1 = id1max and raises id2 from id1max + 0.1 until a pattern fails. For n > 1 the
deviation is on (x_n, x_n+1, xd_n, xd_n+1), the other segments at their equilibrium.

search = "linear" is that definition, level by level (a level stops the step as soon as it
fails); "bisect" needs O(log) levels but assumes that success is monotone in the level, which is
false for some loops: for C5 and C6 under the high-gain observer a level fails while larger ones
succeed, and bisection then reports (6.2, 6.7) and (3.7, 4.3) against the linear (3.1, 4.0) and
(1.9, 4.6) (BENCHMARKS_STUDIES.md). Use it for exploration only.
"""
from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor
from itertools import product

import numpy as np

from tuvgen.errors import ParameterError, TuvgenError
from tuvgen.loop import controllers as _controllers
from tuvgen.loop.result import Status
from tuvgen.studies.spec import as_params, at_sea, design_digest, run_spec, sea_text, spec_params


def patterns(id1: float, id2: float, kind: str = "16") -> list[tuple]:
    """Initial deviations (deg, deg, deg/s, deg/s). kind "16": every sign of (+-id1, +-id1, +-id2,
    +-id2); "4": the dissertation's wording (+-id1, +-id2) with w_n, w_n+1 of opposite signs and
    equal rates, as in its n = 5 example (0, .., -3.1, 3.1, 0, .., 3.2, 3.2)."""
    if kind == "16":
        return [(a * id1, b * id1, c * id2, d * id2) for a, b, c, d in product((1, -1), repeat=4)]
    if kind == "4":
        return [(-a * id1, a * id1, b * id2, b * id2) for a, b in product((1, -1), repeat=2)]
    raise ParameterError(f"kind must be 16 or 4 (the deviation patterns), got {kind!r}", field="kind")


def _search(ok, start: int, how: str, k_max: int) -> int:
    """Largest k >= start - 1 with ok(start..k) all true (linear), or the boundary by bisection."""
    if how == "linear":
        k = start
        while k <= k_max and ok(k):
            k += 1
        return k - 1
    lo, hi = start - 1, None  # ok(lo) holds by convention; find a failing hi by doubling
    step = 1
    while hi is None:
        k = lo + step
        if k > k_max:  # the doubling passed the ceiling: the ceiling itself decides (it was returned untested)
            if lo >= k_max:
                return lo
            if ok(k_max):
                return k_max
            hi = k_max
            break
        if ok(k):
            lo, step = k, step * 2
        else:
            hi = k
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if ok(mid):
            lo = mid
        else:
            hi = mid
    return lo


def id_max(ex, params="C2", n=1, controller="lq-state", *, step=0.1, search="linear", kind="16",
           max_level=20.0, sea=None, **spec_kw) -> dict:
    """Run the two-step search on executor `ex` for the vehicle `params` (Params or case name);
    returns the JSON-able result (id_max in deg, deg/s; depth range in m). sea: a tuvgen.sea.SeaState every
    run is in (None: still water; tuvgen.studies.spec.at_sea): under a moving tow point a run succeeds by
    holding on to T, so id_max is the largest deviation the vehicle recovers from in that sea."""
    params = as_params(params)
    spec_kw = {**spec_kw, **at_sea(sea)}
    _controllers.get(controller)
    if search not in ("linear", "bisect"):
        raise ParameterError(f"search must be linear or bisect, got {search!r}", field="search")
    runs = {"n": 0, "invalid": 0}
    first = {}  # (criterion, level) -> the first failing run
    k_max = int(round(max_level / step))
    lv = lambda k: round(k * step, 10)

    base = []  # [the search's run spec]: made at its first level

    def level_ok(id1, id2, valid_too):
        ws = patterns(id1, id2, kind)
        # every level's specs differ in w0 only (run_spec's other fields do not depend on it): one built and
        # validated for the search, the others its copies with their w0 as run_spec writes it (~0.2 ms a run)
        if not base:
            base.append(run_spec(params, n, controller, ws[0], **spec_kw))
        specs = [{**base[0], "w0_deg": [float(v) for v in w]} for w in ws]
        res = ex.run(specs, desc=f"{params.label} n={n} {controller} id=({id1:.1f},{id2:.1f})")
        runs["n"] += len(specs)
        if res and res[0].get("status") == Status.SETUP_FAILED.value:
            raise ParameterError(res[0]["reason"])
        runs["invalid"] += sum(1 for r in res if not r.get("valid", True))
        bad = [(s, r) for s, r in zip(specs, res) if not r["success"] or (valid_too and not r.get("valid", True))]
        if bad and (valid_too, id1, id2) not in first:
            s, r = bad[0]
            first[(valid_too, id1, id2)] = {"w0_deg": s["w0_deg"], "status": r.get("status"), "reason": r["reason"],
                                            "validity": r.get("validity")}
        return not bad

    def two_step(valid_too):
        k1 = _search(lambda k: level_ok(lv(k), lv(k), valid_too), 1, search, k_max)
        k2 = _search(lambda k: level_ok(lv(k1), lv(k), valid_too), k1 + 1, search, k_max) if k1 > 0 else 0
        fails = [first[key] for key in ((valid_too, lv(k1 + 1), lv(k1 + 1)), (valid_too, lv(k1), lv(k2 + 1)))
                 if key in first]
        return lv(k1), lv(max(k2, k1)), fails

    id1, id2, fails = two_step(False)  # the dissertation's criterion (the rigid-link model, tension ignored)
    # the same search, a run counting only if the cable also stayed in tension (most runs are in the store)
    id1v, id2v, fails_v = two_step(True) if runs["invalid"] else (id1, id2, [])
    spec0 = run_spec(params, n, controller, **spec_kw)
    out = {"params": params.label, "params_digest": params.digest(), "case": params.case, "n": n,
           "controller": controller, "id_max_deg": [id1, id2],
           "depth_range": depth_range(spec0, [id1, id2], kind) if id1 > 0 else [0.0, 0.0],
           "id_max_valid_deg": [id1v, id2v], "invalid_runs": runs["invalid"],
           "runs": runs["n"], "search": search, "patterns": kind, "step_deg": step,
           "plant_notes": spec0["plant"]["notes"], "initial": spec0["initial"], "on_slack": spec0["on_slack"],
           "cable": spec0["cable"], "design_digest": design_digest(params, spec_kw.get("design"))}
    out["first_failures"] = fails
    out["first_failures_valid"] = fails_v
    out["criterion"] = criterion_text(controller, sea)
    out["sea"] = None if sea is None else sea.describe()
    out["sea_text"] = sea_text(sea)
    return out


SIDE_BY_SIDE = 2  # in-process searches at a time (measured on 2 cores: 2 beat 1 by 30-40 % in wall time, 4 no more)


def id_max_many(ex, jobs, n=1, **kw) -> list[dict]:
    """id_max for several (case, controller) jobs, in the jobs' order. The searches run side by side: each is
    sequential in its levels, and one level (16 runs) leaves the cores idle while its main thread keys, stores
    and predicts tails, which another search's level fills (in-process SIDE_BY_SIDE at a time; on Dask all, to
    keep every worker busy). The store computes each run once whichever search asks first: the results are the
    one-after-the-other ones."""
    f = lambda j: id_max(ex, j[0], n, j[1], **kw)
    if len(jobs) == 1:
        return [f(j) for j in jobs]
    with ThreadPoolExecutor(len(jobs) if ex.client is not None else min(SIDE_BY_SIDE, len(jobs))) as pool:
        return list(pool.map(f, jobs))


def criterion_text(controller, sea=None):
    from tuvgen import defaults
    from tuvgen.loop.engine import engine_text
    from tuvgen.loop.controllers.nmpc import is_nmpc
    from tuvgen.loop.simulate import criterion_text as run_criterion
    if is_nmpc(controller):  # its own sampled loop (tuvgen.hardware.nmpc_loop), not the engine
        run = run_criterion(at_sea=sea is not None and sea.moving, steps=(
            "the NMPC's sampled loop at its rate, the plant by RK4 sub-steps of at most 1 ms, every solve on time"
            + ("" if sea is not None and sea.moving else "; once near the equilibrium the state at T is predicted "
               "by the sample map's linearisation (tuvgen.hardware.nmpc_tail)")))
    elif sea is not None and sea.moving:
        run = run_criterion(at_sea=True, steps=engine_text(controller=controller, method=defaults.MC_METHOD,
                                                             rtol=defaults.MC_RTOL, atol=defaults.MC_ATOL))
    else:
        run = run_criterion(steps=engine_text(controller=controller) + f"; once within {defaults.PREDICT_RADIUS:g} "
                            "(rad, rad/s) of the equilibrium the state at T is predicted by the loop's linearisation")
    return (f"all sign patterns succeed: {run}; id_max_deg by the dissertation's "
            "criterion (the rigid-link equations integrated on through a slack link), id_max_valid_deg counting "
            "a run only if every link also stayed in tension")


def depth_range(spec: dict, idm, kind="16") -> list[float]:
    """min, max over the sign patterns at id_max of y1(x_start + deviation) - y1(x_start) [m], on the
    plant of `spec` from its starting state (spec["initial"]: the plant's equilibrium, or the straight
    cable at the n = 1 CEP angle, the dissertation's reading 11)."""
    from tuvgen.loop.setup import starting_state
    from tuvgen.model.equilibrium import find_equilibrium
    from tuvgen.model.loader import DEFAULT_CABLE, derive_on_first_use, load_model
    from tuvgen.model.state import with_deviation
    nominal, plant = spec_params(spec)
    n = spec["n"]
    cable = spec.get("cable", DEFAULT_CABLE)
    eq = find_equilibrium(plant, n, spec["design_depth"], cable=cable, generate=derive_on_first_use(cable))
    eq1 = find_equilibrium(nominal, 1, spec["design_depth"])
    for e in (eq, eq1):
        if not e.success:
            raise TuvgenError(e.message)
    x0 = starting_state(spec.get("initial", "equilibrium"), n, eq.x, eq1.x)
    m = load_model(n, cable=cable, generate=derive_on_first_use(cable))  # the plant's own cable model
    pv = plant.vector()
    y0 = m.output(x0, pv)[0]
    d = [m.output(with_deviation(x0, n, np.radians(w)), pv)[0] - y0 for w in patterns(idm[0], idm[1], kind)]
    return [round(float(min(d)), 4), round(float(max(d)), 4)]
