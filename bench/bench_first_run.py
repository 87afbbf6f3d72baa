"""Benchmark of the long cable's first run (issue 24, item 2): `simulate --n N --cable crossflow,distributed
--controller lqi-hgo --T 20` from an empty compile cache (derivation, compiles and run: the wall time before the
result), for each N, with the quick first build (the default: large sources at -O0 in front, the optimised level
behind, tuvgen.model.ccache.compile_library) and, with --old, without it (TUVGEN_QUICK_BUILD=0: everything at its
optimised level in front, as before). Then, on the warm cache, the run time of one 431 s n = N run on the optimised
library and on the quick one (the price of a run made before the background build is done). Each first run waits
for its background build to end before the next starts (it would load the machine).

Usage: python bench/bench_first_run.py [--n 1,20] [--old 20] [--out BENCHMARKS_FIRST_RUN.md]
"""
from __future__ import annotations

import argparse
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CABLE = "crossflow,distributed"


def first_run(n: int, quick: bool, cache: Path) -> tuple[float, str]:
    """Wall time [s] of one simulate run in a fresh cache, and its stderr's stage lines."""
    env = dict(os.environ, TUVGEN_CACHE=str(cache), TUVGEN_STORE=str(cache / "r.sqlite"), PYTHONPATH=str(ROOT),
               TUVGEN_QUICK_BUILD="1" if quick else "0")
    t = time.perf_counter()
    r = subprocess.run([sys.executable, "-m", "tuvgen.simulate", "--n", str(n), "--cable", CABLE, "--controller",
                        "lqi-hgo", "--T", "20"], env=env, capture_output=True, text=True, cwd=ROOT)
    dt = time.perf_counter() - t
    if r.returncode != 0:
        raise SystemExit(f"simulate failed: {r.stderr[-400:]}")
    deadline = time.monotonic() + 900  # the background build (quick) must end before anything else is timed
    while time.monotonic() < deadline and any(_busy(p) for p in cache.glob("*.so.lock")):
        time.sleep(1.0)
    return dt, r.stdout.splitlines()[0][:100]


def _busy(lock: Path) -> bool:
    import fcntl
    with open(lock) as fh:
        try:
            fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            return True
        fcntl.flock(fh, fcntl.LOCK_UN)
    return False


def warm_runs(n: int, cache: Path) -> dict:
    """Seconds of one 431 s run (best of 3) on the optimised and on the quick (-O0) build of the loop."""
    code = f"""
import json, time, numpy as np
from tuvgen.loop import Simulator, setup, simulate
from tuvgen.loop.adaptive import NativeLoop
from tuvgen.model import params
from tuvgen.model.state import attitude_index, state_size
sim, ls = Simulator({n}, "lqi-hgo", cable="{CABLE}"), setup(params.case("C2"), {n}, "lqi-hgo", cable="{CABLE}")
w0 = np.radians([-0.5, 0.5, 0.5, 0.5])
out = {{}}
for name, native in (("optimised", sim.native),
                     ("quick", NativeLoop(sim.rhs, sim.ns, attitude_index({n}), state_size({n}), sim.samples, "-O0"))):
    sim.native = native
    best = 1e9
    for _ in range(3):
        t = time.perf_counter(); r = simulate(sim, ls, w0, 431.0); best = min(best, time.perf_counter() - t)
    out[name] = (best, r.integration["steps"], r.x[-1].tolist())
print(json.dumps(out))
"""
    env = dict(os.environ, TUVGEN_CACHE=str(cache), TUVGEN_STORE=str(cache / "r.sqlite"), PYTHONPATH=str(ROOT),
               TUVGEN_QUICK_BUILD="0")
    r = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, cwd=ROOT)
    if r.returncode != 0:
        raise SystemExit(f"warm run failed: {r.stderr[-400:]}")
    import json
    return json.loads(r.stdout.strip().splitlines()[-1])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--n", default="1,20")
    ap.add_argument("--old", default="20", help="orders also run without the quick build ('' for none)")
    ap.add_argument("--out", default=str(ROOT / "BENCHMARKS_FIRST_RUN.md"))
    a = ap.parse_args(argv)
    orders = [int(v) for v in a.n.split(",")]
    old = [int(v) for v in a.old.split(",") if v]
    rows, caches = [], {}
    with tempfile.TemporaryDirectory(prefix="tuvgen-first-") as d:
        for n in orders:
            for quick in ([True, False] if n in old else [True]):
                cache = Path(d) / f"n{n}-{'quick' if quick else 'old'}"
                cache.mkdir(mode=0o700)
                load = os.getloadavg()[0]
                dt, first = first_run(n, quick, cache)
                rows.append((n, quick, dt, load))
                caches.setdefault(n, cache)
                print(f"n = {n} {'quick' if quick else 'old'}: {dt:.1f} s (load {load:.1f}) {first}", flush=True)
        warm = {n: warm_runs(n, caches[n]) for n in orders if n == max(orders)}
    base = next(dt for n, q, dt, _ in rows if n == min(orders) and q)
    lines = ["# The long cable's first run", "",
             f"`python bench/bench_first_run.py --n {a.n} --old {a.old}` ({platform.machine()}, "
             f"{os.cpu_count()} cores shared with other work: the load average at each start is given): "
             f"`simulate --n N --cable {CABLE} --controller lqi-hgo --T 20` from an empty cache (derivation, every "
             f"compile, the run), wall time to the result.", "",
             "| n | first build | first run [s] | / n = %d | load |" % min(orders), "|---|---|---|---|---|"]
    lines += [f"| {n} | {'default (sources >= 1 MB: -O0 in front, -O1 behind)' if q else 'TUVGEN_QUICK_BUILD=0 (as before)'} | {dt:.1f} | "
              f"{dt / base:.1f} | {ld:.1f} |" for n, q, dt, ld in rows]
    for n, w in warm.items():
        (to, so, xo), (tq, sq, xq) = w["optimised"], w["quick"]
        lines += ["", f"One 431 s run of n = {n} on the warm cache (best of 3): optimised library {to:.3f} s, quick "
                      f"(-O0) library {tq:.3f} s ({tq / to:.1f}x); {so} and {sq} steps, final states "
                      f"{'bit-identical' if xo == xq else 'different'}."]
    Path(a.out).write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
