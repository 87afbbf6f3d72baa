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

The engine's form (tuvgen.loop.closedloop): each force point belongs to a rigid group (the vehicle's three points
share one; every other cable load point is its own) with a reference point zeta_g = z_g + i s xi_g (its position at
the run's start). Per harmonic, Q_j = c_j(t) e^(-k_j zeta) with c_j = c a_j w_j e^(i (w_j t + phi_j)) gives
u_x = s Re Q, u_z = Im Q (the image term Q'_j = c_j d_j e^(k_j conj(zeta)): u_x += s Re Q', u_z -= Im Q'), an
entire function of the point's complex offset Delta = zeta - zeta_g, so

    sum_j Q_j = sum_m G_m(t) Delta^m / m!,   G_m(t) = sum_j c_j(t) e^(-k_j zeta_g) (-k_j)^m   (m = 0 .. M)

(and G'_m likewise in conj(Delta)), the acceleration the same series of dG_m/dt. The coefficients are time
signals computed once per run on the heave's node grid (series_nodes: every harmonic of the realisation) and
interpolated by the adaptive engine like the heave, so a right-hand side evaluates only a degree-M polynomial per
point, from the state's point positions, the heave z0 and the surge (an exact Jacobian). The truncation is bounded
for |Delta| <= series_radius (the run's heave and surge and SERIES_MARGIN: series_bound); against the closed form
it is exact to 1e-10 at offsets of metres.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from tuvgen.errors import ParameterError

HEADINGS = {"head": -1.0, "following": 1.0}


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
        Ei = _image(k, z, self.depth)  # d / E, without its 0 / 0 once E underflows
        C, S = c * (E + Ei), c * (E - Ei)
        A = self.a * self.w
        ux, uz = s * np.sum(A * C * np.cos(th), -1), np.sum(A * S * np.sin(th), -1)
        ax, az = -s * np.sum(A * self.w * C * np.sin(th), -1), np.sum(A * self.w * S * np.cos(th), -1)
        r, r1, _ = build_up_ramp(t[..., 0], self.build_up)
        return r * ux, r * uz, r1 * ux + r * ax, r1 * uz + r * az


# ---- the engine's form: a series about each rigid group of force points, its time coefficients as signals ----
SERIES_ORDER = 12  # M: the series' last power of the offset from the group's reference point
SERIES_MARGIN = 3.0  # [m] a force point's own motion from its start allowed beside the heave and surge (series_radius)
CHANNELS = 4 * (SERIES_ORDER + 1)  # real signal channels per group: Re, Im of G_m and of the image term G'_m
SERIES_TOL = 1e-3  # the largest truncation bound (series_bound) a run may have: refused beyond


def point_groups(n_loads: int, lumped: bool) -> list[int]:
    """The group of each of the model's force points (its water_points order: the cable's load points, O_v, O_t):
    the vehicle's points (O_v, O_t and, lumped, the hinge node n, all within L_t of O_v) share the last group,
    every other cable load point is its own."""
    own = n_loads - (1 if lumped else 0)
    return list(range(own)) + [own] * (n_loads - own + 2)


def group_references(r: np.ndarray, groups) -> np.ndarray:
    """(G, 2) reference positions (xi, z relative to the tow point, X0 Z0) [m] of the groups, from the points'
    positions r (2, P): a cable load point's own, the vehicle group's its O_v (the second last point)."""
    G = max(groups) + 1
    out = np.zeros((G, 2))
    for g in range(G):
        idx = [i for i, gi in enumerate(groups) if gi == g]
        i = idx[-2] if g == G - 1 and len(idx) >= 2 else idx[0]  # the vehicle group: O_v
        out[g] = r[0, i], r[1, i]
    return out


def series_nodes(field: WaveField, refs: np.ndarray, T: float, dt: float) -> np.ndarray:
    """The time coefficients of every group's series at the nodes t = 0, dt, ... (>= T), (K, 3 CHANNELS G): per
    group the real and imaginary parts of G_m(t) = r(t) sum_j c_j(t) e^(-k_j zeta) (-k_j)^m and of the image term
    G'_m(t) = r(t) sum_j c_j(t) d_j e^(k_j conj(zeta)) k_j^m (m = 0 .. M), each with two time derivatives
    (value, d/dt, d2/dt2, the engine signal's triple); c_j(t) = c a_j w_j e^(i (w_j t + phi_j)), zeta = z + i s xi
    of the group's reference (module docstring: the field is sum_m G_m Delta^m / m! at an offset Delta)."""
    from tuvgen.sea.waves import build_up_ramp, ramped, signal_nodes
    s, k, d, c = field.coefficients()
    K = signal_nodes(T, dt)
    t = dt * np.arange(K)
    A = c * field.a * field.w
    ph = np.exp(1j * (np.outer(t, field.w) + field.phi))  # (K, J)
    m = np.arange(SERIES_ORDER + 1)
    r = tuple(x[:, None] for x in build_up_ramp(t, field.build_up))
    cols = []
    for zx in refs:
        zeta = zx[1] + 1j * s * zx[0]
        for R in (np.exp(-k * zeta)[:, None] * (-k[:, None]) ** m,
                  _image(k, np.conj(zeta), field.depth)[:, None] * k[:, None] ** m):  # (J, M + 1)
            if not np.any(R):  # deep water's image term: zero channels, no sums
                cols += [np.zeros(K)] * (6 * (SERIES_ORDER + 1))
                continue
            raw = [ph @ ((A * (1j * field.w) ** q)[:, None] * R) for q in range(3)]  # (K, M + 1): d^q/dt^q
            v = ramped(r, raw)  # the build-up: (r G)^(q)
            for part in (np.real, np.imag):
                for j in range(SERIES_ORDER + 1):
                    cols += [part(v[0][:, j]), part(v[1][:, j]), part(v[2][:, j])]
    return np.ascontiguousarray(np.column_stack(cols))


def series_radius(heave, T: float) -> float:
    """The radius [m] about the references within which a run's series must hold: the largest heave and surge of
    the run plus SERIES_MARGIN (the points' own motion from their start: series_radius_check in tuvgen.loop.simulate
    flags a run whose points go further). The largest values on the signal's node grid (0.6 / w_max apart: within
    (w dt)^2 / 8 = 4.5 % of the peak), times 1.05."""
    t = np.arange(0.0, T + heave.node_dt(), heave.node_dt())
    z = float(np.max(np.abs(heave.z0(t))))
    x = float(np.max(np.abs(heave.surge.z0(t)))) if getattr(heave, "surge", None) is not None else 0.0
    return 1.05 * (z + x) + SERIES_MARGIN


def series_bound(field: WaveField, refs: np.ndarray, radius: float) -> float:
    """A bound on the series' truncation within `radius` [m] of every reference, relative to the water's RMS
    velocity amplitude at the shallowest reference: sum_j |A_j| |e^(-k_j zeta)| (k_j R)^(M+1) / (M+1)! e^(k_j R)."""
    s, k, d, c = field.coefficients()
    A = np.abs(c * field.a * field.w)
    M1 = SERIES_ORDER + 1
    tail = (k * radius) ** M1 / math.factorial(M1) * np.exp(k * radius)
    z = refs[:, 1].min()
    E = np.exp(-k * max(z, 0.0))
    scale = float(np.sqrt(np.sum((A * E) ** 2))) or 1.0
    return float(np.sum(A * (E + _image(k, max(z, 0.0), field.depth)) * tail)) / scale


def series_expression(r, z0, surge, s, refs, chan, groups):
    """The input w (4 P) of the model's *_w functions from the series (CasADi): point i of group g at the offset
    Delta = (z0 + r_z - z_g) + i s (surge + r_x - xi_g) from its reference; chan: the e slots of the groups'
    channels (3 CHANNELS G: value, d/dt, d2/dt2 each), refs (2 G) the references (xi_g, z_g)."""
    import casadi as ca
    M1 = SERIES_ORDER + 1
    out = []
    for i, g in enumerate(groups):
        dz = z0 + r[1, i] - refs[2 * g + 1]
        dx = s * (surge + r[0, i] - refs[2 * g])
        base = 3 * CHANNELS * g

        def series(block, q, conj):
            """sum_m (G_m / m!) Delta^m (Horner), G_m's q-th time derivative; conj: in conj(Delta) (the image)."""
            re = [chan[base + 3 * (2 * block * M1 + j) + q] for j in range(M1)]
            im = [chan[base + 3 * ((2 * block + 1) * M1 + j) + q] for j in range(M1)]
            ddx = -dx if conj else dx
            pr, pi = re[-1] / math.factorial(M1 - 1), im[-1] / math.factorial(M1 - 1)
            for j in range(M1 - 2, -1, -1):
                pr, pi = pr * dz - pi * ddx + re[j] / math.factorial(j), pr * ddx + pi * dz + im[j] / math.factorial(j)
            return pr, pi
        (vr, vi), (wr, wi) = series(0, 0, False), series(1, 0, True)
        (ar, ai), (br, bi) = series(0, 1, False), series(1, 1, True)
        out += [s * (vr + wr), vi - wi, s * (ar + br), ai - bi]
    return ca.vertcat(*out)


def loop_sizes(n_loads: int, lumped: bool) -> tuple[int, int]:
    """(the pp entries after the plant's parameters: s and the references, the e slots after ENVIRONMENT: the
    groups' channels) of a water loop whose model has n_loads cable load points."""
    G = max(point_groups(n_loads, lumped)) + 1
    return 1 + 2 * G, 3 * CHANNELS * G


def _image(k, z, depth: float):
    """e^(-2 k h) / e^(-k z) = e^(k (z - 2 h)) [-] (z may be complex: the image's conj(zeta)), the seabed's image
    term, in one exponent: as a quotient it is 0 / 0 (NaN) in deep water once e^(-k z) underflows (k z > 745, e.g.
    a 2 s wave at 50 m) and 0 * inf in the series' e^(k conj(zeta)); zero in deep water."""
    if not math.isfinite(depth):
        return np.zeros(np.broadcast(k, z).shape)
    return np.exp(k * (z - 2 * depth))


def field_of(heave, g: float) -> WaveField | None:
    """The WaveField of a tuvgen.sea.Heave that carries its surface (heave.surface: (a, phi) of the elevation
    before the ship's RAO) and its kinematics settings (heave.kinematics: (depth [m] | inf, heading)); None for
    None, or for a heave that does not ask for its kinematics (the water then stays at rest, as the run's inputs
    say: a water loop is no request to move it). A heave without a surface (a measured record) is refused."""
    if heave is None or getattr(heave, "kinematics", None) is None:
        return None
    surf = getattr(heave, "surface", None)
    if surf is None:
        raise ParameterError("kinematics needs the sea's harmonics (irregular, regular or a conditions "
                             "file's [sea] / [heave] amplitude, period): a measured heave record has none",
                             field=("kinematics", "irregular", "regular"))
    depth, heading = heave.kinematics
    return WaveField(np.asarray(surf[0], float), np.asarray(heave.w, float), np.asarray(surf[1], float),
                     float(depth), heading, float(heave.build_up), float(g))


__all__ = ["CHANNELS", "HEADINGS", "SERIES_MARGIN", "SERIES_ORDER", "SERIES_TOL", "WaveField", "dispersion",
           "field_of", "group_references", "loop_sizes", "point_groups", "series_bound", "series_expression",
           "series_nodes", "series_radius"]
