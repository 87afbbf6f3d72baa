"""Higher-order plants: the dissertation's starting state (reading 11), cable tension in results, and
runs that leave the rigid-link model (a slack link) flagged as such, never as a controller failure."""
from __future__ import annotations

import numpy as np
import pytest

import tuvgen
from tuvgen.loop import Switch, with_reference
from tuvgen.loop.result import Status
from tuvgen.studies.idmax import depth_range, patterns
from tuvgen.studies.spec import run_spec

C2 = tuvgen.case("C2")


@pytest.mark.parametrize("n", [2, 3, 5])
def test_table71_depth_ranges_come_from_the_straight_cable(n, calibration):
    """Table 7.1 prints, with each id1max, the depth range of the initial deviations. From the straight
    cable at the n = 1 CEP angle (reading 11) every printed digit is reproduced; from the plant's own
    curved equilibrium not one range is."""
    pub = calibration["id_max_lqi_depth_ranges_higher_order"][f"n{n}"]
    i1 = pub["id1_max"]
    cep = depth_range(run_spec(C2, n, "lqi-hgo", initial="cep"), [i1, i1])
    assert [round(v, 3) for v in cep] == pub["depth_range_m"]
    curved = depth_range(run_spec(C2, n, "lqi-hgo"), [i1, i1])
    assert all(abs(a - b) > 0.05 for a, b in zip(curved, pub["depth_range_m"]))


def test_cep_start_on_the_nominal_n1_plant_is_its_equilibrium():
    a = tuvgen.setup(C2, 1, "lq-state", initial="cep")
    b = tuvgen.setup(C2, 1, "lq-state")
    assert np.allclose(a.x_start, b.x_start, atol=1e-12)
    cep5 = tuvgen.setup(C2, 5, "lqi-hgo", initial="cep")
    assert np.allclose(cep5.x_start[:5], np.radians(-60.0)) and not np.allclose(cep5.x_start, cep5.plant_eq)


def test_results_carry_the_cable_tension():
    sim, ls = tuvgen.Simulator(2, "lqi-kalman"), tuvgen.setup(C2, 2, "lqi-kalman")
    r = tuvgen.simulate(sim, ls, np.zeros(4))
    m = tuvgen.load_model(2)
    eq2 = tuvgen.find_equilibrium(C2, 2)  # the LQI drives the plant to its own equilibrium and inputs
    T_eq = np.array(m.f["tension"](eq2.x, eq2.u, C2.vector())[0]).ravel()
    assert r.success and r.valid and r.tension.shape == (r.t.size, 2)
    # the run starts at the plant's equilibrium: the link tensions there (4.79 kN, 3.06 kN), the tow point highest
    assert r.tension[-1] == pytest.approx(T_eq, rel=1e-4)
    assert r.tension_min > 2.5e3 and r.tow_tension_max == pytest.approx(r.tension_max)
    d = r.to_dict()
    assert d["valid"] and d["tension_min_N"] == r.tension_min and d["tow_tension_max_N"] == r.tow_tension_max


def test_an_ascent_that_slackens_the_cable_is_invalid_not_a_controller_failure():
    """The issue's own example: controller A on the n = 2 plant, a 5 m reference step upwards at 20 s.
    It used to end as 'non-finite state'; the lowest link goes slack first, 0.96 s after the step."""
    sim, ls = tuvgen.Simulator(2, "lqi-hgo"), tuvgen.setup(C2, 2, "lqi-hgo")
    sched = [Switch(20, with_reference(ls, 45.205))]
    stop = tuvgen.simulate(sim, ls, np.zeros(4), 100.0, schedule=sched)
    assert stop.status is Status.INVALID_PHYSICS and not stop.valid
    assert stop.reason.startswith("cable segment 2 slack") and "outside the rigid-link model" in stop.reason
    assert 20.5 < stop.t_fail < 21.5 and stop.t[-1] < 23
    # integrating the rigid-link equations on (the dissertation's model) diverges; the reason says why
    on = tuvgen.simulate(sim, ls, np.zeros(4), 100.0, schedule=sched, on_slack="continue")
    assert on.status is Status.NON_FINITE and not on.valid
    assert "before it: cable segment 2 slack" in on.reason
    # the cause: the lowest node's flow along its segment passes through zero (pure cross-flow) in the
    # same 20 ms, where atan(v_z / v_x) flips the angle of attack by pi and the node drag reverses
    assert on.t_reversed_flow == pytest.approx(stop.t_fail, abs=0.021)
    m = tuvgen.load_model(2)
    k = np.searchsorted(on.t, stop.t_fail)
    vx_before, vx_at = (np.array(m.f["flow"](on.x[j], C2.vector())).ravel() for j in (k - 3, k))
    assert vx_before[1] > 0 >= vx_at[1] and min(vx_at[[0, 2, 3]]) > 0  # node 2 only


def test_the_published_id_max_deviations_compress_the_cable_at_once():
    """Measured: at w(0) = (+-3.0, +-3.0, +-3.1, +-3.1) the cable swing (3.1 deg/s on 100 m: 5.4 m/s at
    the vehicle, faster than the tow) makes the link force compressive from t = 0; tension falls below
    zero from about 1 deg/s. The dissertation's id_max lies outside the rigid-link model's validity."""
    eq = tuvgen.find_equilibrium(C2, 1)
    f = tuvgen.load_model(1).f["tension"]
    from tuvgen.model.state import with_deviation
    tmin = lambda a, b: min(float(np.array(f(with_deviation(eq.x, 1, np.radians(w)), eq.u, C2.vector())[0])[0, 0])
                            for w in patterns(a, b))
    assert tmin(0.5, 0.5) > 2e3 and tmin(1.0, 1.0) < 0 and tmin(3.0, 3.1) < -3e4


def test_the_loop_runs_on_the_improved_cable():
    """Controller B on the n = 5 plant with the cross-flow, distributed cable (issue 14's model): the loop
    settles at that plant's own equilibrium, whose link tensions the statics give independently (the
    tow-point tension 2462 N of the convergence table, against 4632 N of the dissertation's cable)."""
    cable = "crossflow,distributed"
    ls = tuvgen.setup(C2, 5, "lqi-kalman", cable=cable)
    r = tuvgen.simulate(tuvgen.Simulator(5, "lqi-kalman", cable=cable), ls, np.zeros(4))
    assert r.success and r.valid and r.inputs["cable"] == cable
    eq = tuvgen.find_equilibrium(C2, 5, cable=cable, generate=True)
    T_eq = np.array(tuvgen.load_model(5, backend="vm", cable=cable, generate=True).f["tension"](
        eq.x, eq.u, C2.vector())[0]).ravel()
    assert r.tension[-1] == pytest.approx(T_eq, rel=1e-4)
    assert r.tension[-1][0] == pytest.approx(2462.2, abs=1.0)
    with pytest.raises(Exception, match="cable"):
        tuvgen.simulate(tuvgen.Simulator(5, "lqi-kalman"), ls, np.zeros(4))
