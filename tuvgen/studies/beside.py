"""A computation in a process of its own beside the caller's work (reproduce: the sections that leave a core idle)."""
from __future__ import annotations

from contextlib import contextmanager


@contextmanager
def beside(fn, *args):
    """A future of fn(*args) (a module-level function), computed in a fresh process (spawned: CasADi's symbolic
    graphs are not thread-safe, and the engine's sections build theirs meanwhile) while the block runs, so a
    section that needs neither the engine's store nor its threads takes the other core when they leave it idle;
    leaving the block early (an error, an interruption) ends that process."""
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor
    pool = ProcessPoolExecutor(max_workers=1, mp_context=multiprocessing.get_context("spawn"))
    fut = pool.submit(fn, *args)
    try:
        yield fut
    finally:
        if not fut.done():
            for proc in list((getattr(pool, "_processes", None) or {}).values()):
                proc.kill()
        pool.shutdown(wait=True, cancel_futures=True)
