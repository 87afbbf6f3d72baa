"""Benchmark of the NMPC loop's linear tail (finish="predict", tuvgen.hardware.nmpc_tail) and its process pool.

On C2, n = 1, nmpc-kalman at 10 Hz (ideal sensors and wings, timing "ideal"), side by side in one run:

1. accuracy: from the smallest id_max pattern w0 = (0.5, 0.5, 0, 0) deg, x(T) at T = --T-ref s predicted against
   the full simulation, for the nominal plant and a perturbed one (hydro_scale 0.9, payload_scale 1.2: an offset
   the integral removes), with G's NMPC step the RTI from the frozen warm start (the tail's) and a cold solve to
   convergence (the alternative, Tail.law = "converged");
2. speed: one id_max-like run (the same w0) to T_default with finish "predict" against "simulate": the simulated
   run is timed to --sim-T s and its cost per sample extrapolated to T_default's samples (its cost per sample is
   one solve and one compiled sample throughout), or, with --full, simulated to T_default (~12 min);
3. the pool: --batch runs (the first id_max patterns) to --pool-T s with workers 1 and 2.

Usage: python bench/bench_nmpc_tail.py [--sections accuracy,speed,pool] [--T-ref 60] [--sim-T 100] [--full]
                                      [--batch 4] [--pool-T 20] [--out BENCHMARKS_NMPC_TAIL.md]
Timings are noisy (a shared machine; the load average is printed): compare the ratios within one run.
"""
from __future__ import annotations

import argparse
import os
import platform
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from tuvgen.hardware import nmpc_tail
from tuvgen.hardware.nmpc_loop import run_nmpc, run_nmpc_batch
from tuvgen.loop.setup import setup
from tuvgen.model.params import case
from tuvgen.studies.idmax import patterns

W_ID = np.radians([0.5, 0.5, 0.0, 0.0])


def timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - t0


def accuracy(T_ref: float) -> list[str]:
    C2 = case("C2")
    rows = [("| plant | G's step | predicted from [s] | evaluations of G | max abs(x_pred(T) - x_sim(T)) "
             "| verdict (sim / pred) | wall [s] (sim / pred) |"), "|---|---|---|---|---|---|---|"]
    perturbed = C2.perturbed(hydro_scale=0.9, payload_scale=1.2)
    for name, plant in (("nominal", None), ("hydro 0.9, payload 1.2", perturbed)):
        ls = setup(C2, 1, "nmpc-kalman", plant=plant)
        full, t_full = timed(lambda ls=ls: run_nmpc(ls, None, W_ID, T_ref, timing="ideal"))
        for law in ("rti", "converged"):
            nmpc_tail.Tail.law = law
            try:
                pred, t_pred = timed(lambda ls=ls: run_nmpc(ls, None, W_ID, T_ref, timing="ideal", finish="predict"))
            finally:
                nmpc_tail.Tail.law = "rti"
            tail = pred.nmpc["tail"]
            if tail["predicted_from_s"] is None:
                rows.append(f"| {name} | {law} | refused: {tail['attempts']} | | | | |")
                continue
            err = float(np.max(np.abs(np.array(tail["x_T"]) - full.x[-1])))
            rows.append(f"| {name} | {law} | {tail['predicted_from_s']:.1f} | {tail['evaluations']} | {err:.2e} | "
                        f"{full.status.value} / {pred.status.value} | {t_full:.1f} / {t_pred:.1f} |")
    return rows


def speed(sim_T: float, full_run: bool) -> list[str]:
    ls = setup(case("C2"), 1, "nmpc-kalman")
    T = ls.T_default
    pred, t_pred = timed(lambda: run_nmpc(ls, None, W_ID, T, timing="ideal", finish="predict"))
    if full_run:
        sim, t_sim = timed(lambda: run_nmpc(ls, None, W_ID, T, timing="ideal"))
        how, verdict = "simulated to T_default", f"{sim.status.value} / {pred.status.value}"
    else:
        sim, t_part = timed(lambda: run_nmpc(ls, None, W_ID, sim_T, timing="ideal"))
        per = t_part / (len(sim.t) - 1)
        t_sim = per * round(T * 10)
        how, verdict = (f"{per * 1e3:.1f} ms per sample over {sim_T:g} s, x {round(T * 10)} samples",
                        f"(not simulated) / {pred.status.value}")
    tail = pred.nmpc["tail"]
    return [("| T_default [s] | predict: wall [s] (predicted from, evaluations) | simulate: wall [s] | how | speed-up "
            "| verdict (simulate / predict) |"), "|---|---|---|---|---|---|",
            (f"| {T:.0f} | {t_pred:.1f} ({tail['predicted_from_s']:.1f} s, {tail['evaluations']}) | {t_sim:.0f} "
             f"| {how} | "
            f"{t_sim / t_pred:.0f}x | {verdict} |")]


def pool(batch: int, pool_T: float) -> list[str]:
    ls = setup(case("C2"), 1, "nmpc-kalman")
    W = np.radians(patterns(0.5, 0.5)[:batch])
    run_nmpc_batch(ls, W[:2], 0.5, timing="ideal", workers=2)  # the pool's start (spawn, imports): once a process
    one, t1 = timed(lambda: run_nmpc_batch(ls, W, pool_T, timing="ideal", workers=1))
    two, t2 = timed(lambda: run_nmpc_batch(ls, W, pool_T, timing="ideal", workers=2))
    same = all(np.array_equal(a.x, b.x) for a, b in zip(one, two))
    return ["| runs x T [s] | workers 1: wall [s] | workers 2: wall [s] | speed-up | results equal |",
            "|---|---|---|---|---|",
            f"| {batch} x {pool_T:g} | {t1:.1f} | {t2:.1f} | {t1 / t2:.2f}x | {same} |"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--T-ref", type=float, default=60.0, help="horizon of the accuracy runs [s] (default 60)")
    ap.add_argument("--sim-T", type=float, default=100.0, help="simulated part of the speed run [s] (default 100)")
    ap.add_argument("--full", action="store_true", help="simulate the speed run to T_default (~12 min)")
    ap.add_argument("--batch", type=int, default=4, help="runs in the pool's batch (default 4)")
    ap.add_argument("--pool-T", type=float, default=20.0, help="horizon of the pool's runs [s] (default 20)")
    ap.add_argument("--sections", default="accuracy,speed,pool", help="which of accuracy, speed, pool (default all)")
    ap.add_argument("--out", help="also append the tables to this markdown file")
    a = ap.parse_args()
    which = a.sections.split(",")
    out = [f"# NMPC linear tail and pool ({time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())})", "",
           (f"`python bench/bench_nmpc_tail.py --sections {a.sections} --T-ref {a.T_ref:g} --sim-T {a.sim_T:g}"
            f"{' --full' if a.full else ''} --batch {a.batch} --pool-T {a.pool_T:g}`; "
            f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores, load average at start "
            f"{os.getloadavg()[0]:.1f}"), ""]
    if "accuracy" in which:
        out += [f"## Accuracy of x(T) (C2, n = 1, nmpc-kalman, 10 Hz, w0 = (0.5, 0.5, 0, 0) deg, T = {a.T_ref:g} s)",
                "", *accuracy(a.T_ref), ""]
    if "speed" in which:
        out += ["## One id_max-like run to T_default", "", *speed(a.sim_T, a.full), ""]
    if "pool" in which:
        out += ["## Batch on worker processes (timing ideal)", "", *pool(a.batch, a.pool_T), ""]
    out.append(f"load average at end {os.getloadavg()[0]:.1f}")
    text = "\n".join(out) + "\n"
    print(text)
    if a.out:
        with open(a.out, "a") as f:
            f.write(text + "\n")


if __name__ == "__main__":
    main()
