"""The deployable C of the sampled controller (python -m tuvgen.export): C99, only <math.h>, the exact API,
the design and its provenance in the header, and the same numbers as the simulated controller."""
from __future__ import annotations

import ctypes
import json
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tuvgen import __version__
from tuvgen.hardware.export import MAX_REL_DIFF, CController, export_controller, strict_compile, verify
from tuvgen.hardware.spec import hardware
from tuvgen.loop.setup import setup
from tuvgen.model.params import case

C2 = case("C2")
ROOT = Path(__file__).resolve().parents[1]
API = [
    "#define TUV_CTRL_NSTATE",
    "typedef struct { double s[TUV_CTRL_NSTATE]; } tuv_ctrl_state;",
    "void tuv_ctrl_init(tuv_ctrl_state *st);",
    "void tuv_ctrl_step(tuv_ctrl_state *st, const double y[2], const double r[2], double u[2]);",
]


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    """Controller A at 50 Hz with sensor noise, exported once for the module."""
    ls = setup(C2, 1, "lqi-hgo")
    hw = hardware(rate=50, noise="0.01,0.05", seed=3)
    out = tmp_path_factory.mktemp("export") / "ctrl"
    info = export_controller(ls, hw, out)
    return ls, hw, out, info


def test_files_api_and_provenance(exported):
    _, _, out, info = exported
    assert sorted(Path(f).name for f in info["files"]) == ["tuv_ctrl.c", "tuv_ctrl.h"]
    assert sorted(p.name for p in out.iterdir()) == ["tuv_ctrl.c", "tuv_ctrl.h"]
    h = (out / "tuv_ctrl.h").read_text()
    for line in API:
        assert line in h, line
    assert re.search(r"#define TUV_CTRL_NSTATE 6\b", h)  # observer (4) + integrator (2)
    for text in ("case C2", C2.digest(), f"tuvgen {__version__}", "50 Hz", "eps = 0.01", "K_I (2 x 6)", "u* =",
                 "x* =", "wing limit"):
        assert text in h, text
    c = (out / "tuv_ctrl.c").read_text()
    assert re.findall(r"#\s*include\s*[<\"]([^>\"]+)", c) == ["tuv_ctrl.h", "math.h"]
    assert "malloc" not in c and "CASADI_PREFIX" not in c


def test_strict_compile_and_symbols(exported, tmp_path):
    _, _, out, _ = exported
    obj = strict_compile(out / "tuv_ctrl.c", tmp_path)  # -std=c99 -Wall -Wextra -Werror -pedantic; nm checks
    assert obj.is_file()
    # the header alone compiles as C99 too (a user's translation unit)
    user = tmp_path / "user.c"
    user.write_text('#include "tuv_ctrl.h"\nint main(void) { tuv_ctrl_state s; double y[2] = {50.2, 0}, u[2];\n'
                    '  tuv_ctrl_init(&s); tuv_ctrl_step(&s, y, y, u); return u[0] > 1.0; }\n')
    r = subprocess.run(["cc", "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", f"-I{out}", str(user),
                        str(out / "tuv_ctrl.c"), "-o", str(tmp_path / "user"), "-lm"], capture_output=True, text=True,
                       check=False)
    assert r.returncode == 0, r.stderr
    assert subprocess.run([str(tmp_path / "user")], check=False).returncode == 0


def test_first_step_at_the_design_point_gives_u_star(exported, tmp_path):
    ls, _, out, _ = exported
    ctrl = CController(out, tmp_path)
    y_star = ls.data["y_star"]
    u, s = ctrl.step(y_star, y_star)
    np.testing.assert_allclose(u, ls.u_star, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(s[4:], 0.0, atol=0.0)  # r - y = 0: the integrator stays at 0
    # tuv_ctrl_init put the observer at the CEP: z* = (depth*, 0, 0, 0)
    np.testing.assert_allclose(s[:4], [y_star[0], 0, 0, 0], atol=1e-9)


def test_exported_step_equals_the_simulated_controller_on_60_s_with_noise(exported):
    ls, hw, out, _ = exported
    v = verify(ls, hw, out, w0=np.radians([-0.2, 0.2, 0.2, 0.2]), T=60.0, calls=300_000)
    print({k: v[k] for k in ("max_rel_diff", "u_rel_diff", "xc_rel_diff", "x_rel_diff", "samples", "step_ns")})
    assert v["samples"] == 3000
    assert v["max_rel_diff"] <= MAX_REL_DIFF
    assert v["passed"]
    # the target is 1 us on the reference machine (measured ~0.6 us); a shared CI machine gets a wide margin
    assert 0 < v["step_ns"] < 10_000


def test_cli_json_and_force(tmp_path):
    out = tmp_path / "ctrl"
    argv = [sys.executable, "-m", "tuvgen.export", "--case", "C2", "--controller", "lqi-kalman", "--rate", "50",
            "--out", str(out), "--verify", "--T", "10", "--noise", "0.01,0.05", "--format", "json"]
    env = {"PYTHONPATH": str(ROOT)}
    import os
    env = {**os.environ, **env}
    p = subprocess.run(argv, capture_output=True, text=True, env=env, check=False, timeout=300)
    assert p.returncode == 0, p.stderr
    d = json.loads(p.stdout)
    for k in ("max_rel_diff", "step_ns", "files", "nstate"):
        assert k in d, k
    assert d["max_rel_diff"] <= MAX_REL_DIFF and d["nstate"] == 6 and len(d["files"]) == 2
    # an existing, non-empty folder: refused without --force, overwritten with it
    p = subprocess.run(argv[:-4], capture_output=True, text=True, env=env, check=False, timeout=300)
    assert p.returncode == 2 and "--force" in p.stderr and len(p.stderr.strip().splitlines()) == 1
    p = subprocess.run(argv[:-4] + ["--force"], capture_output=True, text=True, env=env, check=False, timeout=300)
    assert p.returncode == 0, p.stderr


def test_ctypes_harness_sees_only_the_api(exported, tmp_path):
    _, _, out, _ = exported
    ctrl = CController(out, tmp_path)
    assert hasattr(ctrl._dll, "tuv_ctrl_step") and hasattr(ctrl._dll, "tuv_ctrl_init")
    with pytest.raises(AttributeError):
        ctrl._dll.casadi_f0  # noqa: B018 - the CasADi step is static
    assert isinstance(ctrl.state, ctypes.Array)
