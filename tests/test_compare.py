"""python -m tuvgen.compare: every controller through the same tests (issue 23), in its quick subset.

Checked against published values: controller B's id_max (Table 7.1, tuvgen/data/published.json), its
smallest stable rate (16.8 Hz, README / tuvgen.hardware), ramps and robustness reaching the quick subset's
ceilings (chapter 7.2-7.3 give more); its entry has the issue's keys (bad input: tests/data/bad_inputs.toml)."""
from __future__ import annotations

import pytest

from tuvgen.studies.compare import KEYS, compare_one, table
from tuvgen.studies.executor import Executor


def test_compare_quick_controller_b(tmp_path):
    with Executor(tmp_path / "store.sqlite", progress=False) as ex:
        e = compare_one(ex, "C2", 1, "lqi-kalman", quick=True, runs=1)
    assert set(KEYS) <= set(e)
    assert e["id_max_deg"] == [0.5, 0.5]                 # Table 7.1: B's id_max (0.5, 0.5), on the quick 0.5 deg grid
    assert e["ramp_ascending_dd_max"] == 10 and e["ramp_descending_dd_max"] == 4   # published 45 m and 6 m
    assert e["robustness_failures"] == 0                 # both quick cells on n = 1 (chapter 7.2: B fails only n = 3, 5)
    assert e["mc_success_probability"] == 1.0 and 0 < e["mc_depth_rms_m"] < 0.5
    assert e["min_stable_rate_hz"] == pytest.approx(16.8, abs=0.1)   # README: controller B 16.8 Hz
    assert e["step_time_s"] is None or 0 < e["step_time_s"] < 1e-3
    assert len(table([e])) == 3



def test_which_controller_where_names_the_best_and_what_each_loses_against_a():
    """The section is derived from the entries alone: on the comparison's measured figures (docs/guide/
    controllers.md: A, fl-hgo), fl-hgo is best on the descending reach and the rate, A on the rest."""
    from tuvgen.studies.compare import which_where
    base = {"ramp_ascending_dd_max": 45, "robustness_failures": 0, "mc_success_probability": 1.0}
    a = {**base, "controller": "lqi-hgo", "id_max_deg": [0.7, 0.8], "ramp_descending_dd_max": 28,
         "mc_depth_rms_m": 0.0073, "min_stable_rate_hz": 29.4}
    fl = {**base, "controller": "fl-hgo", "id_max_deg": [0.2, 0.2], "ramp_ascending_dd_max": 0,
          "ramp_descending_dd_max": 38, "robustness_failures": 8, "mc_depth_rms_m": 0.043, "min_stable_rate_hz": 11.2}
    gs = {**a, "controller": "gs-hgo", "mc_depth_rms_m": 0.0073 + 1e-9}   # A's to 1e-9 m: a tie, not a loss
    lines = which_where([a, fl, gs])
    assert "- gs-hgo: wins on nothing; loses on nothing" in lines
    assert "- at-sea depth RMS [m]: best 0.0073 (lqi-hgo, gs-hgo)" in lines
    assert "- descending ramp reach [m]: best 38 (fl-hgo)" in lines
    assert "- Monte-Carlo success [-]: best 1 (lqi-hgo, fl-hgo, gs-hgo)" in lines   # a tie names them all
    row = next(s for s in lines if s.startswith("- fl-hgo:"))
    wins, loses = row.split("; loses on ")
    assert "descending ramp reach 38 vs 28" in wins and "smallest stable rate 11.2 vs 29.4" in wins
    assert "id_max 0.2 vs 0.7" in loses and "robustness failures 8 vs 0" in loses and "ascending" in loses
