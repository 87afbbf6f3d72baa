"""Slow gusts of the current (tuvgen.sea.Gusts) as the adaptive engine's gust channel.

References: the run without gusts (bit for bit, for gusts of zero RMS); the plant in the steady current
c0 + g (a constant gust: the derivation's Galilean check on the loop, to 1e-9 at a tight tolerance); SciPy's
DOP853 at rtol 1e-10 on the same compiled loop with e's gust (and heave) slots filled exactly at every
evaluation, to the 1e-4 of the heave's test (tests/test_sea_loop.py); the realisation's statistics over many
seeds (the RMS within four standard errors) and the first-order Gauss-Markov spectrum's median at the period.
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from tuvgen.errors import ParameterError
from tuvgen.loop import Simulator, setup, simulate, simulate_batch
from tuvgen.loop.result import Status
from tuvgen.loop.setup import initial_state
from tuvgen.loop.vectors import signal_slot
from tuvgen.model import params
from tuvgen.sea import Current, Gusts, realise_sea

C2 = params.case("C2")
W0 = np.radians([0.5, -0.5, 0.3, 0.3])
# fast for gusts (12-120 s, 0.3 m/s RMS) so that 40 s of a run see them move
QUICK = dict(rms=0.3, period=38.0, band=(12.0, 120.0), seed=4, build_up=10.0)


@pytest.fixture(scope="module")
def kalman():
    return Simulator(1, "lqi-kalman"), setup(C2, 1, "lqi-kalman")


def constant(g0: float) -> Gusts:
    """A gust that stays at g0 [m/s]: one harmonic of frequency 0 (the dataclass's realisation replaced)."""
    g = Gusts(abs(g0))
    for k, v in (("a", [g0]), ("w", [0.0]), ("phi", [0.0])):
        object.__setattr__(g, k, np.array(v))
    return g


def test_gusts_of_zero_rms_reproduce_the_run_without_bit_for_bit(kalman):
    sim, ls = kalman
    a = simulate(sim, ls, W0, 60.0)
    b = simulate(sim, ls, W0, 60.0, gusts=Gusts(0.0, seed=3))
    for k in ("t", "x", "x_hat", "u", "y", "tension"):
        assert np.array_equal(getattr(a, k), getattr(b, k)), k
    assert b.inputs["gusts"] == Gusts(0.0, seed=3).describe() and a.inputs["gusts"] is None
    # the gust channel itself (nodes, the interpolant, its df/dt share) with gusts too small to matter (1e-100 m/s)
    tiny = simulate(sim, ls, W0, 60.0, gusts=Gusts(1e-100, seed=3))
    scale = np.max(np.abs(a.x - a.x[-1]), axis=0)
    from tuvgen.loop.adaptive import environment_signal
    assert environment_signal(60.0, None, Gusts(1e-100, seed=3)) is not None  # it does take the signal path
    assert np.max(np.abs(tiny.x - a.x) / scale) < 1e-5


def test_a_constant_gust_is_the_steady_current_c0_plus_g(kalman):
    """c0 = 0 plus a gust held at 0.15 m/s is the plant in a steady 0.15 m/s current (same start, same loop):
    the gust reaches the plant's c0 and nothing else."""
    _, ls = kalman
    sim = Simulator(1, "lqi-kalman", rtol=1e-10, atol=1e-12)
    wet = setup(C2, 1, "lqi-kalman", plant=C2.perturbed(current=Current(0.15)))
    a = simulate(sim, ls, W0, 60.0, gusts=constant(0.15), x_plant=wet.plant_eq)
    b = simulate(sim, wet, W0, 60.0)
    assert a.t.shape == b.t.shape and np.max(np.abs(a.t - b.t)) < 1e-12
    assert np.max(np.abs(a.x - b.x)) < 1e-9 < 0.1 * np.max(np.abs(b.x - b.x[-1]))
    assert np.max(np.abs(a.tension - b.tension)) < 1e-9 * np.max(b.tension)
    assert np.max(np.abs(a.u - b.u)) < 1e-9


@pytest.mark.parametrize("with_heave", [False, True])
def test_a_gusty_run_agrees_with_dop853_on_the_exact_signal(kalman, with_heave):
    """The gust alone (one channel) and with the heave (two channels on one node grid) against DOP853 with
    e's slots from Gusts.derivatives and the sum of harmonics at every evaluation; with the exact df/dt
    (every channel's share) the error control does not fight the signal: a few hundred steps."""
    sim, ls = kalman
    g = Gusts(**QUICK)
    hv = realise_sea(2.0, 8.0, seed=3, n=40).with_build_up(16.0) if with_heave else None
    T = 40.0
    res = simulate(sim, ls, np.zeros(4), T, heave=hv, gusts=g)
    f = sim.native.compiled("f")
    pp, pc = ls.plant_params.vector(), ls.design_params.vector()
    ig, iz = signal_slot("gust"), signal_slot("z0")

    def rhs(t, s):
        e = ls.e.copy()
        e[ig:ig + 3] = g.derivatives(t)
        if hv is not None:
            e[iz:iz + 3] = hv.derivatives(t)  # z0, z0dot, z0ddot
        return f(s, t, pp, pc, ls.c, e)[0].ravel()
    ref = solve_ivp(rhs, (0, T), initial_state(ls, np.zeros(4)), method="DOP853", rtol=1e-10, atol=1e-12,
                    t_eval=res.t)
    scale = np.max(np.abs(ref.y[:4].T - ref.y[:4, :1].T), axis=0)
    assert res.status is Status.HELD and res.inputs["gusts"]["rms_m_s"] == 0.3
    assert np.max(np.abs(res.x - ref.y[:4].T) / scale) < 1e-4
    if not with_heave:
        assert res.steps < 1000  # 426; without the gust's share in df/dt ~20 000
    # the metrics are those after the longer build-up
    assert res.metrics["metrics_from_s"] == (16.0 if with_heave else 10.0)


def test_one_gusts_per_run_in_a_batch(kalman):
    sim, ls = kalman
    g = Gusts(**QUICK)
    a, b = simulate_batch(sim, ls, [W0, W0], 30.0, gusts=[g, None])
    assert np.array_equal(a.x, simulate(sim, ls, W0, 30.0, gusts=g).x)
    assert np.array_equal(b.x, simulate(sim, ls, W0, 30.0).x)
    assert a.status is Status.HELD and b.status is not Status.HELD and b.inputs["gusts"] is None


def test_the_realisation_has_the_rms_and_spectrum_asked_for_reproducibly():
    g = Gusts(0.1, seed=5)
    assert g.band == pytest.approx((190 / math.sqrt(10), 190 * math.sqrt(10)))
    # reproducible from the seed, different for another seed (and from a sea of the same seed)
    h = Gusts(0.1, seed=5)
    assert np.array_equal(g.a, h.a) and np.array_equal(g.w, h.w) and np.array_equal(g.phi, h.phi)
    assert not np.array_equal(g.phi, Gusts(0.1, seed=6).phi)
    assert not np.allclose(np.sort(g.phi), np.sort(realise_sea(2.0, 8.0, seed=5, n=64).phi))
    assert Gusts.from_description(g.describe()) == g and np.array_equal(Gusts.from_description(g.describe()).a, g.a)
    # the RMS: over seeds at one time (the ensemble: E g^2 = rms^2), within four standard errors
    N, t = 2000, 1234.5
    g2 = np.array([Gusts(0.1, seed=s).value(t) ** 2 for s in range(N)])
    assert abs(g2.mean() - 0.01) < 4 * g2.std() / math.sqrt(N)
    # ... and along one long record (200 longest periods), within its sampling error of a few per cent
    tt = np.arange(0.0, 200 * g.band[1], 5.0)
    assert np.sqrt(np.mean(g.value(tt) ** 2)) == pytest.approx(0.1, rel=0.05)
    # the first-order Gauss-Markov spectrum in a band symmetric (in log) about P: half the variance each side
    slow = 0.5 * np.sum(g.a[g.w < 2 * math.pi / g.period] ** 2) / 0.1 ** 2
    assert slow == pytest.approx(0.5, abs=0.03)
    # derivatives, build-up included, against central differences
    gb = g.with_build_up(300.0)
    for tk in (50.0, 150.0, 700.0):
        v, d1, d2 = gb.derivatives(tk)
        dh = 1e-2
        assert (gb.value(tk + dh) - gb.value(tk - dh)) / (2 * dh) == pytest.approx(d1, rel=1e-4, abs=1e-9)
        assert (gb.derivatives(tk + dh)[1] - gb.derivatives(tk - dh)[1]) / (2 * dh) == pytest.approx(d2, rel=1e-4,
                                                                                                      abs=1e-10)
    assert gb.value(0.0) == 0.0 and gb.value(400.0) == g.value(400.0)


def test_max_abs_bounds_the_gust_and_reversed_flow_is_refused():
    g = Gusts(0.2, seed=1, build_up=100.0)
    T = 3600.0
    seen = float(np.max(np.abs(g.value(np.linspace(0.0, T, 400001)))))
    assert seen <= g.max_abs(T) <= 1.01 * seen
    g.check_against_tow(4.0, T, Current(0.3))
    with pytest.raises(ParameterError, match=r"reach the towing speed 0.7 m/s.*use a gust RMS below"):
        g.check_against_tow(0.7, T, Current(0.3))
    assert Gusts(0.0).max_abs(T) == 0.0


@pytest.mark.parametrize("kw, match", [
    ({"rms": -0.1}, r"RMS must be >= 0 m/s, got -0.1"),
    ({"rms": float("nan")}, r"RMS must be a finite number .*got nan"),
    ({"rms": 0.1, "period": 0.0}, r"period must be > 0 s, got 0"),
    ({"rms": 0.1, "period": -5.0}, r"period must be > 0 s, got -5"),
    ({"rms": 0.1, "period": float("inf")}, r"period must be a finite number"),
    ({"rms": 0.1, "period": 20.0}, r"shortest period 6.32456 s is below 10 s.*period of at least 32 s"),
    ({"rms": 0.1, "band": (600.0, 60.0)}, r"shortest period 600 s must be below its longest 60 s"),
    ({"rms": 0.1, "band": 60.0}, r"band is \(shortest, longest\) period"),
    ({"rms": 0.1, "build_up": -1.0}, r"build-up must be >= 0 s"),
    ({"rms": 0.1, "seed": 1.5}, r"seed must be an integer"),
    ({"rms": 0.1, "harmonics": 4}, r"at least 8 harmonics"),
    ({"rms": "0.1"}, r"RMS must be a finite number"),
])
def test_bad_gusts_are_refused_in_one_line(kw, match):
    with pytest.raises(ParameterError, match=match) as exc:
        Gusts(**kw)
    assert "\n" not in str(exc.value)


def test_gusts_need_the_adaptive_engine_and_full_integration(kalman):
    sim, ls = kalman
    with pytest.raises(ParameterError, match="error-controlled"):
        simulate(Simulator(1, "lqi-kalman", method="rk4"), ls, np.zeros(4), 10.0, gusts=Gusts(0.1))
    with pytest.raises(ParameterError, match="finish"):
        simulate(sim, ls, np.zeros(4), 10.0, gusts=Gusts(0.1), finish="predict")
    with pytest.raises(ParameterError, match="gusts: one per run"):
        simulate_batch(sim, ls, [W0, W0], 10.0, gusts=[Gusts(0.1)])
