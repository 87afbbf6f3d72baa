"""Benchmark of the closed-loop simulation engine (make bench), side by side in one process.

The 431 s C2 run (n = 1, w0 = (3, 3, 3, 3) deg, deg/s, integrated to T, 20 ms samples) for lq-state and
lq-hgo along the paths a user could take:

  tuvgen rodas4 (default)  simulate(): the engine and the SimResult (u, y, estimate, tensions every 20 ms)
  tuvgen engine only       the same C call without the result assembly, with and without the 20 ms outputs
  tuvgen dp5 / tsit5       the explicit pairs of the same driver (why Rodas4 is the default)
  tuvgen --method rk4      the fixed-step engine
  CVODES from Python       casadi.integrator('cvodes') on an SX expression of the same loop, one call with the
                           20 ms grid (BDF, its own finite-difference-free Jacobian from CasADi's AD)
  SciPy LSODA              solve_ivp(method='LSODA') on the compiled right-hand side (t_eval on the grid)
  lambdify + solve_ivp     sympy.lambdify of the model, numpy solve, SciPy RK45: what a user writes by hand
                           (lq-state only; 20 s measured and scaled to 431 s)

plus the steps per run, the floor estimate (calls x measured cost of one call of f, jac and out), and a
batch of 200 full runs on 1 and 2 threads. Timings are medians of repeated runs in this one process; read
them as ratios (the machine is shared and noisy).

Whole process (issue 21; --process-only runs just this section and replaces it in the file): what a user runs,
`python -m tuvgen.simulate` with 400 full C2 lq-state runs from a --w0-file and one cached run, against the plain
CVODES loop of bench/cvodes_loop.py (casadi.integrator on the SX loop, states on the 20 ms grid, from Python),
interleaved, wall and CPU time of each process; and the CPU time per run outside the engine's C call (Python, and
the record's C pass), on one thread.

Usage: python bench/bench_simulate.py [--out BENCHMARKS_SIM.md] [--quick] [--process-only]
"""
from __future__ import annotations

import argparse
import math
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import casadi as ca
import numpy as np
from scipy.integrate import solve_ivp

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from tuvgen import defaults  # noqa: E402
from tuvgen.loop import Simulator, initial_state, setup, simulate, simulate_batch  # noqa: E402
from tuvgen.model.params import case  # noqa: E402

T = 431.0
W0 = np.radians([3.0, 3.0, 3.0, 3.0])
DT = defaults.SAMPLE


def timed(fn, repeat=5):
    ts = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t)
    return float(np.median(ts))


def engine_only(sim, ls, outputs):
    """One C call of the engine for the run, without the SimResult (outputs: the 20 ms sample rows)."""
    s0 = initial_state(ls, W0)
    pp, pc = ls.plant_params.vector(), ls.design_params.vector()
    seg_t, seg_c, seg_r = sim.events([(0.0, ls.c, False)], ls.e, T)
    from tuvgen.config import Integration
    from tuvgen.loop.adaptive import Call, Events, Steps
    it = Integration(method=sim.method, rtol=sim.rtol, atol=sim.atol)
    return lambda: sim.native.integrate(s0, 0.0, T, pp, pc, ls.e, Events(seg_t, seg_c, seg_r), integration=it,
                                        steps=Steps(DT, defaults.HMIN), call=Call(emit_start=True, outputs=outputs))


def cvodes(sim, ls, rtol, atol):
    """casadi.integrator('cvodes') on the SX loop, output on the 20 ms grid; returns (call, stats())."""
    rhs = sim.rhs
    sizes = [rhs.size1_in(i) for i in range(6)]
    s, t = ca.SX.sym("s", sizes[0]), ca.SX.sym("t")
    P = ca.SX.sym("P", sum(sizes[2:]))
    parts = ca.vertsplit(P, list(np.cumsum([0] + sizes[2:])))
    sdot = rhs(s, t, *parts)[0]
    grid = list(DT * np.arange(1, int(round(T / DT)) + 1))
    F = ca.integrator("F", "cvodes", {"x": s, "t": t, "p": P, "ode": sdot}, 0.0, grid,
                      {"abstol": atol, "reltol": rtol, "max_num_steps": 10 ** 7, "disable_internal_warnings": True})
    pv = np.concatenate([ls.plant_params.vector(), ls.design_params.vector(), ls.c, ls.e])
    s0 = initial_state(ls, W0)
    return (lambda: F(x0=s0, p=pv)), F


def lsoda(sim, ls, rtol, atol):
    f = sim.native.compiled("f")
    pp, pc = ls.plant_params.vector(), ls.design_params.vector()
    s0 = initial_state(ls, W0)
    grid = DT * np.arange(0, int(round(T / DT)) + 1)
    out = {}

    def run():
        out["sol"] = solve_ivp(lambda t, x: f(x, t, pp, pc, ls.c, ls.e)[0].ravel(), (0, T), s0, method="LSODA",
                               rtol=rtol, atol=atol, t_eval=grid)
    return run, out


def lambdify_rhs(ls):
    import sympy as sp

    from derive.emit import param_names
    from derive.lagrange import derive
    m = derive(1, param_names())
    args = m.q + m.qd + m.u + m.p
    fE = sp.lambdify(args, m.E, "numpy")
    fr = sp.lambdify(args, m.tau_bg - m.F + m.tau_h, "numpy")
    K, xs, us, pp = ls.data["K"], ls.x_star, ls.u_star, ls.plant_params.vector()
    lim = defaults.WING_LIMIT

    def f(t, x):
        u = np.clip(us - K @ (x - xs), -lim, lim)
        vals = list(x) + list(u) + list(pp)
        qdd = np.linalg.solve(np.asarray(fE(*vals), float), np.asarray(fr(*vals), float).ravel())
        return np.concatenate([x[2:], qdd])
    return f


PROCESS_SECTION = "## Whole process (issue 21)"


def _child(cmd, env):
    """(wall [s], CPU user + sys [s]) of one process."""
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    subprocess.run(cmd, check=True, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    wall = time.perf_counter() - t
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)


def per_run_cpu(runs: int = 100) -> dict:
    """CPU time [ms] per run of one thread: in all, in the engine's C call, in the record's C pass, and the rest
    (Python), for a batch of full C2 lq-state runs (431 s, --on-slack continue) on one worker."""
    from tuvgen.loop import adaptive
    try:
        from tuvgen.loop import record  # (absent before issue 21: then the numpy assembly counts as Python)
    except ImportError:
        record = None
    ls, sim = setup(case("C2"), 1, "lq-state"), Simulator(1, "lq-state")
    W = np.radians(np.random.default_rng(1).uniform(-3, 3, size=(runs, 4)))
    simulate_batch(sim, ls, W[:3], T, on_slack="continue", workers=1)
    spent = {"engine": 0.0, "record": 0.0}

    def wrap(lib, name, key):
        raw = getattr(lib, name)

        def call(*a):
            t = time.thread_time()
            out = raw(*a)
            spent[key] += time.thread_time() - t
            return out
        setattr(lib, name, call)
        return raw
    raws = (wrap(adaptive.driver(), "tuv_integrate", "engine"),
            wrap(record._lib(), "tuv_record", "record") if record else None)
    try:
        best = None
        for _ in range(3):
            spent.update(engine=0.0, record=0.0)
            t = time.thread_time()
            res = simulate_batch(sim, ls, W, T, on_slack="continue", workers=1, series=False)  # as the CLI batch runs them
            tot = time.thread_time() - t
            t = time.thread_time()
            del res  # the series (3.6 MB a run) go back to the system: timed apart
            row = {"total": tot, **spent, "python": tot - spent["engine"] - spent["record"],
                   "free": time.thread_time() - t}
            best = row if best is None or row["total"] < best["total"] else best
    finally:
        adaptive.driver().tuv_integrate = raws[0]
        if record:
            record._lib().tuv_record = raws[1]
    return {k: v * 1e3 / runs for k, v in best.items()}


def whole_process(repeat: int) -> list[str]:
    """The issue-21 comparison, whole processes interleaved (median of `repeat`): Markdown lines."""
    py, root = sys.executable, str(ROOT)
    env = dict(os.environ, PYTHONPATH=root + os.pathsep + os.environ.get("PYTHONPATH", ""))
    # like an installed package: Python keeps the modules' bytecode (a shell with PYTHONDONTWRITEBYTECODE set
    # would recompile tuvgen's ~100 modules in every process, 0.1-0.3 s, while NumPy and CasADi have theirs)
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    cv = str(ROOT / "bench" / "cvodes_loop.py")
    with tempfile.TemporaryDirectory() as d:
        w0 = Path(d) / "w400.csv"
        np.savetxt(w0, np.random.default_rng(1).uniform(-3, 3, size=(400, 4)), delimiter=",", fmt="%.6f")
        sim_cmd = [py, "-m", "tuvgen.simulate", "--controller", "lq-state", "--T", f"{T:g}", "--on-slack", "continue",
                   "--format", "json"]
        cases = {
            "400 runs: tuvgen simulate --w0-file": sim_cmd + ["--w0-file", str(w0)],
            "400 runs: CVODES loop (saved SX loop; casadi + numpy only)": [py, cv, f"{d}/cv400", "--T", f"{T:g}"],
            "1 run: tuvgen simulate --w0 3,3,3,3 (cached)": sim_cmd + ["--w0", "3,3,3,3"],
            "1 run: CVODES loop (saved SX loop; casadi + numpy only)": [py, cv, f"{d}/cv1", "--T", f"{T:g}"],
            "1 run: CVODES loop, built in the process (tuvgen's setup and loop)": [py, cv, "--build", f"{d}/cvb",
                                                                                   "--T", f"{T:g}"],
        }
        subprocess.run([py, cv, "--prepare", f"{d}/cv400", "--w0-file", str(w0)], check=True, env=env)
        subprocess.run([py, cv, "--prepare", f"{d}/cv1"], check=True, env=env)
        for cmd in cases.values():  # warm: compiled code and the OS's file cache
            _child(cmd, env)
        got = {k: [] for k in cases}
        for _ in range(repeat):
            for k, cmd in cases.items():
                got[k].append(_child(cmd, env))
    med = {k: (float(np.median([w for w, _ in v])), float(np.median([c for _, c in v]))) for k, v in got.items()}
    keys = list(cases)
    cpu = per_run_cpu()
    lines = ["", PROCESS_SECTION, "",
             f"Produced by `python bench/bench_simulate.py --process-only` (interleaved, median of {repeat}); "
             f"C2, n = 1, lq-state, T = {T:g} s, `--on-slack continue`, 400 deviations uniform in +-3 deg, deg/s (seed 1). The "
             "CVODES loop is bench/cvodes_loop.py: casadi.integrator('cvodes') on the same SX loop, states on the "
             "20 ms grid, one thread; tuvgen runs the batch on both cores and stores u, y, the estimate and the tensions "
             "every 20 ms beside the states. CPU = user + sys of the process (the machine is shared: wall times "
             "stretch with its load, CPU times less).", "",
             "| process | wall [s] | CPU [s] |", "|---|---|---|"]
    lines += [f"| {k} | {med[k][0]:.2f} | {med[k][1]:.2f} |" for k in keys]
    r = lambda a, b, i: med[keys[b]][i] / med[keys[a]][i]
    lines += ["", f"- 400 runs: tuvgen {r(0, 1, 0):.2f}x faster than the CVODES loop in wall time, "
              f"{r(0, 1, 1):.2f}x in CPU time (target >= 3x in wall time)",
              f"- 1 cached run: tuvgen takes {1 / r(2, 3, 0):.2f}x the wall time ({1 / r(2, 3, 1):.2f}x the CPU "
              f"time) of the CVODES process that loads the saved loop, {1 / r(2, 4, 0):.2f}x ({1 / r(2, 4, 1):.2f}x) of the one "
              "that builds it with tuvgen (target <= 1.5x)",
              f"- CPU per full run on one thread (100 runs, best of 3): {cpu['total']:.3f} ms in all, "
              f"{cpu['engine']:.3f} ms in the engine's C call, {cpu['record']:.3f} ms in the record's C pass (W, metrics, events: "
              f"{100 * cpu['record'] / cpu['engine']:.1f} % of the engine), {cpu['python']:.3f} ms of Python "
              f"({100 * cpu['python'] / cpu['engine']:.1f} % of the engine; target <= 0.5 ms on a quiet machine, where "
              f"the engine call is 3.7 ms); freeing a run's series afterwards {cpu['free']:.3f} ms"]
    return lines


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default=str(ROOT / "BENCHMARKS_SIM.md"))
    ap.add_argument("--quick", action="store_true", help="fewer repeats, no lambdify row")
    ap.add_argument("--process-only", action="store_true", help="only the whole-process section (replaced in --out)")
    a = ap.parse_args(argv)
    rep = 3 if a.quick else 7
    if a.process_only:
        lines = whole_process(rep)
        old = Path(a.out).read_text() if Path(a.out).exists() else ""
        text = old.split("\n" + PROCESS_SECTION)[0].rstrip("\n") + "\n" + "\n".join(lines) + "\n"
        print("\n".join(lines))
        Path(a.out).write_text(text)
        return
    p = case("C2")
    rows, info = [], {}
    for ctrl in ("lq-state", "lq-hgo"):
        ls = setup(p, 1, ctrl)
        sims = {m: Simulator(1, ctrl, method=m) for m in ("rodas4", "dp5", "tsit5", "rk4")}
        sim = sims["rodas4"]
        run = lambda m: simulate(sims[m], ls, W0, T, on_slack="continue")
        base = run("rodas4")
        t_def = timed(lambda: run("rodas4"), rep)
        t_eng = timed(engine_only(sim, ls, True), rep)
        t_eng0 = timed(engine_only(sim, ls, False), rep)
        s0 = initial_state(ls, W0)
        pp, pc = ls.plant_params.vector(), ls.design_params.vector()
        cost = {w: sim.native.call_ns(w, s0, 0.0, pp, pc, ls.c, ls.e, 200000) for w in ("f", "jac", "out")}
        _, _, st = engine_only(sim, ls, True)()
        floor = (st.nfev * cost["f"] + st.njev * cost["jac"] + st.nout * cost["out"]) * 1e-9
        floor0 = (st.nfev * cost["f"] + st.njev * cost["jac"] + (st.naccept + 1) * cost["out"]) * 1e-9
        info[ctrl] = {"default": t_def, "cost": cost, "floor": floor, "floor0": floor0, "st": st}
        rows.append((ctrl, "tuvgen rodas4 (default): simulate(), SimResult with 20 ms outputs", t_def, base.steps,
                     base.peak_attitude_deg))
        rows.append((ctrl, "tuvgen rodas4, engine call only, 20 ms outputs", t_eng, st.nsteps, None))
        rows.append((ctrl, "tuvgen rodas4, engine call only, states only (as CVODES below)", t_eng0, st.nsteps, None))
        for m in ("dp5", "tsit5", "rk4"):
            r = run(m)
            rows.append((ctrl, f"tuvgen --method {m} ({sims[m].steps}), simulate()", timed(lambda m=m: run(m), 3),
                         r.steps, r.peak_attitude_deg))
        call, F = cvodes(sim, ls, defaults.RTOL, defaults.ATOL)
        xf = np.array(call()["xf"])
        t_cv = timed(call, rep)
        peak_cv = math.degrees(max(abs(s0[1]), np.max(np.abs(xf[1]))))
        rows.append((ctrl, f"CVODES (BDF) via casadi.integrator from Python, SX loop, rtol {defaults.RTOL:g}, "
                           f"atol {defaults.ATOL:g}", t_cv, F.stats().get("nsteps"), peak_cv))
        info[ctrl]["cvodes"] = t_cv
        run_ls, out = lsoda(sim, ls, defaults.RTOL, defaults.ATOL)
        t_ls = timed(run_ls, 1 if a.quick else 3)
        rows.append((ctrl, "SciPy solve_ivp LSODA on the compiled right-hand side", t_ls, out["sol"].nfev,
                     math.degrees(np.max(np.abs(out["sol"].y[1])))))
        if ctrl == "lq-state" and not a.quick:
            f = lambdify_rhs(ls)
            t_lam = timed(lambda: solve_ivp(f, (0, 20), s0, rtol=defaults.RTOL, atol=defaults.ATOL), 1) * T / 20
            rows.append((ctrl, "sympy.lambdify + numpy solve + SciPy RK45 (20 s, scaled to 431 s)", t_lam, None, None))
            info[ctrl]["lambdify"] = t_lam
        print(f"{ctrl} done", file=sys.stderr, flush=True)
    # batch of 200 full runs: 1 thread vs 2 threads
    rng = np.random.default_rng(1)
    W = np.radians(rng.uniform(-3, 3, size=(200, 4)))
    sim, ls = Simulator(1, "lq-hgo"), setup(p, 1, "lq-hgo")
    simulate_batch(sim, ls, W[:4], T, on_slack="continue", workers=2)
    t1 = timed(lambda: simulate_batch(sim, ls, W, T, on_slack="continue", workers=1), 1 if a.quick else 3)
    t2 = timed(lambda: simulate_batch(sim, ls, W, T, on_slack="continue", workers=2), 1 if a.quick else 3)

    lines = ["# tuvgen simulation engine benchmark", "",
             "Produced by `python bench/bench_simulate.py` (part of `make bench`), all rows in one process. C2, n = 1, "
             f"w0 = (3, 3, 3, 3) deg, deg/s, integrated to T = {T:g} s with samples every {DT * 1e3:g} ms. Wall times "
             "are medians; the machine is a shared 2-core VM, so read the ratios.", "",
             "| controller | path | wall time [ms] | vs default | steps (or f calls) | peak attitude [deg] |",
             "|---|---|---|---|---|---|"]
    for ctrl, name, t, steps, peak in rows:
        lines.append(f"| {ctrl} | {name} | {t * 1e3:.2f} | {t / info[ctrl]['default']:.2f}x | "
                     f"{'' if steps is None else steps} | {'' if peak is None else f'{peak:.4f}'} |")
    lines += ["", "Floor estimate (calls of the generated loop functions x their measured cost, one point, 200 000 "
              "calls):", ""]
    for ctrl in ("lq-state", "lq-hgo"):
        d, st = info[ctrl], info[ctrl]["st"]
        c = d["cost"]
        lines.append(f"- {ctrl}: f {c['f']:.0f} ns, jac (J, df/dt, f) {c['jac']:.0f} ns, out (u, y, aux with tensions) "
                     f"{c['out']:.0f} ns per call; {st.naccept} accepted + {st.nreject} rejected steps, {st.nfev} f, "
                     f"{st.njev} jac, {st.nout} out calls: floor {d['floor'] * 1e3:.2f} ms with the 20 ms outputs, "
                     f"{d['floor0'] * 1e3:.2f} ms states only")
    s, h = info["lq-state"], info["lq-hgo"]
    lines += ["", "Targets (issue 13):", "",
              f"- lq-state, default vs CVODES from Python: {s['cvodes'] / s['default']:.2f}x faster (target >= 2x)"]
    if "lambdify" in s:
        lines.append(f"- lq-state, default vs lambdify + solve_ivp: {s['lambdify'] / s['default']:.0f}x faster "
                     f"(target >= 1000x)")
    lines += [f"- lq-hgo / lq-state cost: {h['default'] / s['default']:.2f} (target <= 2)",
              f"- lq-hgo vs CVODES from Python: {h['cvodes'] / h['default']:.2f}x faster",
              f"- batch of 200 full lq-hgo runs (w0 uniform in +-3 deg, deg/s, seed 1): {t1:.2f} s on 1 thread "
              f"({200 / t1:.0f} runs/s), {t2:.2f} s on 2 threads ({200 / t2:.0f} runs/s): {t1 / t2:.2f}x "
              f"(target >= 1.7x)"]
    lines += whole_process(rep)
    text = "\n".join(lines) + "\n"
    print(text)
    Path(a.out).write_text(text)


if __name__ == "__main__":
    main()
