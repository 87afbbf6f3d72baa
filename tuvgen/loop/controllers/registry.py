"""The controller registry: a controller is an observer plus a feedback law, registered by name.

The loop builder, the simulator, the studies and the CLI ask the registry (never test a name
string). Adding a controller is one new file in tuvgen/loop/controllers/ that calls register(),
plus its import in tuvgen/loop/controllers/__init__.py.
"""
from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np

from tuvgen.errors import ParameterError
from tuvgen.loop.observers.base import LoopContext, Observer


class FeedbackLaw:
    """v = law(x_hat, law state); size states of its own (the LQI integrator)."""

    name = "law"
    size = 0
    integral = False  # has an integrator that a reference schedule drives and a switch may reset
    needs: tuple = ()

    def input(self, x_hat, xl, ctx: LoopContext):
        """The deviation v from the design's u* (before saturation)."""
        raise NotImplementedError

    def derivative(self, xl, ctx: LoopContext):
        return ca.SX(0, 1)

    def data(self, design) -> dict:
        """The law's own pieces of the controller data beyond the dissertation's (none by default)."""
        return {}

    def provenance(self, data: dict) -> list[str] | None:
        """Lines for the exported header naming the law and its baked-in numbers (None: the LQ / LQI text)."""
        return None

    def closed_loop_eigs(self, design) -> np.ndarray:
        """The design's closed-loop eigenvalues that set the run horizon [1/s]."""
        raise NotImplementedError

    def reference_time(self, depth_from: float, depth_to: float) -> float:
        """[s] the time the law itself takes to carry its reference from depth_from to depth_to [m] (a
        rate-limited reference), added to the horizon of a reference change; 0 for a law that takes r as given."""
        return 0.0


class LQ(FeedbackLaw):
    """v = -K (x_hat - x*)."""

    name = "LQ"
    needs = ("K", "x_star")

    def input(self, x_hat, xl, ctx):
        return -ca.mtimes(ctx.C["K"], x_hat - ctx.C["x_star"])

    def closed_loop_eigs(self, design):
        return design.eig_A_BK


class LQI(FeedbackLaw):
    """v = -K_I (x_hat - x*, w_e), w_e' = r(t) - y (the LQI integrates r - y: Reading 9)."""

    name = "LQI"
    size = 2
    integral = True
    needs = ("K_I", "x_star", "r", "r_slope", "t_r0", "t_r1")

    def input(self, x_hat, xl, ctx):
        return -ca.mtimes(ctx.C["K_I"], ca.vertcat(x_hat - ctx.C["x_star"], xl))

    def derivative(self, xl, ctx):
        return reference(ctx.C, ctx.t) - ctx.y

    def closed_loop_eigs(self, design):
        return design.eig_AI_BKI


def reference(C: dict, t):
    """LQI reference at time t: (depth [m], attitude [rad]) = r + (r_slope clip(t - t_r0, 0, t_r1 - t_r0), 0)."""
    ramp = ca.fmin(ca.fmax(t - C["t_r0"], 0), ca.fmax(C["t_r1"] - C["t_r0"], 0))
    return C["r"] + ca.vertcat(C["r_slope"] * ramp, 0)


@dataclass(frozen=True)
class Controller:
    """A registered controller: name (CLI and results), label (people), observer, feedback law."""

    name: str
    label: str
    observer: Observer
    law: FeedbackLaw

    @property
    def extra_states(self) -> int:
        """Loop states beyond the plant's: observer, then law."""
        return self.observer.size + self.law.size

    def initial(self, data: dict) -> np.ndarray:
        """Observer and law states at t = 0 (observer at the CEP, integrator at 0)."""
        return np.concatenate([self.observer.initial(data), np.zeros(self.law.size)])


REGISTRY: dict[str, Controller] = {}


def register(ctrl: Controller) -> Controller:
    if ctrl.name in REGISTRY:
        raise ValueError(f"controller {ctrl.name!r} registered twice")
    REGISTRY[ctrl.name] = ctrl
    return ctrl


def get(name) -> Controller:
    """The registered controller `name` (a Controller passes through), or a ParameterError listing them."""
    if isinstance(name, Controller):
        return name
    try:
        return REGISTRY[name]
    except (KeyError, TypeError):
        raise ParameterError(f"unknown controller {name!r}; known: {', '.join(REGISTRY)}") from None


def names() -> list[str]:
    return list(REGISTRY)
