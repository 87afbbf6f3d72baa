"""The NMPC's real-time step compiled for the loops on this machine (issue 23 item 3, issue 24).

The exported step (tuvgen.hardware.nmpc_export: CasADi's C of the sqpmethod + DAQP step) is the same problem and
the same solver as the in-process one, and gives the same commands to the last bit (tests/test_nmpc.py); it
solves a warm sample ~3x faster than CasADi's solver called from Python (BENCHMARKS_NMPC.md: 9.6 against
33 ms mean at 10 Hz). So the NMPC loops (simulate, the studies, the hardware map, compare) solve with it
when a C compiler is there: its C is generated from the NMPC (seconds), kept in the compiled-code cache by
the hash of its text (tuvgen.model.ccache: the design, the weights, the bounds and the horizon are constants in
that text, so the key is the content) and compiled once at -O1 (NativeStep: -O0 first, -O1 behind it).
TUVGEN_NMPC_NATIVE=0 keeps the in-process solver (as does a missing compiler: then the runs are slower, not
different).
"""
from __future__ import annotations

import os

import casadi as ca
import numpy as np

OPT = "-O1"


class NativeStep:
    """The compiled step as a callable step(w0, p, lam_x0, lam_g0) -> (w, lam_x, lam_g, u) (nmpc_export's): the
    library the cache gave, and its optimised build once that is there (a first build is -O0, ~6 s against
    ~20-40 s at -O1, with the -O1 one behind it: tuvgen.model.ccache.compile_library); the -O0 code is ~1.5x
    slower a solve, the commands are the same."""

    CHECK_EVERY = 200  # solves between looks for the optimised library (a stat: nothing against a 10 ms solve)

    def __init__(self, lib, mpc):
        from tuvgen.hardware.nmpc_export import STEP_NAME
        from tuvgen.model.ccache import load_path
        self.lib, self.calls = lib, 0
        self.fn = ca.external(STEP_NAME, load_path(lib))
        # the problem's functions at a point: CasADi's solver in this process reports an evaluation that gave NaN
        # (NMPC.step then holds the command); the generated step does not (it returns its warm start, finite), so
        # the functions are evaluated here at the warm start and at the result
        self.check = ca.Function("nmpc_check", [mpc.nlp["x"], mpc.nlp["p"]], [mpc.nlp["f"], mpc.nlp["g"]])

    def __call__(self, w0, p, lam_x0, lam_g0):
        self.calls += 1
        if self.calls % self.CHECK_EVERY == 0:
            self._upgrade()
        out = self.fn(w0, p, lam_x0, lam_g0)
        if not all(np.all(np.isfinite(np.array(v))) for x in (w0, out[0]) for v in self.check(x, p)):
            return (ca.DM.nan(out[0].numel()),) + tuple(out[1:])  # NMPC.step: not finite, the command held
        return out

    def _upgrade(self):
        from tuvgen.hardware.nmpc_export import STEP_NAME
        from tuvgen.model.ccache import load_path, upgraded
        best = upgraded(self.lib)
        if best is not None:
            self.lib, self.fn = best, ca.external(STEP_NAME, load_path(best))


def native_step(mpc) -> NativeStep | None:
    """The compiled step of NMPC mpc, or None: no C compiler, an IPOPT NMPC (not exported), DAQP's library not
    in this CasADi, or TUVGEN_NMPC_NATIVE=0."""
    from tuvgen.hardware.nmpc_export import STEP_NAME, qp_link, step_code
    from tuvgen.model.ccache import cache_source, compile_library, compiler
    if os.environ.get("TUVGEN_NMPC_NATIVE", "1") == "0" or compiler() is None or mpc.opts.solver != "sqp":
        return None
    try:
        link = qp_link(mpc.opts.qp)
    except RuntimeError:
        return None  # DAQP's library is not in this CasADi: the in-process solver
    src = cache_source(f"{STEP_NAME}_{mpc.opts.qp}", step_code(mpc, with_header=False).dump())
    lib = compile_library(src, OPT, link=tuple(link))
    return NativeStep(lib, mpc)


__all__ = ["OPT", "NativeStep", "native_step"]
