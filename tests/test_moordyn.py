"""MoorDyn as a peer: the same cable in MoorDyn 2 (pip install moordyn; the lumped-mass cable code of OpenFAST)
against tuvgen's cross-flow, distributed cable at n = 20.

MoorDyn's cable: 100 m, 0.95 kg/m, diameter d_c (it displaces 0.69 kg/m), normal and tangential drag Cd_n, Cd_t
(the Morison form tuvgen's crossflow option restates), nearly inextensible (EA = 1e7 N: 0.2 mm/m at the tow
tension), 50 segments; towed as tuvgen tows it: the tow point fixed and the water flowing past at v0 (a uniform
current), tuvgen's vehicle-end force at the C2 equilibrium applied at the free end; steady state by
time-stepping (tuvgen.studies.cable.moordyn_steady_state writes the input file from parameters.toml; the test
checks what it wrote). Targets (issue 14): every 20 m chord angle within 1 deg, the end depth within 0.5 m,
the tow-point tension within 5 % (issue 14 also asked for at most 60 s: a benchmark figure, not a test).

Under a 1 m, 8 s tow-point heave both cables are driven kinematically at both ends: tuvgen's C2 vehicle on its
n = 20 cable flies under the registered lq-state controller, trimmed at the plant's equilibrium inputs, run as every
closed loop is (tuvgen.studies.cable.tuvgen_heave_response: setup, Simulator, simulate with a tuvgen.sea.Heave), and
MoorDyn's cable, both ends coupled, follows the same tow point and the same displacement of the lower end from
its own steady position (moordyn_heave_response). Targets (issue 14): the tow tension's mean and peak-to-peak
over the last two cycles within 5 %, the phase of its fundamental within 10 deg.

MoorDyn's results are kept in the compiled-code cache by the content of their input (tests/peer_cache.py): a warm
run compares against MoorDyn's result for the same input without time-stepping it again.
"""
from __future__ import annotations

import math
import re
import time

import numpy as np
import pytest

from tests import peer_cache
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
    md = peer_cache.moordyn_steady_state(C2, e["F_vehicle"], e["nodes"][-1])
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


@pytest.fixture(scope="module")
def heave(peer):
    """Both cables under the 1 m, 8 s tow-point heave (6 cycles, built up over the first 2)."""
    _, md, _, _ = peer
    t0 = time.perf_counter()
    ours = study.tuvgen_heave_response(C2, N, CABLE, amplitude=1.0, period=8.0)
    theirs = peer_cache.moordyn_heave_response(C2, md, ours)
    return ours, theirs, study.compare_heave(ours, theirs), {
        "tuvgen": ours["wall_s"], "moordyn": theirs["wall_s"], "total": time.perf_counter() - t0}


def test_heave_runs_start_at_rest_on_the_same_ends(peer, heave):
    """tuvgen's heave run starts at the steady comparison's equilibrium, with the heave of tuvgen.sea's regular
    swell and its build-up; MoorDyn's cable, both ends held at the steady ends, settles to its free-end steady
    state; the vehicle stays near its equilibrium under its controller."""
    e, md, _, _ = peer
    ours, theirs, _, _ = heave
    from tuvgen.model.equilibrium import design_depth
    from tuvgen.sea.waves import regular_heave
    assert np.allclose(ours["hinge"][0], e["nodes"][-1], atol=1e-9)
    assert abs(ours["tow_tension"][0] / e["tow_tension"] - 1) < 1e-9
    swell = regular_heave(1.0, 8.0, math.pi / 2).with_build_up(16.0)
    assert np.allclose(ours["tow"][:, 1], swell.z0(ours["t"]), atol=1e-12)
    assert ours["controller"] == "lq-state" and ours["status"] == "held at sea", ours["status"]
    assert theirs["settled"] and abs(theirs["tow_tension"][0] / md["tow_tension"] - 1) < 1e-4, theirs["settle_s"]
    assert np.max(np.abs(np.degrees(ours["attitude"]))) < 1.0
    assert np.max(np.abs(ours["depth"] - design_depth(C2))) < 0.25
    assert np.max(np.abs(ours["u"])) < np.radians(29.0)  # never at the wings' limit


def test_tension_response_to_tow_point_heave(heave):
    """A 1 m, 8 s tow-point heave (built up over 16 s), the tow-point tension over the last two cycles: tuvgen's
    cross-flow, distributed n = 20 plant (the C2 vehicle under its LQ controller, from its equilibrium) against
    MoorDyn's cable driven at both ends (its tow point by the same heave, its lower end by tuvgen's hinge
    displacement from its own steady position): mean and peak-to-peak within 5 %, the phase of the
    fundamental (least squares at 2 pi / 8 s) within 10 deg."""
    ours, theirs, c, t = heave
    a, b = c["tuvgen"], c["moordyn"]
    report = (f"tow tension over {c['window_s'][0]:.2f}-{c['window_s'][1]:.2f} s: mean tuvgen {a['mean']:.1f} vs "
              f"MoorDyn {b['mean']:.1f} N ({100 * c['mean_rel_diff']:+.2f} %), peak-to-peak {a['ptp']:.1f} vs "
              f"{b['ptp']:.1f} N ({100 * c['ptp_rel_diff']:+.2f} %), fundamental {a['amplitude']:.1f} vs "
              f"{b['amplitude']:.1f} N at {a['phase_deg']:.2f} vs {b['phase_deg']:.2f} deg "
              f"({c['phase_diff_deg']:+.2f} deg); time: tuvgen {t['tuvgen']:.1f} s, MoorDyn {t['moordyn']:.1f} s "
              f"({theirs['settle_s']:.0f} s settling, coupling step {1e3 * theirs['coupling_step']:.0f} ms)")
    print(report)
    assert abs(c["mean_rel_diff"]) <= 0.05, report
    assert abs(c["ptp_rel_diff"]) <= 0.05, report
    assert abs(c["phase_diff_deg"]) <= 10.0, report


def test_the_fundamental_is_the_sinusoid_of_the_tension(heave):
    """compare_heave's fundamental, checked independently: a sinusoid sampled at the run's times with a known
    mean, amplitude and phase gives them back (to rounding), and the tuvgen tension over the window equals its
    own mean plus that fundamental within 3 % of the peak-to-peak (the response is near-sinusoidal)."""
    ours, _, c, _ = heave
    t = np.asarray(ours["t_sample"], float)
    last = t >= c["window_s"][0] - 1e-9
    tt = t[last]
    w = 2 * math.pi / 8.0
    f = study.fundamental(tt, 2400.0 + 340.0 * np.cos(w * tt - math.radians(-12.0)), 8.0)
    assert f["mean"] == pytest.approx(2400.0, abs=1.0) and f["amplitude"] == pytest.approx(340.0, rel=1e-9)
    assert f["phase_deg"] == pytest.approx(-12.0, abs=1e-9)
    a = c["tuvgen"]
    y = np.asarray(ours["tow_tension"], float)[last]
    fit = a["offset"] + a["amplitude"] * np.cos(w * tt - math.radians(a["phase_deg"]))
    assert np.max(np.abs(y - fit)) <= 0.03 * a["ptp"], np.max(np.abs(y - fit)) / a["ptp"]



def test_shape_and_tensions_in_a_sheared_current_match_moordyn(peer):
    """A sheared current c(z) = 1.0 - 0.008 z [m/s] (issue 15: every relative velocity of the derivation sees
    it) against MoorDyn's current profile file with the same c(z): the issue-14 thresholds hold (measured: chords
    within 0.06 deg, tow tension within 0.1 %), and the still-water cable misses them against the same MoorDyn run
    (chords 2.6 deg, tension 58 % off): the comparison sees the current."""
    from tuvgen.sea import Current
    p = C2.perturbed(current=Current(1.0, -0.008))
    e = study.solve_order(p, N, CABLE)
    md = peer_cache.moordyn_steady_state(p, e["F_vehicle"], e["nodes"][-1])
    # MoorDyn's water flows past at -(v0 - c(z)): 3.0 m/s at the surface, 3.8 m/s at 100 m
    assert md["converged"] and "\n-100.0 -3.8 0 0\n0.0 -3.0 0 0" in study._current_profile(p, 100.0)
    c = study.compare(e, md, p)
    assert np.all(np.abs(c["chord_angle_diff_deg"]) <= 1.0) and abs(c["end_depth_diff"]) <= 0.5, c
    assert abs(c["tow_tension_rel_diff"]) <= 0.05, c
    still = study.compare(peer[0], md, p)  # the still-water cable: the peer fixture's solve_order(C2, N, CABLE)
    assert np.max(np.abs(still["chord_angle_diff_deg"])) > 2.0 and abs(still["tow_tension_rel_diff"]) > 0.3
