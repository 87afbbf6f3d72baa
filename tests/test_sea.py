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
