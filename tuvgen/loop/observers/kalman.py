"""The steady-state Kalman filter of controller B, on the linearised n = 1 model."""
from __future__ import annotations

import casadi as ca

from tuvgen.loop.observers.base import LoopContext, Observer


class KalmanObserver(Observer):
    """w_hat' = A w_hat + B (u - u*) + L (y - y* - C w_hat), x_hat = x* + w_hat; starts at w_hat = 0.

    u is the input actually applied (after saturation)."""

    name = "Kalman filter"
    size = 4
    needs = ("A", "B", "C", "L", "x_star", "u_star", "y_star")

    def estimate(self, xo, ctx: LoopContext):
        return ctx.C["x_star"] + xo

    def derivative(self, xo, x_hat, u, ctx: LoopContext):
        C = ctx.C
        return (ca.mtimes(C["A"], xo) + ca.mtimes(C["B"], u - C["u_star"])
                + ca.mtimes(C["L"], ctx.y - C["y_star"] - ca.mtimes(C["C"], xo)))
