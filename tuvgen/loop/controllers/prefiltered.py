"""Two-degree-of-freedom gain-scheduled LQI: the scheduled law with its depth reference shaped inside the law
(beyond the dissertation; issue 23).

Why. Controller A, and the gain-scheduled LQI (gs-hgo) with it, stop descending at 28 m of the 38 m the ramp study
asks for on C2, and not for want of equilibria or valid gains: C2 has equilibria within the wing limit to
88.205 m, gs-hgo's gains there are the LQI designed there, and both A and gs-hgo descend the whole 38 m when
each of the staircase's 2 m steps is ramped over its 20 s instead (a continuous 0.1 m/s reference; peak attitude
4.3 and 4.6 deg). What ends them is the step: the reference enters the LQI through its integrator only, and each
2 m step kicks the attitude to 18-21 deg and swings the tail wing below its equilibrium by 10 deg at 52 m, by
26 deg at 78 m, where it touches the -30 deg limit; on the step to 80.205 m it stays there, both wings saturate
and the attitude leaves (55 deg at 302 s).

The law. gs-hgo's velocity-form law (tuvgen.loop.controllers.gain_scheduled, Kaminer et al. 1995) fed with a
shaped depth reference r_f instead of r1(t): a critically damped second-order filter with a rate limit (a
reference governor on the sink and rise rates the wings can carry),

    r_f'' = 2 w (sat(w/2 (r1(t) - r_f), -RATE_UP, RATE_DOWN) - r_f'),        w = 1 / TAU_PREFILTER,

which while w/2 |r1 - r_f| is inside the limits is exactly the linear filter r_f'' = w^2 (r1 - r_f) - 2 w r_f'
(double pole at -w), and for a larger step lets r_f travel at the limit (depth positive down: RATE_DOWN
deeper). The schedule follows r_f (its own smooth state, so dK_x/dt = dK_x/dsigma r_f' exactly: gs-hgo's
separate 5 s schedule filter is not needed). The attitude reference passes unfiltered (0 in every study).
The feedback is gs-hgo's, unchanged: the filter is driven by r1(t) alone, nothing of the plant, the observer
or the integrator enters it, so at every equilibrium the loop's linearisation is block triangular, the LQI
designed there beside the filter's double pole, and at sea under a constant reference the loop is gs-hgo's
(at its design depth, controller A's). u does not depend on r (bumpless).

The constants (C2, measured with the ramp study's runs; tuvgen.studies.track's descending staircase, 2 m every
20 s, is a pace of 0.1 m/s, the ascending one 5 m every 20 s, 0.25 m/s):
- RATE_DOWN = 0.1 m/s, the staircase's own pace: the sink rate the wings carry at the deep end. Sinking at a
  steady rate takes the tail wing beyond its equilibrium, and at 88.205 m u* = (-23.6, -16.0) deg already: on
  the 38 m staircase the tail wing's lowest is -20.0 deg at 0.1 m/s, -21.4 at 0.15, -27.4 at 0.2 (and A or
  gs-hgo on 0.2 m/s ramps saturate both wings at 87.4 m); 0.05 m/s cannot keep the pace (not settled at T).
- RATE_UP = 0.25 m/s, the ascending staircase's pace (rising is cheaper: peak attitude 3.3 deg on the 45 m
  ascent; 5.5 deg at 0.5 m/s).
- TAU_PREFILTER = 5 s. Steps above 2 RATE_DOWN TAU = 1 m travel at the limit, so TAU hardly sets a 2 m step's
  attitude (1.44, 1.36, 1.29, 1.18 deg at 50 m for TAU = 2, 3, 5, 8 s; A: 18 deg) but sets how it ends: within
  2 cm after 27, 31, 40, 56 s, and the tail wing's lowest on the 38 m staircase -22.8, -21.8, -20.0, -17.9 deg.
  5 s keeps 10 deg of tail wing at the deep end and settles a step within two of the staircase's.
A linear filter alone (no rate limit, TAU 5 s) also descends the 38 m staircase (peak attitude 5.6 deg) but a
step's rate grows with its size (peak 0.15 m/s per 2 m): one 38 m step (50.205 -> 88.205 m) leaves the attitude
limit at 26 s, and one 45 m step up at 24 s, where this law travels both (peak 3.7, 3.3 deg).

Registered: gs2-hgo (high-gain observer) and gs2-kalman (gs-kalman's scheduled Kalman filter).
"""
from __future__ import annotations

import casadi as ca
import numpy as np

from tuvgen.control import schedule as _schedule
from tuvgen.loop.controllers.gain_scheduled import ScheduledKalman, ScheduledLQI
from tuvgen.loop.controllers.registry import Controller, reference, register
from tuvgen.loop.observers import HighGainObserver
from tuvgen.model.params import INDEX

TAU_PREFILTER = 5.0  # [s] the reference filter's double pole at -1/TAU (module docstring)
RATE_DOWN = 0.1      # [m/s] the shaped depth reference's largest sink rate (module docstring)
RATE_UP = 0.25       # [m/s] its largest rise rate (module docstring)


def prefilter_rhs(r1, s, v, tau=TAU_PREFILTER, rate_down=RATE_DOWN, rate_up=RATE_UP):
    """(r_f', r_f'') of the rate-limited critically damped reference filter: r1 the depth reference [m],
    s = r_f and v = r_f' its state [m, m/s] (numbers or SX), tau [s], the largest sink and rise rates
    rate_down, rate_up [m/s] (depth is positive down: r_f' within [-rate_up, rate_down])."""
    w = 1.0 / tau
    want = 0.5 * w * (r1 - s)
    sym = any(isinstance(a, (ca.SX, ca.MX)) for a in (r1, s, v))
    mn, mx = (ca.fmin, ca.fmax) if sym else (np.minimum, np.maximum)
    return v, 2.0 * w * (mn(mx(want, -rate_up), rate_down) - v)


class PrefilteredScheduledLQI(ScheduledLQI):
    """gs-hgo's law fed with the shaped reference (module docstring); state (eta (2) [rad], r_f - y1* [m],
    r_f' [m/s]), zero at the start (r_f at the design depth, at rest) and after a reset."""

    name = "gain-scheduled LQI with a reference prefilter"
    size = 4

    def provenance(self, data: dict) -> list[str]:
        d, v = np.asarray(data["gs_depths"]), np.asarray(data["gs_v0"])
        return ["  two-degree-of-freedom gain-scheduled LQI, velocity form: u = u* + eta - K_x(r_f) (x_hat - x*),",
                "  eta += h (dK_x/dr_f r_f' (x_hat - x*) - K_e(r_f) ((r_f, r2) - y)),",
                (f"  r_f the shaped depth reference: r_f'' = 2 w (sat(w/2 (r1 - r_f), -{RATE_UP:g}, {RATE_DOWN:g} m/s) - r_f'), "
                 f"w = 1/{TAU_PREFILTER:g} s"),
                "  (state: eta, r_f - y1*, r_f'; each advanced by h times its derivative once per sample);",
                f"  K_I(r_f) interpolated (hat functions) from the LQI designs at depths {', '.join(f'{x:.6g}' for x in d)} m",
                (f"  x towing speeds {', '.join(f'{x:g}' for x in v)} m/s (the design's v0 here: no speed input), "
                 f"baked in as constants ({d.size * v.size} nodes x {_schedule.NODE_SIZE} numbers, "
                 "tuvgen.control.schedule)")]

    @staticmethod
    def _shaped(xl, ctx):
        """(r_f (2,) the shaped reference [m, rad], r_f' [m/s], r_f'' [m/s^2])."""
        C = ctx.C
        r = reference(C, ctx.t)
        s = C["y_star"][0] + xl[2]
        sd, vd = prefilter_rhs(r[0], s, xl[3])
        return ca.vertcat(s, r[1]), sd, vd

    def _gains(self, xl, ctx):
        """(K_I(r_f) (2, 6), dK_x/dt (2, 4) along the schedule: dK_x/dr_f r_f' + dK_x/dv0 v0', r_f')."""
        C = ctx.C
        sd, v0 = ca.SX.sym("sd"), ca.SX.sym("v0")
        K = _schedule.interpolate(C["gs_table"], C["gs_depths"], C["gs_v0"], sd, v0)["K_I"]
        Kx = ca.vec(K[:, 0:4])
        depth = C["y_star"][0] + xl[2]
        v0_now, v0_dot = ctx.pp_t[INDEX["v0"]], ctx.pp_t[INDEX["v0dot"]]
        K_now, dKs, dKv = ca.substitute([K, ca.jacobian(Kx, sd), ca.jacobian(Kx, v0)], [sd, v0], [depth, v0_now])
        dK = ca.reshape(dKs * xl[3] + dKv * v0_dot, 2, 4)
        return K_now, dK, xl[3]

    def derivative(self, xl, ctx):
        C = ctx.C
        K, dK, _ = self._gains(xl, ctx)
        r_f, sd, vd = self._shaped(xl, ctx)
        eta_dot = ca.mtimes(dK, ctx.x_hat - C["x_star"]) - ca.mtimes(K[:, 4:6], r_f - ctx.y)
        return ca.vertcat(eta_dot, sd, vd)

    def reference_time(self, depth_from: float, depth_to: float) -> float:
        """[s] the traverse at the rate limit from depth_from to depth_to [m] (RATE_DOWN deeper, RATE_UP up)."""
        dd = float(depth_to) - float(depth_from)
        return dd / RATE_DOWN if dd > 0 else -dd / RATE_UP

    def closed_loop_eigs(self, design) -> np.ndarray:
        return np.r_[design.eig_AI_BKI, -1.0 / TAU_PREFILTER, -1.0 / TAU_PREFILTER]  # the filter's double pole


register(Controller("gs2-hgo", "two-degree-of-freedom gain-scheduled LQI with the high-gain observer",
                    HighGainObserver(), PrefilteredScheduledLQI()))
register(Controller("gs2-kalman", "two-degree-of-freedom gain-scheduled LQI with a scheduled Kalman filter",
                    ScheduledKalman(), PrefilteredScheduledLQI()))
