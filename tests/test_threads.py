"""The batches' kept thread pool (tuvgen.loop.threads): results in order, one pool per process and size, and a
failing run raised with the other thread taking no further run."""
from __future__ import annotations

import threading
import time

import numpy as np
import pytest

from tuvgen.loop.threads import pool, run_threaded


def test_results_in_order_on_the_kept_threads():
    seen = set()

    def work(i):
        seen.add(threading.current_thread().name)
        time.sleep(0.001 * (i % 3))  # out of order finishes
        return i * i
    assert run_threaded(work, 40, 2) == [i * i for i in range(40)]
    assert run_threaded(work, 1, 2) == [0]
    assert pool(2) is pool(2) and all(name.startswith("tuvgen-runs-") for name in seen)


def test_a_failing_run_is_raised_and_stops_the_batch():
    started = []

    def work(i):
        started.append(i)
        if i == 3:
            raise ValueError("run 3 failed")
        time.sleep(0.005)
        return i
    with pytest.raises(ValueError, match="run 3 failed"):
        run_threaded(work, 200, 2)
    assert len(started) < 10  # each thread stops at its next run


def test_batches_of_every_size_share_one_pool_and_a_run_s_own_batch_runs_inline():
    """A study's smaller last batches do not each keep a pool of their own (threads would pile up on a
    many-core machine), and a batch started from inside a run finishes (inline) instead of waiting on the
    pool's own threads."""
    before = threading.active_count()
    for n in range(1, 9):
        assert run_threaded(lambda i: i, n, 4) == list(range(n))
    assert threading.active_count() - before <= 4

    def nested(i):
        return sum(run_threaded(lambda j: i * j, 3, 2))
    assert run_threaded(nested, 4, 2) == [3 * i for i in range(4)]


def test_short_records_are_posted_after_the_batch_in_order_and_long_ones_in_the_worker():
    """run_then_post: post(i, *run(i)) for every run, in order; a record of more than POST_LATER samples is posted
    on the worker's thread, the short ones after every run is done, on the caller's, in index order."""
    import numpy as np

    from tuvgen.loop.threads import POST_LATER, run_then_post
    sizes = [POST_LATER + 1 if i % 3 == 0 else 10 for i in range(12)]
    run = lambda i: (np.zeros((2, sizes[i])), i)
    where = []

    def post(i, rec, j):
        where.append((i, threading.current_thread().name))
        return (i, rec.shape[1], j)
    assert run_then_post(run, post, 12, 2) == [(i, sizes[i], i) for i in range(12)]
    late = [i for i, name in where if name == threading.current_thread().name]
    assert late == [i for i in range(12) if sizes[i] <= POST_LATER] == [i for i, _ in where[-len(late):]]
    assert all(name.startswith("tuvgen-runs-") for i, name in where if sizes[i] > POST_LATER)
    assert [r[1] for r in run_then_post(run, None, 12, 1)] == list(range(12))  # no post: the runs' own outputs


def test_a_deferred_short_record_lets_its_horizon_buffer_go():
    """run_then_post defers a short record's result (after the batch); the record, a view of a buffer sized for
    the whole horizon as integrate returns it, is deferred as a copy of its rows (the same values and layout), so
    the batch does not hold every run's horizon buffer; a record that fills its buffer is not copied."""
    from tuvgen.loop.threads import run_then_post
    bufs = {}

    def run(i):
        buf = np.arange(40000.0 * (i + 1), 40000.0 * (i + 1) + 15000 * 8).reshape(15000, 8)  # a 300 s horizon's rows
        bufs[i] = buf
        k = 500 if i % 2 else 15000
        return buf[:k].T, buf[:k, :3].T, None, {"i": i}
    got = run_then_post(run, lambda i, tr, sm, pr, info: (tr, sm, info["i"]), 4, 2)
    for i, (tr, sm, j) in enumerate(got):
        k = 500 if i % 2 else 15000
        assert j == i and np.array_equal(tr, bufs[i][:k].T) and np.array_equal(sm, bufs[i][:k, :3].T)
        assert tr.strides == bufs[i][:k].T.strides  # a copy keeps the view's (transposed) layout
        assert (tr.base is None or tr.base.nbytes <= 2 * tr.nbytes) if i % 2 else np.shares_memory(tr, bufs[i])


def test_the_allocator_setting_is_the_tools_and_yields_to_the_users(monkeypatch):
    """keep_freed_memory is process-wide: a batch (run_then_post) never makes it, a tool's entry
    (tuvgen.cli.entry.tool_process) does, and an environment that sets glibc's own thresholds keeps them."""
    from tuvgen.cli import common, entry
    from tuvgen.loop import threads
    calls = []
    monkeypatch.setattr(threads, "keep_freed_memory", lambda: calls.append(1))
    monkeypatch.setattr(common, "limit_blas_threads", lambda: None)  # this process's environment stays as it is
    assert threads.run_then_post(lambda i: (np.zeros((2, 3)), None), lambda i, a, b: i, 4, 2) == [0, 1, 2, 3]
    assert calls == []
    entry.tool_process()
    assert calls == [1]
    monkeypatch.undo()
    monkeypatch.setattr(threads, "_TUNED", [])
    monkeypatch.setenv("MALLOC_TRIM_THRESHOLD_", "65536")
    threads.keep_freed_memory()
    assert threads._TUNED == []
