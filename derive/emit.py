"""Build the named CasADi functions of the order-n model and write them into generated/.

Usage (through the Makefile):  python -m derive.emit --n 5 [--aoa atan] [--cable crossflow,distributed]
                               [--added-mass local] [--wing stall] [--water moving] [--out generated]

For each n it writes generated/n{n}/ (another model option: generated/n{n}_{words}/, tuvgen/model/options.py):
  tuv_n{n}.c          C source of the model functions (ode, eom, output, lie, T, energy, flow, tension[, Tinv])
  tuv_n{n}_jac.c      C source of their Jacobians (kept apart: they dominate compile time)
  tuv_n{n}_statics.c  C source of the static balance and its Jacobian (statics, statics_jac): equilibria and
                      the cable study without the dynamics' large Jacobians
  casadi/<name>.casadi serialized CasADi functions (the virtual-machine fallback)
  manifest.json       model hash, versions, cable option, functions with their inputs/outputs, file hashes

Every function takes its arguments in the one order (x, u, p) (or (x, p), (z, p)), named.
State ordering: x = (x_1..x_n, x_{n+1}, xd_1..xd_n, xd_{n+1}) [rad, rad/s];
u = (u1 main wing, u2 tail wing) [rad]; p as in tuvgen/data/parameters.toml.
"""
from __future__ import annotations

import argparse
import hashlib
import json
import os
import sys
import time
from pathlib import Path

import casadi as ca
import sympy as sp

from derive.lagrange import ANGLE_OF_ATTACK_OPTIONS, derive
from derive.to_casadi import SympyToCasadi
from tuvgen.model import GENERATOR_VERSION
from tuvgen.model import model_hash as _runtime_model_hash
from tuvgen.model.loader import DEFAULT_CABLE, cable_dirname, derive_command, parse_cable
from tuvgen.model.options import combine, option_choices, split

ROOT = Path(__file__).resolve().parent.parent
# Inputs of the model definition: a change in any of them makes generated code stale.
MODEL_SOURCES = ["derive/lagrange.py", "derive/to_casadi.py", "derive/emit.py", "tuvgen/data/parameters.toml"]


def param_names() -> list[str]:
    """Names of p in order: read from parameters.toml by tuvgen's parameter module (the one reader)."""
    from tuvgen.model import NAMES

    return list(NAMES)


# the C files of an order and the functions in each (a group can be emitted alone: the runtime derives
# the statics of an order on demand for the cable study)
GROUPS = ("model", "jacobians", "statics")


def _option(aoa: str | None, cable: str) -> tuple[str, str]:
    """(the angle of attack, the canonical model option string) of an aoa given apart and an option string."""
    option = combine(cable, aoa=aoa)
    return split(option)[1]["aoa"], option


def model_hash(aoa: str, cable: str = DEFAULT_CABLE) -> str:
    """sha256 over the model-definition sources and the derive options (tuvgen.model checks it)."""
    return _runtime_model_hash(ROOT, MODEL_SOURCES, aoa, GENERATOR_VERSION, cable)


def ldl_solve(E: ca.SX, rhs: ca.SX) -> ca.SX:
    """Solve E X = rhs for symmetric positive definite E by a symbolic LDL^T factorisation.

    Cheaper than casadi.solve (QR) from n = 3 on, and one factorisation serves every column
    of rhs (qdd from the drift and from the hydrodynamics share it).
    """
    N = E.shape[0]
    Lm = [[None] * N for _ in range(N)]
    D = [None] * N
    for j in range(N):
        d = E[j, j]
        for k in range(j):
            d = d - Lm[j][k] * Lm[j][k] * D[k]
        D[j] = d
        for i in range(j + 1, N):
            s = E[i, j]
            for k in range(j):
                s = s - Lm[i][k] * Lm[j][k] * D[k]
            Lm[i][j] = s / d
    cols = []
    for c in range(rhs.shape[1]):
        yv = [None] * N
        for i in range(N):
            s = rhs[i, c]
            for k in range(i):
                s = s - Lm[i][k] * yv[k]
            yv[i] = s
        zv = [yv[i] / D[i] for i in range(N)]
        xv = [None] * N
        for i in reversed(range(N)):
            s = zv[i]
            for k in range(i + 1, N):
                s = s - Lm[k][i] * xv[k]
            xv[i] = s
        cols.append(ca.vertcat(*xv))
    return ca.horzcat(*cols)


def build_functions(n: int, aoa: str | None = None, cable: str = DEFAULT_CABLE,
                    groups: tuple = GROUPS) -> tuple[dict[str, list[ca.Function]], dict]:
    """Derive the model and return ({group: its functions}, timing info) for the groups asked."""
    aoa, cable = _option(aoa, cable)
    names = param_names()
    t0 = time.perf_counter()
    m = derive(n, names, aoa=aoa, cable=cable)
    t_derive = time.perf_counter() - t0
    N = n + 1
    x = ca.SX.sym("x", 2 * N)
    u = ca.SX.sym("u", 2)
    p = ca.SX.sym("p", len(names))
    z = ca.SX.sym("z", 4)
    symmap = {}
    for i in range(N):
        symmap[m.q[i]] = x[i]
        symmap[m.qd[i]] = x[N + i]
    symmap[m.u[0]], symmap[m.u[1]] = u[0], u[1]
    for i, s in enumerate(m.p):
        symmap[s] = p[i]
    # water=moving: the water's motion w at the force points (4 per point), zero in the standard functions
    w = ca.SX.sym("w", 4 * len(m.water))
    wsyms = [s_ for point in m.water.values() for s_ in point]
    symmap.update({s_: ca.SX(0) for s_ in wsyms})
    conv = SympyToCasadi(symmap)
    pre = f"tuv_n{n}"
    out: dict[str, list[ca.Function]] = {g: [] for g in groups}

    def F_(name, ins, outs, in_names, out_names, group):
        if group in out:
            out[group].append(ca.Function(f"{pre}_{name}", ins, outs, in_names, out_names))

    t1 = time.perf_counter()
    if "statics" in groups:
        # the static balance at the angles of x (rates and accelerations zero; v0dot and the sea as in p):
        # r = tau_bg + tau_h - F = E qdd vanishes at an equilibrium; the constraint forces there
        zero = ca.SX(0)
        conv_s = SympyToCasadi({**symmap, **{s_: zero for s_ in m.qd}, **{s_: zero for s_ in m.qdd}})
        r_s = conv_s.matrix(m.tau_bg) - conv_s.matrix(m.F) + conv_s.matrix(m.tau_h)
        E_s = conv_s.matrix(m.E)
        y_s = conv_s.matrix(m.y)
        T_s, Ftow_s, Fveh_s = (conv_s.matrix(m.tension), conv_s.matrix(m.F_tow), conv_s.matrix(m.F_vehicle))
        F_("statics", [x, u, p], [r_s, E_s, y_s, T_s, Ftow_s, Fveh_s], ["x", "u", "p"],
           ["r", "E", "y", "T", "F_tow", "F_vehicle"], "statics")
        F_("statics_jac", [x, u, p], [ca.jacobian(r_s, x), ca.jacobian(r_s, u), ca.jacobian(y_s, x)],
           ["x", "u", "p"], ["dr_dx", "dr_du", "dy_dx"], "statics")
    if "model" not in groups and "jacobians" not in groups:
        return out, {"derive_s": t_derive, "convert_s": time.perf_counter() - t1}
    E = conv.matrix(m.E)
    F = conv.matrix(m.F)
    tau_bg = conv.matrix(m.tau_bg)
    tau_h = conv.matrix(m.tau_h)
    qd = x[N:]
    sol = ldl_solve(E, ca.horzcat(tau_bg - F, tau_h))
    qdd_f, qdd_g = sol[:, 0], sol[:, 1]
    qdd = qdd_f + qdd_g
    xdot = ca.vertcat(qd, qdd)
    # outputs and their Lie derivatives (y depends on q and the heave z0(t) only: L_g y = 0, relative degree 2;
    # y is linear in z0, so z0dot and z0ddot enter ydot and its derivative as known signals)
    qs = sp.Matrix(m.q)
    P = dict(zip(names, m.p))
    Jy_sym = m.y.jacobian(qs)
    y_z0 = m.y.diff(P["z0"])  # constant
    ydot_sym = Jy_sym * sp.Matrix(m.qd) + y_z0 * P["z0dot"]
    y = conv.matrix(m.y)
    Jy = conv.matrix(Jy_sym)
    ydot = conv.matrix(ydot_sym)
    dydot_dq = conv.matrix(ydot_sym.jacobian(qs))  # = d/dq (J_y qd), SymPy-exact
    H = ca.mtimes(dydot_dq, qd) + ca.mtimes(Jy, qdd_f) + conv.matrix(y_z0 * P["z0ddot"])  # L_f^2 y
    G = ca.mtimes(Jy, qdd_g)  # L_g L_f y (not affine in u: u enters tau_h nonlinearly)
    phi = H + G
    Tz = ca.vertcat(y, ydot)
    kin = conv(m.kinetic)
    pot = conv(m.potential)
    vx = ca.vertcat(*[conv(e) for e in m.vx])
    # constraint forces (derive/lagrange.py, _constraint_forces) at the model's accelerations
    conv.bind({m.qdd[i]: qdd[i] for i in range(N)})
    tension = conv.matrix(m.tension)
    F_tow = conv.matrix(m.F_tow)
    F_vehicle = conv.matrix(m.F_vehicle)
    t_convert = time.perf_counter() - t1
    fun, jac = "model", "jacobians"

    F_("ode", [x, u, p], [xdot], ["x", "u", "p"], ["xdot"], fun)
    F_("eom", [x, u, p], [E, F, tau_bg, tau_h], ["x", "u", "p"], ["E", "F", "tau_bg", "tau_h"], fun)
    F_("output", [x, p], [y], ["x", "p"], ["y"], fun)
    F_("lie", [x, u, p], [H, G, phi], ["x", "u", "p"], ["H", "G", "phi"], fun)
    F_("T", [x, p], [Tz], ["x", "p"], ["z"], fun)
    F_("energy", [x, p], [kin, pot], ["x", "p"], ["kinetic", "potential"], fun)
    F_("flow", [x, p], [vx], ["x", "p"], ["vx"], fun)
    F_("tension", [x, u, p], [tension, F_tow, F_vehicle], ["x", "u", "p"], ["T", "F_tow", "F_vehicle"], fun)
    F_("ode_jac", [x, u, p], [ca.jacobian(xdot, x), ca.jacobian(xdot, u)],
       ["x", "u", "p"], ["df_dx", "df_du"], jac)
    F_("output_jac", [x, p], [ca.jacobian(y, x)], ["x", "p"], ["dy_dx"], jac)
    F_("lie_jac", [x, u, p], [ca.jacobian(phi, x), ca.jacobian(phi, u)],
       ["x", "u", "p"], ["dphi_dx", "dphi_du"], jac)
    F_("T_jac", [x, p], [ca.jacobian(Tz, x)], ["x", "p"], ["dz_dx"], jac)
    if m.water and fun in out:
        _water_functions(F_, m, conv, SympyToCasadi({**symmap, **{s_: w[i] for i, s_ in enumerate(wsyms)}}),
                         (x, u, p, w), (E, F, tau_bg))
    if n == 1 and (fun in out or jac in out):
        # inverse transform, arccos argument clipped to [-1, 1] (an observer estimate may
        # leave the physical set); the depth and its rate relative to the heaving tow point
        zs = sp.symbols("z1:5", real=True)
        Ls, Lvs = P["L"], P["L_v"]
        arg = sp.Max(-1, sp.Min(1, (zs[0] - P["z0"] - Lvs * sp.cos(zs[1])) / Ls))
        x1 = -sp.acos(arg)
        Tinv_sym = sp.Matrix([x1, zs[1], -(zs[2] - P["z0dot"] + Lvs * zs[3] * sp.sin(zs[1])) / (Ls * sp.sin(x1)),
                              zs[3]])
        conv2 = SympyToCasadi({**{s: p[i] for i, s in enumerate(m.p)}, **{zs[i]: z[i] for i in range(4)}})
        Tinv = conv2.matrix(Tinv_sym)
        F_("Tinv", [z, p], [Tinv], ["z", "p"], ["x"], fun)
        F_("Tinv_jac", [z, p], [ca.jacobian(Tinv, z)], ["z", "p"], ["dx_dz"], jac)
    info = {"derive_s": t_derive, "convert_s": t_convert}
    return out, info


def _water_functions(F_, m, conv, conv_w, args, eom) -> None:
    """The functions of a model with the water's motion as input (water=moving), beside its still-water ones:
    ode_w, eom_w, tension_w (x, u, p, w), flow_w (x, p, w) with w = (u_x, u_z, a_x, a_z) [m/s, m/s^2] (X0 Z0) of
    every force point in m.water's order, and water_points (x, p) -> r (2, P): each point's position relative to
    the tow point (X0 Z0, z0 not included) [m], where the caller evaluates the water's motion."""
    x, u, p, w = args
    E, F, tau_bg = eom
    N = len(m.q)
    tau_h = conv_w.matrix(m.tau_h)
    sol = ldl_solve(E, ca.horzcat(tau_bg - F, tau_h))
    qdd = sol[:, 0] + sol[:, 1]
    F_("ode_w", [x, u, p, w], [ca.vertcat(x[N:], qdd)], ["x", "u", "p", "w"], ["xdot"], "model")
    F_("eom_w", [x, u, p, w], [E, F, tau_bg, tau_h], ["x", "u", "p", "w"], ["E", "F", "tau_bg", "tau_h"], "model")
    F_("flow_w", [x, p, w], [ca.vertcat(*[conv_w(e) for e in m.vx])], ["x", "p", "w"], ["vx"], "model")
    conv_w.bind({m.qdd[i]: qdd[i] for i in range(N)})
    F_("tension_w", [x, u, p, w], [conv_w.matrix(m.tension), conv_w.matrix(m.F_tow), conv_w.matrix(m.F_vehicle)],
       ["x", "u", "p", "w"], ["T", "F_tow", "F_vehicle"], "model")
    r = ca.horzcat(*[conv.matrix(r_) for r_ in m.points.values()])
    F_("water_points", [x, p], [r], ["x", "p"], ["r"], "model")


def _header(n: int, aoa: str, what: str, cable: str = DEFAULT_CABLE) -> str:
    return (
        "/* GENERATED FILE: do NOT edit by hand.\n"
        f" * {what} of the tuvgen towed-underwater-vehicle model, n = {n} cable segments.\n"
        f" * Generator: derive/emit.py (tuvgen generator {GENERATOR_VERSION}); inputs: "
        + ", ".join(MODEL_SOURCES) + f"; options aoa={aoa}, cable={cable}.\n"
        f" * SymPy {sp.__version__}, CasADi {ca.__version__}.\n"
        f" * Regenerate with: {derive_command(n, cable)}\n"
        " * State x = (x_1..x_n, x_{n+1}, xd_1..xd_{n+1}) [rad, rad/s]; u = (u1, u2) [rad];\n"
        " * p in the order of tuvgen/data/parameters.toml (listed in manifest.json beside this file).\n"
        " */\n"
    )


def _c_source(funcs: list[ca.Function], fname: str) -> str:
    cg = ca.CodeGenerator(fname, {"with_header": False, "casadi_real": "double", "casadi_int": "long long int"})
    for f in funcs:
        cg.add(f)
    return cg.dump()


def _write_if_changed(path: Path, data: bytes) -> bool:
    if path.exists() and path.read_bytes() == data:
        return False
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_bytes(data)
    os.replace(tmp, path)
    return True


C_FILES = {"model": ("", "Model functions"), "jacobians": ("_jac", "Jacobians"),
           "statics": ("_statics", "Static balance (equilibria, constraint forces at rest) and its Jacobian")}


def render(n: int, aoa: str | None = None, cable: str = DEFAULT_CABLE, groups: tuple = GROUPS) -> tuple[dict[str, bytes], dict]:
    """The generated files of order n (every group unless asked for fewer), as {relative path: bytes},
    plus timing info."""
    aoa, cable = _option(aoa, cable)
    funcs, info = build_functions(n, aoa, cable, groups)
    t0 = time.perf_counter()
    files: dict[str, bytes] = {}
    base = f"tuv_n{n}"
    c_sources = {}
    every = []
    for g in GROUPS:
        if g not in funcs:
            continue
        suffix, what = C_FILES[g]
        fname = f"{base}{suffix}.c"
        files[fname] = (_header(n, aoa, what, cable) + _c_source(funcs[g], fname)).encode()
        c_sources[fname] = [f.name() for f in funcs[g]]
        every += funcs[g]
    for f in every:
        files[f"casadi/{f.name()}.casadi"] = f.serialize().encode()
    info["emit_s"] = time.perf_counter() - t0
    names = param_names()
    manifest = {
        "about": f"GENERATED FILE: do NOT edit. Regenerate with: {derive_command(n, cable)}",
        "generator": "derive/emit.py",
        "generator_version": GENERATOR_VERSION,
        "n": n,
        "aoa": aoa,
        "cable": cable,
        "groups": [g for g in GROUPS if g in funcs],
        "model_hash": model_hash(aoa, cable),
        "model_sources": MODEL_SOURCES,
        "sympy": sp.__version__,
        "casadi": ca.__version__,
        "parameters": names,
        "state": [f"x{i + 1}" for i in range(n + 1)] + [f"xd{i + 1}" for i in range(n + 1)],
        "inputs": ["u1", "u2"],
        "c_sources": c_sources,
        "functions": {
            f.name(): {
                "inputs": {f.name_in(i): list(f.size_in(i)) for i in range(f.n_in())},
                "outputs": {f.name_out(i): list(f.size_out(i)) for i in range(f.n_out())},
            }
            for f in every
        },
        "files": {k: hashlib.sha256(v).hexdigest() for k, v in sorted(files.items())},
    }
    files["manifest.json"] = (json.dumps(manifest, indent=1, sort_keys=True) + "\n").encode()
    return files, info


def emit(n: int, out: Path, aoa: str | None = None, quiet: bool = False, cable: str = DEFAULT_CABLE,
         groups: tuple = GROUPS) -> dict:
    """Write the generated files of order n and a model option into out/<n{n}[_words]>/."""
    t0 = time.perf_counter()
    aoa, cable = _option(aoa, cable)
    files, info = render(n, aoa, cable, groups)
    d = out / cable_dirname(n, cable)
    changed = [rel for rel, data in sorted(files.items()) if _write_if_changed(d / rel, data)]
    # remove files of this order that the generator no longer writes
    if d.exists():
        for path in sorted(d.rglob("*")):
            if path.is_file() and path.relative_to(d).as_posix() not in files:
                path.unlink()
                changed.append(path.relative_to(d).as_posix() + " (removed)")
    info["total_s"] = time.perf_counter() - t0
    if not quiet:
        print(f"n = {n} (cable {parse_cable(cable)}): derivation {info['derive_s']:.2f} s, "
              f"SymPy->CasADi {info['convert_s']:.2f} s, "
              f"emission {info['emit_s']:.2f} s, total {info['total_s']:.2f} s; "
              f"{len(changed)} file(s) changed in {d.relative_to(ROOT) if d.is_relative_to(ROOT) else d}")
    info["changed"] = changed
    return info


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m derive.emit", description=__doc__.split("\n\n")[0])
    ap.add_argument("--n", required=True, action="append",
                    help="cable segments (integer >= 1); repeat or comma-separate for several")
    ap.add_argument("--aoa", default=None, help="angle of attack: " + option_choices("aoa") + " (default atan)")
    ap.add_argument("--added-mass", default=None,
                    help="the vehicle's added mass: " + option_choices("added-mass") + " (default depth0)")
    ap.add_argument("--wing", default=None, help="the wings' lift and drag: " + option_choices("wing")
                    + " (default linear)")
    ap.add_argument("--water", default=None, help="the water's motion: " + option_choices("water")
                    + " (default still)")
    ap.add_argument("--cable", default=DEFAULT_CABLE,
                    help="cable model: drag law dissertation | crossflow, force placement lumped | distributed, "
                         f"comma-separated (default {DEFAULT_CABLE}, the dissertation's)")
    ap.add_argument("--out", default=str(ROOT / "generated"), help="output folder (default: generated/)")
    ap.add_argument("--check", action="store_true",
                    help="do not write: exit 1 naming every committed file that differs from a fresh derivation")
    a = ap.parse_args(argv)
    if a.aoa is not None and a.aoa not in ANGLE_OF_ATTACK_OPTIONS:
        print(f"error: unknown --aoa {a.aoa!r}: use one of {', '.join(ANGLE_OF_ATTACK_OPTIONS)}", file=sys.stderr)
        return 2
    from tuvgen.errors import ParameterError
    try:
        cable = combine(parse_cable(a.cable), aoa=a.aoa, added_mass=a.added_mass, wing=a.wing, water=a.water)
    except ParameterError as exc:
        print(f"error: --cable/--aoa/--added-mass/--wing/--water: {exc}", file=sys.stderr)
        return 2
    ns = []
    for tok in ",".join(a.n).split(","):
        tok = tok.strip()
        try:
            v = int(tok)
        except ValueError:
            print(f"error: n must be an integer >= 1, got {tok!r} (e.g. make derive N=5)", file=sys.stderr)
            return 2
        if v < 1:
            print(f"error: n must be an integer >= 1, got {v} (e.g. make derive N=5)", file=sys.stderr)
            return 2
        ns.append(v)
    out = Path(a.out)
    if a.check:
        stale = []
        for n in ns:
            files, _ = render(n, None, cable)
            d = out / cable_dirname(n, cable)
            for rel, data in sorted(files.items()):
                path = d / rel
                if not path.exists() or path.read_bytes() != data:
                    stale.append((n, path))
        for n, path in stale:
            print(f"stale generated file: {path} (run: {derive_command(n, cable)})", file=sys.stderr)
        if not stale:
            print(f"generated code for n = {', '.join(map(str, ns))} is up to date")
        return 1 if stale else 0
    for n in ns:
        emit(n, out, None, cable=cable)
    return 0


if __name__ == "__main__":
    sys.exit(main())
