"""Slow gusts of the current: fluctuations g(t) [m/s] of the surface current c0, so that c(z, t) = c0 + g(t) + c1 z.

Spectrum: the current speed as a first-order Gauss-Markov (Ornstein-Uhlenbeck) process, the model of a slowly
varying ocean current in Fossen, Handbook of Marine Craft Hydrodynamics and Motion Control (Wiley, 2011),
Sect. 8.3 (dV_c/dt + mu V_c = w, w white noise); its autocorrelation is R(s) = rms^2 exp(-|s| / tau) and its
one-sided spectrum

    S(w) = (2 rms^2 tau / pi) / (1 + (w tau)^2)    [(m/s)^2 s/rad], w >= 0, integral rms^2

(Brown and Hwang, Introduction to Random Signals and Applied Kalman Filtering, 4th ed., Wiley 2012, Sect. 2.9).
It is parameterised by what a user reads off a current record: the RMS of the fluctuation [m/s] and its
characteristic period P = 2 pi tau [s] (the corner of the spectrum, tau the correlation time). The spectrum is
realised in a band of periods (default P / sqrt(10) to P sqrt(10), 60-600 s for the default P = 190 s: half of
the band's variance lies at longer periods than P, half at shorter) as a sum of harmonics with random phases,
one random frequency in each of n bins equal in log w (the record does not repeat), reproducibly from the
seed; the amplitudes are scaled so that the realisation's variance is rms^2 exactly (the band's share of the
Gauss-Markov spectrum, scaled up to the RMS asked for). Slower variation than the band's is a steady current
(the plant's c0); faster is not a gust.

The gusts are slow: the loop takes the current quasi-steadily (derive/lagrange.py has no dc0/dt term, the
added-mass and pressure force of accelerating water; tuvgen.loop.closedloop adds g(t) to the plant's c0 and
nothing else). That force relative to the drag's change is ~ w L / v0 for a vehicle of length L [m] towed at
v0 [m/s] (a few per cent at 60 s and 4 m/s), so periods below MIN_PERIOD are refused. Like the heave
(tuvgen.sea.Heave) the gusts can grow from 0 over build_up seconds (the same quintic ramp).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from numbers import Integral, Real

import numpy as np

from tuvgen.errors import ParameterError
from tuvgen.sea.waves import HarmonicSignal

MIN_PERIOD = 10.0  # [s] the shortest gust period the quasi-steady current admits
DEFAULT_PERIOD = 190.0  # [s] the characteristic period when none is given (its band: 60-600 s)
_STREAM = 0x67757374  # "gust": the gusts' random stream differs from a sea's (realise_sea) of the same seed


def _number(name: str, v, unit: str, example: str) -> float:
    if isinstance(v, bool) or not isinstance(v, Real) or not math.isfinite(v):
        raise ParameterError(f"gusts: the {name} must be a finite number [{unit}], got {v!r} (e.g. {example})")
    return float(v)


@dataclass(frozen=True)
class Gusts(HarmonicSignal):
    """g(t) = r(t) sum_i a_i cos(w_i t + phi_i) [m/s], added to the surface current c0, and its derivatives.

    rms [m/s] the RMS of g at full strength (0: no gusts); period [s] the characteristic period 2 pi tau of the
    first-order Gauss-Markov spectrum (module docstring); seed the realisation's (an int); build_up [s] the
    gusts grow from 0 over this time (0: none); band (shortest, longest) period realised [s] (None: period /
    sqrt(10), period sqrt(10)); harmonics the number of harmonics. The realisation (a [m/s], w [rad/s], phi
    [rad]) is drawn once, at construction."""

    rms: float
    period: float = DEFAULT_PERIOD
    seed: int = 0
    build_up: float = 0.0
    band: tuple | None = None
    harmonics: int = 64
    node_dt_max = 10.0  # [s] (not a field): the gusts' periods are minutes
    a: np.ndarray = field(init=False, repr=False, compare=False)
    w: np.ndarray = field(init=False, repr=False, compare=False)
    phi: np.ndarray = field(init=False, repr=False, compare=False)

    def __post_init__(self):
        rms = _number("RMS", self.rms, "m/s", "rms=0.05")
        if rms < 0:
            raise ParameterError(f"gusts: the RMS must be >= 0 m/s, got {rms:g} (0: no gusts; e.g. rms=0.05)")
        period = _number("period", self.period, "s", "period=190")
        if period <= 0:
            raise ParameterError(f"gusts: the period must be > 0 s, got {period:g} (gusts are slow: e.g. period=190)")
        B = _number("build-up", self.build_up, "s", "build_up=300")
        if B < 0:
            raise ParameterError(f"gusts: the build-up must be >= 0 s, got {B:g} (0: at full strength from the start)")
        if isinstance(self.seed, bool) or not isinstance(self.seed, Integral):
            raise ParameterError(f"gusts: the seed must be an integer, got {self.seed!r}")
        if isinstance(self.harmonics, bool) or not isinstance(self.harmonics, Integral) or self.harmonics < 8:
            raise ParameterError(f"gusts: at least 8 harmonics, got {self.harmonics!r} (e.g. harmonics=64)")
        band = (period / math.sqrt(10), period * math.sqrt(10)) if self.band is None else self.band
        try:
            lo, hi = band
        except (TypeError, ValueError):
            raise ParameterError(f"gusts: the band is (shortest, longest) period [s], got {band!r} (e.g. "
                                 f"band=(60, 600))") from None
        lo, hi = _number("band's shortest period", lo, "s", "60"), _number("band's longest period", hi, "s", "600")
        if not lo < hi:
            raise ParameterError(f"gusts: the band's shortest period {lo:g} s must be below its longest {hi:g} s")
        if lo < MIN_PERIOD:
            raise ParameterError(f"gusts: the shortest period {lo:g} s is below {MIN_PERIOD:g} s; the loop takes the "
                                 f"current quasi-steadily (no dc0/dt force), so gusts must be slow: use a period of "
                                 f"at least {MIN_PERIOD * math.sqrt(10):.0f} s or a band from {MIN_PERIOD:g} s up")
        for k, v in (("rms", rms), ("period", period), ("build_up", B), ("band", (lo, hi)),
                     ("seed", int(self.seed)), ("harmonics", int(self.harmonics))):
            object.__setattr__(self, k, v)
        a, w, phi = self._realise()
        object.__setattr__(self, "a", a)
        object.__setattr__(self, "w", w)
        object.__setattr__(self, "phi", phi)

    @property
    def tau(self) -> float:
        """The correlation time [s] of the Gauss-Markov process: period / (2 pi)."""
        return self.period / (2 * math.pi)

    def spectrum(self, w) -> np.ndarray:
        """S(w) [(m/s)^2 s/rad], the one-sided first-order Gauss-Markov spectrum of variance rms^2 (unbanded)."""
        w = np.asarray(w, float)
        return (2 * self.rms ** 2 * self.tau / math.pi) / (1 + (w * self.tau) ** 2)

    def _realise(self):
        n = self.harmonics
        rng = np.random.default_rng([self.seed, _STREAM])
        edges = np.geomspace(2 * math.pi / self.band[1], 2 * math.pi / self.band[0], n + 1)
        dw = np.diff(edges)
        w = edges[:-1] + rng.uniform(0, 1, n) * dw
        phi = rng.uniform(0, 2 * math.pi, n)
        a = np.sqrt(2 * self.spectrum(w) * dw)
        m0 = 0.5 * float(np.sum(a ** 2))
        if m0 > 0:  # the realisation's variance is rms^2 (the band's share scaled to the RMS asked for)
            a = a * (self.rms / math.sqrt(m0))
        return a, w, phi

    @property
    def moving(self) -> bool:
        """Whether the current fluctuates at all (rms > 0)."""
        return not self.is_still

    def value(self, t):
        """g(t) [m/s] at t [s] (the harmonics times the build-up ramp)."""
        return self.z0(t)

    def derivatives(self, t):
        """(g [m/s], dg/dt [m/s^2], d2g/dt2 [m/s^3]) at t [s] (RampedSignal.derivatives)."""
        return super().derivatives(t)

    def max_abs(self, T: float) -> float:
        """An upper bound of |g(t)| [m/s] over 0 <= t <= T [s]: the largest |g| on a grid of h <= 1/100 of the
        shortest period, plus h^2 / 8 max |g''| (the most a function can exceed the chord between two grid
        points), with max |g''| bounded term by term (harmonics and ramp). Above the largest |g| by < 1 %."""
        T = max(float(T), 0.0)
        if not self.moving:
            return 0.0
        wmax = float(np.max(self.w))
        K = max(2, int(math.ceil(T / (0.01 * 2 * math.pi / wmax))) + 1)
        t, h = np.linspace(0.0, T, K, retstep=True)
        peak = max(float(np.max(np.abs(self.value(t[i:i + 4096])))) for i in range(0, K, 4096))
        A, Aw, Aww = (float(np.sum(np.abs(self.a) * self.w ** k)) for k in range(3))
        if self.build_up > 0:  # |r'| <= 15 / (8 B), |r''| <= 5.78 / B^2 (the quintic smoothstep's maxima)
            B = self.build_up
            d2 = Aww + 2 * (1.875 / B) * Aw + (5.78 / B ** 2) * A
        else:
            d2 = Aww
        return peak + h ** 2 / 8 * d2

    def check_against_tow(self, v0: float, T: float, current=None, depths=(0.0,)) -> None:
        """Refuse gusts that, on top of the steady current (a tuvgen.sea.Current, None: still water) at the
        depths [m], reach the towing speed v0 [m/s] within the horizon T [s]: the flow would reverse."""
        c = 0.0 if current is None else float(np.max(current.at(depths)))
        g = self.max_abs(T)
        if c + g >= v0:
            fix = (f"use a gust RMS below {self.rms * (v0 - c) / g:.3g} m/s" if v0 > c
                   else f"use a current below {v0:g} m/s")
            raise ParameterError(f"gusts of up to {g:.3g} m/s on a current of {c:.3g} m/s reach the towing speed "
                                 f"{v0:g} m/s within T = {T:g} s: the flow would reverse; {fix}")

    def with_build_up(self, seconds: float) -> "Gusts":
        """The same realisation growing from 0 over `seconds` [s]."""
        return replace(self, build_up=seconds)

    def describe(self) -> dict:
        """What determines the realisation, in a few numbers (a result's JSON echoes it; from_description
        rebuilds the same gusts from it)."""
        return {"spectrum": "first-order Gauss-Markov", "rms_m_s": self.rms, "period_s": self.period,
                "correlation_time_s": self.tau, "band_s": list(self.band), "harmonics": self.harmonics,
                "seed": self.seed, "build_up_s": self.build_up}

    @classmethod
    def from_description(cls, d: dict) -> "Gusts":
        """The Gusts that describe() gave d."""
        return cls(d["rms_m_s"], d["period_s"], d["seed"], d["build_up_s"], tuple(d["band_s"]), d["harmonics"])


__all__ = ["DEFAULT_PERIOD", "Gusts", "MIN_PERIOD"]
