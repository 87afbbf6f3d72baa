"""The physics options of the derivation (issue 26; tuvgen/model/options.py, derive/lagrange.py), default off.

- the option string: canonical forms, folders, make commands, refusals;
- --aoa atan-dir: the generated hydrodynamic forces of every reading against a numpy restatement by virtual
  work (finite-difference Jacobians of the force points), at forward and at reversed flow; where the flow is
  forward the three readings are the same model;
- --added-mass local: in a uniform current it is the default convention exactly; in a sheared current the
  vehicle's open-loop pitch pole equals that of the same vehicle in a uniform current of the speed at its
  depth, c(z_v) (the independent statement of "the added mass sees the local flow"), which the default
  convention misses by half the shear's effect.
Every model here is n = 1, derived on first use into the cache (about 3 s each), evaluated by the CasADi VM.
"""
from __future__ import annotations

import numpy as np
import pytest

from tuvgen.control.linearization import linearize
from tuvgen.errors import ParameterError
from tuvgen.model import load_model
from tuvgen.model.equilibrium import find_equilibrium
from tuvgen.model.options import (
    DEFAULT_CABLE,
    cable_dirname,
    combine,
    derive_command,
    derive_on_first_use,
    parse_cable,
    split,
)
from tuvgen.model.params import case

C2 = case("C2")
READINGS = {"atan": DEFAULT_CABLE, "atan2": "aoa=atan2", "atan-dir": "atan-dir"}


def model(cable, n=1):
    """The generated model (derived on first use); the CasADi VM: a few evaluations need no C compile."""
    return load_model(n, "vm", cable=cable, generate=derive_on_first_use(cable))


def outs(m, name, *args):
    """Every output of the generated function `name` as numpy arrays."""
    res = m.f[name](*args)
    return [np.array(r) for r in (res if isinstance(res, (list, tuple)) else [res])]


# ------------------------------------------------------------------------------------------- the option string
def test_option_strings():
    assert parse_cable(None) == parse_cable("lumped") == DEFAULT_CABLE
    assert parse_cable("aoa=atan") == DEFAULT_CABLE  # a default is never spelt out: one string per model
    assert parse_cable("atan-dir") == "dissertation,lumped,aoa=atan-dir"
    assert parse_cable("local,  crossflow") == "crossflow,lumped,added-mass=local"
    # a fixed order of the words, whatever the order given
    assert (parse_cable("added_mass=local,distributed,aoa=atan-dir,crossflow")
            == "crossflow,distributed,aoa=atan-dir,added-mass=local")
    assert combine("crossflow", aoa="atan-dir", added_mass=None) == "crossflow,lumped,aoa=atan-dir"
    assert split("atan2") == ("dissertation,lumped", {"aoa": "atan2", "added-mass": "depth0", "wing": "linear",
                                                     "water": "still"})
    assert cable_dirname(1, "atan-dir") == "n1_dissertation_lumped_aoa-atan-dir"
    assert cable_dirname(2, DEFAULT_CABLE) == "n2"
    assert derive_command(1, "atan-dir,added-mass=local") == "make derive N=1 AOA=atan-dir ADDED_MASS=local"
    assert derive_command(3, "crossflow") == "make derive N=3 CABLE=crossflow,lumped"
    assert derive_on_first_use("aoa=atan-dir") and not derive_on_first_use("aoa=atan")
    for bad, what in (("aoa=tanh", "unknown value 'tanh' of aoa"), ("stal", "unknown cable option 'stal'"),
                      ("atan2,atan-dir", "names aoa twice"), ("crossflow,dissertation", "more than one")):
        with pytest.raises(ParameterError, match=what):
            parse_cable(bad)
    with pytest.raises(ParameterError, match="give it once"):
        combine("atan2", aoa="atan-dir")


# ------------------------------------------------------------------------ atan-dir against a numpy restatement
def _X(a):
    return np.array([np.cos(a), -np.sin(a)])


def _Z(a):
    return np.array([np.sin(a), np.cos(a)])


def _points(q, P):
    """n = 1: node, vehicle centre, body-lift point, tail (X0 Z0, Z down) of q = (x1, theta)."""
    node = P["L"] * _Z(q[0])
    o_v = node + P["L_v"] * _Z(q[1])
    return {"node": node, "O_v": o_v, "CM": o_v + P["CM"] * _X(q[1]), "O_t": o_v - P["L_t"] * _X(q[1])}


def _force(v, frame, reading):
    """(alpha of the coefficients, V^2, drag direction, lift direction) of a point whose frame is rotated by
    `frame`, relative velocity v (X0 Z0), written from the reading's statement (issue 26, item 5)."""
    Xf, Zf = _X(frame), _Z(frame)
    vx, vz = v @ Xf, v @ Zf
    V2 = vx * vx + vz * vz
    a = np.arctan2(vz, vx) if reading == "atan2" else np.arctan(vz / vx)
    if reading == "atan-dir":
        drag = -v / np.sqrt(V2)  # against the true relative velocity
    else:
        drag = -(np.cos(a) * Xf + np.sin(a) * Zf)
    return a, V2, drag, np.sin(a) * Xf - np.cos(a) * Zf


def tau_h_numpy(x, u, P, reading):
    """The n = 1 hydrodynamic generalised forces by virtual work, sum_P (dr_P/dq)^T F_P, with dr_P/dq by central
    differences of the points and their velocities relative to still water v0 e_X + dr_P/dt."""
    q, qd = x[:2], x[2:]
    h = 1e-6
    J = {k: np.zeros((2, 2)) for k in _points(q, P)}
    for j in range(2):
        dq = np.zeros(2)
        dq[j] = h
        hi, lo = _points(q + dq, P), _points(q - dq, P)
        for k, Jk in J.items():
            Jk[:, j] = (hi[k] - lo[k]) / (2 * h)
    v = {k: np.array([P["v0"], 0.0]) + J[k] @ qd for k in J}
    F = {}
    a, V2, d, _ = _force(v["node"], q[0], reading)
    F["node"] = P["L"] * (P["CD_c1"] * a ** 2 + P["CD_c2"]) * V2 * d
    a, V2, d, l = _force(v["O_v"], q[1], reading)
    am = a + u[0] + P["CL_m2"]
    F["O_v"] = (P["CD_m1"] * am ** 2 + P["CD_m2"]) * V2 * d + P["CL_m1"] * am * V2 * l
    F["CM"] = P["CL_v1"] * a * V2 * l  # the body lift with the velocity of O_v
    a, V2, d, l = _force(v["O_t"], q[1], reading)
    at = a + u[1]
    F["O_t"] = (P["CD_t1"] * at ** 2 + P["CD_t2"]) * V2 * d + P["CL_t1"] * at * V2 * l
    return sum(J[k].T @ F[k] for k in F)


FORWARD = np.array([-1.0, 0.05, 0.01, -0.02])  # every point's v_x > 0
REVERSED = np.array([-1.0472, 0.1, -0.12, 0.3])  # the cable node, the vehicle and the tail see v_x < 0


@pytest.mark.parametrize("reading", list(READINGS))
def test_hydrodynamic_forces_of_each_reading(reading):
    m = model(READINGS[reading])
    p, u = C2.vector(), np.radians([4.0, -1.0])
    P = {k: C2[k] for k in ("L", "L_v", "L_t", "CM", "v0", "CD_c1", "CD_c2", "CD_m1", "CD_m2", "CL_m1", "CL_m2",
                            "CL_v1", "CD_t1", "CD_t2", "CL_t1")}
    vx = np.array(m.f["flow"](REVERSED, p)).ravel()
    assert (vx < 0).all()  # the state reverses the flow of the node, the vehicle and the tail
    for x in (FORWARD, REVERSED):
        tau = outs(m, "eom", x, u, p)[3].ravel()
        np.testing.assert_allclose(tau, tau_h_numpy(x, u, P, reading), rtol=1e-7, atol=1e-6 * np.abs(tau).max())


def test_readings_agree_under_forward_flow_and_differ_under_reversed():
    """Where v_x > 0 at every point atan = atan2 = atan-dir (the whole model: ode and its Jacobian, so the
    dissertation's equilibria and linearisations hold under each); at reversed flow they are three models."""
    p, u = C2.vector(), np.radians([3.9, -0.6])
    ms = {r: model(c) for r, c in READINGS.items()}
    for r in ("atan2", "atan-dir"):
        for name in ("ode", "ode_jac"):
            for a, b in zip(outs(ms["atan"], name, FORWARD, u, p), outs(ms[r], name, FORWARD, u, p)):
                np.testing.assert_allclose(b, a, rtol=1e-12, atol=1e-12)
    odes = {r: np.array(m.f["ode"](REVERSED, u, p)).ravel() for r, m in ms.items()}
    assert np.abs(odes["atan-dir"] - odes["atan"]).max() > 1 and np.abs(odes["atan-dir"] - odes["atan2"]).max() > 1


# ------------------------------------------------------------------------------------- added mass in the local flow
def test_local_added_mass_is_the_default_in_a_uniform_current():
    """c1 = 0: the local water is the water at depth 0 everywhere, so the two conventions are one model (random
    states, a current and a heaving tow point; ode, its Jacobian, the constraint forces and the energy)."""
    dflt, local = model(DEFAULT_CABLE), model("added-mass=local")
    rng = np.random.default_rng(26)
    for _ in range(5):
        pv = C2.replace(c0=rng.uniform(-1, 1), z0=rng.uniform(-2, 2), z0dot=rng.uniform(-1, 1),
                        z0ddot=rng.uniform(-1, 1), v0dot=rng.uniform(-0.3, 0.3)).vector()
        x = np.array([-1.05, 0.0, 0.0, 0.0]) + rng.uniform(-0.2, 0.2, 4)
        u = rng.uniform(-0.3, 0.3, 2)
        for name, args in (("ode", (x, u, pv)), ("ode_jac", (x, u, pv)), ("tension", (x, u, pv)),
                           ("energy", (x, pv))):
            for a, b in zip(outs(dflt, name, *args), outs(local, name, *args)):
                np.testing.assert_allclose(b, a, rtol=1e-12, atol=1e-9)


def _pitch_pole(params, cable):
    eq = find_equilibrium(params, 1, cable=cable, generate=derive_on_first_use(cable))
    ev = np.linalg.eigvals(linearize(eq).A)
    return float(ev.real.max()), eq.depth


def test_local_added_mass_pitch_pole_is_the_uniform_stream_at_the_vehicle_depth():
    """C2 in a shear c(z) = c1 z, c1 = 0.01 1/s: with the added mass in the local flow the open-loop unstable
    (pitch) pole is that of a uniform current c(z_v) = c1 z_v (Galilean: still water at v0 - c(z_v) for the
    vehicle) to 1e-4 (the rest is the cable's own shear); under the default convention it is not (issue 26: 4.49 against 2.99 1/s; still 3.45)."""
    shear = C2.replace(c1=0.01)
    local, z_v = _pitch_pole(shear, "added-mass=local")
    depth0, _ = _pitch_pole(shear, DEFAULT_CABLE)
    uniform, _ = _pitch_pole(C2.replace(c0=0.01 * z_v), DEFAULT_CABLE)
    still, _ = _pitch_pole(C2, DEFAULT_CABLE)
    assert abs(local - uniform) < 1e-4 * uniform
    assert abs(depth0 - uniform) > 0.3 * uniform and depth0 > still > uniform


# --------------------------------------------------------------------------------------------------- wing stall
def _lift_angle(a, alpha_s, ratio):
    """The stall curve as tuvgen/data/parameters.toml states it ([foil]), in numpy."""
    w = 2 * alpha_s * (ratio - 1)
    e = a - np.clip(a, -alpha_s, alpha_s)
    return a - e ** 3 / (w ** 2 + e ** 2)


def test_stall_curve_is_the_linear_law_below_alpha_stall_and_smooth_through_it():
    """The generated main-wing lift under wing=stall, read from tau_h - tau_h(linear) at the C2 equilibrium state
    (the lift difference acts at O_v along the lift direction, so it is J_Ov^T l CL_m1 (f(a) - a) V^2): zero while
    |a_m| <= alpha_stall; beyond it the stated curve, whose peak is stall_lift_ratio x the lift at alpha_stall;
    and the input Jacobian df/du1 continuous through alpha_stall (no kink: the curve is C2 there)."""
    from derive.lagrange import stall_constants
    alpha_s, ratio = stall_constants()["main"]
    assert 0.15 < alpha_s < 0.3 and 1.0 < ratio < 1.5  # NACA 0012 near Re 1e6 (parameters.toml, [foil])
    lin, st = model(DEFAULT_CABLE), model("wing=stall")
    p = C2.vector()
    x = np.array([-np.pi / 3, 0.0, 0.0, 0.0])  # alpha_v = 0: a_m = u1 + CL_m2
    P = {k: C2[k] for k in ("L", "L_v", "L_t", "CM", "v0", "CL_m1", "CL_m2")}
    J = np.zeros((2, 2))
    for j in range(2):
        dq = np.zeros(2)
        dq[j] = 1e-6
        J[:, j] = (_points(x[:2] + dq, P)["O_v"] - _points(x[:2] - dq, P)["O_v"]) / 2e-6
    lift_dir = np.array([0.0, -1.0])  # sin(0) X_b - cos(0) Z_b at theta = 0
    V2 = P["v0"] ** 2
    for a_m in (0.0, 0.5 * alpha_s, alpha_s - 1e-9, -alpha_s + 1e-9, alpha_s + 0.05, -(alpha_s + 0.1),
                alpha_s + 2 * alpha_s * (ratio - 1), 0.5):
        u = np.array([a_m - P["CL_m2"], 0.0])
        d = outs(st, "eom", x, u, p)[3].ravel() - outs(lin, "eom", x, u, p)[3].ravel()
        want = J.T @ lift_dir * P["CL_m1"] * (_lift_angle(a_m, alpha_s, ratio) - a_m) * V2
        np.testing.assert_allclose(d, want, rtol=1e-9, atol=1e-8 * P["CL_m1"] * V2)
        if abs(a_m) < alpha_s:
            assert np.all(d == 0)
    peak = alpha_s + 2 * alpha_s * (ratio - 1)
    assert _lift_angle(peak, alpha_s, ratio) == pytest.approx(ratio * alpha_s, rel=1e-12)
    assert _lift_angle(peak + 1e-3, alpha_s, ratio) < _lift_angle(peak, alpha_s, ratio)
    # df/du1 on either side of alpha_stall: equal to first order in the offset (a kink would leave a jump)
    for h in (1e-4, 1e-5):
        lo = outs(st, "ode_jac", x, np.array([alpha_s - h - P["CL_m2"], 0.0]), p)[1][:, 0]
        hi = outs(st, "ode_jac", x, np.array([alpha_s + h - P["CL_m2"], 0.0]), p)[1][:, 0]
        assert np.abs(hi - lo).max() < 50 * h * np.abs(lo).max()


# ------------------------------------------------------------------------------------------- the scoreboard
def test_scoreboard_scores_each_reading_against_the_published_value():
    """tuvgen.studies.scoreboard: the equilibrium entries of the three readings are one model's (forward flow), the
    Appendix A matrix agrees under each; a value is 'agreeing' within half its printed precision, and the table has
    one column per reading with the count of agreeing values."""
    from tuvgen.studies import scoreboard as S
    entries = S.equilibrium_entries()
    u = [e for e in entries if e["key"].startswith("C2 u*")][0]
    A = [e for e in entries if e["key"].startswith("C2 A")][0]
    assert u["ours"]["atan"] == u["ours"]["atan2"] == u["ours"]["atan-dir"]
    assert all(S.exact(A, r) for r in S.READINGS) and A["ours"]["atan"] < 1e-3
    # a value of the tracking kind (0.1 deg precision): ours equal, one step away, and two
    fake = S._entry("lq-hgo id_max", "Table 5.1", (2.3, 2.4), "deg, deg/s",
                    {"atan": (2.3, 2.4), "atan2": (2.6, 2.6), "atan-dir": (2.3, 2.3)}, 0.05)
    assert [S.exact(fake, r) for r in S.READINGS] == [True, False, False]
    assert S.deviation(fake, "atan2") == pytest.approx(0.3) and S.deviation(fake, "atan-dir") == pytest.approx(0.1)
    s = S.summary(entries + [fake])
    assert s["atan"]["exact"] == s["atan2"]["exact"] + 1 and s["atan"]["of"] == len(entries) + 1
    text = S.lines(entries + [fake])
    assert "| lq-hgo id_max | Table 5.1 | deg, deg/s | (2.3, 2.4) | **(2.3, 2.4)** | (2.6, 2.6) | (2.3, 2.3) |" in text
    assert text[-2].startswith("| **agreeing values**") and text[-2].count(" of ") == 3
