"""The waves' own water motion: linear (Airy) velocity and acceleration of every harmonic of the sea realisation.

The sea realisation (tuvgen.sea.waves.realise_sea) is a sum of harmonics of the surface elevation at the tow
point, eta = sum_j a_j cos(w_j t + phi_j); the ship's heave is the same harmonics through its RAO. The water
below moves with each harmonic as a linear wave travelling along X0 (heading: "head", against the tow, s = -1,
the default, or "following", s = +1), of wavenumber k_j from the dispersion relation w^2 = g k tanh(k h)
(deep water, h infinite: k = w^2 / g). At a point xi [m] along X0 from the tow point (forward +) and z [m]
below the mean surface (down +), with theta_j = w_j t + phi_j - s k_j xi::

    u_x = s sum_j a_j w_j  C_j(z) cos theta_j          C_j(z) = cosh(k_j (h - z)) / sinh(k_j h)  -> e^(-k_j z)
    u_z =   sum_j a_j w_j  S_j(z) sin theta_j          S_j(z) = sinh(k_j (h - z)) / sinh(k_j h)  -> e^(-k_j z)
    a_x = -s sum_j a_j w_j^2 C_j(z) sin theta_j        (= du_x/dt at the point)
    a_z =    sum_j a_j w_j^2 S_j(z) cos theta_j

(u_z down +: at z = 0, -u_z = d eta / dt, the surface's rise.) Written as C = c (E + d / E), S = c (E - d / E)
with E = e^(-k z), d = e^(-2 k h), c = 1 / (1 - d): one exponential per harmonic and point (d = 0, c = 1 in deep
water). The whole is multiplied by the sea's build-up ramp r(t) (the heave's), the acceleration by the rule
d(r u)/dt = r' u + r du/dt.

The ship's forward speed is not Dopplered: the realisation's frequencies are those the tow point sees (as the
heave's are), and xi is measured from the tow point (its surge included), so the field is the one the ship's
heave responds to, phase-consistent with it, in the ship's frame. Linear theory: the kinematics are evaluated at
each point's instantaneous position (its depth z0 + r_z) without the convective terms (second order in the
wave slope).

The compiled loop (tuvgen.loop.closedloop) evaluates this as a CasADi expression (water_expression) of the force
points' positions (the model's water_points), t and the harmonic data packed after the plant's parameters
(pack: WAVE_SLOTS harmonics, zeros beyond a realisation's own), so the engine computes the kinematics at every
right-hand-side evaluation in C, with its exact Jacobian (the state moves the points).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from tuvgen.errors import ParameterError

WAVE_SLOTS = 64  # harmonics a compiled loop takes (the ones that matter at the run's depth: select)
# the largest RMS water acceleration the dropped harmonics may carry at the shallowest force point, relative to the
# whole: C2, n = 1, Hs 2 m, Tp 8 s, seed 1 (0.08 % dropped at 48 m) moves the at-sea depth error RMS by 4e-5 of
# itself against all 200 harmonics (0.0080359 m against 0.0080362 m, lqi-hgo, 300 s)
DROP_TOL = 1e-2
HEADINGS = {"head": -1.0, "following": 1.0}
PER_HARMONIC = 5  # packed per harmonic: velocity amplitude c a w, w, k, phi, d


def dispersion(w, depth: float = math.inf, g: float = 9.80665) -> np.ndarray:
    """Wavenumbers k [1/m] of angular frequencies w [rad/s] in water of depth [m] (inf: deep, k = w^2 / g):
    w^2 = g k tanh(k h) solved by Newton from the deep-water value (converges from above: tanh is concave)."""
    w = np.asarray(w, float)
    k = w ** 2 / g
    if not math.isfinite(depth):
        return k
    k = np.maximum(k, w / math.sqrt(g * depth))  # the shallow-water limit bounds k from below
    for _ in range(60):
        th = np.tanh(k * depth)
        f = g * k * th - w ** 2
        df = g * th + g * k * depth * (1 - th ** 2)
        step = f / np.where(df > 0, df, 1.0)
        k = k - step
        if np.all(np.abs(step) <= 1e-14 * np.maximum(k, 1e-300)):
            break
    return k


@dataclass(frozen=True)
class WaveField:
    """The water motion of one sea realisation: surface amplitudes a [m], angular frequencies w [rad/s] and phases
    phi [rad] at the tow point (eta = sum a cos(w t + phi)), water depth [m] (inf: deep water), heading ("head" |
    "following"), build-up [s] (the heave's ramp), g [m/s^2] (the plant's, for the dispersion relation)."""

    a: np.ndarray
    w: np.ndarray
    phi: np.ndarray
    depth: float = math.inf
    heading: str = "head"
    build_up: float = 0.0
    g: float = 9.80665

    def __post_init__(self):
        if self.heading not in HEADINGS:
            raise ParameterError(f"wave heading must be one of {', '.join(HEADINGS)}, got {self.heading!r}")
        if not (self.depth > 0):
            raise ParameterError(f"the water depth must be > 0 m (or inf: deep water), got {self.depth!r}")

    @property
    def k(self) -> np.ndarray:
        return dispersion(self.w, self.depth, self.g)

    def coefficients(self):
        """(s, k, d, c): the heading's sign, wavenumbers [1/m], e^(-2 k h), 1 / (1 - d) (module docstring)."""
        k = self.k
        d = np.exp(-2 * k * self.depth) if math.isfinite(self.depth) else np.zeros_like(k)
        return HEADINGS[self.heading], k, d, 1.0 / (1.0 - d)

    def kinematics(self, xi, z, t):
        """(u_x, u_z, a_x, a_z) [m/s, m/s^2] (X0 Z0, Z down) at xi [m] along X0 from the tow point and depth z
        [m] below the mean surface at t [s] (broadcast), the closed form with the build-up ramp."""
        from tuvgen.sea.waves import build_up_ramp
        s, k, d, c = self.coefficients()
        xi, z, t = (np.asarray(v, float)[..., None] for v in (xi, z, t))
        th = self.w * t + self.phi - s * k * xi
        E = np.exp(-k * z)
        C, S = c * (E + d / E), c * (E - d / E)
        A = self.a * self.w
        ux, uz = s * np.sum(A * C * np.cos(th), -1), np.sum(A * S * np.sin(th), -1)
        ax, az = -s * np.sum(A * self.w * C * np.sin(th), -1), np.sum(A * self.w * S * np.cos(th), -1)
        r, r1, _ = build_up_ramp(t[..., 0], self.build_up)
        return r * ux, r * uz, r1 * ux + r * ax, r1 * uz + r * az

    def select(self, z_min: float, slots: int = WAVE_SLOTS, tol: float = DROP_TOL) -> tuple["WaveField", float]:
        """(the field of the `slots` harmonics that move the water most at depth z_min [m] (the shallowest force
        point's), the RMS water acceleration the others carry there relative to the whole). The deep water's
        e^(-k z) leaves few harmonics that matter at a vehicle's depth (Hs 2 m, Tp 8 s at 50 m: 49 of 200 carry all
        but 1e-2, 63 all but 1e-3); more than tol dropped is refused (ParameterError naming the depth and the
        fraction)."""
        s, k, d, c = self.coefficients()
        z = max(float(z_min), 0.0)
        E = np.exp(-k * z)
        amp = np.abs(self.a) * self.w ** 2 * c * (E + d / E)  # the acceleration amplitude at z_min (C >= S)
        order = np.argsort(amp)[::-1]
        keep, drop = np.sort(order[:slots]), order[slots:]
        total = float(np.sqrt(np.sum(amp ** 2)))
        frac = float(np.sqrt(np.sum(amp[drop] ** 2)) / total) if total > 0 else 0.0
        if frac > tol:
            raise ParameterError(f"--wave-kinematics: {self.a.size} harmonics of this sea move the water at "
                                 f"{z:.3g} m depth (the shallowest force point's) and the loop takes {slots}: the "
                                 f"others carry {frac:.2g} of its acceleration (at most {tol:g}); a longer period "
                                 f"(--sea HS:TP), a deeper vehicle, or fewer cable segments (--n)")
        sub = WaveField(self.a[keep], self.w[keep], self.phi[keep], self.depth, self.heading, self.build_up, self.g)
        return sub, frac

    def pack(self, slots: int = WAVE_SLOTS) -> np.ndarray:
        """The vector the compiled loop takes after the plant's parameters: (s, build_up, then per harmonic
        c a w, w, k, phi, d, each a block of `slots`; zeros beyond the realisation's harmonics, which add nothing).
        More harmonics than slots are refused."""
        if self.a.size > slots:
            raise ParameterError(f"the wave kinematics take at most {slots} harmonics, the sea has {self.a.size}")
        s, k, d, c = self.coefficients()
        out = np.zeros(2 + PER_HARMONIC * slots)
        out[0], out[1] = s, self.build_up
        for i, v in enumerate((c * self.a * self.w, self.w, k, self.phi, d)):
            out[2 + i * slots:2 + i * slots + self.a.size] = v
        return out


def packed_size(slots: int = WAVE_SLOTS) -> int:
    return 2 + PER_HARMONIC * slots


def still_water(slots: int = WAVE_SLOTS) -> np.ndarray:
    """The packed vector of water at rest (every amplitude zero): the still-water run, exactly."""
    return np.zeros(packed_size(slots))


def water_expression(r, z0, surge, t, data, slots: int = WAVE_SLOTS):
    """The input w (4 P) of the model's *_w functions as a CasADi expression: (u_x, u_z, a_x, a_z) at each of the
    P force points r (2, P) [m] (X0 Z0 from the tow point, water_points), the tow point's heave z0 [m] (down)
    and surge [m] (forward) at t [s], for the packed harmonics `data` (pack). The time factors cos, sin of
    w t + phi are shared by every point; each point adds one exponential and one cos, sin per harmonic."""
    import casadi as ca
    s, B = data[0], data[1]
    blk = [data[2 + i * slots:2 + (i + 1) * slots] for i in range(PER_HARMONIC)]
    A, w, k, phi, d = blk
    wt = w * t + phi
    ct, st = ca.cos(wt), ca.sin(wt)
    # the build-up ramp (quintic smoothstep; r = 1, r' = 0 without one)
    sr = ca.if_else(B > 0, ca.fmin(ca.fmax(t / ca.fmax(B, 1e-300), 0), 1), 1)
    ramp = 10 * sr ** 3 - 15 * sr ** 4 + 6 * sr ** 5
    dramp = ca.if_else(B > 0, 30 * sr ** 2 * (1 - sr) ** 2 / ca.fmax(B, 1e-300), 0)
    out = []
    for i in range(r.shape[1]):
        xi, z = surge + r[0, i], z0 + r[1, i]
        E = ca.exp(-k * z)
        C, S = E + d / E, E - d / E
        kx = s * k * xi  # theta = wt - kx: cos, sin by the angle-difference rule (the time part shared)
        ck, sk = ca.cos(kx), ca.sin(kx)
        cth, sth = ct * ck + st * sk, st * ck - ct * sk
        AC, AS = A * C, A * S
        ux, uz = s * ca.dot(AC, cth), ca.dot(AS, sth)
        ax, az = -s * ca.dot(AC * w, sth), ca.dot(AS * w, cth)
        out += [ramp * ux, ramp * uz, dramp * ux + ramp * ax, dramp * uz + ramp * az]
    return ca.vertcat(*out)


def field_of(heave, g: float) -> WaveField | None:
    """The WaveField of a tuvgen.sea.Heave that carries its surface (heave.surface: (a, phi) of the elevation
    before the ship's RAO) and its kinematics settings (heave.kinematics: (depth [m] | inf, heading)); None for
    None. A heave without a surface (a measured record) is refused."""
    if heave is None:
        return None
    surf = getattr(heave, "surface", None)
    if surf is None:
        raise ParameterError("--wave-kinematics needs the sea's harmonics (--sea, a regular --heave or a conditions "
                             "file's [sea] / [heave] amplitude, period): a measured heave record has none")
    depth, heading = getattr(heave, "kinematics", None) or (math.inf, "head")
    return WaveField(np.asarray(surf[0], float), np.asarray(heave.w, float), np.asarray(surf[1], float),
                     float(depth), heading, float(heave.build_up), float(g))


__all__ = ["DROP_TOL", "WAVE_SLOTS", "HEADINGS", "WaveField", "dispersion", "field_of", "packed_size", "still_water",
           "water_expression"]
