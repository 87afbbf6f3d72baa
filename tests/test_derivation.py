"""The SymPy Lagrangian derivation against the closed forms of model.md (typed in independently
in tests/closed_forms.py), and regeneration of the committed code."""
from __future__ import annotations

import functools
import random

import numpy as np
import pytest
import sympy as sp

from derive.emit import param_names, render
from derive.lagrange import derive
from tests.closed_forms import closed_forms
from tests.mp_lambdify import mp_lambdify
from tuvgen.model import generated_dir
from tuvgen.model.params import case

NAMES = param_names()
# a sea state of the random tests: current [m/s], shear [1/s], heave [m], its rate [m/s] and acceleration [m/s^2]
SEA_RANGES = {"c0": (-0.8, 0.8), "c1": (-0.01, 0.01), "z0": (-2.0, 2.0), "z0dot": (-1.0, 1.0), "z0ddot": (-1.0, 1.0)}


@functools.cache
def _derived(n):
    """derive(n, NAMES), once per order in this module (both tests of n = 1, 2 read the same model)."""
    return derive(n, NAMES)


def _reduces_to_zero(e, q) -> bool:
    """expand_trig + Pythagoras: decides trigonometric-polynomial identities like ours."""
    e = sp.expand(sp.expand_trig(e))
    for _ in range(4):
        if e == 0:
            return True
        e = sp.expand(e.replace(
            lambda t: t.is_Pow and t.base.func == sp.sin and t.exp.is_Integer and t.exp >= 2,
            lambda t: (1 - sp.cos(t.base.args[0]) ** 2) * sp.sin(t.base.args[0]) ** (t.exp - 2)))
    return e == 0


@pytest.mark.parametrize("n", [1, 2])
def test_lagrange_equals_closed_forms_identically(n):
    """E, F (with the v0 and dv0/dt terms, the current and the heave), tau_bg and y: exact symbolic identity."""
    m = _derived(n)
    cf = closed_forms(m, NAMES)
    for key in ("E", "F", "tau_bg", "y"):
        derived = getattr(m, key)
        for idx, (a, b) in enumerate(zip(derived, cf[key])):
            assert _reduces_to_zero(a - b, m.q), f"n={n} {key}[{idx}] differs from model.md"


def _random_state(m, rng):
    st = {s: rng.uniform(-1.3, -0.2) for s in m.q[:-1]}
    st[m.q[-1]] = rng.uniform(-0.4, 0.4)
    st.update({s: rng.uniform(-0.3, 0.3) for s in m.qd})
    st[m.u[0]], st[m.u[1]] = rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5)
    return st


@pytest.mark.parametrize("n", [1, 2, 3, 5])
def test_lagrange_equals_closed_forms_numerically(n):
    """All four terms incl. the hydrodynamics, at random states, v0dot != 0, in a random sheared current with a
    heaving tow point: 1e-12 relative."""
    m = _derived(n)
    cf = closed_forms(m, NAMES)
    args = m.q + m.qd + m.u + m.p
    rng = random.Random(n)
    pv = case("C2").vector()
    for key in ("E", "F", "tau_bg", "tau_h"):
        f_der = mp_lambdify(args, getattr(m, key))
        f_cf = mp_lambdify(args, cf[key])
        for _ in range(5):
            st = _random_state(m, rng)
            pvals = list(pv)
            pvals[NAMES.index("v0dot")] = rng.uniform(-0.5, 0.5)
            for k, (lo, hi) in SEA_RANGES.items():
                pvals[NAMES.index(k)] = rng.uniform(lo, hi)
            vals = [st[s] for s in m.q + m.qd + m.u] + pvals
            a = np.array(f_der(*vals).tolist(), dtype=float)
            b = np.array(f_cf(*vals).tolist(), dtype=float)
            scale = np.max(np.abs(b)) + 1e-300
            assert np.max(np.abs(a - b)) <= 1e-12 * scale, f"n={n} {key}: {np.max(np.abs(a - b)) / scale:.2e}"


def test_regeneration_is_byte_identical():
    """A fresh derivation of n = 1 and 2 equals the committed generated/ files byte for byte
    (this process has its own random hash seed, so ordering must not depend on it)."""
    for n in (1, 2):
        files, _ = render(n)
        d = generated_dir() / f"n{n}"
        for rel, data in files.items():
            assert (d / rel).read_bytes() == data, f"generated/n{n}/{rel} is stale: run make derive N={n}"


def test_bad_derive_options():
    with pytest.raises(ValueError, match="n must be an integer"):
        derive(0, NAMES)
    with pytest.raises(ValueError, match="angle-of-attack"):
        derive(1, NAMES, aoa="tanh")
