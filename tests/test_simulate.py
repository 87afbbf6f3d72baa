"""Closed-loop simulation: against SciPy, convergence order, published outcomes (Minowa 2018)."""
from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from tests.buffered import buffered
from tuvgen.loop import Simulator, setup, simulate, simulate_batch
from tuvgen.model import params

C2 = params.case("C2")
W0 = np.radians([-2.3, 2.3, 2.4, 2.4])


@pytest.fixture(scope="module")
def lq_state():
    return Simulator(1, "lq-state"), setup(C2, 1, "lq-state")


@pytest.fixture(scope="module")
def lq_hgo():
    return Simulator(1, "lq-hgo"), setup(C2, 1, "lq-hgo")


def _reference(sim, ls, w0, T):
    """SciPy solve_ivp (DOP853, tight tolerances) on the same generated closed-loop right-hand side."""
    from tuvgen.loop import initial_state
    s0 = initial_state(ls, w0)
    pp, pc = ls.plant_params.vector(), ls.design_params.vector()
    rhs = buffered(sim.rhs, None, None, pp, pc, ls.c, ls.e)  # sim.rhs(s, t, ...)[0], its numbers (tests/buffered.py)
    return solve_ivp(lambda t, s: rhs(s, t), (0, T), s0, method="DOP853", rtol=1e-10, atol=1e-12, dense_output=True)


@pytest.mark.parametrize("which", ["lq_state", "lq_hgo"])
def test_compiled_agrees_with_solve_ivp(which, request):
    _, ls = request.getfixturevalue(which)
    sim = Simulator(1, ls.controller, h=0.001)
    T = 3.0
    res = simulate(sim, ls, W0, T, on_slack="continue")
    ref = _reference(sim, ls, W0, T)
    assert ref.success
    xs = ref.sol(res.t)[:4].T
    scale = np.max(np.abs(xs - ls.x_star), axis=0)  # per-state deviation scale [rad, rad/s]
    err = np.max(np.abs(res.x - xs) / scale)
    print(f"{which}: max error / deviation scale = {err:.2e}")
    # measured: 5.5e-6 (state feedback), 5.5e-3 (HGO: RK4 at 1 ms through the saturated peaking,
    # where the wing limit switches within a step; the error is that of the first 0.4 s)
    tol = 1e-4 if ls.controller.name == "lq-state" else 1e-2
    assert err < tol, f"max scaled state error {err:.2e} vs solve_ivp"


def test_rk4_error_shrinks_at_fourth_order(lq_state):
    _, ls = lq_state
    T = 1.0
    ref = _reference(lq_state[0], ls, W0 * 0.1, T)
    errs = []
    hs = [0.01, 0.005, 0.0025]
    for h in hs:
        sim = Simulator(1, "lq-state", h=h, samples_per_chunk=50)
        r = simulate(sim, ls, W0 * 0.1, T)
        errs.append(np.max(np.abs(r.x[-1] - ref.sol(T)[:4])))
    slope = np.polyfit(np.log(hs), np.log(errs), 1)[0]
    assert 3.5 < slope < 4.6, f"observed order {slope:.2f} (errors {errs})"


def test_lq_state_feedback_published_outcomes(lq_state):
    sim, ls = lq_state
    # the dissertation's criterion: the rigid-link equations integrated on through a slack link
    ok = simulate(sim, ls, W0, on_slack="continue")
    assert ok.success, ok.reason
    assert ok.T == pytest.approx(max(300.0, 20 / 0.0464), rel=1e-2)
    bad = simulate(sim, ls, 10 * W0, on_slack="continue")
    assert not bad.success
    # the published id_max deviation compresses the cable at once: outside the rigid-link model
    assert not ok.valid and "cable segment 1 slack" in ok.validity and ok.tension_min < -1e4


def test_hgo_estimation_error_converges_after_peaking(lq_hgo):
    sim, ls = lq_hgo
    r = simulate(sim, ls, W0 * 0.5, 10.0, on_slack="continue")
    err = np.abs(r.x_hat - r.x)
    early = err[(r.t > 0.0) & (r.t < 0.3)].max()
    late = err[r.t > 5.0].max()
    assert late < 1e-3 * max(early, 1e-9) or late < 1e-7


def test_hgo_peaking_matches_independent_reimplementation(lq_hgo):
    """control.md: from w(0) = (-2.3, 2.3, 2.4, 2.4) the attitude peaks at 45.09 deg at t = 0.27 s."""
    sim, ls = lq_hgo
    r = simulate(sim, ls, W0, 2.0, on_slack="continue")
    assert r.peak_attitude_deg == pytest.approx(45.09, abs=0.3)
    k = np.argmax(np.abs(r.y[:, 1]))
    assert 0.2 < r.t[k] < 0.35


def test_saturation_never_exceeds_30_deg(lq_hgo):
    sim, ls = lq_hgo
    r = simulate(sim, ls, W0, 2.0, on_slack="continue")
    assert np.max(np.abs(np.degrees(r.u))) <= 30.0 + 1e-9
    assert np.max(np.abs(np.degrees(r.u))) > 29.9  # the peaking does drive the wings into the limit


def test_lq_output_feedback_fails_at_6_m_s(lq_hgo):
    sim, _ = lq_hgo
    ls6 = setup(C2, 1, "lq-hgo", plant=C2.perturbed(v0=6.0))
    r = simulate(sim, ls6, np.zeros(4), 300.0)
    assert not r.success


def test_batch_equals_single_runs(lq_state):
    sim, ls = lq_state
    W = np.radians([[s1 * 2.3, s2 * 2.3, s3 * 2.4, s4 * 2.4]
                    for s1 in (1, -1) for s2 in (1, -1) for s3 in (1, -1) for s4 in (1, -1)])
    batch = simulate_batch(sim, ls, W, 20.0, on_slack="continue")
    for w, b in zip(W, batch):
        s = simulate(sim, ls, w, 20.0, on_slack="continue")
        assert np.array_equal(s.x, b.x)


@pytest.mark.parametrize("n", [2, 3, 5])
@pytest.mark.parametrize("controller", ["lqi-hgo", "lqi-kalman"])
def test_observers_on_higher_order_plants(n, controller):
    sim = Simulator(n, controller)
    ls = setup(C2, n, controller)
    r = simulate(sim, ls, np.radians([-0.3, 0.3, 0.3, 0.3]), 400.0)
    assert r.success, r.reason


def test_cli_json_and_errors(tmp_path):
    r = subprocess.run([sys.executable, "-m", "tuvgen.simulate", "--controller", "lq-state", "--T", "50",
                        "--format", "json", "--csv", str(tmp_path / "a.csv"), "--plot", str(tmp_path / "a.png")],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    for k in ("success", "reason", "peak_attitude_deg", "final_error", "T"):
        assert k in d
    assert (tmp_path / "a.png").stat().st_size > 10000
    from tests.inprocess import run_tool
    for args, msg in ((["--controller", "pid"], "known: lq-state"), (["--w0", "1,2"], "needs 4"),
                      (["--T", "-1"], "> 0"), (["--n", "7"], "make derive N=7")):
        # the first as a process (exit code, no traceback at the boundary), the others in this process
        r = (subprocess.run([sys.executable, "-m", "tuvgen.simulate", *args], capture_output=True, text=True)
             if args[0] == "--controller" else run_tool("simulate", args))
        assert r.returncode == 2 and msg in r.stderr and "Traceback" not in r.stderr, r.stderr


def test_default_two_rate_observer_run_agrees_with_solve_ivp(lq_hgo):
    """The default observer schedule (1 ms for 1 s, then 5 ms) against DOP853 at 1e-10 over 6 s,
    across the step change at 1 s."""
    _, ls = lq_hgo
    sim = Simulator(1, "lq-hgo", method="rk4")
    assert sim.k_start == 1 and sim.h == 0.005
    w0 = W0 * 0.5
    res = simulate(sim, ls, w0, 6.0, on_slack="continue")
    ref = _reference(sim, ls, w0, 6.0)
    xs = ref.sol(res.t)[:4].T
    scale = np.max(np.abs(xs - ls.x_star), axis=0)
    late = res.t > 1.0
    assert np.max(np.abs(res.x - xs)[late] / scale) < 1e-3


# ---- schedules: gain switching (LQ, control.md "Depth tracking by gain switching") and LQI references
def test_gain_switching_patterns(lq_state):
    from tuvgen.loop import Switch
    sim, ls = lq_state
    bank = {d: setup(C2, 1, "lq-state", depth=d) for d in (5.205, 85.205)}
    # pattern 1, dd = 35 m: 50.205 -> 85.205 at 10 s -> back at 200 s; the vehicle holds 85.205 m before 200 s
    r = simulate(sim, ls, np.zeros(4), 400.0, schedule=[Switch(10, bank[85.205]), Switch(200, ls)])
    assert r.success, r.reason
    assert r.y[np.searchsorted(r.t, 199.0), 0] == pytest.approx(85.205, abs=0.01)
    # pattern 4: 50.205 -> 5.205 -> 85.205 fails; with the 50.205 m controller in between it succeeds
    bad = simulate(sim, ls, np.zeros(4), 400.0, schedule=[Switch(10, bank[5.205]), Switch(200, bank[85.205])])
    assert not bad.success and "attitude" in bad.reason
    good = simulate(sim, ls, np.zeros(4), 520.0,
                    schedule=[Switch(10, bank[5.205]), Switch(200, ls), Switch(320, bank[85.205])])
    assert good.y[-1, 0] == pytest.approx(85.205, abs=1e-3) and good.peak_attitude_deg < 45


def test_lqi_reference_steps_and_ramp_are_tracked():
    """Integral action drives the depth to the reference exactly (a physical invariant of LQI)."""
    from tuvgen.loop import Switch, with_reference
    sim = Simulator(1, "lqi-kalman")
    ls = setup(C2, 1, "lqi-kalman")
    steps = [Switch(20 * (k + 1), with_reference(ls, 50.205 + 2 * (k + 1))) for k in range(3)]
    r = simulate(sim, ls, np.zeros(4), 400.0, schedule=steps)
    assert r.success, r.reason
    assert r.y[-1, 0] == pytest.approx(56.205, abs=1e-6)
    ramp = with_reference(ls, 50.205, slope=-0.25, t0=20.0, t1=40.0)  # 5 m shallower over 20 s
    r = simulate(sim, ls, np.zeros(4), 400.0, schedule=[Switch(10, ramp)])
    assert r.success, r.reason
    assert r.y[-1, 0] == pytest.approx(45.205, abs=1e-6)
    # the adaptive engine lands on any event time; RK4 switches on its 1 s chunk grid only
    assert simulate(sim, ls, np.zeros(4), 60.0, schedule=[Switch(10.5, ramp)]).inputs["schedule"][0]["t"] == 10.5
    with pytest.raises(Exception, match="multiple of"):
        simulate(Simulator(1, "lqi-kalman", method="rk4"), ls, np.zeros(4), 50.0, schedule=[Switch(10.5, ramp)])


def test_integrator_reset_at_a_controller_switch():
    """control.md: switching the LQI controller to one designed at 70.205 m works when the
    integrator is reset. Without the reset the old integral (the old u* offset) kicks the loop."""
    from tuvgen.loop import Switch, with_reference
    sim = Simulator(1, "lqi-hgo")
    ls = setup(C2, 1, "lqi-hgo")
    to70 = [Switch(20 * (k + 1), with_reference(ls, 50.205 + 2 * (k + 1))) for k in range(10)]  # 70.205 m at 200 s
    ls70 = setup(C2, 1, "lqi-hgo", depth=70.205)
    with_reset = simulate(sim, ls, np.zeros(4), 600.0, schedule=to70 + [Switch(220, ls70, reset_integrator=True)])
    without = simulate(sim, ls, np.zeros(4), 600.0, schedule=to70 + [Switch(220, ls70, reset_integrator=False)])
    assert with_reset.success, with_reset.reason
    assert with_reset.y[-1, 0] == pytest.approx(70.205, abs=1e-6)
    assert not without.success and "attitude" in without.reason  # measured: peak 74.7 deg


@pytest.mark.parametrize("controller", ["lq-state", "lq-hgo"])
def test_lq_on_higher_order_plant_settles_with_offset(controller):
    """LQ has no integral action: on the n = 3 plant (whose u* differs from the design's) the loop is
    stable but settles off the plant's equilibrium; the result says so instead of 'diverged'."""
    sim = Simulator(3, controller)
    r = simulate(sim, setup(C2, 3, controller), np.radians([-0.3, 0.3, 0.3, 0.3]), 300.0)
    assert not r.success and "settled with an offset" in r.reason
    assert abs(r.y[-1, 0] - 50.205) < 1.0 and r.peak_attitude_deg < 5


@pytest.mark.parametrize("n,controller", [(1, "lq-state"), (1, "lq-hgo"), (3, "lqi-kalman")])
def test_predicted_tail_agrees_with_full_simulation(n, controller):
    """finish="predict" (linearised tail near the equilibrium) against integrating to T: the same
    outcome and final error within 1e-9, on runs that converge and runs that fail."""
    from tuvgen.studies.idmax import patterns
    plant = C2.perturbed(hydro_scale=0.8, payload_scale=1.5) if n > 1 else C2
    ls = setup(C2, n, controller, plant=plant, profile=(4.0, 6.0, 20.0, 30.0) if n > 1 else None)
    sim = Simulator(n, controller)
    W = np.radians(patterns(1.5, 1.5) if n == 1 else patterns(0.3, 0.3))
    if n == 1:
        W = np.vstack([W, np.radians([[-4.0, 4.0, 4.0, 4.0]])])  # beyond id_max: fails
    full = simulate_batch(sim, ls, W, on_slack="continue")
    pred = simulate_batch(sim, ls, W, finish="predict", on_slack="continue")
    assert any("linearisation" in r.criterion for r in pred)
    for a, b in zip(full, pred):
        assert a.success == b.success and a.reason.split(":")[0] == b.reason.split(":")[0]
        if np.isfinite(a.final_error):
            assert abs(a.final_error - b.final_error) < 1e-9


def test_predicted_tail_respects_the_schedule():
    """A switch (and reference steps) at the end of a schedule: the linearised tail must start after
    the last event, so the outcome is that of the full integration (with and without the reset)."""
    from tuvgen.loop import Switch, with_reference
    sim = Simulator(1, "lqi-hgo")
    ls = setup(C2, 1, "lqi-hgo")
    to70 = [Switch(20 * (k + 1), with_reference(ls, 50.205 + 2 * (k + 1))) for k in range(10)]
    ls70 = setup(C2, 1, "lqi-hgo", depth=70.205)
    for reset in (True, False):
        sched = to70 + [Switch(220, ls70, reset_integrator=reset)]
        full = simulate(sim, ls, np.zeros(4), 520.0, schedule=sched)
        pred = simulate(sim, ls, np.zeros(4), 520.0, schedule=sched, finish="predict")
        assert full.success == pred.success == reset, (full.reason, pred.reason)
        if reset:
            assert pred.t[-1] > 220 and abs(full.final_error - pred.final_error) < 1e-9
