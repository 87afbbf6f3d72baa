"""The NMPC loop's linear tail (finish="predict", tuvgen.hardware.nmpc_tail) against full simulations.

- on C2, nmpc-kalman at n = 1 (10 Hz, ideal sensors and wings): from the smallest id_max pattern w0 = (0.5, 0.5, 0,
  0) deg (the Kalman filter's initial transient takes the vehicle to ~24 deg, outside the tail's radius, so the tail
  must wait for the return) and from a 50 times smaller one (inside the radius from the start: predicted from the
  first samples), the predicted x(T) equals the simulated one far below the convergence criterion's 1e-4 (rad,
  rad/s), and classify() gives the same verdict both ways (one run not yet converged at T, one converged);
- after a schedule's reference change the tail starts only once the loop is quiet, and agrees;
- the runs simulated on two worker processes (timing "ideal") equal those run in this process;
- the tail refuses where it must: a horizon too short for the loop's faster modes to decay (tried once), noisy
  sensors (it never tries), wings within 10 % of their limit (tried and refused: a constraint may act), a heaving
  tow point (a one-line refusal, as the continuous engine's).
"""
from __future__ import annotations

import numpy as np
import pytest

import tuvgen
from tuvgen.errors import ParameterError
from tuvgen.hardware.nmpc_loop import run_nmpc, run_nmpc_batch
from tuvgen.loop.result import Status
from tuvgen.model import params

C2 = params.case("C2")
W_ID = np.radians([0.5, 0.5, 0.0, 0.0])      # the smallest id_max pattern [rad, rad/s]
W_SMALL = np.radians([0.01, 0.01, 0.0, 0.0])
T = 36.0                                     # [s]: 360 samples at 10 Hz (T_default is 300 s)


@pytest.fixture(scope="module")
def ls():
    return tuvgen.setup(C2, 1, "nmpc-kalman")


@pytest.fixture(scope="module")
def runs(ls):
    full = run_nmpc_batch(ls, [W_ID, W_SMALL], T, timing="ideal", workers=2)  # the reference: on two processes
    pred = run_nmpc_batch(ls, [W_ID, W_SMALL], T, timing="ideal", workers=1, finish="predict")
    return full, pred


def test_predicted_state_at_T_agrees_with_the_simulation(runs):
    full, pred = runs
    for f, p in zip(full, pred):
        tail = p.nmpc["tail"]
        assert tail["predicted_from_s"] is not None, tail
        assert "linearisation" in p.criterion and p.t_end == T and f.t_end == pytest.approx(T)
        err = np.max(np.abs(np.array(tail["x_T"]) - f.x[-1]))
        # [rad, rad/s]: measured 8.4e-7 and 1.5e-7 at 40 s; a tenth of the criterion's CONVERGENCE_TOL of 1e-4
        assert err < 1e-5, err
        assert abs(p.final_error - f.final_error) < 1e-5
        assert p.status == f.status and p.reason.split(":")[0] == f.reason.split(":")[0]
        assert tail["spectral_radius"] < 1.0
    # the id_max pattern leaves the tail's radius (the filter's transient) and comes back before it is predicted;
    # the small one is predicted once the NMPC's filter's covariance has settled (measured 0.6 s)
    assert pred[0].nmpc["tail"]["predicted_from_s"] > 5.0 and pred[1].nmpc["tail"]["predicted_from_s"] < 1.0
    # the verdicts are not the same trivially: the integral's pole (-0.098 1/s) leaves the id_max run short of
    # convergence at 36 s (measured 6.3e-4), the small one converges (1.2e-5)
    assert full[0].status is Status.NOT_CONVERGED and full[1].status is Status.CONVERGED


def test_the_tail_waits_for_the_last_event_of_a_schedule(ls):
    # a reference change of -0.5 m at 2 s: the NMPC previews it over its 2 s horizon, so the loop is not quiet
    # before it; the tail must start after it (measured: from 3.9 s) and agree with the simulation
    from tuvgen.loop.setup import Switch, with_reference
    sched = [Switch(2.0, with_reference(ls, ls.depth - 0.5))]
    full = run_nmpc(ls, None, np.zeros(4), 30.0, schedule=sched, timing="ideal")
    pred = run_nmpc(ls, None, np.zeros(4), 30.0, schedule=sched, timing="ideal", finish="predict")
    tail = pred.nmpc["tail"]
    assert tail["predicted_from_s"] is not None and tail["predicted_from_s"] > 2.0, tail
    assert np.max(np.abs(np.array(tail["x_T"]) - full.x[-1])) < 1e-5   # measured 3.1e-6 at 20 s, 1.8e-6 at 30 s
    # (at 24.5 s the two verdicts differ: the simulated x(T) is "settled with an offset", its rates ~1e-6 rad/s
    # just under 1e-3 of its 1.1e-3 error, the predicted one's just over: classify's knife edge, not the tail's)
    assert pred.status == full.status


def test_runs_on_two_processes_equal_the_in_process_ones(ls, runs):
    W = [W_ID, W_SMALL]
    pool = run_nmpc_batch(ls, W, 2.0, timing="ideal", workers=2)  # the fixture's pool: started once
    here = run_nmpc_batch(ls, W, 2.0, timing="ideal", workers=1)
    for a, b in zip(pool, here):
        assert np.array_equal(a.x, b.x) and np.array_equal(a.u_cmd, b.u_cmd) and a.status == b.status


def test_the_tail_refuses_a_short_horizon_noisy_sensors_and_wings_near_their_limit(ls):
    from tuvgen.hardware.spec import Hardware
    # a horizon too short for the loop's faster modes to decay after the prediction's start (after a 0.5 m
    # reference change its error at 11 s was 4.9e-5, measured): refused once, for good, and simulated to T
    # (measured: the id_max pattern, tried at 5.7 s, |mu| 0.9720 a sample, 143 samples left)
    short = run_nmpc(ls, None, W_ID, 20.0, timing="ideal", finish="predict")
    att = short.nmpc["tail"]["attempts"]
    assert len(att) == 1 and "faster modes" in att[0]["outcome"], att
    assert short.t[-1] == pytest.approx(20.0) and "linearisation" not in short.criterion
    noisy = Hardware(rate=10.0, sigma=(0.01, np.radians(0.05)), source="test")
    r = run_nmpc(ls, noisy, W_SMALL, 3.0, timing="ideal", finish="predict")
    assert r.nmpc["tail"]["attempts"] == [] and "linearisation" not in r.criterion
    assert r.t[-1] == pytest.approx(3.0)                        # simulated to T
    # wings at u* = 3.86 deg with a 4.2 deg limit: beyond 90 % of it, a constraint may act: tried, refused, simulated
    tight = tuvgen.setup(C2, 1, "nmpc-kalman", u_limit=np.radians(4.2))
    r = run_nmpc(tight, None, W_SMALL, 20.0, timing="ideal", finish="predict")
    att = r.nmpc["tail"]["attempts"]
    # once the filter has settled (the next would be 10 s later, with fewer samples left than an attempt costs)
    assert len(att) == 1 and "constraint" in att[0]["outcome"], att
    assert r.t[-1] == pytest.approx(20.0) and "linearisation" not in r.criterion


def test_a_heaving_tow_point_with_predict_is_refused(ls):
    from tuvgen.sea.waves import regular_heave
    with pytest.raises(ParameterError, match="never let the loop settle"):
        run_nmpc(ls, None, W_SMALL, 3.0, heave=regular_heave(1.0, 8.0), finish="predict")
    with pytest.raises(ParameterError, match="finish must be"):
        run_nmpc(ls, None, W_SMALL, 3.0, finish="extrapolate")
    with pytest.raises(ParameterError, match="one at a time"):
        run_nmpc_batch(ls, [W_SMALL, W_SMALL], 3.0, workers=2)
