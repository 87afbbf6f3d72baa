"""The linear tail (tuvgen.loop.tail): tail.c's one-call tail against the numpy tail it replaces on the adaptive
engine, and both against SciPy's expm of the loop's Jacobian, on real quiet states of Table 5.1's loops; the
eigenbasis's condition decided by the 1-norm bound equals numpy's SVD condition number's decision."""
from __future__ import annotations

import numpy as np
import pytest
from scipy.linalg import expm

from tuvgen.loop import Simulator, setup, simulate_batch
from tuvgen.loop import tail as tail_mod
from tuvgen.loop.vectors import CONTROLLER_DATA
from tuvgen.model import params


@pytest.fixture(scope="module")
def quiet_states():
    """(sim, [(s, t, pp, pc, c, e, T)]): the tails the engine asked for in real runs (C1, n = 1, 16 sign
    patterns at 3 deg, deg/s) of the state- and output-feedback loops."""
    out = []
    for ctl in ("lq-state", "lq-hgo"):
        sim, ls = Simulator(1, ctl), setup(params.case("C1"), 1, ctl)
        calls, native = [], sim._tail
        sim._tail = lambda *a, calls=calls, native=native: calls.append(a) or native(*a)
        W = np.radians([[a * 3.0, b * 3.0, c * 3.0, d * 3.0] for a in (1, -1) for b in (1, -1)
                        for c in (1, -1) for d in (1, -1)])
        res = simulate_batch(sim, ls, W, finish="predict", on_slack="continue", workers=1)
        sim._tail = native
        assert all(r.integration["status"] == "predicted" for r in res) and len(calls) == len(W)
        out.append((sim, calls))
    return out


def test_c_tail_equals_numpy_tail_and_expm(quiet_states):
    """The same decision and s(T) as the numpy tail (rounding: 1e-12), and s(T) = s_eq + expm(J (T - t))
    (s - s_eq) with J the loop's Jacobian at s_eq (SciPy's Pade expm: an independent matrix exponential)."""
    for sim, calls in quiet_states:
        for s, t, pp, pc, c, e, T in calls:
            got = sim._tail(s, t, pp, pc, c, e, T)
            ref = tail_mod.predict_tail(sim._jac, sim._du, sim.n, s, t, (pp, pc, c, e), T)
            assert got is not None and ref is not None
            assert got["t"] == ref["t"] == t
            np.testing.assert_allclose(got["s_eq"], ref["s_eq"], rtol=0, atol=1e-12)
            np.testing.assert_allclose(got["s_T"], ref["s_T"], rtol=0, atol=1e-12)
            J = np.asarray(sim._jac(got["s_eq"], t, pp, pc, c, e)[0])
            x_T = got["s_eq"] + expm(J * (T - t)) @ (np.asarray(s) - got["s_eq"])
            np.testing.assert_allclose(got["s_T"], x_T, rtol=0, atol=1e-10)
            assert np.max(np.abs(got["s_T"] - got["s_eq"])) < 1e-6  # T is far: the transient has died out


def test_c_tail_refuses_as_numpy_does(quiet_states):
    """A wing limit the prediction would cross (u_limit 1e-3 rad) and a horizon that ends inside the transient:
    both tails refuse the first (tail.c's outcome: the input limit or Newton) and agree on the second."""
    for sim, calls in quiet_states:
        s, t, pp, pc, c, e, T = calls[0]
        small = CONTROLLER_DATA.replace(c, u_limit=1e-3)
        sim._tail.outcomes = {}
        assert sim._tail(s, t, pp, pc, small, e, T) is None
        assert tail_mod.predict_tail(sim._jac, sim._du, sim.n, s, t, (pp, pc, small, e), T) is None
        assert set(sim._tail.outcomes) <= {1, 5}
        got = sim._tail(s, t, pp, pc, c, e, t + 0.05)
        ref = tail_mod.predict_tail(sim._jac, sim._du, sim.n, s, t, (pp, pc, c, e), t + 0.05)
        assert (got is None) == (ref is None)
        if got is not None:
            np.testing.assert_allclose(got["s_T"], ref["s_T"], rtol=0, atol=1e-12)
        sim._tail.outcomes = None


def test_condition_bound_hands_back_where_it_cannot_decide(quiet_states, monkeypatch):
    """COND_MAX set just above / below the real eigenbasis's cond_2 (inside the bound's factor): tail.c hands the
    decision back (outcome 6) and numpy's SVD makes it: a prediction, then a refusal."""
    sim, calls = quiet_states[1]
    s, t, pp, pc, c, e, T = calls[0]
    ref = tail_mod.predict_tail(sim._jac, sim._du, sim.n, s, t, (pp, pc, c, e), T)
    J = np.asarray(sim._jac(ref["s_eq"], t, pp, pc, c, e)[0])
    cond = np.linalg.cond(np.linalg.eig(J)[1])
    for factor, predicted in ((1.5, True), (0.9, False)):
        monkeypatch.setattr(tail_mod, "COND_MAX", cond * factor)
        sim._tail.outcomes = {}
        out = sim._tail(s, t, pp, pc, c, e, T)
        assert sim._tail.outcomes == {6: 1} and (out is not None) is predicted
        if predicted:
            np.testing.assert_allclose(out["s_T"], ref["s_T"], rtol=0, atol=1e-12)
    sim._tail.outcomes = None


def test_condition_bound_decides_as_the_svd():
    """near_defective(V, V^-1) is np.linalg.cond(V) >= COND_MAX on 8 x 8 matrices of condition numbers 1 to 1e12,
    many inside the band where the 1-norm bound alone cannot decide."""
    rng = np.random.default_rng(5)
    seen = {"band": 0, True: 0, False: 0}
    for k in range(400):
        U = np.linalg.qr(rng.standard_normal((8, 8)))[0]
        W = np.linalg.qr(rng.standard_normal((8, 8)))[0]
        kappa = 10 ** rng.uniform(0, 12) if k % 2 else 10 ** rng.uniform(7, 9)
        V = U @ np.diag(np.geomspace(1.0, 1.0 / kappa, 8)) @ W.T
        if k % 3 == 0:  # complex bases, as the eigenvectors of a real matrix's conjugate pairs
            V = V + 1j * (U @ np.diag(np.geomspace(1.0, 1.0 / kappa, 8)) @ U.T) * 0.5
        Vi = np.linalg.inv(V)
        want = bool(np.linalg.cond(V) >= tail_mod.COND_MAX)
        assert tail_mod.near_defective(V, Vi) is want
        c1 = np.abs(V).sum(axis=0).max() * np.abs(Vi).sum(axis=0).max()
        seen["band" if tail_mod.COND_MAX / 8 <= c1 < 8 * tail_mod.COND_MAX else want] += 1
    assert min(seen.values()) >= 20, seen


def test_a_loop_too_large_for_tail_c_keeps_the_numpy_tail():
    """tail.c's arrays (its NS_MAX, read from its source) are tail.py's NS_MAX; a loop of more states is not
    given the C tail (the engine then keeps the numpy one)."""
    import re
    from importlib import resources
    from types import SimpleNamespace
    src = resources.files("tuvgen.loop.native").joinpath("tail.c").read_text()
    assert int(re.search(r"#define NS_MAX (\d+)", src).group(1)) == tail_mod.NS_MAX
    fake = lambda ns, nu: (SimpleNamespace(in_sizes=[ns, 1, 1, 1, 1, 1, 1], out_shapes=[(ns, ns), (ns, 1), (ns, 1)]),
                           SimpleNamespace(out_shapes=[(nu, ns), (nu, 1)]))
    assert tail_mod.NativeTail.fits(*fake(tail_mod.NS_MAX, 2))
    assert not tail_mod.NativeTail.fits(*fake(tail_mod.NS_MAX + 1, 2))


def test_the_numpy_tail_on_the_virtual_machines_functions(quiet_states):
    """RK4 without a compiler keeps CasADi's VM functions (DM results): its numpy tail decides and predicts as the
    compiled functions' numpy tail (the same model on two backends; rounding: 1e-12)."""
    sim_c, calls = quiet_states[0]
    vm = Simulator(1, "lq-state", method="rk4", compiled=False)
    assert vm._tail is None
    for s, t, pp, pc, c, e, T in calls[:4]:
        got = vm.predict_tail(s, t, pp, pc, c, e, T)
        ref = tail_mod.predict_tail(sim_c._jac, sim_c._du, 1, s, t, (pp, pc, c, e), T)
        assert got is not None and ref is not None
        np.testing.assert_allclose(got["s_T"], ref["s_T"], rtol=0, atol=1e-12)
        np.testing.assert_allclose(got["s_eq"], ref["s_eq"], rtol=0, atol=1e-12)
