"""The high-gain observer of controller A (control.md, "High-gain observer")."""
from __future__ import annotations

import casadi as ca
import numpy as np

from tuvgen.loop.observers.base import LoopContext, Observer


class HighGainObserver(Observer):
    """z_hat' = A_z z_hat + B_z phi1(T1^-1 z_hat, u) + Gamma (y - C_z z_hat), x_hat = T1^-1(z_hat).

    z = (y1, y2, y1dot, y2dot) in the Brunovsky coordinates of the n = 1 model; phi1 is the n = 1
    model's and is fed the input actually applied (after saturation; the unclipped input makes the
    loop fail at once). Starts at the CEP, z_hat(0) = (depth*, 0, 0, 0). Its error poles
    (-70 +- 71i at eps = 0.01) peak in the first ~0.4 s: fine_start."""

    name = "high-gain observer"
    size = 4
    fine_start = True
    needs = ("Gamma", "y_star")

    def initial(self, data: dict) -> np.ndarray:
        return np.array([data["y_star"][0], 0.0, 0.0, 0.0])

    def estimate(self, xo, ctx: LoopContext):
        return ctx.ctrl["Tinv"](xo, ctx.pc)

    def derivative(self, xo, x_hat, u, ctx: LoopContext):
        _, _, phi = ctx.ctrl["lie"](x_hat, u, ctx.pc)
        return ca.vertcat(xo[2:4], phi) + ca.mtimes(ctx.C["Gamma"], ctx.y - xo[:2])
