"""One place for the defaults of the dissertation's designs and studies (SI and radians).

The command-line help, the designs, the loop, the studies and the success criterion text all read
these; change one here and every tool follows. Degrees appear only in the *_DEG names, which exist
for the command-line edge.
"""
from __future__ import annotations

import math
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import numpy as np

# ---- actuators and the success criterion
WING_LIMIT_DEG = 30.0                      # saturation of the total wing angle u* + v [deg]
WING_LIMIT = math.radians(WING_LIMIT_DEG)  # [rad]
ATTITUDE_LIMIT_DEG = 45.0                  # a run fails once |attitude| exceeds this [deg]
ATTITUDE_LIMIT = math.radians(ATTITUDE_LIMIT_DEG)
CONVERGENCE_TOL = 1e-4                     # max|x(T) - x_eq| for success (rad, rad/s)
HORIZON_MIN = 300.0                        # T = max(HORIZON_MIN, HORIZON_TIME_CONSTANTS / |slowest pole|) [s]
HORIZON_TIME_CONSTANTS = 20.0

# ---- design point: the n = 1 cable angle of the central equilibrium point (x1* = -60 deg)
CEP_CABLE_ANGLE = math.radians(-60.0)

# ---- design weights (control.md; SI / rad units, README model notes)
# (numpy is imported inside: the command-line tools set BLAS threads before numpy loads)
def Q(nx: int = 4) -> "np.ndarray":
    """LQ state weight: identity (nx, nx)."""
    import numpy as np
    return np.eye(nx)


def R() -> "np.ndarray":
    """LQ input weight: identity (2, 2)."""
    import numpy as np
    return np.eye(2)


def Q_I(nx: int = 4) -> "np.ndarray":
    """LQI weight on (w, w_e): identity (nx + 2, nx + 2)."""
    import numpy as np
    return np.eye(nx + 2)


def R_I() -> "np.ndarray":
    """LQI input weight diag(40, 1)."""
    import numpy as np
    return np.diag([40.0, 1.0])


def Q_L() -> "np.ndarray":
    """Kalman process-noise intensity on the input channels (G = B): identity (2, 2)."""
    import numpy as np
    return np.eye(2)


def R_L() -> "np.ndarray":
    """Kalman measurement-noise intensity: identity (2, 2)."""
    import numpy as np
    return np.eye(2)


HGO_EPS = 0.01    # high-gain observer epsilon
HGO_ALPHA1 = 1.4  # alpha1, alpha2: error poles -70 +- 71.414i (each twice) at eps = 0.01
HGO_ALPHA2 = 1.0

# ---- integration: the adaptive engine (tuvgen/loop/native/adaptive.c), the default
METHOD = "rodasp"       # rodasp | rodas4 | dp5 | tsit5 (error-controlled) | rk4 (the fixed-step engine below).
                        #   RODASP, not Rodas4 (issue 24): the same 6 stages, 0.43-0.6x the steps under the high-gain
                        #   observer (BENCHMARKS_STIFF.md, "RODASP"), still 7-27x more accurate than CVODES at these
                        #   tolerances
RTOL = 1e-6             # relative and absolute error tolerances per step (rad, rad/s, states of the loop):
ATOL = 1e-8             #   every published outcome holds at these (BENCHMARKS_SIM.md, tests/test_engine.py)
HMIN = 1e-6             # a step this small is accepted whatever its error [s] (the observer model's atan jumps
                        #   where the estimated flow reverses: stepping over beats chattering on it)
MAX_STEPS = 10_000_000  # attempted steps of one run before it is an integrator failure

# ---- integration (RK4 engine, --method rk4)
STEP = 0.005            # RK4 step [s]
STEP_OBSERVER_START = 0.001  # finer step of the observer loops for the first OBSERVER_START_S (peaking)
OBSERVER_START_S = 1.0
SAMPLE = 0.02           # spacing of stored samples [s]
CHUNK_SAMPLES = 50      # samples per compiled chunk (1 s): the grid of schedules and early exit
PREDICT_RADIUS = 2e-2   # studies: linear tail once this close (rad, rad/s) to the end equilibrium
HORIZON_MAX = 1e6       # refuse longer horizons [s] (50 million RK4 steps)

# ---- towing-speed profiles of the robustness study (chapter 7.2): (v0a, v0b [m/s], t1, t2 [s])
V0_PROFILES = {"none": None, "a": (4.0, 2.0, 20.0, 30.0), "b": (4.0, 6.0, 20.0, 30.0)}

# ---- the Monte-Carlo study at sea (python -m tuvgen.montecarlo): its own engine accuracy. At sea the runs'
# steps are accuracy-limited (they fall as atol^-1/4): at RTOL / ATOL above controller A takes ~140k Rodas4
# steps a 300 s run (n = 1), ~12k at these. Measured against a tight run (rtol 1e-7, atol 1e-9) on C2, n = 1,
# Hs 2 m, current 0.3 m/s, 8 runs of 300 s (BENCHMARKS_SCALE.md): controller A's wing rate RMS (the most
# sensitive metric: its high-gain observer amplifies the integration error) within 8e-4, every other metric
# within 2e-5; controller B within 1.2e-4 (tests/test_montecarlo.py; README, 'Monte-Carlo at sea'). Since the
# steps cross the heave's nodes instead of landing on each (native/adaptive.c), 2e-3 takes A's steps of 3e-3
# with landing (12.3k against 12.1k) at 0.6x its rate error (3e-3 without landing: 3.0e-3, the test's limit),
# and B 0.71x of its steps. RODASP (issue 24; Rodas4's scheme with Steinebach's coefficients) at 1e-3 / 1e-5
# takes 0.40-0.42x A's Rodas4 steps at 2e-3 with A's rate error no larger (3.1e-4 - 7.2e-4 against 6.7e-4 -
# 8.1e-4, Hs 1-4 m), 0.79-0.87x B's, every other metric within 3.9e-4 (BENCHMARKS_STIFF.md, "At sea")
MC_METHOD = "rodasp"
MC_RTOL = 1e-3
MC_ATOL = 1e-5


def weights_text(weights: dict) -> str:
    """'Q = I, R = I' style description of the weights a design was made with (diagonals shown)."""
    import numpy as np

    def one(name, M):
        M = np.asarray(M, float)
        if np.allclose(M, np.eye(M.shape[0])):
            return f"{name} = I"
        if np.allclose(M, np.diag(np.diag(M))):
            return f"{name} = diag({', '.join(f'{v:g}' for v in np.diag(M))})"
        return f"{name} = {M.tolist()}"
    return ", ".join(one(k, v) for k, v in weights.items())
