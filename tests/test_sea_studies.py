"""The studies at sea (issue 15 item 3, "every tool takes them"): id_max, the robustness matrix and depth
tracking under a current and a moving tow point.

References: Galilean invariance (a uniform current c under towing speed v0 is still water at v0 - c, so
id_max in a 0.5 m/s current must equal id_max at 3.5 m/s in still water, run for run); the same run made
directly with tuvgen.simulate (a study's cell at sea must be exactly that run: the options are honoured, not
dropped on the way to the engine); a still-water study unchanged by the sea's plumbing.
"""
from __future__ import annotations

import json

import numpy as np
import pytest

from tuvgen import defaults
from tuvgen.loop.engine import Simulator
from tuvgen.loop.setup import setup
from tuvgen.loop.simulate import simulate
from tuvgen.model.params import case
from tuvgen.sea import Current, SeaState
from tuvgen.studies.executor import Executor
from tuvgen.studies.idmax import id_max
from tuvgen.studies.robustness import matrix
from tuvgen.studies.spec import at_sea, run_spec
from tuvgen.studies.store import Store
from tuvgen.studies.track import gain_switching

SWELL = SeaState(Current(0.3), (1.0, 8.0), None, 0, None, "test")


@pytest.fixture()
def ex(tmp_path):
    with Executor(Store(tmp_path / "store.sqlite"), progress=False) as e:
        yield e


def test_id_max_in_a_uniform_current_is_id_max_at_the_relative_speed(ex):
    """Galilean invariance through the whole study: every run of the search sees the same relative flow, so
    the search takes the same path (same runs, same levels) and ends at the same id_max and depth range."""
    in_current = id_max(ex, "C2", 1, "lqi-kalman", search="bisect", sea=SeaState(Current(0.5)))
    slower = id_max(ex, "C2", 1, "lqi-kalman", search="bisect", v0=3.5)
    assert in_current["id_max_deg"] == slower["id_max_deg"] and in_current["id_max_deg"][0] > 0
    assert in_current["runs"] == slower["runs"]
    assert np.allclose(in_current["depth_range"], slower["depth_range"], atol=2e-4)
    assert in_current["sea"]["current"] == {"c0": 0.5, "c1": 0.0} and slower["sea"] is None
    # and the current matters: the same study in still water at 4 m/s differs
    still = id_max(ex, "C2", 1, "lqi-kalman", search="bisect")
    assert still["id_max_deg"] != in_current["id_max_deg"]


def test_a_robustness_cell_at_sea_is_the_run_simulate_makes(ex):
    """Cell (n = 1, towing profile a, coefficients x1.2, payload x1, controller B) in a 1 m, 8 s swell and a
    0.3 m/s current, against tuvgen.simulate on the same plant, sea and engine accuracy."""
    out = matrix(ex, "C2", ns=(1,), profiles=("a",), hydro=(1.2,), payload=(1.0,), controllers=("B",), sea=SWELL)
    row = out["rows"][0]
    assert out["sea"]["heave"] == {"amplitude_m": 1.0, "period_s": 8.0} and out["published"] is None
    assert "at sea" in out["criterion"] and "at sea" in out["sea_text"]
    p = case("C2")
    ls = setup(p, 1, "lqi-kalman", plant=p.perturbed(hydro_scale=1.2, current=SWELL.current), profile=defaults.V0_PROFILES["a"])
    sim = Simulator(1, "lqi-kalman", method=defaults.MC_METHOD, rtol=defaults.MC_RTOL, atol=defaults.MC_ATOL)
    ref = simulate(sim, ls, np.zeros(4), ls.T_default, heave=SWELL.heave(), stop_on_failure=True,
                   on_slack="continue")
    assert row["status"] == ref.status.value == "held at sea"
    assert row["peak_attitude_deg"] == pytest.approx(float(np.degrees(ref.peak_attitude)), rel=1e-12)
    for k in ("depth_error_rms_m", "attitude_max_deg", "tow_tension_max_N"):
        assert row["metrics"][k] == pytest.approx(ref.metrics[k], rel=1e-12), k
    # the heave moved the vehicle: the still-water cell is a different run
    still = matrix(ex, "C2", ns=(1,), profiles=("a",), hydro=(1.2,), payload=(1.0,), controllers=("B",))["rows"][0]
    assert still["status"] == "converged" and still["peak_attitude_deg"] != row["peak_attitude_deg"]


def test_a_calm_sea_leaves_a_study_as_it_was(ex):
    """No current and a steady tow point: a spec has exactly the fields it had before the sea (commit 92ad3ee's
    run_spec), so its store key is what it was; the sea's fields appear only where given."""
    assert at_sea(None) == {} and at_sea(SeaState()) == {}
    before_the_sea = {"params", "plant", "n", "controller", "w0_deg", "T", "profile", "switches", "references",
                      "u_limit_deg", "eps", "design_depth", "finish", "initial", "on_slack", "cable"}
    assert set(run_spec("C2", 1, "lq-hgo", **at_sea(SeaState()))) == before_the_sea
    assert set(run_spec("C2", 1, "lq-hgo", **at_sea(SWELL))) - before_the_sea == {"current", "sea", "method", "rtol",
                                                                                   "atol"}
    kw = at_sea(SWELL)
    assert kw["finish"] == "simulate" and kw["sea"]["regular"] == [1.0, 8.0] and kw["current"] == (0.3, 0.0)


def test_gain_switching_at_sea_states_its_sea_and_criterion(ex):
    """One switching direction at sea: every run carries the sea (one realisation), and the outcome says
    'held at sea' or names the failure."""
    out = gain_switching(ex, "C2", controllers=("lq-hgo",), dds=(5, 10), sea=SWELL)
    row = out["controllers"]["lq-hgo"]
    assert out["sea"]["current"]["c0"] == 0.3 and "regular heave 1 m at 8 s" in out["sea_text"]
    assert row["descending"]["dd_max"] == 10 and row["ascending"]["dd_max"] == 10
    k = next(k for k in row if k.startswith("pattern4'"))
    assert row[k]["status"] in ("held at sea", "attitude limit") and "depth_error_rms_m" in row[k]["metrics"]


def test_robustness_cli_at_sea_json(tmp_path, capsys):
    from tuvgen.cli.robustness import main
    rc = main(["--n", "1", "--current", "0.3", "--heave", "1:8", "--store", str(tmp_path / "s.sqlite"),
               "--format", "json", "--no-progress"])
    assert rc == 0
    out = json.loads(capsys.readouterr().out)[0]
    assert len(out["rows"]) == 24 and out["sea"]["heave"]["period_s"] == 8.0
    assert {r["status"] for r in out["rows"]} <= {"held at sea", "attitude limit", "non-finite state"}
    assert all("depth_error_rms_m" in r["metrics"] for r in out["rows"] if r["peak_attitude_deg"] is not None)


def test_gusts_reach_every_run_of_a_study_with_each_runs_seed(ex):
    """A Monte-Carlo study under gusts alone (RMS 0.1 m/s, 120 s): run k's gusts are realised from seed + k, and
    each stored run is the tuvgen.simulate run with those gusts (the spec carries them as content)."""
    from tuvgen.studies.montecarlo import montecarlo
    st = SeaState(Current(0.3), seed=7, gusts=(0.1, 120.0))
    e = montecarlo(ex, "C2", 1, ["lqi-kalman"], sea=st, runs=2, seed=7, T=120.0)[0]
    p = case("C2")
    ls = setup(p, 1, "lqi-kalman", plant=p.perturbed(current=st.current))
    sim = Simulator(1, "lqi-kalman", method=defaults.MC_METHOD, rtol=defaults.MC_RTOL, atol=defaults.MC_ATOL)
    for k in range(2):
        ref = simulate(sim, ls, np.zeros(4), 120.0, gusts=st.gust(7 + k), on_slack="continue")
        assert e["per_run"]["depth_error_rms_m"][k] == pytest.approx(ref.metrics["depth_error_rms_m"], rel=1e-12)
    assert e["per_run"]["depth_error_rms_m"][0] != e["per_run"]["depth_error_rms_m"][1]
    assert e["sea"]["gusts"] == {"rms_m_s": 0.1, "period_s": 120.0}


def test_gusts_in_a_conditions_file(tmp_path):
    from tuvgen.errors import ParameterError
    from tuvgen.sea import load_sea_state
    f = tmp_path / "c.toml"
    f.write_text('[current]\nc0 = { value = 0.3, unit = "m/s" }\ngust_rms = { value = 0.05, unit = "m/s" }\n'
                 'gust_period = { value = 300, unit = "s" }\n')
    st = load_sea_state(f)
    assert st.gusts == (0.05, 300.0) and st.moving and not st.tow_moving and st.heave() is None
    g = st.gust(3)
    assert g.rms == 0.05 and g.period == 300.0 and g.seed == 3 and g.build_up == pytest.approx(300 / 10 ** 0.5)
    f.write_text('[current]\ngust_period = { value = 300, unit = "s" }\n')
    with pytest.raises(ParameterError, match="gust_period needs gust_rms"):
        load_sea_state(f)


def test_a_heave_record_is_keyed_and_stored_by_its_digest(tmp_path):
    """A record's samples key the run through their digest (another sample: another key) and the store keeps
    the digest, not the samples; a study whose record does not last T is refused before any run."""
    from tuvgen.errors import ParameterError
    from tuvgen.studies.montecarlo import plan
    from tuvgen.studies.spec import compact, run_key
    t = np.arange(0.0, 500.0, 0.5)
    z = 0.5 * np.cos(2 * np.pi * t / 9.0)
    st = SeaState(record=(tuple(t), tuple(z), "ship.csv"))
    spec = run_spec("C2", 1, "lqi-kalman", finish="simulate", sea=st.spec_sea())
    z2 = z.copy()
    z2[100] += 1e-9
    other = run_spec("C2", 1, "lqi-kalman", finish="simulate",
                     sea=SeaState(record=(tuple(t), tuple(z2), "ship.csv")).spec_sea())
    assert run_key(spec) != run_key(other) and run_key(spec) == run_key(json_roundtrip(spec))
    small = compact(spec)["sea"]["record"]
    assert small["samples"] == t.size and len(small["digest"]) == 16 and "t" not in small
    store = Store(tmp_path / "s.sqlite")
    store.put_many([(run_key(spec), spec, {"ok": True})])
    (stored,) = store.db.execute("SELECT spec FROM results").fetchone()
    assert len(stored) < 5000 and small["digest"] in stored
    short = SeaState(seed=1, record=(tuple(t[:100]), tuple(z[:100]), "short.csv"))
    with pytest.raises(ParameterError, match="lasts 49.5 s, shorter than the run's T = 300 s"):
        plan("C2", ["lqi-kalman"], sea=short, runs=1, seed=1)


def json_roundtrip(spec):
    return json.loads(json.dumps(spec))


def test_gusts_that_could_reverse_the_flow_are_refused_before_a_monte_carlo_study():
    from tuvgen.errors import ParameterError
    from tuvgen.studies.montecarlo import plan
    with pytest.raises(ParameterError, match="reach the towing speed"):
        plan("C2", ["lqi-kalman"], sea=SeaState(Current(0.3), gusts=(3.0, 190.0)), runs=2, seed=1)


def test_the_hardware_map_honours_gusts():
    """The sweep's cells under gusts are not the calm ones (the gusts reach the sampled loop)."""
    from tuvgen.hardware.sweep import sweep
    from tuvgen.sea import SeaState
    kw = dict(seeds=(0,), T=60.0)
    calm = sweep(case("C2"), ["lqi-kalman"], [50.0], [(0.0, 0.0)], **kw)[0]
    gust = sweep(case("C2"), ["lqi-kalman"], [50.0], [(0.0, 0.0)], sea=SeaState(gusts=(0.2, 63.0), seed=1), **kw)[0]
    assert calm["held"] == gust["held"] == 4 and gust["rms_depth"] > 2 * calm["rms_depth"]
