"""python -m tuvgen.idmax with the thread CPU time of the engine's C calls counted (bench_studies.py --table-only: the
measured floor of Table 5.1, the engine's runs alone on the 2 cores).

Usage: python bench/idmax_engine_cpu.py IDMAX-ARGS...   (tuvgen.idmax's output on stdout; on stderr a last line
       {"engine_cpu_s": .., "engine_calls": .., "tail_cpu_s": .., "tails": ..})

Each of the adaptive engine's calls (tuvgen.loop.adaptive.NativeLoop.integrate: one C call a run, and its
arguments' few microseconds of Python) and each linear tail (Simulator.predict_tail) is timed by
time.thread_time() in the thread that makes it: two clock reads a call (~1 us), nothing else changes.
"""
from __future__ import annotations

import json
import sys
import threading
import time


def main(argv):
    from tuvgen.cli.entry import tool_process
    tool_process()  # as `python -m tuvgen.idmax` starts (single-threaded BLAS, freed memory kept)
    from tuvgen.idmax import main as idmax
    from tuvgen.loop import adaptive, engine
    got = {"engine_cpu_s": 0.0, "engine_calls": 0, "tail_cpu_s": 0.0, "tails": 0}
    lock = threading.Lock()

    def timed(fn, cpu, calls):
        def wrapper(*a, **k):
            t = time.thread_time()
            try:
                return fn(*a, **k)
            finally:
                dt = time.thread_time() - t
                with lock:
                    got[cpu] += dt
                    got[calls] += 1
        return wrapper
    adaptive.NativeLoop.integrate = timed(adaptive.NativeLoop.integrate, "engine_cpu_s", "engine_calls")
    engine.Simulator.predict_tail = timed(engine.Simulator.predict_tail, "tail_cpu_s", "tails")
    try:
        return idmax(argv)
    finally:
        print(json.dumps(got), file=sys.stderr)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
