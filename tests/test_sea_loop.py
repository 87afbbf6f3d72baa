"""The sea in the closed loop: the tow point's heave as the adaptive engine's signal, a steady current as the
plant's parameters, and the metrics of a run at sea.

References: DOP853 (rtol 1e-10) on the same compiled loop with the heave evaluated exactly (sum of harmonics)
at every call; the run without a heave; the metrics recomputed from the samples by hand.
"""
from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from tuvgen.errors import ParameterError
from tuvgen.loop import Simulator, setup, simulate
from tuvgen.loop.result import Status
from tuvgen.loop.setup import initial_state
from tuvgen.loop.vectors import ENVIRONMENT
from tuvgen.model import params
from tuvgen.sea import Current, Heave, realise_sea, regular_heave

C2 = params.case("C2")


@pytest.fixture(scope="module")
def kalman():
    return Simulator(1, "lqi-kalman"), setup(C2, 1, "lqi-kalman")


def test_heave_run_agrees_with_dop853_on_the_exact_signal(kalman):
    """The interpolated heave (quintic Hermite nodes, steps crossing them, the signal's df/dt share in the
    Jacobian) against DOP853 with z0, z0dot, z0ddot from the sum of harmonics at every evaluation."""
    sim, ls = kalman
    hv = realise_sea(2.0, 8.0, seed=3, n=40).with_build_up(16.0)
    T = 40.0
    res = simulate(sim, ls, np.zeros(4), T, heave=hv)
    f = sim.native.compiled("f")
    pp, pc = ls.plant_params.vector(), ls.design_params.vector()
    i = ENVIRONMENT.slice("z0").start

    def rhs(t, s):
        e = ls.e.copy()
        e[i:i + 3] = hv.derivatives(t)  # z0, z0dot, z0ddot
        return f(s, t, pp, pc, ls.c, e)[0].ravel()
    ref = solve_ivp(rhs, (0, T), initial_state(ls, np.zeros(4)), method="DOP853", rtol=1e-10, atol=1e-12,
                    t_eval=res.t)
    scale = np.max(np.abs(ref.y[:4].T - ref.y[:4, :1].T), axis=0)
    assert res.status is Status.HELD
    assert np.max(np.abs(res.x - ref.y[:4].T) / scale) < 1e-4
    # the metrics are those of the sea at full strength (after the 16 s build-up), from the samples
    late = res.t >= 16.0 - 1e-9
    dz = res.y[late, 0] - ls.depth
    assert res.metrics["metrics_from_s"] == 16.0
    assert res.metrics["depth_error_rms_m"] == pytest.approx(float(np.sqrt(np.mean(dz ** 2))), rel=1e-12)
    assert res.metrics["tow_tension_max_N"] == pytest.approx(float(np.max(res.tension[late, 0])), rel=1e-12)


def test_a_heave_record_drives_the_loop_as_the_heave_it_samples(kalman):
    """A measured record (tuvgen.sea.waves.HeaveRecord: an irregular sea sampled at 10 Hz, spline-interpolated)
    against the sum of harmonics it samples, in the closed loop: states within 1e-4 of each excursion."""
    from tuvgen.sea.waves import HeaveRecord
    sim, ls = kalman
    hv = realise_sea(2.0, 8.0, seed=5, n=40)
    t = np.arange(0.0, 61.0, 0.1)
    rec = HeaveRecord(t, hv.z0(t), 16.0)
    T = 60.0
    a = simulate(sim, ls, np.zeros(4), T, heave=hv.with_build_up(16.0))
    b = simulate(sim, ls, np.zeros(4), T, heave=rec)
    scale = np.max(np.abs(a.x - a.x[:1]), axis=0)
    assert a.status is b.status is Status.HELD and np.all(scale > 0)
    assert np.max(np.abs(a.x - b.x) / scale) < 1e-4
    assert b.inputs["heave"]["samples"] == t.size


def test_zero_heave_and_zero_current_reproduce_still_water_exactly(kalman):
    sim, ls = kalman
    w0 = np.radians([0.3, -0.3, 0.2, 0.2])
    a = simulate(sim, ls, w0, 60.0)
    b = simulate(sim, ls, w0, 60.0, heave=regular_heave(0.0, 8.0))
    assert np.array_equal(a.x, b.x)  # a still heave takes the steady path: the run is today's, bit for bit
    # and the signal path itself (nodes, the interpolant in C, the signal's df/dt share) with a heave too small
    # to move anything (1e-200 m) leaves the run where it was, to the integrator's accuracy
    from tuvgen.loop.adaptive import environment_signal
    w = realise_sea(2.0, 8.0, seed=1, n=40).w
    small = Heave(np.full(40, 1e-200), w, np.zeros(40), 16.0)
    tiny = simulate(sim, ls, w0, 60.0, heave=small)
    assert environment_signal(60.0, small) is not None  # it does take the signal path (steps cross its nodes)
    scale = np.max(np.abs(a.x - a.x[-1]), axis=0)
    assert np.max(np.abs(tiny.x - a.x) / scale) < 1e-5
    # a zero current is the plant's parameters unchanged (Params.perturbed keeps c0 = c1 = 0)
    pz = C2.perturbed(current=Current(0.0, 0.0))
    assert np.array_equal(pz.vector(), C2.vector())


def test_a_steady_current_is_the_plants_and_moves_its_equilibrium(kalman):
    """The plant in a 0.3 m/s current settles at its own equilibrium (integral action: at the target depth),
    with the tension of a slower tow (the relative flow is v0 - c0)."""
    sim, ls = kalman
    wet = setup(C2, 1, "lqi-kalman", plant=C2.perturbed(current=Current(0.3)))
    r = simulate(sim, wet, np.zeros(4), None)
    assert r.success and r.y[-1, 0] == pytest.approx(ls.depth, abs=1e-6)
    still = simulate(sim, ls, np.zeros(4), 10.0)
    assert r.tension[-1, 0] < still.tension[-1, 0]
    assert r.inputs["current"] == {"c0": 0.3, "c1": 0.0}


def test_heave_needs_the_adaptive_engine_and_full_integration(kalman):
    _, ls = kalman
    with pytest.raises(ParameterError, match="error-controlled"):
        simulate(Simulator(1, "lqi-kalman", method="rk4"), ls, np.zeros(4), 10.0, heave=regular_heave(1.0, 8.0))
    with pytest.raises(ParameterError, match="finish"):
        simulate(kalman[0], ls, np.zeros(4), 10.0, heave=regular_heave(1.0, 8.0), finish="predict")


def test_rough_sea_cli_prints_a_held_run_with_metrics(tmp_path):
    import json
    import subprocess
    import sys
    out = subprocess.run([sys.executable, "-m", "tuvgen.simulate", "--controller", "lqi-kalman", "--w0", "0,0,0,0",
                          "--current", "0.3", "--sea", "2:8", "--seed", "2", "--T", "60", "--format", "json"],
                         capture_output=True, text=True, check=True)
    d = json.loads(out.stdout)
    assert d["status"] == "held at sea" and d["sea"]["sea"] == {"Hs_m": 2.0, "Tp_s": 8.0, "gamma": 3.3}
    assert d["inputs"]["heave"]["harmonics"] == 200 and d["metrics"]["depth_error_rms_m"] > 0
