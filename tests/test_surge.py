"""The ship's surge at the tow point (issue 26, item 2): the irregular sea's surface through the ship's surge RAO
([ship] surge_rao, surge_phase of a conditions file), the same realisation as the heave, drives the towing speed
v0 + dx_s/dt and dv0/dt + d2x_s/dt2 as the adaptive engine's signal.

Reference: DOP853 (rtol 1e-9) on the same compiled loop with the towing speed given directly, v0(t) and dv0/dt
written at every evaluation into the towing-profile entries of e (a ramp centred on t whose value and slope there
are the surge's), the surge slots left at zero: a different path into the plant's parameters than the signal's.
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from tuvgen.errors import ParameterError
from tuvgen.loop import Simulator, setup, simulate
from tuvgen.loop.result import Status
from tuvgen.loop.setup import initial_state
from tuvgen.loop.vectors import ENVIRONMENT
from tuvgen.model import params
from tuvgen.sea import load_sea_state, realise_sea
from tuvgen.studies.spec import run_spec, sea_state

C2 = params.case("C2")
SURGE = ((0.3, 0.6, 1.0, 1.6), (0.9, 0.7, 0.3, 0.05), tuple(math.radians(v) for v in (90, 80, 40, 0)))


def test_surge_is_the_surface_through_its_rao():
    """x_s = sum a_i |R_s(w_i)| cos(w_i t + phi_i + phase_s(w_i)): the surface's own harmonics (those of the heave
    without a heave RAO, z0 = -eta), so heave and surge are phase-consistent."""
    hv = realise_sea(2.0, 8.0, seed=5, n=40, surge_rao=SURGE)
    s = hv.surge
    np.testing.assert_array_equal(s.w, hv.w)
    np.testing.assert_allclose(s.a, -hv.a * np.interp(hv.w, SURGE[0], SURGE[1]), rtol=1e-15)
    np.testing.assert_allclose(s.phi, hv.phi + np.interp(hv.w, SURGE[0], SURGE[2]), rtol=1e-15)
    t = np.linspace(0, 30, 7)
    eta = -hv.z0(t)
    assert np.max(np.abs(s.z0(t) - np.sum(s.a * np.cos(np.outer(t, s.w) + s.phi), axis=1))) < 1e-12
    assert np.std(s.z0(np.linspace(0, 600, 6001))) < np.std(eta) * 1.0  # |R_s| < 1 everywhere
    assert realise_sea(2.0, 8.0, seed=5, n=40).surge is None
    built = hv.with_build_up(16.0)
    assert built.surge.build_up == 16.0 and built.surge.z0(0.0) == 0.0


def test_surge_drives_the_towing_speed_as_v0_given_directly():
    sim, ls = Simulator(1, "lqi-kalman"), setup(C2, 1, "lqi-kalman")
    hv = realise_sea(2.0, 8.0, seed=3, n=24, surge_rao=SURGE).with_build_up(16.0)
    hv = type(hv)(0 * hv.a, hv.w, hv.phi, hv.build_up, hv.surge)  # the surge alone (the heave is tested elsewhere)
    T = 30.0
    res = simulate(sim, ls, np.zeros(4), T, heave=hv)
    assert res.status is Status.HELD
    f = sim.native.compiled("f")
    pp, pc = ls.plant_params.vector(), ls.design_params.vector()
    E0 = ENVIRONMENT.unpack(ls.e)
    v0 = float(E0["v0a"])
    sv = ENVIRONMENT.slice("v0a").start

    def rhs(t, s):
        # v0(t) and dv0/dt given directly: a cubic ramp centred on t (1 s long) with that value and slope at t
        _, dx, ddx = hv.surge.derivatives(t)  # (x_s, dx_s/dt, d2x_s/dt2)
        v, dv = v0 + dx, ddx
        jump = dv / 1.5  # the ramp's slope at its middle is 1.5 (v0b - v0a) / (t2 - t1)
        e = ls.e.copy()
        e[sv:sv + 4] = v - 0.5 * jump, v + 0.5 * jump, t - 0.5, t + 0.5
        return f(s, t, pp, pc, ls.c, e)[0].ravel()
    ref = solve_ivp(rhs, (0, T), initial_state(ls, np.zeros(4)), method="DOP853", rtol=1e-9, atol=1e-11,
                    t_eval=res.t)
    scale = np.max(np.abs(ref.y[:4].T - ref.y[:4, :1].T), axis=0)
    assert np.max(np.abs(res.x - ref.y[:4].T) / scale) < 1e-4
    # the surge moves the vehicle: without it the run stays at its equilibrium
    still = simulate(sim, ls, np.zeros(4), T)
    assert np.max(np.abs(res.y[:, 0] - still.y[:, 0])) > 1e-3


def test_conditions_file_surge_and_its_spec(tmp_path):
    f = tmp_path / "sea.toml"
    f.write_text('[sea]\nHs = { value = 2.0, unit = "m" }\nTp = { value = 8.0, unit = "s" }\nseed = 2\n'
                 '[ship]\nomega = { value = [0.3, 0.6, 1.0, 1.6], unit = "rad/s" }\n'
                 'surge_rao = { value = [0.9, 0.7, 0.3, 0.05], unit = "m/m" }\n'
                 'surge_phase = { value = [90, 80, 40, 0], unit = "deg" }\n')
    st = load_sea_state(f)
    assert st.rao is None and st.surge_rao[1] == SURGE[1]
    hv = st.heave()
    assert hv.surge is not None and hv.describe()["surge_speed_rms_m_s"] > 0.05
    spec = run_spec(C2, 1, "lqi-kalman", finish="simulate", sea=st.spec_sea())
    assert spec["sea"]["surge_rao"][1] == list(SURGE[1])
    back = sea_state(spec).heave(spec["sea"]["seed"])  # the run's realisation from its spec
    np.testing.assert_allclose(back.surge.a, hv.surge.a, rtol=1e-15)
    f.write_text(f.read_text().replace('surge_phase = { value = [90, 80, 40, 0], unit = "deg" }\n', ""))
    with pytest.raises(ParameterError, match="surge needs both surge_rao"):
        load_sea_state(f)
