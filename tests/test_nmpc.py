"""The NMPC (issue 23 item 3) against independent checks.

- near the design point, with no constraint active, its first command equals the discrete LQI law -K_d z of
  the same weights and sample period, K_d from SciPy's discrete Riccati equation on the exact ZOH
  discretisation of tuvgen's linearisation (not the NMPC's RK4 shooting): to 1 % with the Riccati terminal cost
  (a 1 s horizon), and without it converging as the horizon grows;
- a closed-loop 5 m reference step on C2 (nmpc-kalman at 10 Hz): held (the depth within 5 cm of the target at
  the end, the attitude within the limit) with every command inside the wing limit and the wing-rate limit;
- the exported C step (CasADi's code generation of sqpmethod + DAQP) gives the in-process solver's u to 1e-9,
  alone and solving in the loop;
- from the dissertation's smallest id_max perturbation w0 = (0.5, 0.5, 0, 0) deg nmpc-kalman holds at 10 Hz, and
  from the sign pattern (-0.5, 0.5, 0.5, 0.5) deg, lost with controller B's filter, it holds and converges, its
  extended Kalman filter's estimate equal to the plant's state from the third sample on;
- with a servo (0.1 s, 60 deg/s) it holds (w0 = (0.5, 0.5, 0, 0) deg), and the compiled servo moves as the
  unclipped lag of its commands (its plan keeps the servo's rate limit);
- its offset removal's slowest pole is faster than 0.05 1/s (run horizon 300 s), the conditional integral
  linear at zero error and about nothing far from it;
- a solve whose result is not finite holds the command and cold-starts the next;
- the continuous engine refuses the NMPC in one line.
"""
from __future__ import annotations

import numpy as np
import pytest

import tuvgen
from tuvgen.control.nmpc import NMPC, NMPCOptions
from tuvgen.errors import ParameterError
from tuvgen.model import params

C2 = params.case("C2")


@pytest.fixture(scope="module")
def ls():
    return tuvgen.setup(C2, 1, "nmpc-kalman")


def _rel_error(mpc, ls, dz):
    z = np.concatenate([ls.x_star, [0.0, 0.0]]) + dz
    mpc.reset()
    u = mpc.step(z, ls.u_star, np.full(mpc.opts.N + 1, ls.depth)).u
    lin = mpc.linear_law(dz)
    return np.linalg.norm(u - lin) / np.linalg.norm(lin - ls.u_star)


def test_nmpc_approaches_the_discrete_lqi_law(ls):
    dz = np.array([1e-3, 1e-3, 0.0, 1e-3, 2e-3, 0.0])  # a small deviation: no constraint active
    # with the plain integral (no conditional window) at this deviation, as before the window (measured 0.0063)
    assert _rel_error(NMPC(ls, NMPCOptions(N=10, integral_window=(np.inf, np.inf))), ls, dz) < 0.01
    # the default (the conditional integral's window, 2 deg on the attitude: this dz's plan swings the attitude
    # by degrees through the cable-rate coupling, measured 0.10 here) is linear nearer: dz / 10, measured 0.0017
    assert _rel_error(NMPC(ls, NMPCOptions(N=10)), ls, dz / 10) < 0.01
    # without the terminal cost the finite horizon's law converges to the infinite-horizon one as N grows (measured
    # 1.064, 0.158, 0.057 at N = 5, 20, 60; with the integral's former weight x0.01, whose pole is 10 times slower:
    # 1.47, 1.33, 0.083)
    errs = [_rel_error(NMPC(ls, NMPCOptions(N=N, terminal="none")), ls, dz / 10) for N in (5, 20, 60)]
    assert errs[0] > errs[1] > errs[2]
    assert errs[2] < 0.1 and errs[0] > 1.0


def test_nmpc_holds_a_5_m_step_within_its_limits(ls):
    from tuvgen.hardware.nmpc_loop import run_nmpc
    from tuvgen.loop.setup import with_reference
    target = ls.depth - 5.0
    # a wing-rate limit of 60 deg/s (the servo's of tuvgen.hardware.spec; ideal wings have none): honoured
    opts = ls.controller.law.opts.replace(wing_rate=np.radians(60.0))
    res = run_nmpc(with_reference(ls, target), None, np.zeros(4), 40.0, timing="ideal", mpc=NMPC(ls, opts))
    assert res.peak_attitude < np.radians(45.0)
    assert abs(res.y[-1, 0] - target) < 0.05                              # [m]
    assert res.y[:, 0].min() < target + 1.0                               # it did move the 5 m
    du = np.abs(np.diff(res.u_cmd, axis=0))
    assert du.max() <= opts.wing_rate / opts.rate + 1e-9                  # the wing-rate limit [rad per sample]
    assert du.max() > 0.9 * opts.wing_rate / opts.rate                    # and it was reached (the step is brisk)
    assert np.abs(res.u_cmd).max() <= ls.data["u_limit"] + 1e-12
    assert res.nmpc["solves"] == len(res.t) - 2 and res.nmpc["late_samples"] == 0  # ideal timing: none held


def test_nmpc_kalman_holds_the_smallest_idmax_perturbation(ls):
    # the dissertation's smallest id_max perturbation (id1 = 0.5 deg, id2 = 0 deg/s) at the default 10 Hz: with
    # a 60 deg/s wing-rate limit and controller B's filter the NMPC diverged here (72 deg at 1.0 s; also at 20
    # and 30 Hz): that filter's initial transient (its attitude-rate estimate 26 deg/s after one sample, the
    # truth's 3.5 deg/s) needed wing rates the limit denied; ideal wings have none (NMPCOptions.wing_rate)
    from tuvgen.hardware.nmpc_loop import run_nmpc
    res = run_nmpc(ls, None, np.radians([0.5, 0.5, 0.0, 0.0]), 15.0, timing="ideal")
    assert res.t_fail is None and res.peak_attitude < np.radians(45.0)   # measured 10.0 deg (B's filter: 24.2)
    assert abs(res.y[-1, 0] - ls.depth) < 0.05                           # [m] back at the design depth: measured 0.0000
    assert res.nmpc["failed_solves"] == 0
    assert res.tension_max < 2.0 * 5100.0                                 # [N] measured 5.9 kN (B's filter: ~29 kN)


def test_nmpc_kalman_holds_and_converges_where_controller_b_s_filter_lost_it(ls):
    # w0 = (-0.5, 0.5, 0.5, 0.5) deg, an id_max sign pattern: with controller B's continuous Kalman filter run at
    # 10 Hz the NMPC slackened the cable at 0.4 s (its attitude-rate estimate -22.8 deg/s where the truth's was
    # +86 after one sample). With its own extended Kalman filter it holds, and the estimate is the plant's state
    # (the compiled plant, independent of the filter) from the third sample on
    from tuvgen.hardware.nmpc_loop import run_nmpc
    res = run_nmpc(ls, None, np.radians([-0.5, 0.5, 0.5, 0.5]), 40.0, timing="ideal")
    assert res.t_fail is None and res.peak_attitude < np.radians(45.0)   # measured 20.6 deg
    assert res.tension_min > 0.0                                          # [N] measured 1.96 kN
    late = res.t >= 0.3 - 1e-9
    err = np.abs(res.x_hat[late] - res.x[late])
    assert err[:, :2].max() < np.radians(1.0) and err[:, 2:].max() < np.radians(5.0)  # measured 0.50 deg, 4.3 deg/s
    assert err[-1].max() < 1e-6
    # it converges, at the rate of its slowest pole (-0.098 1/s): within the convergence tolerance by 40 s
    assert res.final_error < 1e-4                                         # [rad, rad/s] measured (at 30 s: 1.2e-4)


def test_nmpc_with_a_servo_plans_the_servo(ls):
    # a 0.1 s, 60 deg/s servo at 10 Hz: with ideal wings in its model the NMPC diverged from w0 = (0.5, 0.5, 0, 0)
    # deg (72 deg at 1.8 s); its plan and filter now carry the servo's lag and keep |u - delta| <= tau rate
    import math

    from tuvgen.hardware.nmpc_loop import run_nmpc
    from tuvgen.hardware.spec import Hardware, Servo
    hw = Hardware(rate=10.0, servo=Servo(tau=0.1, rate_limit=math.radians(60.0)))
    res = run_nmpc(ls, hw, np.radians([0.5, 0.5, 0.0, 0.0]), 10.0, timing="ideal")
    assert res.t_fail is None and res.peak_attitude < np.radians(15.0)   # measured 10.0 deg
    assert res.tension_max < 2.0 * 5100.0                                 # [N] measured 5.9 kN (T* 5.1 kN)
    # the compiled servo (RK4 of its clipped rate law) moved as the unclipped first-order lag of the commands:
    # its rate limit never clipped (u_cmd[k + 1] is the command held over the sample that ends at t[k + 1])
    delta, cmd, a = res.u, res.u_cmd, math.exp(-0.1 / 0.1)
    lag = cmd[1:] + (delta[:-1] - cmd[1:]) * a
    assert np.abs(delta[1:] - lag).max() < 1e-6                           # [rad]


def test_nmpc_offset_removal_is_fast_enough_for_a_short_horizon(ls):
    # the integral's pole (the discrete LQI loop of the NMPC's weights: SciPy's DARE) is faster than 0.05 1/s, so
    # the run horizon (20 time constants) is LoopSetup's minimum, 300 s (with the weight x0.01: -0.0098, 2050 s)
    from tuvgen import defaults
    slowest = ls.controller.law.closed_loop_eigs(ls.design).real.max()
    assert slowest <= -0.05                                               # measured -0.0976 1/s
    assert ls.T_default == defaults.HORIZON_MIN
    # the conditional integration: slope 1 at zero error (the linearisation is the LQI's), nothing far from it
    mpc = NMPC.__new__(NMPC)
    mpc.opts = NMPCOptions()
    assert np.array_equal(mpc.integrand(np.array([5.0, 0.2])), [5.0, 0.2])   # the default: the plain integral
    mpc.opts = NMPCOptions(integral_window=(0.5, np.radians(2.0)))
    e = np.array([1e-6, -1e-7])
    assert np.allclose(mpc.integrand(e), e, rtol=1e-9)
    assert np.all(np.abs(mpc.integrand(np.array([5.0, np.radians(10.0)]))) < np.array([1e-5, 1e-4]))


def test_a_solve_that_is_not_finite_holds_the_command(ls, capfd):
    from tuvgen.hardware.nmpc_loop import nmpc_for
    mpc = nmpc_for(ls)
    z = np.concatenate([ls.x_star, [0.0, 0.0]])
    r = np.full(mpc.opts.N + 1, ls.depth)
    mpc.reset()
    mpc.step(z, ls.u_star, r)  # a warm start to lose
    u_held = ls.u_star + np.radians([1.0, -1.0])
    sol = mpc.step(z + np.r_[np.nan, 0, 0, 0, 0, 0], u_held, r)
    assert sol.failed and np.array_equal(sol.u, u_held)                   # never a NaN to the servos
    assert mpc.w_guess is None                                            # the next solve starts cold
    out = capfd.readouterr()
    assert "NaN detected" not in out.out + out.err                        # counted by the loop, not printed
    nxt = mpc.step(z, ls.u_star, r)
    assert not nxt.failed and np.all(np.isfinite(nxt.u))


def test_exported_nmpc_step_equals_the_in_process_one(ls, tmp_path):
    from tuvgen.hardware import nmpc_export as X
    from tuvgen.hardware.nmpc_loop import nmpc_for
    mpc = nmpc_for(ls)
    try:
        paths = X.export_nmpc(mpc, tmp_path, flags=("-O0",))  # the check is equality: the quickest compile
    except (RuntimeError, OSError) as exc:
        pytest.skip(f"no C compiler: {exc}")
    z = np.concatenate([ls.x_star, [0.0, 0.0]])
    cases = X.sample_cases(mpc, [z + np.r_[0.01, 0.01, 0, 0.01, 0, 0], z + np.r_[-0.02, 0.03, 0.01, 0, 0.5, 0]],
                           ls.u_star, np.full(mpc.opts.N + 1, ls.depth - 2.0))
    step = X.load_step(paths["so"])
    assert X.check_export(mpc, step, cases) < X.CHECK_TOL
    # and in the loop: the exported step solving gives the in-process loop's commands (3 s of a 5 m step)
    from tuvgen.hardware.nmpc_loop import run_nmpc
    from tuvgen.loop.setup import with_reference
    runs = [run_nmpc(with_reference(ls, ls.depth - 5.0), None, np.zeros(4), 3.0, timing="ideal", mpc=m)
            for m in (NMPC(ls, mpc.opts), NMPC(ls, mpc.opts).use_compiled(step))]
    assert np.abs(runs[0].u_cmd - runs[1].u_cmd).max() < X.CHECK_TOL


def test_continuous_engine_refuses_the_nmpc():
    from tuvgen.loop.engine import Simulator
    with pytest.raises(ParameterError, match="cannot run in the continuous engine"):
        Simulator(1, "nmpc-hgo")


def test_compare_entry_of_the_nmpc_has_its_rate_and_solve_times():
    from tuvgen.studies.compare import nmpc_timing
    e = nmpc_timing("C2", 1, "nmpc-kalman", T=3.0)
    assert e["rate_hz"] == 10.0 and e["min_stable_rate_hz"] is None
    assert 0 < e["step_time_s"] <= e["step_time_p99_s"] <= e["step_time_max_s"]
