"""The controller on its hardware (issue 16): the sampled-data loop, the observer discretisations, sensors, servos.

Measured figures these tests hold (C2; python -m tuvgen.hardware.measure prints them all):
  * smallest stable rate of the sampled lqi-hgo loop: zoh 29.4 Hz, rk4:1 40.3 Hz, euler:1 90.9 Hz; lqi-kalman
    zoh 16.8 Hz (the linearised loop at the design point; tuvgen.hardware.discrete.smallest_stable_rate);
  * the sampled loop converges to the continuous one at first order in 1/f_c (lqi-kalman: orders 1.08, 1.04,
    1.02 from 50 to 400 Hz on a 0.5 m reference step; lqi-hgo 1.8 falling to 1.2 by 800 Hz: pre-asymptotic);
  * the plant's 1 ms RK4 step between samples against 0.25 ms: 1.2e-6 rad (servos with a rate limit, noise).
"""
from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from tuvgen.errors import ParameterError
from tuvgen.hardware import discrete as D
from tuvgen.hardware.measure import loop_convergence, observer_error, region_counts
from tuvgen.hardware.sampled import simulate_sampled
from tuvgen.hardware.spec import Hardware, Servo, hardware, load_hardware_file, parse_discretisation
from tuvgen.loop.setup import setup
from tuvgen.model.params import case

C2 = case("C2")
W0 = np.radians([-0.2, 0.2, 0.2, 0.2])


@pytest.fixture(scope="module")
def ls_a():
    return setup(C2, 1, "lqi-hgo")


@pytest.fixture(scope="module")
def ls_b():
    return setup(C2, 1, "lqi-kalman")


# ------------------------------------------------------------------------------------------ convergence
@pytest.mark.parametrize("controller, rates, lo, hi", [
    ("lqi-kalman", (100, 200, 400), 0.9, 1.2),   # measured 1.04, 1.02
    ("lqi-hgo", (200, 400, 800), 0.9, 2.2),      # measured 1.70, 1.21 (towards 1 from above)
])
def test_sampled_loop_converges_to_the_continuous_loop(controller, rates, lo, hi):
    rows = loop_convergence(C2, controller, rates=rates)
    errs = [r["error"] for r in rows]
    orders = [r["order"] for r in rows[1:]]
    print(controller, [f"{r['rate_hz']:g} Hz: {r['error']:.3e}" for r in rows], "orders", [f"{o:.2f}" for o in orders])
    assert all(b < a for a, b in itertools.pairwise(errs)), errs
    assert all(lo <= o <= hi for o in orders), orders
    assert errs[-1] < 1e-3  # [rad, rad/s] at the fastest rate


def test_sampled_loop_in_gusts_converges_to_the_continuous_loop():
    """Gusts of the current (0.2 m/s RMS over 20-200 s, strong so that they show within 40 s) in the sampled
    loop, the same way as the heave, against the adaptive engine's gust channel at rtol 1e-10, holding the
    design depth: first order in 1/f_c (measured 0.97, 0.99), and the gusts' own effect on the run is 100x the
    sampled loop's error (a sampled loop that dropped them would be that far off)."""
    from tuvgen.loop.engine import Simulator
    from tuvgen.loop.simulate import simulate
    from tuvgen.sea import Gusts
    g = Gusts(0.2, 63.0, seed=3, build_up=10.0)
    rows = loop_convergence(C2, "lqi-kalman", rates=(100, 200, 400), gusts=g, T=40.0, step=0.0)
    errs, orders = [r["error"] for r in rows], [r["order"] for r in rows[1:]]
    print([f"{r['rate_hz']:g} Hz: {r['error']:.3e}" for r in rows], "orders", [f"{o:.2f}" for o in orders])
    assert all(r["status"] == "held at sea" for r in rows)
    assert all(0.9 <= o <= 1.2 for o in orders), (errs, orders)
    ls, sim = setup(C2, 1, "lqi-kalman"), Simulator(1, "lqi-kalman", rtol=1e-10, atol=1e-12)
    effect = np.max(np.abs(simulate(sim, ls, np.zeros(4), 40.0, gusts=g).x - simulate(sim, ls, np.zeros(4), 40.0).x))
    assert effect > 100 * errs[-1], (effect, errs)


def test_sampled_loop_at_sea_converges_to_the_continuous_loop_at_sea():
    """The heave in the sampled loop (its value and derivatives at every sample, the quintic Hermite between
    them for the plant's sub-steps) against the adaptive engine's heave (its own nodes, in C) at rtol 1e-10: first
    order in 1/f_c as in still water (measured 1.03, 1.02 on an irregular sea, Hs 2 m, Tp 8 s, with a 0.5 m
    reference step), and the heave matters: without it the sampled run is 10x further off."""
    from tuvgen.sea import realise_sea
    sea = realise_sea(2.0, 8.0, seed=2, n=60).with_build_up(8.0)
    rows = loop_convergence(C2, "lqi-kalman", rates=(100, 200, 400), heave=sea)
    errs = [r["error"] for r in rows]
    orders = [r["order"] for r in rows[1:]]
    print([f"{r['rate_hz']:g} Hz: {r['error']:.3e}" for r in rows], "orders", [f"{o:.2f}" for o in orders])
    assert all(r["status"] == "held at sea" for r in rows)
    assert all(b < a for a, b in itertools.pairwise(errs)) and all(0.9 <= o <= 1.2 for o in orders), (errs, orders)
    # the same comparison with the sampled loop in still water: the heave's effect, not sampling, dominates
    from tuvgen.hardware.sampled import run_sampled, simulator_for
    from tuvgen.loop.engine import Simulator
    from tuvgen.loop.setup import with_reference
    from tuvgen.loop.simulate import simulate
    ls = with_reference(setup(C2, 1, "lqi-kalman"), setup(C2, 1, "lqi-kalman").depth + 0.5)
    ref = simulate(Simulator(1, "lqi-kalman", rtol=1e-10, atol=1e-12), ls, np.zeros(4), 20.0, heave=sea)
    hw = Hardware(rate=400.0)
    calm = run_sampled(simulator_for(ls, hw), ls, hw, np.zeros(4), 20.0, on_slack="continue")
    m = min(ref.x.shape[0], calm.x[::8].shape[0])
    assert np.max(np.abs(calm.x[::8][:m] - ref.x[:m])) > 10 * errs[-1]


def test_plant_step_checked_against_a_finer_one():
    """The plant's RK4 step of at most 1 ms between samples against 0.25 ms, with servos (the rate limit makes
    the right-hand side non-smooth) and noise."""
    hw = hardware(rate=50, servo="0.05:60", noise="0.01,0.05", seed=2)
    a = simulate_sampled(C2, 1, "lqi-kalman", W0, hardware=hw, T=30)
    b = simulate_sampled(C2, 1, "lqi-kalman", W0, hardware=hw, T=30, plant_step=2.5e-4)
    err = np.max(np.abs(a.x - b.x))
    print(f"1 ms vs 0.25 ms plant step: max |dx| = {err:.2e} (rad, rad/s)")  # measured 1.2e-6
    assert err < 1e-5


# ------------------------------------------------------------------------------------------ discretisations
@pytest.mark.parametrize("controller, disc, lo, hi", [
    ("lqi-hgo", "zoh", 25, 34), ("lqi-hgo", "rk4:1", 36, 45), ("lqi-hgo", "euler:1", 80, 100),
    ("lqi-kalman", "zoh", 14, 20)])
def test_smallest_stable_rate(controller, disc, lo, hi, request):
    ls = request.getfixturevalue("ls_a" if controller == "lqi-hgo" else "ls_b")
    hw = Hardware(discretisation=parse_discretisation(disc))
    f_min = D.smallest_stable_rate(ls, hw)
    print(f"{controller} {disc}: smallest stable rate {f_min:.1f} Hz")
    assert lo < f_min < hi
    assert D.spectral_radius(ls, hw.replace(rate=f_min * 1.01)) < 1 < D.spectral_radius(ls, hw.replace(rate=f_min * 0.97))


def test_unstable_rate_is_refused_naming_the_smallest_stable_rate(ls_a):
    with pytest.raises(ParameterError, match=r"rate 35 Hz: .*rk4:1.* unstable .*smallest stable rate is 40\.\d Hz"):
        D.check_rate(ls_a, Hardware(rate=35.0, discretisation=parse_discretisation("rk4:1")))
    with pytest.raises(ParameterError, match="smallest stable rate"):
        simulate_sampled(C2, 1, "lqi-hgo", W0, hardware=hardware(rate=20), T=1)


def test_zoh_is_the_kalman_filters_exact_discretisation_and_rk4_is_fourth_order(ls_a, ls_b):
    """Against the exact solution of the observer's ODE with y and u held over the sample: zoh is exact for
    the (linear) Kalman filter; RK4 sub-steps converge at fourth order for the high-gain observer."""
    kal = observer_error(ls_b, ("zoh",), rates=(50,), T=2.0)[0]
    assert kal["method_error"] < 1e-11, kal
    rk = observer_error(ls_a, ("rk4:4",), rates=(100, 200), T=2.0)
    ratio = rk[0]["method_error"] / rk[1]["method_error"]
    print("rk4:4 method error 100 -> 200 Hz ratio", ratio)  # measured 17.5
    assert 10 < ratio < 25


def test_default_zoh_substeps_keep_the_continuous_loops_region_at_50_hz():
    """Under the high-gain observer's peaking, one zoh step per 20 ms sample holds a huge nonlinear remainder and
    loses runs the continuous loop brings back (w0 = 0.75 deg, deg/s in the four sign patterns); sub-steps of
    5 ms (the default, zoh:4) keep all of them."""
    rows = {r["discretisation"]: r["ok"][0] for r in region_counts(C2, "lqi-hgo", 50.0, ("zoh:1", "zoh"),
                                                                   levels_deg=(0.75,))}
    print(rows)  # measured {'continuous': 4, 'zoh:1': 0, 'zoh': 4}
    assert rows["continuous"] == 4 and rows["zoh"] == 4 and rows["zoh:1"] < 4


def test_default_discretisation_substeps(ls_a, ls_b):
    """A peaking observer takes zoh sub-steps of at most 5 ms, the Kalman filter one."""
    assert D.resolve(Hardware(rate=50.0), ls_a.controller).discretisation.text == "zoh:4"
    assert D.resolve(Hardware(rate=200.0), ls_a.controller).discretisation.text == "zoh:1"
    assert D.resolve(Hardware(rate=50.0), ls_b.controller).discretisation.text == "zoh:1"
    assert D.resolve(Hardware(rate=50.0, discretisation=parse_discretisation("rk4:3")),
                     ls_a.controller).discretisation.text == "rk4:3"


# ------------------------------------------------------------------------------------------ sensors, servos
def test_zero_noise_reproduces_the_noiseless_run_exactly_and_a_seed_reproduces_a_noisy_one():
    quiet = simulate_sampled(C2, 1, "lqi-hgo", W0, hardware=hardware(rate=50), T=20)
    zero = simulate_sampled(C2, 1, "lqi-hgo", W0, hardware=hardware(rate=50, noise="0,0", seed=7), T=20)
    assert np.array_equal(quiet.x, zero.x) and np.array_equal(quiet.u_cmd, zero.u_cmd)
    hw = hardware(rate=50, noise="0.01,0.05", seed=7)
    a = simulate_sampled(C2, 1, "lqi-hgo", W0, hardware=hw, T=20)
    b = simulate_sampled(C2, 1, "lqi-hgo", W0, hardware=hw, T=20)
    c = simulate_sampled(C2, 1, "lqi-hgo", W0, hardware=hw.replace(seed=8), T=20)
    assert np.array_equal(a.x, b.x)
    assert not np.array_equal(a.x, c.x)
    # the readings carry the noise: their deviation from the true depth has the given sigma [m]
    dev = a.y_read[:-1, 0] - a.y[:-1, 0]
    assert 0.008 < np.std(dev) < 0.012


def test_delay_bias_and_quantisation_of_the_readings():
    hw = Hardware(rate=50.0, bias=(0.1, 0.0), quantum=(0.01, math.radians(0.05)), delay=3)
    r = simulate_sampled(C2, 1, "lqi-kalman", W0, hardware=hw, T=10)
    q = np.array(hw.quantum)
    read = r.y_read[:-1]
    assert np.all(np.abs(read / q - np.round(read / q)) < 1e-6)  # multiples of the quantum
    # the reading used at t_k is the quantised, biased output of t_{k-3}
    expect = q * np.floor((r.y[:-1] + np.array(hw.bias)) / q + 0.5)
    assert np.array_equal(read[3:], expect[:-3])
    assert np.array_equal(read[:3], np.repeat(expect[:1], 3, axis=0))  # the delay line starts full of y(0)
    # the integrator drives the *reading* to the reference: the true depth settles a bias above it
    long = simulate_sampled(C2, 1, "lqi-kalman", W0, hardware=hw, T=300)
    assert abs(long.y[-1, 0] - (long.inputs["design_depth"] - 0.1)) < 0.01


def test_servo_lag_and_rate_limit():
    hw = Hardware(rate=100.0, servo=Servo(0.05, math.radians(40.0)))
    r = simulate_sampled(C2, 1, "lqi-kalman", W0, hardware=hw, T=10)
    rate = np.abs(np.diff(r.u, axis=0)) * hw.rate
    assert np.max(rate) <= math.radians(40.0) * (1 + 1e-9)
    assert np.max(np.abs(r.u - r.u_cmd)) > math.radians(1.0)  # the wings lag the command
    assert np.max(np.abs(r.u)) <= math.radians(30.0) + 1e-12
    assert r.to_dict()["hardware"]["servo"]["tau"] == 0.05


def test_hardware_file(tmp_path):
    f = tmp_path / "hw.toml"
    f.write_text('[computer]\nrate = { value = 80, unit = "Hz" }\nobserver = "rk4:2"\n'
                 '[sensors]\nsigma_depth = { value = 0.05, unit = "m" }\nsigma_attitude = { value = 0.2, unit = "deg" }\n'
                 'delay = { value = 1, unit = "samples" }\nseed = 4\n'
                 '[servo]\ntau = { value = 0.1, unit = "s" }\nrate_limit = { value = 60, unit = "deg/s" }\n')
    hw = load_hardware_file(f)
    assert hw.rate == 80 and hw.discretisation.text == "rk4:2" and hw.delay == 1 and hw.seed == 4
    assert hw.sigma == (0.05, math.radians(0.2)) and hw.servo.rate_limit == math.radians(60)
    assert hardware(f, noise="0,0.1", servo="none").sigma == (0.0, math.radians(0.1))
    for bad, what in (('[sensors]\nsigma_depth = { value = 0.05, unit = "ft" }\n', "unit"),
                      ('[sensors]\nsigma_depth = 0.05\n', "sigma_depth"),
                      ('[servo]\nrate_limit = { value = 60, unit = "deg/s" }\n', "tau"),
                      ('[wings]\ntau = 1\n', "unknown section"),
                      ('[sensors]\nsigma_depth = { value = -1, unit = "m" }\n', ">= 0")):
        f.write_text(bad)
        with pytest.raises(ParameterError, match=what):
            load_hardware_file(f)


def test_schedule_reference_step_and_gain_switch():
    """A schedule on the sampled loop (times on its 1 s chunk grid): an LQI reference step, then a switch to the
    design at the new depth with the integrator reset; the run ends at the new depth."""
    from tuvgen.config import Schedule
    r = simulate_sampled(C2, 1, "lqi-kalman", np.zeros(4), hardware=hardware(rate=50), T=300,
                         schedule=Schedule(references=((10.0, 51.205, 0.0),), switches=((150.0, 51.205, True),)))
    assert r.success, r.reason
    assert abs(r.y[-1, 0] - 51.205) < 1e-3
    assert [s["t"] for s in r.inputs["schedule"]] == [10.0, 150.0]
    with pytest.raises(ParameterError, match="multiple of 1 s"):
        simulate_sampled(C2, 1, "lqi-kalman", np.zeros(4), hardware=hardware(rate=50), T=30,
                         schedule=Schedule(references=((10.5, 51.205, 0.0),)))


def test_rate_noise_map():
    """The (rate x noise) map (python -m tuvgen.hardware): controller A's sampled loop is unstable at 20 Hz
    (it needs 29.4 Hz), B's is not; without noise both hold; at sigma = 0.05 m, 0.2 deg and 50 Hz A loses the
    vehicle (its observer's 1/eps^2 gain amplifies the noise) while B holds it within centimetres."""
    from tuvgen.hardware.sweep import a_beats_b, parse_noise_levels, sweep
    cells = sweep(C2, ["lqi-hgo", "lqi-kalman"], [20, 50], parse_noise_levels("0,0.05"), T=40.0)
    cell = {(c["controller"], c["rate_hz"], c["sigma"][0]): c for c in cells}
    assert not cell["lqi-hgo", 20, 0.0]["stable"] and 29 < cell["lqi-hgo", 20, 0.0]["f_min_hz"] < 30
    assert cell["lqi-kalman", 20, 0.0]["success"] == 1.0
    assert cell["lqi-hgo", 50, 0.0]["success"] == 1.0 and cell["lqi-kalman", 50, 0.0]["success"] == 1.0
    assert cell["lqi-hgo", 50, 0.05]["success"] == 0.0
    assert cell["lqi-kalman", 50, 0.05]["success"] == 1.0 and cell["lqi-kalman", 50, 0.05]["rms_depth"] < 0.05
    assert not any(b["beats"] for b in a_beats_b(cells, "lqi-hgo", "lqi-kalman") if b["sigma"][0] > 0)


def test_hermite5_is_the_quintic_hermite_interpolant():
    """The sampled loop's per-sample heave interpolant against SciPy's (BPoly.from_derivatives, an independent
    implementation): value, first and second derivative at random points of a random sample, to 1e-10."""
    import casadi as ca
    from scipy.interpolate import BPoly

    from tuvgen.hardware.sampled import hermite5
    rng = np.random.default_rng(4)
    y, h = rng.normal(size=6), 0.37
    s = ca.SX.sym("s")
    f = ca.Function("f", [s], list(hermite5(list(y), s, h)))
    ref = BPoly.from_derivatives([0.0, h], [y[:3], y[3:]])
    for u in rng.uniform(0, 1, 7):
        got = [float(v) for v in f(u)]
        assert np.allclose(got, [ref(u * h, nu=k) for k in range(3)], rtol=1e-10, atol=1e-10), (u, got)


@pytest.mark.parametrize("ctrl, hw", [
    ("lqi-kalman", Hardware(rate=50.0)),
    ("lqi-kalman", Hardware(rate=50.0, delay=2, servo=Servo(0.1, 1.0))),
    ("lqi-hgo", Hardware(rate=100.0, delay=1, servo=Servo(0.05, 1.0))),
])
def test_loop_matrix_is_the_jacobian_of_one_simulated_sample(ctrl, hw):
    """tuvgen.hardware.discrete.loop_matrix (the sampled loop's linearisation, assembled by hand with the servos
    and the delay line, which decides the stable rates) against central finite differences of one sample of the
    simulation itself (sensor -> controller step -> plant over the sample) at the design point: equal to 1e-5 and
    the same spectral radius (measured: 3e-8 to 5e-7)."""
    from tuvgen.hardware.sampled import SIGNAL_ROWS, hardware_vector, initial_loop_state, simulator_for
    from tuvgen.loop.vectors import CONTROLLER_DATA
    ls = setup(C2, 1, ctrl)
    hw = D.resolve(hw, ls.controller)
    ss = simulator_for(ls, hw)
    pp, pc, c, e = ls.plant_params.vector(), ls.design_params.vector(), ls.c, ls.e
    hwv = hardware_vector(hw, float(CONTROLLER_DATA.get(c, "u_limit")))
    d = D.discrete_data(ls, hw.rate, hw.discretisation)
    r = np.array(CONTROLLER_DATA.get(c, "r"), float)
    ext = np.array([0.0, 0.0, np.inf, np.inf, -np.inf, -np.inf])

    def sample(s):
        y_used, buf_next, _ = (np.array(v).ravel() for v in ss.sensor_call(s, 0.0, np.zeros(2), pp, e, hwv))
        xn, u, _ = ss.step(s[ss.ctrl_slice], y_used, r, c, pc, d)
        pacc = np.array(ss.plant_call(np.concatenate([s[ss.plant_slice], ext]), np.array(u).ravel(), pp, e, hwv,
                                      hw.h, np.zeros(SIGNAL_ROWS), 0.0)[0]).ravel()
        return np.concatenate([pacc[:ss.nx + ss.nsv], np.array(xn).ravel(), buf_next])
    s0 = initial_loop_state(ss, ls, hw, np.zeros(4))
    assert np.max(np.abs(sample(s0) - s0)) < 1e-9  # the design point is the sampled loop's fixed point
    J = np.zeros((s0.size, s0.size))
    for i in range(s0.size):
        dv = np.zeros(s0.size)
        dv[i] = 1e-6 * max(1.0, abs(s0[i]))
        J[:, i] = (sample(s0 + dv) - sample(s0 - dv)) / (2 * dv[i])
    T = D.loop_matrix(ls, hw)
    assert np.max(np.abs(J - T)) < 1e-5
    assert max(abs(np.linalg.eigvals(J))) == pytest.approx(max(abs(np.linalg.eigvals(T))), abs=1e-6)
