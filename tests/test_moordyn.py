"""MoorDyn as a peer: the same cable in MoorDyn 2 (pip install moordyn; the lumped-mass cable code of OpenFAST)
against tuvgen's cross-flow, distributed cable at n = 20.

MoorDyn's cable: 100 m, 0.95 kg/m, diameter d_c (it displaces 0.69 kg/m), normal and tangential drag Cd_n, Cd_t
(the Morison form tuvgen's crossflow option restates), nearly inextensible (EA = 1e7 N: 0.2 mm/m at the tow
tension), 50 segments; towed as tuvgen tows it: the tow point fixed and the water flowing past at v0 (a uniform
current), tuvgen's vehicle-end force at the C2 equilibrium applied at the free end; steady state by
time-stepping (tuvgen.studies.cable.moordyn_steady_state writes the input file from parameters.toml; the test
checks what it wrote). Targets (issue 14): every 20 m chord angle within 1 deg, the end depth within 0.5 m,
the tow-point tension within 5 %, in at most 60 s.
"""
from __future__ import annotations

import math
import re
import time

import numpy as np
import pytest

from tuvgen.model.params import case
from tuvgen.studies import cable as study

moordyn = pytest.importorskip("moordyn", reason="MoorDyn is in the test extra: pip install moordyn")

C2 = case("C2")
CABLE = "crossflow,distributed"
N = 20


@pytest.fixture(scope="module")
def peer():
    t0 = time.perf_counter()
    e = study.solve_order(C2, N, CABLE)
    t_tuvgen = time.perf_counter() - t0
    md = study.moordyn_steady_state(C2, e["F_vehicle"], e["nodes"][-1])
    return e, md, study.compare(e, md, C2), {"tuvgen": t_tuvgen, "moordyn": md["wall_s"],
                                             "total": time.perf_counter() - t0}


def test_moordyn_input_is_the_same_cable(peer):
    """The input file MoorDyn read: the cable of parameters.toml and the force of tuvgen's equilibrium."""
    e, md, _, _ = peer
    text = md["input"]
    row = next(ln.split() for ln in text.splitlines() if ln.startswith("cable "))
    d, mass, EA, _, _, Cd, Ca, CdAx, CaAx = map(float, row[1:10])
    assert d == C2["d_c"] and mass == C2["m_c"] and Cd == C2["Cd_n"] and CdAx == C2["Cd_t"]
    assert abs(C2["rho"] * math.pi * d * d / 4 - 0.69) < 1e-4  # it displaces the cable's buoyancy 0.69 kg/m
    assert abs(0.5 * C2["rho"] * Cd * d - C2["CD_c2"]) < 1e-4 * C2["CD_c2"]  # normal drag = the dissertation's
    assert abs(Ca * C2["rho"] * math.pi * d * d / 4 - C2["a_c"]) < 1e-12 and Ca == CaAx
    assert EA >= 1e7
    free = next(ln.split() for ln in text.splitlines() if re.match(r"2\s+Free", ln))
    fx, fz = float(free[7]), float(free[9])
    assert (fx, fz) == (-e["F_vehicle"][0], e["F_vehicle"][1])  # -F_vehicle in MoorDyn's z-up axes
    assert re.search(rf"1\s+cable\s+1\s+2\s+{C2['L']!r}\s+50", text)
    assert md["converged"], f"MoorDyn not steady after {md['t_sim']} s"


def test_shape_and_tensions_match_moordyn(peer):
    e, md, c, t = peer
    diffs = np.array(c["chord_angle_diff_deg"])
    report = (f"chord angles tuvgen {np.round(c['chord_angles_deg'], 3).tolist()} MoorDyn "
              f"{np.round(c['moordyn_chord_angles_deg'], 3).tolist()} (deg); end depth {c['end_depth']:.3f} vs "
              f"{c['moordyn_end_depth']:.3f} m; tow tension {c['tow_tension']:.1f} vs {c['moordyn_tow_tension']:.1f} N; "
              f"time: tuvgen {t['tuvgen']:.1f} s, MoorDyn {t['moordyn']:.1f} s ({md['t_sim']:.0f} s simulated)")
    print(report)
    assert diffs.size == 5
    assert np.all(np.abs(diffs) <= 1.0), report
    assert abs(c["end_depth_diff"]) <= 0.5, report
    assert abs(c["tow_tension_rel_diff"]) <= 0.05, report
    assert abs(md["end_segment_tension"] / e["vehicle_tension"] - 1) <= 0.05, report


def test_within_the_ci_budget(peer):
    """The comparison (tuvgen's n = 20 derived on demand and compiled when not cached, MoorDyn's steady state)
    in at most 60 s."""
    *_, t = peer
    assert t["total"] <= 60.0, t


@pytest.mark.skip(reason="the heave exists now (tuvgen.simulate(..., heave=)), but MoorDyn's cable ends in a constant "
                         "force while tuvgen's ends in the vehicle, whose dynamics answer the heave: a like-for-like "
                         "comparison needs a cable-only tuvgen plant with a prescribed end force, which is not derived")
def test_tension_response_to_tow_point_heave():
    """A 1 m, 8 s tow-point heave: the tow-point tension of tuvgen's cross-flow, distributed n = 20 plant
    (its tow point driven by the heave of the sea-conditions issue, the vehicle held at its C2 equilibrium
    force) against MoorDyn's, cycle by cycle: mean and amplitude of the tension within 5 %, phase within
    10 deg. MoorDyn's side is ready (tuvgen.studies.cable.moordyn_heave_response)."""
    e = study.solve_order(C2, N, CABLE)
    md = study.moordyn_heave_response(C2, e["F_vehicle"], e["nodes"][-1], amplitude=1.0, period=8.0, cycles=5)
    import tuvgen  # the heaving plant: to be provided by the sea-conditions issue
    ours = tuvgen.simulate_heave(C2, N, cable=CABLE, amplitude=1.0, period=8.0, t=md["t"])
    T_md, T_us = np.asarray(md["tow_tension"]), np.asarray(ours["tow_tension"])
    last = np.asarray(md["t"]) > md["t"][-1] - 2 * md["period"]
    assert abs(T_us[last].mean() / T_md[last].mean() - 1) <= 0.05
    assert abs(np.ptp(T_us[last]) / np.ptp(T_md[last]) - 1) <= 0.05
