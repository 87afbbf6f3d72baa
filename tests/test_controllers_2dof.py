"""The two-degree-of-freedom gain-scheduled LQI (gs2-hgo, gs2-kalman; issue 23), against independent checks.

- the reference filter sits on the reference path only: at the design point the loop's Jacobian on the plant,
  observer and integrator is controller A's (the coordinate change eta = -K_e w_e), the filter's rows depend on
  nothing of the loop, and their block is the critically damped pair (double pole at -1/TAU_PREFILTER); u does
  not depend on the reference (bumpless);
- at another node (70.205 m) the loop's linearisation is block triangular with controller A designed there
  (in its own loop) on the diagonal beside the filter;
- on the real model, a 2 m descending step moves the attitude by a tenth of what it moves controller A's, and a
  10 m step is travelled at the filter's rate limit (the plant's own sink rate, measured on its depth).
"""
from __future__ import annotations

import casadi as ca
import numpy as np
import pytest

import tuvgen
from tuvgen.control import schedule as S
from tuvgen.loop.closedloop import build
from tuvgen.loop.controllers.prefiltered import RATE_DOWN, RATE_UP, TAU_PREFILTER
from tuvgen.loop.setup import build_schedule, initial_state, with_reference
from tuvgen.loop.vectors import CONTROLLER_DATA
from tuvgen.model import params

C2 = params.case("C2")
W = 1.0 / TAU_PREFILTER
FILTER = np.array([[0.0, 1.0], [-W ** 2, -2 * W]])  # (r_f, r_f') in the filter's linear range


def _jacobian(ctrl, ls, s0):
    f = build(1, ctrl)
    s = ca.SX.sym("s", f.size1_in(0))
    sd = f(s, 0, C2.vector(), C2.vector(), ls.c, ls.e)[0]
    val, J = ca.Function("lin", [s], [sd, ca.jacobian(sd, s)])(s0)
    return np.array(val).ravel(), np.array(J)


@pytest.fixture(scope="module")
def gs2():
    return tuvgen.setup(C2, 1, "gs2-hgo")


def test_prefilter_is_on_the_reference_path_only_and_the_feedback_is_controller_a(gs2):
    f = build(1, "gs2-hgo")
    s, t, pp, pc, c, e = (ca.SX.sym(f.name_in(i), f.size1_in(i)) for i in range(6))
    assert not ca.depends_on(f(s, t, pp, pc, c, e)[1], c[CONTROLLER_DATA.slice("r")])  # bumpless
    la = tuvgen.setup(C2, 1, "lqi-hgo")
    val, Jg = _jacobian("gs2-hgo", gs2, initial_state(gs2, np.zeros(4)))
    _, Ja = _jacobian("lqi-hgo", la, initial_state(la, np.zeros(4)))
    assert Jg.shape == (12, 12) and np.abs(val).max() < 1e-9
    M = np.eye(10)
    M[8:10, 8:10] = -gs2.design.K_I[:, 4:6]  # eta = -K_e w_e
    assert np.allclose(Jg[:10, :10], M @ Ja @ np.linalg.inv(M), rtol=1e-9, atol=1e-9 * np.abs(Ja).max())
    assert np.array_equal(Jg[10:, :10], np.zeros((2, 10)))     # nothing of the loop drives the filter
    assert np.allclose(Jg[10:, 10:], FILTER, rtol=1e-12, atol=0)
    # the filtered depth enters the integrator as A's reference does (-K_e on r1) and nowhere else
    assert np.allclose(Jg[8:10, 10], -gs2.design.K_I[:, 4], rtol=1e-12) and np.array_equal(Jg[:8, 10:], np.zeros((8, 2)))


@pytest.mark.parametrize("ctrl, ref", [("gs2-hgo", "gs-hgo"), ("gs2-kalman", "gs-kalman")])
def test_prefilter_at_another_depth_leaves_the_design_there(gs2, ctrl, ref):
    """At the loop's equilibrium 20 m below the design point (a node) the Jacobian is block triangular: the
    scheduled feedback of gs-* there, entry for entry, beside the filter's critically damped pair; for the
    high-gain observer its eigenvalues are controller A's designed at 70.205 m, in A's own loop."""
    D = gs2.depth + 20.0
    nd = S.node_design(C2, D, C2["v0"], {})
    x = nd.eq.x
    eta = nd.eq.u - gs2.u_star + nd.K_I[:, 0:4] @ (x - gs2.x_star)
    xo = np.array(tuvgen.load_model(1).f["T"](x, C2.vector())).ravel() if ctrl == "gs2-hgo" else x
    val, J = _jacobian(ctrl, with_reference(tuvgen.setup(C2, 1, ctrl), D), np.r_[x, xo, eta, D - gs2.depth, 0.0])
    _, Jr = _jacobian(ref, with_reference(tuvgen.setup(C2, 1, ref), D), np.r_[x, xo, eta, D - gs2.depth])
    assert np.abs(val).max() < 1e-9  # an equilibrium of the loop
    assert np.allclose(J[:10, :10], Jr[:10, :10], rtol=1e-12, atol=1e-12 * np.abs(Jr).max())
    assert np.array_equal(J[10:, :10], np.zeros((2, 10))) and np.allclose(J[10:, 10:], FILTER, rtol=1e-12, atol=0)
    if ctrl == "gs2-hgo":
        la = tuvgen.setup(C2, 1, "lqi-hgo", depth=D)
        _, Ja = _jacobian("lqi-hgo", la, np.r_[x, xo, 0.0, 0.0])
        key = lambda ev: ev[np.lexsort((np.round(ev.imag, 6), np.round(ev.real, 6)))]
        assert np.allclose(key(np.linalg.eigvals(J[:10, :10])), key(np.linalg.eigvals(Ja)), rtol=1e-7, atol=1e-7)


def _run(ctrl, references, T):
    ls = tuvgen.setup(C2, 1, ctrl)
    sim = tuvgen.Simulator(1, ctrl)
    return tuvgen.simulate(sim, ls, np.zeros(4), T, schedule=build_schedule(ls, (), references))


def test_a_step_no_longer_kicks_the_attitude_and_a_long_one_travels_at_the_rate_limit(gs2):
    d0 = gs2.depth
    refs = [(10.0, d0 + 2.0, 0.0), (80.0, d0 + 12.0, 0.0)]
    r2, ra = _run("gs2-hgo", refs, 260.0), _run("lqi-hgo", refs[:1], 80.0)
    step = lambda r: np.degrees(np.abs(r.y[(r.t >= 10) & (r.t < 80), 1]).max())
    assert step(ra) > 15.0             # controller A: 18 deg of attitude on a 2 m step (docs/guide/controllers.md)
    assert step(r2) < 0.15 * step(ra)  # gs2-hgo: 1.3 deg
    assert np.abs(r2.y[(r2.t >= 70) & (r2.t < 80), 0] - (d0 + 2.0)).max() < 0.05  # and it arrived
    # the 10 m step: the vehicle sinks at the filter's limit in the middle of the traverse (not the 10 m / (e TAU)
    # = 0.74 m/s of the linear filter), and arrives
    mid = (r2.t >= 120) & (r2.t <= 160)
    rate = np.polyfit(r2.t[mid], r2.y[mid, 0], 1)[0]
    assert rate == pytest.approx(RATE_DOWN, rel=0.02)
    assert r2.success and abs(r2.y[-1, 0] - (d0 + 12.0)) < 1e-3
    assert np.degrees(np.abs(r2.y[:, 1]).max()) < 2.0


def test_the_horizon_of_a_reference_change_covers_the_traverse(gs2):
    """A 38 m step travelled at 0.1 m/s takes 380 s: the default horizon after it is the design's settling plus
    that (a law that takes r as given, controller A, keeps its horizon)."""
    d0 = gs2.depth
    down, up = with_reference(gs2, d0 + 38.0), with_reference(with_reference(gs2, d0 + 38.0), d0 - 45.0)
    assert down.T_default == pytest.approx(gs2.T_default + 38.0 / RATE_DOWN, rel=1e-12)
    assert up.T_default >= gs2.T_default + 83.0 / RATE_UP  # from 88.205 m to 5.205 m (never shorter than before)
    la = tuvgen.setup(C2, 1, "lqi-hgo")
    assert with_reference(la, d0 + 38.0).T_default == la.T_default
