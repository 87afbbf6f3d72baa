"""What a level's 16 runs share, made once per level, is what each run made for itself: the keys and stored texts
(tuvgen.studies.spec.per_w0), byte for byte the ones made spec by spec (run_key, loop_key, the store's
json.dumps(compact(s), sort_keys=True)), so the store stays keyed by content and an existing store's results are
found again; the runs' starting accumulators (tuvgen.loop.simulate._acc0s), bit for bit _acc0's."""
from __future__ import annotations

import importlib
import json

import numpy as np
import pytest

from tuvgen.errors import ParameterError
from tuvgen.sea import Current, SeaState
from tuvgen.studies.idmax import patterns
from tuvgen.studies.spec import at_sea, compact, loop_key, loop_keys, run_key, run_keys, run_spec, stored_texts
from tuvgen.studies.store import Store


def _level(case, controller, id1, id2, **kw):
    ws = patterns(id1, id2)  # as id_max's level_ok makes them: one spec and its copies with their w0
    s0 = run_spec(case, 1, controller, ws[0], **kw)
    return [s0] + [{**s0, "w0_deg": [float(v) for v in w]} for w in ws[1:]]


def _specs():
    t = np.arange(0.0, 400.0, 0.5)
    rec = SeaState(record=(tuple(t), tuple(0.4 * np.cos(t / 2)), "ship.csv"))
    swell = SeaState(Current(0.3), (1.0, 8.0), None, 0, None, "test")
    specs = _level("C1", "lq-hgo", 0.1, 0.1) + _level("C2", "lq-state", 3.1, 3.3)
    specs += _level("C2", "lqi-kalman", 1.0, 1.2, finish="simulate", sea=rec.spec_sea())  # a record: by digest
    specs += _level("C5", "lq-state", 0.3, 0.4, **at_sea(swell))
    # Monte-Carlo-like runs: each its own seed (its own sea dict), nothing shared
    specs += [{**specs[-1], "sea": {**specs[-1]["sea"], "seed": k}, "w0_deg": [0.1 * k, 0, 0, 0]} for k in range(3)]
    odd = {**specs[0], "initial": "\x00w0_deg\x00"}  # the stand-in's own text in a value: made whole, still equal
    return specs + [odd, {**odd, "w0_deg": [1.0, 2.0, 3.0, 4.0]}, run_spec("C3", 1, "lq-state", (1, -1, 2, -2))]


def test_a_levels_keys_and_texts_are_the_ones_made_spec_by_spec():
    specs = _specs()
    assert run_keys(specs) == [run_key(s) for s in specs]
    assert loop_keys(specs) == [loop_key(s) for s in specs]
    assert stored_texts(specs) == [json.dumps(compact(s), sort_keys=True) for s in specs]
    assert len(set(run_keys(specs[:16]))) == 16 and len(set(loop_keys(specs[:16]))) == 1


def test_the_store_keeps_each_specs_own_text(tmp_path):
    specs = _specs()[:20]
    store = Store(tmp_path / "s.sqlite")
    store.put_many([(k, s, {"i": i}) for i, (k, s) in enumerate(zip(run_keys(specs), specs))])
    rows = dict(store.db.execute("SELECT key, spec FROM results"))
    assert [rows[run_key(s)] for s in specs] == [json.dumps(compact(s), sort_keys=True) for s in specs]
    got = store.get_many([run_key(s) for s in specs])
    assert [got[run_key(s)]["i"] for s in specs] == list(range(20))


@pytest.mark.parametrize("controller", ["lq-hgo", "lqi-kalman"])  # an observer's states; an integrator's
def test_a_batchs_starting_accumulators_are_each_runs_own(controller):
    from tuvgen.studies.executor import _setup_for, _simulator
    sim_mod = importlib.import_module("tuvgen.loop.simulate")
    spec = run_spec("C2", 1, controller)
    ls, _ = _setup_for(spec)
    sim = _simulator(1, controller)
    W0 = np.radians(patterns(2.3, 3.7))
    for x_plant in (None, ls.plant_eq + 0.01):
        want = np.array([sim_mod._acc0(sim, ls, w, x_plant) for w in W0])
        base = sim_mod._acc0(sim, ls, np.zeros(4), x_plant)  # a Plan's (run_plan)
        for got in (sim_mod._acc0s(sim, ls, W0, x_plant), sim_mod._acc0s(sim, ls, W0, x_plant, base)):
            assert got.shape == want.shape and np.array_equal(got, want)
        assert np.array_equal(sim_mod._acc0s(sim, ls, W0[3:4], x_plant, base), want[3:4])
    bad = W0.copy()
    bad[5, 2] = np.nan
    with pytest.raises(ParameterError, match="w0 must be finite"):
        sim_mod._acc0s(sim, ls, bad, None)


def test_the_kept_encoder_writes_json_dumps_bytes_and_kept_events_are_each_batchs_own():
    """Store._dumps is json.dumps (non-finite floats, nested lists, escapes); a Simulator's kept events
    (tuvgen.loop.events.KeptEvents) are loop_events' of each batch, also when batches interleave and for a changed e."""
    from tuvgen.loop.events import KeptEvents, loop_events
    from tuvgen.studies.executor import _setup_for
    from tuvgen.studies.store import _dumps
    r = {"a": 0.1, "b": [float("nan"), float("inf"), -float("inf"), None, True, 'q"\u00e9\n'], "c": {"d": 1e-05,
         "e": 1.2345678901234567e16, "f": [], "g": {}}, "h": -0.0, "i": 3}
    assert _dumps(r) == json.dumps(r)
    ls, _ = _setup_for(run_spec("C2", 1, "lq-state"))
    kept, e2 = KeptEvents((0, 0)), ls.e.copy()
    e2[1] += 1.0  # another towing profile's end
    batches = [([(0.0, ls.c, False)], ls.e), ([(0.0, ls.c, False), (40.0, ls.c, True)], ls.e)]
    batches.append((batches[0][0], e2))
    for _ in range(3):  # interleaved, as two searches' batches on one Simulator
        for segs, e in batches:
            ev, starts = kept.get(segs, e, 300.0)
            want = loop_events(segs, e, 300.0)
            assert all(np.array_equal(a, b) for a, b in zip(ev[:3], want)) and starts == list(want[0])


def test_a_w0s_text_is_json_dumps():
    """spec._w0_text (the w0 spliced into a level's keys and stored texts) is json.dumps' text of it, also for
    -0.0, subnormals, large floats and what it hands to json (ints, NaN, numpy floats, tuples)."""
    from tuvgen.studies.spec import _w0_text
    for w in ([0.1, -0.2, 1e-05, 3.0], [1e16, -0.0, 123456789.123, 5e-324], [1, 2.0, 3.0, 4.0],
              [float("nan"), 1.0, 2.0, float("inf")], [np.float64(0.3), 1.0, 2.0, 3.0], (1.0, 2.0, 3.0, 4.0)):
        assert _w0_text(w, ",") == json.dumps(w, separators=(",", ":"), sort_keys=True)
        assert _w0_text(w, ", ") == json.dumps(w, sort_keys=True)
