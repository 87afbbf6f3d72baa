"""python -m tuvgen.simulate: one closed-loop run of the nominal n = 1 design on a plant of order n.

Examples::

    python -m tuvgen.simulate --case C2 --controller lq-hgo --w0=-2.0,2.0,2.0,2.0 --plot c2.png --csv c2.csv
    python -m tuvgen.simulate --controller lqi-kalman --n 5 --v0-profile a --hydro-scale 0.8 --format json
    python -m tuvgen.simulate --controller lq-state --w0 0,0,0,0 --switch 10:85.205,200:50.205
    python -m tuvgen.simulate --controller lqi-hgo --w0 0,0,0,0 --reference 20:48.205,40:40.205:20
    python -m tuvgen.simulate --controller lq-hgo --w0-file deviations.csv --format json > runs.json
    python -m tuvgen.simulate --controller lq-hgo --method rk4 --h 0.001     # the fixed-step engine
    python -m tuvgen.simulate --controller lqi-hgo --w0 0,0,0,0 --current 0.3 --sea 2.0:8 --seed 1 --plot sea.png
    python -m tuvgen.simulate --controller lqi-kalman --w0 0,0,0,0 --current 0.3 --gusts 0.05:190 --heave ship.csv
    python -m tuvgen.simulate --controller lqi-kalman --w0 0,0,0,0 --conditions examples/sea_conditions.toml --rate 50
    python -m tuvgen.simulate --controller lqi-hgo --rate 50 --noise 0.02,0.1 --servo 0.1:60   # on the vehicle's computer
"""
from __future__ import annotations

import math
import sys

import numpy as np

from tuvgen import defaults
from tuvgen.cli.common import (
    check_flow,
    check_output_path,
    design_kw,
    dump_json,
    nominal_params,
    numbers,
    parse_n,
    plant_params,
    save_figure,
    sea_state,
    tool,
)
from tuvgen.cli.options import parser
from tuvgen.errors import ParameterError

PROG = "python -m tuvgen.simulate"


def parse_profile(text):
    if text in defaults.V0_PROFILES:
        return defaults.V0_PROFILES[text]
    try:
        v = [float(s) for s in text.split(":")]
    except ValueError:
        v = []
    if len(v) != 4 or not all(math.isfinite(x) for x in v) or v[0] <= 0 or v[1] <= 0 or v[2] < 0 or v[3] <= v[2]:
        raise ParameterError(f"--v0-profile must be none, a, b or V0A:V0B:T1:T2 (m/s, m/s, s, s) with speeds > 0 and "
                             f"0 <= T1 < T2, got {text!r}")
    return tuple(v)


def parse_schedule(a) -> tuple[list, list]:
    """--switch T:DEPTH[:reset] and --reference T:DEPTH[:RAMP] lists (s, m)."""
    lists = {"switch": [], "reference": []}
    for text, kind in ((a.switch, "switch"), (a.reference, "reference")):
        for item in filter(None, (s.strip() for s in text.split(","))):
            f = item.split(":")
            hint = "reset" if kind == "switch" else "RAMP"
            try:
                if len(f) not in (2, 3):
                    raise ValueError
                t, depth = float(f[0]), float(f[1])
                extra = f[2] if len(f) > 2 else ""
                if kind == "reference":
                    extra = float(extra) if extra else 0.0
                    if not (math.isfinite(extra) and extra >= 0):
                        raise ValueError
                if not (math.isfinite(t) and math.isfinite(depth) and t > 0):
                    raise ValueError
            except (ValueError, IndexError):
                raise ParameterError(f"--{kind} entries are T:DEPTH[:{hint}] with T > 0 [s] and DEPTH [m] finite, "
                                     f"got {item!r}") from None
            if kind == "switch" and extra not in ("", "reset"):
                raise ParameterError(f"--switch: the third field may only be 'reset', got {extra!r}")
            lists[kind].append((t, depth, extra == "reset" if kind == "switch" else extra))
    return lists["switch"], lists["reference"]


W0_COLUMNS = "x_n, x_n+1 [deg], xd_n, xd_n+1 [deg/s]"
MAX_W0_LINES = 100_000  # runs of one --w0-file batch (checked before a line is converted)


def read_w0_file(path: str) -> np.ndarray:
    """The deviations of a --w0-file: (B, 4) [deg, deg/s], one per line; blank lines and '#' comments skipped."""
    from tuvgen.datafile import read_csv_rows
    _, lines = read_csv_rows(path, "--w0-file", MAX_W0_LINES, fix=f"one line of 4 numbers per run: {W0_COLUMNS}")
    rows = []
    for ln, cells in lines:
        if len(cells) != 4:
            raise ParameterError(f"--w0-file {path} line {ln}: {len(cells)} columns, expected 4 ({W0_COLUMNS})")
        row = []
        for col, c in enumerate(cells, 1):
            try:
                v = float(c)
            except ValueError:
                v = math.nan
            if not math.isfinite(v):
                raise ParameterError(f"--w0-file {path} line {ln} column {col}: {c[:40]!r} is not a finite number")
            row.append(v)
        rows.append(row)
    if not rows:
        raise ParameterError(f"--w0-file {path}: no deviations in it (one line of 4 numbers per run: {W0_COLUMNS})")
    return np.array(rows)


def build_parser(prog: str = PROG):
    return parser(prog, (
        "Simulate the closed loop of a towed underwater vehicle: the nominal n = 1 design (LQ or LQI, state "
        "feedback or high-gain / Kalman observer, wings saturated) on a plant of order n, integrated to T. "
        "Exit code 0 when the run was done, whatever its outcome (SUCCESS or FAILURE is the result)."),
        ["case", "params", "n", "hydro-scale", "payload-scale", "v0", "format", "controller", "w0", "T", "v0-profile",
         "u-limit", "eps", "method", "rtol", "atol", "h", "initial", "cable", "on-slack", "stop-on-failure", "csv",
         "plot", "animate", "netcdf", "switch", "reference", "w0-file", "current", "heave", "sea", "gusts", "seed",
         "build-up", "conditions", "wave-kinematics", "hardware", "rate", "discretisation", "noise", "servo", "delay",
         "noise-seed", "design"],
        epilog=__doc__.split("Examples::")[1], raw=True,
        plot={"help": "write the run's figure (depth, attitude, wings, errors, W, v0, tension) to this PNG"},
        noise_seed={"flags": ["--noise-seed"]})


def _progress(T, requested: bool = True):
    """A progress bar of the seconds integrated, for long runs (tuvgen.progress: a terminal, or TUVGEN_PROGRESS=1)."""
    from tuvgen.progress import bar, enabled
    if T < 2000 or not enabled(requested):
        return None
    shown = bar(round(T), f"{PROG}: integrating", "s")

    def cb(t):
        shown.update(max(0, min(round(t), round(T)) - shown.n))
    cb.close = shown.close
    return cb


def body(a, prog: str = PROG) -> int:
    from tuvgen.loop import controllers
    from tuvgen.loop.engine import Simulator
    from tuvgen.loop.setup import build_schedule, setup
    from tuvgen.loop.simulate import check_horizon, simulate
    n = parse_n(a.n)
    ctrl = controllers.get(a.controller)
    w0 = numbers(a.w0, 4, f"--w0 ({W0_COLUMNS})")
    if a.T is not None:
        check_horizon(a.T)
    if a.h is not None and not (a.h > 0 and abs(defaults.SAMPLE / a.h - round(defaults.SAMPLE / a.h)) < 1e-9):
        raise ParameterError(f"--h {a.h:g} s: the RK4 step must be > 0 and divide the {defaults.SAMPLE:g} s sample "
                             f"spacing (e.g. 0.005, 0.002, 0.001)")
    method = a.method or ("rk4" if a.h is not None else defaults.METHOD)
    if a.h is not None and method != "rk4":
        raise ParameterError(f"--h {a.h:g} s is the step of --method rk4; --method {method} chooses its own steps "
                             f"(set --rtol / --atol)")
    if method == "rk4" and (a.rtol is not None or a.atol is not None):
        raise ParameterError("--rtol / --atol set the error control of --method rodasp, rodas4, dp5 or tsit5; --method rk4 "
                             "takes a fixed step --h")
    if a.rtol is not None and not 0 < a.rtol < 1:
        raise ParameterError(f"--rtol must be in (0, 1), got {a.rtol:g} (e.g. 1e-6)")
    if a.atol is not None and not a.atol > 0:
        raise ParameterError(f"--atol must be > 0 (rad, rad/s), got {a.atol:g} (e.g. 1e-8)")
    sea = sea_state(a)
    if sea.moving and method == "rk4":
        raise ParameterError("--heave / --sea / --gusts move the environment along the run: that needs an "
                             "error-controlled --method (rodasp, rodas4, dp5, tsit5); the RK4 engine takes a constant one")
    hw = None
    if any(v is not None for v in (a.hardware, a.rate, a.discretisation, a.noise, a.servo, a.delay, a.noise_seed)):
        from tuvgen.cli.export import hardware_from_args
        hw = hardware_from_args(a)
        if sea.kinematics:  # before the compile: the sampled loop's plant has no water motion
            raise ParameterError("the sampled loop (--hardware, --rate, ...) does not take the waves' water motion yet: "
                                 "drop --wave-kinematics, or simulate the continuous loop")
        for opt, given in (("--w0-file", a.w0_file is not None),
                           ("--method", a.method is not None), ("--h", a.h is not None)):
            if given:
                raise ParameterError(f"{opt} is not available with the sampled controller (--hardware, --rate, "
                                     f"--noise, --servo, ...): its plant runs a fixed 1 ms step between samples")
    W0 = None
    if a.w0_file is not None:
        if a.w0 != build_parser().get_default("w0"):
            raise ParameterError("give either --w0 (one run) or --w0-file (many runs), not both")
        if a.plot or a.animate:
            raise ParameterError(f"{'--plot' if a.plot else '--animate'} draws one run; with --w0-file write --csv files (one per run) or --format json")
        W0 = read_w0_file(a.w0_file)
    csv_path = check_output_path(a.csv, "--csv")
    plot_path = check_output_path(a.plot, "--plot")
    if check_output_path(a.netcdf, "--netcdf"):
        from tuvgen.loop.labelled import _xarray
        _xarray()  # refused before the run if xarray is missing
    if a.animate:
        from tuvgen.loop.animate import check_animation_path
        check_animation_path(check_output_path(a.animate, "--animate"))
    prof = parse_profile(a.v0_profile)
    switches, references = parse_schedule(a)
    # the controller is the nominal design; the plant carries the perturbations (and a v0 from the start)
    nominal = nominal_params(a)
    plant = plant_params(a, nominal, sea.current if (sea.current.c0 or sea.current.c1) else None)
    kw = dict(profile=prof, **design_kw(a))
    ls = setup(nominal, n, ctrl, plant=plant, initial=a.initial, cable=a.cable, **kw)
    schedule = build_schedule(ls, switches, references, **kw)
    T = a.T
    if T is None and schedule:
        T = max(sw.t for sw in schedule) + schedule[-1].ls.T_default
    T = check_horizon(ls.T_default if T is None else T)
    from tuvgen.loop.simulate import check_build_up, check_schedule
    check_schedule(ls, schedule, T)  # before the compile: an event after T (--switch, --reference, --v0-profile)
    check_build_up(T, [sea.heave()], [sea.gust()])  # and a --build-up that reaches T
    # gusts reaching the towing speed (a profile's slowest): refused before the compile
    check_flow(a, sea, [nominal], T, None if prof is None else min(prof[0], prof[1]))
    heave, gusts = sea.heave(), sea.gust()
    from tuvgen.model.ccache import cache_dir
    cache_dir()  # an unsafe compiled-code cache is the only line, not after the progress line
    if getattr(ctrl.law, "sampled_only", False):  # the NMPC runs in its own sampled loop (tuvgen.hardware.nmpc_loop)
        from tuvgen.hardware.nmpc_loop import run_nmpc
        if W0 is not None or a.method is not None or a.h is not None or a.rtol is not None or a.atol is not None:
            raise ParameterError(f"{ctrl.name}: --w0-file, --method, --rtol, --atol and --h are not available for the "
                                 f"NMPC (its own "
                                 f"sampled loop: one run, the plant's RK4 step at most 1 ms)")
        res = run_nmpc(ls, hw, np.radians(w0), T, schedule=schedule, heave=heave, gusts=gusts, on_slack=a.on_slack,
                       stop_on_failure=a.stop_on_failure)
        return _report(a, res, ls, schedule, (csv_path, plot_path), w0, sea, (heave, gusts))
    if hw is not None:  # a rate at which the sampled loop is unstable: refused before the compile
        from tuvgen.hardware.discrete import check_output_feedback, check_rate
        check_output_feedback(ctrl)
        for one in [ls] + [sw.ls for sw in schedule]:
            check_rate(one, hw)  # a one-line refusal naming the smallest stable rate
    elif method == "rk4" and a.h is not None:
        from tuvgen.loop.engine import check_rk4_step
        check_rk4_step(a.h)
    print(f"{prog}: compiling / loading the closed loop (n = {n}, {ctrl.name}) ...", file=sys.stderr, flush=True)
    if hw is not None:
        return _sampled(a, ls, hw, w0, T, schedule, (csv_path, plot_path), sea, (heave, gusts))
    sim = Simulator(n, ctrl, h=a.h, method=method, rtol=a.rtol, atol=a.atol, cable=ls.cable)
    if W0 is not None:
        return _batch(a, sim, ls, W0, T, schedule, csv_path, nominal, n, ctrl, heave, gusts)
    cb = _progress(T, not getattr(a, "no_progress", False))
    res = simulate(sim, ls, np.radians(w0), T, schedule=schedule, stop_on_failure=a.stop_on_failure, progress=cb,
                   on_slack=a.on_slack, heave=heave, gusts=gusts)
    if cb:
        cb.close()
    return _report(a, res, ls, schedule, (csv_path, plot_path), w0, sea, (heave, gusts))


def _sampled(a, ls, hw, w0, T, schedule, paths, sea, signals) -> int:
    """The run with the controller as a sampled program on the vehicle's computer (tuvgen.hardware); paths and
    signals as _report's."""
    from tuvgen.hardware.sampled import run_sampled, simulator_for
    heave, gusts = signals
    res = run_sampled(simulator_for(ls, hw), ls, hw, np.radians(w0), T, schedule=schedule, on_slack=a.on_slack,
                      stop_on_failure=a.stop_on_failure, check=False, heave=heave, gusts=gusts)
    return _report(a, res, ls, schedule, paths, w0, sea, (heave, gusts))


def _report(a, res, ls, schedule, paths, w0, sea, signals) -> int:
    """Print or write one run's result. paths: (the --csv path, the --plot path), each None when not asked;
    signals: (heave, gusts), the realised tow-point motion and gusts the run saw (each None when still); the
    vehicle, order and controller are the setup's (ls)."""
    csv_path, plot_path = paths
    heave, gusts = signals
    nominal, n, ctrl = ls.design_params, ls.n, ls.controller
    if csv_path:
        from tuvgen.loop.output import write_csv
        write_csv(res, csv_path, ls.plant_params, heave=heave)
    if a.animate:
        from tuvgen.loop.animate import animate_run
        animate_run(res, ls, a.animate, heave=heave)
    if a.netcdf:
        from tuvgen.loop.labelled import runs_dataset, write_netcdf
        write_netcdf(runs_dataset([res], params=ls.plant_params), a.netcdf)
    if plot_path:
        from tuvgen.loop.output import plot_run
        save_figure(lambda: plot_run(res, ls, schedule, heave=heave, gusts=gusts), plot_path)
    if a.format == "json":
        dump_json({**res.to_dict(), "sea": sea.describe()})
    else:
        print(f"{nominal.label}, n = {n}, {ctrl.name}, w0 = ({', '.join(f'{v:g}' for v in w0)}) (deg, deg, deg/s, "
              f"deg/s), {sea.text()}: {'SUCCESS' if res.success else 'FAILURE'} ({res.reason})")
        print(f"peak |attitude| {res.peak_attitude_deg:.2f} deg; final error {res.final_error:.2e} (rad, rad/s); "
              f"integrated to t = {res.t_end:g} s of T = {res.T:g} s; min local flow v_x {res.min_vx:.3f} m/s"
              + (" (REVERSED FLOW: outside the model's validity)" if res.reversed_flow else ""))
        print(f"cable tension {res.tension_min:.0f} .. {res.tension_max:.0f} N over every integration step "
              f"({np.nanmin(res.tension):.0f} .. {np.nanmax(res.tension):.0f} N in the 20 ms series; "
              f"tow point up to {res.tow_tension_max:.0f} N)"
              + (f"; INVALID: {res.validity}" if res.validity else "; every link in tension"))
        print(f"criterion: {res.criterion}; {res.steps} steps")
        if csv_path:
            print(f"wrote {csv_path} ({res.t.size} samples, 0 .. {res.t[-1]:g} s)")
        if plot_path:
            print(f"wrote {plot_path}")
        if a.animate:
            print(f"wrote {a.animate}")
    return 0


def _batch(a, sim, ls, W0, T, schedule, csv_path, nominal, n, ctrl, heave=None, gusts=None) -> int:
    """--w0-file: every deviation of the file as one batch on both cores; one JSON list or one line per run."""
    from tuvgen.loop.simulate import simulate_batch
    results = simulate_batch(sim, ls, np.radians(W0), T, schedule=schedule, stop_on_failure=a.stop_on_failure,
                             on_slack=a.on_slack, heave=None if heave is None else [heave] * len(W0),
                             gusts=None if gusts is None else [gusts] * len(W0),
                             series=bool(csv_path or a.netcdf))  # JSON / text: the summaries, not ~3.6 MB a run
    paths = []
    if csv_path:
        from pathlib import Path

        from tuvgen.loop.output import write_csv
        base = Path(csv_path)
        for i, res in enumerate(results, 1):
            paths.append(base.with_name(f"{base.stem}_{i:04d}{base.suffix or '.csv'}"))
            write_csv(res, paths[-1], ls.plant_params, heave=heave)
    if a.netcdf:  # the batch as one labelled data set: runs x time x signals
        from tuvgen.loop.labelled import runs_dataset, write_netcdf
        write_netcdf(runs_dataset(results, params=ls.plant_params), a.netcdf)
    if a.format == "json":
        dump_json([{"w0_deg": w.tolist(), **r.to_dict(), **({"csv": str(p)} if paths else {})}
                   for w, r, p in zip(W0, results, paths or [None] * len(results))])
        return 0
    ok = sum(r.success for r in results)
    print(f"{nominal.label}, n = {n}, {ctrl.name}, {len(results)} runs from {a.w0_file}: {ok} SUCCESS, "
          f"{len(results) - ok} FAILURE; T = {T:g} s; {results[0].criterion}")
    for w, r in zip(W0, results):
        print(f"  w0 = ({', '.join(f'{v:g}' for v in w)}) (deg, deg/s): {'SUCCESS' if r.success else 'FAILURE'} "
              f"({r.reason}); peak |attitude| {r.peak_attitude_deg:.2f} deg; {r.steps} steps")
    if paths:
        print(f"wrote {len(paths)} CSV files: {paths[0]} .. {paths[-1]}")
    return 0


main = tool(PROG, build_parser, body)
