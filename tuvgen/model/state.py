"""The layout of the plant state x = (x_1..x_n, x_{n+1}, xd_1..xd_n, xd_{n+1}) [rad, rad/s].

x_1..x_n are the cable-segment angles from the downward vertical (positive towards the towing
direction), x_{n+1} the vehicle attitude (nose up). Everything that indexes a plant state by hand
asks this module.
"""
from __future__ import annotations

import numpy as np


def state_size(n: int) -> int:
    """2(n + 1) states for n cable segments."""
    return 2 * (n + 1)


def attitude_index(n: int) -> int:
    """Index of the vehicle attitude x_{n+1}."""
    return n


def rate_slice(n: int) -> slice:
    """The rates (xd_1..xd_{n+1}) within x."""
    return slice(n + 1, 2 * (n + 1))


def deviation_index(n: int) -> list[int]:
    """Indices of (x_n, x_{n+1}, xd_n, xd_{n+1}): where the dissertation's initial deviation
    w(0) = (w_n, w_{n+1}, wd_n, wd_{n+1}) goes on an order-n plant (the last cable segment and the
    vehicle; for n = 1 the whole state)."""
    return [n - 1, n, 2 * n, 2 * n + 1]


def with_deviation(x: np.ndarray, n: int, w0) -> np.ndarray:
    """x plus w0 (4,) [rad, rad/s] on (x_n, x_{n+1}, xd_n, xd_{n+1})."""
    out = np.array(x, float)
    out[deviation_index(n)] += np.asarray(w0, float)
    return out
