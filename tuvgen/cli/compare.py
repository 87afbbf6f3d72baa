"""python -m tuvgen.compare: every registered controller through the same tests.

Runs each controller (default: all registered, --controller all or a comma list) through id_max (the
dissertation's criterion and linear search), LQI-style reference ramping (ascending and descending dd_max [m]), the
robustness matrix on the plant order --n (12 cells), Monte Carlo at sea (Hs 2 m, Tp 8 s, 0.3 m/s current:
success probability, median depth error RMS [m], attitude RMS [deg], wing rate RMS [deg/s]), the smallest
stable sample rate of the sampled controller with ideal sensors and wings [Hz] and the cost of one exported C
step [s]. Prints a table (Markdown) and the section "which controller where" (per test the best controller; per
controller what it wins and loses against A), --plot a figure, --format json one entry per controller. Every simulated
run is stored as it finishes (resumable; a repeated comparison is instant but for the rate and the timing).

Examples::

    python -m tuvgen.compare --case C2 --controllers all --plot compare.png
    python -m tuvgen.compare --case C2 --n 2 --controller lqi-hgo,gs-hgo --format json
    python -m tuvgen.compare --quick --controller fl-hgo
"""
from __future__ import annotations

import time

from tuvgen.cli.common import (
    check_output_path,
    dump_json,
    executor_from_args,
    nominal_params,
    parse_n,
    save_figure,
    tool,
)
from tuvgen.cli.options import parser
from tuvgen.errors import ParameterError

DESCRIPTION = __doc__.split("\n\n", 1)[1].split("Examples::")[0].strip()
PROG = "python -m tuvgen.compare"


def build_parser(prog: str = PROG):
    return parser(prog, DESCRIPTION, ["case", "params", "n", "format", "compare-controllers", "quick", "compare-runs", "plot",
                                      "store", "scheduler", "no-progress"],
                  epilog="examples:\n" + __doc__.split("Examples::")[1], raw=True,
                  quick={"help": "a small subset of every test (id_max to 1 deg in 0.5 deg steps, ramps to 10 m up "
                                 "and 4 m down, 2 of the 12 robustness cells, 2 sea runs of 60 s): minutes, for tests "
                                 "and a first look"},
                  plot={"help": "write the comparison's bar charts to this PNG"})


def parse_controllers(text: str) -> list[str]:
    """'all' or a comma list of registered controller names -> their names (ParameterError for an unknown one)."""
    from tuvgen.loop import controllers
    if text.strip() == "all":
        return controllers.names()
    names = [c.strip() for c in text.split(",") if c.strip()]
    if not names:
        raise ParameterError(f"--controller needs 'all' or a comma list of {', '.join(controllers.names())}")
    return [controllers.get(c).name for c in names]


def body(a, prog: str = PROG) -> int:
    from tuvgen.studies.compare import compare, figure, table, which_where
    t0 = time.perf_counter()
    n = parse_n(a.n)
    ctrls = parse_controllers(a.controller)
    if a.runs < 0:
        raise ParameterError(f"--runs must be an integer >= 1 (or 0: 100, 2 with --quick), got {a.runs}")
    if a.plot:
        check_output_path(a.plot, "--plot")
    params = nominal_params(a)
    with executor_from_args(a) as ex:
        entries = compare(ex, params, n, ctrls, quick=a.quick, runs=a.runs or None)
        computed, reused, store = ex.computed, ex.reused, ex.store.path
    if a.plot:
        save_figure(lambda: figure(entries), a.plot)
    if a.format == "json":
        dump_json(entries)
        return 0
    print("\n".join(table(entries) + [""] + which_where(entries)))
    print(f"{params.label}, n = {n}{' (quick subset)' if a.quick else ''}; sea: {entries[0]['mc_sea']}; "
          f"{computed} runs computed, {reused} reused from {store}; {time.perf_counter() - t0:.1f} s")
    return 0


main = tool(PROG, build_parser, body)
