"""Depth tracking studies: python -m tuvgen.track.

LQ gain switching (chapter 5.2): a bank of LQ controllers designed at 5.205, 10.205, ..., 95.205 m;
switching the gain switches the target. Pattern 1: 50.205 -> 50.205 + dd (deeper) at 10 s -> back at
200 s; pattern 2: the same shallower (-dd); dd = 5, 10, ..., 45 m. Horizon: the last switch plus the
final design's settling horizon max(300 s, 20/|slowest pole|) (the dissertation's 400 s in all is too
short for the 5.205 m design to settle to 1e-4 after a switch at 200 s). dd_max per pattern is
the last dd before the first failure (a target with no equilibrium within the wing limit is a
failure, with that reason). Pattern 3: 50.205 -> 85.205 -> 5.205; pattern 4: 50.205 -> 5.205 -> 85.205,
and 4' with the 50.205 m controller in between (t in [200, 320) s).

LQI reference ramping (chapter 7.3): the depth reference r1 changes in steps every 20 s (5 m a step
shallower, 2 m a step deeper) up to dd, then holds for the default horizon; reachable dd_max per
direction, controller (A = lqi-hgo, B = lqi-kalman), perturbation and plant order n. Refinements: 1 m
deeper steps after 220 s, and a switch at 220 s to the LQI designed at 70.205 m, with and without
integrator reset.
"""
from __future__ import annotations

import argparse
import sys

from tuvgen.cli import dump_json, run
from tuvgen.params import CASES, ParameterError
from tuvgen.sweep import SchedulerError, StoreError, add_sweep_options, executor_from_args, run_spec

PROG = "python -m tuvgen.track"
CEP = 50.205
PERTURBATIONS = {"nominal": (1.0, 1.0), "payload+50%,coef+20%": (1.2, 1.5), "payload+50%,coef-20%": (0.8, 1.5)}


def _first_failure(results, values):
    """Last value before the first failure (0 if the first fails), and that failure."""
    best = 0
    for v, r in zip(values, results):
        if not r["success"]:
            return best, {"dd_m": v, "reason": r["reason"]}
        best = v
    return best, None


def gain_switching(ex, case="C2", controllers=("lq-state", "lq-hgo"), dds=range(5, 50, 5)) -> dict:
    """LQ gain switching patterns 1-4 for each controller; depths in m."""
    out = {"case": case, "cep_depth_m": CEP, "controllers": {}}
    for ctrl in controllers:
        row = {}
        for name, sign in (("descending", +1), ("ascending", -1)):  # deeper / shallower
            specs = [run_spec(case, 1, ctrl, switches=[(10, CEP + sign * dd, False), (200, CEP, False)])
                     for dd in dds]
            res = ex.run(specs, desc=f"{case} {ctrl} switching {name}")
            dd_max, fail = _first_failure(res, list(dds))
            row[name] = {"dd_max_m": dd_max, "first_failure": fail}
        row["operating_range_m"] = [round(CEP - row["ascending"]["dd_max_m"], 3), round(CEP + row["descending"]["dd_max_m"], 3)]
        fixed = {"pattern3 50.205->85.205->5.205": [(10, 85.205, False), (200, 5.205, False)],
                 "pattern4 50.205->5.205->85.205": [(10, 5.205, False), (200, 85.205, False)],
                 "pattern4' via 50.205 in [200, 320) s": [(10, 5.205, False), (200, CEP, False), (320, 85.205, False)]}
        specs = [run_spec(case, 1, ctrl, switches=v) for v in fixed.values()]
        for (k, _), r in zip(fixed.items(), ex.run(specs, desc=f"{case} {ctrl} patterns 3-4")):
            row[k] = {"success": r["success"], "reason": r["reason"], "peak_attitude_deg": r.get("peak_attitude_deg")}
        out["controllers"][ctrl] = row
    return out


def _staircase(step, count, t0=20.0, dt=20.0, start=CEP):
    return [(t0 + dt * k, start + step * (k + 1), 0.0) for k in range(count)]


def ramp_tracking(ex, case="C2", controllers=("lqi-hgo", "lqi-kalman"), ns=(1,), perturbations=("nominal",),
                  asc_max=45, desc_max=38, refinements=True) -> dict:
    """Reachable dd_max [m] per direction for each (n, perturbation, controller)."""
    rows = []
    for n in ns:
        for pert in perturbations:
            hydro, payload = PERTURBATIONS[pert]
            for ctrl in controllers:
                kw = dict(hydro_scale=hydro, payload_scale=payload)
                row = {"n": n, "perturbation": pert, "controller": ctrl}
                asc = list(range(5, asc_max + 1, 5))
                specs = [run_spec(case, n, ctrl, references=_staircase(-5, dd // 5), **kw) for dd in asc]
                row["ascending_dd_max_m"], row["ascending_failure"] = _first_failure(
                    ex.run(specs, desc=f"n={n} {pert} {ctrl} ascending"), asc)
                desc = list(range(2, desc_max + 1, 2))
                specs = [run_spec(case, n, ctrl, references=_staircase(2, dd // 2), **kw) for dd in desc]
                row["descending_dd_max_m"], row["descending_failure"] = _first_failure(
                    ex.run(specs, desc=f"n={n} {pert} {ctrl} descending"), desc)
                rows.append(row)
    out = {"case": case, "cep_depth_m": CEP, "step_s": 20.0, "ascending_step_m": 5, "descending_step_m": 2, "rows": rows}
    if refinements:
        out["refinements"] = refinement_runs(ex, case, controllers)
    return out


def refinement_runs(ex, case, controllers) -> list:
    """Descending with 1 m steps after 220 s, and the switch to the 70.205 m LQI at 220 s."""
    out = []
    for ctrl in controllers:
        base = _staircase(2, 10)  # 2 m steps to 70.205 m by 200 s
        vals = list(range(1, 19))  # 71.205 .. 88.205 m, the deepest equilibrium within the wing limit
        specs = [run_spec(case, 1, ctrl, references=base + _staircase(1, k, t0=220.0, start=70.205)) for k in vals]
        dd1, fail1 = _first_failure(ex.run(specs, desc=f"{ctrl} 1 m steps after 220 s"), vals)
        row = {"controller": ctrl, "descending_1m_after_220s_dd_max_m": 20 + dd1, "failure": fail1}
        for reset in (True, False):
            s = run_spec(case, 1, ctrl, references=base, switches=[(220.0, 70.205, reset)])
            r = ex.run([s])[0]
            row[f"switch_to_70.205m_at_220s_reset_{str(reset).lower()}"] = {"success": r["success"], "reason": r["reason"]}
        out.append(row)
    return out


def build_parser():
    ap = argparse.ArgumentParser(prog=PROG, description=(
        "Depth tracking: LQ gain switching over the bank of equilibria (patterns 1-4, dd_max, operating range) "
        "and LQI reference ramping (reachable dd_max per direction). Depths in m, times in s."))
    ap.add_argument("--case", default="C2", help=f"one of {', '.join(CASES)} (default: C2)")
    ap.add_argument("--study", default="switching,ramp", help="comma list of switching, ramp (default: both)")
    ap.add_argument("--n", default="1", help="plant orders for ramp tracking, comma list of 1,2,3,5 (default: 1)")
    ap.add_argument("--perturbation", default="nominal",
                    help=f"comma list of {', '.join(PERTURBATIONS)} or all (default: nominal)")
    ap.add_argument("--no-refinements", action="store_true", help="skip the 1 m steps and controller-switch runs")
    ap.add_argument("--format", choices=["table", "json"], default="table")
    add_sweep_options(ap)
    return ap


def main(argv=None) -> int:
    a = build_parser().parse_args(argv)

    def body():
        if a.case not in CASES:
            raise ParameterError(f"unknown case {a.case!r}; known: {', '.join(CASES)}")
        studies = [s.strip() for s in a.study.split(",")]
        for s in studies:
            if s not in ("switching", "ramp"):
                raise ParameterError(f"unknown study {s!r}; known: switching, ramp")
        try:
            ns = [int(v) for v in a.n.split(",")]
        except ValueError:
            raise ParameterError(f"--n must be a comma list of integers >= 1, got {a.n!r}") from None
        if any(v < 1 for v in ns):
            raise ParameterError(f"--n must be >= 1, got {a.n}")
        perts = list(PERTURBATIONS) if a.perturbation == "all" else [p.strip() for p in a.perturbation.split(",")]
        for p in perts:
            if p not in PERTURBATIONS:
                raise ParameterError(f"unknown perturbation {p!r}; known: {', '.join(PERTURBATIONS)}, all")
        try:
            ex = executor_from_args(a)
        except (StoreError, SchedulerError) as exc:
            raise ParameterError(str(exc)) from None
        out = {}
        with ex:
            if "switching" in studies:
                out["switching"] = gain_switching(ex, a.case)
            if "ramp" in studies:
                out["ramp"] = ramp_tracking(ex, a.case, ns=ns, perturbations=perts, refinements=not a.no_refinements)
        if a.format == "json":
            dump_json(out)
            return 0
        if "switching" in out:
            print(f"LQ gain switching, {a.case} (from {CEP} m):")
            for ctrl, row in out["switching"]["controllers"].items():
                print(f"  {ctrl:9} descending dd_max {row['descending']['dd_max_m']:3d} m, ascending dd_max "
                      f"{row['ascending']['dd_max_m']:3d} m, operating range {row['operating_range_m'][0]:.3f} .. "
                      f"{row['operating_range_m'][1]:.3f} m")
                for k in [k for k in row if k.startswith("pattern")]:
                    print(f"    {k}: {'success' if row[k]['success'] else 'FAILURE'} ({row[k]['reason']})")
        if "ramp" in out:
            print(f"LQI reference ramping, {a.case}: 5 m steps shallower / 2 m steps deeper every 20 s")
            print(f"  {'n':>2} {'perturbation':22} {'controller':11} {'ascending [m]':>13} {'descending [m]':>14}")
            for r in out["ramp"]["rows"]:
                print(f"  {r['n']:>2} {r['perturbation']:22} {r['controller']:11} {r['ascending_dd_max_m']:13d} "
                      f"{r['descending_dd_max_m']:14d}")
            for r in out["ramp"].get("refinements", []):
                print(f"  {r['controller']}: 1 m steps after 220 s reach {r['descending_1m_after_220s_dd_max_m']} m; "
                      f"switch to the 70.205 m design at 220 s: with reset "
                      f"{'success' if r['switch_to_70.205m_at_220s_reset_true']['success'] else 'FAILURE'}, without "
                      f"{'success' if r['switch_to_70.205m_at_220s_reset_false']['success'] else 'FAILURE'}")
        print(f"{ex.computed} runs computed, {ex.reused} reused from {ex.store.path}")
        return 0

    return run(body, PROG)


if __name__ == "__main__":
    sys.exit(main())
