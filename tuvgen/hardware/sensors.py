"""The sensors as the controller sees them: y_meas = quantise(y + bias + noise), read `delay` samples late.

The noise is white and Gaussian, drawn in numpy from the hardware's seed (one standard-normal pair per
sample, scaled by sigma) and passed to the compiled loop as a per-sample array, so a run is reproducible
and a sigma of 0 adds exact zeros (the noiseless run, bit for bit). Quantisation rounds to the nearest
multiple of the quantum (an ADC after the noise); the delay is a shift register in the loop state.
"""
from __future__ import annotations

import casadi as ca
import numpy as np

from tuvgen.loop.vectors import Layout

SENSOR = Layout("sensors", [("bias", (2,)), ("quantum", (2,))])
"""The sensors' data in the compiled loop: bias (depth [m], attitude [rad]), quantum [m, rad] (0: none)."""


def quantise(v, q):
    """v rounded to the nearest multiple of q (elementwise; q = 0: v itself). SX or numpy, the same
    operations in both (q floor(v / q + 1/2)), so the loop and a numpy harness agree bit for bit."""
    if isinstance(v, (ca.SX, ca.MX)):
        safe = ca.if_else(q > 0, q, 1.0)
        return ca.if_else(q > 0, safe * ca.floor(v / safe + 0.5), v)
    v, q = np.asarray(v, float), np.asarray(q, float)
    safe = np.where(q > 0, q, 1.0)
    return np.where(q > 0, safe * np.floor(v / safe + 0.5), v)


def reading(y, noise, S: dict):
    """The sensor output (2,) for the true output y (2,) [m, rad], this sample's noise (2,) [m, rad] and the
    unpacked SENSOR data S."""
    return quantise(y + S["bias"] + noise, S["quantum"])


class NoiseStream:
    """The per-sample noise of one run: chunks of (2, k) [m, rad] = sigma * standard normal, in sample
    order from numpy's default generator seeded with `seed` (the same seed, the same noise, whatever the
    chunking)."""

    def __init__(self, sigma, seed: int):
        self.sigma = np.asarray(sigma, float).reshape(2, 1)
        self._rng = np.random.default_rng(seed)

    def take(self, k: int) -> np.ndarray:
        # one pair per sample, drawn sample by sample (row-major (k, 2)): the stream does not depend on k
        xi = self._rng.standard_normal((k, 2)).T
        return self.sigma * xi


__all__ = ["SENSOR", "NoiseStream", "quantise", "reading"]
