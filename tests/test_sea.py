"""Sea-condition signals (issue: real sea conditions): the JONSWAP realisation has the requested Hs within
sampling error and its peak at Tp, is reproducible from its seed, the RAO shapes it, and current profiles
and conditions files are validated."""
from __future__ import annotations

import math

import numpy as np
import pytest

from tuvgen.errors import ParameterError
from tuvgen.sea import fit_current, jonswap, load_conditions_file, realise_sea, regular_heave


def test_jonswap_has_the_significant_height_and_its_peak_at_tp():
    Hs, Tp = 2.0, 8.0
    w = np.linspace(0.05, 6.0, 200001)
    S = jonswap(w, Hs, Tp)
    assert 4 * math.sqrt(np.trapezoid(S, w)) == pytest.approx(Hs, rel=2e-3)  # m0 = Hs^2 / 16
    assert 2 * math.pi / w[np.argmax(S)] == pytest.approx(Tp, rel=1e-3)


def test_a_realised_sea_has_hs_within_sampling_error_and_repeats_from_its_seed():
    Hs, Tp = 2.0, 8.0
    sea = realise_sea(Hs, Tp, seed=3)
    assert sea.significant_height == pytest.approx(Hs, rel=0.05)  # the harmonics carry m0 up to the tails
    t = np.arange(0, 3600, 0.25)
    z = sea.z0(t)
    # the record's own Hs (4 std) is within sampling error of the spectrum's (an hour: a few percent)
    assert 4 * np.std(z) == pytest.approx(Hs, rel=0.08)
    # its periodogram peaks near Tp
    f = np.fft.rfftfreq(t.size, 0.25)
    P = np.abs(np.fft.rfft(z)) ** 2
    k = np.argmax(np.convolve(P, np.ones(41) / 41, mode="same")[1:]) + 1
    assert 1 / f[k] == pytest.approx(Tp, rel=0.15)
    again = realise_sea(Hs, Tp, seed=3)
    assert np.array_equal(again.z0(t), z) and not np.array_equal(realise_sea(Hs, Tp, seed=4).z0(t), z)
    # the derivatives are those of z0 (central differences)
    h = 1e-4
    assert sea.z0dot(100.0) == pytest.approx((sea.z0(100 + h) - sea.z0(100 - h)) / (2 * h), rel=1e-6)
    assert sea.z0ddot(100.0) == pytest.approx((sea.z0dot(100 + h) - sea.z0dot(100 - h)) / (2 * h), rel=1e-6)


def test_rao_scales_the_heave_and_regular_heave_is_a_cosine():
    full = realise_sea(2.0, 8.0, seed=1)
    half = realise_sea(2.0, 8.0, seed=1, rao=([0.01, 10.0], [0.5, 0.5], [0.0, 0.0]))
    assert half.significant_height == pytest.approx(0.5 * full.significant_height, rel=1e-12)
    reg = regular_heave(1.0, 8.0)
    assert reg.z0(0.0) == pytest.approx(1.0) and reg.z0(4.0) == pytest.approx(-1.0)
    assert regular_heave(0.0, 8.0).z0(np.arange(10.0)).tolist() == [0.0] * 10


def test_current_profiles_are_fitted_and_checked_against_the_tow():
    c, rms = fit_current([0, 20, 50, 100], [0.5, 0.46, 0.4, 0.3])
    assert (c.c0, c.c1) == pytest.approx((0.5, -0.002)) and rms < 1e-12
    with pytest.raises(ParameterError, match="towing speed"):
        c.check_against_tow(0.45, [0.0, 50.0])
    c.check_against_tow(4.0, [0.0, 50.0])


@pytest.mark.parametrize("Hs, Tp, match", [(0.0, 8.0, "Hs must be > 0"), (-1.0, 8.0, "Hs"), (2.0, 1.0, "2-30 s"),
                                           (2.0, 31.0, "2-30 s"), (float("nan"), 8.0, "Hs")])
def test_bad_seas_are_one_line_errors(Hs, Tp, match):
    with pytest.raises(ParameterError, match=match):
        realise_sea(Hs, Tp)


def test_conditions_file(tmp_path):
    f = tmp_path / "c.toml"
    f.write_text('[current]\nc0 = { value = 0.3, unit = "m/s" }\n[sea]\nHs = { value = 2.0, unit = "m" }\n'
                 'Tp = { value = 8.0, unit = "s" }\nseed = 1\n')
    c = load_conditions_file(f)
    assert c.current.c0 == 0.3 and c.heave.significant_height == pytest.approx(2.0, rel=0.05)
    for text, match in (('[wind]\nx = 1\n', "unknown section"), ('[current]\nc0 = 0.3\n', "must be"),
                        ('[current]\nc0 = { value = 0.3, unit = "knots" }\n', "expected 'm/s'"),
                        ('[sea]\nHs = { value = 2.0, unit = "m" }\n', "needs Tp"),
                        ('[current]\nspeed = { value = 1, unit = "m/s" }\n', "unknown key")):
        f.write_text(text)
        with pytest.raises(ParameterError, match=match):
            load_conditions_file(f)


# ---- the conditions file's tables (issue 15 item 2): a measured current profile, the ship's RAO, a heave record

def test_a_conditions_file_fits_a_current_profile_and_shapes_the_sea_by_the_ships_rao(tmp_path):
    from tuvgen.sea import load_sea_state
    f = tmp_path / "c.toml"
    z = [0.0, 20.0, 50.0, 100.0]
    f.write_text('[current]\ndepths = { value = [0, 20, 50, 100], unit = "m" }\n'
                 f'speeds = {{ value = {[0.4 - 0.002 * d for d in z]}, unit = "m/s" }}\n'
                 '[sea]\nHs = { value = 2.0, unit = "m" }\nTp = { value = 8.0, unit = "s" }\nseed = 4\n'
                 '[ship]\nomega = { value = [0.1, 5.0], unit = "rad/s" }\nrao = { value = [0.5, 0.5], unit = "-" }\n'
                 'phase = { value = [90, 90], unit = "deg" }\n')
    st = load_sea_state(f)
    assert st.current.c0 == pytest.approx(0.4, abs=1e-12) and st.current.c1 == pytest.approx(-0.002, abs=1e-14)
    assert "RMS residual" in st.source
    surface = realise_sea(2.0, 8.0, seed=4)
    ship = st.heave()
    # |RAO| 0.5 halves every harmonic; a 90 deg phase shifts each by a quarter of its own period
    assert np.allclose(ship.a, 0.5 * surface.a) and np.allclose(ship.phi, surface.phi + math.pi / 2)
    assert ship.significant_height == pytest.approx(0.5 * surface.significant_height, rel=1e-12)
    # the spec carries the table's values (content): another RAO is another run
    from tuvgen.studies.spec import run_key, run_spec, sea_state
    spec = run_spec("C2", 1, "lqi-kalman", finish="simulate", sea=st.spec_sea())
    assert np.allclose(sea_state(spec).heave().a, ship.a)
    other = run_spec("C2", 1, "lqi-kalman", finish="simulate",
                     sea={**st.spec_sea(), "rao": [[0.1, 5.0], [0.6, 0.6], [0.0, 0.0]]})
    assert run_key(other) != run_key(spec)


@pytest.mark.parametrize("text, match", [
    ('[current]\nc0 = { value = 0.3, unit = "m/s" }\ndepths = { value = [0, 10], unit = "m" }\n'
     'speeds = { value = [0.3, 0.2], unit = "m/s" }\n', "not both"),
    ('[current]\ndepths = { value = [0, 10], unit = "m" }\n', "both depths"),
    ('[current]\ndepths = { value = 10, unit = "m" }\nspeeds = { value = [0.3], unit = "m/s" }\n', "list of finite"),
    ('[heave]\namplitude = { value = 1, unit = "m" }\nperiod = { value = 8, unit = "s" }\n'
     '[ship]\nomega = { value = [0.1, 5], unit = "rad/s" }\nrao = { value = [1, 1], unit = "-" }\n'
     'phase = { value = [0, 0], unit = "deg" }\n', "needs \\[sea\\]"),
    ('[sea]\nHs = { value = 2, unit = "m" }\nTp = { value = 8, unit = "s" }\n'
     '[ship]\nomega = { value = [0.1, 5], unit = "rad/s" }\nrao = { value = [1, 1], unit = "-" }\n', "missing phase"),
    ('[sea]\nHs = { value = 2, unit = "m" }\nTp = { value = 8, unit = "s" }\n'
     '[ship]\nomega = { value = [5, 0.1], unit = "rad/s" }\nrao = { value = [1, 1], unit = "-" }\n'
     'phase = { value = [0, 0], unit = "rad" }\n', "expected 'deg'"),
    ('[heave]\nfile = "missing.csv"\n', "no such file"),
])
def test_conditions_tables_refuse_bad_input_in_one_line(tmp_path, text, match):
    from tuvgen.sea import load_sea_state
    f = tmp_path / "c.toml"
    f.write_text(text)
    with pytest.raises(ParameterError, match=match):
        load_sea_state(f)


def _record_file(path, t, z, header="t_s,z0_m"):
    path.write_text("# a test record\n" + header + "\n" + "".join(f"{float(a)!r},{float(b)!r}\n" for a, b in zip(t, z)))
    return path


def test_a_heave_record_reproduces_the_heave_it_samples(tmp_path):
    """A regular swell sampled at 4 Hz and read back as a record: z0 and its derivatives within what a quintic
    spline on that grid gives (value 1e-6 m, velocity 1e-5 m/s, acceleration 2e-4 m/s^2), and a conditions
    file naming it."""
    from tuvgen.sea import load_sea_state
    from tuvgen.sea.waves import read_heave_record
    h = regular_heave(1.2, 8.0)
    t = np.arange(0.0, 400.0, 0.25)
    rec = read_heave_record(_record_file(tmp_path / "h.csv", t + 1000.0, h.z0(t)))  # times from the record's start
    tt = np.linspace(2.0, 390.0, 1001)
    assert np.max(np.abs(rec.z0(tt) - h.z0(tt))) < 1e-6
    assert np.max(np.abs(rec.z0dot(tt) - h.z0dot(tt))) < 1e-5
    assert np.max(np.abs(rec.z0ddot(tt) - h.z0ddot(tt))) < 2e-4
    assert rec.mean_period == pytest.approx(8.0, rel=1e-3) and rec.duration == pytest.approx(399.75)
    (tmp_path / "c.toml").write_text('[heave]\nfile = "h.csv"\n')
    st = load_sea_state(tmp_path / "c.toml")
    assert st.moving and st.period == pytest.approx(8.0, rel=1e-3) and st.heave().build_up == pytest.approx(16.0, rel=1e-3)
    with pytest.raises(ParameterError, match="shorter than the run's T = 500 s"):
        st.heave().nodes(500.0)


@pytest.mark.parametrize("t, z, header, match", [
    ([0, 1, 1, 2, 3, 4, 5], [0] * 7, "t_s,z0_m", "must increase"),
    ([0, 1, 2, 3, 4, 5], [0] * 6, "time,heave", "t_s and z0_m"),
    ([0, 1, 2], [0] * 3, "t_s,z0_m", "at least 6"),
])
def test_bad_heave_records(tmp_path, t, z, header, match):
    from tuvgen.sea.waves import read_heave_record
    with pytest.raises(ParameterError, match=match):
        read_heave_record(_record_file(tmp_path / "h.csv", t, z, header))


def test_the_example_conditions_file(tmp_path):
    """examples/sea_conditions.toml (the README's) loads: a fitted sheared current, the sea through the RAO."""
    from pathlib import Path

    from tuvgen.sea import load_sea_state
    st = load_sea_state(Path(__file__).resolve().parent.parent / "examples" / "sea_conditions.toml")
    assert 0.3 < st.current.c0 < 0.34 and -0.003 < st.current.c1 < -0.0015
    assert st.irregular == (2.0, 8.0, 3.3) and st.seed == 1 and len(st.rao[0]) == 8
    hv, surface = st.heave(), realise_sea(2.0, 8.0, seed=1)
    assert 0.5 * surface.significant_height < hv.significant_height < surface.significant_height
