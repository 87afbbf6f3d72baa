"""How a run is integrated: horizon, engine, tolerances, step, the slack rule, the stop rule and the finish."""
from __future__ import annotations

from dataclasses import dataclass

from tuvgen import defaults
from tuvgen.config.fields import choice, number, table
from tuvgen.errors import ParameterError


@dataclass(frozen=True)
class Integration:
    """T [s] the horizon (None: the design's, LoopSetup.T_default); method: rodasp | rodas4 | dp5 | tsit5 | rk4 (None:
    the engine's default); rtol, atol the error control of the adaptive methods (None: the engine's); h [s]
    the RK4 step (None: its default); on_slack: "stop" | "continue" (tuvgen.loop.simulate.ON_SLACK);
    stop_on_failure: end the run at the attitude limit; finish: "simulate" (to T) | "predict" (studies: the
    linear tail near the end equilibrium)."""

    T: float | None = None
    method: str | None = None
    rtol: float | None = None
    atol: float | None = None
    h: float | None = None
    on_slack: str = "continue"
    stop_on_failure: bool = False
    finish: str = "predict"

    def __post_init__(self):
        from tuvgen.loop.adaptive import METHODS
        from tuvgen.loop.simulate import ON_SLACK
        w = "Integration"
        if self.T is not None:
            object.__setattr__(self, "T", number(w, "T", self.T, lo=0, hi=defaults.HORIZON_MAX, lo_open=True,
                                                 unit="s"))
        if self.method is not None:
            choice(w, "method", self.method, [*METHODS, "rk4"])
        if self.method == "rk4" and (self.rtol is not None or self.atol is not None):
            raise ParameterError(f"{w}: rtol / atol set the error control of rodasp, rodas4, dp5 or tsit5; rk4 takes a fixed h")
        if self.h is not None and self.method not in (None, "rk4"):
            raise ParameterError(f"{w}: h is the step of method rk4; {self.method} chooses its own steps")
        if self.rtol is not None:
            object.__setattr__(self, "rtol", number(w, "rtol", self.rtol, lo=1e-14, hi=1, lo_open=True))
            if self.rtol >= 1:
                raise ParameterError(f"{w}.rtol must be below 1, got {self.rtol:g}")
        if self.atol is not None:
            object.__setattr__(self, "atol", number(w, "atol", self.atol, lo=0, hi=1, lo_open=True,
                                                    unit="rad, rad/s"))
        if self.h is not None:
            h = number(w, "h", self.h, lo=1e-5, hi=defaults.SAMPLE, unit="s")
            if abs(defaults.SAMPLE / h - round(defaults.SAMPLE / h)) > 1e-9:
                raise ParameterError(f"{w}.h = {h:g} s must divide the {defaults.SAMPLE:g} s sample spacing")
            object.__setattr__(self, "h", h)
        choice(w, "on_slack", self.on_slack, list(ON_SLACK))
        if not isinstance(self.stop_on_failure, bool):
            raise ParameterError(f"{w}.stop_on_failure must be true or false, got {self.stop_on_failure!r}")
        choice(w, "finish", self.finish, ["simulate", "predict"])

    def to_dict(self) -> dict:
        return {k: getattr(self, k) for k in ("T", "method", "rtol", "atol", "h", "on_slack", "stop_on_failure",
                                              "finish")}

    @staticmethod
    def from_dict(d: dict) -> "Integration":
        d = table("Integration", d, ("T", "method", "rtol", "atol", "h", "on_slack", "stop_on_failure", "finish"))
        return Integration(**d)
