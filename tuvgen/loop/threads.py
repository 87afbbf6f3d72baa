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
from typing import NamedTuple

import numpy as np

# A run's result is made after its batch when its record has at most this many samples (50 s at 20 ms: e.g. a
# study's run ended by its linear tail); run_then_post says why.
POST_LATER = 2500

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


_TUNED: list = []  # [the process whose allocator keep_freed_memory set]


def keep_freed_memory() -> None:
    """Once per process (Linux, glibc): arrays up to 32 MB from the heap, and up to 256 MB of freed heap kept for
    the next (mallopt M_MMAP_THRESHOLD, M_TRIM_THRESHOLD). Why (issue 24): each run's record is two arrays of a
    whole horizon's rows (1.7 + 2.7 MB for 300 s), which glibc maps afresh and unmaps again per run: with two
    threads each unmap costs TLB shootdowns and each touched page a fault (measured: a batch of 16 such records
    1.6 ms -> 0.25 ms to make, fill 500 rows and free; Table 5.1's level, engine and the rest, 5-15 % less CPU).
    The numbers computed are the same; what changes is that freed memory is reused instead of given back.
    Process-wide: the tools' entry points call it (tuvgen.cli.entry.tool_process), the library never does (a
    Dask worker's nanny, e.g., sets MALLOC_TRIM_THRESHOLD_ so that freed memory goes back to the OS); a process
    whose environment sets glibc's own MALLOC_MMAP_THRESHOLD_ or MALLOC_TRIM_THRESHOLD_ keeps its choice."""
    if (_TUNED and _TUNED[0] == os.getpid()) or any(v in os.environ for v in ("MALLOC_MMAP_THRESHOLD_",
                                                                             "MALLOC_TRIM_THRESHOLD_")):
        return
    _TUNED[:] = [os.getpid()]
    try:
        import ctypes
        libc = ctypes.CDLL(None)
        if hasattr(libc, "mallopt") and hasattr(libc, "gnu_get_libc_version"):  # glibc's (another libc: as it is)
            libc.mallopt(-3, 32 << 20)  # M_MMAP_THRESHOLD
            libc.mallopt(-1, 256 << 20)  # M_TRIM_THRESHOLD
    except (OSError, AttributeError):
        pass


def run_then_post(run, post, n: int, workers: int) -> list:
    """[post(i, *run(i)) for i in range(n)] (post None: the runs' own outputs), the runs on `workers` threads of the
    kept pool (1: in line). post is applied in the worker to a run whose record (run(i)[0], samples last) has more
    than POST_LATER samples, and to the others one after another once every run is done, in index order.

    Why (issue 24): right after a run's C call the interpreter's code and data are out of the caches, so making a
    short run's result there cost 3-4x its Python (measured: a 3 ms C call before each ~9 us of Python made it
    ~32 us); a batch's short results made one after another keep them in. A long record's result is made in the
    worker: its C pass lets the GIL go (both cores work), and a 431 s run's ~3.6 MB record is not held for the
    batch: a short record is copied out of its horizon-long buffer (integrate's), which is freed at once."""
    if post is None:
        return [run(i) for i in range(n)] if workers == 1 or n == 1 else run_threaded(run, n, workers)

    def work(i):
        out = run(i)
        if np.shape(out[0])[-1] > POST_LATER:
            return post(i, *out)
        return _Later(tuple(_own(a) for a in out[:2]) + tuple(out[2:]))
    got = [work(i) for i in range(n)] if workers == 1 or n == 1 else run_threaded(work, n, workers)
    return [post(i, *r.out) if type(r) is _Later else r for i, r in enumerate(got)]


def _own(a):
    """a itself, or a copy of it (its layout kept) when it is a view of an array more than twice its size: a short
    run's record rows in a buffer sized for the whole horizon (~4.4 MB at 300 s), which the copy lets go."""
    base = getattr(a, "base", None)
    return np.array(a) if base is not None and getattr(base, "nbytes", 0) > 2 * a.nbytes else a


class _Later(NamedTuple):
    out: tuple  # a run's outputs, its result to be made after the batch (run_then_post)
