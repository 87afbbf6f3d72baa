"""Two-degree-of-freedom gain-scheduled LQI: the scheduled law with its depth reference shaped inside the law
(beyond the dissertation; issue 23).

Why. Controller A, and the gain-scheduled LQI (gs-hgo) with it, stop descending at 28 m of the 38 m the ramp study
asks for on C2, and not for want of equilibria or valid gains: C2 has equilibria within the wing limit to
88.205 m, gs-hgo's gains there are the LQI designed there, and both A and gs-hgo descend the whole 38 m when the
staircase's 2 m steps are replaced by a continuous 0.1 m/s ramp (the study's own runs with 20 s ramps,
tuvgen.studies.track). What ends them is the step: the reference enters the LQI through its integrator only,
and a 2 m step kicks the vehicle to 18 deg of attitude and the tail wing 10 deg from its equilibrium; below
78 m, where the tail's equilibrium is -3.7 deg and falling, that swing reaches the -30 deg limit and the
attitude leaves (measured: step 15, to 80.205 m, peak 55 deg).

The law. gs-hgo's velocity-form law (tuvgen.loop.controllers.gain_scheduled, Kaminer et al. 1995) fed with a
shaped depth reference r_f instead of r1(t): a critically damped second-order filter with a rate limit,

    r_f'' = 2 w (sat(w/2 (r1(t) - r_f), +-RATE_MAX) - r_f'),        w = 1 / TAU_PREFILTER,

which for |r1 - r_f| < 2 RATE_MAX / w is exactly the linear filter r_f'' = w^2 (r1 - r_f) - 2 w r_f' (double pole
at -w), and for a larger step lets r_f travel at RATE_MAX. The schedule follows r_f (its own smooth state,
so dK_x/dt = dK_x/dsigma r_f' exactly; gs-hgo's separate 5 s schedule filter is not needed). The attitude
reference passes unfiltered (it is 0 in every study). The feedback is gs-hgo's, unchanged: the filter is driven
by r1(t) alone, nothing of the plant, the observer or the integrator enters it, so at every equilibrium the
loop's linearisation from y to u is the LQI designed there (its eigenvalues are that LQI's plus the filter's
double pole) and at sea, with a constant reference, the loop is gs-hgo's. u does not depend on r (bumpless).

The constants (C2's measurements, tuvgen.studies.track's staircase, descending 2 m every 20 s):
- RATE_MAX = 0.1 m/s: the sink rate the wings can carry at the deep end. Descending at a constant rate needs the
  tail wing beyond its equilibrium; at 88.205 m (u* = (-23.6, -16.0) deg) the 0.1 m/s ramp takes it to -24.7 deg
  and 0.2 m/s saturates both wings (A and gs-hgo alike), so 0.1 m/s is the largest round rate with margin.
- TAU_PREFILTER = 5 s: a 2 m step's peak rate through the linear filter is 2 m / (e TAU) = 0.15 m/s, which the
  rate limit cuts to 0.1 m/s (2 RATE_MAX TAU = 1 m: any step above 1 m travels at the limit); the filter settles
  a 2 m step to 1 % in 33 s and the staircase's 20 s steps are followed with a lag near RATE_MAX * 2 TAU = 1 m.
  A shorter TAU makes the linear filter for small steps (and the attitude transient at the start and end of a
  traverse) sharper; a longer one adds lag.
  The attitude excursion it leaves on a 2 m step: 1.6 deg at 50 m (A: 18 deg), tests/test_controllers_new.py.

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

    def closed_loop_eigs(self, design) -> np.ndarray:
        return np.r_[design.eig_AI_BKI, -1.0 / TAU_PREFILTER, -1.0 / TAU_PREFILTER]  # the filter's double pole


register(Controller("gs2-hgo", "two-degree-of-freedom gain-scheduled LQI with the high-gain observer",
                    HighGainObserver(), PrefilteredScheduledLQI()))
register(Controller("gs2-kalman", "two-degree-of-freedom gain-scheduled LQI with a scheduled Kalman filter",
                    ScheduledKalman(), PrefilteredScheduledLQI()))
