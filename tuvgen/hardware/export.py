"""The sampled controller as deployable C: one .c and one .h, C99, nothing beyond <math.h>.

export_controller(ls, hw, out) writes tuv_ctrl.h and tuv_ctrl.c from the very CasADi expressions the
sampled-data simulation runs (tuvgen.hardware.discrete.controller_step), with the design data (gains,
equilibrium, eps, limits, the discretisation's matrices) substituted as numbers: CasADi folds them into
the expression graph, its CodeGenerator writes the step, and the file is reduced to that step plus the
helpers it calls (all static; the sparsity tables, the memory and work-size entry points of CasADi's
calling convention are dropped), wrapped in the API

    #define TUV_CTRL_NSTATE  /* observer + integrator state size */
    typedef struct { double s[TUV_CTRL_NSTATE]; } tuv_ctrl_state;
    void tuv_ctrl_init(tuv_ctrl_state *st);
    void tuv_ctrl_step(tuv_ctrl_state *st, const double y[2], const double r[2], double u[2]);

with CasADi's work arrays as local arrays on the stack (sized by the function's work sizes): no
allocation, no state outside the caller's struct, no globals but constants.

verify(...) compiles the files with the system compiler under -std=c99 -Wall -Wextra -Werror -pedantic,
checks that only the two API functions are exported, runs the compiled step in the loop against the
simulated plant (the sampled simulation's own sensor and plant functions, called sample by sample) and
compares it with the in-process sampled-data simulation, and times one step in C over many calls.
"""
from __future__ import annotations

import ctypes
import math
import os
import re
import shutil
import subprocess
import tempfile
import time
from pathlib import Path

import casadi as ca
import numpy as np

from tuvgen.errors import ParameterError
from tuvgen.hardware.discrete import check_output_feedback, check_rate, controller_step, discrete_data, resolve
from tuvgen.hardware.spec import Hardware
from tuvgen.loop.vectors import CONTROLLER_DATA

STRICT_FLAGS = ["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic"]
BASENAME = "tuv_ctrl"
MAX_REL_DIFF = 1e-12  # the exported step against the simulated controller [-]


def _compiler() -> str:
    cc = os.environ.get("CC", "cc")
    path = shutil.which(cc)
    if path is None:
        raise ParameterError(f"no C compiler found (looked for {cc!r}; install gcc or set CC)")
    return path


def check_out_dir(out, force: bool = False) -> Path:
    """The export's folder (tuvgen.datafile.check_output_dir); an existing, non-empty one is refused unless force."""
    from tuvgen.datafile import check_output_dir
    p = check_output_dir(out, "out")
    if p.is_dir() and any(p.iterdir()) and not force:
        raise ParameterError(f"out {p} exists and is not empty; choose another folder or add force "
                             f"(which overwrites {BASENAME}.c and {BASENAME}.h there)", field=("out", "force"))
    return p


def numeric_step(ls, hw: Hardware) -> ca.Function:
    """F(xc, y, r) -> (xc_next, u): the controller's step with the design of setup `ls` at the rate of `hw`
    baked in (the same expressions as the simulation's, the data substituted as constants)."""
    ctrl = check_output_feedback(ls.controller)
    hw = resolve(hw, ctrl)
    step = controller_step(ctrl, hw.discretisation)
    xc = ca.SX.sym("xc", step.size1_in(0))
    y, r = ca.SX.sym("y", 2), ca.SX.sym("r", 2)
    d = discrete_data(ls, hw.rate, hw.discretisation)
    xn, u, _ = step(xc, y, r, ca.DM(ls.c), ca.DM(ls.design_params.vector()), ca.DM(d))
    return ca.Function(f"{BASENAME}_f", [xc, y, r], [ca.cse(xn), u], ["xc", "y", "r"], ["xc_next", "u"])


def _reduce(text: str, fname: str) -> str:
    """CasADi's generated C for the one function fname, reduced to the static step casadi_f0 and the
    static helpers it calls (everything after casadi_f0 is CasADi's calling convention: dropped)."""
    end = text.find(f"\nint {fname}(")
    if end < 0:
        raise RuntimeError(f"unexpected CasADi code: no entry point {fname}")
    body = text[:end]
    # the configuration functions and the sparsity tables are for CasADi's runtime, which we do not ship
    body = re.sub(r"/\* Configuration this file was compiled with \*/.*?(?=\nstatic const casadi_int|\n/\*)",
                  "", body, flags=re.DOTALL)
    body = re.sub(r"^static const casadi_int casadi_s\d+\[\d+\] = \{[^}]*\};\n", "", body, flags=re.MULTILINE)
    body = re.sub(r"^(casadi_real|casadi_int|void|int) (casadi_\w+\()", r"static \1 \2", body, flags=re.MULTILINE)
    # every internal symbol is static now: CasADi's symbol-prefix machinery has nothing left to rename
    body = re.sub(r"/\* How to prefix internal symbols \*/\n#ifdef CASADI_CODEGEN_PREFIX.*?#endif\n", "", body,
                  flags=re.DOTALL)
    body = re.sub(r"/\* Add prefix to internal symbols \*/\n(#define casadi_\w+ CASADI_PREFIX\(\w+\)\n)*", "", body)
    # the step ignores CasADi's memory index and, when it needs none, the integer work array
    body = re.sub(r"(static int casadi_f0\([^)]*\) \{\n)", r"\1  (void)iw; (void)w; (void)mem;\n", body)
    if "static int casadi_f0(" not in body or "CASADI_PREFIX" in body or "_casadi_version" in body:
        raise RuntimeError("unexpected CasADi code: could not isolate the step")
    return body.strip() + "\n"


def _fmt(v) -> str:
    return np.array2string(np.asarray(v, float), precision=10, max_line_width=100, separator=", ").replace("\n", "\n *   ")


def provenance(ls, hw: Hardware) -> list[str]:
    """The header comment's lines: what the code is, where its design comes from, every baked-in number."""
    from tuvgen import __version__
    p = ls.design_params
    D = ls.data
    law = ls.controller.law
    lines = [
        (f"{ls.controller.label} ({ls.controller.name}), sampled at {hw.rate:g} Hz (h = {hw.h * 1e3:g} ms), observer "
         f"discretisation {hw.discretisation.text}."),
        f"Generated by tuvgen {__version__} (python -m tuvgen.export) from the CasADi expressions of the sampled-data",
        "simulation (tuvgen.hardware.discrete.controller_step), the design below substituted as constants.",
        "",
        (f"case {p.case}" if p.case else f"parameter file {p.label}")
        + f", parameters digest {p.digest()} (tuvgen Params.digest)",
        f"design: the nominal n = 1 model at depth {ls.depth:.6g} m (its central equilibrium point), design digest "
        f"{ls.design_digest} (tuvgen Design.digest)",
        f"  x* = {_fmt(D['x_star'])} [rad, rad, rad/s, rad/s]",
        f"  u* = {_fmt(D['u_star'])} [rad] ({', '.join(f'{math.degrees(v):.4f}' for v in D['u_star'])} deg)",
        f"  y* = {_fmt(D['y_star'])} [m, rad]",
        f"  wing limit +-{float(D['u_limit']):.10g} rad ({math.degrees(float(D['u_limit'])):g} deg) on u* + v",
    ]
    own = law.provenance(D)  # a law beyond the dissertation's names its own numbers
    if own:
        lines += own
    elif law.integral:
        lines.append(f"  K_I (2 x 6) = {_fmt(D['K_I'])}")
        lines.append("  (v = -K_I (x_hat - x*, w_e); w_e += h (r - y) once per sample)")
    else:
        lines.append(f"  K (2 x 4) = {_fmt(D['K'])}")
    w = ls.design.weights if ls.design else {}
    if ls.controller.observer.fine_start:
        lines.append(f"  high-gain observer: eps = {w.get('eps')!r}, alpha1 = {w.get('a1')!r}, alpha2 = {w.get('a2')!r}, "
                     f"Gamma (4 x 2) = {_fmt(D['Gamma'])}")
    else:
        lines.append(f"  Kalman gain L (4 x 2) = {_fmt(D['L'])}")
    lines += [
        "",
        "state s: observer (z_hat = (y, y_dot) for the high-gain observer, w_hat = x_hat - x* for the Kalman",
        "filter), then the LQI integrator w_e (2) when the law has one; tuv_ctrl_init puts the observer at the",
        "CEP and the integrator at 0.",
        "tuv_ctrl_step: u = sat(u* + v(s)) from the state alone (write it to the wings at once and hold it until",
        "the next call), then the state advances one sample with the measurement y and the reference r.",
        "y: measured depth [m], attitude [rad]; r: reference depth [m], attitude [rad]; u: wing commands [rad]",
        "(main, tail). u must not alias y or r.",
    ]
    return lines


def export_controller(ls, hw: Hardware, out, *, force: bool = False, check: bool = True) -> dict:
    """Write tuv_ctrl.h and tuv_ctrl.c for the controller of setup `ls` at the rate and discretisation of
    `hw` into the folder `out`. Returns {"files": [...], "nstate", "sz_w", "sz_iw"}. check: refuse a rate
    at which the sampled loop is unstable."""
    out = check_out_dir(out, force)
    if check:
        check_rate(ls, hw)
    hw = resolve(hw, ls.controller)
    F = numeric_step(ls, hw)
    fname = F.name()
    cg = ca.CodeGenerator(f"{fname}.c", {"with_header": False, "with_export": False, "with_mem": False,
                                          "casadi_int": "int", "casadi_real": "double"})
    cg.add(F)
    core = _reduce(cg.dump(), fname)
    nstate = F.size1_in(0)
    xc0 = ls.controller.initial(ls.data)
    comment = "/*\n" + "\n".join((" * " + c_comment_text(s)).rstrip() for s in provenance(ls, hw)) + "\n */\n"
    guard = f"{BASENAME.upper()}_H"
    header = (comment + f"#ifndef {guard}\n#define {guard}\n\n#ifdef __cplusplus\nextern \"C\" {{\n#endif\n\n"
              f"#define TUV_CTRL_NSTATE {nstate}  /* observer + integrator state size */\n\n"
              "typedef struct { double s[TUV_CTRL_NSTATE]; } tuv_ctrl_state;\n\n"
              "/* observer at the CEP, integrator at 0 */\n"
              "void tuv_ctrl_init(tuv_ctrl_state *st);\n\n"
              "/* y: measured depth [m], attitude [rad]; r: reference depth [m], attitude [rad];\n"
              "   u: wing commands [rad] (main, tail), saturated; advances the state by one sample */\n"
              "void tuv_ctrl_step(tuv_ctrl_state *st, const double y[2], const double r[2], double u[2]);\n\n"
              f"#ifdef __cplusplus\n}}\n#endif\n\n#endif /* {guard} */\n")
    sz_arg, sz_res, sz_iw, sz_w = F.sz_arg(), F.sz_res(), F.sz_iw(), F.sz_w()
    init = ", ".join(repr(float(v)) for v in xc0)
    api = f"""
/* The API (tuv_ctrl.h). CasADi's work arrays live on the stack, sized by the step's work sizes. */
void tuv_ctrl_init(tuv_ctrl_state *st) {{
  static const double s0[TUV_CTRL_NSTATE] = {{{init}}};
  int i;
  for (i = 0; i < TUV_CTRL_NSTATE; ++i) st->s[i] = s0[i];
}}

void tuv_ctrl_step(tuv_ctrl_state *st, const double y[2], const double r[2], double u[2]) {{
  const casadi_real *arg[{max(sz_arg, 3)}];
  casadi_real *res[{max(sz_res, 2)}];
  casadi_int iw[{max(sz_iw, 1)}];
  casadi_real w[{max(sz_w, 1)}];
  casadi_real next[TUV_CTRL_NSTATE];
  int i;
  arg[0] = st->s;
  arg[1] = y;
  arg[2] = r;
  res[0] = next;  /* the new state goes to a copy: the step reads st->s to the end */
  res[1] = u;
  casadi_f0(arg, res, iw, w, 0);
  for (i = 0; i < TUV_CTRL_NSTATE; ++i) st->s[i] = next[i];
}}
"""
    source = comment + f'#include "{BASENAME}.h"\n' + core + api
    out.mkdir(exist_ok=True)
    files = [out / f"{BASENAME}.h", out / f"{BASENAME}.c"]
    files[0].write_text(header)
    files[1].write_text(source)
    return {"files": [str(f) for f in files], "nstate": nstate, "sz_w": sz_w, "sz_iw": sz_iw}


def c_comment_text(text: str) -> str:
    """text made safe inside a C block comment on one line: a name a user chose (a parameter file's, which may
    hold a newline, '*/' or '#include ...') cannot end the comment or start a line of its own; other characters
    beyond printable ASCII are written as \\xNN."""
    out = "".join(c if 32 <= ord(c) < 127 else f"\\x{ord(c):02x}" if ord(c) < 256 else f"\\u{ord(c):04x}"
                  for c in str(text))
    return out.replace("*/", "*\\/").replace("/*", "/\\*")


def _strip_comments(text: str) -> str:
    """C source without its comments (the include check reads code, not the provenance comment)."""
    return re.sub(r"/\*.*?\*/|//[^\n]*", " ", text, flags=re.S)


# ---------------------------------------------------------------------------------- verification
def strict_compile(c_file, work: Path) -> Path:
    """Compile c_file with the system compiler under STRICT_FLAGS to an object in `work` (a RuntimeError
    with the compiler's first lines if it warns); check that it includes no header beyond <math.h> and
    its own, and that it defines no external symbol beyond the API (with nm, where there is one)."""
    c_file = Path(c_file).absolute()  # absolute: a path can never be taken as one of cc's options
    work = Path(work).absolute()
    text = _strip_comments(c_file.read_text())
    includes = re.findall(r"^\s*#\s*include\s*[<\"]([^>\"]+)[>\"]", text, flags=re.MULTILINE)
    extra = [i for i in includes if i not in ("math.h", f"{BASENAME}.h")]
    if extra:
        raise RuntimeError(f"{c_file.name} includes {extra}: only <math.h> is allowed")
    obj = work / f"{BASENAME}.o"
    r = subprocess.run([_compiler(), *STRICT_FLAGS, "-O2", "-c", str(c_file), "-o", str(obj)],
                       capture_output=True, text=True, check=False)
    if r.returncode != 0:
        raise RuntimeError(f"{c_file.name} does not compile under {' '.join(STRICT_FLAGS)}: "
                           + " | ".join(r.stderr.strip().splitlines()[:3]))
    nm = shutil.which("nm")
    if nm:
        syms = subprocess.run([nm, "-g", "--defined-only", str(obj)], capture_output=True, text=True, check=False).stdout.split()
        defined = {s for s in syms[2::3]}
        if defined - {"tuv_ctrl_init", "tuv_ctrl_step"}:
            raise RuntimeError(f"{c_file.name} exports {sorted(defined)}; only tuv_ctrl_init and tuv_ctrl_step may be")
        data = subprocess.run([nm, str(obj)], capture_output=True, text=True, check=False).stdout
        if re.search(r"^\S*\s+[BbDdCc]\s", data, flags=re.MULTILINE):
            raise RuntimeError(f"{c_file.name} has writable (non-constant) data")
    return obj


_BENCH = r"""
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <time.h>
#include "tuv_ctrl.h"
int main(void) {
  tuv_ctrl_state st;
  double y[2], r[2], u[2], acc = 0.0, t0, t1;
  struct timespec a, b;
  long i, n = NCALLS;
  tuv_ctrl_init(&st);
  r[0] = Y0; r[1] = 0.0;
  clock_gettime(CLOCK_MONOTONIC, &a);
  for (i = 0; i < n; ++i) {
    /* a measurement that moves (a slow sine near the design point), so nothing is hoisted */
    y[0] = Y0 + 0.1 * (double)((i % 1000) - 500) / 500.0;
    y[1] = 0.01 * (double)((i % 700) - 350) / 350.0;
    tuv_ctrl_step(&st, y, r, u);
    acc += u[0] + u[1];
    if ((i & 8191) == 0) tuv_ctrl_init(&st);  /* stay near the design point */
  }
  clock_gettime(CLOCK_MONOTONIC, &b);
  t0 = (double)a.tv_sec * 1e9 + (double)a.tv_nsec;
  t1 = (double)b.tv_sec * 1e9 + (double)b.tv_nsec;
  printf("%.3f %.17g\n", (t1 - t0) / (double)n, acc);
  return 0;
}
"""


def time_step(out_dir, work: Path, y0: float, calls: int = 2_000_000, repeats: int = 3) -> float:
    """The cost of one tuv_ctrl_step [ns]: the best of `repeats` timings of `calls` calls in C (-O2)."""
    out_dir, work = Path(out_dir).absolute(), Path(work).absolute()
    src = work / "bench.c"
    src.write_text(_BENCH.replace("NCALLS", str(int(calls))).replace("Y0", repr(float(y0))))
    exe = work / "bench"
    r = subprocess.run([_compiler(), "-O2", f"-I{out_dir}", str(src), str(out_dir / f"{BASENAME}.c"), "-o", str(exe),
                        "-lm"], capture_output=True, text=True, check=False)
    if r.returncode != 0:
        raise RuntimeError("the timing harness does not compile: " + " | ".join(r.stderr.strip().splitlines()[:3]))
    best = math.inf
    for _ in range(repeats):
        p = subprocess.run([str(exe)], capture_output=True, text=True, timeout=120, check=False)
        best = min(best, float(p.stdout.split()[0]))
    return best


class CController:
    """The exported controller, compiled to a shared library and called through ctypes."""

    def __init__(self, out_dir, work: Path):
        out_dir, work = Path(out_dir).absolute(), Path(work).absolute()
        lib = work / f"lib{BASENAME}.so"
        r = subprocess.run([_compiler(), "-std=c99", "-O2", "-fPIC", "-shared", str(out_dir / f"{BASENAME}.c"),
                            "-o", str(lib), "-lm"], capture_output=True, text=True, check=False)
        if r.returncode != 0:
            raise RuntimeError("the exported code does not build as a library: " + r.stderr.strip()[:200])
        self._dll = ctypes.CDLL(str(lib))
        text = (out_dir / f"{BASENAME}.h").read_text()
        self.nstate = int(re.search(r"#define TUV_CTRL_NSTATE (\d+)", text).group(1))
        self.state = (ctypes.c_double * self.nstate)()
        self._y, self._r, self._u = (ctypes.c_double * 2)(), (ctypes.c_double * 2)(), (ctypes.c_double * 2)()
        self._dll.tuv_ctrl_init.argtypes = [ctypes.c_void_p]
        self._dll.tuv_ctrl_step.argtypes = [ctypes.c_void_p] * 4
        self._dll.tuv_ctrl_init(ctypes.addressof(self.state))

    def step(self, y, r) -> tuple[np.ndarray, np.ndarray]:
        """(u (2,) [rad], the state after the step (nstate,)) for the measurement y and the reference r."""
        self._y[0], self._y[1] = float(y[0]), float(y[1])
        self._r[0], self._r[1] = float(r[0]), float(r[1])
        self._dll.tuv_ctrl_step(ctypes.addressof(self.state), ctypes.addressof(self._y), ctypes.addressof(self._r),
                                ctypes.addressof(self._u))
        return np.array(self._u[:]), np.array(self.state[:])


def _rel_diff(a: np.ndarray, b: np.ndarray) -> float:
    """max over components of max_k |a - b| / max_k |b| (a component that stays 0: absolute) [-]."""
    a, b = np.atleast_2d(a), np.atleast_2d(b)
    scale = np.max(np.abs(b), axis=0)
    scale[scale == 0] = 1.0
    return float(np.max(np.max(np.abs(a - b), axis=0) / scale))


def run_in_loop(ctrl: CController, ssim, ls, hw: Hardware, w0, T: float, seed: int | None = None) -> dict:
    """The exported step in the loop with the simulated plant, sample by sample, against the in-process
    sampled-data simulation of the same run: {"max_rel_diff" (u, controller state, plant state), "u_rel_diff",
    "xc_rel_diff", "x_rel_diff", "samples", "T"}."""
    from tuvgen.hardware.sampled import SIGNAL_ROWS, hardware_vector, initial_loop_state, run_sampled
    from tuvgen.hardware.sensors import NoiseStream
    hw = resolve(hw, ls.controller)
    if seed is not None:
        hw = hw.replace(seed=int(seed))
    res = run_sampled(ssim, ls, hw, w0, T, on_slack="continue", check=False)
    K = res.t.size - 1  # steps taken in the simulation's record
    pp, e = ls.plant_params.vector(), ls.e
    c = ls.c
    hwv = hardware_vector(hw, float(CONTROLLER_DATA.get(c, "u_limit")))
    h = float(discrete_data(ls, hw.rate, hw.discretisation)[0])
    r = CONTROLLER_DATA.get(c, "r")
    if float(CONTROLLER_DATA.get(c, "r_slope")) != 0.0:
        raise ParameterError("the loop check runs a constant reference")
    stream = NoiseStream(hw.sigma, hw.seed)
    noise = stream.take(K)
    s = initial_loop_state(ssim, ls, hw, w0)
    A = ssim.acc
    acc0 = A.pack(s=s, t=0.0, peak_attitude=0.0, min_vx=np.inf, min_tension=np.inf, max_tension=-np.inf,
                  max_tow_tension=-np.inf)
    ext = acc0[A.slice("t").start:]
    U, XC, X = np.empty((K, 2)), np.empty((K, ssim.nc)), np.empty((K, ssim.nx))
    for k in range(K):
        t = ext[0]
        y_used, buf_next, _ = (np.array(v).ravel() for v in ssim.sensor_call(s, t, noise[:, k], pp, e, hwv))
        u, xc = ctrl.step(y_used, r)
        pacc = np.array(ssim.plant_call(np.concatenate([s[ssim.plant_slice], ext]), u, pp, e, hwv, h, np.zeros(SIGNAL_ROWS),
                                        t)[0]).ravel()  # still water: the export's check is the design's
        n_pl = ssim.nx + ssim.nsv
        ext = pacc[n_pl:]
        s = np.concatenate([pacc[:n_pl], xc, buf_next])
        U[k], XC[k], X[k] = u, xc, pacc[:ssim.nx]
    du = _rel_diff(U, res.u_cmd[:K])
    dxc = _rel_diff(XC, res.xc[1:K + 1])
    dx = _rel_diff(X, res.x[1:K + 1])
    return {"max_rel_diff": max(du, dxc, dx), "u_rel_diff": du, "xc_rel_diff": dxc, "x_rel_diff": dx,
            "samples": K, "T": float(res.t[K]), "status": res.status.value}


def verify(ls, hw: Hardware, out_dir, *, w0=(0.0, 0.0, 0.0, 0.0), T: float = 60.0, seed: int | None = None,
           calls: int = 2_000_000) -> dict:
    """Compile the export in out_dir strictly, run it in the loop (run_in_loop) and time it (time_step):
    {"strict_compile": flags, "max_rel_diff", ..., "step_ns", "nstate", "files"}."""
    from tuvgen.hardware.sampled import simulator_for
    hw = resolve(hw, ls.controller)
    out_dir = Path(out_dir)
    with tempfile.TemporaryDirectory(prefix="tuv_ctrl_verify_") as tmp:
        work = Path(tmp)
        strict_compile(out_dir / f"{BASENAME}.c", work)
        ctrl = CController(out_dir, work)
        ssim = simulator_for(ls, hw)
        t0 = time.perf_counter()
        loop = run_in_loop(ctrl, ssim, ls, hw, np.asarray(w0, float), T, seed)
        loop["loop_seconds"] = time.perf_counter() - t0
        ns = time_step(out_dir, work, float(ls.data["y_star"][0]), calls)
    return {"strict_compile": " ".join(STRICT_FLAGS), **loop, "step_ns": ns, "nstate": ctrl.nstate,
            "files": [str(out_dir / f"{BASENAME}.h"), str(out_dir / f"{BASENAME}.c")],
            "passed": loop["max_rel_diff"] <= MAX_REL_DIFF}


__all__ = [
    "MAX_REL_DIFF",
    "STRICT_FLAGS",
    "CController",
    "check_out_dir",
    "export_controller",
    "numeric_step",
    "provenance",
    "run_in_loop",
    "strict_compile",
    "time_step",
    "verify",
]
