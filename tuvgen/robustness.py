"""LQI robustness matrix (chapter 7.2): python -m tuvgen.robustness.

The plant is perturbed and the nominal n = 1 LQI design is not: towing-speed change (none, pattern a
4 -> 2 m/s, pattern b 4 -> 6 m/s, between 20 s and 30 s), every hydrodynamic force coefficient x0.8
or x1.2, payload m_v x1 or x1.5; controllers A (lqi-hgo) and B (lqi-kalman); plant orders n. Each run
starts at the perturbed plant's own equilibrium (w0 = 0) and succeeds under the usual criterion.
Published (C2): A keeps every case; B fails for n = 5 with -20 % coefficients and for n = 3 with
towing pattern a and -20 %.
"""
from __future__ import annotations

import argparse
import sys
from itertools import product

from tuvgen.cli import dump_json, run
from tuvgen.params import CASES, ParameterError
from tuvgen.sweep import SchedulerError, StoreError, add_sweep_options, executor_from_args, run_spec

PROG = "python -m tuvgen.robustness"
CONTROLLERS = {"A": "lqi-hgo", "B": "lqi-kalman"}


def matrix(ex, case="C2", ns=(1, 2, 3, 5), profiles=("none", "a", "b"), hydro=(0.8, 1.2), payload=(1.0, 1.5),
           controllers=("A", "B")) -> dict:
    cells = list(product(ns, profiles, hydro, payload, controllers))
    specs = [run_spec(case, n, CONTROLLERS[c], hydro_scale=h, payload_scale=m, profile=None if p == "none" else p)
             for n, p, h, m, c in cells]
    res = ex.run(specs, desc=f"{case} robustness")
    rows = []
    for (n, p, h, m, c), r in zip(cells, res):
        rows.append({"n": n, "towing": p, "coef_scale": h, "payload_scale": m, "controller": c,
                     "success": r["success"], "reason": r["reason"],
                     "peak_attitude_deg": r.get("peak_attitude_deg"), "peak_depth_dev_m": r.get("peak_depth_dev_m"),
                     "reversed_flow": r.get("reversed_flow")})
    fails = [f"{r['controller']} n={r['n']} towing {r['towing']} coef x{r['coef_scale']:g} payload x{r['payload_scale']:g}"
             for r in rows if not r["success"]]
    return {"case": case, "rows": rows, "failures": fails,
            "published": "A keeps every case; B fails for n = 5 with -20 % coefficients and for n = 3 with towing "
                         "pattern (a) and -20 %"}


def build_parser():
    ap = argparse.ArgumentParser(prog=PROG, description=(
        "LQI robustness matrix: towing-speed change x hydrodynamic coefficients x payload, controllers A (high-gain "
        "observer) and B (Kalman), plant orders n; each cell success/failure with its reason and peak deviations."))
    ap.add_argument("--case", default="C2", help=f"one of {', '.join(CASES)} (default: C2)")
    ap.add_argument("--n", default="1,2,3,5", help="plant orders, comma list (default: 1,2,3,5)")
    ap.add_argument("--format", choices=["table", "json"], default="table")
    add_sweep_options(ap)
    return ap


def main(argv=None) -> int:
    a = build_parser().parse_args(argv)

    def body():
        if a.case not in CASES:
            raise ParameterError(f"unknown case {a.case!r}; known: {', '.join(CASES)}")
        try:
            ns = [int(v) for v in a.n.split(",")]
        except ValueError:
            raise ParameterError(f"--n must be a comma list of integers >= 1, got {a.n!r}") from None
        if any(v < 1 for v in ns):
            raise ParameterError(f"--n must be >= 1, got {a.n}")
        try:
            ex = executor_from_args(a)
        except (StoreError, SchedulerError) as exc:
            raise ParameterError(str(exc)) from None
        with ex:
            out = matrix(ex, a.case, ns=ns)
        if a.format == "json":
            dump_json(out)
            return 0
        print(f"LQI robustness, {a.case} (peak attitude [deg], peak depth deviation [m]; x = failure):")
        print(f"  {'n':>2} {'towing':6} {'coef':>5} {'payload':>7}   {'A':22} {'B':22}")
        rows = out["rows"]
        for i in range(0, len(rows), 2):
            ra, rb = rows[i], rows[i + 1]
            cell = lambda r: (f"{'ok' if r['success'] else 'x '} {r['peak_attitude_deg']:6.2f} {r['peak_depth_dev_m']:7.3f}"
                              if r["peak_attitude_deg"] is not None else r["reason"][:22])
            print(f"  {ra['n']:>2} {ra['towing']:6} {ra['coef_scale']:5.1f} {ra['payload_scale']:7.1f}   {cell(ra):22} {cell(rb):22}")
        print(f"failures: {', '.join(out['failures']) or 'none'}")
        print(f"published: {out['published']}")
        print(f"{ex.computed} runs computed, {ex.reused} reused from {ex.store.path}")
        return 0

    return run(body, PROG)


if __name__ == "__main__":
    sys.exit(main())
