"""Gain of the high-gain observer (controller A) in the Brunovsky coordinates z = (y, y_dot)."""
from __future__ import annotations

import math

import numpy as np

from tuvgen import defaults
from tuvgen.errors import DesignError

BRUNOVSKY_A = np.block([[np.zeros((2, 2)), np.eye(2)], [np.zeros((2, 4))]])
BRUNOVSKY_C = np.hstack([np.eye(2), np.zeros((2, 2))])


MIN_EPS = 1e-6  # the smallest high-gain observer epsilon


def hgo_gain(eps=defaults.HGO_EPS, a1=defaults.HGO_ALPHA1, a2=defaults.HGO_ALPHA2) -> np.ndarray:
    """Gamma (4, 2) = [[a1/eps, 0], [0, a1/eps], [a2/eps^2, 0], [0, a2/eps^2]] in z = (y1, y2, y1dot, y2dot)."""
    vals = {"eps": eps, "a1": a1, "a2": a2}
    for k, v in vals.items():
        if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
            raise DesignError(f"high-gain observer {k} must be a positive finite number, got {v!r}", field=k)
    if eps < MIN_EPS:  # the gains a2/eps^2 beyond 1e12: no double-precision observer (and 1e-300^2 is 0)
        raise DesignError(f"high-gain observer eps {eps:g} is below {MIN_EPS:g}: its gain a2 / epsilon^2 = "
                          f"{a2 / eps ** 2 if eps ** 2 > 0 else math.inf:.3g} 1/s^2 is beyond double precision; give "
                          f"eps >= {MIN_EPS:g} (default {defaults.HGO_EPS:g})", field="eps")
    return np.array([[a1 / eps, 0], [0, a1 / eps], [a2 / eps ** 2, 0], [0, a2 / eps ** 2]])
