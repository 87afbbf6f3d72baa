"""The waves' own water motion (issue 26, item 1: --wave-kinematics, model option water=moving).

References: the Airy closed form written out here per harmonic (e^(-k z) decay, phase, the cosh / sinh law of
finite depth and its deep-water limit, the dispersion relation), the velocity potential differentiated by finite
differences, the heave's own surface (the tow point follows it: the same realisation), Galilean invariance of the
hydrodynamic forces, the pressure-gradient (Froude-Krylov) force as a change of the buoyancy, and the still-water
run.
"""
from __future__ import annotations

import json
import math

import casadi as ca
import numpy as np
import pytest

from tuvgen.errors import ParameterError
from tuvgen.loop import Simulator, setup, simulate
from tuvgen.model import load_model, params
from tuvgen.model.options import combine, design_option
from tuvgen.sea import SeaState, realise_sea, regular_heave
from tuvgen.sea.kinematics import WaveField, dispersion

C2 = params.case("C2")
WATER = combine(None, water="moving")
G = 9.8


def _one(a=0.7, T=8.0, phi=0.4, depth=math.inf, heading="head"):
    return WaveField(np.array([a]), np.array([2 * math.pi / T]), np.array([phi]), depth, heading, 0.0, G)


def test_airy_closed_form_at_depth():
    """One harmonic: u = a w e^(-k z) along the propagation, the vertical a quarter period apart, both decaying as
    e^(-k z) with k = w^2 / g; the finite-depth law satisfies w^2 = g k tanh(k h) and is the deep water's for
    k h large; the velocities are the gradient of the potential (finite differences)."""
    f = _one()
    w, k = f.w[0], f.k[0]
    assert k == pytest.approx(w ** 2 / G, rel=1e-15)
    t, xi = 3.1, -40.0
    for z in (0.0, 10.0, 50.0):
        th = w * t + 0.4 + k * xi  # head seas: s = -1, theta = w t + phi - s k xi
        ux, uz, ax, az = f.kinematics(xi, z, t)
        amp = 0.7 * w * math.exp(-k * z)
        assert (ux, uz) == pytest.approx((-amp * math.cos(th), amp * math.sin(th)), rel=1e-12, abs=1e-15)
        assert (ax, az) == pytest.approx((amp * w * math.sin(th), amp * w * math.cos(th)), rel=1e-12, abs=1e-15)
    # the potential phi = (a g / w) C(z) sin(...) in the earth frame, z down: u = grad phi (X0, Z0)
    for depth in (math.inf, 30.0):
        fd = _one(depth=depth)
        kd = fd.k[0]
        if math.isfinite(depth):
            assert w ** 2 == pytest.approx(G * kd * math.tanh(kd * depth), rel=1e-13)
            C = lambda z: math.cosh(kd * (depth - z)) / math.cosh(kd * depth)
        else:
            C = lambda z: math.exp(-kd * z)

        def pot(x, z, tt):  # wave travelling along -X0 (head seas): eta = a cos(w t + phi + k x)
            return -(0.7 * G / w) * C(z) * math.sin(w * tt + 0.4 + kd * x)
        h = 1e-4
        for z in (5.0, 25.0):
            ux, uz, ax, az = fd.kinematics(xi, z, t)
            assert ux == pytest.approx((pot(xi + h, z, t) - pot(xi - h, z, t)) / (2 * h), rel=1e-7)
            assert uz == pytest.approx((pot(xi, z + h, t) - pot(xi, z - h, t)) / (2 * h), rel=1e-7)
            dt = 1e-5
            assert ax == pytest.approx((fd.kinematics(xi, z, t + dt)[0] - fd.kinematics(xi, z, t - dt)[0]) / (2 * dt),
                                       rel=1e-6)
    # k h large: the finite-depth formula is the deep water's
    deep, finite = _one(), _one(depth=2000.0)
    assert np.allclose(finite.kinematics(xi, 40.0, t), deep.kinematics(xi, 40.0, t), rtol=1e-12, atol=0)
    assert dispersion(np.array([0.3]), 5.0, G)[0] == pytest.approx(0.3 / math.sqrt(G * 5.0), rel=0.02)  # shallow


def test_the_surface_moves_with_the_heave_of_the_same_realisation():
    """At the tow point (xi = 0, z = 0) the water's vertical velocity is the surface's, which the tow point
    follows without an RAO: u_z = dz0/dt (both down +), for the irregular sea and the regular swell; the
    heave's RAO-free realisation is the surface's."""
    for heave in (realise_sea(2.0, 8.0, seed=3), regular_heave(1.5, 9.0, 0.3)):
        f = WaveField(np.asarray(heave.surface[0]), heave.w, np.asarray(heave.surface[1]), g=G)
        t = np.linspace(0, 60, 7)
        assert np.allclose(f.kinematics(0.0, 0.0, t)[1], heave.z0dot(t), rtol=1e-12, atol=1e-14)
        assert np.allclose(f.kinematics(0.0, 0.0, t)[3], heave.z0ddot(t), rtol=1e-12, atol=1e-13)


@pytest.mark.parametrize("depth, heading, build_up", [(math.inf, "head", 16.0), (60.0, "following", 0.0)])
def test_the_engines_series_is_the_closed_form(depth, heading, build_up):
    """The loop's form: the series about each group's reference point with its time coefficients on the signal's
    nodes (every harmonic of the realisation) is the closed form at points metres from the reference (the heave
    and surge in the offset), deep and finite depth, with the build-up; its truncation bound is small."""
    from tuvgen.sea import kinematics as kin
    h = realise_sea(2.0, 8.0, seed=1)
    f = WaveField(np.asarray(h.surface[0]), h.w, np.asarray(h.surface[1]), depth, heading, build_up, G)
    groups = kin.point_groups(1, True)
    R0 = np.array([[-99.0, -99.0, -99.7], [49.0, 49.2, 49.2]])  # the hinge node, O_v, O_t at the start
    refs = kin.group_references(R0, groups)
    nodes = kin.series_nodes(f, refs, 40.0, 0.1)
    r, z0, xs, s = ca.SX.sym("r", 2, 3), ca.SX.sym("z0"), ca.SX.sym("xs"), ca.SX.sym("s")
    rf, ch = ca.SX.sym("rf", refs.size), ca.SX.sym("ch", nodes.shape[1])
    fn = ca.Function("w", [r, z0, xs, s, rf, ch], [kin.series_expression(r, z0, xs, s, rf, ch, groups)])
    R = R0 + np.array([[1.5, -2.0, 0.3], [-1.0, 2.5, 0.8]])
    for i in (0, 150, 200):
        got = np.array(fn(R, 0.7, 0.3, kin.HEADINGS[heading], refs.ravel(), nodes[i])).reshape(3, 4)
        for p in range(3):
            ref = np.array(f.kinematics(0.3 + R[0, p], 0.7 + R[1, p], 0.1 * i))
            assert np.max(np.abs(got[p] - ref)) <= 1e-9 * max(np.max(np.abs(ref)), 1e-12)
    assert kin.series_bound(f, refs, kin.series_radius(h, 40.0)) < 1e-6
    # a cable node near the surface (n = 5's first, 10 m down), its own group, 3.5 m from its reference
    groups5 = kin.point_groups(5, True)
    R5 = np.array([[-20.0, -40.0, -60.0, -80.0, -99.0, -99.0, -99.7], [10.0, 20.0, 30.0, 40.0, 49.0, 49.2, 49.2]])
    refs5 = kin.group_references(R5, groups5)
    nodes5 = kin.series_nodes(f, refs5, 20.0, 0.1)
    r7, rf5, ch5 = ca.SX.sym("r", 2, 7), ca.SX.sym("rf", refs5.size), ca.SX.sym("ch", nodes5.shape[1])
    fn5 = ca.Function("w", [r7, z0, xs, s, rf5, ch5], [kin.series_expression(r7, z0, xs, s, rf5, ch5, groups5)])
    got = np.array(fn5(R5 + np.array([[1.0] * 7, [1.5] * 7]), 1.2, 0.3, kin.HEADINGS[heading], refs5.ravel(),
                       nodes5[150])).reshape(7, 4)
    ref = np.array(f.kinematics(0.3 + R5[0, 0] + 1.0, 1.2 + R5[1, 0] + 1.5, 15.0))
    assert np.max(np.abs(got[0] - ref)) <= 1e-7 * np.max(np.abs(ref))


@pytest.fixture(scope="module")
def water_model():
    return load_model(1, cable=WATER, generate=True)


def _state(m, p):
    from tuvgen.model.equilibrium import find_equilibrium
    x = find_equilibrium(params.case("C2"), 1, 50.0).x.copy()
    x[2:] = [0.01, -0.02]  # moving links
    return x


def test_galilean_the_forces_see_the_flow_relative_to_the_moving_water(water_model):
    """Water moving uniformly at U (no acceleration) and the tow point faster by U: the same relative flow, so
    the same hydrodynamic forces as still water; the standard functions are the still water's; a vehicle that
    moves with the water at each force point feels no flow (flow_w = 0)."""
    m = water_model
    p = C2.vector()
    x, u = _state(m, p), np.array([0.02, -0.01])
    P = m.f["water_points"].size2_out(0)
    still = np.array(m.f["eom"](x, u, p)[3]).ravel()
    assert np.array(m.f["eom_w"](x, u, p, np.zeros(4 * P))[3]).ravel() == pytest.approx(still, rel=1e-14)
    U = np.array([0.8, -0.3])
    pU = C2.perturbed(v0=C2["v0"] + U[0]).vector()
    i = params.INDEX["z0dot"]
    pU[i] += U[1]
    w = np.tile(np.r_[U, 0.0, 0.0], P)
    assert np.array(m.f["eom_w"](x, u, pU, w)[3]).ravel() == pytest.approx(still, rel=1e-11, abs=1e-9)
    # each point's own velocity: the tow point's v0 e_X (still tow point) plus dr/dq qd
    r = lambda q: np.array(m.f["water_points"](np.r_[q, x[2:]], p))
    h = 1e-6
    J = np.stack([(r(x[:2] + h * e) - r(x[:2] - h * e)) / (2 * h) for e in np.eye(2)], -1)  # (2, P, 2)
    v = (J @ x[2:]).T + np.array([C2["v0"], 0.0])  # (P, 2)
    w = np.hstack([v, np.zeros((P, 2))]).ravel()
    assert np.abs(np.array(m.f["flow_w"](x, p, w))).max() < 1e-7


def test_froude_krylov_is_the_buoyancy_of_the_accelerated_water(water_model):
    """Without added mass, water accelerating down at a everywhere pushes as the buoyancy in gravity g - a (the
    pressure gradient of the accelerated water): tau_h(a) - tau_h(0) = tau_bg(B (1 - a/g)) - tau_bg(B)."""
    m = water_model
    p = C2.vector().copy()
    for k in ("a_c", "a_v11", "a_v22", "a_v13", "a_v23"):
        p[params.INDEX[k]] = 0.0
    x, u = _state(m, p), np.array([0.0, 0.0])
    P = m.f["water_points"].size2_out(0)
    a = 0.37
    th = lambda pv, w: np.array(m.f["eom_w"](x, u, pv, w)[3]).ravel()
    bg = lambda pv: np.array(m.f["eom"](x, u, pv)[2]).ravel()
    d_h = th(p, np.tile([0, 0, 0, a], P)) - th(p, np.zeros(4 * P))
    pb = p.copy()
    for k in ("B_v", "B_c"):
        pb[params.INDEX[k]] *= 1 - a / p[params.INDEX["g"]]
    assert d_h == pytest.approx(bg(pb) - bg(p), rel=1e-10, abs=1e-9)
    assert design_option(WATER) == "dissertation,lumped"  # the controller's model sees still water


@pytest.fixture(scope="module")
def kalman_water():
    ls = setup(C2, 1, "lqi-kalman", cable=WATER)
    return Simulator(1, "lqi-kalman", cable=WATER), ls


def test_off_by_default_and_still_water_on_the_water_model(kalman_water):
    """A sea without kinematics keeps its spec (no key, the dissertation's cable); the water model with the water at
    rest (every surface amplitude 0, the same heave) is the default loop's run; kinematics asked of a loop without
    the water's inputs are refused; with them the vehicle moves otherwise."""
    from tuvgen.studies.spec import run_spec
    sea = SeaState(irregular=(2.0, 8.0, 3.3), seed=1)
    spec = run_spec("C2", 1, "lqi-kalman", sea=sea.spec_sea(), finish="simulate")
    assert "kinematics" not in spec["sea"] and spec["cable"] == "dissertation,lumped"
    on = run_spec("C2", 1, "lqi-kalman", sea=SeaState(irregular=(2.0, 8.0, 3.3), seed=1, kinematics=True).spec_sea(),
                  finish="simulate")
    assert on["sea"]["kinematics"] == {"depth": None, "heading": "head"} and on["cable"] == WATER
    sim_w, ls_w = kalman_water
    heave = realise_sea(2.0, 8.0, seed=1).with_build_up(16.0)
    ls0 = setup(C2, 1, "lqi-kalman")
    base = simulate(Simulator(1, "lqi-kalman"), ls0, np.zeros(4), 40.0, heave=heave)
    import dataclasses
    at_rest = dataclasses.replace(heave, surface=(0 * heave.surface[0], heave.surface[1]))  # the heave alone moves
    calm = simulate(sim_w, ls_w, np.zeros(4), 40.0, heave=at_rest)
    assert np.max(np.abs(calm.y - base.y)) < 1e-9
    # the water model given a sea that does not ask for its kinematics keeps the water at rest, as its inputs say
    unasked = simulate(sim_w, ls_w, np.zeros(4), 40.0, heave=heave)
    assert np.max(np.abs(unasked.y - base.y)) < 1e-9 and unasked.inputs["heave"].get("wave_kinematics") is None
    with pytest.raises(ParameterError, match="water=moving"):
        simulate(Simulator(1, "lqi-kalman"), ls0, np.zeros(4), 40.0, heave=heave.with_kinematics())
    moving = simulate(sim_w, ls_w, np.zeros(4), 40.0, heave=heave.with_kinematics())
    assert moving.success and np.max(np.abs(moving.y[:, 0] - base.y[:, 0])) > 1e-4  # the water moves the vehicle
    assert moving.valid


def test_a_run_beyond_the_series_radius_leaves_the_models_validity(kalman_water, monkeypatch):
    """The series is bounded within series_radius of its references (the heave, surge and SERIES_MARGIN of the
    points' own motion): a run whose points move further (here: a margin of 2 mm) is flagged invalid, naming the
    distance (a number is never silently outside it)."""
    from tuvgen.sea import kinematics as kin
    sim_w, ls_w = kalman_water
    monkeypatch.setattr(kin, "SERIES_MARGIN", 0.002)  # the points' own motion at sea is more
    heave = realise_sea(2.0, 8.0, seed=1).with_build_up(16.0).with_kinematics()
    # beyond the margin the bound is taken again at the offset reached: it holds there, so the run stays valid
    assert simulate(sim_w, ls_w, np.zeros(4), 30.0, heave=heave).valid
    real, first = kin.series_bound, {}

    def bound(field, refs, radius):  # the series bounded within the margin only, as a short wave near a node
        return real(field, refs, radius) if radius <= first.setdefault("radius", radius) else 1.0
    monkeypatch.setattr(kin, "series_bound", bound)
    res = simulate(sim_w, ls_w, np.zeros(4), 30.0, heave=heave)
    assert not res.valid and "series reference" in res.validity


def test_the_seabed_and_deep_short_waves():
    """A finite water depth above the run's deepest force point is refused (below the seabed the cosh/sinh law
    mirrors the field); in deep water a short wave far down is zero, not NaN (its image term in one exponent)."""
    from tuvgen.sea import kinematics as kin
    ls = setup(C2, 1, "lqi-kalman", cable=WATER)
    heave = realise_sea(2.0, 8.0, seed=1).with_build_up(16.0)
    with pytest.raises(ParameterError, match="seabed"):
        simulate(Simulator(1, "lqi-kalman", cable=WATER), ls, np.zeros(4), 30.0, heave=heave.with_kinematics(30.0))
    short = WaveField(np.array([0.5]), np.array([2 * math.pi / 2.0]), np.array([0.3]))  # k z = 50 at 50 m
    deep = np.array(short.kinematics(0.0, [50.0, 800.0], 1.0))
    assert np.all(np.isfinite(deep)) and np.max(np.abs(deep[:, 1])) < 1e-300
    assert math.isfinite(kin.series_bound(short, np.array([[0.0, 800.0]]), 4.0))


def test_gusts_beside_a_still_heave_with_the_waves_water_motion(capsys):
    """The gusts' coarser grid beside the water's channels (an internal error before)."""
    from tuvgen.cli.simulate import main as sim
    assert sim(["--case", "C2", "--controller", "lqi-kalman", "--T", "30", "--heave", "0:8", "--gusts", "0.05",
                "--wave-kinematics"]) == 0
    assert "SUCCESS" in capsys.readouterr().out


def test_simulate_and_montecarlo_cli_at_sea_with_the_waves_water_motion(kalman_water, tmp_path, capsys):
    from tuvgen.cli.montecarlo import main as mc
    from tuvgen.cli.simulate import main as sim
    args = ["--case", "C2", "--controller", "lqi-kalman", "--sea", "2:8", "--seed", "1", "--T", "40",
            "--wave-kinematics", "--format", "json"]
    assert sim(args) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["status"] == "held at sea" and d["inputs"]["cable"] == WATER
    assert d["inputs"]["heave"]["wave_kinematics"] == {"water_depth_m": None, "heading": "head"}
    assert mc(["--case", "C2", "--controller", "lqi-kalman", "--sea", "2:8", "--seed", "1", "--runs", "1", "--T", "40",
               "--wave-kinematics", "--store", str(tmp_path / "s.sqlite"), "--format", "json", "--no-progress"]) == 0
    e = json.loads(capsys.readouterr().out)[0]
    assert e["sea"]["wave_kinematics"] == {"water_depth_m": None, "heading": "head"}
    assert sim(["--case", "C2", "--controller", "lqi-kalman", "--T", "10", "--wave-kinematics"]) == 2
    assert "--wave-kinematics moves the water" in capsys.readouterr().err
