"""python -m tuvgen.montecarlo: controllers at sea, by Monte-Carlo over sea realisations.

Each controller holds the vehicle at its design depth in the same sea state RUNS times: run k sees the
irregular sea (--sea HS:TP, JONSWAP) realised from seed --seed + k (optionally also a random initial
deviation, --w0-range, and a random surface current, --current-range), integrated to T. Prints per controller
the success probability (the run holds on: |attitude| <= 45 deg and a finite state to T) with its 95 % Wilson
interval, the fraction of runs whose cable stayed in tension and that saw reversed flow, and the median and
95th percentile of the engineers' metrics (depth error, attitude, wing activity, cable tension). Resumable:
every run is stored as it finishes.

Examples::

    python -m tuvgen.montecarlo --n 5 --controller lqi-hgo,lqi-kalman --sea 2.0:8 --current 0.3 --runs 1000 --seed 1
    python -m tuvgen.montecarlo --sea 4:10 --current 0.3 --runs 200 --plot rough.png --format json > rough.json
    python -m tuvgen.montecarlo --sea 2:8 --current-range 0:0.5 --w0-range 1 --runs 500 --scheduler local
"""
from __future__ import annotations

import math
import sys
import time

from tuvgen.cli.common import (
    check_output_path,
    saved_design,
    dump_json,
    executor_from_args,
    nominal_params,
    parse_n,
    save_figure,
    sea_state,
    tool,
)
from tuvgen.cli.options import parser
from tuvgen.errors import ParameterError

DESCRIPTION = __doc__.split("\n\n", 1)[1].split("Examples::")[0].strip()
PROG = "python -m tuvgen.montecarlo"


def build_parser(prog: str = PROG):
    return parser(prog, DESCRIPTION, [
        "case", "params", "n", "hydro-scale", "payload-scale", "v0", "format", "mc-controllers", "runs", "seed", "sea", "gusts",
        "heave", "current", "build-up", "conditions", "wave-kinematics", "w0-range", "current-range", "mc-T", "mc-method",
        "mc-rtol", "mc-atol", "initial", "cable", "plot", "netcdf", "store", "scheduler", "no-progress", "design"],
        epilog="examples:\n" + __doc__.split("Examples::")[1], raw=True,
        plot={"help": "write histograms of the main metrics and a box plot per controller to this PNG"})


def parse_range(text: str | None):
    """--current-range LO:HI [m/s] -> (lo, hi), or None."""
    if text is None:
        return None
    f = text.split(":")
    try:
        lo, hi = (float(v) for v in f)
    except ValueError:
        raise ParameterError(f"--current-range takes LO:HI, surface currents [m/s], e.g. 0:0.5, got {text!r}") from None
    if not (math.isfinite(lo) and math.isfinite(hi)):
        raise ParameterError(f"--current-range takes finite LO:HI [m/s], got {text!r}")
    if lo > hi:
        raise ParameterError(f"--current-range {text}: LO {lo:g} m/s is above HI {hi:g} m/s; give LO <= HI")
    return lo, hi


def body(a, prog: str = PROG) -> int:
    from tuvgen.loop import controllers
    from tuvgen.loop.simulate import check_horizon
    from tuvgen.studies.montecarlo import figure, plan, run_plan, table
    t0 = time.perf_counter()
    n = parse_n(a.n)
    ctrls = [c.strip() for c in a.controller.split(",") if c.strip()]
    from tuvgen import defaults
    from tuvgen.loop.controllers.nmpc import is_nmpc
    for c in ctrls:
        controllers.get(c)
        if is_nmpc(c) and (a.method, a.rtol, a.atol) != (defaults.MC_METHOD, defaults.MC_RTOL, defaults.MC_ATOL):
            raise ParameterError(f"{c} runs in its own sampled loop (RK4 plant steps of at most 1 ms): --method, "
                                 f"--rtol and --atol are the engine's; drop them or run {c} on its own")
    if a.runs < 1:
        raise ParameterError(f"--runs must be an integer >= 1, got {a.runs}")
    if a.T is not None:
        check_horizon(a.T)
    if not 0 < a.rtol < 1:
        raise ParameterError(f"--rtol must be in (0, 1), got {a.rtol:g} (e.g. 5e-3)")
    if not a.atol > 0:
        raise ParameterError(f"--atol must be > 0 (rad, rad/s), got {a.atol:g} (e.g. 5e-5)")
    sea = sea_state(a)
    current_range = parse_range(a.current_range)
    plot_path = check_output_path(a.plot, "--plot")
    nc_path = check_output_path(a.netcdf, "--netcdf")
    if nc_path:
        from tuvgen.loop.labelled import _xarray
        _xarray()  # refused before the study if xarray is missing
    nominal = nominal_params(a)
    # the whole study is validated and every design set up before a cluster starts or a run is made
    from tuvgen.config import Integration, Plant
    p = plan(Plant(nominal, n, a.cable, a.hydro_scale, a.payload_scale, a.v0, a.initial), ctrls, sea=sea, runs=a.runs,
             seed=sea.seed, w0_range_deg=a.w0_range, current_range=current_range,
             integration=Integration(a.T, a.method, *((None, None) if a.method == "rk4" else (a.rtol, a.atol))),
             design=saved_design(a))
    with executor_from_args(a) as ex:  # opens the store (and a cluster) first: a bad --store is the only line
        print(f"{prog}: {p.runs} runs ({', '.join(ctrls)}: {a.runs} each; {sea.text()}) ...", file=sys.stderr,
              flush=True)
        entries = run_plan(ex, p, desc=f"{nominal.label} n={n} at sea")
        computed, reused, store = ex.computed, ex.reused, ex.store.path
    if plot_path:
        save_figure(lambda: figure(entries), plot_path)
    if nc_path:
        from tuvgen.loop.labelled import montecarlo_dataset, write_netcdf
        write_netcdf(montecarlo_dataset(entries), nc_path)
    if a.format == "json":
        dump_json([{k: v for k, v in e.items() if k != "per_run"} for e in entries])
        return 0
    for line in table(entries):
        print(line)
    vehicle = f"--params {a.params}" if a.params else f"--case {a.case}"
    # a conditions file fixes its current, which simulate cannot replace: no rerun line under a current range
    fails = [] if (a.conditions and current_range) else [(e, f) for e in entries for f in e["failures"]][:1]
    for e, f in fails:
        print(f"rerun a failed run: python -m tuvgen.simulate {vehicle} --n {n} --controller {e['controller']} "
              + " ".join(_plant_args(a) + _sea_args(a, f))
              + f" --w0 {','.join(repr(float(v)) for v in f['w0_deg'])} --T {e['T']!r} "
              f"--method {a.method} --rtol {a.rtol!r} --atol {a.atol!r} --on-slack continue --plot run.png")
    print(f"{computed} runs computed, {reused} reused from {store}; {time.perf_counter() - t0:.1f} s"
          + (f"; wrote {plot_path}" if plot_path else ""))
    return 0


def _plant_args(a) -> list[str]:
    """The options of python -m tuvgen.simulate that give the study's plant (its perturbations and cable)."""
    out = [f"--{k.replace('_', '-')} {getattr(a, k)!r}" for k, d in (("hydro_scale", 1.0), ("payload_scale", 1.0))
           if getattr(a, k) != d]
    if a.v0 is not None:
        out.append(f"--v0 {a.v0!r}")
    if a.design:
        out.append(f"--design {a.design}")
    out += [f"--{k} {getattr(a, k)}" for k in ("initial", "cable") if getattr(a, k) is not None]
    return out


def _sea_args(a, f) -> list[str]:
    """The options of python -m tuvgen.simulate that give a failed run's sea and current."""
    out = []
    if a.conditions:  # the file holds the current and the sea; the run's seed replaces the file's
        return [f"--conditions {a.conditions}", f"--seed {f['seed']}"] + (
            [f"--build-up {a.build_up!r}"] if a.build_up is not None else [])
    if f.get("current"):
        c0, c1 = f["current"]
        out.append(f"--current {c0!r}" + (f",{c1!r}" if c1 else ""))
    if a.sea:
        out.append(f"--sea {a.sea}")
    elif a.heave:
        out.append(f"--heave {a.heave}")
    if a.gusts:
        out.append(f"--gusts {a.gusts}")
    if f.get("seed") is not None:
        out.append(f"--seed {f['seed']}")
    if a.build_up is not None:
        out.append(f"--build-up {a.build_up!r}")
    return out


main = tool(PROG, build_parser, body)
