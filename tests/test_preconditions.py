"""Numerical preconditions named before a solver runs (issue 22, item 2), from Python as from the tools."""
from __future__ import annotations

import math

import pytest

import tuvgen
from tuvgen.errors import DesignError, ParameterError

C2 = tuvgen.case("C2")


@pytest.mark.parametrize("key, value, words", [
    ("m_v", -5.0, "must not be negative"),          # find_equilibrium returned 50.205 m for it
    ("L", 1e308, "far outside any physical range"),  # "equilibrium solve did not converge (residual nan)"
    ("m_v", 1e-300, "far outside any physical range"),
    ("v0", 1e308, "far outside any physical range"),
    ("L", 10 ** 400, "finite number"),               # an integer no float holds (OverflowError)
])
def test_params_from_python_are_validated(key, value, words):
    with pytest.raises(ParameterError, match=f"{key}.*{words}|{words}.*{key}"):
        tuvgen.Params({**C2.values, key: value})


def test_params_within_range_still_build():
    """The bound is a factor 1e6 either side of nominal: a vehicle 100 x heavier is a vehicle."""
    p = tuvgen.Params({**C2.values, "m_v": C2["m_v"] * 100})
    assert p["m_v"] == C2["m_v"] * 100


def test_a_negative_tolerance_is_refused_before_a_run():
    ls = tuvgen.setup(C2, 1, "lq-state")
    sim = tuvgen.Simulator(1, "lq-state")
    for tol in (-1, 0.0, math.nan):
        with pytest.raises(ParameterError, match="tol"):
            tuvgen.simulate(sim, ls, [0, 0, 0, 0], 5.0, tol=tol)


def test_eps_and_weights_beyond_double_precision_are_named():
    eq = tuvgen.find_equilibrium(C2, 1)
    with pytest.raises(DesignError, match="eps 1e-300"):
        tuvgen.design(eq, eps=1e-300)
    import numpy as np
    with pytest.raises(DesignError, match="weight Q .*1e\\+308"):
        tuvgen.design(eq, Q=np.diag([1e308, 1, 1, 1]))
