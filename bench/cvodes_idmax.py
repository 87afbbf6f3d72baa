"""The reference of issue 24's Table 5.1 target: one plain CVODES id_max study, timed as a whole process.

The dissertation's two-step linear search (tuvgen.studies.idmax: levels of 0.1 deg, deg/s; 16 sign patterns a
level; a level stops at its first failing pattern) for C2, n = 1, lq-state, each run integrated by
casadi.integrator('cvodes') on the SX closed loop (closedloop.build, saved by --prepare) to the design's horizon T,
the states on the 20 ms grid, at tuvgen's default tolerances, one thread; a run succeeds when |attitude| stays
within the limit on the grid and max|x(T) - x_eq| < tol (the rigid-link criterion, slack ignored, as id_max_deg).
The timed process imports only CasADi and NumPy.

Usage: python bench/cvodes_idmax.py --prepare DIR        (with tuvgen: the loop, its parameters, x_eq, T, limits)
       python bench/cvodes_idmax.py DIR                  (the timed process: prints id_max and the runs)
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path


def prepare(out: Path) -> None:
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
    import numpy as np

    from tuvgen import defaults
    from tuvgen.loop.closedloop import build
    from tuvgen.loop.setup import initial_state, setup
    from tuvgen.model.params import case
    from tuvgen.model.state import attitude_index
    ls = setup(case("C2"), 1, "lq-state")
    out.mkdir(parents=True, exist_ok=True)
    build(1, ls.controller, ls.cable).save(str(out / "rhs.casadi"))
    np.save(out / "p.npy", np.concatenate([ls.plant_params.vector(), ls.design_params.vector(), ls.c, ls.e]))
    (out / "study.json").write_text(json.dumps({
        "s_eq": initial_state(ls, np.zeros(4)).tolist(), "x_end": ls.end_equilibrium.tolist(), "T": ls.T_default,
        "tol": defaults.CONVERGENCE_TOL, "att_limit": defaults.ATTITUDE_LIMIT, "i_att": attitude_index(1)}))


def run(d: Path, rtol: float, atol: float, dt: float) -> None:
    import itertools

    import casadi as ca
    import numpy as np
    st = json.loads((d / "study.json").read_text())
    rhs = ca.Function.load(str(d / "rhs.casadi"))
    sizes = [rhs.size1_in(i) for i in range(6)]
    s, t = ca.SX.sym("s", sizes[0]), ca.SX.sym("t")
    P = ca.SX.sym("P", sum(sizes[2:]))
    parts = ca.vertsplit(P, list(np.cumsum([0] + sizes[2:])))
    T = st["T"]
    grid = list(dt * np.arange(1, int(np.ceil(T / dt - 1e-9)) + 1))
    grid[-1] = T
    F = ca.integrator("F", "cvodes", {"x": s, "t": t, "p": P, "ode": rhs(s, t, *parts)[0]}, 0.0, grid,
                      {"abstol": atol, "reltol": rtol, "max_num_steps": 10 ** 7, "disable_internal_warnings": True})
    pv, s_eq, x_end = np.load(d / "p.npy"), np.array(st["s_eq"]), np.array(st["x_end"])
    nx, runs = x_end.size, [0]

    def ok(w_deg) -> bool:
        s0 = s_eq.copy()
        s0[:4] += np.radians(w_deg)
        runs[0] += 1
        try:
            X = np.array(F(x0=s0, p=pv)["xf"])
        except RuntimeError:  # CVODES gave up: the run diverged
            return False
        return bool(np.all(np.isfinite(X)) and np.max(np.abs(X[st["i_att"]])) <= st["att_limit"]
                    and np.max(np.abs(X[:nx, -1] - x_end)) < st["tol"])

    def level_ok(id1, id2) -> bool:
        return all(ok((a * id1, b * id1, c * id2, e * id2)) for a, b, c, e in itertools.product((1, -1), repeat=4))

    lv = lambda k: round(k * 0.1, 10)
    k1 = 1
    while k1 <= 200 and level_ok(lv(k1), lv(k1)):
        k1 += 1
    k1 -= 1
    k2 = k1 + 1
    while k1 > 0 and k2 <= 200 and level_ok(lv(k1), lv(k2)):
        k2 += 1
    print(json.dumps({"id_max_deg": [lv(k1), lv(max(k2 - 1, k1))], "runs": runs[0]}))


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("dir")
    ap.add_argument("--prepare", action="store_true", help="write the loop and the study's data to dir (tuvgen)")
    ap.add_argument("--rtol", type=float, default=1e-6)  # tuvgen's defaults.RTOL, ATOL, SAMPLE
    ap.add_argument("--atol", type=float, default=1e-8)
    ap.add_argument("--dt", type=float, default=0.02)
    a = ap.parse_args(argv)
    if a.prepare:
        prepare(Path(a.dir))
    else:
        run(Path(a.dir), a.rtol, a.atol, a.dt)


if __name__ == "__main__":
    main()
