"""Named vectors: the flat numeric vectors the compiled loop takes, with their layout in one place.

The compiled loop is one C function of flat vectors (fast, no Python per step); this module owns
how those vectors are laid out, so nothing else indexes them by hand. Matrices are stored
row-major. A Layout packs a dict into a vector, unpacks a vector (numpy or CasADi SX/MX) into named
pieces, and replaces pieces by name.

Layouts:
  CONTROLLER_DATA  c: the nominal design the controller runs on (gains, CEP, reference, wing limit)
  ENVIRONMENT      e: signals of the plant's environment (towing-speed profile v0(t), heave, current gust)
  sample_layout(n) what the compiled chunk stores at every sample: u, y, attitude, min v_x, x_hat, tensions
  accumulator(ns)  what one integration step carries: loop state s, t, running extremes (attitude, flow, tension)
"""
from __future__ import annotations

import math

import casadi as ca
import numpy as np

from tuvgen.control import schedule as _schedule
from tuvgen.errors import ParameterError


class Layout:
    """An ordered set of named pieces [(name, shape)] of one flat vector (shape () is a scalar)."""

    def __init__(self, name: str, fields, defaults: dict | None = None):
        self.name = name
        self.fields = [(k, tuple(s)) for k, s in fields]
        self.defaults = dict(defaults or {})
        self.offsets, self._slices, i = {}, {}, 0
        for k, s in self.fields:
            self.offsets[k] = (i, s)
            self._slices[k] = slice(i, i + math.prod(s))  # looked up per run on the result path: made once
            i += math.prod(s)
        self.size = i

    def __contains__(self, name):
        return name in self.offsets

    def slice(self, name: str) -> slice:
        return self._slices[name]

    def pack(self, **values) -> np.ndarray:
        """The vector from every piece by name (pieces with a default may be left out)."""
        unknown = set(values) - set(self.offsets)
        if unknown:
            raise ParameterError(f"{self.name}: unknown piece(s) {sorted(unknown)}; known: {[k for k, _ in self.fields]}")
        out = np.empty(self.size)
        for k, s in self.fields:
            if k in values:
                v = values[k]
            elif k in self.defaults:
                v = self.defaults[k]
            else:
                raise ParameterError(f"{self.name}: piece {k!r} missing")
            v = np.asarray(v, float)
            if v.shape != s and v.size != math.prod(s):
                raise ParameterError(f"{self.name}: piece {k!r} has shape {v.shape}, expected {s}")
            out[self.slice(k)] = v.ravel()
        return out

    def unpack(self, vec) -> dict:
        """name -> piece of vec (numpy array or CasADi SX/MX; matrices row-major, scalars as scalars)."""
        sym = isinstance(vec, (ca.SX, ca.MX, ca.DM))
        return {k: self._piece(vec, k, s, sym) for k, s in self.fields}

    def get(self, vec, name: str):
        """unpack(vec)[name], the one piece alone (a run's setup reads single pieces: the wing limit, a ramp's end)."""
        return self._piece(vec, name, self.offsets[name][1], isinstance(vec, (ca.SX, ca.MX, ca.DM)))

    def _piece(self, vec, k: str, s: tuple, sym: bool):
        seg = vec[self._slices[k]]
        if len(s) == 2:
            rows, cols = s
            return ca.reshape(seg, cols, rows).T if sym else np.asarray(seg).reshape(rows, cols)
        return seg[0] if len(s) == 0 else seg

    def replace(self, vec, **values) -> np.ndarray:
        """A copy of the numpy vector vec with the named pieces replaced."""
        out = np.array(vec, float, copy=True)
        for k, v in values.items():
            if k not in self.offsets:
                raise ParameterError(f"{self.name}: unknown piece {k!r}")
            out[self.slice(k)] = np.asarray(v, float).ravel()
        return out

    def sym(self, name: str | None = None) -> tuple[ca.SX, dict]:
        """(an SX symbol of the whole vector, its unpacked pieces)."""
        v = ca.SX.sym(name or self.name, self.size)
        return v, self.unpack(v)


CONTROLLER_DATA = Layout("controller data", [
    ("x_star", (4,)), ("u_star", (2,)), ("y_star", (2,)), ("r", (2,)), ("K", (2, 4)), ("K_I", (2, 6)),
    ("L", (4, 2)), ("A", (4, 4)), ("B", (4, 2)), ("C", (2, 4)), ("Gamma", (4, 2)), ("u_limit", ()),
    ("r_slope", ()), ("t_r0", ()), ("t_r1", ()),
    # the laws beyond the dissertation's (issue 23): the feedback-linearising chain gain
    ("K_fl", (2, 6)),
    # and the gain schedule's grid (tuvgen.control.schedule): depth and towing-speed nodes, one row per node
    ("gs_depths", (_schedule.N_DEPTH,)), ("gs_v0", (_schedule.N_V0,)),
    ("gs_table", (_schedule.N_DEPTH * _schedule.N_V0, _schedule.NODE_SIZE))],
    defaults={"r_slope": 0.0, "t_r0": 0.0, "t_r1": 0.0, "K_fl": np.zeros((2, 6)),
              # an unused schedule: increasing nodes (its hat functions divide by their differences)
              "gs_depths": np.arange(1.0, _schedule.N_DEPTH + 1), "gs_v0": np.arange(1.0, _schedule.N_V0 + 1),
              "gs_table": np.zeros((_schedule.N_DEPTH * _schedule.N_V0, _schedule.NODE_SIZE))})
"""c: the LQI reference is r(t) = r + (r_slope clip(t - t_r0, 0, t_r1 - t_r0), 0) [m, rad]."""

ENVIRONMENT = Layout("environment", [("v0a", ()), ("v0b", ()), ("t1", ()), ("t2", ()), ("z0", ()), ("z0dot", ()),
                                     ("z0ddot", ()), ("gust", ()), ("gust_dot", ()), ("gust_ddot", ()),
                                     ("surge", ()), ("surge_dot", ()), ("surge_ddot", ())],
                     defaults={"z0": 0.0, "z0dot": 0.0, "z0ddot": 0.0, "gust": 0.0, "gust_dot": 0.0, "gust_ddot": 0.0,
                               "surge": 0.0, "surge_dot": 0.0, "surge_ddot": 0.0})
"""e: towing speed v0a [m/s] before t1 [s], a smooth (C1 cubic) ramp to v0b between t1 and t2 (a
constant speed is v0a = v0b, t1 = t2 = 0); the tow point's heave z0 [m] (down), z0dot [m/s], z0ddot
[m/s^2] and a slow gust of the current g [m/s] (added to the plant's c0; tuvgen.sea.Gusts), gust_dot
[m/s^2], gust_ddot [m/s^3], and the ship's surge at the tow point x_s [m] (forward), surge_dot [m/s] (added to
the towing speed v0) and surge_ddot [m/s^2] (added to dv0/dt) at the current time, which the adaptive engine
writes from its signal before every evaluation (SIGNALS). The steady current (c0, c1) is the plant's: its
parameters."""

SIGNALS = {"z0": ("z0", "z0dot", "z0ddot"), "gust": ("gust", "gust_dot", "gust_ddot"),
           "surge": ("surge", "surge_dot", "surge_ddot")}
"""The channels of the environment that the adaptive engine can drive along a run, in e's order: each
(value, d/dt, d2/dt2) in three consecutive slots, the channels consecutive too (SIGNAL_SLOTS)."""


def signal_slot(channel: str) -> int:
    """The first of the three e slots of a signal channel ("z0", "gust" or "surge")."""
    return ENVIRONMENT.slice(channel).start


_names = [k for c in SIGNALS.values() for k in c]
SIGNAL_SLOTS = slice(signal_slot(_names[0]), signal_slot(_names[0]) + len(_names))
"""e's slots that the signal channels fill (the Jacobian's d f / d e columns, tuvgen.loop.adaptive)."""
assert [ENVIRONMENT.slice(k).start for k in _names] == list(range(SIGNAL_SLOTS.start, SIGNAL_SLOTS.stop))


def _aux_fields(n: int) -> list:
    return [("attitude", ()), ("min_vx", ()), ("x_hat", (4,)), ("tension", (n,))]


def aux_layout(n: int) -> Layout:
    """The loop's diagnostic output aux of an order-n plant: attitude [rad], min local v_x over the force
    points [m/s], the controller's estimate x_hat (4), the tension of every cable link [N] (link 1 at
    the tow point)."""
    return Layout("aux", _aux_fields(n))


def sample_layout(n: int) -> Layout:
    """What the compiled chunk stores at every sample: applied wing angles u [rad], outputs y [m, rad],
    then aux_layout(n)."""
    return Layout("sample", [("u", (2,)), ("y", (2,))] + _aux_fields(n))


def accumulator(ns: int) -> Layout:
    """acc = (s (ns), t [s], max |attitude| so far [rad], min local v_x so far [m/s], min and max link
    tension so far [N], max tow-point tension so far [N]): the running extremes are taken at every
    integration step, not only at the stored samples."""
    return Layout("accumulator", [("s", (ns,)), ("t", ()), ("peak_attitude", ()), ("min_vx", ()),
                                  ("min_tension", ()), ("max_tension", ()), ("max_tow_tension", ())])


def constant_environment(v0: float) -> np.ndarray:
    return ENVIRONMENT.pack(v0a=v0, v0b=v0, t1=0.0, t2=0.0)


def with_parameters(p, **entries):
    """The plant parameter vector p (SX) with named entries replaced (e.g. v0 and v0dot from a
    profile), by the parameter table's order rather than by position."""
    from tuvgen.model.params import INDEX
    parts = [p[i] for i in range(p.shape[0])]
    for k, v in entries.items():
        parts[INDEX[k]] = v
    return ca.vertcat(*parts)
