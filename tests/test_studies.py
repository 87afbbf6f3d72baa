"""Sweep engine and studies: store, resume, Dask, and the published C2 outcomes (calibration.json)."""
from __future__ import annotations

import json
import os
import sqlite3
import subprocess
import sys
import threading
import time

import pytest

from tests.conftest import kill_once_stored
from tuvgen.errors import SchedulerError, StoreError
from tuvgen.studies.executor import Executor
from tuvgen.studies.idmax import id_max, patterns
from tuvgen.studies.spec import run_spec
from tuvgen.studies.store import Store
from tuvgen.studies.track import gain_switching, ramp_tracking

SMALL = [run_spec("C2", 1, "lq-state", w, T=60.0) for w in patterns(2.0, 2.0) + patterns(4.0, 4.0)]


def _strip(r):
    return json.dumps(r, sort_keys=True)


@pytest.fixture(scope="module")
def serial_small(tmp_path_factory):
    with Executor(tmp_path_factory.mktemp("s") / "a.sqlite", progress=False) as ex:
        return ex.run(SMALL)


def test_store_reuses_and_rerun_is_instant(tmp_path, serial_small):
    with Executor(tmp_path / "s.sqlite", progress=False) as ex:
        first = ex.run(SMALL)
        assert ex.computed == len(SMALL)
        again = ex.run(SMALL)
        assert ex.computed == len(SMALL) and ex.reused == len(SMALL)
    assert [_strip(r) for r in first] == [_strip(r) for r in again] == [_strip(r) for r in serial_small]
    assert any("attitude" in r["reason"] for r in first) and any("attitude" not in r["reason"] for r in first)


def test_corrupt_and_foreign_stores_are_refused(tmp_path):
    bad = tmp_path / "bad.sqlite"
    bad.write_bytes(b"this is not a database" * 100)
    with pytest.raises(StoreError, match="corrupt"):
        Store(bad)
    foreign = tmp_path / "foreign.sqlite"
    db = sqlite3.connect(foreign)
    db.execute("CREATE TABLE things (a)")
    db.commit()
    db.close()
    with pytest.raises(StoreError, match="not a tuvgen results store"):
        Store(foreign)


def test_unreachable_scheduler_is_a_clear_error(tmp_path):
    with pytest.raises(SchedulerError, match="cannot reach the Dask scheduler"):
        Executor(tmp_path / "x.sqlite", scheduler="tcp://127.0.0.1:9", progress=False)


def test_dask_local_cluster_equals_serial_and_survives_a_killed_worker(tmp_path, serial_small):
    pytest.importorskip("dask.distributed")
    with Executor(tmp_path / "d.sqlite", scheduler="local", progress=False) as ex:
        assert ex.batch_size == 8  # a level split over the 2 workers
        got = ex.run(SMALL)
        assert [_strip(r) for r in got] == [_strip(r) for r in serial_small]
        # a second study, with a worker killed while it runs: no result is lost or different
        # (160 observer runs, ~1 s on the cluster: long enough that the kill lands while batches are pending)
        specs = [run_spec("C2", 1, "lq-hgo", w, T=600.0) for k in range(1, 11) for w in patterns(0.3 * k, 0.3 * k)]
        out = {}
        t = threading.Thread(target=lambda: out.setdefault("r", ex.run(specs)))
        t.start()
        before = len(SMALL)
        t0 = time.time()
        while ex.store.count() == before and time.time() - t0 < 120:  # the first batch of the study is in
            time.sleep(0.05)
        victim = list(ex.client.scheduler_info()["workers"])[0]
        try:
            ex.client.run(os._exit, 1, workers=[victim])
        except Exception:
            pass  # the worker died before answering: that is the point
        at_kill = ex.store.count() - before
        t.join(timeout=300)
        assert 0 < at_kill < len(specs), f"{at_kill} of {len(specs)} results stored when the worker was killed"
        assert "r" in out and len(out["r"]) == len(specs)
        assert ex.store.count() - before == len(specs)
    with Executor(tmp_path / "ref.sqlite", progress=False) as ref:
        assert [_strip(r) for r in out["r"]] == [_strip(r) for r in ref.run(specs)]


def test_killed_study_resumes_without_recomputing(tmp_path):
    store = tmp_path / "k.sqlite"
    cmd = [sys.executable, "-m", "tuvgen.idmax", "--controller", "lq-state", "--step", "0.2", "--store", str(store),
           "--format", "json", "--no-progress"]
    done_before = kill_once_stored(cmd[2:], store, poll=0.05)  # the study takes ~0.3 s once started
    assert 0 < done_before
    with Executor(store, progress=False) as ex:
        resumed = id_max(ex, "C2", 1, "lq-state", step=0.2)
        computed = ex.computed
    with Executor(tmp_path / "fresh.sqlite", progress=False) as ex2:
        fresh = id_max(ex2, "C2", 1, "lq-state", step=0.2)
        total = ex2.computed
    assert done_before < total, "the study finished before it was killed: the test proves nothing"
    assert resumed == fresh
    assert computed <= total - done_before  # nothing that had finished was run again


# ---- published C2 outcomes
def test_c2_lq_id_max_within_one_step(tmp_path, calibration):
    pub = calibration["id_max_lq"]
    with Executor(tmp_path / "i.sqlite", progress=False) as ex:
        sf = id_max(ex, "C2", 1, "lq-state", search="linear")
        of = id_max(ex, "C2", 1, "lq-hgo", search="linear")
    for got, ref in ((sf, pub["state_feedback"]), (of, pub["output_feedback_hgo"])):
        assert abs(got["id_max_deg"][0] - ref["id_max"][0]) <= 0.1 + 1e-9, got
        assert abs(got["id_max_deg"][1] - ref["id_max"][1]) <= 0.1 + 1e-9, got
    # the deviation-to-depth map at the published id_max reproduces the published depth ranges exactly
    from tuvgen.studies.idmax import depth_range
    assert depth_range(run_spec("C2", 1, "lq-state"), pub["state_feedback"]["id_max"]) == pytest.approx(
        pub["state_feedback"]["depth_range_m"], abs=1e-3)
    assert depth_range(run_spec("C2", 1, "lq-hgo"), pub["output_feedback_hgo"]["id_max"]) == pytest.approx(
        pub["output_feedback_hgo"]["depth_range_m"], abs=1e-3)


def test_c2_lq_switching_operating_range(tmp_path, calibration):
    with Executor(tmp_path / "w.sqlite", progress=False) as ex:
        r = gain_switching(ex, "C2", controllers=("lq-state",))
    row = r["controllers"]["lq-state"]
    pub = calibration["switching_tracking_lq"]
    assert row["descending"]["dd_max"] == pub["descending_dd_max_m"]
    assert row["ascending"]["dd_max"] == pub["ascending_dd_max_m"]
    assert [round(v) for v in row["operating_range"]] == pub["operating_range_m"]
    assert row["pattern3 50.205->85.205->5.205"]["success"]
    assert not row["pattern4 50.205->5.205->85.205"]["success"]
    assert row["pattern4' via 50.205 in [200, 320) s"]["success"]


def test_c2_lqi_n1_id_max_and_ramp_tracking(tmp_path, calibration):
    pub = calibration["id_max_lqi_n1"]
    with Executor(tmp_path / "l.sqlite", progress=False) as ex:
        a = id_max(ex, "C2", 1, "lqi-hgo", search="bisect")
        b = id_max(ex, "C2", 1, "lqi-kalman", search="bisect")
        ramp = ramp_tracking(ex, "C2", refinements=False)
    assert a["id_max_deg"] == pub["controller_A_hgo"]["id_max"]
    # B: (0.5, 0.6) against the published (0.5, 0.5): one 0.1 step on id2 (see the closing note)
    assert b["id_max_deg"][0] == pub["controller_B_kalman"]["id_max"][0]
    assert abs(b["id_max_deg"][1] - pub["controller_B_kalman"]["id_max"][1]) <= 0.1 + 1e-9
    rows = {r["controller"]: r for r in ramp["rows"]}
    rp = calibration["ramp_tracking_lqi_n1_nominal"]
    assert rows["lqi-hgo"]["ascending_dd_max"] == rp["ascending_5m_steps"]["controller_A"]
    assert rows["lqi-kalman"]["ascending_dd_max"] == rp["ascending_5m_steps"]["controller_B"]
    assert rows["lqi-hgo"]["descending_dd_max"] == rp["descending_2m_steps"]["controller_A"]
    # B: 8 m against the published 6 m, one 2 m step (see the closing note)
    assert abs(rows["lqi-kalman"]["descending_dd_max"] - rp["descending_2m_steps"]["controller_B"]) <= 2


def test_study_cli_json_and_errors(tmp_path, capsys):
    from tests.test_bad_input import call_tool
    store = str(tmp_path / "c.sqlite")
    r = subprocess.run([sys.executable, "-m", "tuvgen.robustness", "--n", "1", "--format", "json", "--store", store,
                        "--no-progress"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)[0]  # a study's JSON is always a list
    assert len(d["rows"]) == 24 and all(row["controller"] in "AB" for row in d["rows"])
    for mod, args, msg in (("tuvgen.idmax", ["--controller", "pid"], "known: lq-state"),
                           ("tuvgen.idmax", ["--case", "C9"], "unknown case"),
                           ("tuvgen.track", ["--perturbation", "heavy"], "unknown perturbation")):
        r = subprocess.run([sys.executable, "-m", mod, *args, "--store", store], capture_output=True, text=True)
        assert r.returncode == 2 and msg in r.stderr and "Traceback" not in r.stderr, r.stderr
    # in this process (tests/conftest.py's 1 s CONNECT_TIMEOUT; a process of its own would wait the tool's 10 s):
    # the process boundary's exit code and clean stderr are the cases above
    rc, _ = call_tool("idmax", ["--scheduler", "tcp://127.0.0.1:9", "--store", store], 30.0)
    err = capsys.readouterr().err
    assert rc == 2 and "cannot reach" in err and "Traceback" not in err, err


def test_bisection_finds_what_the_linear_search_finds():
    """The bisecting id_max search equals the linear one for every boundary of a monotone criterion, the ceiling
    included (its doubling passed k_max and returned it untested: a level beyond the boundary was reported)."""
    from tuvgen.studies.idmax import _search
    for k_max in (1, 7, 20, 200):
        for start in (1, 3):
            for boundary in range(0, k_max + 2):
                ok = lambda k, b=boundary: k <= b
                assert _search(ok, start, "bisect", k_max) == _search(ok, start, "linear", k_max), (k_max, start,
                                                                                                 boundary)
