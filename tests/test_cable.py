"""The cable options (derive/lagrange.py: drag law dissertation | crossflow, placement lumped | distributed):
the generated code against balances computed here in numpy from the force laws, the runtime's option handling,
the convergence study (second order for crossflow,distributed, first for the dissertation's cable) and its
command-line tool.

The numpy model: the cable's load points are the lower node of each link (lumped, share L/n) or the two
Gauss points of each link at fractions 1/2 -+ sqrt(3)/6 from its upper end (distributed, share L/(2n)); at
each the mass (m_c + a_c) share, the weight minus buoyancy (m_c g - B_c) share and the drag share x the
per-length law: the dissertation's (CD_c1 alpha^2 + CD_c2) V^2 along the flow, or the cross-flow
-1/2 rho d_c (Cd_n |v_n| v_n X_k + pi Cd_t |v_t| v_t Z_k) from the velocity across (X_k) and along (Z_k) the
link. The vehicle's forces and impulse are those of tests/test_tension.py.
"""
from __future__ import annotations

import json
import math
import re
import shutil
import subprocess
import sys
from itertools import pairwise
from pathlib import Path

import numpy as np
import pytest

from tests.test_tension import Xv, Zv, external_forces, hydro, inertial_forces
from tuvgen.errors import ModelError, ParameterError
from tuvgen.model import Model, generated_dir, load_model
from tuvgen.model.equilibrium import STATICS, equilibrium_at_inputs, find_equilibrium
from tuvgen.model.loader import DEFAULT_CABLE, cable_dirname, derive_command, parse_cable
from tuvgen.model.params import INDEX, case, params_file_text

ROOT = Path(__file__).resolve().parents[1]
C2 = case("C2")
OPTIONS = ["crossflow,lumped", "dissertation,distributed", "crossflow,distributed"]
ORDERS = [1, 2, 3]
GAUSS = (0.5 - math.sqrt(3) / 6, 0.5 + math.sqrt(3) / 6)


# ------------------------------------------------------------------------------------------ the code
@pytest.fixture(scope="session")
def gen(tmp_path_factory):
    """Every function of the three new options for n = 1, 2, 3, derived into a temporary folder."""
    from derive.emit import emit
    d = tmp_path_factory.mktemp("generated-cable")
    for c in OPTIONS:
        for n in ORDERS:
            emit(n, d, cable=c, quiet=True)
    return d


def model(gen, n, cable) -> Model:
    return Model(n, backend="vm", cable=cable, directory=gen)


def call(m, name, *args):
    res = m.f[name](*args)
    return [np.array(v).ravel() for v in (res if isinstance(res, (list, tuple)) else [res])]


# ------------------------------------------------------------------------------------------ numpy model
def load_points(n, x, P, placement, qdd=None, v0dot=0.0):
    """[(link k, fraction xi from its upper end, share [m], position, velocity, acceleration)] of the load points."""
    q, qd = x[:n + 1], x[n + 1:]
    ell = P["L"] / n
    qdd = np.zeros(n + 1) if qdd is None else qdd
    r, v, a = np.zeros(2), np.array([P["v0"], 0.0]), np.array([v0dot, 0.0])
    out = []
    for k in range(n):
        Xk, Zk = Xv(q[k]), Zv(q[k])
        fr = [(1.0, ell)] if placement == "lumped" else [(g, ell / 2) for g in GAUSS]
        for xi, share in fr:
            out.append((k, xi, share, r + xi * ell * Zk, v + xi * ell * qd[k] * Xk,
                        a + xi * ell * (qdd[k] * Xk - qd[k] ** 2 * Zk)))
        r, v, a = r + ell * Zk, v + ell * qd[k] * Xk, a + ell * (qdd[k] * Xk - qd[k] ** 2 * Zk)
    return out


def cable_force(k, share, v, q, P, drag):
    """Drag plus weight minus buoyancy on one load point (X0, Z0) [N]."""
    Xk, Zk = Xv(q[k]), Zv(q[k])
    if drag == "dissertation":
        al, V2, dd, _ = hydro(v, q[k])
        f = share * (P["CD_c1"] * al ** 2 + P["CD_c2"]) * V2 * dd
    else:
        vn, vt = v @ Xk, v @ Zk
        f = -share * P["rho"] * P["d_c"] / 2 * (P["Cd_n"] * abs(vn) * vn * Xk + math.pi * P["Cd_t"] * abs(vt) * vt * Zk)
    return f + np.array([0.0, (P["m_c"] * P["g"] - P["B_c"]) * share])


def cross(a, b):
    return a[0] * b[1] - a[1] * b[0]


def balances(n, x, u, P, cable, qdd=None, v0dot=0.0):
    """S_k (force of the cable below the top of link k on the rest, k = 1..n, = F_tow for k = 1), the moment of
    link k about its upper pin (zero when qdd is the model's), and the force on the vehicle."""
    drag, placement = cable.split(",")
    q = x[:n + 1]
    ell = P["L"] / n
    pts = load_points(n, x, P, placement, qdd, v0dot)
    m_len = P["m_c"] + P["a_c"]
    net = [(k, xi, cable_force(k, share, v, q, P, drag) - (0 if qdd is None else m_len * share * a))
           for k, xi, share, _, v, a in pts]
    _, vehicle = external_forces(n, x, u, P)
    dP = np.zeros(2) if qdd is None else inertial_forces(n, x, qdd, P, v0dot)[1]
    on_vehicle = vehicle - dP  # what the cable must supply at the hinge is minus this
    S = [sum((f for kk, _, f in net if kk >= k), np.zeros(2)) + on_vehicle for k in range(n)]
    below = S[1:] + [on_vehicle]
    moments = [cross(ell * Zv(q[k]), below[k]) + sum(cross(xi * ell * Zv(q[k]), f) for kk, xi, f in net if kk == k)
               for k in range(n)]
    return S, moments, -on_vehicle


@pytest.mark.parametrize("cable", OPTIONS)
@pytest.mark.parametrize("n", ORDERS)
def test_static_balance_at_equilibrium(gen, n, cable, monkeypatch):
    """At the C2 equilibrium: F_tow = all external forces, F_vehicle = minus the vehicle's, each link's
    tension the component along it of everything below its upper end, each link's moment zero; the static
    and the dynamic tension functions agree there."""
    monkeypatch.setenv("TUVGEN_GENERATED", str(gen))
    eq = find_equilibrium(C2, n, cable=cable)
    assert eq.success and eq.cable == cable, eq.message
    assert abs(eq.depth - 50.205) < 1e-9
    m = model(gen, n, cable)
    p = C2.vector()
    _, _, _, T, F_tow, F_veh = call(m, "statics", eq.x, eq.u, p)
    S, moments, F_on_vehicle = balances(n, eq.x, eq.u, C2, cable)
    scale = np.linalg.norm(S[0])
    assert np.linalg.norm(F_tow - S[0]) <= 1e-9 * scale, f"F_tow {F_tow} vs {S[0]}"
    assert np.linalg.norm(F_veh - F_on_vehicle) <= 1e-9 * scale, f"F_vehicle {F_veh} vs {F_on_vehicle}"
    for k in range(n):
        assert abs(T[k] - S[k] @ Zv(eq.x[k])) <= 1e-9 * scale, f"link {k + 1}: T {T[k]} vs {S[k] @ Zv(eq.x[k])}"
        assert abs(moments[k]) <= 1e-9 * scale * C2["L"], f"link {k + 1}: moment {moments[k]} N m"
    if cable.endswith("lumped"):  # massless links pull along themselves
        assert np.linalg.norm(F_tow - T[0] * Zv(eq.x[0])) <= 1e-9 * scale
    Td, Ftd, Fvd = call(m, "tension", eq.x, eq.u, p)
    assert np.abs(np.concatenate([Td - T, Ftd - F_tow, Fvd - F_veh])).max() <= 1e-7 * scale
    assert np.all(T > 0)


def random_state(n, rng):
    return np.concatenate([rng.uniform(-1.3, -0.25, n), rng.uniform(-0.4, 0.4, 1),
                           rng.uniform(-0.05, 0.05, n), rng.uniform(-0.3, 0.3, 1)]), rng.uniform(-0.5, 0.5, 2)


@pytest.mark.parametrize("cable", OPTIONS)
@pytest.mark.parametrize("n", [2, 3])
def test_dynamic_newton_euler_balance(gen, n, cable):
    """At random states with v0dot != 0: the generated qdd makes every link's moment about its upper pin vanish
    (Newton-Euler with the load points' masses), and the tension function gives each link's axial force at its
    upper end, the force on the ship and the force on the vehicle."""
    m = model(gen, n, cable)
    rng = np.random.default_rng(7 + n)
    for _ in range(6):
        v0dot = rng.uniform(-0.5, 0.5)
        P = C2.replace(v0dot=v0dot)
        p = P.vector()
        x, u = random_state(n, rng)
        if cable.startswith("dissertation") and np.min(call(m, "flow", x, p)[0]) < 0.5:
            continue  # the dissertation's angle of attack needs forward flow
        qdd = call(m, "ode", x, u, p)[0][n + 1:]
        T, F_tow, F_veh = call(m, "tension", x, u, p)
        S, moments, F_on_vehicle = balances(n, x, u, P, cable, qdd, v0dot)
        scale = max(np.abs(S).max(), np.abs(T).max())
        for k in range(n):
            assert abs(moments[k]) <= 1e-8 * scale * C2["L"], f"link {k + 1}: moment {moments[k]}: qdd disagrees"
            assert abs(T[k] - S[k] @ Zv(x[k])) <= 1e-8 * scale, f"link {k + 1}: T {T[k]} vs {S[k] @ Zv(x[k])}"
        assert np.abs(F_tow - S[0]).max() <= 1e-8 * scale, f"F_tow {F_tow} vs {S[0]}"
        assert np.abs(F_veh - F_on_vehicle).max() <= 1e-8 * scale, f"F_vehicle {F_veh} vs {F_on_vehicle}"


@pytest.mark.parametrize("n", ORDERS)
def test_distributed_energies_are_the_rigid_rods(gen, n):
    """Distributed: the cable's kinetic energy is that of uniform rigid rods, (m_c + a_c) L/n / 6 (|v_a|^2 +
    v_a.v_b + |v_b|^2) per link (v_a, v_b its ends, relative to water), its potential that of their midpoints."""
    m = model(gen, n, "crossflow,distributed")
    P, p = C2, C2.vector()
    rng = np.random.default_rng(n)
    ell, mu, w = P["L"] / n, P["m_c"] + P["a_c"], P["m_c"] * P["g"] - P["B_c"]
    for _ in range(5):
        x, _ = random_state(n, rng)
        q, qd = x[:n + 1], x[n + 1:]
        ends_r, ends_v = [np.zeros(2)], [np.array([P["v0"], 0.0])]
        for k in range(n):
            ends_r.append(ends_r[-1] + ell * Zv(q[k]))
            ends_v.append(ends_v[-1] + ell * qd[k] * Xv(q[k]))
        T_rods = sum(mu * ell / 6 * (a @ a + a @ b + b @ b) for a, b in pairwise(ends_v))
        V_rods = sum(-w * ell * (a[1] + b[1]) / 2 for a, b in pairwise(ends_r))
        # the same model with a point cable of zero mass and weight leaves the vehicle's share
        # a p vector, not a Params: 1e-300 is a limit of the model, which user-facing parameters refuse
        pv = P.vector()
        pv[[INDEX["m_c"], INDEX["a_c"], INDEX["B_c"]]] = 1e-300
        kin, pot = call(m, "energy", x, p)
        kin_v, pot_v = call(m, "energy", x, pv)
        assert abs(kin[0] - kin_v[0] - T_rods) <= 1e-10 * abs(kin[0]), (kin[0] - kin_v[0], T_rods)
        assert abs(pot[0] - pot_v[0] - V_rods) <= 1e-9 * max(abs(pot[0]), 1.0), (pot[0] - pot_v[0], V_rods)


def fd(fun, x0, h=1e-6):
    cols = []
    for k in range(x0.size):
        e = np.zeros_like(x0)
        e[k] = h * max(1.0, abs(x0[k]))
        cols.append((fun(x0 + e) - fun(x0 - e)) / (2 * e[k]))
    return np.column_stack(cols)


@pytest.mark.parametrize("cable", OPTIONS)
def test_statics_and_ode_jacobians_match_finite_differences(gen, cable):
    n = 3
    m = model(gen, n, cable)
    p = C2.vector()
    rng = np.random.default_rng(3)
    for _ in range(5):
        x, u = random_state(n, rng)
        xs = x.copy()
        xs[n + 1:] = 0
        if cable.startswith("dissertation") and np.min(call(m, "flow", x, p)[0]) < 0.5:
            continue  # the dissertation's angle of attack needs forward flow
        dr_dx, dr_du, dy_dx = (np.array(v) for v in m.f["statics_jac"](xs, u, p))
        Jx = fd(lambda xx, u=u: call(m, "statics", xx, u, p)[0], xs)
        Ju = fd(lambda uu, xs=xs: call(m, "statics", xs, uu, p)[0], u)
        assert np.abs(dr_dx - Jx).max() <= 1e-6 * np.abs(Jx).max()
        assert np.abs(dr_du - Ju).max() <= 1e-6 * np.abs(Ju).max()
        assert np.abs(dy_dx - fd(lambda xx, u=u: call(m, "statics", xx, u, p)[2], xs)).max() <= 1e-7
        A = np.array(m.f["ode_jac"](x, u, p)[0])
        Afd = fd(lambda xx, u=u: call(m, "ode", xx, u, p)[0], x)
        assert np.abs(A - Afd).max() <= 1e-5 * np.abs(Afd).max()


def test_statics_is_the_ode_at_rest(gen):
    """qdd of the ode at zero rates = E^-1 r of the static balance (the residual the equilibria solve)."""
    n = 3
    for cable in OPTIONS:
        m = model(gen, n, cable)
        rng = np.random.default_rng(11)
        x, u = random_state(n, rng)
        x[n + 1:] = 0
        r, E, *_ = call(m, "statics", x, u, C2.vector())
        qdd = call(m, "ode", x, u, C2.vector())[0][n + 1:]
        assert np.abs(np.linalg.solve(E.reshape(n + 1, n + 1), r) - qdd).max() <= 1e-9 * np.abs(qdd).max()


def test_flow_reports_only_the_points_that_need_forward_flow(gen):
    """Cross-flow drag holds for any direction: only the vehicle and the tail are checked for reversed flow;
    the dissertation's distributed cable checks each Gauss point."""
    x = np.concatenate([[-1.0, -0.8], [0.0], np.zeros(3)])
    assert call(model(gen, 2, "crossflow,distributed"), "flow", x, C2.vector())[0].size == 2
    assert call(model(gen, 2, "dissertation,distributed"), "flow", x, C2.vector())[0].size == 2 * 2 + 2


# ------------------------------------------------------------------------------------------ the runtime
def test_parse_cable():
    assert parse_cable(None) == DEFAULT_CABLE == "dissertation,lumped"
    assert parse_cable("distributed , CROSSFLOW") == "crossflow,distributed"
    assert parse_cable("crossflow") == "crossflow,lumped"
    assert parse_cable("distributed") == "dissertation,distributed"
    assert cable_dirname(5) == "n5" and cable_dirname(20, "crossflow,distributed") == "n20_crossflow_distributed"
    assert derive_command(20, "distributed,crossflow") == "make derive N=20 CABLE=crossflow,distributed"
    for bad, word in (("morison", "'morison'"), ("crossflow,dissertation", "more than one"), ("", "empty")):
        with pytest.raises(ParameterError, match=word) as exc:
            parse_cable(bad)
        for choice in ("dissertation", "crossflow", "lumped", "distributed"):
            assert choice in str(exc.value)


def test_committed_code_is_the_dissertations_cable():
    for n in (1, 2, 3, 5):
        d = generated_dir() / f"n{n}"
        man = json.loads((d / "manifest.json").read_text())
        assert man["cable"] == DEFAULT_CABLE and man["groups"] == ["model", "jacobians", "statics"]
        for c in man["c_sources"]:
            assert f"cable={DEFAULT_CABLE}" in (d / c).read_text()[:600]


def test_code_of_one_option_is_refused_as_another(gen, tmp_path, monkeypatch):
    monkeypatch.setenv("TUVGEN_GENERATED", str(tmp_path))
    shutil.copytree(gen / "n2_crossflow_lumped", tmp_path / "n2_crossflow_distributed")
    with pytest.raises(ModelError, match=r"cable crossflow,lumped, not n = 2 with cable crossflow,distributed: "
                                         r"run make derive N=2 CABLE=crossflow,distributed"):
        load_model(2, cable="crossflow,distributed")
    shutil.copytree(ROOT / "generated" / "n1", tmp_path / "n1_dissertation_distributed")
    with pytest.raises(ModelError, match="run make derive N=1 CABLE=dissertation,distributed"):
        Model(1, cable="dissertation,distributed")
    with pytest.raises(ModelError, match="no generated model for n = 7 with cable crossflow,distributed .* run make "
                                         "derive N=7 CABLE=crossflow,distributed"):
        load_model(7, cable="crossflow,distributed")
    with pytest.raises(ParameterError, match="unknown cable option 'lumpy'"):
        load_model(1, cable="lumpy")
    with pytest.raises(ModelError, match="has no function ode"):
        Model(2, cable="crossflow,lumped", functions=["ode", "statics"], directory=_statics_only(tmp_path))


def _statics_only(tmp_path):
    from derive.emit import emit
    d = tmp_path / "statics-only"
    emit(2, d, cable="crossflow,lumped", groups=("statics",), quiet=True)
    return d


@pytest.mark.parametrize("k, v, shown", [("Cd_t", 0.0, "Cd_t = 0.0"), ("d_c", -0.01, "d_c = -0.01 m"),
                                         ("Cd_n", -0.2, "Cd_n = -0.2"), ("rho", 0.0, "rho = 0.0 kg/m^3")])
def test_crossflow_parameters_must_be_positive(k, v, shown, tmp_path):
    with pytest.raises(ParameterError, match=re.escape(f"{shown} must be positive")):
        C2.replace(**{k: v})
    path = tmp_path / "cable.toml"
    path.write_text(params_file_text(C2).replace(f'{k} = {{ value = {C2[k]!r}', f'{k} = {{ value = {v!r}'))
    from tuvgen.model.params import load_params_file
    with pytest.raises(ParameterError, match=re.escape(f"{shown} must be positive")):
        load_params_file(path)


def test_equilibrium_at_inputs_returns_to_the_design_depth():
    """At the equilibrium's own inputs the rest state is the equilibrium (any cable, on demand)."""
    cable = "crossflow,distributed"
    eq = find_equilibrium(C2, 5, cable=cable, generate=True)
    at = equilibrium_at_inputs(C2, 5, eq.u, cable=cable, x0=eq.x + 0.02, generate=True)
    assert at.success, at.message
    assert abs(at.depth - eq.depth) < 1e-8 and np.abs(at.x - eq.x).max() < 1e-9
    assert set(load_model(5, cable=cable, functions=STATICS, generate=True).f) == set(STATICS)


# ------------------------------------------------------------------------------------------ convergence
@pytest.fixture(scope="module")
def study():
    from tuvgen.studies.cable import convergence
    return {c: convergence(C2, [5, 10, 20], c, moordyn=False) for c in ("crossflow,distributed", DEFAULT_CABLE)}


def test_distributed_cable_converges_at_second_order(study):
    e = study["crossflow,distributed"]["entries"][-1]
    assert e["n"] == 20
    for k in ("u1", "tow_tension", "vehicle_tension", "depth_fixed"):
        assert 1.8 <= e["order"][k] <= 2.2, f"observed order of {k}: {e['order'][k]}"
    assert abs(e["depth"] - 50.205) < 1e-9 and e["fixed_inputs"]["success"]
    assert len(e["angles_deg"]) == 20 and len(e["tension"]) == 20


def test_dissertations_cable_converges_at_first_order(study):
    e = study[DEFAULT_CABLE]["entries"][-1]
    for k in ("u1", "tow_tension", "depth_fixed"):
        assert 0.8 <= e["order"][k] <= 1.2, f"observed order of {k}: {e['order'][k]}"


def test_observed_order():
    from tuvgen.studies.cable import observed_order
    for p in (1.0, 2.0, 3.3):
        f = [7 + 0.4 * n ** -p for n in (3, 7, 20)]
        assert abs(observed_order([3, 7, 20], f) - p) < 1e-9
    assert observed_order([1, 2, 3], [1.0, 2.0, 1.5]) is None  # the differences change sign


# ------------------------------------------------------------------------------------------ the tool
def tool(argv, tmp_path):
    env = {**__import__("os").environ, "TUVGEN_STORE": str(tmp_path / "results.sqlite")}
    return subprocess.run([sys.executable, "-m", "tuvgen.cable", *argv], cwd=ROOT, env=env, capture_output=True,
                          text=True, timeout=300, check=False)


def test_tool_json_and_figure(tmp_path):
    png = tmp_path / "shapes.png"
    r = tool(["--case", "C2", "--n", "1,2,3,5", "--no-moordyn", "--format", "json", "--plot", str(png)], tmp_path)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert isinstance(out, list) and len(out) == 1
    res = out[0]
    assert res["cable"] == "crossflow,distributed" and [e["n"] for e in res["entries"]] == [1, 2, 3, 5]
    for e in res["entries"]:
        assert {"u", "u_deg", "angles_deg", "tow_tension", "vehicle_tension", "fixed_inputs", "order"} <= set(e)
        assert len(e["angles_deg"]) == e["n"]
    assert png.stat().st_size > 10000
    r = tool(["--n", "1,2,3", "--cable", "dissertation,lumped", "--no-moordyn"], tmp_path)
    assert r.returncode == 0, r.stderr
    assert "3.8578" in r.stdout and "segment angles [deg]" in r.stdout  # the dissertation's n = 1 u1*


def test_tool_help_gives_units_and_defaults(tmp_path):
    r = tool(["--help"], tmp_path)
    assert r.returncode == 0
    for s in ("[deg]", "[m]", "[N]", "default", "crossflow,distributed", "1,2,3,5,10,20,40"):
        assert s in r.stdout, s


@pytest.mark.parametrize("argv, expect", [
    (["--cable", "morison"], ["'morison'", "crossflow", "distributed"]),
    (["--n", "0"], ["--n", "0"]),
    (["--n", "1,x"], ["--n", "'x'"]),
    (["--inputs-deg", "3"], ["--inputs-deg", "'3'"]),
    (["--depth", "150"], ["depth 150"]),
    (["--plot", "/no/such/dir/x.png"], ["--plot", "/no/such/dir"]),
    (["--case", "C9"], ["'C9'"]),
])
def test_tool_bad_input(argv, expect, tmp_path, monkeypatch):
    from tests.inprocess import run_tool  # in this process (the refusal's process: test_tool_refuses_a_nonpositive...)
    monkeypatch.setenv("TUVGEN_STORE", str(tmp_path / "results.sqlite"))
    r = run_tool("cable", argv)
    lines = [ln for ln in r.stderr.splitlines() if ln.strip()]
    assert r.returncode == 2, r.stderr
    assert len(lines) == 1 and "error" in lines[0] and "Traceback" not in r.stderr, r.stderr
    for s in expect:
        assert s in lines[0], (s, lines[0])


def test_tool_refuses_a_nonpositive_tangential_drag(tmp_path):
    path = tmp_path / "cable.toml"
    path.write_text(params_file_text(C2).replace(f"Cd_t = {{ value = {C2['Cd_t']!r}", "Cd_t = { value = 0.0"))
    r = tool(["--params", str(path), "--n", "1"], tmp_path)
    assert r.returncode == 2 and "Cd_t = 0.0 must be positive" in r.stderr and len(r.stderr.strip().splitlines()) == 1


def test_depth_range_uses_the_plants_cable_model():
    """id_max's depth range reads the output of the plant's own cable model: an order generated only for the
    improved cable (n = 4 here) is derived on demand, never looked up among the dissertation's orders."""
    from tuvgen.studies.idmax import depth_range
    from tuvgen.studies.spec import run_spec
    spec = run_spec("C2", 4, "lqi-kalman", (0, 0, 0, 0), cable="crossflow,distributed", initial="cep")
    lo, hi = depth_range(spec, (0.5, 0.5))
    assert lo < 0 < hi
