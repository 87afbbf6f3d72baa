"""Depth tracking studies: python -m tuvgen.track.

All depths are relative to the vehicle's own design depth d* (the n = 1 CEP, x1 = -60 deg: 50.205 m
for C2, 100.205 m for C3, L/2 + L_v for a user's file); the text below gives C2's numbers.

LQ gain switching (chapter 5.2): a bank of LQ controllers designed at 5.205, 10.205, ..., 95.205 m;
switching the gain switches the target. Pattern 1: 50.205 -> 50.205 + dd (deeper) at 10 s -> back at
200 s; pattern 2: the same shallower (-dd); dd = 5, 10, ..., 45 m. Horizon: the last switch plus the
final design's settling horizon max(300 s, 20/|slowest pole|) (the dissertation's 400 s in all is too
short for the 5.205 m design to settle to 1e-4 after a switch at 200 s). dd_max per pattern is
the last dd before the first failure (a target with no equilibrium within the wing limit is a
failure, with that reason). Pattern 3: 50.205 -> 85.205 -> 5.205; pattern 4: 50.205 -> 5.205 -> 85.205,
and 4' with the 50.205 m controller in between (t in [200, 320) s).

At sea (sea: a tuvgen.sea.SeaState; tuvgen.studies.spec.at_sea) every run is in that sea; under a moving tow
point a run succeeds by holding on to T (attitude limit, finite state), and the results give each run's depth
error RMS [m] against the active target as well (metrics after the build-up).

LQI reference ramping (chapter 7.3): the depth reference r1 changes in steps every 20 s (5 m a step
shallower, 2 m a step deeper) up to dd, then holds for the default horizon; reachable dd_max per
direction, controller (A = lqi-hgo, B = lqi-kalman), perturbation and plant order n. Refinements: 1 m
deeper steps after 220 s, and a switch at 220 s to the LQI designed at 70.205 m, with and without
integrator reset.
"""
from __future__ import annotations

from tuvgen.model.equilibrium import design_depth
from tuvgen.studies.spec import as_params, at_sea, design_digest, run_spec, sea_text

# the dissertation's perturbations of ramp tracking: name -> (hydrodynamic coefficient scale, payload scale)
PERTURBATIONS = {"nominal": (1.0, 1.0), "payload+50%/coef+20%": (1.2, 1.5), "payload+50%/coef-20%": (0.8, 1.5)}


def _first_failure(results, values):
    """Last value before the first failure (0 if the first fails), and that failure."""
    best = 0
    for v, r in zip(values, results):
        if not r["success"]:
            return best, {"dd": v, "status": r.get("status"), "valid": r.get("valid", True), "reason": r["reason"]}
        best = v
    return best, None


def gain_switching(ex, params="C2", controllers=("lq-state", "lq-hgo"), dds=range(5, 50, 5), sea=None,
                   cable=None, design=None) -> dict:
    """LQ gain switching patterns 1-4 for each controller; depths in m; sea: None (still water) or a SeaState;
    cable: the plant's model option (tuvgen/model/options.py; None: the dissertation's); design: a design file's
    SavedDesign (its gains at its depth, its inputs for the bank's other depths)."""
    params = as_params(params)
    kw = {**at_sea(sea), **({} if cable is None else {"cable": cable}), "design": design}
    CEP = round(design_depth(params), 6)
    out = {"params": params.label, "params_digest": params.digest(), "case": params.case, "cep_depth": CEP,
           "design_digest": design_digest(params, design), "initial": "equilibrium", "controllers": {}}
    lo, hi = round(CEP - 45, 6), round(CEP + 35, 6)
    fixed = {f"pattern3 {CEP:g}->{hi:g}->{lo:g}": [(10, hi, False), (200, lo, False)],
             f"pattern4 {CEP:g}->{lo:g}->{hi:g}": [(10, lo, False), (200, hi, False)],
             f"pattern4' via {CEP:g} in [200, 320) s": [(10, lo, False), (200, CEP, False), (320, hi, False)]}
    ways = (("descending", +1), ("ascending", -1))  # deeper / shallower
    specs = []  # every run of every controller in one call: each schedule is a batch of its own, and they share the cores
    for ctrl in controllers:
        for _, sign in ways:
            specs += [run_spec(params, 1, ctrl, switches=[(10, CEP + sign * dd, False), (200, CEP, False)], **kw)
                      for dd in dds]
        specs += [run_spec(params, 1, ctrl, switches=v, **kw) for v in fixed.values()]
    res = iter(ex.run(specs, desc=f"{params.label} gain switching"))
    for ctrl in controllers:
        row = {}
        for name, _ in ways:
            dd_max, fail = _first_failure([next(res) for _ in dds], list(dds))
            row[name] = {"dd_max": dd_max, "first_failure": fail}
        row["operating_range"] = [round(CEP - row["ascending"]["dd_max"], 3), round(CEP + row["descending"]["dd_max"], 3)]
        for k in fixed:
            r = next(res)
            row[k] = {"success": r["success"], "status": r.get("status"), "reason": r["reason"],
                      "peak_attitude_deg": r.get("peak_attitude_deg"), "metrics": r.get("metrics") or {}}
        out["controllers"][ctrl] = row
    return _with_sea(out, sea)


def _with_sea(out: dict, sea) -> dict:
    out["sea"] = None if sea is None else sea.describe()
    out["sea_text"] = sea_text(sea)
    return out


def _staircase(step, count, start, t0=20.0, dt=20.0):
    return [(t0 + dt * k, start + step * (k + 1), 0.0) for k in range(count)]


def ramp_tracking(ex, params="C2", controllers=("lqi-hgo", "lqi-kalman"), ns=(1,), perturbations=("nominal",),
                  asc_max=45, desc_max=38, refinements=True, initial="equilibrium", sea=None, cable=None,
                  design=None) -> dict:
    """Reachable dd_max [m] per direction for each (n, perturbation, controller); sea: None (still water) or
    a SeaState; cable: the plant's model option (tuvgen/model/options.py; None: the dissertation's); design: a
    design file's SavedDesign (None: the default weights)."""
    params = as_params(params)
    CEP = round(design_depth(params), 6)
    rows, asc, desc = [], list(range(5, asc_max + 1, 5)), list(range(2, desc_max + 1, 2))
    specs = []  # every staircase of every row, run in one call: the batches of all rows share the cores
    for n in ns:
        for pert in perturbations:
            hydro, payload = PERTURBATIONS[pert]
            for ctrl in controllers:
                kw = dict(hydro_scale=hydro, payload_scale=payload, initial=initial, design=design, **at_sea(sea),
                          **({} if cable is None else {"cable": cable}))
                rows.append({"n": n, "perturbation": pert, "controller": ctrl})
                specs += [run_spec(params, n, ctrl, references=_staircase(-5, dd // 5, CEP), **kw) for dd in asc]
                specs += [run_spec(params, n, ctrl, references=_staircase(2, dd // 2, CEP), **kw) for dd in desc]
    res = ex.run(specs, desc=f"{params.label} ramps")
    k = len(asc) + len(desc)
    for i, row in enumerate(rows):
        r = res[i * k:(i + 1) * k]
        row["ascending_dd_max"], row["ascending_failure"] = _first_failure(r[:len(asc)], asc)
        row["descending_dd_max"], row["descending_failure"] = _first_failure(r[len(asc):], desc)
    out = {"params": params.label, "params_digest": params.digest(), "case": params.case, "cep_depth": CEP,
           "design_digest": design_digest(params, design), "step_time": 20.0, "ascending_step": 5,
           "descending_step": 2, "initial": initial, "rows": rows}
    if refinements:
        out["refinements"] = refinement_runs(ex, params, controllers, sea, cable, design)
    return _with_sea(out, sea)


def refinement_runs(ex, params, controllers, sea=None, cable=None, design=None) -> list:
    """Descending with 1 m steps after 220 s, and the switch to the LQI designed at d* + 20 m (70.205 m
    for C2) at 220 s, with and without integrator reset (not applicable to an NMPC: no design to switch)."""
    from tuvgen.loop.controllers.nmpc import is_nmpc
    params = as_params(params)
    CEP = round(design_depth(params), 6)
    deep = round(CEP + 20, 6)
    kw = {**at_sea(sea), **({} if cable is None else {"cable": cable}), "design": design}
    out = []
    for ctrl in controllers:
        base = _staircase(2, 10, CEP)  # 2 m steps to d* + 20 m by 200 s
        vals = list(range(1, 19))  # d* + 21 .. d* + 38 m (88.205 m: C2's deepest equilibrium within the wing limit)
        specs = [run_spec(params, 1, ctrl, references=base + _staircase(1, k, deep, t0=220.0), **kw) for k in vals]
        dd1, fail1 = _first_failure(ex.run(specs, desc=f"{ctrl} 1 m steps after 220 s"), vals)
        row = {"controller": ctrl, "descending_1m_after_220s_dd_max": 20 + dd1, "failure": fail1,
               "switch_depth": deep}
        for reset in (True, False):
            if is_nmpc(ctrl):  # its targets x_ref(r), u_ref(r) cover every depth: there is no design to switch to
                row[f"switch_at_220s_reset_{str(reset).lower()}"] = {
                    "success": None, "status": "not applicable",
                    "reason": "the NMPC has no design to switch: its targets cover every depth (NMPC.table)"}
                continue
            s = run_spec(params, 1, ctrl, references=base, switches=[(220.0, deep, reset)], **kw)
            r = ex.run([s])[0]
            row[f"switch_at_220s_reset_{str(reset).lower()}"] = {"success": r["success"], "status": r.get("status"),
                                                                 "reason": r["reason"]}
        out.append(row)
    return out
