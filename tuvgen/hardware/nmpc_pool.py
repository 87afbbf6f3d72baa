"""NMPC runs side by side: a pool of worker processes for batches with timing "ideal" (reproducible runs).

A run of the NMPC's loop (tuvgen.hardware.nmpc_loop) is Python over samples, one solve (CasADi's sqpmethod with
DAQP, ~20 ms) and one compiled sample each; the solver's calls hold the GIL, so threads would take turns and only
processes use both cores. With timing "measured" runs stay one at a time in the calling process (a run beside
another would measure its solve times slowed by it); with timing "ideal" every solve is taken as on time and a
run's result does not depend on where it ran (each run starts from a reset warm start; tests/test_nmpc_tail.py
checks the pool's results against the in-process ones).

Each worker builds the NMPC of a design once (nmpc_for's per-process cache) and loads the compiled sample once
(sampled_simulator's), and the pool lives as long as the calling process, so a study's batches pay the start once.
The workers are spawned, not forked: the calling process may have threads (the study executor's, the engine's pool),
and a fork copies their locks in whatever state they are in. As with every spawned pool, a script that calls it must
guard its top level with `if __name__ == "__main__":`.
"""
from __future__ import annotations

import atexit
import multiprocessing
import os
import threading
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool

_POOLS: dict[int, ProcessPoolExecutor] = {}  # one per size asked for (a study asks for one): never replaced while
_LOCK = threading.Lock()                     # another thread's batch may be using it


def default_workers() -> int:
    """Workers of an ideal-timing batch by default: the machine's cores."""
    return max(1, os.cpu_count() or 1)


def _pool(workers: int) -> ProcessPoolExecutor:
    """The process's pool of `workers` spawned workers (made on first use and kept)."""
    with _LOCK:
        if workers not in _POOLS:
            _POOLS[workers] = ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("spawn"))
        return _POOLS[workers]


def shutdown() -> None:
    """Stop the pools' workers (at exit, or to free them)."""
    with _LOCK:
        pools = list(_POOLS.values())
        _POOLS.clear()
    for p in pools:
        p.shutdown(wait=True, cancel_futures=True)


atexit.register(shutdown)


def _one(job):
    """In a worker: one run_nmpc with timing "ideal" (the NMPC and compiled sample built once per worker)."""
    from tuvgen.hardware.nmpc_loop import run_nmpc
    ls, hw, w0, T, kw = job
    return run_nmpc(ls, hw, w0, T, timing="ideal", **kw)


def run_batch(ls, hw, W0, T, per_run, workers: int) -> list:
    """run_nmpc(ls, hw, w0, T, timing="ideal", **kw) for each w0 of W0 (B, 4) [rad, rad/s] with kw = per_run[i]
    (the run's keywords: schedule, heave, gusts, on_slack, stop_on_failure, finish), on `workers` processes; the
    results in W0's order."""
    jobs = [(ls, hw, w, T, kw) for w, kw in zip(W0, per_run)]
    size = int(workers)  # one kept pool per size asked for (a map of fewer jobs than workers is fine)
    try:
        return list(_pool(size).map(_one, jobs))
    except BrokenProcessPool:  # a worker died (killed, out of memory): the next batch starts a new pool
        with _LOCK:
            _POOLS.pop(size, None)
        raise


__all__ = ["default_workers", "run_batch", "shutdown"]
