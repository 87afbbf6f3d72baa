"""A library found by its recipe (tuvgen.model.recipes, issue 24): the same library as the one its functions
compile to, found without building them; a record that names anything but a good source is not trusted."""
from __future__ import annotations

import casadi as ca
import numpy as np
import pytest

from tuvgen.loop.cfunc import CFunction
from tuvgen.model import ccache
from tuvgen.model.recipes import compile_recipe


@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv("TUVGEN_CACHE", str(tmp_path / "cache"))
    return tmp_path / "cache"


def _maker(calls, scale=2.0):
    def make():
        calls.append(1)
        x = ca.SX.sym("x", 3)
        return [ca.Function("tst_recipe", [x], [ca.vertcat(scale * x, ca.sumsqr(x))])]
    return make


def test_a_recipe_seen_before_gives_the_same_library_without_building(cache):
    calls = []
    lib, fns = compile_recipe("tst_recipe", ("a",), _maker(calls), "-O0")
    again, none = compile_recipe("tst_recipe", ("a",), _maker(calls), "-O0")
    assert calls == [1] and fns is not None and none is None and again == lib
    assert lib == ccache.compile_functions("tst_recipe", fns, "-O0")  # the library compile_functions gives
    x = np.array([0.5, -1.0, 2.0])
    got, want = CFunction(again, "tst_recipe")(x), CFunction(lib, "tst_recipe", fns[0])(x)  # shapes from the library
    assert [g.shape for g in got] == [(4, 1)] and np.array_equal(got[0], want[0])
    # other parts (the loop, a step, a builder's source): another recipe, built
    compile_recipe("tst_recipe", ("b",), _maker(calls, 3.0), "-O0")
    assert calls == [1, 1]


def test_a_record_of_a_changed_or_foreign_source_is_not_trusted(cache):
    calls = []
    lib, _ = compile_recipe("tst_recipe", ("a",), _maker(calls), "-O0")
    record = next(cache.glob("tst_recipe-*.recipe"))
    src = cache / record.read_text()
    src.write_text(src.read_text() + "\n/* changed */\n")
    with pytest.warns(ccache.CacheWarning, match="does not hold the text"):
        again, fns = compile_recipe("tst_recipe", ("a",), _maker(calls), "-O0")
    assert calls == [1, 1] and fns is not None and again == lib  # built again: the source rewritten, same library
    for text in ("../elsewhere.c", "other_fn-0123456789abcdef.c", ""):
        record.write_text(text)
        compile_recipe("tst_recipe", ("a",), _maker(calls), "-O0")
    assert len(calls) == 5 and record.read_text() == src.name


def test_a_cached_rk4_chunk_is_not_built_again(monkeypatch):
    """The RK4 chunk of a Simulator is built once (its record written); the next Simulator finds it by its recipe
    and runs bit for bit the same."""
    import tuvgen
    from tuvgen.loop.engine import Simulator
    from tuvgen.loop.simulate import simulate
    from tuvgen.model.params import case
    a = Simulator(1, "lq-state", method="rk4")

    def refuse(*_):
        raise AssertionError("the chunk was built although its recipe was compiled before")
    monkeypatch.setattr(Simulator, "_chunk_function", refuse)
    b = Simulator(1, "lq-state", method="rk4")
    ls = tuvgen.setup(case("C2"), 1, "lq-state")
    ra, rb = (simulate(s, ls, np.radians([0.5, 0.5, 0.0, 0.0]), 5.0) for s in (a, b))
    assert np.array_equal(ra.x, rb.x) and np.array_equal(ra.u, rb.u) and ra.x.shape[0] == 251


def test_a_cached_sampled_loop_is_not_built_again(monkeypatch):
    """The sampled-data loop's library (chunk, outputs, sensor, plant sample) is found by its recipe: a second
    SampledSimulator of the same structure builds none of its pieces and runs bit for bit the same."""
    import tuvgen
    from tuvgen.hardware.discrete import resolve
    from tuvgen.hardware.sampled import run_sampled
    from tuvgen.hardware.sampled_loop import SampledSimulator, plant_substeps
    from tuvgen.hardware.spec import PLANT_STEP_MAX, Hardware
    from tuvgen.model.params import case
    ls = tuvgen.setup(case("C2"), 1, "lqi-kalman")
    hw = resolve(Hardware(rate=50.0), ls.controller)
    kw = dict(discretisation=hw.discretisation.text, substeps=plant_substeps(hw.rate, PLANT_STEP_MAX),
              samples_per_chunk=50)
    a = SampledSimulator(1, "lqi-kalman", **kw)

    def refuse(*_):
        raise AssertionError("the sampled loop was built although its recipe was compiled before")
    monkeypatch.setattr(SampledSimulator, "_build", refuse)
    b = SampledSimulator(1, "lqi-kalman", **kw)
    assert b.backend == "c"
    ra, rb = (run_sampled(s, ls, hw, np.radians([0.5, 0.5, 0.0, 0.0]), 3.0) for s in (a, b))
    assert np.array_equal(ra.x, rb.x) and np.array_equal(ra.u, rb.u) and ra.x.shape[0] > 100
