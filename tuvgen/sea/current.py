"""A horizontal water current along the towing direction that varies linearly with depth: c(z) = c0 + c1 z.

c0 [m/s] at the surface (z = 0, z positive down), c1 [1/s] the shear. A measured profile (a depth table)
is fitted by least squares.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from tuvgen.errors import ParameterError


@dataclass(frozen=True)
class Current:
    """c(z) = c0 + c1 z [m/s] along the towing direction, z [m] down from the surface."""

    c0: float = 0.0
    c1: float = 0.0

    def __post_init__(self):
        for k in ("c0", "c1"):
            v = getattr(self, k)
            if not (isinstance(v, (int, float)) and math.isfinite(v)):
                raise ParameterError(f"current {k} must be a finite number, got {v!r}")

    def at(self, z):
        """c(z) [m/s] at depth(s) z [m]."""
        return self.c0 + self.c1 * np.asarray(z, float)

    def check_against_tow(self, v0: float, depths) -> None:
        """A current that reaches the towing speed anywhere on the cable reverses the flow from the start."""
        c = self.at(depths)
        k = int(np.argmax(c))
        if c[k] >= v0:
            raise ParameterError(f"the current {c[k]:.3g} m/s at depth {float(np.asarray(depths)[k]):.1f} m reaches the "
                                 f"towing speed {v0:g} m/s: the flow would be reversed from the start; use a current "
                                 f"below {v0:g} m/s")


def fit_current(depths, speeds) -> tuple[Current, float]:
    """Least-squares (c0, c1) of a measured profile: depths [m] (down), speeds [m/s]; returns the Current
    and the RMS residual [m/s]."""
    z = np.asarray(depths, float).ravel()
    c = np.asarray(speeds, float).ravel()
    if z.size != c.size or z.size < 2:
        raise ParameterError(f"a current table needs at least 2 (depth, speed) rows of equal length, got {z.size} and {c.size}")
    if not (np.all(np.isfinite(z)) and np.all(np.isfinite(c))):
        raise ParameterError("a current table must hold finite depths [m] and speeds [m/s]")
    if np.ptp(z) == 0:
        raise ParameterError("a current table needs at least two different depths")
    A = np.column_stack([np.ones_like(z), z])
    (c0, c1), *_ = np.linalg.lstsq(A, c, rcond=None)
    rms = float(np.sqrt(np.mean((A @ [c0, c1] - c) ** 2)))
    return Current(float(c0), float(c1)), rms
