"""LQI robustness matrix (chapter 7.2): python -m tuvgen.robustness.

The plant is perturbed and the nominal n = 1 LQI design is not: towing-speed change (none, pattern a
4 -> 2 m/s, pattern b 4 -> 6 m/s, between 20 s and 30 s), every hydrodynamic force coefficient x0.8
or x1.2, payload m_v x1 or x1.5; controllers A (lqi-hgo) and B (lqi-kalman); plant orders n. Each run
starts at the perturbed plant's own equilibrium (w0 = 0) and succeeds under the usual criterion.
Published (C2): A keeps every case; B fails for n = 5 with -20 % coefficients and for n = 3 with
towing pattern a and -20 %.
"""
from __future__ import annotations

from itertools import product

from tuvgen.studies.spec import as_params, at_sea, design_digest, run_spec, sea_text

PUBLISHED = ("A keeps every case; B fails for n = 5 with -20 % coefficients and for n = 3 with towing pattern (a) "
             "and -20 % (chapter 7.2)")
CONTROLLERS = {"A": "lqi-hgo", "B": "lqi-kalman"}


def matrix(ex, params="C2", ns=(1, 2, 3, 5), profiles=("none", "a", "b"), hydro=(0.8, 1.2), payload=(1.0, 1.5),
           controllers=("A", "B"), initial="equilibrium", cable=None, sea=None, design=None) -> dict:
    """Every cell (n, towing profile, coefficient scale, payload scale, controller) with its outcome; controllers:
    "A", "B" (the dissertation's, CONTROLLERS) or any registered controller's name (tuvgen.loop.controllers); sea:
    a tuvgen.sea.SeaState every cell runs in (None: still water; at_sea), with the sea's metrics per cell."""
    from tuvgen.loop.controllers import get
    params = as_params(params)
    names = {c: get(CONTROLLERS.get(c, c)).name for c in controllers}  # an unknown name: one line, before any run
    cells = list(product(ns, profiles, hydro, payload, controllers))
    specs = [run_spec(params, n, names[c], hydro_scale=h, payload_scale=m, profile=None if p == "none" else p,
                      initial=initial, cable=cable, design=design, **at_sea(sea)) for n, p, h, m, c in cells]
    res = ex.run(specs, desc=f"{params.label} robustness")
    rows = []
    for (n, p, h, m, c), r in zip(cells, res):
        rows.append({"n": n, "towing": p, "coef_scale": h, "payload_scale": m, "controller": c,
                     "success": r["success"], "status": r.get("status"), "valid": r.get("valid", True),
                     "reason": r["reason"], "tension_min_N": r.get("tension_min_N"),
                     "peak_attitude_deg": r.get("peak_attitude_deg"), "peak_depth_dev": r.get("peak_depth_dev"),
                     "reversed_flow": r.get("reversed_flow"), "metrics": r.get("metrics") or {}})
    fails = [f"{r['controller']} n={r['n']} towing {r['towing']} coef x{r['coef_scale']:g} payload x{r['payload_scale']:g}"
             for r in rows if not r["success"]]
    return {"params": params.label, "params_digest": params.digest(), "case": params.case,
            "design_digest": design_digest(params, design), "initial": initial,
            "cable": specs[0]["cable"] if specs else None, "rows": rows, "failures": fails,
            "invalid": sum(1 for r in rows if not r["valid"]),
            "controllers": list(controllers),
            "published": PUBLISHED if params.case == "C2" and sea is None and {"A", "B"} <= set(controllers) else None,
            "sea": None if sea is None else sea.describe(), "sea_text": sea_text(sea),
            "criterion": res[0].get("criterion") if res else None}
