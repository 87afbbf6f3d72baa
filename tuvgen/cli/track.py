"""python -m tuvgen.track: depth tracking by LQ gain switching and by LQI reference ramping.

Depth tracking: LQ gain switching over the bank of equilibria (patterns 1-4, dd_max, operating range) and LQI
reference ramping (reachable dd_max per direction). Depths [m] relative to the vehicle's design depth (the n =
1 CEP), times [s]. At sea (--current, --heave / --sea, --conditions) every run is in that sea (one
realisation, --seed); under a moving tow point a run succeeds by holding on to T.

examples:
    python -m tuvgen.track --study switching
    python -m tuvgen.track --study ramp --n 1 --current 0.3 --sea 2:8 --seed 1
    python -m tuvgen.track --study ramp --n 1 --controller lqi-hgo,gs-hgo,nmpc-kalman --no-refinements
"""
from __future__ import annotations

from tuvgen.cli.common import dump_json, executor_from_args, nominal_params, parse_ns, saved_design, study_sea, tool
from tuvgen.cli.options import parser
from tuvgen.errors import ParameterError

DESCRIPTION = __doc__.split("\n\n", 1)[1]
PROG = "python -m tuvgen.track"


def build_parser(prog: str = PROG):
    return parser(prog, DESCRIPTION, ["case", "params", "study", "ns", "controllers", "perturbation", "no-refinements", "initial", "cable", "current",
                                      "heave", "sea", "gusts", "seed", "build-up", "conditions", "wave-kinematics", "format", "store",
                                      "scheduler",
                                      "no-progress", "design"],
                  ns={"help": "plant orders for ramp tracking, comma list of integers >= 1"}, raw=True,
                  controllers={"default": None, "help": "the ramp study's controllers, comma list of {controllers} "
                                                        "(default: lqi-hgo,lqi-kalman, the dissertation's A and B)"})


def body(a, prog: str = PROG) -> int:
    from tuvgen.studies.track import PERTURBATIONS, gain_switching, ramp_tracking
    p = nominal_params(a)
    studies = [s.strip() for s in a.study.split(",")]
    for s in studies:
        if s not in ("switching", "ramp"):
            raise ParameterError(f"unknown study {s!r}; known: switching, ramp")
    ns = parse_ns(a.n)
    perts = (list(PERTURBATIONS) if a.perturbation == "all"
             else [x.strip() for x in a.perturbation.replace(";", ",").split(",") if x.strip()])
    for x in perts:
        if x not in PERTURBATIONS:
            raise ParameterError(f"unknown perturbation {x!r}; known: {', '.join(PERTURBATIONS)}, all")
    ctrls = ("lqi-hgo", "lqi-kalman")
    if a.controller is not None:
        if "ramp" not in studies:
            raise ParameterError("--controller chooses the ramp study's controllers (gain switching is the LQ bank's); "
                                 "add --study ramp or drop --controller")
        from tuvgen.loop.controllers import get
        ctrls = tuple(dict.fromkeys(get(c.strip()).name for c in a.controller.split(",") if c.strip()))
        if not ctrls:
            raise ParameterError(f"--controller needs at least one controller, got {a.controller!r}")
    sea = study_sea(a, [p])
    saved = saved_design(a)
    out = []
    with executor_from_args(a) as ex:
        if "switching" in studies:
            out.append({"study": "switching", **gain_switching(ex, p, sea=sea, cable=a.cable, design=saved)})
        if "ramp" in studies:
            out.append({"study": "ramp", **ramp_tracking(ex, p, controllers=ctrls, ns=ns, perturbations=perts,
                                                         refinements=not a.no_refinements, initial=a.initial,
                                                         sea=sea, cable=a.cable, design=saved)})
        computed, reused, store = ex.computed, ex.reused, ex.store.path
    if a.format == "json":
        dump_json(out)
        return 0
    for r in out:
        if r["sea_text"]:
            print(r["sea_text"])
        if r["study"] == "switching":
            print(f"LQ gain switching, {r['params']} (from the design depth {r['cep_depth']:g} m):")
            for ctrl, row in r["controllers"].items():
                print(f"  {ctrl:9} descending dd_max {row['descending']['dd_max']:3d} m, ascending dd_max "
                      f"{row['ascending']['dd_max']:3d} m, operating range {row['operating_range'][0]:.3f} .. "
                      f"{row['operating_range'][1]:.3f} m")
                for k in [k for k in row if k.startswith("pattern")]:
                    print(f"    {k}: {'success' if row[k]['success'] else 'FAILURE'} ({row[k]['reason']})")
        else:
            print(f"LQI reference ramping, {r['params']}: 5 m steps shallower / 2 m steps deeper every 20 s "
                  f"from {r['cep_depth']:g} m")
            print(f"  {'n':>2} {'perturbation':22} {'controller':11} {'ascending [m]':>13} {'descending [m]':>14}")
            for row in r["rows"]:
                print(f"  {row['n']:>2} {row['perturbation']:22} {row['controller']:11} {row['ascending_dd_max']:13d} "
                      f"{row['descending_dd_max']:14d}")
            for row in r.get("refinements", []):
                ok = lambda k: {True: "success", False: "FAILURE", None: "not applicable"}[row[k]["success"]]
                print(f"  {row['controller']}: 1 m steps after 220 s reach {row['descending_1m_after_220s_dd_max']} m; "
                      f"switch to the {row['switch_depth']:g} m design at 220 s: with reset "
                      f"{ok('switch_at_220s_reset_true')}, without {ok('switch_at_220s_reset_false')}")
    print(f"{computed} runs computed, {reused} reused from {store}")
    return 0


main = tool(PROG, build_parser, body)
