"""The emitted functions: backends agree, Jacobians equal finite differences, physics holds."""
from __future__ import annotations

import json

import mpmath as mp
import numpy as np
import pytest
from scipy.integrate import solve_ivp

from derive.emit import param_names
from derive.lagrange import derive
from tests.buffered import buffered
from tests.mp_lambdify import mp_lambdify
from tuvgen.errors import ModelError
from tuvgen.model import Model, load_model, params

ORDERS = [1, 2, 3, 5]
P_C2 = params.case("C2").vector()


def rand_state(n, rng, u=True):
    N = n + 1
    x = np.concatenate([rng.uniform(-1.3, -0.25, n), rng.uniform(-0.4, 0.4, 1), rng.uniform(-0.3, 0.3, N)])
    return (x, rng.uniform(-0.5, 0.5, 2)) if u else x


def rand_z(rng, p):
    """z = T(x) of a random n = 1 state in the operating region."""
    m = load_model(1)
    x = np.array([rng.uniform(-1.4, -0.2), rng.uniform(-0.7, 0.7), rng.uniform(-0.3, 0.3), rng.uniform(-1, 1)])
    return np.array(m.f["T"](x, p)).ravel()


def fd_jac(fun, x0, h_rel=1e-6):
    f0 = fun(x0)
    J = np.zeros((f0.size, x0.size))
    for k in range(x0.size):
        h = h_rel * max(1.0, abs(x0[k]))
        e = np.zeros_like(x0)
        e[k] = h
        J[:, k] = (fun(x0 + e) - fun(x0 - e)) / (2 * h)
    return J


def assert_jac_close(J, Jfd, f0, what):
    # scale-aware: per row, relative to the row's largest derivative and the function's size
    row = np.max(np.abs(Jfd), axis=1, keepdims=True) + 1e-8 * (1 + np.abs(f0.reshape(-1, 1)))
    err = np.max(np.abs(J - Jfd) / row)
    assert err < 2e-6, f"{what}: scaled error {err:.2e}"


JACOBIANS = {
    # jacobian function: (value function, output index of the value, differentiated argument)
    ("ode_jac", 0): ("ode", 0, "x"),
    ("ode_jac", 1): ("ode", 0, "u"),
    ("output_jac", 0): ("output", 0, "x"),
    ("lie_jac", 0): ("lie", 2, "x"),
    ("lie_jac", 1): ("lie", 2, "u"),
    ("T_jac", 0): ("T", 0, "x"),
}


@pytest.mark.parametrize("n", ORDERS)
@pytest.mark.parametrize("jac_key", list(JACOBIANS), ids=lambda k: f"{k[0]}[{k[1]}]")
def test_jacobians_match_finite_differences(n, jac_key):
    m = load_model(n)
    jname, jout = jac_key
    vname, vout, wrt = JACOBIANS[jac_key]
    rng = np.random.default_rng(100 + n)
    fj, fv = m.f[jname], m.f[vname]
    has_u = "u" in fj.name_in()
    for _ in range(20):
        x, u = rand_state(n, rng)
        args = (x, u, P_C2) if has_u else (x, P_C2)
        J = np.array(fj(*args)[jout] if fj.n_out() > 1 else fj(*args))
        if wrt == "x":
            fun = lambda xx: np.array((fv(xx, u, P_C2) if has_u else fv(xx, P_C2))[vout] if fv.n_out() > 1
                                      else (fv(xx, u, P_C2) if has_u else fv(xx, P_C2))).ravel()
            x0 = x
        else:
            fun = lambda uu: np.array(fv(x, uu, P_C2)[vout] if fv.n_out() > 1 else fv(x, uu, P_C2)).ravel()
            x0 = u
        assert_jac_close(J, fd_jac(fun, x0), fun(x0), f"n={n} {jname}[{jout}]")


def test_tinv_jacobian_matches_finite_differences():
    m = load_model(1)
    rng = np.random.default_rng(7)
    for _ in range(20):
        z = rand_z(rng, P_C2)
        J = np.array(m.f["Tinv_jac"](z, P_C2))
        fun = lambda zz: np.array(m.f["Tinv"](zz, P_C2)).ravel()
        assert_jac_close(J, fd_jac(fun, z), fun(z), "Tinv_jac")


def _mp_ode(n):
    """xdot by SymPy expressions evaluated in mpmath at 30 digits, solving E qdd = rhs in mpmath."""
    names = param_names()
    md = derive(n, names)
    args = md.q + md.qd + md.u + md.p
    fE = mp_lambdify(args, md.E)
    frhs = mp_lambdify(args, md.tau_bg - md.F + md.tau_h)

    def f(x, u, p):
        with mp.workdps(30):
            vals = [mp.mpf(float(v)) for v in list(x) + list(u) + list(p)]
            qdd = mp.lu_solve(mp.matrix(fE(*vals)), mp.matrix(frhs(*vals)))
            return np.array([float(v) for v in list(x[n + 1:]) + list(qdd)])
    return f


@pytest.mark.parametrize("n", [1, 2, 3, 5])
def test_backends_agree_c_vm_sympy(n):
    mc = load_model(n)
    assert mc.backend == "c", "expected the compiled backend on the CI machine (gcc is installed)"
    mv = Model(n, backend="vm")
    fmp = _mp_ode(n)
    rng = np.random.default_rng(n)
    for _ in range(5):
        x, u = rand_state(n, rng)
        p = P_C2.copy()
        p[params.INDEX["v0dot"]] = rng.uniform(-0.5, 0.5)
        ref = fmp(x, u, p)
        scale = np.max(np.abs(ref))
        for m in (mc, mv):
            got = m.ode(x, u, p)
            assert np.max(np.abs(got - ref)) <= 1e-12 * scale, f"n={n} {m.backend}"


def _hydro_off(p):
    p = p.copy()
    for k in params.HYDRO_FORCE:
        p[params.INDEX[k]] = 0.0
    p[params.INDEX["v0"]] = 0.0
    return p


@pytest.mark.parametrize("n", [1, 2, 3])
def test_energy_conserved_without_hydrodynamics(n):
    m = load_model(n)
    p = _hydro_off(P_C2)
    rng = np.random.default_rng(3)
    x0, _ = rand_state(n, rng)
    u = np.zeros(2)
    ode = buffered(m.f["ode"], None, u, p)  # Model.ode's function called without DM conversions (tests/buffered.py)
    assert np.array_equal(ode(x0), m.ode(x0, u, p))
    sol = solve_ivp(lambda t, x: ode(x), (0, 20), x0, method="DOP853", rtol=1e-11, atol=1e-12,
                    dense_output=False, t_eval=np.linspace(0, 20, 41))
    assert sol.success
    Et = np.array([sum(float(v) for v in m.f["energy"](x, p)) for x in sol.y.T])
    kin = np.array([float(m.f["energy"](x, p)[0]) for x in sol.y.T])
    assert np.ptp(kin) > 1.0, "trajectory should exchange kinetic and potential energy"
    assert np.ptp(Et) < 1e-7 * np.max(np.abs(kin)), f"energy drift {np.ptp(Et):.3e} J"


@pytest.mark.parametrize("n", [1, 2, 5])
def test_hydrodynamic_forces_never_add_energy(n):
    """With v0 = 0 the water is at rest: drag opposes motion, lift is normal to it, so the
    hydrodynamic power qd . tau_h <= 0 wherever the flow is not reversed (v_x > 0)."""
    m = load_model(n)
    p = P_C2.copy()
    p[params.INDEX["v0"]] = 0.0
    rng = np.random.default_rng(11)
    checked = 0
    while checked < 40:
        x, u = rand_state(n, rng)
        if np.min(np.array(m.f["flow"](x, p))) <= 0:
            continue
        tau_h = np.array(m.f["eom"](x, u, p)[3]).ravel()
        power = x[n + 1:] @ tau_h
        assert power <= 1e-9 * np.abs(tau_h).max() * np.abs(x[n + 1:]).max(), f"power {power} W > 0"
        checked += 1


def test_tinv_inverts_t_on_operating_region():
    m = load_model(1)
    rng = np.random.default_rng(5)
    for _ in range(200):
        x = np.array([rng.uniform(-1.5, -0.1), rng.uniform(-0.8, 0.8), rng.uniform(-0.5, 0.5), rng.uniform(-1, 1)])
        back = np.array(m.f["Tinv"](m.f["T"](x, P_C2), P_C2)).ravel()
        assert np.allclose(back, x, rtol=1e-10, atol=1e-10)
    # an estimate outside the physical set is clipped, not NaN
    z_bad = np.array([200.0, 0.0, 0.0, 0.0])
    assert np.all(np.isfinite(np.array(m.f["Tinv"](z_bad, P_C2))[[0, 1, 3]]))


def test_published_c2_equilibrium_is_an_equilibrium(calibration):
    m = load_model(1)
    cep = calibration["cep"]
    x = np.deg2rad(cep["x_deg"])
    u = np.deg2rad([cep["u1_deg"], cep["u2_deg"]])
    xdot = m.ode(x, u, P_C2)
    assert np.all(np.abs(xdot[2:]) < 1e-4), xdot
    assert abs(m.output(x, P_C2)[0] - cep["depth_m"]) < 1e-3


def test_refuses_missing_and_stale_code(tmp_path, monkeypatch):
    with pytest.raises(ModelError, match="run make derive N=7"):
        load_model(7)
    with pytest.raises(ModelError, match="integer >= 1"):
        load_model(0)
    # a hand-edited copy of the generated files is refused
    import shutil

    from tuvgen import model as model_mod

    src = model_mod.generated_dir() / "n1"
    shutil.copytree(src, tmp_path / "n1")
    monkeypatch.setenv("TUVGEN_GENERATED", str(tmp_path))
    c = tmp_path / "n1" / "tuv_n1.c"
    c.write_text(c.read_text().replace("casadi_real", "double", 1))
    with pytest.raises(ModelError, match="edited by hand"):
        Model(1)
    # a manifest from another model definition is stale
    shutil.copy(src / "tuv_n1.c", c)
    man = json.loads((tmp_path / "n1" / "manifest.json").read_text())
    man["model_hash"] = "0" * 64
    (tmp_path / "n1" / "manifest.json").write_text(json.dumps(man))
    with pytest.raises(ModelError, match="stale"):
        Model(1)


def test_wrong_parameter_vector_length():
    m = load_model(1)
    with pytest.raises(ModelError, match="parameter vector has length 3"):
        m.ode(np.zeros(4), np.zeros(2), np.zeros(3))


def test_vm_fallback_without_compiler(monkeypatch, tmp_path):
    monkeypatch.setenv("CC", "no-such-compiler-xyz")
    monkeypatch.setenv("TUVGEN_CACHE", str(tmp_path))
    with pytest.warns(UserWarning, match="no C compiler"):
        m = Model(1)
    assert m.backend == "vm"
    assert np.isfinite(m.ode(np.array([-1.0, 0, 0, 0]), np.zeros(2), P_C2)).all()
