"""Waves and the ship's heave at the tow point.

An irregular sea is a JONSWAP spectrum S(w) (significant height Hs [m], peak period Tp [s], peak
enhancement gamma) realised as a sum of harmonics with random phases (reproducible from the seed), one
frequency drawn at random in each of N equal bins so that the record does not repeat. The tow point's
heave is the sea surface passed through the ship's heave RAO (default: the tow point follows the
surface, |RAO| = 1, phase 0; or a table of |RAO|(w) and phase(w), interpolated). z0 is positive down,
like Z0: a crest lifts the tow point (z0 = -eta).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from tuvgen.errors import ParameterError

G = 9.80665  # [m/s^2] for the dispersion-free spectrum shape (the model's g is a parameter)
MAX_HS = 30.0  # [m] a significant wave height beyond any measured sea
MIN_SIGNAL_DT = 1e-4  # [s] the finest node spacing of a moving environment (a 1 ms swell; a 10 kHz record)
MAX_SIGNAL_NODES = 20_000_000  # nodes of a run's moving environment (3 doubles each: 480 MB)


def signal_nodes(T: float, dt: float) -> int:
    """The number of nodes of a signal on [0, T] every dt [s], refused (ParameterError with the estimate and the
    bound) beyond MAX_SIGNAL_NODES, before anything is allocated."""
    K = math.ceil(T / dt) + 2 if dt > 0 and math.isfinite(T / dt) else math.inf
    if K > MAX_SIGNAL_NODES:
        raise ParameterError(f"the tow-point heave or gusts need {K:.3g} nodes ({3 * 8 * K / 2 ** 30:.3g} GiB) over "
                             f"T = {T:g} s at a spacing of {dt:.3g} s: at most {MAX_SIGNAL_NODES:.3g}; give a longer "
                             f"period or a shorter --T")
    return int(K)


def jonswap(w, Hs: float, Tp: float, gamma: float = 3.3) -> np.ndarray:
    """S(w) [m^2 s/rad] of the JONSWAP spectrum at angular frequencies w [rad/s], scaled so that its
    zeroth moment is Hs^2 / 16 (the definition of the significant height)."""
    _check_sea(Hs, Tp, gamma)
    w = np.asarray(w, float)
    return (Hs ** 2 / 16) / _shape_m0(float(Tp), float(gamma)) * np.where(w > 0, _shape(w, Tp, gamma), 0.0)


def _shape(x, Tp: float, gamma: float):
    """The JONSWAP shape (unscaled) at x [rad/s]."""
    wp = 2 * math.pi / Tp
    x = np.maximum(x, 1e-12)
    sigma = np.where(x <= wp, 0.07, 0.09)
    r = np.exp(-((x - wp) ** 2) / (2 * sigma ** 2 * wp ** 2))
    return G ** 2 * x ** -5.0 * np.exp(-1.25 * (wp / x) ** 4) * gamma ** r


@lru_cache(maxsize=64)
def _shape_m0(Tp: float, gamma: float) -> float:
    """The zeroth moment of the shape (20000-point trapezoid, ~0.6 ms): kept per (Tp, gamma), since a
    Monte-Carlo study realises the same spectrum for every run."""
    wp = 2 * math.pi / Tp
    ww = np.linspace(0.2 * wp, 8 * wp, 20000)
    return float(np.trapezoid(_shape(ww, Tp, gamma), ww))


def _check_sea(Hs, Tp, gamma):
    if not (math.isfinite(Hs) and 0 < Hs <= MAX_HS):
        raise ParameterError(f"irregular: the significant height Hs must be > 0 m and at most {MAX_HS:g} m (the "
                             f"highest seas measured are below 20 m), got {Hs!r}", field="irregular")
    if not (math.isfinite(Tp) and 2 <= Tp <= 30):
        raise ParameterError(f"irregular: the peak period Tp must be within 2-30 s, got {Tp!r}", field="irregular")
    if not (math.isfinite(gamma) and 1 <= gamma <= 10):
        raise ParameterError(f"irregular: the peak enhancement gamma must be within 1-10, got {gamma!r}", field="irregular")


def ramped(r, z):
    """(r z, (r z)', (r z)'') from the ramp (r, r', r'') and the raw signal (z, z', z'') (Leibniz's rule)."""
    (r0, r1, r2), (z0, z1, z2) = r, z
    return r0 * z0, r1 * z0 + r0 * z1, r2 * z0 + 2 * r1 * z1 + r0 * z2


class RampedSignal:
    """z(t) = r(t) s(t) with its two derivatives: a raw signal s (a subclass's _raw(t, d), the d-th derivative)
    grown from rest by the build-up ramp r over self.build_up [s] (build_up_ramp)."""

    build_up: float = 0.0

    def _raw(self, t, d):
        raise NotImplementedError

    def ramp(self, t):
        """(r, r', r'') of the build-up at t: the quintic smoothstep from 0 to 1 on [0, build_up]."""
        return build_up_ramp(t, self.build_up)

    def z0(self, t):
        """The signal at t [s] (raw times the build-up ramp)."""
        return self.ramp(t)[0] * self._raw(t, 0)

    def z0dot(self, t):
        return ramped(self.ramp(t), [self._raw(t, d) for d in range(2)] + [0.0])[1]

    def z0ddot(self, t):
        return ramped(self.ramp(t), [self._raw(t, d) for d in range(3)])[2]

    def derivatives(self, t):
        """(z0, z0dot, z0ddot) at t [s]: the three methods' values (the same products and sums), the raw signal
        and the ramp evaluated once (a reference integrator asks for all three at every evaluation)."""
        return ramped(self.ramp(t), [self._raw(t, d) for d in range(3)])


class HarmonicSignal(RampedSignal):
    """A sum of harmonics sum_i a_i cos(w_i t + phi_i) (arrays a, w, phi of the subclass) grown from rest by
    its build-up, as the adaptive engine's signal: its nodes come from C by rotation (node_dt, nodes)."""

    node_dt_max = 0.2  # [s] the largest node spacing (a subclass of slow signals allows more)

    def _raw(self, t, d):
        t = np.asarray(t, float)[..., None]
        th = self.w * t + self.phi
        return np.sum(self.a * self.w ** d * [np.cos, lambda x: -np.sin(x), lambda x: -np.cos(x)][d](th), axis=-1)

    @property
    def is_still(self) -> bool:
        """No motion at all (every amplitude 0): the run is the steady environment's, exactly."""
        return not np.any(self.a)

    def node_dt(self) -> float:
        """The node spacing [s] this signal needs (tuvgen.loop.adaptive.node_spacing)."""
        from tuvgen.loop.adaptive import node_spacing
        return node_spacing(self, self.node_dt_max)

    def nodes(self, T: float, dt: float | None = None):
        """(t0 [s], dt [s], nodes (K, 3)) of the signal and its two derivatives on [0, T] for the engine's
        signal (computed in C by rotation; dt default node_dt())."""
        from tuvgen.loop.adaptive import ramped_nodes
        return ramped_nodes(self, T, self.node_dt() if dt is None else dt)


@dataclass(frozen=True)
class Heave(HarmonicSignal):
    """z0(t) = sum_i a_i cos(w_i t + phi_i) [m] (positive down) and its derivatives, at any t [s]; surge: the
    ship's surge at the tow point x_s(t) [m] (forward, along the tow: the towing speed is v0 + dx_s/dt) of the
    same realisation (a Heave of the same frequencies, through the surge RAO), or None (no surge)."""

    a: np.ndarray    # amplitudes [m]
    w: np.ndarray    # angular frequencies [rad/s]
    phi: np.ndarray  # phases [rad]
    build_up: float = 0.0  # [s]: the motion grows from rest over this time (a C2 ramp r(t)), 0: none
    surge: "Heave | None" = None
    # the surface elevation at the tow point before the ship's RAO, (a [m], phi [rad]) at the frequencies w
    # (eta = sum a cos(w t + phi)), and the water's motion asked for (depth [m] | inf, heading) or None: the
    # wave kinematics (tuvgen.sea.kinematics), one realisation with the heave
    surface: tuple | None = None
    kinematics: tuple | None = None

    def with_build_up(self, seconds: float) -> "Heave":
        _check_build_up(seconds)
        return Heave(self.a, self.w, self.phi, float(seconds),
                     None if self.surge is None else self.surge.with_build_up(seconds), self.surface, self.kinematics)

    def with_kinematics(self, depth: float = math.inf, heading: str = "head") -> "Heave":
        """The same heave with the water's own motion asked for: its wave kinematics in water of `depth` [m]
        (inf: deep water) for waves of `heading` (tuvgen.sea.kinematics.HEADINGS)."""
        from tuvgen.sea.kinematics import WaveField
        WaveField(np.zeros(1), np.ones(1), np.zeros(1), float(depth), heading)  # validates
        return Heave(self.a, self.w, self.phi, self.build_up, self.surge, self.surface, (float(depth), heading))

    def describe(self) -> dict:
        """The realisation in a few numbers (what a result's JSON echoes)."""
        i = int(np.argmax(np.abs(self.a)))
        out = {"harmonics": int(self.a.size), "significant_height_m": self.significant_height,
               "peak_period_s": float(2 * math.pi / self.w[i]), "max_amplitude_m": float(np.max(np.abs(self.a))),
               "build_up_s": self.build_up}
        if self.kinematics is not None:  # the water's own motion (tuvgen.sea.kinematics)
            out["wave_kinematics"] = {"water_depth_m": None if math.isinf(self.kinematics[0]) else self.kinematics[0],
                                      "heading": self.kinematics[1]}
        if self.surge is not None:  # the towing speed's fluctuation: RMS of dx_s/dt
            out["surge_speed_rms_m_s"] = float(math.sqrt(0.5 * np.sum((self.surge.a * self.surge.w) ** 2)))
        return out

    @property
    def significant_height(self) -> float:
        """4 sqrt(m0) of the realised harmonics [m]."""
        return 4 * math.sqrt(0.5 * float(np.sum(self.a ** 2)))


def build_up_ramp(t, build_up: float):
    """(r, r', r'') at t [s] of a build-up over build_up [s]: the quintic smoothstep from 0 to 1 (C2, so the
    motion and its velocity and acceleration all start at 0); ones and zeros without a build-up."""
    t = np.asarray(t, float)
    if build_up <= 0:
        return np.ones_like(t), np.zeros_like(t), np.zeros_like(t)
    s = np.clip(t / build_up, 0.0, 1.0)
    B = build_up
    return (10 * s ** 3 - 15 * s ** 4 + 6 * s ** 5, 30 * s ** 2 * (1 - s) ** 2 / B,
            (60 * s - 180 * s ** 2 + 120 * s ** 3) / B ** 2)


def _check_build_up(seconds) -> None:
    if not (isinstance(seconds, (int, float)) and math.isfinite(seconds) and seconds >= 0):
        raise ParameterError(f"a heave build-up must be >= 0 s, got {seconds!r}")


class HeaveRecord(RampedSignal):
    """A measured tow-point heave z0(t) [m] (positive down) at times t [s] (increasing, from the record's
    start; shifted to start at 0), interpolated by a quintic spline (scipy make_interp_spline, k = 5) so that
    z0, z0dot and z0ddot are continuous, as the plant's kinematics need; held at its last value beyond the
    record, which a run may not outlast (nodes refuses it). The build-up multiplies it by the same C2 ramp
    as a Heave. A noisy record should be smoothed first: the spline interpolates it, and its second
    derivative (the tow point's acceleration, a force on the cable) amplifies noise."""

    def __init__(self, t, z, build_up: float = 0.0, source: str = "record"):
        t = np.asarray(t, float).ravel()
        z = np.asarray(z, float).ravel()
        if t.size != z.size or t.size < 6:
            raise ParameterError(f"a heave record needs at least 6 (t, z0) samples of equal length, got {t.size} and "
                                 f"{z.size}")
        if not (np.all(np.isfinite(t)) and np.all(np.isfinite(z))):
            raise ParameterError("a heave record must hold finite times [s] and heaves [m]")
        if not np.all(np.diff(t) > 0):
            k = int(np.argmin(np.diff(t)))
            raise ParameterError(f"a heave record's times must increase: t = {t[k + 1]:g} s follows {t[k]:g} s "
                                 f"(sample {k + 2})")
        if float(np.min(np.diff(t))) < MIN_SIGNAL_DT:
            k = int(np.argmin(np.diff(t)))
            raise ParameterError(f"a heave record's samples {t[k]:g} s and {t[k + 1]:g} s are {t[k + 1] - t[k]:.3g} s "
                                 f"apart (sample {k + 2}): at least {MIN_SIGNAL_DT:g} s (a record at most "
                                 f"{1 / MIN_SIGNAL_DT:g} Hz; resample it)")
        _check_build_up(build_up)
        from scipy.interpolate import make_interp_spline
        self.t, self.z = t - t[0], z
        self.build_up = float(build_up)
        self.source = source
        self._spline = make_interp_spline(self.t, z, k=5)

    @property
    def duration(self) -> float:
        return float(self.t[-1])

    def _raw(self, t, d):
        return self._spline(np.clip(np.asarray(t, float), 0.0, self.duration), d) * (np.asarray(t) <= self.duration
                                                                                     if d else 1.0)

    def with_build_up(self, seconds: float) -> "HeaveRecord":
        _check_build_up(seconds)
        return HeaveRecord(self.t, self.z, float(seconds), self.source)

    @property
    def is_still(self) -> bool:
        return not np.any(self.z)

    @property
    def significant_height(self) -> float:
        """4 x the record's standard deviation [m] (4 sqrt(m0))."""
        return 4 * float(np.std(self.z))

    @property
    def mean_period(self) -> float:
        """The mean zero-up-crossing period of the record about its mean [s] (its duration without one)."""
        d = self.z - np.mean(self.z)
        up = np.flatnonzero((d[:-1] < 0) & (d[1:] >= 0))
        return float((self.t[up[-1]] - self.t[up[0]]) / (up.size - 1)) if up.size > 1 else self.duration

    def node_dt(self) -> float:
        """The finer of 0.2 s and the record's median sample spacing [s] (the spline is a quintic between
        samples, so the quintic Hermite between nodes on that grid reproduces it closely), and 10 nodes over the
        build-up ramp."""
        dt = min(0.2, float(np.median(np.diff(self.t))))
        return min(dt, self.build_up / 10) if self.build_up > 0 else dt

    def nodes(self, T: float, dt: float | None = None):
        """(t0 [s], dt [s], nodes (K, 3)) of z0, z0dot, z0ddot on [0, T] for the engine's signal (dt default
        node_dt()); a record shorter than T is refused."""
        if T > self.duration + 1e-9:
            raise ParameterError(f"the heave record {self.source} lasts {self.duration:g} s, shorter than the run's "
                                 f"T = {T:g} s: give a longer record or a shorter --T")
        dt = self.node_dt() if dt is None else float(dt)
        K = signal_nodes(T, dt)
        tt = dt * np.arange(K)
        return 0.0, dt, np.ascontiguousarray(np.column_stack([self.z0(tt), self.z0dot(tt), self.z0ddot(tt)]))

    def describe(self) -> dict:
        return {"record": self.source, "samples": int(self.t.size), "duration_s": self.duration,
                "significant_height_m": self.significant_height, "mean_period_s": self.mean_period,
                "max_amplitude_m": float(np.max(np.abs(self.z))), "build_up_s": self.build_up}


def record_samples(rec: HeaveRecord) -> tuple:
    """(t, z0, name) of a record as a SeaState holds it: tuples of Python floats, made once, so that every run
    spec of a study shares the same two tuples (not a copy each) and a spec's JSON needs no conversion."""
    return tuple(rec.t.tolist()), tuple(rec.z.tolist()), rec.source


def read_heave_record(path) -> HeaveRecord:
    """A heave record from a CSV file: a header naming the columns t_s and z0_m (tow-point heave [m],
    positive down, as the model's z), then one sample per line; '#' lines are comments."""
    from tuvgen.datafile import read_csv_rows
    path, lines = read_csv_rows(path, "heave record", fix="a CSV with columns t_s, z0_m")
    rows, header = [], None
    for k, cells in lines:
        if header is None:
            header = cells
            if "t_s" not in header or "z0_m" not in header:
                raise ParameterError(f"heave record {path}: the header must name the columns t_s and z0_m (tow-point "
                                     f"heave [m], positive down), got {','.join(cells)[:80]!r}")
            continue
        try:
            row = (float(cells[header.index("t_s")]), float(cells[header.index("z0_m")]))
        except (ValueError, IndexError):
            raise ParameterError(f"heave record {path}: line {k} is not numbers in the columns t_s, z0_m: "
                                 f"{','.join(cells)[:80]!r}") from None
        if not all(math.isfinite(v) for v in row):
            raise ParameterError(f"heave record {path}: line {k} holds {row[0]!r}, {row[1]!r}: t_s [s] and z0_m [m] "
                                 f"must be finite numbers")
        rows.append(row)
    if header is None:
        raise ParameterError(f"heave record {path}: empty (a CSV with columns t_s, z0_m)")
    t, z = np.array(rows, float).reshape(-1, 2).T
    try:
        return HeaveRecord(t, z, source=path.name)
    except ParameterError as exc:
        raise ParameterError(f"heave record {path}: {exc}") from None


def regular_heave(amplitude: float, period: float, phase: float = 0.0) -> Heave:
    """A regular swell at the tow point: z0 = A cos(2 pi t / T + phase), A [m], T [s]."""
    if not (math.isfinite(amplitude) and amplitude >= 0):
        raise ParameterError(f"regular: the amplitude must be >= 0 m, got {amplitude!r}", field="regular")
    if not (math.isfinite(period) and period > 0):
        raise ParameterError(f"regular: the period must be > 0 s, got {period!r}", field="regular")
    if 0.6 * period / (2 * math.pi) < MIN_SIGNAL_DT:  # node_spacing's 0.6 / w
        raise ParameterError(f"regular: a period of {period:g} s needs nodes {0.6 * period / (2 * math.pi):.3g} s "
                             f"apart, finer than {MIN_SIGNAL_DT:g} s: the period must be at least "
                             f"{MIN_SIGNAL_DT * 2 * math.pi / 0.6:.3g} s", field="regular")
    # z0 = A cos(.) down is the surface eta = A cos(. + pi) (the tow point follows the surface)
    return Heave(np.array([float(amplitude)]), np.array([2 * math.pi / period]), np.array([float(phase)]),
                 surface=(np.array([float(amplitude)]), np.array([float(phase) + math.pi])))


def _rao_table(rao, what="an RAO table"):
    rw, ramp, rph = (np.asarray(v, float) for v in rao)
    if not (rw.ndim == ramp.ndim == rph.ndim == 1 and rw.size == ramp.size == rph.size >= 2
            and np.all(np.diff(rw) > 0) and np.all(ramp >= 0)):
        raise ParameterError(f"{what} needs increasing frequencies [rad/s] with |RAO| >= 0 and a phase [rad] each")
    return rw, ramp, rph


def realise_sea(Hs: float, Tp: float, gamma: float = 3.3, *, seed: int = 0, n: int = 200,
                rao=None, w_range=(0.3, 4.0), surge_rao=None) -> Heave:
    """The tow-point heave of one realisation of the sea: n harmonics, one random frequency in each of n
    equal bins of w_range x (2 pi / Tp) [rad/s], random phases (numpy default_rng(seed)); rao: None (the
    tow point follows the surface) or (w [rad/s], |RAO| [-], phase [rad]) arrays; surge_rao: None (no surge) or
    the ship's surge response at the tow point to the surface elevation, (w [rad/s], |RAO| [m/m], phase [rad]):
    x_s = sum a_i |R_s(w_i)| cos(w_i t + phi_i + phase_s(w_i)) [m] forward, the same realisation as the heave
    (its phases relative to the surface's, so the two are phase-consistent)."""
    _check_sea(Hs, Tp, gamma)
    if not (isinstance(n, int) and n >= 8):
        raise ParameterError(f"a sea needs at least 8 harmonics, got {n!r}")
    rng = np.random.default_rng(seed)
    wp = 2 * math.pi / Tp
    edges = np.linspace(w_range[0] * wp, w_range[1] * wp, n + 1)
    dw = np.diff(edges)
    w = edges[:-1] + rng.uniform(0, 1, n) * dw
    phi = rng.uniform(0, 2 * math.pi, n)
    a = np.sqrt(2 * jonswap(w, Hs, Tp, gamma) * dw)
    surface = (a, phi)
    surge = None
    if surge_rao is not None:
        sw, samp, sph = _rao_table(surge_rao, "a surge RAO table")
        surge = Heave(a * np.interp(w, sw, samp), w, phi + np.interp(w, sw, sph))
    if rao is not None:
        rw, ramp, rph = _rao_table(rao)
        a = a * np.interp(w, rw, ramp)
        phi = phi + np.interp(w, rw, rph)
    # z0 is positive down: the surface elevation eta = sum a cos(...) lifts the tow point
    return Heave(-a, w, phi, 0.0, surge, surface)
