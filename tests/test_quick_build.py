"""The quick first build of a large C source (tuvgen/model/ccache.py, issue 24): -O0 in front, the optimised level
behind, and the same numbers from both.

The long cable's closed loop (n = 20: 8 MB of C) takes minutes to compile at -O1 and seconds at -O0; its first
run is built at -O0 while the -O1 library is built in a background process. That is only right if the two builds
compute the same numbers: the same IEEE operations in the same order (no -ffast-math, no FMA contraction on
x86-64), so a whole closed-loop run must agree bit for bit (on another machine, to round-off).
"""
from __future__ import annotations

import os
import platform
import shutil
import time

import casadi as ca
import numpy as np
import pytest

from tuvgen.loop import Simulator, setup, simulate
from tuvgen.loop.adaptive import NativeLoop
from tuvgen.model import ccache, params
from tuvgen.model.state import attitude_index, state_size

pytestmark = pytest.mark.skipif(shutil.which(os.environ.get("CC", "cc")) is None, reason="needs a C compiler")
EXACT = platform.machine().lower() in ("x86_64", "amd64")


def test_a_run_on_the_quick_build_is_the_optimised_run(monkeypatch):
    """The C2 lqi-hgo loop (n = 1) compiled at -O0 and at -O2: a 431 s run from a deviation that makes the
    observer peak takes the same steps to the same states and inputs; and the engine moves to the optimised
    library once it is built."""
    sim, ls = Simulator(1, "lqi-hgo"), setup(params.case("C2"), 1, "lqi-hgo")
    w0 = np.radians([-0.5, 0.5, 0.5, 0.5])  # the CLI default: the observer peaks at 15 deg, the run converges
    a = simulate(sim, ls, w0, 431.0)
    optimised = sim.native
    quick = NativeLoop(sim.rhs, sim.ns, attitude_index(1), state_size(1), sim.samples, "-O0")
    sim.native = quick
    try:
        assert quick.lib_path != optimised.lib_path
        b = simulate(sim, ls, w0, 431.0)
        assert sim.native is quick  # no optimised build behind it: the quick one stays
        # once the optimised build behind a quick one is there, the engine takes it before the next run it looks
        # (it looks at most every 0.5 s, Simulator._upgrade_native: these runs take less; the look is made due)
        monkeypatch.setitem(ccache._upgrades, str(quick.lib_path), optimised.lib_path)
        sim._upgrade_due = 0.0
        c = simulate(sim, ls, w0, 431.0)
        assert sim.native.lib_path == optimised.lib_path
    finally:
        sim.native = optimised
    assert a.integration["steps"] == b.integration["steps"] == c.integration["steps"] > 100
    if EXACT:
        assert np.array_equal(a.x, b.x) and np.array_equal(a.u, b.u) and a.peak_attitude_deg == b.peak_attitude_deg
        assert np.array_equal(a.x, c.x)
    else:
        np.testing.assert_allclose(b.x, a.x, rtol=1e-10, atol=1e-13)


def test_a_large_source_is_built_quick_first_and_optimised_behind(tmp_path, monkeypatch):
    """A source at or above QUICK_BYTES (made small here) whose -O1 library is not cached: compile_library returns
    the -O0 library at once, the -O1 one appears from the background build, upgraded() hands it over, both give
    the function's value, and the next call returns the -O1 library itself; TUVGEN_QUICK_BUILD=0 builds -O1 in
    front."""
    monkeypatch.setenv("TUVGEN_CACHE", str(tmp_path / "cache"))
    monkeypatch.setenv("TUVGEN_BUILD_BEHIND", "1")  # the default (tests/conftest.py turns it off for the suite)
    monkeypatch.setattr(ccache, "QUICK_BYTES", 1)
    x = ca.SX.sym("x")
    F = ca.Function("tuvquick_fn", [x], [2 * ca.sin(x) + x ** 2])
    cg = ca.CodeGenerator("tuvquick_fn.c", {"with_header": False})
    cg.add(F)
    src = ccache.cache_source("tuvquick_fn", cg.dump())
    quick = ccache.compile_library(src, "-O1")
    assert quick == ccache.library_path(src, "-O0")
    best = ccache.library_path(src, "-O1")
    deadline = time.monotonic() + 60
    while ccache.upgraded(quick) is None and time.monotonic() < deadline:
        time.sleep(0.1)
    assert ccache.upgraded(quick) == best and best.is_file()
    from tuvgen.loop.cfunc import CFunction
    want = float(F(0.3))
    assert [float(CFunction(lib, "tuvquick_fn", F)(0.3)[0][0, 0]) for lib in (quick, best)] == [want, want]
    assert ccache.compile_library(src, "-O1") == best
    monkeypatch.setenv("TUVGEN_QUICK_BUILD", "0")
    cg2 = ca.CodeGenerator("tuvquick_fn2.c", {"with_header": False})
    cg2.add(ca.Function("tuvquick_fn2", [x], [x ** 3]))
    src2 = ccache.cache_source("tuvquick_fn2", cg2.dump())
    assert ccache.compile_library(src2, "-O1") == ccache.library_path(src2, "-O1")
    assert not ccache.library_path(src2, "-O0").exists()
    # TUVGEN_BUILD_BEHIND=0: the quick library is the only build (no process behind it, nothing to hand over)
    monkeypatch.setenv("TUVGEN_QUICK_BUILD", "1")
    monkeypatch.setenv("TUVGEN_BUILD_BEHIND", "0")
    cg3 = ca.CodeGenerator("tuvquick_fn3.c", {"with_header": False})
    cg3.add(ca.Function("tuvquick_fn3", [x], [x ** 4]))
    src3 = ccache.cache_source("tuvquick_fn3", cg3.dump())
    quick3 = ccache.compile_library(src3, "-O1")
    assert quick3 == ccache.library_path(src3, "-O0") and ccache.upgraded(quick3) is None
    time.sleep(1.0)  # a background build of this tiny source would be done by now
    assert not ccache.library_path(src3, "-O1").exists() and not list((tmp_path / "cache").glob(".tmp-*"))
