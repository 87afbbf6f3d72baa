"""Benchmark of the still-water engine's Rosenbrock method (issue 24, Table 5.1): Rodas4 against RODASP (Steinebach's
coefficients for the same six-stage scheme, the default since this benchmark), beside CVODES at the same
tolerances, on Table 5.1's runs: the six cases, n = 1, LQ state feedback and the high-gain observer, one run each
from w0 = a (1, 1, -1, 1) deg, a half of the case's first id_max component (BENCHMARKS_STUDIES.md), for the
first 60 s (a study's run ends by its linear tail within 1-40 s).

Each method's steps, its thread CPU time a run (the least of `reps`, compiled loop, one thread) and its error: the
largest |x - x_ref| over the plant's states on the 20 ms grid [rad, rad/s] against the engine's DP5 (SciPy's RK45
pair) at rtol 1e-12, atol 1e-14. CVODES: casadi.integrator('cvodes') over the same SX
loop, as bench/cvodes_idmax.py, at the engine's rtol 1e-6, atol 1e-8 (its CPU includes CasADi's SX virtual
machine: it is the reference's accuracy, not a like-for-like time).

Usage: python bench/bench_rodasp.py [--reps 5] [--out BENCHMARKS_STIFF.md]   (replaces the file's RODASP section)
"""
from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from tuvgen import defaults  # noqa: E402
from tuvgen.loop.engine import Simulator  # noqa: E402
from tuvgen.loop.setup import initial_state, setup  # noqa: E402
from tuvgen.loop.simulate import simulate  # noqa: E402
from tuvgen.model.params import case  # noqa: E402

SECTION = "## RODASP against Rodas4 in still water (Table 5.1's runs)"
T = 60.0
AMPLITUDE_DEG = {"C1": 4.5, "C2": 1.5, "C3": 0.25, "C4": 0.05, "C5": 3.3, "C6": 2.1}  # half of id_max's first
METHODS = ("rodas4", "rodasp")


def reference(ls, ctrl, w0, t_eval):
    """The engine's DP5 (SciPy's RK45 coefficients, an explicit pair: no Rosenbrock stage in common with the methods
    compared) at rtol 1e-12, atol 1e-14 [rad, rad/s]: the plant's states on t_eval. (SciPy's DOP853 at that
    tolerance calls the compiled f from Python for minutes on the stiffer cases.)"""
    res = simulate(Simulator(1, ctrl, method="dp5", rtol=1e-12, atol=1e-14), ls, w0, t_eval[-1], on_slack="continue")
    assert np.allclose(res.t, t_eval)
    return res.x


def cvodes(sim: Simulator, ls, w0, t_eval, rtol, atol):
    """casadi.integrator('cvodes') over the SX loop (bench/cvodes_idmax.py): states on t_eval[1:], CPU [s]."""
    import casadi as ca

    from tuvgen.loop.closedloop import build
    rhs = build(1, ls.controller, ls.cable)
    sizes = [rhs.size1_in(i) for i in range(6)]
    s, t = ca.SX.sym("s", sizes[0]), ca.SX.sym("t")
    P = ca.SX.sym("P", sum(sizes[2:]))
    parts = ca.vertsplit(P, list(np.cumsum([0] + sizes[2:])))
    pv = np.concatenate([ls.plant_params.vector(), ls.design_params.vector(), ls.c, ls.e])
    F = ca.integrator("F", "cvodes", {"x": s, "t": t, "p": P, "ode": rhs(s, t, *parts)[0]}, 0.0, list(t_eval[1:]),
                      {"abstol": atol, "reltol": rtol, "max_num_steps": 10 ** 7})
    s0 = initial_state(ls, w0)[sim.acc.slice("s")]
    c0 = time.thread_time()
    X = np.array(F(x0=s0, p=pv)["xf"]).T
    return X, time.thread_time() - c0, int(F.stats()["nsteps"])


def measure(reps: int) -> list[dict]:
    rows = []
    for name, amp in AMPLITUDE_DEG.items():
        for ctrl in ("lq-state", "lq-hgo"):
            ls = setup(case(name), 1, ctrl)
            w0 = np.radians(amp * np.array([1.0, 1.0, -1.0, 1.0]))
            row = {"case": name, "controller": ctrl, "w0_deg": amp}
            ref = None
            for m in METHODS:
                sim = Simulator(1, ctrl, method=m)
                res = simulate(sim, ls, w0, T, on_slack="continue")
                if ref is None:
                    ref = reference(ls, ctrl, w0, res.t)
                    nx = res.x.shape[1]
                    Xc, cpu_c, steps_c = cvodes(sim, ls, w0, res.t, defaults.RTOL, defaults.ATOL)
                    row["cvodes"] = {"steps": steps_c, "cpu_ms": 1e3 * cpu_c,
                                     "error": float(np.max(np.abs(Xc[:, :nx] - ref[1:, :nx])))}
                cpu = []
                for _ in range(reps):
                    c0 = time.thread_time()
                    simulate(sim, ls, w0, T, on_slack="continue")
                    cpu.append(time.thread_time() - c0)
                row[m] = {"steps": res.integration["steps"], "cpu_ms": 1e3 * min(cpu),
                          "error": float(np.max(np.abs(res.x - ref[:, :nx])))}
            rows.append(row)
            print(f"{name} {ctrl}: " + ", ".join(f"{m} {row[m]['steps']} steps {row[m]['cpu_ms']:.2f} ms "
                                                  f"err {row[m]['error']:.1e}" for m in (*METHODS, "cvodes")),
                  file=sys.stderr)
    return rows


def markdown(rows: list[dict], reps: int, load) -> list[str]:
    out = ["", SECTION, "",
           f"Produced by `python bench/bench_rodasp.py --reps {reps}` (load average {load[0]:.1f} -> {load[1]:.1f} on "
           f"{os.cpu_count()} cores). One run of each case and controller from w0 = a (1, 1, -1, 1) deg for {T:g} s "
           "(n = 1, the study's tolerances rtol 1e-6, atol 1e-8); error: max |x - x_ref| over the plant's states on "
           "the 20 ms grid [rad, rad/s] against DP5 at rtol 1e-12, atol 1e-14; CPU: one thread, the least of the repetitions "
           "(whole simulate calls); CVODES: casadi.integrator('cvodes') on the SX loop at the same tolerances "
           "(its CPU includes CasADi's virtual machine).", "",
           "| case | controller | a [deg] | Rodas4 steps | RODASP steps | steps ratio | Rodas4 CPU [ms] | RODASP CPU [ms] "
           "| CPU ratio | Rodas4 error | RODASP error | CVODES steps | CVODES error |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        a, b, c = r["rodas4"], r["rodasp"], r["cvodes"]
        out.append(f"| {r['case']} | {r['controller']} | {r['w0_deg']:g} | {a['steps']} | {b['steps']} | "
                   f"{b['steps'] / a['steps']:.2f} | {a['cpu_ms']:.2f} | {b['cpu_ms']:.2f} | "
                   f"{b['cpu_ms'] / a['cpu_ms']:.2f} | {a['error']:.1e} | {b['error']:.1e} | {c['steps']} | "
                   f"{c['error']:.1e} |")
    for ctrl in ("lq-state", "lq-hgo"):
        sel = [r for r in rows if r["controller"] == ctrl]
        sa, sb = sum(r["rodas4"]["cpu_ms"] for r in sel), sum(r["rodasp"]["cpu_ms"] for r in sel)
        na, nb = sum(r["rodas4"]["steps"] for r in sel), sum(r["rodasp"]["steps"] for r in sel)
        worst = max(r["rodasp"]["error"] / r["cvodes"]["error"] for r in sel)
        out.append(f"- {ctrl}, the six cases together: RODASP {nb / na:.2f}x Rodas4's steps, {sb / sa:.2f}x its CPU; "
                   f"RODASP's error at most {worst:.2f}x CVODES's at the same tolerances")
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--reps", type=int, default=5, help="timed repetitions of each run (the least counts)")
    ap.add_argument("--out", default=str(ROOT / "BENCHMARKS_STIFF.md"), help="the Markdown file whose section is replaced")
    a = ap.parse_args(argv)
    load0 = os.getloadavg()[0]
    rows = measure(a.reps)
    lines = markdown(rows, a.reps, (load0, os.getloadavg()[0]))
    print("\n".join(lines))
    path = Path(a.out)
    old = path.read_text() if path.exists() else ""
    head, _, rest = old.partition("\n" + SECTION)
    tail = rest[rest.find("\n## "):] if "\n## " in rest else ""
    path.write_text(head.rstrip("\n") + "\n" + "\n".join(lines) + "\n" + tail)


if __name__ == "__main__":
    main()
