"""The wing servos: each wing a first-order lag with a rate limit and a position limit, as plant states.

    delta' = clip((clip(u_cmd, +-limit) - delta) / tau, +-rate_limit)      [rad/s]

u_cmd is the controller's held command [rad]; delta [rad] the wing angle the plant feels. The command is
clipped to the position limit first, so the lag never carries delta beyond it (delta starts at the
design's u*, inside the limit). The controller knows only its command (its observer is fed u_cmd).
"""
from __future__ import annotations

import casadi as ca

from tuvgen.loop.vectors import Layout

SERVO = Layout("servo", [("tau", ()), ("rate_limit", ()), ("limit", ())])
"""The servos' data in the compiled loop: tau [s], rate_limit [rad/s] (a large number: none), limit [rad]."""

NO_RATE_LIMIT = 1e6  # [rad/s] stands for 'no rate limit' in the compiled loop (inf would be fine in C, not in JSON)


def servo_rate(delta, u_cmd, S: dict):
    """delta' (2,) [rad/s] of the two wing servos for the held command u_cmd (2,) [rad] (SX)."""
    lim, rate = S["limit"], S["rate_limit"]
    target = ca.fmin(ca.fmax(u_cmd, -lim), lim)
    return ca.fmin(ca.fmax((target - delta) / S["tau"], -rate), rate)


__all__ = ["NO_RATE_LIMIT", "SERVO", "servo_rate"]
