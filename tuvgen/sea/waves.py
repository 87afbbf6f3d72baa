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
    if not (math.isfinite(Hs) and Hs > 0):
        raise ParameterError(f"--sea: the significant height Hs must be > 0 m, got {Hs!r}")
    if not (math.isfinite(Tp) and 2 <= Tp <= 30):
        raise ParameterError(f"--sea: the peak period Tp must be within 2-30 s, got {Tp!r}")
    if not (math.isfinite(gamma) and 1 <= gamma <= 10):
        raise ParameterError(f"--sea: the peak enhancement gamma must be within 1-10, got {gamma!r}")


@dataclass(frozen=True)
class Heave:
    """z0(t) = sum_i a_i cos(w_i t + phi_i) [m] (positive down) and its derivatives, at any t [s]."""

    a: np.ndarray    # amplitudes [m]
    w: np.ndarray    # angular frequencies [rad/s]
    phi: np.ndarray  # phases [rad]
    build_up: float = 0.0  # [s]: the motion grows from rest over this time (a C2 ramp r(t)), 0: none

    def _sum(self, t, d):
        t = np.asarray(t, float)[..., None]
        th = self.w * t + self.phi
        return np.sum(self.a * self.w ** d * [np.cos, lambda x: -np.sin(x), lambda x: -np.cos(x)][d](th), axis=-1)

    def ramp(self, t):
        """(r, r', r'') of the build-up at t: the quintic smoothstep from 0 to 1 on [0, build_up]."""
        t = np.asarray(t, float)
        if self.build_up <= 0:
            return np.ones_like(t), np.zeros_like(t), np.zeros_like(t)
        s = np.clip(t / self.build_up, 0.0, 1.0)
        B = self.build_up
        return (10 * s ** 3 - 15 * s ** 4 + 6 * s ** 5, 30 * s ** 2 * (1 - s) ** 2 / B,
                (60 * s - 180 * s ** 2 + 120 * s ** 3) / B ** 2)

    def z0(self, t):
        """Heave [m] at t [s] (the harmonics times the build-up ramp)."""
        return self.ramp(t)[0] * self._sum(t, 0)

    def z0dot(self, t):
        r, r1, _ = self.ramp(t)
        return r1 * self._sum(t, 0) + r * self._sum(t, 1)

    def z0ddot(self, t):
        r, r1, r2 = self.ramp(t)
        return r2 * self._sum(t, 0) + 2 * r1 * self._sum(t, 1) + r * self._sum(t, 2)

    def with_build_up(self, seconds: float) -> "Heave":
        if not (math.isfinite(seconds) and seconds >= 0):
            raise ParameterError(f"a heave build-up must be >= 0 s, got {seconds!r}")
        return Heave(self.a, self.w, self.phi, float(seconds))

    def describe(self) -> dict:
        """The realisation in a few numbers (what a result's JSON echoes)."""
        i = int(np.argmax(np.abs(self.a)))
        return {"harmonics": int(self.a.size), "significant_height_m": self.significant_height,
                "peak_period_s": float(2 * math.pi / self.w[i]), "max_amplitude_m": float(np.max(np.abs(self.a))),
                "build_up_s": self.build_up}

    @property
    def significant_height(self) -> float:
        """4 sqrt(m0) of the realised harmonics [m]."""
        return 4 * math.sqrt(0.5 * float(np.sum(self.a ** 2)))


def regular_heave(amplitude: float, period: float, phase: float = 0.0) -> Heave:
    """A regular swell at the tow point: z0 = A cos(2 pi t / T + phase), A [m], T [s]."""
    if not (math.isfinite(amplitude) and amplitude >= 0):
        raise ParameterError(f"--heave: the amplitude must be >= 0 m, got {amplitude!r}")
    if not (math.isfinite(period) and period > 0):
        raise ParameterError(f"--heave: the period must be > 0 s, got {period!r}")
    return Heave(np.array([float(amplitude)]), np.array([2 * math.pi / period]), np.array([float(phase)]))


def realise_sea(Hs: float, Tp: float, gamma: float = 3.3, *, seed: int = 0, n: int = 200,
                rao=None, w_range=(0.3, 4.0)) -> Heave:
    """The tow-point heave of one realisation of the sea: n harmonics, one random frequency in each of n
    equal bins of w_range x (2 pi / Tp) [rad/s], random phases (numpy default_rng(seed)); rao: None (the
    tow point follows the surface) or (w [rad/s], |RAO| [-], phase [rad]) arrays."""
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
    if rao is not None:
        rw, ramp, rph = (np.asarray(v, float) for v in rao)
        if not (rw.ndim == ramp.ndim == rph.ndim == 1 and rw.size == ramp.size == rph.size >= 2
                and np.all(np.diff(rw) > 0) and np.all(ramp >= 0)):
            raise ParameterError("an RAO table needs increasing frequencies [rad/s] with |RAO| >= 0 and a phase [rad] each")
        a = a * np.interp(w, rw, ramp)
        phi = phi + np.interp(w, rw, rph)
    # z0 is positive down: the surface elevation eta = sum a cos(...) lifts the tow point
    return Heave(-a, w, phi)
