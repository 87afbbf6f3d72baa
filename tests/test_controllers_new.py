"""The controllers beyond the dissertation (issue 23), each against an independent check.

- feedback linearisation: on the true state of the n = 1 plant, away from the wing limit, the closed loop's
  (y, ydot) is the designed linear chain's response (its matrix exponential), to 1e-6, integrated by SciPy's
  DOP853 on the loop's own expression (not the engine);
- its internal dynamics: none on n = 1, 2n - 2 stable transmission zeros on n = 2, each a point where the
  Rosenbrock matrix loses rank;
- gain scheduling: at the grid's nodes the scheduled design inside the loop's expression equals the
  single-point designs (tuvgen.design at that equilibrium) bit for bit; between nodes the interpolation error
  falls with the spacing (second order); the wings do not depend on the reference (bumpless), and at the
  design point the loop's linearisation is controller A's.
"""
from __future__ import annotations

import casadi as ca
import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.linalg import expm

import tuvgen
from tests.buffered import buffered
from tuvgen.control import schedule as S
from tuvgen.control.linearising import chain_gain, chain_matrix, zero_dynamics
from tuvgen.loop.closedloop import build
from tuvgen.loop.setup import initial_state
from tuvgen.loop.vectors import CONTROLLER_DATA
from tuvgen.model import params

C2 = params.case("C2")


def test_feedback_linearisation_gives_the_designed_linear_response():
    ls = tuvgen.setup(C2, 1, "fl-state")
    f = build(1, "fl-state")
    pp, pc = C2.vector(), C2.vector()
    w0 = np.radians([0.3, -0.3, 0.2, 0.2])
    s0 = initial_state(ls, w0)
    T = 20.0
    t_eval = np.linspace(0, T, 201)
    sdot = buffered(f, None, None, pp, pc, ls.c, ls.e)  # f(s, t, ...)[0], its numbers (tests/buffered.py)
    sol = solve_ivp(lambda t, s: sdot(s, t), (0, T), s0, method="DOP853", rtol=1e-11, atol=1e-12, t_eval=t_eval)
    assert sol.success
    m = tuvgen.load_model(1)
    z = np.array([np.array(m.f["T"](x, pp)).ravel() for x in sol.y[:4].T])
    u = np.array([np.array(f(s, t, pp, pc, ls.c, ls.e)[1]).ravel() for t, s in zip(sol.t, sol.y.T)])
    assert np.abs(u).max() < np.radians(29.0)  # away from the wing limit: the law is exact
    r = ls.data["r"]
    A = chain_matrix(chain_gain())
    zeta0 = np.r_[z[0, :2] - r, z[0, 2:], 0.0, 0.0]
    lin = np.array([expm(A * t) @ zeta0 for t in t_eval])
    assert np.abs(z[:, :2] - r - lin[:, :2]).max() < 1e-6       # y [m, rad]
    assert np.abs(z[:, 2:] - lin[:, 2:4]).max() < 1e-6          # ydot [m/s, rad/s]
    assert np.abs(z[0, :2] - r).max() > 0.3                      # and it did move: a 0.45 m initial depth error


def test_feedback_linearisation_internal_dynamics():
    for n, count in ((1, 0), (2, 2)):
        eq = tuvgen.find_equilibrium(C2, n)
        lin = tuvgen.control.linearize(eq)
        zs = zero_dynamics(lin.A, lin.B, lin.C)
        assert len(zs) == count == 2 * n - 2
        for s0 in zs:  # each is a rank drop of the Rosenbrock matrix, found independently by its SVD
            M = np.block([[s0 * np.eye(lin.A.shape[0]) - lin.A, -lin.B], [lin.C, np.zeros((2, 2))]])
            sv = np.linalg.svd(M, compute_uv=False)
            assert sv[-1] < 1e-8 * sv[0]
        assert np.all(zs.real < 0)  # stable zero dynamics: the upper cable is damped by its drag


@pytest.fixture(scope="module")
def gs():
    return tuvgen.setup(C2, 1, "gs-hgo")


def test_schedule_equals_single_point_designs_at_the_nodes(gs):
    C = CONTROLLER_DATA.unpack(gs.c)
    depths, v0s = C["gs_depths"], C["gs_v0"]
    d, v = ca.SX.sym("d"), ca.SX.sym("v")
    c_sym, Cs = CONTROLLER_DATA.sym("c")
    I = S.interpolate(Cs["gs_table"], Cs["gs_depths"], Cs["gs_v0"], d, v)  # the loop's own expression
    f = ca.Function("sched", [c_sym, d, v], [I["K_I"], I["u_star"], I["x_star"], I["L"]])
    for i, j in ((0, 0), (7, 1), (9, 1), (14, 2), (16, 1)):
        nd = S.node_design(C2, depths[i], v0s[j], {})
        K_I, u_s, x_s, L = (np.array(a) for a in f(gs.c, depths[i], v0s[j]))
        assert np.array_equal(K_I, nd.K_I) and np.array_equal(L, nd.L)
        assert np.array_equal(u_s.ravel(), nd.eq.u) and np.array_equal(x_s.ravel(), nd.eq.x)
    # the design depth is a node (up to its last bit: L cos 60 deg + L_v is 50.205000000000005 m): controller A
    assert np.allclose(np.array(f(gs.c, gs.depth, C2["v0"])[0]), gs.design.K_I, rtol=1e-12, atol=0)


def test_schedule_converges_with_the_grid():
    P = 78.955  # midway between the nodes of every grid below, where u* bends fastest (C2's deep end)
    exact = S.node_design(C2, P, 4.0, {})
    errs = []
    for h in (10.0, 5.0, 2.5):
        nodes = np.array([P - h / 2, P + h / 2])
        tab = S.schedule_table(C2, {}, nodes, [4.0])
        I = S.interpolate(tab, nodes, np.array([4.0]), P, 4.0)
        errs.append((np.abs(I["u_star"] - exact.eq.u).max(), np.abs(I["K_I"] - exact.K_I).max()))
    errs = np.array(errs)
    assert np.all(errs[1:] < errs[:-1] / 3)  # second order: about 4x per halving
    assert errs[1, 0] < np.radians(0.3)      # the schedule's 5 m spacing: u* within 0.3 deg


def test_schedule_is_bumpless_and_is_controller_a_at_the_design_point(gs):
    f = build(1, "gs-hgo")
    fa = build(1, "lqi-hgo")
    s, t, pp, pc, c, e = (ca.SX.sym(f.name_in(i), f.size1_in(i)) for i in range(6))
    u = f(s, t, pp, pc, c, e)[1]
    r = c[CONTROLLER_DATA.slice("r")]
    assert not ca.depends_on(u, r)  # a reference step never jumps the wings
    # linearisation at the CEP: (x, z_hat, xi = -K_e w_e) maps controller A's loop onto this one's (the
    # schedule's own state, sigma, only follows the reference)
    la = tuvgen.setup(C2, 1, "lqi-hgo")
    J = []
    for F, ls in ((f, gs), (fa, la)):
        st = ca.SX.sym("st", F.size1_in(0))
        jf = ca.Function("j", [st, pp, pc, c, e], [ca.jacobian(F(st, 0, pp, pc, c, e)[0], st)])
        J.append(np.array(jf(initial_state(ls, np.zeros(4)), C2.vector(), C2.vector(), ls.c, ls.e)))
    Jg, Ja = J
    M = np.eye(10)
    M[8:10, 8:10] = -gs.design.K_I[:, 4:6]
    assert np.allclose(Jg[:10, :10], M @ Ja @ np.linalg.inv(M), rtol=1e-9, atol=1e-9 * np.abs(Ja).max())


def test_schedule_at_another_depth_is_the_frozen_design_there(gs):
    """At the equilibrium of the loop at 70.205 m (a node, 20 m below the design point) the linearisation's
    eigenvalues are those of controller A designed there, in its own loop, plus the schedule filter's."""
    from tuvgen.loop.controllers.gain_scheduled import TAU_SCHEDULE
    from tuvgen.loop.setup import with_reference
    D = gs.depth + 20.0
    ls = with_reference(gs, D)
    nd = S.node_design(C2, D, C2["v0"], {})
    m = tuvgen.load_model(1)
    x = nd.eq.x
    K_x = nd.K_I[:, 0:4]
    eta = nd.eq.u - gs.u_star + K_x @ (x - gs.x_star)
    s0 = np.r_[x, np.array(m.f["T"](x, C2.vector())).ravel(), eta, D - gs.depth]
    f = build(1, "gs-hgo")
    s = ca.SX.sym("s", f.size1_in(0))
    sd = f(s, 0, C2.vector(), C2.vector(), ls.c, ls.e)[0]
    F = ca.Function("lin", [s], [sd, ca.jacobian(sd, s)])
    val, J = (np.array(v) for v in F(s0))
    assert np.abs(val).max() < 1e-9  # it is an equilibrium of the loop
    ev = np.linalg.eigvals(J)
    # controller A designed at D, in its own loop at its equilibrium (the observer's coupling included)
    la = tuvgen.setup(C2, 1, "lqi-hgo", depth=D)
    fa = build(1, "lqi-hgo")
    sa = ca.SX.sym("sa", fa.size1_in(0))
    Ja = np.array(ca.Function("ja", [sa], [ca.jacobian(fa(sa, 0, C2.vector(), C2.vector(), la.c, la.e)[0], sa)])(
        np.r_[x, s0[4:8], 0.0, 0.0]))
    want = np.r_[np.linalg.eigvals(Ja), -1.0 / TAU_SCHEDULE]
    assert np.allclose(np.abs(nd.K_I), np.abs(la.design.K_I))
    key = lambda e: np.lexsort((np.round(e.imag, 6), np.round(e.real, 6)))
    assert np.allclose(ev[key(ev)], want[key(want)], rtol=1e-7, atol=1e-7)


def test_where_the_wings_lose_the_outputs():
    """det(dphi/du) is bounded away from 0 over the operating range and vanishes where physics says it must: no
    flow (no lift) and a vertical cable (the depth cannot be moved to first order)."""
    from tuvgen.control.linearising import wing_jacobian_det
    m = tuvgen.load_model(1)
    eq = tuvgen.find_equilibrium(C2, 1)
    lim = np.radians(30.0)
    dets = [wing_jacobian_det(m, tuvgen.find_equilibrium(C2, 1, d).x, [a, b], C2.vector())
            for d in (5.205, 50.205, 85.205) for a in (-lim, 0, lim) for b in (-lim, 0, lim)]
    assert min(dets) > 150
    assert abs(wing_jacobian_det(m, eq.x, eq.u, C2.perturbed(v0=0.01).vector())) < 1e-6 * min(dets)
    assert abs(wing_jacobian_det(m, np.array([-1e-3, 0, 0, 0]), eq.u, C2.vector())) < 1e-2 * min(dets)
