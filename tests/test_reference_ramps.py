"""Reference schedules with ramps (tuvgen.loop.setup.build_schedule): the commanded depth is continuous, each
ramp starting where the reference is at its time (a chained ramp once restarted from the previous ramp's start,
so the reference jumped back at every step)."""
from __future__ import annotations

import numpy as np
import pytest

import tuvgen
from tuvgen.loop.setup import build_schedule
from tuvgen.loop.vectors import CONTROLLER_DATA


def _r1(ev, t):
    C = CONTROLLER_DATA.unpack(ev.ls.c)
    return float(C["r"][0] + C["r_slope"] * np.clip(t - C["t_r0"], 0.0, max(C["t_r1"] - C["t_r0"], 0.0)))


@pytest.mark.parametrize("refs, want", [
    # two chained 5 s ramps of 2 m: (t [s], r1 - d* [m]) by hand
    ([(10, 2, 5), (20, 4, 5)], [(10, 0), (12.5, 1), (15, 2), (20, 2), (22.5, 3), (25, 4), (40, 4)]),
    # a new ramp while the first still runs starts from where it is (1 m at 15 s)
    ([(10, 2, 10), (15, 10, 5)], [(10, 0), (15, 1), (17.5, 5.5), (20, 10), (30, 10)]),
])
def test_ramps_chain_continuously(refs, want):
    ls = tuvgen.setup(tuvgen.case("C2"), 1, "lqi-hgo")
    d0 = ls.depth
    events = build_schedule(ls, (), [(t, d0 + d, rp) for t, d, rp in refs])
    for t, d in want:
        active = [e for e in events if e.t <= t]
        assert _r1(active[-1], t) == pytest.approx(d0 + d, abs=1e-12)
