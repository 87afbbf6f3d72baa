"""Benchmark of the Monte-Carlo study at sea (issue 15's target): 1000 runs of C2, n = 1, 431 s each, in an
irregular sea (JONSWAP Hs 2 m, Tp 8 s) with a 0.3 m/s current, per controller (A = lqi-hgo, B = lqi-kalman), on
threads in one process and on a Dask LocalCluster of 2 workers, each on a fresh results store (nothing reused),
beside the reference the issue names: a plain CVODES loop from Python (casadi.integrator on the same SX closed
loop) over 1000 still-water runs of the same controller at the same tolerances.

Issue 24's two targets, side by side in the same run: 1000 runs of A <= 20 s on the 2 cores; 500 sea runs x 2
controllers <= 1.5x the CVODES loop over 500 still-water runs of each. Beside them the floor of the sea runs:
the generated loop functions alone (f, its Jacobian and the sample row, each timed in C at a state of a sea run:
NativeLoop.call_ns) times the calls a run makes at the study's accuracy (steps, f evaluations, Jacobians and output
rows counted on 8 runs), over the runs, divided by the 2 cores: what the study costs with the integrator's own
work, Python and the store at zero.

With --old REV each study on threads runs twice side by side, on the integrator of commit REV (compiled like this
tree's, bench/bench_crossing.py's old_driver) and on this tree's, each on a fresh store: the table gains a row per
controller for the old integrator, and the ratio line its figure.

Usage: python bench/bench_sea.py [--runs 1000] [--ratio-runs 500] [--no-dask] [--old REV] [--out BENCHMARKS_SEA.md]
Timings are noisy: run on a quiet machine; the ratios in one run are what to compare.
"""
from __future__ import annotations

import argparse
import math
import os
import platform
import sys
import tempfile
import time
from pathlib import Path

import casadi as ca
import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from tuvgen import defaults  # noqa: E402
from tuvgen.loop import adaptive  # noqa: E402
from tuvgen.loop.engine import Simulator  # noqa: E402
from tuvgen.loop.setup import initial_state, setup  # noqa: E402
from tuvgen.model.params import case  # noqa: E402
from tuvgen.sea import Current, SeaState  # noqa: E402
from tuvgen.studies import executor  # noqa: E402
from tuvgen.studies.executor import Executor  # noqa: E402
from tuvgen.studies.montecarlo import montecarlo  # noqa: E402
from tuvgen.studies.store import Store  # noqa: E402

SEA = SeaState(Current(0.3), None, (2.0, 8.0, 3.3), 1, None, "--sea 2:8 --current 0.3")
T_RUN = 431.0  # [s] the issue's horizon per run (the dissertation's 431 s runs)
W0_STILL = np.radians([3.0, 3.0, 3.0, 3.0])  # the still-water reference runs' deviation (bench_simulate.py's)
CONTROLLERS = {"A": "lqi-hgo", "B": "lqi-kalman"}


def use_driver(lib):
    """Every loop of this process (the executor's and those made from now on) integrates with lib."""
    adaptive._DRIVER = lib
    for sim in executor._SIMS.values():
        if getattr(sim, "native", None) is not None:
            sim.native.drv = lib


def study(ctrl, runs, scheduler, T):
    """Wall time [s] of one Monte-Carlo study on a fresh store (every run to T [s]), and its summary; the CPU
    time [s] of this process over it (threads; not of Dask's workers) in STUDY_CPU[-1]."""
    with tempfile.TemporaryDirectory() as d:
        with Executor(Store(Path(d) / "s.sqlite"), scheduler=scheduler, progress=False) as ex:
            t, c = time.perf_counter(), time.process_time()
            e = montecarlo(ex, "C2", 1, [ctrl], sea=SEA, runs=runs, seed=1, T=T)[0]
            STUDY_CPU.append(time.process_time() - c)
            return time.perf_counter() - t, e


STUDY_CPU: list[float] = []


def cvodes_still(ctrl, runs, T):
    """Wall time [s] of `runs` still-water runs of casadi.integrator('cvodes') from Python on the SX loop, from
    W0_STILL to T [s] on the 20 ms grid, at the study's tolerances (a run from rest in still water would not
    move at all)."""
    sim = Simulator(1, ctrl)
    ls = setup(case("C2"), 1, ctrl)
    rhs = sim.rhs
    sizes = [rhs.size1_in(i) for i in range(6)]
    s, t = ca.SX.sym("s", sizes[0]), ca.SX.sym("t")
    P = ca.SX.sym("P", sum(sizes[2:]))
    parts = ca.vertsplit(P, list(np.cumsum([0] + sizes[2:])))
    grid = list(defaults.SAMPLE * np.arange(1, int(round(T / defaults.SAMPLE)) + 1))
    F = ca.integrator("F", "cvodes", {"x": s, "t": t, "p": P, "ode": rhs(s, t, *parts)[0]}, 0.0, grid,
                      {"abstol": defaults.MC_ATOL, "reltol": defaults.MC_RTOL, "max_num_steps": 10 ** 7,
                       "disable_internal_warnings": True})
    pv = np.concatenate([ls.plant_params.vector(), ls.design_params.vector(), ls.c, ls.e])
    s0 = initial_state(ls, W0_STILL)
    F(x0=s0, p=pv)
    t0, c0 = time.perf_counter(), time.process_time()
    for _ in range(runs):
        F(x0=s0, p=pv)
    STUDY_CPU.append(time.process_time() - c0)
    return time.perf_counter() - t0


def floor(ctrl, T):
    """(CPU seconds of the loop functions alone per run, a description): call_ns of f, jac, out at the state
    a sea run ends in, times a run's calls (mean of 8 runs of the study's sea, accuracy and horizon)."""
    from tuvgen.loop.simulate import simulate_batch
    from tuvgen.model.params import case as case_
    nom = case_("C2")
    ls = setup(nom, 1, ctrl, plant=nom.perturbed(current=SEA.current))
    sim = Simulator(1, ctrl, method=defaults.MC_METHOD, rtol=defaults.MC_RTOL, atol=defaults.MC_ATOL)
    heaves = [SEA.heave(k) for k in range(1, 9)]
    res = simulate_batch(sim, ls, np.zeros((len(heaves), 4)), T, heave=heaves, workers=1)
    mean = lambda k: float(np.mean([r.integration[k] for r in res]))
    steps, nf, nj = mean("steps"), mean("f_evals"), mean("jacobians")
    # the output row at every 20 ms sample; a step end's row (the running extremes) comes with the step end's
    # Jacobian (its fourth output, inside jac's call_ns), but at an event (a few a run)
    n_out = T / defaults.SAMPLE
    s_end = np.concatenate([res[0].x[-1], np.zeros(sim.ns - res[0].x.shape[1])])  # any state of the loop's size
    args = (s_end, T, ls.plant_params.vector(), ls.design_params.vector(), ls.c, ls.e)
    # the least of many short bursts: call_ns is wall time, and on a shared machine a burst may lose the core
    ns = {w: min(sim.native.call_ns(w, *args, reps=2000) for _ in range(200)) for w in ("f", "jac", "out")}
    cpu = 1e-9 * (nf * ns["f"] + nj * ns["jac"] + n_out * ns["out"])
    text = (f"{steps:.0f} steps, {nf:.0f} f ({ns['f']:.0f} ns), {nj:.0f} Jacobians ({ns['jac']:.0f} ns), "
            f"{n_out:.0f} output rows ({ns['out']:.0f} ns) a run: {1e3 * cpu:.1f} ms of CPU a run")
    return cpu, text


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=int, default=1000, help="runs per study (default 1000, the issue's)")
    ap.add_argument("--T", type=float, default=T_RUN, help=f"horizon of every run [s] (default {T_RUN:g}, the issue's)")
    ap.add_argument("--ratio-runs", type=int, default=500, help="runs per controller of the issue's ratio to CVODES "
                    "(default 500; 0: none)")
    ap.add_argument("--no-dask", action="store_true", help="skip the Dask column")
    ap.add_argument("--old", default=None, help="also run each study on threads on the integrator of this commit "
                    "(side by side; default: none)")
    ap.add_argument("--floor-only", action="store_true", help="only the floor of each controller's study (printed)")
    ap.add_argument("--out", default=str(ROOT / "BENCHMARKS_SEA.md"), help="the Markdown table to write")
    a = ap.parse_args(argv)
    rows, ratio, floors = [], [], {}
    if a.floor_only:
        for label, ctrl in CONTROLLERS.items():
            cpu, text = floor(ctrl, a.T)
            print(f"{label} ({ctrl}): {text}; x {a.runs} runs / 2 cores = {cpu * a.runs / 2:.1f} s")
        return
    load0 = os.getloadavg()[0]
    new_lib = adaptive.driver()
    if a.old:
        sys.path.insert(0, str(ROOT / "bench"))
        from bench_crossing import old_driver
        old_lib = old_driver(a.old)
    olds, ratio_old = [], []
    for label, ctrl in CONTROLLERS.items():
        Simulator(1, ctrl, method=defaults.MC_METHOD, rtol=defaults.MC_RTOL, atol=defaults.MC_ATOL)  # compiled
        if a.old:
            use_driver(old_lib)
            t_old, e_old = study(ctrl, a.runs, None, a.T)
            olds.append((label, ctrl, t_old, STUDY_CPU[-1], e_old))
            use_driver(new_lib)
        t_thr, e = study(ctrl, a.runs, None, a.T)
        cpu_thr = STUDY_CPU[-1]
        if a.old and not (e_old["success_probability"] == e["success_probability"]
                          and e_old["metrics"] == e["metrics"]):
            print(f"{label}: the old and the new integrator's studies differ", file=sys.stderr)
        t_dask, e2 = study(ctrl, a.runs, "local", a.T) if not a.no_dask else (math.nan, e)
        t_cv = cvodes_still(ctrl, a.runs, a.T)
        cpu_cv = STUDY_CPU[-1]
        same = (e["success_probability"] == e2["success_probability"] and e["metrics"] == e2["metrics"]
                if not a.no_dask else "-")
        rows.append((label, ctrl, t_thr, t_dask, t_cv, e, same, cpu_thr, cpu_cv))
        print(f"{label} {ctrl}: threads {t_thr:.1f} s, Dask {t_dask:.1f} s, CVODES still water {t_cv:.1f} s",
              file=sys.stderr)
        if a.ratio_runs == a.runs:  # the study above is the ratio's
            ratio.append((t_thr, t_cv, cpu_thr, cpu_cv))
            if a.old:
                ratio_old.append((olds[-1][2], olds[-1][3]))
        elif a.ratio_runs:
            if a.old:
                use_driver(old_lib)
                w_old = study(ctrl, a.ratio_runs, None, a.T)[0]
                ratio_old.append((w_old, STUDY_CPU[-1]))
                use_driver(new_lib)
            w_sea = study(ctrl, a.ratio_runs, None, a.T)[0]
            c_sea = STUDY_CPU[-1]
            ratio.append((w_sea, cvodes_still(ctrl, a.ratio_runs, a.T), c_sea, STUDY_CPU[-1]))
        floors[label] = floor(ctrl, a.T)
        print(f"{label} floor: {floors[label][1]}", file=sys.stderr)
    lines = ["# Monte-Carlo at sea: benchmark", "",
             f"`python bench/bench_sea.py` ({platform.processor() or platform.machine()}, 2 cores). C2, n = 1, "
             f"{a.runs} runs per study, each integrated to T = {a.T:g} s in a JONSWAP sea (Hs 2 m, Tp 8 s, "
             f"gamma 3.3; run k realised from seed 1 + k) with a 0.3 m/s current, {defaults.MC_METHOD} at the study accuracy "
             f"(rtol {defaults.MC_RTOL:g}, atol {defaults.MC_ATOL:g}), fresh results store each. CVODES: "
             f"casadi.integrator('cvodes') from Python on the same SX loop, {a.runs} still-water runs from w0 = (3, 3, 3, "
             f"3) (deg, deg/s) to the same T at the same tolerances (the issue's reference, a plain loop; it has no "
             f"sea). Target: <= 20 s per study.", "",
             "| controller | study on threads [s] | its CPU [s] | CPU / 2 cores [s] | on Dask, 2 workers [s] | "
             "CVODES still water [s] | its CPU [s] | threads / CVODES | success | runs/s (threads) | Dask = threads |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    by_ctrl = {r[1]: r for r in rows}
    for label, ctrl, t_thr, t_dask, t_cv, e, same, cpu_thr, cpu_cv in rows:
        lines.append(f"| {label} ({ctrl}) | {t_thr:.1f} | {cpu_thr:.1f} | {cpu_thr / 2:.1f} | {t_dask:.1f} | "
                     f"{t_cv:.1f} | {cpu_cv:.1f} | {t_thr / t_cv:.2f} | {100 * e['success_probability']:.1f} % | "
                     f"{a.runs / t_thr:.0f} | {same} |")
    for label, ctrl, t_old, cpu_old, e_old in olds:
        same = e_old["success_probability"] == by_ctrl[ctrl][5]["success_probability"] and \
            e_old["metrics"] == by_ctrl[ctrl][5]["metrics"]
        lines.append(f"| {label} ({ctrl}), {a.old}'s integrator | {t_old:.1f} | {cpu_old:.1f} | {cpu_old / 2:.1f} "
                     f"| - | - | - | - | {100 * e_old['success_probability']:.1f} % | {a.runs / t_old:.0f} | "
                     f"{'same study' if same else 'DIFFERENT study'} |")
    lines += ["", f"Load average at the start: {load0:.1f} (2 cores; other work shares them: the absolute times "
              f"stretch with it, the ratios of one run less).", ""]
    if ratio:
        sea, still, c_sea, c_still = (sum(r[i] for r in ratio) for i in range(4))
        lines.append(f"- {a.ratio_runs} sea runs x 2 controllers: {sea:.1f} s against the CVODES loop's {still:.1f} s "
                     f"over {a.ratio_runs} still-water runs of each: {sea / still:.2f}x (target <= 1.5x); "
                     f"CPU {c_sea:.1f} s "
                     f"against {c_still:.1f} s ({c_sea / c_still:.2f}x; the CVODES loop runs on one thread)")
        if ratio_old:
            w_old, c_old = (sum(r[i] for r in ratio_old) for i in range(2))
            lines.append(f"- the same on {a.old}'s integrator, side by side: {w_old:.1f} s ({w_old / still:.2f}x), CPU "
                         f"{c_old:.1f} s ({c_old / c_still:.2f}x); this tree's / {a.old}'s: {sea / w_old:.2f} wall, "
                         f"{c_sea / c_old:.2f} CPU")
    by_label = {r[0]: r for r in rows}
    for label, (cpu, text) in floors.items():
        lines.append(f"- Floor of {label}'s study, the loop functions alone: {text}; x {a.runs} runs / 2 cores = "
                     f"{cpu * a.runs / 2:.1f} s (its study above: {by_label[label][2]:.1f} s wall, "
                     f"{by_label[label][7]:.1f} s CPU; target for A <= 20 s)")
    Path(a.out).write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
