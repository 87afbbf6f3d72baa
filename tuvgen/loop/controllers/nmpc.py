"""Nonlinear model-predictive control (beyond the dissertation; issue 23, item 3): nmpc-hgo, nmpc-kalman.

The law is tuvgen.control.nmpc.NMPC (an optimisation solved every sample), which cannot be inlined in the
compiled SX loops: these controllers run only in their own sampled-data loop, tuvgen.hardware.nmpc_loop
(Python over samples at the NMPC's rate, the plant and the observer compiled between samples). Inside that
loop's compiled sample the law is a held command: its two states are the command's deviation from u* [rad],
written by the loop before each sample (derivative 0), so the observer is fed the command the plant gets.
The continuous engine refuses them (one line), as do the tools that have no sampled path (see NMPC_TOOLS).
nmpc-kalman's observer is the NMPC's own discrete extended Kalman filter (tuvgen.control.nmpc_estimator), run by
that loop in Python like the law: inside the compiled sample its estimate is held state the loop writes
(NMPCEstimate), so the record's x_hat is the estimate the law used; nmpc-hgo keeps the compiled high-gain observer.
"""
from __future__ import annotations

import casadi as ca
import numpy as np

from tuvgen.control.nmpc import NMPCOptions
from tuvgen.errors import ParameterError
from tuvgen.loop.controllers.registry import Controller, FeedbackLaw, register
from tuvgen.loop.observers import HighGainObserver, Observer

NMPC_TOOLS = ("simulate", "idmax", "track", "robustness", "montecarlo", "hardware", "compare", "export")
"""The tools that run an NMPC controller (through tuvgen.hardware.nmpc_loop); the others (roa: the continuous
engine's) refuse it."""


class NMPCLaw(FeedbackLaw):
    """The NMPC as seen by the compiled sample: v = xl, the held command's deviation from u* (the loop writes
    it), xl' = 0. Its real law is NMPC.step (tuvgen.control.nmpc), run by tuvgen.hardware.nmpc_loop."""

    name = "NMPC"
    size = 2
    integral = True  # the NMPC integrates r - y itself (in the loop, not in xl): references drive it
    needs = ("u_star", "u_limit", "r", "r_slope", "t_r0", "t_r1")
    sampled_only = True

    def __init__(self, opts: NMPCOptions | None = None):
        self.opts = opts or NMPCOptions()

    def input(self, x_hat, xl, ctx):
        if ctx.x is not None:  # the continuous loop (its context has the plant's state): no solver inside
            raise ParameterError(refusal("the continuous engine"))
        return xl

    def derivative(self, xl, ctx):
        return ca.SX.zeros(2)

    def closed_loop_eigs(self, design) -> np.ndarray:
        """The NMPC's linearisation at the design point: the discrete LQI loop of its weights and rate [1/s]."""
        from tuvgen.control.nmpc import discrete_lqi_eigs, scaled_weights
        Q, R = scaled_weights(design, self.opts)
        return discrete_lqi_eigs(design.lin.A, design.lin.B, design.lin.C, Q, R, self.opts.h)


class NMPCEstimate(Observer):
    """The NMPC's extended Kalman filter as seen by the compiled sample: x_hat = x* + xo, xo' = 0, xo written
    by the loop before each sample (tuvgen.hardware.nmpc_loop); the filter is NMPC.estimator
    (tuvgen.control.nmpc_estimator.NMPCEstimator)."""

    name = "extended Kalman filter (discrete, the NMPC's model)"
    size = 4
    needs = ("x_star",)
    held = True  # its estimate is computed outside the compiled sample

    def estimate(self, xo, ctx):
        return ctx.C["x_star"] + xo

    def derivative(self, xo, x_hat, u, ctx):
        return ca.SX.zeros(4)


def is_nmpc(controller) -> bool:
    """Whether the registered controller is an NMPC (runs only in tuvgen.hardware.nmpc_loop)."""
    from tuvgen.loop.controllers.registry import get
    return bool(getattr(get(controller).law, "sampled_only", False))


def refusal(where: str) -> str:
    """The one-line refusal of an NMPC controller by a tool or engine without its sampled loop."""
    return (f"the NMPC controllers (nmpc-hgo, nmpc-kalman) cannot run in {where} (a solver cannot be inlined in "
            f"the compiled loop); they run in: {', '.join(NMPC_TOOLS)}")


register(Controller("nmpc-hgo", "NMPC (sqpmethod + DAQP, real-time) with the high-gain observer", HighGainObserver(),
                    NMPCLaw()))
register(Controller("nmpc-kalman", "NMPC (sqpmethod + DAQP, real-time) with its discrete extended Kalman filter",
                    NMPCEstimate(), NMPCLaw()))
