"""python -m tuvgen.identify: fit the model's parameters to a measured tow, with intervals and a validation.

Fit --fit parameters of the order-n model to --record(s) by output-error multiple shooting on the generated ode
(exact Jacobians, Gauss-Newton / Levenberg-Marquardt), from --params (or --case); report the estimates with 95 %
Fisher intervals, a profile-likelihood check, the correlation matrix, the parameters the records cannot
determine, the residual RMS per channel; write the fitted parameter file (--out), predict held-out records
(--validate), or design the experiment to run (--design-input).
"""
from __future__ import annotations

import math
import sys

from tuvgen.cli.common import check_output_path, dump_json, nominal_params, numbers, parse_n, save_figure, tool
from tuvgen.cli.options import parser
from tuvgen.errors import ParameterError

DESCRIPTION = __doc__.split("\n\n", 1)[1]
PROG = "python -m tuvgen.identify"
EPILOG = """examples:
  python -m tuvgen.simulate --controller lqi-kalman --w0 0,0,0,0 --reference 5:49.705,15:50.705 --T 30 --csv tow.csv
  python -m tuvgen.identify --case C2 --record tow.csv --fit CL_m1,CL_t1 --out fitted.toml --plot residuals.png
  python -m tuvgen.identify --case C2 --fit CL_m1,CL_t1,x_g --design-input dither.csv --design-T 60"""


def build_parser(prog: str = PROG):
    return parser(prog, DESCRIPTION, ["case", "params", "n", "cable", "id-record", "id-fit", "id-out", "id-validate",
                                      "id-window", "id-noise", "id-tension", "id-profile", "design-input", "design-T",
                                      "design-amplitude", "plot", "format"], epilog=EPILOG, raw=True)


def body(a, prog: str = PROG) -> int:
    from tuvgen.identify.estimate import Shooting, identify, parse_fit
    from tuvgen.model.params import params_file_text
    if not a.fit:
        raise ParameterError("--fit NAMES is required (e.g. --fit CL_m1,CL_t1 or a group: hydro)")
    names, bounds = parse_fit(a.fit)
    n = parse_n(a.n)
    p = nominal_params(a)
    noise = None
    if a.noise is not None:
        want = 3 if a.tension else 2
        v = numbers(a.noise, want, "--noise SIGMA_DEPTH,SIGMA_ATTITUDE" + (",SIGMA_TENSION ([m], [deg], [N])"
                                                                         if a.tension else " ([m], [deg])"))
        if min(v) <= 0:
            raise ParameterError(f"--noise must be positive standard deviations, got {a.noise!r}")
        noise = (v[0], math.radians(v[1]), *v[2:])
    if not (a.window > 0):
        raise ParameterError(f"--window must be a positive length [s], got {a.window:g}")
    if a.design_input:
        return _design(a, p, n, names, noise)
    if not a.record:
        raise ParameterError("--record FILE.csv is required to fit (or --design-input FILE.csv to design an experiment)")
    out = check_output_path(a.out, "--out")
    plot = check_output_path(a.plot, "--plot")
    from tuvgen.identify.record import read_record
    # every input read and checked before any work (a bad one is one line on stderr)
    records = [read_record(s.strip()) for s in a.record.split(",") if s.strip()]
    validate = [read_record(s.strip()) for s in (a.validate or "").split(",") if s.strip()]
    profile = None if a.profile == "none" else ("auto" if a.profile == "auto" else a.profile.split(","))
    if isinstance(profile, list):
        bad = [k for k in profile if k not in names]
        if bad:
            raise ParameterError(f"--profile {', '.join(bad)} is not among --fit {', '.join(names)}")
    print(f"{prog}: fitting {', '.join(names)} (n = {n}) to {', '.join(r.name for r in records)} ...", file=sys.stderr)
    res = identify(p, n, records, names, bounds=bounds, sigma=noise, validate=validate, profile=profile,
                   shooting=Shooting(window=a.window, cable=a.cable, tension=a.tension))
    if out:
        out.write_text(params_file_text(res.to_params()))
        print(f"wrote {out}", file=sys.stderr)
    if plot:
        save_figure(lambda: res.plot_residuals(), plot)
        print(f"wrote {plot}", file=sys.stderr)
    if a.format == "json":
        dump_json(res.to_dict())
    else:
        print(_table(res))
    return 0


def _table(res) -> str:
    from tuvgen.model.params import UNITS
    lines = [(f"{res.params.label}, n = {res.n}: fitted {', '.join(res.names)} to {', '.join(res.records)} "
             f"({res.windows} windows of {res.window_s:g} s; {res.iterations} iterations, "
             f"{'converged' if res.converged else 'NOT converged'})"),
             f"{'parameter':10} {'start':>12} {'estimate':>12} {'95 % interval (Fisher)':>30} {'profile':>30}  unit"]
    for k in res.names:
        ci = res.ci95[k]
        ci_t = ("at its bound" if k in res.at_bound else "unidentifiable") if ci is None else f"[{ci[0]:.5g}, {ci[1]:.5g}]"
        pr = res.profile.get(k)
        pr_t = "" if pr is None else f"[{pr['ci95'][0]:.5g}, {pr['ci95'][1]:.5g}]"
        lines.append(f"{k:10} {res.start[k]:12.5g} {res.estimates[k]:12.5g} {ci_t:>30} {pr_t:>30}  {UNITS[k]}")
    if res.unidentifiable:
        lines.append(f"the records cannot determine: {', '.join(res.unidentifiable)} (rank or width of the "
                     f"information; condition {res.condition:.3g})")
    ids = [k for k in res.names if k not in res.unidentifiable]
    if len(ids) > 1:
        lines.append("correlation of the estimates:")
        for i, k in enumerate(res.names):
            if k in ids:
                row = " ".join(f"{res.correlation[i, res.names.index(j)]:6.3f}" for j in ids)
                lines.append(f"  {k:10} {row}")
    for r, v, s in zip(res.records, res.residual_rms, res.start_rms or [None] * len(res.records)):
        st = "" if s is None else f" (start: {_rms(s)})"
        lines.append(f"residual RMS {r}: {_rms(v)}{st}")
    lines.append(f"noise estimated: {_rms(res.sigma)}")
    for v in res.validation:
        lines.append(f"validation {v.record}: RMS {_rms(v.fitted_rms)} (start {_rms(v.start_rms)})")
    return "\n".join(lines)


def _rms(v) -> str:
    """depth [m], attitude [deg] (and tension [N]) for people."""
    return (f"depth {v[0]:.4g} m, attitude {math.degrees(v[1]):.4g} deg"
            + (f", tension {v[2]:.4g} N" if len(v) > 2 else ""))


def _design(a, p, n, names, noise) -> int:
    import csv

    from tuvgen.identify.design_input import design_input
    path = check_output_path(a.design_input, "--design-input")
    if not (a.design_T > 0) or not (0 < a.design_amplitude < 30):
        raise ParameterError("--design-T must be positive [s] and --design-amplitude in (0, 30) deg")
    print(f"python -m tuvgen.identify: designing a {a.design_T:g} s experiment for {', '.join(names)} ...",
          file=sys.stderr)
    d = design_input(p, n, names, T=a.design_T, amplitude=math.radians(a.design_amplitude),
                     sigma=noise or (0.02, math.radians(0.1)), window=a.window, cable=a.cable)
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["t_s", "u1_deg", "u2_deg"])
        for k in range(d.t.size):
            w.writerow([f"{d.t[k]:.4f}", f"{math.degrees(d.d[k, 0]):.6f}", f"{math.degrees(d.d[k, 1]):.6f}"])
    print(f"wrote {path}", file=sys.stderr)
    if a.format == "json":
        dump_json(d.to_dict())
    else:
        print(f"dither: multisine {d.band[0]:g}-{d.band[1]:g} Hz, peak {a.design_amplitude:g} deg on each wing, "
              f"{a.design_T:g} s, added to the controller's wing command")
        for k, v in d.predicted.items():
            print(f"  {k:10} predicted 95 % interval +-{100 * v:.3g} % of the value" if math.isfinite(v) else
                  f"  {k:10} not determined by this experiment (unidentifiable: rank or width of the information)")
    return 0


main = tool(PROG, build_parser, body)
