"""Linearisation and the linear designs: LQ, Lyapunov P, LQI, Kalman filter, high-gain observer gain.

The names are imported here, not on first use: three of them (design, lq, kalman) are also submodules' names, and
a lazy package attribute is replaced by the submodule as soon as anything imports tuvgen.control.design (or .lq,
.kalman), after which ``from tuvgen.control import design`` gave the module (found by the whole suite, in one
order of tests). SciPy stays unimported until a design is solved (lq.py, kalman.py import it on first use)."""
from tuvgen.control.design import Design, design
from tuvgen.control.hgo import hgo_gain
from tuvgen.control.kalman import kalman
from tuvgen.control.linearization import Linearization, linearize
from tuvgen.control.lq import lq, lqi, lyapunov_P

__all__ = ["Design", "design", "Linearization", "linearize", "lq", "lqi", "lyapunov_P", "kalman", "hgo_gain"]
