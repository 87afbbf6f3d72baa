"""python -m tuvgen.robustness: the LQI robustness matrix (chapter 7.2).

LQI robustness matrix: towing-speed change x hydrodynamic coefficients x payload, controllers A (high-gain
observer) and B (Kalman) by default or any registered controllers (--controller), plant orders n; each cell
success/failure with its reason, peak attitude [deg] and peak depth deviation [m]. At sea (--current, --heave / --sea, --conditions) every cell runs in that sea (one
realisation, --seed) and succeeds by holding on to T; the cells then give the depth error RMS [m] too.

examples:
    python -m tuvgen.robustness --n 1,5
    python -m tuvgen.robustness --n 1 --current 0.3 --sea 2:8 --seed 1
    python -m tuvgen.robustness --n 1 --controller A,gs-hgo,nmpc-kalman
"""
from __future__ import annotations

from tuvgen.cli.common import dump_json, executor_from_args, nominal_params, parse_ns, saved_design, study_sea, tool
from tuvgen.cli.options import parser
from tuvgen.errors import ParameterError

DESCRIPTION = __doc__.split("\n\n", 1)[1]
PROG = "python -m tuvgen.robustness"


def build_parser(prog: str = PROG):
    return parser(prog, DESCRIPTION, ["case", "params", "ns", "controllers", "initial", "cable", "current", "heave", "sea", "gusts", "seed",
                                      "build-up", "conditions", "wave-kinematics", "format", "store", "scheduler", "no-progress",
                                      "design"],
                  ns={"default": "1,2,3,5"}, raw=True,
                  controllers={"default": "A,B", "help": "comma list: A (lqi-hgo), B (lqi-kalman) or any of {controllers}"})


def body(a, prog: str = PROG) -> int:
    from tuvgen.studies.robustness import matrix
    p = nominal_params(a)
    ns = parse_ns(a.n)
    ctrls = tuple(dict.fromkeys(c.strip() for c in a.controller.split(",") if c.strip()))
    if not ctrls:
        raise ParameterError(f"--controller needs at least one controller, got {a.controller!r}; e.g. A,B")
    from tuvgen.loop.controllers import get
    from tuvgen.studies.robustness import CONTROLLERS
    for c in ctrls:
        get(CONTROLLERS.get(c, c))  # an unknown name: one line naming the known ones
    from tuvgen import defaults
    slowest = min(min(v[0], v[1]) for v in defaults.V0_PROFILES.values() if v)  # profile a's 2 m/s
    sea = study_sea(a, [p], v0_min=slowest)
    with executor_from_args(a) as ex:
        out = matrix(ex, p, ns=ns, controllers=ctrls, initial=a.initial, cable=a.cable, sea=sea, design=saved_design(a))
        computed, reused, store = ex.computed, ex.reused, ex.store.path
    if a.format == "json":
        dump_json([out])
        return 0
    moving = bool(out["sea"] and any(out["sea"][k] for k in ("heave", "sea", "record", "gusts")))
    third = "depth error RMS [m]" if moving else "peak depth deviation [m]"
    print(f"LQI robustness, {out['params']} (peak attitude [deg], {third}; x = failure):")
    if out["sea_text"]:
        print(f"  {out['sea_text']}")
    print(f"  {'n':>2} {'towing':6} {'coef':>5} {'payload':>7}   " + " ".join(f"{c:22}" for c in ctrls))
    rows = out["rows"]

    def cell(r):
        if r["peak_attitude_deg"] is None:
            return r["reason"][:22]
        third = r["metrics"].get("depth_error_rms_m", float("nan")) if moving else r["peak_depth_dev"]
        return f"{'ok' if r['success'] else 'x '} {r['peak_attitude_deg']:6.2f} {third:7.3f}"
    k = len(ctrls)  # the rows come a cell's controllers together (matrix: product(..., controllers))
    for i in range(0, len(rows), k):
        r0 = rows[i]
        print(f"  {r0['n']:>2} {r0['towing']:6} {r0['coef_scale']:5.1f} {r0['payload_scale']:7.1f}   "
              + " ".join(f"{cell(r):22}" for r in rows[i:i + k]))
    print(f"failures: {', '.join(out['failures']) or 'none'}")
    if moving:
        print(f"criterion: {out['criterion']}")
    if out["published"]:
        print(f"published: {out['published']}")
    print(f"{computed} runs computed, {reused} reused from {store}")
    return 0


main = tool(PROG, build_parser, body)
