"""Linearisation and the linear designs: LQ, Lyapunov P, LQI, Kalman filter, high-gain observer gain."""
from tuvgen.control.design import Design, design
from tuvgen.control.hgo import hgo_gain
from tuvgen.control.kalman import kalman
from tuvgen.control.linearization import Linearization, linearize
from tuvgen.control.lq import lq, lqi, lyapunov_P

__all__ = ["Design", "design", "Linearization", "linearize", "lq", "lqi", "lyapunov_P", "kalman", "hgo_gain"]
