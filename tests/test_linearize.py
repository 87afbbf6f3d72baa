"""C2 design quantities against the published values (Minowa 2018, calibration.json)."""
from __future__ import annotations

import json
import subprocess
import sys

import control
import numpy as np
import pytest

from tuvgen.cli.linearize import main as linearize_main
from tuvgen.control import design, lq
from tuvgen.errors import DesignError, EquilibriumError
from tuvgen.model import load_model, params
from tuvgen.model.equilibrium import find_equilibrium


def printed_decimals(v: float) -> int:
    s = repr(float(v))
    if "e" in s:
        return 12
    return len(s.split(".")[1].rstrip("0")) if "." in s else 0


def assert_published(ours, published, name):
    """2e-3 relative on entries >= 0.1; smaller ones within two units of the last printed digit."""
    ours = np.asarray(ours, float)
    published = np.asarray(published, float)
    assert ours.shape == published.shape, f"{name}: shape {ours.shape} vs {published.shape}"
    for idx, pub in np.ndenumerate(published):
        got = ours[idx]
        if abs(pub) >= 0.1:
            assert abs(got - pub) <= 2e-3 * abs(pub), f"{name}{idx}: {got} vs published {pub}"
        else:
            tol = 2 * 10.0 ** (-printed_decimals(pub))
            assert abs(got - pub) <= tol, f"{name}{idx}: {got} vs published {pub} (tol {tol})"


@pytest.fixture(scope="module")
def c2():
    p = params.case("C2")
    eq = find_equilibrium(p, 1)
    return p, eq, design(eq)


def test_c2_equilibrium(c2, calibration):
    _, eq, _ = c2
    cep = calibration["cep"]
    assert eq.success and eq.residual < 1e-8
    assert abs(eq.u_deg[0] - cep["u1_deg"]) <= 1e-3
    assert abs(eq.u_deg[1] - cep["u2_deg"]) <= 1e-3
    assert abs(eq.depth - cep["depth_m"]) <= 5e-4


def test_c2_matrices(c2, calibration):
    _, _, d = c2
    assert_published(d.lin.A, calibration["A"], "A")
    assert_published(d.lin.B, calibration["B"], "B")
    assert_published(d.lin.C, calibration["C"], "C")
    assert_published(d.K, calibration["K_lq"], "K")
    assert_published(d.P, calibration["P_lyap"], "P")
    assert_published(d.K_I, calibration["K_lqi"], "K_I")
    assert_published(d.L, calibration["L_kalman"], "L")
    lam = np.linalg.eigvalsh(d.P)
    assert_published([lam[0], lam[-1], 2 * lam[-1]],
                     [calibration["lambda_min_P"], calibration["lambda_max_P"], calibration["beta4"]], "lambda(P)")


def test_c2_eigenvalues(c2, calibration):
    _, _, d = c2
    pub = np.array([complex(re, im) for re, im in calibration["eig_A_minus_LC"]])
    ours = d.eig_A_LC
    for ev in pub:
        nearest = ours[np.argmin(np.abs(ours - ev))]
        assert abs(nearest - ev) <= 2e-3 * abs(ev), f"eig(A-LC): {nearest} vs {ev}"
    pub_h = [complex(re, im) for re, im in calibration["eig_hgo_error"]]
    for ev in pub_h:
        assert np.min(np.abs(d.eig_hgo - ev)) < 1e-3


def test_jacobians_equal_finite_differences_at_equilibrium(c2):
    p, eq, d = c2
    m = load_model(1)
    pv = p.vector()
    h = 1e-6
    A_fd = np.column_stack([(m.ode(eq.x + h * e, eq.u, pv) - m.ode(eq.x - h * e, eq.u, pv)) / (2 * h)
                            for e in np.eye(4)])
    B_fd = np.column_stack([(m.ode(eq.x, eq.u + h * e, pv) - m.ode(eq.x, eq.u - h * e, pv)) / (2 * h)
                            for e in np.eye(2)])
    assert np.allclose(d.lin.A, A_fd, rtol=1e-6, atol=1e-6 * np.abs(A_fd).max())
    assert np.allclose(d.lin.B, B_fd, rtol=1e-6, atol=1e-6 * np.abs(B_fd).max())


def test_gains_equal_python_control(c2):
    _, _, d = c2
    A, B, C = d.lin.A, d.lin.B, d.lin.C
    K_pc, _, _ = control.lqr(A, B, np.eye(4), np.eye(2))
    assert np.allclose(d.K, K_pc, rtol=1e-8, atol=1e-10)
    A_I = np.block([[A, np.zeros((4, 2))], [-C, np.zeros((2, 2))]])
    B_I = np.vstack([B, np.zeros((2, 2))])
    K_I_pc, _, _ = control.lqr(A_I, B_I, np.eye(6), np.diag([40.0, 1.0]))
    assert np.allclose(d.K_I, K_I_pc, rtol=1e-7, atol=1e-9)
    L_pc, _, _ = control.lqe(A, B, C, np.eye(2), np.eye(2))
    assert np.allclose(d.L, L_pc, rtol=1e-7, atol=1e-9)
    # the linearisation is a python-control StateSpace users can hand on
    sys_ = d.lin.sys
    assert isinstance(sys_, control.StateSpace) and sys_.nstates == 4


def test_params_file_round_trip_gives_identical_output(tmp_path, capsys):
    path = tmp_path / "c2.toml"
    path.write_text(params.params_file_text(params.case("C2")))
    assert params.load_params_file(path).vector().tolist() == params.case("C2").vector().tolist()
    linearize_main(["--case", "C2", "--format", "json"])
    a = json.loads(capsys.readouterr().out)
    linearize_main(["--params", str(path), "--format", "json"])
    b = json.loads(capsys.readouterr().out)
    ia, ib = a.pop("inputs"), b.pop("inputs")
    pa, pb = a.pop("provenance"), b.pop("provenance")  # where and when: the dates may differ by a second
    assert {k: v for k, v in pa.items() if k != "date"} == {k: v for k, v in pb.items() if k != "date"}
    assert a == b
    # the same values: the same identity, whatever the label; the label is the file's name
    assert ia["params_digest"] == ib["params_digest"]
    assert (ia["params"], ia["case"]) == ("C2", "C2") and (ib["params"], ib["case"]) == ("c2.toml", None)


@pytest.mark.parametrize("text, match", [
    ("[parameters]\nL = { value = 100.0, unit = \"m\" }\n", "missing parameter"),
    ("not toml at all [", "malformed"),
])
def test_bad_params_files(tmp_path, text, match):
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(params.ParameterError, match=match):
        params.load_params_file(path)


def test_params_validation_names_key_and_unit(tmp_path):
    good = params.params_file_text(params.case("C2"))
    path = tmp_path / "p.toml"
    path.write_text(good.replace('L = { value = 100.0, unit = "m" }', 'L = { value = 100.0, unit = "ft" }'))
    with pytest.raises(params.ParameterError, match="L has unit 'ft', expected 'm'"):
        params.load_params_file(path)
    path.write_text(good.replace('m_v = { value = 182.687', 'm_v = { value = -1.0'))
    with pytest.raises(params.ParameterError, match="m_v"):
        params.load_params_file(path)
    path.write_text(good + 'bogus = { value = 1.0, unit = "m" }\n')
    with pytest.raises(params.ParameterError, match="unknown parameter 'bogus'"):
        params.load_params_file(path)


def test_overrides():
    p = params.case("C2")
    q = p.perturbed(hydro_scale=0.8, payload_scale=1.5, v0=6.0)
    assert q["CL_m1"] == pytest.approx(0.8 * p["CL_m1"])
    assert q["CL_m2"] == p["CL_m2"]  # an angle offset, not a force coefficient
    assert q["m_v"] == pytest.approx(1.5 * p["m_v"]) and q["v0"] == 6.0
    c5 = params.case("C5")
    assert c5["CL_m2"] == pytest.approx(2 * p["CL_m2"])  # Reading 5


@pytest.mark.parametrize("case", params.CASES)
@pytest.mark.parametrize("n", [1, 2, 3, 5])
def test_all_cases_and_orders_have_equilibria(case, n):
    p = params.case(case)
    eq = find_equilibrium(p, n)
    assert eq.success, eq.message
    assert eq.residual < 1e-8
    assert abs(eq.depth - (p["L"] / 2 + p["L_v"])) < 1e-6
    d = design(eq)
    assert np.all(d.eig_A_BK.real < 0)


def test_n2_n5_published_equilibria():
    """control.md: n = 2 x = (-66.05, -53.55) deg, u* = (5.065, -0.497) deg; n = 5 u* = (5.805, -0.436) deg."""
    p = params.case("C2")
    e2 = find_equilibrium(p, 2)
    assert np.allclose(e2.x_deg[:2], [-66.05, -53.55], atol=6e-3)
    assert np.allclose(e2.u_deg, [5.065, -0.497], atol=1e-3)
    e5 = find_equilibrium(p, 5)
    assert np.allclose(e5.u_deg, [5.805, -0.436], atol=1e-3)


def test_bad_input_errors():
    p = params.case("C2")
    with pytest.raises(EquilibriumError, match="unreachable"):
        find_equilibrium(p, 1, depth=150.0)
    with pytest.raises(DesignError, match="positive definite"):
        lq(np.eye(2), np.eye(2), np.eye(2), -np.eye(2))
    with pytest.raises(params.ParameterError, match="known cases: C1"):
        params.case("C9")
    # the depth is reachable geometrically but needs wings beyond +-30 deg
    import math
    eq = find_equilibrium(p, 1, wing_limit=math.radians(3.0))
    assert not eq.success and "wing limit" in eq.message
    # geometrically reachable, but no trim exists (the wings cannot hold the cable that steep)
    eq = find_equilibrium(p, 1, depth=99.0)
    assert not eq.success and "did not converge" in eq.message


@pytest.mark.parametrize("args, msg", [
    (["--case", "C9"], "unknown case"),
    (["--n", "0"], "integer >= 1"),
    (["--n", "7"], "make derive N=7"),
    (["--depth", "500"], "unreachable"),
    (["--R", "1,-1"], "positive diagonal entries"),
])
def test_cli_errors_are_one_line(args, msg):
    from tests.inprocess import run_tool
    # --case C9 as a process (exit code, no traceback at the boundary), the others in this process
    r = (subprocess.run([sys.executable, "-m", "tuvgen.linearize", *args], capture_output=True, text=True)
         if args == ["--case", "C9"] else run_tool("linearize", args))
    assert r.returncode == 2
    assert msg in r.stderr and "Traceback" not in r.stderr and len(r.stderr.strip().splitlines()) == 1


def test_cli_json_keys():
    r = subprocess.run([sys.executable, "-m", "tuvgen.linearize", "--case", "C2", "--format", "json"],
                       capture_output=True, text=True, check=True)
    d = json.loads(r.stdout)
    for k in "inputs depth x_eq u_eq u_eq_deg residual A B C K P K_I L eig_A_BK eig_A_LC".split():
        assert k in d
    assert len(d["eig_A_LC"][0]) == 2  # [re, im]
    # the inputs are echoed, the weights included (issue: "R_I = diag(40, 1)" whatever was given)
    assert d["inputs"]["n"] == 1 and d["inputs"]["params"] == "C2"
    assert d["inputs"]["weights"]["R_I"] == [40.0, 1.0]


def test_cli_prints_and_records_the_weights_given():
    r = subprocess.run([sys.executable, "-m", "tuvgen.linearize", "--RI", "10,2", "--R", "2,2", "--format", "json"],
                       capture_output=True, text=True, check=True)
    d = json.loads(r.stdout)
    assert d["inputs"]["weights"]["R_I"] == [10.0, 2.0] and d["inputs"]["weights"]["R"] == [2.0, 2.0]
    t = subprocess.run([sys.executable, "-m", "tuvgen.linearize", "--RI", "10,2", "--R", "2,2"],
                       capture_output=True, text=True, check=True).stdout
    assert "R_I = diag(10, 2)" in t and "R = diag(2, 2)" in t and "diag(40, 1)" not in t
