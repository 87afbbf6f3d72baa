"""The run path's shortcuts change no number (issue 21, section 5): a batch's summaries without the series
(series=False) equal the full results' to the bit; the design read from its content-keyed cache equals the one
solved, bit for bit, and a cached single run's process never imports SciPy."""
from __future__ import annotations

import os
import subprocess
import sys

import numpy as np
import pytest

import tuvgen
from tuvgen.control import design_cache
from tuvgen.control.design import design
from tuvgen.loop.simulate import simulate_batch
from tuvgen.model.equilibrium import find_equilibrium


@pytest.fixture(scope="module")
def c2():
    return tuvgen.setup(tuvgen.case("C2"), 1, "lq-state"), tuvgen.Simulator(1, "lq-state")


def test_summaries_without_series_equal_the_full_results(c2):
    ls, sim = c2
    # a converging run, one through the wing limit and a slack link (on continue), one that fails
    W0 = np.radians([[0.5, -0.5, 1.0, 1.0], [3.0, 3.0, 3.0, 3.0], [9.0, 9.0, 12.0, 12.0]])
    full = simulate_batch(sim, ls, W0, 60.0, on_slack="continue")
    summ = simulate_batch(sim, ls, W0, 60.0, on_slack="continue", series=False)
    assert len({r.status for r in full}) > 1  # the runs end differently: the comparison covers more than one path
    for a, b in zip(full, summ):
        assert a.to_dict() == b.to_dict()  # every number and text, exactly (dict equality of floats: bit for bit)
        assert b.t.shape == (1,) and b.x.shape == (1, a.x.shape[1]) and b.tension.shape == (1, a.tension.shape[1])
        assert b.t[0] == a.t[-1] and np.array_equal(b.x[0], a.x[-1]) and b.W[0] == a.W[-1]
        assert np.array_equal(b.u[0], a.u[-1]) and np.array_equal(b.y[0], a.y[-1])


def test_the_cached_design_is_the_solved_one_bit_for_bit(tmp_path, monkeypatch):
    monkeypatch.setenv("TUVGEN_CACHE", str(tmp_path))
    eq = find_equilibrium(tuvgen.case("C3"), 1)
    solved = design(eq, cache=False)
    first = design(eq)  # solves and writes the cache file
    files = list(tmp_path.glob("design-*.bin"))
    assert len(files) == 1
    again = design(eq)  # read from it
    other = design(eq, R=np.diag([10.0, 10.0]))  # other weights: another key, another file
    assert len(list(tmp_path.glob("design-*.bin"))) == 2
    for d in (first, again):
        for k in ("K", "S", "P", "K_I", "L", "Gamma", "eig_A_BK", "eig_A_LC", "eig_AI_BKI", "eig_hgo"):
            assert np.array_equal(getattr(d, k), getattr(solved, k)), k
        assert d.digest == solved.digest
    assert not np.array_equal(other.K, solved.K)
    # a damaged file (wrong size, or one changed byte) is not read: the design is solved again, the file rewritten
    size = files[0].stat().st_size
    assert size == 8 * sum(a * b for a, b in design_cache._shapes(4)) + 32
    for damage in (b"\0" * 24, bytes([files[0].read_bytes()[0] ^ 1]) + files[0].read_bytes()[1:]):
        files[0].write_bytes(damage)
        assert np.array_equal(design(eq).K, solved.K)
        assert files[0].stat().st_size == size and design_cache.read(design_cache.key(
            solved.lin.A, solved.lin.B, solved.lin.C, solved.weights), 4) is not None


def test_design_refuses_an_unknown_option():
    with pytest.raises(tuvgen.ParameterError, match="unknown option"):
        design(find_equilibrium(tuvgen.case("C2"), 1), Qx=np.eye(4))


def test_a_cached_single_run_does_not_import_scipy(c2):
    # c2 made the design in this cache; the tool's process reads it (and its compiled loop) from there
    code = ("import sys\nfrom tuvgen.cli.simulate import main\n"
            "rc = main(['--controller', 'lq-state', '--T', '30', '--w0', '1,1,1,1', '--format', 'json'])\n"
            "assert rc == 0, rc\nassert 'scipy' not in sys.modules, 'scipy imported by a cached run'\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=dict(os.environ), check=False)
    assert r.returncode == 0, r.stderr[-2000:]


def test_provenance_versions_are_the_installed_distributions():
    from importlib.metadata import PackageNotFoundError, version

    from tuvgen.provenance import _version
    for name in ("casadi", "numpy", "scipy", "control"):
        try:
            expected = version(name)
        except PackageNotFoundError:
            expected = None
        assert _version(name) == expected, name
    assert _version("no_such_package_tuvgen") is None


def test_simulate_refuses_an_unknown_option(c2):
    ls, sim = c2
    with pytest.raises(tuvgen.ParameterError, match="unknown option.*on_slak"):
        tuvgen.simulate(sim, ls, np.zeros(4), 5.0, on_slak="stop")
    with pytest.raises(tuvgen.ParameterError, match="unknown option"):
        tuvgen.setup(tuvgen.case("C2"), 1, "lq-state", Qi=np.eye(6))
