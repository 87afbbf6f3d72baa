"""The thread pool a batch of runs shares (Simulator.run_many): the compiled calls release the GIL, so a batch's runs
go side by side on the cores.

Why a kept pool (issue 24): a study's level is a batch of 16 runs, and starting a pool's threads anew for each
handed the GIL over per thread start against the other search's threads; each thread takes the next run until
none is left, so a batch costs one hand-over per thread instead of one future per run."""
from __future__ import annotations

import itertools
import os
import threading
from concurrent.futures import ThreadPoolExecutor

_POOLS: dict = {}  # (process, threads) -> the batches' thread pool
_POOLS_LOCK = threading.Lock()


def pool(workers: int) -> ThreadPoolExecutor:
    """A pool of `workers` threads kept for this process's batches. Its tasks never wait on the pool themselves
    (a task is runs of one batch), so batches of several callers share it; keyed by the process too (a forked
    child starts its own)."""
    key = (os.getpid(), workers)
    with _POOLS_LOCK:
        if key not in _POOLS:
            _POOLS[key] = ThreadPoolExecutor(workers, thread_name_prefix=f"tuvgen-runs-{workers}")
        return _POOLS[key]


def run_threaded(work, n: int, workers: int) -> list:
    """[work(0), ..., work(n - 1)] on min(workers, n) threads of the kept pool, in order; an exception of a run is
    raised here (after every thread has stopped taking runs), and one while waiting (an interrupt) stops the
    threads taking runs."""
    out, nxt = [None] * n, itertools.count()
    failed = []

    def drain():
        for i in nxt:  # next() of a count is atomic under the GIL
            if i >= n or failed:
                return
            try:
                out[i] = work(i)
            except BaseException as exc:
                failed.append(exc)
                raise
    if threading.current_thread().name.startswith("tuvgen-runs-"):  # a run's own batch: inline (the pool's
        return [work(i) for i in range(n)]                             # threads would wait on themselves)
    k = min(workers, n)
    futs = []
    try:
        # the pool is keyed by `workers`, not by k: a study's last, smaller batches share it (one pool per size
        # would keep ~workers^2 / 2 idle threads on a many-core machine)
        futs += [pool(workers).submit(drain) for _ in range(k)]
        for f in futs:
            f.exception()  # wait for each
    except BaseException as exc:  # e.g. Ctrl-C while waiting: the threads take no further run
        failed.append(exc)
        raise
    if failed:
        raise failed[0]
    return out
