"""python -m tuvgen.export: the sampled controller as deployable C (one .c, one .h, C99, only <math.h>).

Examples::

    python -m tuvgen.export --case C2 --controller lqi-hgo --rate 50 --out ctrl
    python -m tuvgen.export --case C2 --controller lqi-hgo --rate 50 --out ctrl --force --verify --noise 0.02,0.1
    python -m tuvgen.export --controller lqi-kalman --hardware my_hardware.toml --out ctrl_b --verify --format json
"""
from __future__ import annotations

import math
import sys

import numpy as np

from tuvgen.cli.common import design_kw, dump_json, nominal_params, numbers, parse_n, plant_params, tool
from tuvgen.cli.options import parser
from tuvgen.errors import ParameterError

PROG = "python -m tuvgen.export"


def build_parser(prog: str = PROG):
    return parser(prog, (
        "Write the nominal n = 1 design of a towed underwater vehicle as the controller it is on the vehicle: one "
        "sample of the discretised observer and the feedback law per call, generated as C99 (tuv_ctrl.c, tuv_ctrl.h; "
        "no dependency beyond <math.h>, no allocation, no globals but constants) from the CasADi expressions of "
        "tuvgen's sampled-data simulation, the design baked in and listed in the header with its provenance. "
        "--verify compiles it strictly, runs it in the loop against the simulated plant and times it."),
        ["case", "params", "controller", "hardware", "rate", "discretisation", "noise", "servo", "delay", "noise-seed",
         "export-out", "force", "verify", "n", "hydro-scale", "payload-scale", "v0", "w0", "verify-T", "u-limit",
         "eps", "design", "format"],
        epilog=__doc__.split("Examples::")[1], raw=True,
        controller={"default": "lqi-hgo"},
        n={"help": "cable segments of the plant the --verify run simulates, integer >= 1 (the controller is always "
                   "the n = 1 design)"},
        w0={"default": "-0.2,0.2,0.2,0.2",
            "help": "initial deviation of the --verify run (x_n, x_n+1 [deg], xd_n, xd_n+1 [deg/s])"})


def hardware_from_args(a):
    """The Hardware of --hardware FILE with --rate, --discretisation, --noise, --servo, --delay, --seed applied
    (every value validated here, before any design or compile). The options of any tool that lists them."""
    from tuvgen.hardware.spec import hardware
    return hardware(a.hardware, rate=a.rate, noise=a.noise, servo="keep" if a.servo is None else a.servo,
                    discretisation=a.discretisation, delay=a.delay, seed=getattr(a, "noise_seed", None))


def body(a, prog: str = PROG) -> int:
    from tuvgen.hardware.discrete import check_output_feedback, check_rate, resolve, smallest_stable_rate
    from tuvgen.hardware.export import MAX_REL_DIFF, check_out_dir, export_controller, verify
    from tuvgen.loop import controllers
    from tuvgen.loop.setup import setup
    ctrl = check_output_feedback(controllers.get(a.controller))
    hw = hardware_from_args(a)
    n = parse_n(a.n)
    w0 = numbers(a.w0, 4, "--w0 (x_n, x_n+1 [deg], xd_n, xd_n+1 [deg/s])")
    if not (math.isfinite(a.T) and 0 < a.T <= 3600):
        raise ParameterError(f"--T must be a --verify horizon in (0, 3600] s, got {a.T:g} s")
    out = check_out_dir(a.out, a.force)
    nominal = nominal_params(a)
    plant = plant_params(a, nominal)
    ls = setup(nominal, n, ctrl, plant=plant, **design_kw(a))
    if getattr(ctrl.law, "sampled_only", False):  # the NMPC: CasADi's code generation of its solver step
        return _nmpc(a, ls, hw, out, prog)
    rho = check_rate(ls, hw)  # a bad rate is one line on stderr, and nothing before it
    print(f"{prog}: exporting {ctrl.name} for {nominal.label} at {hw.rate:g} Hz ...", file=sys.stderr, flush=True)
    f_min = smallest_stable_rate(ls, hw)
    used = resolve(hw, ctrl)
    info = export_controller(ls, used, out, force=True, check=False)  # the folder was checked above
    report = {"files": info["files"], "nstate": info["nstate"], "controller": ctrl.name, "label": ctrl.label,
              "params": nominal.label, "params_digest": nominal.digest(), "case": nominal.case,
              "design_digest": ls.design_digest,
              "rate_hz": hw.rate, "discretisation": used.discretisation.text, "spectral_radius": rho,
              "smallest_stable_rate_hz": f_min, "hardware": used.to_dict(), "max_rel_diff": None, "step_ns": None}
    if a.verify:
        print(f"{prog}: verifying (strict compile, {a.T:g} s in the loop, timing) ...", file=sys.stderr, flush=True)
        v = verify(ls, used, out, w0=np.radians(w0), T=a.T)
        report.update({k: v[k] for k in ("max_rel_diff", "u_rel_diff", "xc_rel_diff", "x_rel_diff", "step_ns",
                                          "samples", "strict_compile", "passed")})
        report["verify"] = {"n": n, "w0_deg": w0, "T": v["T"], "status": v["status"], "limit": MAX_REL_DIFF}
    if a.format == "json":
        dump_json(report)
    else:
        print(f"wrote {', '.join(info['files'])}: {ctrl.label} at {hw.rate:g} Hz "
              f"({used.discretisation.text} observer), state of {info['nstate']}; {nominal.label}, parameters digest "
              f"{nominal.digest()}")
        print(f"sampled loop at the design point: spectral radius {rho:.6f} (stable); stable at every rate from "
              f"{f_min:.1f} Hz up; {used.text()}")
        if a.verify:
            ok = "PASSED" if report["passed"] else "FAILED"
            print(f"verify: {report['strict_compile']} compiles cleanly; in the loop with the simulated plant (n = {n}, "
                  f"{report['verify']['T']:g} s, {report['samples']} samples): largest difference from the in-process "
                  f"sampled-data simulation {report['max_rel_diff']:.3g} (relative; limit {MAX_REL_DIFF:g}): {ok}")
            print(f"one tuv_ctrl_step: {report['step_ns']:.0f} ns (timed in C over 2000000 calls)")
    return 0 if report.get("passed", True) else 1


def _nmpc(a, ls, hw, out, prog) -> int:
    from tuvgen.hardware.nmpc_export import export_report
    if a.rate is None:
        hw = hw.replace(rate=ls.controller.law.opts.rate)  # the NMPC's own rate unless one is given
    print(f"{prog}: exporting {ls.controller.name} at {hw.rate:g} Hz (CasADi code generation, ~30 s) ...",
          file=sys.stderr, flush=True)
    report = export_report(ls, hw, out, verify=a.verify)
    if a.format == "json":
        dump_json(report)
    else:
        print(f"wrote {', '.join(report['files'])}: {report['label']}, {report['horizon']}")
        if a.verify:
            print(f"verify: the compiled step against the in-process solver on {report['samples']} samples: max |du| "
                  f"{report['max_abs_diff_rad']:.3g} rad (limit {report['limit_rad']:g}): "
                  f"{'PASSED' if report['passed'] else 'FAILED'}")
    return 0 if report["passed"] in (None, True) else 1


main = tool(PROG, build_parser, body)
