"""The NMPC's step as C: CasADi's code generation of the sqpmethod + qrqp solver (issue 23, item 3).

The exported function is one real-time step of tuvgen.control.nmpc.NMPC with the design, the bounds and the
horizon baked in:

    nmpc_step(w0, p, lam_x0, lam_g0) -> (w, lam_x, lam_g, u)

w0 (nw,) the warm start (the previous solution shifted: NMPC.shifted), p (np,) the parameters
(NMPC.parameters: estimate and integral, held command, reference depths and their equilibria), lam_x0 (nw,),
lam_g0 (ng,) the multipliers' warm start; w, lam_x, lam_g the new solution, u (2,) the wing command [rad]
(clipped to the wing limit). The program on the vehicle keeps w, lam_x, lam_g for the next sample, as NMPC.step
does. CasADi generates the C of the whole step (the SQP, the model's functions, the QP's calls); with DAQP the
program links DAQP's static library (bundled with CasADi; BSD-licensed C), with qrqp it is self-contained. It is
compiled here with the system compiler and checked against the in-process solver: the same inputs, u to 1e-9.
"""
from __future__ import annotations

import subprocess
from pathlib import Path

import casadi as ca
import numpy as np

STEP_NAME = "nmpc_step"
CHECK_TOL = 1e-9  # [rad] the exported u against the in-process solver's


def step_function(mpc) -> ca.Function:
    """The MX function nmpc_step of the module docstring, calling the NMPC's (sqpmethod) solver."""
    if mpc.opts.solver != "sqp":
        from tuvgen.errors import ParameterError
        raise ParameterError(f"NMPC solver {mpc.opts.solver}: only sqp (sqpmethod + qrqp) is exported to C")
    w0, p = ca.MX.sym("w0", mpc.nw), ca.MX.sym("p", mpc.np)
    lx, lg = ca.MX.sym("lam_x0", mpc.nw), ca.MX.sym("lam_g0", mpc.ng)
    sol = mpc.solver(x0=w0, p=p, lbx=mpc.lbw, ubx=mpc.ubw, lbg=mpc.lbg, ubg=mpc.ubg, lam_x0=lx, lam_g0=lg)
    w = sol["x"]
    u = ca.fmin(ca.fmax(w[mpc.NZ:mpc.NZ + mpc.NU], -mpc.u_limit), mpc.u_limit)
    return ca.Function(STEP_NAME, [w0, p, lx, lg], [w, sol["lam_x"], sol["lam_g"], u],
                       ["w0", "p", "lam_x0", "lam_g0"], ["w", "lam_x", "lam_g", "u"])


def step_code(mpc, *, with_header: bool) -> ca.CodeGenerator:
    """CasADi's code generator holding nmpc_step of NMPC mpc (step_function), C doubles: the export's file and
    the loops' cached source (tuvgen.hardware.nmpc_native) are this one text."""
    gen = ca.CodeGenerator(f"{STEP_NAME}.c", {"with_header": with_header, "casadi_real": "double"})
    gen.add(step_function(mpc))
    return gen


def qp_link(qp: str) -> list[str]:
    """The compiler arguments the generated QP calls need: none for qrqp (CasADi writes its code), DAQP's headers
    and static library as the CasADi wheel bundles them for daqp."""
    if qp == "qrqp":
        return []
    root = Path(ca.__file__).parent
    lib = root / "libdaqpstat.a"
    if not lib.exists():
        raise RuntimeError(f"DAQP's static library {lib} is not in this CasADi installation: export with qp qrqp")
    return [f"-I{root / 'include'}", str(lib)]


def export_nmpc(mpc, out_dir, *, cc: str = "cc", flags=("-O2",)) -> dict:
    """Generate nmpc_step.c / .h in out_dir, compile it to a shared library and return {"c", "h", "so"}
    (paths). Raises RuntimeError when the compiler fails."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    step_code(mpc, with_header=True).generate(str(out) + "/")
    c, hdr, so = out / f"{STEP_NAME}.c", out / f"{STEP_NAME}.h", out / f"{STEP_NAME}.so"
    r = subprocess.run([cc, *flags, "-shared", "-fPIC", str(c), *qp_link(mpc.opts.qp), "-o", str(so), "-lm"],
                       capture_output=True, text=True, check=False)
    if r.returncode != 0:
        raise RuntimeError(f"compiling {c} failed: {r.stderr.strip().splitlines()[-1] if r.stderr else r.returncode}")
    return {"c": c, "h": hdr, "so": so}


def load_step(so) -> ca.Function:
    """The compiled nmpc_step (CasADi's external: the generated C, called through its standard interface)."""
    return ca.external(STEP_NAME, str(so))


def check_export(mpc, step: ca.Function, cases) -> float:
    """The largest |u_C - u_in-process| [rad] over cases [(w0, p, lam_x0, lam_g0)]: the compiled step against
    the in-process solver given the same warm start and parameters."""
    ref = step_function(mpc)
    worst = 0.0
    for args in cases:
        a = [np.asarray(v, float) for v in args]
        u_c = np.array(step(*a)[3]).ravel()
        u_p = np.array(ref(*a)[3]).ravel()
        worst = max(worst, float(np.max(np.abs(u_c - u_p))))
    return worst


def sample_cases(mpc, z0s, u_prev, r_depths) -> list:
    """Check cases of a sample sequence: from a cold start at each z0 (6,) of z0s, then the warm-started step
    after it (the previous solution shifted), as the loop calls it."""
    cases = []
    for z0 in z0s:
        mpc.reset()
        p = mpc.parameters(z0, u_prev, r_depths)
        cold = (mpc.initial_guess(np.asarray(z0, float), np.asarray(u_prev, float)), p, np.zeros(mpc.nw),
                np.zeros(mpc.ng))
        cases.append(cold)
        mpc.step(z0, u_prev, r_depths)
        cases.append((mpc.shifted(mpc.w_guess), p, mpc.shifted(mpc.lam_x), mpc._shift_lam_g(mpc.lam_g)))
    return cases


def export_report(ls, hw, out_dir, *, verify: bool = True) -> dict:
    """Export the NMPC of setup `ls` at hw's rate into out_dir (nmpc_step.c, .h, .so) and, with verify, check it
    against the in-process solver on a cold and a warm sample at two states near the design point with a 2 m
    reference step: {"files", "controller", "rate_hz", "horizon", "qp", "max_abs_diff_rad", "passed", ...}."""
    from tuvgen.hardware.nmpc_loop import nmpc_for, nmpc_options
    mpc = nmpc_for(ls, nmpc_options(ls.controller.law.opts, hw))
    paths = export_nmpc(mpc, out_dir)
    out = {"files": [str(paths[k]) for k in ("c", "h", "so")], "controller": ls.controller.name,
           "label": ls.controller.label, "rate_hz": float(hw.rate), "horizon": mpc.opts.text(), "qp": mpc.opts.qp,
           "nw": mpc.nw, "ng": mpc.ng, "np": mpc.np, "max_abs_diff_rad": None, "limit_rad": CHECK_TOL, "passed": None}
    if verify:
        z = np.concatenate([ls.x_star, [0.0, 0.0]])
        cases = sample_cases(mpc, [z + np.r_[0.01, 0.01, 0, 0.01, 0, 0], z + np.r_[-0.02, 0.03, 0.01, 0, 0.5, 0]],
                             ls.u_star, np.full(mpc.opts.N + 1, ls.depth - 2.0))
        worst = check_export(mpc, load_step(paths["so"]), cases)
        out.update(max_abs_diff_rad=worst, passed=bool(worst < CHECK_TOL), samples=len(cases))
    return out


__all__ = [
    "CHECK_TOL",
    "STEP_NAME",
    "check_export",
    "export_nmpc",
    "export_report",
    "load_step",
    "sample_cases",
    "step_code",
    "step_function",
]
