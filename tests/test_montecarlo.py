"""The Monte-Carlo study at sea (issue 15 item 5): the Wilson interval, a study whose every run succeeds,
serial = Dask bit for bit, resuming without recomputing, seeds, the study's accuracy against a tight run,
and the run specs at sea (their content, their batching, old specs unchanged)."""
from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest

from tests.conftest import kill_once_stored
from tuvgen.config import Integration, Plant
from tuvgen.errors import ParameterError
from tuvgen.model.params import case
from tuvgen.sea import Current, SeaState
from tuvgen.studies.executor import Executor
from tuvgen.studies.montecarlo import Z95, draws, montecarlo, specs_for, wilson
from tuvgen.studies.spec import loop_key, run_key, run_spec, sea_state
from tuvgen.studies.store import Store

MODERATE = SeaState(Current(0.3, 0.0), None, (2.0, 8.0, 3.3), 1)
GENTLE = SeaState(Current(0.3, 0.0), None, (0.5, 6.0, 3.3), 1)


def _wilson_roots(k, n, z):
    """The Wilson bounds as the roots of (p_hat - p)^2 = z^2 p (1 - p) / n, a quadratic in p (independent
    of the closed form in tuvgen.studies.montecarlo)."""
    ph = k / n
    a, b, c = 1 + z * z / n, -(2 * ph + z * z / n), ph * ph
    r = np.sort(np.roots([a, b, c]).real)
    return float(r[0]), float(r[1])


def test_wilson_interval_against_an_independent_computation():
    from scipy.stats import norm
    assert Z95 == pytest.approx(norm.ppf(0.975), abs=1e-12)
    z2 = Z95 ** 2
    for n in (1, 10, 16, 100, 1000):
        assert wilson(n, n) == (n / (n + z2), 1.0)           # every run succeeds
        lo, hi = wilson(0, n)                                 # none does
        assert lo == 0.0 and hi == pytest.approx(z2 / (n + z2), rel=1e-12)
        for k in sorted({1, n // 3, n // 2, n - 1} - {0, n}):
            assert wilson(k, n) == pytest.approx(_wilson_roots(k, n, Z95), rel=1e-9, abs=1e-12)
    # published values: Newcombe (1998), Stat. Med. 17, 857-872, Table I, method 3 (the Wilson score interval)
    for (k, n), ci in {(81, 263): (0.2553, 0.3662), (15, 148): (0.0624, 0.1605), (0, 20): (0.0, 0.1611),
                       (1, 29): (0.0061, 0.1718)}.items():
        assert wilson(k, n) == pytest.approx(ci, abs=5e-5)
    for bad in ((1, 0), (-1, 5), (6, 5)):
        with pytest.raises(ParameterError):
            wilson(*bad)


def test_draws_are_reproducible_and_independent_of_the_other_option():
    w, c = draws(1, 7, 2.0, (0.1, 0.5))
    assert (w, c) == draws(1, 7, 2.0, (0.1, 0.5))
    assert all(-2.0 <= v <= 2.0 for v in w) and 0.1 <= c <= 0.5
    assert draws(1, 7, 2.0)[0] == w                     # the current range does not change w0
    assert draws(1, 7, 0.0, (0.1, 0.5))[1] == c           # nor w0's range the current
    assert draws(1, 8, 2.0)[0] != w and draws(2, 7, 2.0)[0] != w
    assert draws(1, 7, 0.0)[0] == [0.0] * 4


def test_sea_specs_hold_their_conditions_and_batch_together():
    specs = specs_for("C2", "lqi-kalman", MODERATE, 3, 5, w0_range_deg=1.0, integration=Integration(T=50.0))
    assert [s["sea"]["seed"] for s in specs] == [5, 6, 7]
    assert specs[0]["sea"]["irregular"] == [2.0, 8.0, 3.3] and specs[0]["current"] == [0.3, 0.0]
    assert specs[0]["plant"]["values"]["c0"] == 0.3 and specs[0]["finish"] == "simulate"
    assert len({run_key(s) for s in specs}) == 3                 # the seed and w0 are content
    assert len({loop_key(s) for s in specs}) == 1                # ... but one design, one batch
    other = specs_for(Plant(case("C2")), "lqi-kalman", SeaState(Current(0.2), None, (2.0, 8.0, 3.3), 1), 1, 5,
                      integration=Integration(T=50.0))
    assert loop_key(other[0]) != loop_key(specs[0])               # the current is the plant's
    assert sea_state(specs[1]).heave().a.tolist() == MODERATE.heave(6).a.tolist()
    # a still-water spec is what it always was: no sea field, no engine field
    old = run_spec("C2", 1, "lq-state", (1, 2, 3, 4))
    assert not {"sea", "current", "method", "rtol", "atol"} & set(old)
    with pytest.raises(ParameterError, match="finish='simulate'"):
        run_spec("C2", 1, "lqi-hgo", sea={"irregular": [2, 8, 3.3], "seed": 1})
    with pytest.raises(ParameterError, match="Tp"):
        run_spec("C2", 1, "lqi-hgo", finish="simulate", sea={"irregular": [2, 40, 3.3], "seed": 1})


def test_different_seeds_give_different_seas_and_results(tmp_path):
    a = MODERATE.heave(1)
    assert not np.array_equal(a.phi, MODERATE.heave(2).phi) and np.array_equal(a.phi, MODERATE.heave(1).phi)
    with Executor(tmp_path / "s.sqlite", progress=False) as ex:
        r1 = montecarlo(ex, "C2", 1, ["lqi-kalman"], sea=MODERATE, runs=2, seed=1, T=40.0)[0]
        r3 = montecarlo(ex, "C2", 1, ["lqi-kalman"], sea=MODERATE, runs=2, seed=3, T=40.0)[0]
    d1, d3 = r1["per_run"]["depth_error_max_m"], r3["per_run"]["depth_error_max_m"]
    assert d1[0] != d1[1] and set(d1).isdisjoint(d3)
    assert r1["per_run"]["seed"] == [1, 2] and r3["per_run"]["seed"] == [3, 4]


def test_a_study_whose_every_run_succeeds_reports_one(tmp_path):
    runs = 6
    with Executor(tmp_path / "a.sqlite", progress=False) as ex:
        e = montecarlo(ex, "C2", 1, ["lqi-kalman"], sea=GENTLE, runs=runs, seed=1, T=60.0)[0]
    assert e["successes"] == runs and e["success_probability"] == 1.0
    assert e["ci95"] == [runs / (runs + Z95 ** 2), 1.0]
    assert e["status_counts"] == {"held at sea": runs} and e["valid_fraction"] == 1.0
    m = e["metrics"]["depth_error_rms_m"]
    assert m["count"] == runs and m["min"] <= m["median"] <= m["p95"] <= m["max"] and m["unit"] == "m"
    assert set(e["metrics"]) >= {"depth_error_rms_m", "depth_error_max_m", "attitude_rms_deg", "attitude_max_deg",
                                 "wing1_rate_rms_deg_s", "wing2_rate_rms_deg_s", "wing1_saturated_fraction",
                                 "wing2_saturated_fraction", "tow_tension_max_N", "tow_tension_min_N",
                                 "vehicle_tension_min_N"}


@pytest.fixture(scope="module")
def serial_study(tmp_path_factory):
    """A small study of both controllers (6 runs each, 30 s, random w0 too), serially."""
    with Executor(tmp_path_factory.mktemp("mc") / "serial.sqlite", progress=False) as ex:
        out = montecarlo(ex, "C2", 1, ["lqi-hgo", "lqi-kalman"], sea=MODERATE, runs=6, seed=11, T=30.0,
                         w0_range_deg=0.5)
        assert ex.computed == 12
    return out


def test_a_repeated_or_extended_study_recomputes_nothing(tmp_path, serial_study):
    store = tmp_path / "r.sqlite"
    with Executor(store, progress=False) as ex:
        first = montecarlo(ex, "C2", 1, ["lqi-hgo", "lqi-kalman"], sea=MODERATE, runs=3, seed=11, T=30.0,
                           w0_range_deg=0.5)
        assert ex.computed == 6
        # the study grown to 6 runs: run k's spec depends on (seed, k) alone, so runs 0-2 are reused
        again = montecarlo(ex, "C2", 1, ["lqi-hgo", "lqi-kalman"], sea=MODERATE, runs=6, seed=11, T=30.0,
                           w0_range_deg=0.5)
        assert ex.computed == 12 and ex.reused == 6
        montecarlo(ex, "C2", 1, ["lqi-hgo", "lqi-kalman"], sea=MODERATE, runs=6, seed=11, T=30.0, w0_range_deg=0.5)
        assert ex.computed == 12 and ex.reused == 18
    assert json.dumps(again, sort_keys=True) == json.dumps(serial_study, sort_keys=True)
    assert first[0]["per_run"]["depth_error_rms_m"] == again[0]["per_run"]["depth_error_rms_m"][:3]


def test_serial_and_dask_are_bit_identical(tmp_path, serial_study):
    pytest.importorskip("dask.distributed")
    with Executor(tmp_path / "d.sqlite", scheduler="local", progress=False) as ex:
        got = montecarlo(ex, "C2", 1, ["lqi-hgo", "lqi-kalman"], sea=MODERATE, runs=6, seed=11, T=30.0,
                         w0_range_deg=0.5)
        assert ex.computed == 12
    assert json.dumps(got, sort_keys=True) == json.dumps(serial_study, sort_keys=True)


def test_a_killed_study_resumes_without_recomputing(tmp_path):
    store = tmp_path / "k.sqlite"
    # runs of 100 s (not the design's 300 s): what is tested is the kill and the resume, which the horizon does not
    # change; 300 runs take ~1 s on 2 cores: poll often enough to catch the study midway
    args = ["--controller", "lqi-kalman", "--sea", "2:8", "--current", "0.3", "--runs", "300", "--seed", "1",
            "--T", "100", "--store", str(store), "--no-progress", "--format", "json"]
    done_before = kill_once_stored(["tuvgen.montecarlo", *args], store, poll=0.05)
    assert 0 < done_before < 300, f"{done_before} of 300 runs stored when the study was killed: the test proves nothing"
    with Executor(store, progress=False) as ex:
        e = montecarlo(ex, "C2", 1, ["lqi-kalman"], sea=MODERATE, runs=300, seed=1, T=100.0)[0]
        assert ex.computed == 300 - done_before and ex.reused == done_before
    assert e["runs"] == 300 and Store(store).count() == 300


def test_study_accuracy_against_a_tight_run():
    """The study's default engine (defaults.MC_*: RODASP, rtol 1e-3, atol 1e-5) against Rodas4 at rtol 1e-7, atol
    1e-9: every metric of a 300 s run at sea within 1 % (measured on 4 runs of n = 1, Hs 1-4 m: controller A's
    wing rate RMS within 7.2e-4, every other metric within 6.6e-5; B within 3.9e-4; BENCHMARKS_STIFF.md), at
    ~28x fewer steps for controller A."""
    from tuvgen import defaults
    from tuvgen.loop.engine import Simulator
    from tuvgen.loop.setup import setup
    from tuvgen.loop.simulate import simulate_batch
    from tuvgen.model.params import case
    from tuvgen.studies.montecarlo import METRICS
    nom = case("C2")
    ls_kw = dict(plant=nom.perturbed(current=MODERATE.current))
    H = [MODERATE.heave(1), MODERATE.heave(2)]
    for ctrl, rate_tol in (("lqi-hgo", 3e-3), ("lqi-kalman", 1e-3)):
        ls = setup(nom, 1, ctrl, **ls_kw)
        got, ref = (simulate_batch(Simulator(1, ctrl, method=m, rtol=r, atol=a), ls, np.zeros((2, 4)), None, heave=H)
                    for m, r, a in ((defaults.MC_METHOD, defaults.MC_RTOL, defaults.MC_ATOL), ("rodas4", 1e-7, 1e-9)))
        for g, r in zip(got, ref):
            assert g.success and r.success and g.T == 300.0
            assert g.steps < r.steps / 8
            for name, key, idx, _, unit in METRICS:
                vg, vr = (float(x.metrics[key] if idx is None else x.metrics[key][idx]) for x in (g, r))
                scale = 1.0 if unit == "-" else abs(vr)  # a saturated fraction (0 here) against 1
                tol = rate_tol if "rate" in name else 1e-3
                assert abs(vg - vr) <= tol * scale, f"{ctrl} {name}: {vg} vs tight {vr}"


def test_cli_json_and_table(tmp_path, capsys):
    from tuvgen.cli.montecarlo import main
    store = str(tmp_path / "c.sqlite")
    args = ["--controller", "lqi-kalman", "--sea", "1:6", "--current", "0.3", "--runs", "3", "--T", "30", "--store",
            store, "--no-progress"]
    assert main([*args, "--format", "json", "--plot", str(tmp_path / "mc.png")]) == 0
    out = json.loads(capsys.readouterr().out)
    assert isinstance(out, list) and len(out) == 1
    e = out[0]
    assert e["controller"] == "lqi-kalman" and e["runs"] == 3 and 0 <= e["ci95"][0] <= e["success_probability"] <= 1
    assert {"median", "p95"} <= set(e["metrics"]["tow_tension_max_N"]) and "per_run" not in e
    assert e["sea"]["sea"] == {"Hs_m": 1.0, "Tp_s": 6.0, "gamma": 3.3} and e["sea"]["current"]["c0"] == 0.3
    assert (tmp_path / "mc.png").stat().st_size > 10_000
    assert main(args) == 0  # the table: every number with its unit, from the store
    text = capsys.readouterr().out
    assert "95 % Wilson interval" in text and " kN" in text and " deg/s" in text and "0 runs computed, 3 reused" in text
    assert math.isfinite(e["metrics"]["depth_error_rms_m"]["median"])


def test_cli_on_a_local_dask_cluster(tmp_path):
    """python -m tuvgen.montecarlo --scheduler local: the cluster's spawned workers re-import the entry-point
    module as __mp_main__ (this failed for every tool before tuvgen.cli.entry knew it)."""
    pytest.importorskip("dask.distributed")
    args = ["--controller", "lqi-kalman", "--sea", "1:6", "--runs", "4", "--T", "20", "--scheduler", "local",
            "--store", str(tmp_path / "l.sqlite"), "--no-progress", "--format", "json"]
    r = subprocess.run([sys.executable, "-m", "tuvgen.montecarlo", *args], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0 and "Traceback" not in r.stderr, r.stderr[-3000:]
    assert json.loads(r.stdout)[0]["runs"] == 4


def test_report_section_at_sea(tmp_path):
    """tuvgen.reproduce's "beyond the dissertation" section: both controllers in the three seas, a figure."""
    from tuvgen.studies.report import SEA_STATES, sea_section
    lines = []
    with Executor(tmp_path / "rep.sqlite", progress=False) as ex:
        res = sea_section(ex, tmp_path, lines, True, ns=(1,), runs=2)
    out = res["montecarlo"]
    assert len(res["robustness"]["rows"]) == 24  # the at-sea matrix is in the report's JSON too
    text = "\n".join(lines)
    assert "## Beyond the dissertation: controllers A and B at sea" in text
    rows = [ln for ln in lines if ln.startswith("| 1 |")]
    assert len(rows) == len(out) == 2 * len(SEA_STATES) and all("Wilson interval" in r for r in rows)
    assert (tmp_path / "sea.png").stat().st_size > 10_000 and "per_run" not in out[0]
    # and the robustness matrix with every cell in the moderate sea: 12 rows of A and B
    assert "### The robustness matrix at sea (moderate sea, 0.3 m/s current)" in text
    cells = [ln for ln in lines if ln.split("|")[1:2] in ([" none "], [" a "], [" b "])]
    assert len(cells) == 12 and all(ln.count("ok") + ln.count("FAIL") == 2 for ln in cells), cells


def test_a_random_current_gives_each_run_its_plant(tmp_path):
    with Executor(tmp_path / "c.sqlite", progress=False) as ex:
        e = montecarlo(ex, "C2", 1, ["lqi-kalman"], sea=MODERATE, runs=3, seed=4, T=20.0, current_range=(0.1, 0.5))[0]
    specs = specs_for("C2", "lqi-kalman", MODERATE, 3, 4, current_range=(0.1, 0.5), integration=Integration(T=20.0))
    c0 = [s["current"][0] for s in specs]
    assert c0 == [draws(4, k, 0.0, (0.1, 0.5))[1] for k in range(3)] and all(0.1 <= c <= 0.5 for c in c0)
    assert [s["plant"]["values"]["c0"] for s in specs] == c0 and len({loop_key(s) for s in specs}) == 3
    assert e["current_range"] == [0.1, 0.5] and e["runs"] == 3 and e["successes"] == 3
