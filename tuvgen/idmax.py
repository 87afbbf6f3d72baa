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

import argparse
import sys
from concurrent.futures import ThreadPoolExecutor
from itertools import product

import numpy as np

from tuvgen import closedloop as cl
from tuvgen.cli import add_model_options, dump_json, parse_n, run
from tuvgen.params import CASES, ParameterError
from tuvgen.sweep import SchedulerError, StoreError, add_sweep_options, executor_from_args, run_spec

PROG = "python -m tuvgen.idmax"


def patterns(id1: float, id2: float, kind: str = "16") -> list[tuple]:
    """Initial deviations (deg, deg, deg/s, deg/s). kind "16": every sign of (+-id1, +-id1, +-id2,
    +-id2); "4": the dissertation's wording (+-id1, +-id2) with w_n, w_n+1 of opposite signs and
    equal rates, as in its n = 5 example (0, .., -3.1, 3.1, 0, .., 3.2, 3.2)."""
    if kind == "16":
        return [(a * id1, b * id1, c * id2, d * id2) for a, b, c, d in product((1, -1), repeat=4)]
    if kind == "4":
        return [(-a * id1, a * id1, b * id2, b * id2) for a, b in product((1, -1), repeat=2)]
    raise ParameterError(f"--patterns must be 16 or 4, got {kind!r}")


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
        k = min(lo + step, k_max + 1)
        if k > k_max:
            return k_max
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


def id_max(ex, case="C2", n=1, controller="lq-state", *, step=0.1, search="linear", kind="16",
           max_level=20.0, **spec_kw) -> dict:
    """Run the two-step search on executor `ex`; returns the JSON-able result (deg, deg/s, m)."""
    if controller not in cl.CONTROLLERS:
        raise ParameterError(f"unknown controller {controller!r}; known: {', '.join(cl.CONTROLLERS)}")
    if search not in ("linear", "bisect"):
        raise ParameterError(f"--search must be linear or bisect, got {search!r}")
    runs = {"n": 0}
    first_fail = {}
    k_max = int(round(max_level / step))

    def level_ok(id1, id2):
        specs = [run_spec(case, n, controller, w, **spec_kw) for w in patterns(id1, id2, kind)]
        res = ex.run(specs, desc=f"{case} n={n} {controller} id=({id1:.1f},{id2:.1f})")
        runs["n"] += len(specs)
        bad = [(s, r) for s, r in zip(specs, res) if not r["success"]]
        if bad and (id1, id2) not in first_fail:
            s, r = bad[0]
            first_fail[(id1, id2)] = {"w0_deg": s["w0_deg"], "reason": r["reason"]}
        if bad and bad[0][1].get("setup_error"):
            raise ParameterError(bad[0][1]["reason"])
        return not bad

    lv = lambda k: round(k * step, 10)
    k1 = _search(lambda k: level_ok(lv(k), lv(k)), 1, search, k_max)
    id1 = lv(k1)
    k2 = _search(lambda k: level_ok(id1, lv(k)), k1 + 1, search, k_max) if k1 > 0 else 0
    id2 = lv(max(k2, k1))
    out = {"case": case, "n": n, "controller": controller, "id_max": [id1, id2],
           "depth_range_m": depth_range(case, n, [id1, id2], kind, spec_kw) if k1 > 0 else [0.0, 0.0],
           "runs": runs["n"], "search": search, "patterns": kind, "step": step}
    fails = [v for (a, b), v in first_fail.items() if (a, b) in ((lv(k1 + 1), lv(k1 + 1)), (id1, lv(k2 + 1)))]
    out["first_failures"] = fails
    out["criterion"] = criterion_text(controller)
    out.update({k: v for k, v in spec_kw.items() if v not in (None, 1.0) and k in ("hydro_scale", "payload_scale", "v0")})
    return out


def id_max_many(ex, jobs, n=1, **kw) -> list[dict]:
    """id_max for several (case, controller) jobs. On Dask the searches run side by side (each is
    sequential in its levels, so that keeps every worker busy); in-process one after the other
    (side by side was no faster there: one level's threads already share the cores)."""
    f = lambda j: id_max(ex, j[0], n, j[1], **kw)
    if len(jobs) == 1 or ex.client is None:
        return [f(j) for j in jobs]
    with ThreadPoolExecutor(len(jobs)) as pool:
        return list(pool.map(f, jobs))


def criterion_text(controller):
    from tuvgen.simulate import PREDICT_RADIUS, default_steps, steps_text
    step = (steps_text(*default_steps(controller)) + f"; once within {PREDICT_RADIUS:g} (rad, rad/s) of the equilibrium "
            "the state at T is predicted by the loop's linearisation")
    return ("all sign patterns succeed: |attitude| <= 45 deg throughout, finite state, max|x(T) - x_eq| < 1e-4 "
            f"(rad, rad/s) at T = max(300 s, 20/|slowest closed-loop pole|); {step}")


def depth_range(case, n, idm, kind, spec_kw) -> list[float]:
    """min, max over the sign patterns at id_max of y1(x_eq + deviation) - y1(x_eq) [m]."""
    from tuvgen.equilibrium import find_equilibrium
    from tuvgen.model import load_model
    from tuvgen.params import case as load_case
    p = load_case(case)
    if any(spec_kw.get(k) not in (None, 1.0) for k in ("hydro_scale", "payload_scale", "v0")):
        p = p.perturbed(hydro_scale=spec_kw.get("hydro_scale", 1.0), payload_scale=spec_kw.get("payload_scale", 1.0),
                        v0=spec_kw.get("v0"))
    eq = find_equilibrium(p, n)
    m = load_model(n)
    pv = p.vector()
    y0 = m.output(eq.x, pv)[0]
    d = []
    for w in patterns(idm[0], idm[1], kind):
        x = eq.x.copy()
        x[[n - 1, n, 2 * n, 2 * n + 1]] += np.radians(w)
        d.append(m.output(x, pv)[0] - y0)
    return [round(float(min(d)), 4), round(float(max(d)), 4)]


def build_parser():
    ap = argparse.ArgumentParser(prog=PROG, description=(
        "Maximum allowable initial deviation id_max = (id1max, id2max) in (deg, deg/s) of the closed loop, "
        "by the dissertation's two-step search over all sign patterns (Tables 5.1 and 7.1)."))
    add_model_options(ap)
    ap.add_argument("--controller", default="lq-state,lq-hgo",
                    help=f"comma list of {', '.join(cl.CONTROLLERS)} (default: lq-state,lq-hgo)")
    ap.add_argument("--search", default="linear", choices=["linear", "bisect"],
                    help="linear: the definition, level by level; bisect: fewer levels, assumes monotone success "
                         "(default: linear)")
    ap.add_argument("--patterns", default="16", choices=["16", "4"], help="sign patterns per level (default: 16)")
    ap.add_argument("--step", type=float, default=0.1, help="level step [deg, deg/s] (default: 0.1)")
    add_sweep_options(ap)
    return ap


def main(argv=None) -> int:
    a = build_parser().parse_args(argv)

    def body():
        n = parse_n(a.n)
        cases = CASES if a.case == "all" else [c.strip() for c in a.case.split(",")]
        for c in cases:
            if c not in CASES:
                raise ParameterError(f"unknown case {c!r}; known: {', '.join(CASES)} (or all)")
        ctrls = [c.strip() for c in a.controller.split(",")]
        for c in ctrls:
            if c not in cl.CONTROLLERS:
                raise ParameterError(f"unknown controller {c!r}; known: {', '.join(cl.CONTROLLERS)}")
        if not (0 < a.step <= 5):
            raise ParameterError(f"--step must be in (0, 5] deg, got {a.step}")
        kw = dict(hydro_scale=a.hydro_scale, payload_scale=a.payload_scale, v0=a.v0)
        try:
            ex = executor_from_args(a)
        except (StoreError, SchedulerError) as exc:
            raise ParameterError(str(exc)) from None
        with ex:
            results = id_max_many(ex, [(c, k) for c in cases for k in ctrls], n, step=a.step, search=a.search,
                                  kind=a.patterns, **kw)
        if a.format == "json":
            dump_json(results if len(results) > 1 else results[0])
        else:
            print(f"{'case':5} {'n':>2} {'controller':11} {'id1max [deg]':>13} {'id2max [deg/s]':>15} "
                  f"{'depth range [m]':>20} {'runs':>6}")
            for r in results:
                print(f"{r['case']:5} {r['n']:>2} {r['controller']:11} {r['id_max'][0]:13.1f} {r['id_max'][1]:15.1f} "
                      f"{r['depth_range_m'][0]:9.3f} .. {r['depth_range_m'][1]:7.3f} {r['runs']:6d}")
            print(f"criterion: {results[0]['criterion']}; search {a.search}, {a.patterns} sign patterns; "
                  f"{ex.computed} runs computed, {ex.reused} reused from {ex.store.path}")
        return 0

    return run(body, PROG)


if __name__ == "__main__":
    sys.exit(main())
