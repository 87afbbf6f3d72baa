"""Parameter identification (issue 27) against known truths: records made by tuvgen's own closed-loop engine
(Rodas4, an integrator independent of the fit's RK4 windows) from parameters the test chooses, with seeded
sensor noise; the fit never sees the truth."""
import math
from pathlib import Path

import numpy as np
import pytest

import tuvgen
from tuvgen.identify import Shooting, identify, read_record, write_record
from tuvgen.identify.design_input import dithered_record, multisine
from tuvgen.identify.synth import closed_loop_record, steps_around

C2 = tuvgen.case("C2")
SIGMA = (0.02, math.radians(0.1))  # sensor noise: depth [m], attitude [rad]
FIT = ["CL_m1", "CL_t1"]           # one compiled window serves every fit below but the unidentifiable pair's


@pytest.fixture(scope="module")
def truth():
    """C2 with the main-wing lift slope 15 % higher and the tail's 10 % lower (the fit starts from C2)."""
    return C2.replace(CL_m1=1.15 * C2["CL_m1"], CL_t1=0.9 * C2["CL_t1"])


@pytest.fixture(scope="module")
def record(truth):
    depth = tuvgen.find_equilibrium(C2, 1).depth
    return closed_loop_record(C2, truth, 1, references=steps_around(depth, [1, 4, 7], [0.5, -0.3, 0.4]), T=10.0)


def test_coverage_of_the_95_percent_intervals(truth, record):
    """50 seeded noise realisations of a 10 s record (n = 1, two parameters, start 15 % / 10 % off): each
    parameter's true value lies within its Fisher 95 % interval in at least 45 of the 50 trials (measured
    45 and 47; over 200 trials 191 and 187, i.e. 95.5 % and 93.5 %), and no trial calls a parameter
    unidentifiable."""
    inside, z = {k: 0 for k in FIT}, []
    for seed in range(50):
        res = identify(C2, 1, record.with_noise(SIGMA, seed), FIT, profile=None, start=False)
        assert res.unidentifiable == []
        for k in FIT:
            lo, hi = res.ci95[k]
            inside[k] += lo <= truth[k] <= hi
        z.append([(res.estimates[k] - truth[k]) / res.std[k] for k in FIT])
    z = np.array(z)
    print("coverage", inside, "z mean", z.mean(axis=0), "z std", z.std(axis=0))
    assert all(v >= 45 for v in inside.values()), inside
    # the errors in units of the reported standard deviations: unbiased and of unit spread (the intervals are
    # neither too narrow nor too wide; the std of 50 samples of a unit normal is within 0.8 .. 1.2 at ~99 %)
    assert np.all(np.abs(z.mean(axis=0)) < 0.45) and np.all(np.abs(z.std(axis=0) - 1) < 0.2), z


def test_intervals_shrink_as_one_over_sqrt_length():
    """The same periodic excitation (a 10 s multisine dither repeated) recorded for 10 s and for 40 s: the
    fitted intervals are about half as wide on the 4x longer record (1/sqrt(T); within 20 %); four 10 s records
    fitted together give the 40 s record's intervals, scaled by the windows they fill (within 10 %)."""
    t, d = multisine(40.0, 0.02, (0.1, 1.0), math.radians(5.0))
    _, d10 = multisine(10.0, 0.02, (0.1, 1.0), math.radians(5.0))
    d = np.vstack([d10[:-1]] * 4 + [d10[-1:]])  # one period, four times
    rec, _ = dithered_record(C2, 1, t, d)
    widths, windows = [], []
    for T in (10.0, 40.0):
        r = rec.slice(0.0, T).with_noise(SIGMA, 7)
        res = identify(C2, 1, r, FIT, profile=None, start=False)
        widths.append(np.array([res.ci95[k][1] - res.ci95[k][0] for k in FIT]))
        windows.append(res.windows)
    ratio = widths[0] / widths[1]
    print("width ratio 10 s / 40 s", ratio)
    assert np.all(np.abs(ratio / 2.0 - 1.0) < 0.2), ratio
    # the 40 s cut into four 10 s records fitted together (several records at once): the same information
    parts = [rec.slice(10.0 * i, 10.0 * i + 9.98, f"part {i}").with_noise(SIGMA, 20 + i) for i in range(4)]
    res = identify(C2, 1, parts, FIT, profile=None, start=False)
    joint = np.array([res.ci95[k][1] - res.ci95[k][0] for k in FIT])
    expect = math.sqrt(windows[1] / res.windows)  # each part's tail shorter than a window is not used (36 of 39)
    print("width ratio 4 x 10 s / 40 s", joint / widths[1], "expected", expect)
    assert np.all(np.abs(joint / widths[1] / expect - 1.0) < 0.1)


def test_an_unidentifiable_pair_is_named(truth, record):
    """J_v and a_v33 enter the model only as their sum (the pitch inertia, README model note 4): fitted
    together they are named unidentifiable and given no interval; CL_m1 beside them (the start has the
    truth's CL_t1) keeps a finite one containing the truth's."""
    start = C2.replace(CL_t1=truth["CL_t1"])
    res = identify(start, 1, record.with_noise(SIGMA, 3), ["J_v", "a_v33", "CL_m1"], profile=None, start=False)
    assert sorted(res.unidentifiable) == ["J_v", "a_v33"]
    assert res.ci95["J_v"] is None and res.ci95["a_v33"] is None
    lo, hi = res.ci95["CL_m1"]
    assert lo <= 1.15 * C2["CL_m1"] <= hi


def test_model_mismatch_validation():
    """Records of the n = 5 cable (a richer model) under controller B with reference steps and noise, fitted
    with the n = 1 model from a guess 20 % off on every hydrodynamic coefficient: on a held-out record (other
    steps, other noise) the fitted model's depth and attitude RMS errors are below the starting model's."""
    start = C2.perturbed(hydro_scale=0.8)
    depth = tuvgen.find_equilibrium(C2, 1).depth
    fit_rec = closed_loop_record(C2, C2, 5, references=steps_around(depth, [1, 5, 9], [0.5, -0.4, 0.3]), T=12.0,
                                 name="n5 fit").with_noise(SIGMA, 11)
    held = closed_loop_record(C2, C2, 5, references=steps_around(depth, [2, 6], [-0.5, 0.4]), T=10.0,
                              name="n5 held out").with_noise(SIGMA, 12)
    res = identify(start, 1, fit_rec, FIT, validate=[held], profile=None, start=False)
    v = res.validation[0]
    print("validation", v.to_dict())
    assert v.fitted_rms[0] < v.start_rms[0] and v.fitted_rms[1] < v.start_rms[1]


DATA = Path(__file__).parent / "data"


def test_model_mismatch_n20_crossflow_at_sea():
    """Issue 27's model-mismatch test: records of the n = 20 cable with the cross-flow drag law and distributed
    forces, at sea (a 0.3 m tow-point swell of period 8 s for the fit, 7 s for the held-out record), under
    controller B with reference steps, with sensor noise 0.02 m / 0.1 deg (tests/data/make_identify_n20.py made
    them: minutes of derivation at n = 20, too long for CI), fitted with the n = 1 dissertation model from C2 with
    every hydrodynamic coefficient 20 % low. On the held-out record (other swell, other steps, other noise) the
    fitted model's depth and attitude RMS errors are below the starting model's, with a margin (measured: depth
    0.0417 -> 0.0195 m, attitude 1.92 -> 0.19 deg; the sensor noise is 0.02 m, 0.1 deg)."""
    from tuvgen.sea import regular_heave
    for name, period in (("identify_n20_fit.csv", 8.0), ("identify_n20_held.csv", 7.0)):
        rec = read_record(DATA / name)  # the files are what their '#' header and the script say
        assert "n = 20, cable crossflow,distributed" in (DATA / name).read_text().split("\nt_s,")[0]
        assert rec.t[0] == pytest.approx(2 * period) and rec.h == pytest.approx(0.02)
        assert np.allclose(rec.z0, regular_heave(0.3, period).with_build_up(2 * period).z0(rec.t), atol=2e-6)
    start = C2.perturbed(hydro_scale=0.8)
    res = identify(start, 1, DATA / "identify_n20_fit.csv", FIT, validate=[DATA / "identify_n20_held.csv"],
                   profile=None, start=False)
    v = res.validation[0]
    print("n = 20 validation", v.to_dict(), "estimates", res.estimates)
    assert res.converged and res.at_bound == []
    assert v.fitted_rms[0] < 0.7 * v.start_rms[0], v.to_dict()
    assert v.fitted_rms[1] < 0.7 * v.start_rms[1], v.to_dict()


def test_tool_writes_a_parameter_file_other_tools_accept(tmp_path, record, capsys):
    """python -m tuvgen.identify on a record CSV (in process): JSON with estimates, ci95, correlation,
    unidentifiable, residual_rms and the profile check, which agrees with the Fisher interval (a near-linear
    problem); its --out file is a parameter file linearize accepts."""
    import json

    from tuvgen.cli.identify import main
    from tuvgen.cli.linearize import main as linearize
    noisy = record.with_noise(SIGMA, 1)
    csv_path = tmp_path / "tow.csv"
    write_record(noisy, csv_path)
    assert np.allclose(read_record(csv_path).y, noisy.y, atol=1e-6)
    out = tmp_path / "fitted.toml"
    capsys.readouterr()
    assert main(["--record", str(csv_path), "--fit", ",".join(FIT), "--out", str(out), "--profile", "CL_m1",
                 "--format", "json"]) == 0
    d = json.loads(capsys.readouterr().out)
    for key in ("estimates", "ci95", "correlation", "unidentifiable", "residual_rms"):
        assert key in d
    lo, hi = d["profile"]["CL_m1"]["ci95"]
    flo, fhi = d["ci95"]["CL_m1"]
    assert abs((hi - lo) / (fhi - flo) - 1) < 0.1
    assert all(abs(v / 3.841 - 1) < 0.1 for v in d["profile"]["CL_m1"]["delta_chi2_at_fisher"])
    fitted = tuvgen.load_params_file(out)
    assert fitted["CL_m1"] == pytest.approx(d["estimates"]["CL_m1"])
    assert linearize(["--params", str(out), "--format", "json"]) == 0


def test_api_name_is_the_callable_package():
    """tuvgen.identify is one object however it is reached (attribute first or a submodule imported), callable
    as the fit and carrying the tool's main, as tuvgen.simulate does."""
    import tuvgen.identify.fit
    assert callable(tuvgen.identify) and callable(tuvgen.identify.main)
    assert tuvgen.identify.identify.__module__ == "tuvgen.identify.estimate"


def test_the_tow_point_tension_as_a_third_channel(truth, record):
    """The record's link tension at the tow point (tension1_N, 20 N noise) fitted beside depth and attitude:
    the intervals narrow (the tension sees the wings' lift directly) and the truth stays within 3 of the
    narrower standard deviations (one trial: a 99.7 % event; the 95 % interval is a 95 % event, the coverage
    test's business); the noise estimated for the tension channel is the noise put in."""
    sigma = (*SIGMA, 20.0)
    noisy = record.with_noise(sigma, 4)
    two = identify(C2, 1, noisy, FIT, profile=None, start=False)
    three = identify(C2, 1, noisy, FIT, profile=None, start=False, shooting=Shooting(tension=True))
    for k in FIT:
        w2, w3 = (r.ci95[k][1] - r.ci95[k][0] for r in (two, three))
        assert w3 < 0.8 * w2, (k, w2, w3)
        assert abs(three.estimates[k] - truth[k]) < 3 * three.std[k], (k, three.estimates[k], truth[k])
    assert three.sigma[2] == pytest.approx(20.0, rel=0.15)
