"""python -m tuvgen.idmax with the thread CPU time of its parts counted: where Table 5.1's CPU goes besides the
engine's C calls (bench/idmax_engine_cpu.py counts those alone; this splits "the rest").

Usage: python bench/idmax_python_cpu.py IDMAX-ARGS...   (tuvgen.idmax's output on stdout; on stderr one line per
       part, "seconds  part", largest first)

Each part's time is exclusive (time.thread_time() in the thread that runs it, minus the parts it calls), so the
lines add up to the process's CPU time after start-up ("other": the searches' own logic, the output, thread hand-
overs, what no part names). Two clock reads a call (~1 us); nothing else changes. E.g. Table 5.1 at 620ee89 (load
1.7): the engine's calls 29.4 s, tails 1.6, record.result 1.5, Store.put_many 1.0, _run_adaptive's own 0.9, the
others 0.5 or less each (BENCHMARKS_STUDIES.md).
"""
from __future__ import annotations

import collections
import importlib
import sys
import threading
import time


def main(argv):
    from tuvgen.cli.entry import tool_process
    tool_process()  # as `python -m tuvgen.idmax` starts (single-threaded BLAS, freed memory kept)
    from tuvgen.idmax import main as idmax
    from tuvgen.loop import adaptive, engine
    from tuvgen.studies import executor as ex
    from tuvgen.studies import idmax as idm
    from tuvgen.studies import store as stm
    sm = importlib.import_module("tuvgen.loop.simulate")  # (tuvgen.loop.simulate the module, not the function)
    got, lock, tl = collections.Counter(), threading.Lock(), threading.local()

    def timed(obj, name, part):
        fn = getattr(obj, name)

        def wrapper(*a, **k):
            stack = tl.__dict__.setdefault("stack", [])
            stack.append(0.0)
            t = time.thread_time()
            try:
                return fn(*a, **k)
            finally:
                dt = time.thread_time() - t
                inner = stack.pop()
                if stack:
                    stack[-1] += dt
                with lock:
                    got[part] += dt - inner
        setattr(obj, name, wrapper)
    for obj, name, part in (
            (adaptive.NativeLoop, "integrate", "engine's calls (C and NativeLoop.integrate's Python)"),
            (engine.Simulator, "predict_tail", "linear tails"),
            (engine.Simulator, "_run_adaptive", "Simulator._run_adaptive's own"),
            (engine.Simulator, "run_many", "Simulator.run_many's own"),
            (engine.Simulator, "_start", "Simulator._start (the runs' first-call starts)"),
            (sm, "result", "record.result (scan, classify, SimResult)"),
            (sm, "simulate_batch", "simulate_batch's own (checks, inputs, post's glue)"),
            (sm, "plan", "simulate.plan (a loop's checks and shared parts, once a loop)"),
            (sm, "run_plan", "simulate.run_plan's own (a batch's inputs, jobs, post's glue)"),
            (ex, "_summarise", "executor._summarise"), (ex, "run_batch", "executor.run_batch's own"),
            (ex, "simulate_specs", "executor.simulate_specs's own"),
            (ex, "_setup_for", "executor._setup_for (designs)"),
            (stm.Store, "put_many", "Store.put_many"), (stm.Store, "claim", "Store.claim"),
            (stm.Store, "get_many", "Store.get_many"), (stm.Store, "release", "Store.release"),
            (ex.Executor, "run", "Executor.run's own (keys)"), (ex.Executor, "_compute", "Executor._compute's own"),
            (idm, "depth_range", "idmax.depth_range")):
        timed(obj, name, part)
    t = time.process_time()
    try:
        return idmax(argv)
    finally:
        total = time.process_time() - t
        for part, v in sorted(got.items(), key=lambda kv: -kv[1]):
            print(f"{v:7.2f} s  {part}", file=sys.stderr)
        print(f"{total - sum(got.values()):7.2f} s  other", file=sys.stderr)
        print(f"{total:7.2f} s  the process's CPU after start-up", file=sys.stderr)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
