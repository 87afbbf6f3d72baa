"""No observer: the controller reads the plant state (state feedback)."""
from __future__ import annotations

from tuvgen.loop.observers.base import LoopContext, Observer


class StateMeasurement(Observer):
    """x_hat = x for an n = 1 plant; for n > 1 the n = 1 state equivalent to the plant's measured
    (y, y_dot), T1^-1(T_n(x)) ("equivalent state feedback": an order-n plant has no n = 1 state)."""

    name = "state"
    size = 0

    def estimate(self, xo, ctx: LoopContext):
        if ctx.n == 1:
            return ctx.x
        return ctx.ctrl["Tinv"](ctx.plant["T"](ctx.x, ctx.pp_t), ctx.pc)
