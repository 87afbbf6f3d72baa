"""A user's own vehicle end to end: parameter files are honoured by every tool, results are keyed by the
parameter values (never by a path or label), and case-specific defaults do not leak onto another vehicle."""
from __future__ import annotations

import json
import subprocess
import sys

import pytest

from tuvgen.model import params
from tuvgen.model.equilibrium import design_depth
from tuvgen.studies.executor import Executor
from tuvgen.studies.spec import code_signature, run_key, run_spec


def _write(path, **changes):
    text = params.params_file_text(params.case("C2"))
    for k, v in changes.items():
        line = next(ln for ln in text.splitlines() if ln.startswith(f"{k} = "))
        unit = line.split('unit = "')[1].split('"')[0]
        text = text.replace(line, f'{k} = {{ value = {v!r}, unit = "{unit}" }}')
    path.write_text(text)
    return path


def test_params_file_has_descriptions_units_and_reads_back(tmp_path):
    text = params.params_file_text(params.case("C2"))
    assert "# vehicle mass [kg]" in text and "# cable length (set by the case) [m]" in text
    p = params.load_params_file(_write(tmp_path / "mine.toml"))
    assert p.vector().tolist() == params.case("C2").vector().tolist()
    assert p.label == "mine.toml" and p.case is None
    assert p.digest() == params.case("C2").digest()  # same values, same identity


def test_editing_the_file_changes_the_next_result(tmp_path):
    """The issue's measurement: a store keyed by the file's path reused the old result (41.85 deg peak)
    after the file was edited (46.83 deg correct). Keyed by values, the edit is a new question."""
    f = _write(tmp_path / "v.toml")
    w0 = (-2.5, 2.5, 2.5, 2.5)
    with Executor(tmp_path / "s.sqlite", progress=False) as ex:
        before = ex.run([run_spec(params.load_params_file(f), 1, "lq-state", w0, T=60.0)])[0]
        _write(f, m_v=400.0)
        after = ex.run([run_spec(params.load_params_file(f), 1, "lq-state", w0, T=60.0)])[0]
        assert ex.computed == 2 and ex.reused == 0
    assert before["peak_attitude_deg"] != pytest.approx(after["peak_attitude_deg"], abs=1e-3)
    # and the same values under another name are the same question (no recomputation)
    g = _write(tmp_path / "renamed.toml", m_v=400.0)
    assert run_key(run_spec(params.load_params_file(g), 1, "lq-state", w0, T=60.0)) == \
        run_key(run_spec(params.load_params_file(f), 1, "lq-state", w0, T=60.0))


def test_idmax_honours_the_params_file_and_labels_by_its_name(tmp_path):
    heavy = _write(tmp_path / "heavy.toml", m_v=400.0)
    store = str(tmp_path / "i.sqlite")
    cmd = [sys.executable, "-m", "tuvgen.idmax", "--controller", "lq-state", "--step", "1", "--format", "json",
           "--no-progress", "--store", store]
    c2 = json.loads(subprocess.run(cmd, capture_output=True, text=True, check=True).stdout)[0]
    mine = json.loads(subprocess.run(cmd + ["--params", str(heavy)], capture_output=True, text=True,
                                     check=True).stdout)[0]
    assert c2["params"] == "C2" and mine["params"] == "heavy.toml" and mine["case"] is None
    assert mine["params_digest"] != c2["params_digest"]
    # the 400 kg vehicle is a different plant: its equilibrium (and so its depth range) differs
    assert mine["depth_range"] != c2["depth_range"] or mine["id_max_deg"] != c2["id_max_deg"]


def test_tracking_depths_follow_the_vehicle_design_depth(tmp_path):
    from tuvgen.studies.track import gain_switching
    c3 = params.case("C3")
    with Executor(tmp_path / "t.sqlite", progress=False) as ex:
        r = gain_switching(ex, c3, controllers=("lq-state",), dds=(5,))
    assert r["cep_depth"] == pytest.approx(100.205) == pytest.approx(design_depth(c3))
    keys = [k for k in r["controllers"]["lq-state"] if k.startswith("pattern3")]
    assert keys == ["pattern3 100.205->135.205->55.205"]


def test_roa_of_a_user_file_gets_no_printed_c2_d1(tmp_path):
    from tuvgen.studies.roa import case_defaults
    mine = params.load_params_file(_write(tmp_path / "v2.toml"))
    assert case_defaults(mine) == (None, None)
    d1, nb = case_defaults(params.case("C2"))
    assert d1 == [28.3, 7.6, 0.4, 28.3] and nb == [49.7, 50.0, 50.2, 50.4, 50.7]
    r = subprocess.run([sys.executable, "-m", "tuvgen.roa", "--case", "C1", "--params", str(tmp_path / "v2.toml"),
                        "--no-optimise", "--format", "json"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)[0]
    assert out["params"] == "v2.toml" and out["D1_source"] == "dense search" and "neighbours" not in out


def test_code_signature_follows_the_generated_code_in_use(tmp_path, monkeypatch):
    import shutil

    from tuvgen.model.loader import generated_dir
    base = code_signature()
    gen = tmp_path / "gen"
    shutil.copytree(generated_dir(), gen)
    man = gen / "n1" / "manifest.json"
    m = json.loads(man.read_text())
    m["model_hash"] = "0" * 64
    man.write_text(json.dumps(m))
    monkeypatch.setenv("TUVGEN_GENERATED", str(gen))
    assert code_signature() != base
