"""Linearisation and the linear designs: LQ, Lyapunov P, LQI, Kalman filter, high-gain observer gain.

The names below load on first use (``from tuvgen.control import design`` works as before): importing a submodule
such as tuvgen.control.linearising then costs only that module, not SciPy's solvers."""
from importlib import import_module

_API = {"Design": "design", "design": "design", "hgo_gain": "hgo", "kalman": "kalman", "Linearization": "linearization",
        "linearize": "linearization", "lq": "lq", "lqi": "lq", "lyapunov_P": "lq"}

__all__ = ["Design", "design", "Linearization", "linearize", "lq", "lqi", "lyapunov_P", "kalman", "hgo_gain"]


def __getattr__(name):
    if name in _API:
        value = getattr(import_module(f"tuvgen.control.{_API[name]}"), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'tuvgen.control' has no attribute {name!r}")


def __dir__():
    return sorted(__all__)
