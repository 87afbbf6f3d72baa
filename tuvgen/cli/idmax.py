"""python -m tuvgen.idmax: maximum allowable initial deviation (Tables 5.1 and 7.1).

Maximum allowable initial deviation id_max = (id1max [deg], id2max [deg/s]) of the closed loop, by the
dissertation's two-step search over all sign patterns (Tables 5.1 and 7.1). Resumable: every run is stored as
it finishes.
"""
from __future__ import annotations

from tuvgen.cli.common import dump_json, executor_from_args, parse_n, saved_design, study_sea, tool, vehicles
from tuvgen.cli.options import parser
from tuvgen.errors import ParameterError

DESCRIPTION = __doc__.split("\n\n", 1)[1]
PROG = "python -m tuvgen.idmax"


def build_parser(prog: str = PROG):
    return parser(prog, DESCRIPTION, ["cases", "params", "n", "hydro-scale", "payload-scale", "v0", "current", "heave", "sea", "gusts", "seed", "build-up",
                                      "conditions", "wave-kinematics", "format",
                                      "controllers", "search", "patterns", "step", "initial", "cable", "store",
                                      "scheduler", "no-progress", "design"])


def body(a, prog: str = PROG) -> int:
    from tuvgen.loop import controllers
    from tuvgen.studies.idmax import id_max_many
    n = parse_n(a.n)
    ctrls = [c.strip() for c in a.controller.split(",")]
    for c in ctrls:
        controllers.get(c)
    if not (0 < a.step <= 5):
        raise ParameterError(f"--step must be in (0, 5] deg, got {a.step}")
    vs = vehicles(a)
    kw = dict(hydro_scale=a.hydro_scale, payload_scale=a.payload_scale, v0=a.v0)
    for p in vs:  # validate the perturbations before any run
        p.perturbed(**kw)
    kw["sea"] = study_sea(a, vs)  # and that the current leaves an equilibrium
    kw["initial"] = a.initial
    kw["cable"] = a.cable
    kw["design"] = saved_design(a)
    with executor_from_args(a) as ex:
        results = id_max_many(ex, [(p, k) for p in vs for k in ctrls], n, step=a.step, search=a.search,
                              kind=a.patterns, **kw)
        computed, reused, store = ex.computed, ex.reused, ex.store.path
    if a.format == "json":
        dump_json(results)
        return 0
    print(f"{'vehicle':16} {'n':>2} {'controller':11} {'id1max [deg]':>13} {'id2max [deg/s]':>15} "
          f"{'depth range [m]':>20} {'cable in tension: id_max':>25} {'runs':>6}")
    for r in results:
        print(f"{r['params']:16} {r['n']:>2} {r['controller']:11} {r['id_max_deg'][0]:13.1f} "
              f"{r['id_max_deg'][1]:15.1f} {r['depth_range'][0]:9.3f} .. {r['depth_range'][1]:7.3f} "
              f"{'(%.1f, %.1f)' % tuple(r['id_max_valid_deg']):>25} {r['runs']:6d}")
    if results[0]["sea_text"]:
        print(results[0]["sea_text"])
    if results[0]["plant_notes"]:
        print(f"plant: {'; '.join(results[0]['plant_notes'])}")
    print(f"criterion: {results[0]['criterion']}; search {a.search}, {a.patterns} sign patterns; "
          f"{computed} runs computed, {reused} reused from {store}")
    return 0


main = tool(PROG, build_parser, body)
