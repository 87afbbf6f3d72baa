"""python -m tuvgen.hardware: the (sample rate x sensor noise) map of controllers on their hardware.

Examples::

    python -m tuvgen.hardware --case C2 --controller lqi-hgo,lqi-kalman --rates 20,50,100,200 --noise 0,0.02,0.05,0.1
    python -m tuvgen.hardware --controller lqi-hgo,lqi-kalman --servo 0.05:60 --plot map.png --format json
"""
from __future__ import annotations

import math

from tuvgen.cli.common import (
    check_output_path,
    dump_json,
    nominal_params,
    parse_n,
    saved_design,
    save_figure,
    study_sea,
    tool,
)
from tuvgen.cli.options import parser
from tuvgen.errors import ParameterError

PROG = "python -m tuvgen.hardware"


def build_parser(prog: str = PROG):
    return parser(prog, (
        "Map where each controller still holds the vehicle, over the controller's sample rate and the sensors' "
        "noise: sampled-data runs (observer discretised, wings held between samples, seeded sensor noise, the "
        "servos, bias, quantisation and delay of --hardware / --servo) from a small deviation in four sign "
        "patterns; per cell the fraction of runs that hold (attitude within +-45 deg, RMS depth error below "
        "0.5 m over the second half) and their RMS depth error; a rate at which the sampled loop is unstable is "
        "marked so."),
        ["case", "params", "controllers", "rates", "noise-levels", "map-hardware", "discretisation", "servo", "delay",
         "seeds", "w0-level", "sweep-T", "n", "current", "heave", "sea", "gusts", "seed", "build-up", "conditions", "plot",
         "design", "format", "no-progress"],
        epilog=__doc__.split("Examples::")[1], raw=True, controllers={"default": "lqi-hgo,lqi-kalman"},
        n={"help": "cable segments of the plant, integer >= 1 (the controller is the n = 1 design)"})


def body(a, prog: str = PROG) -> int:
    from tuvgen.hardware.discrete import check_output_feedback
    from tuvgen.hardware.spec import hardware
    from tuvgen.hardware.sweep import a_beats_b, parse_noise_levels, parse_rates, plot_map, sweep
    names = [c.strip() for c in a.controller.split(",") if c.strip()]
    for name in names:
        check_output_feedback(name)
    rates = parse_rates(a.rates)
    noises = parse_noise_levels(a.noise)
    try:
        seeds = int(a.seeds)
    except ValueError:
        seeds = 0
    if not 1 <= seeds <= 100:
        raise ParameterError(f"--seeds must be an integer in [1, 100], got {a.seeds!r}")
    if not (0 <= a.w0_level <= 5):
        raise ParameterError(f"--w0-level must be in [0, 5] (deg, deg/s), got {a.w0_level:g}")
    if not (math.isfinite(a.T) and 1 <= a.T <= 3600):
        raise ParameterError(f"--T must be a horizon in [1, 3600] s, got {a.T:g} s")
    n = parse_n(a.n)
    plot_path = check_output_path(a.plot, "--plot")
    hw = hardware(a.hardware, servo="keep" if a.servo is None else a.servo, discretisation=a.discretisation,
                  delay=a.delay)
    p = nominal_params(a)
    sea = study_sea(a, [p], horizon=a.T)  # the plant's water and the ship's motion (a current checked against its equilibrium)
    from tuvgen.progress import bar
    shown = bar(None, "rate x noise map", "run", requested=not a.no_progress)

    def progress(done, total):  # the one progress mechanism (tuvgen.progress), as the studies'
        shown.total = total
        shown.update(done - shown.n)

    cells = sweep(p, names, rates, noises, hardware=hw, n=n, w0_level=math.radians(a.w0_level),
                  seeds=tuple(range(seeds)), T=a.T, progress=progress, sea=sea, design=saved_design(a))
    shown.close()
    beats = a_beats_b(cells, names[0], names[1]) if len(names) >= 2 else []
    if plot_path:
        save_figure(lambda: plot_map(cells), plot_path)
    if a.format == "json":
        dump_json([{"params": p.label, "params_digest": p.digest(), "case": p.case, "n": n, "T": a.T,
                    "w0_level_deg": a.w0_level, "hardware": hw.to_dict(), "cells": cells,
                    "sea": None if sea is None else sea.describe(),
                    "first_beats_second": beats}])
        return 0
    print(f"{p.label}, n = {n}: runs from w0 = {a.w0_level:g} (deg, deg/s) in 4 sign patterns x {seeds} seed(s), "
          f"T = {a.T:g} s; hardware besides rate and noise: {hw.text().split('; ', 1)[1]}"
          + (f"; {sea.text()}" if sea is not None else ""))
    print("  controller        rate [Hz]  sigma depth [m]  sigma att [deg]  hold  RMS depth err [m]  RMS att [deg]")
    for c in cells:
        if c["stable"] is False:
            print(f"  {c['controller']:16s}  {c['rate_hz']:9g}  {c['sigma'][0]:15g}  {c['sigma_attitude_deg']:15.3g}  "
                  f"unstable: needs >= {c['f_min_hz']:.1f} Hz")
            continue
        print(f"  {c['controller']:16s}  {c['rate_hz']:9g}  {c['sigma'][0]:15g}  {c['sigma_attitude_deg']:15.3g}  "
              f"{c['held']:2d}/{c['runs']:<2d} {c['rms_depth']:18.4f}  {c['rms_attitude_deg']:13.4f}"
              + (f"  (NMPC: p99 solve {1e3 * (c['nmpc_solve_time_p99_s'] or 0):.1f} ms, {c['nmpc_overruns']} "
                 f"overruns, {c['nmpc_failed_solves']} failed solves)" if "nmpc_overruns" in c else ""))
    if beats:
        won = [b for b in beats if b["beats"]]
        print(f"{names[0]} does better than {names[1]} in {len(won)} of {len(beats)} cells"
              + (f"; at the slowest such rate {min(b['rate_hz'] for b in won):g} Hz and up to noise "
                 f"{max(b['sigma'][0] for b in won):g} m" if won else ""))
    if plot_path:
        print(f"wrote {plot_path}")
    return 0


main = tool(PROG, build_parser, body)
