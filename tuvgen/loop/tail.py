"""The linear tail of a run: once the loop is near its end equilibrium and nothing changes any more, its state at
the horizon T from the loop's exact linearisation there, instead of integrating to T (studies' finish
"predict").

It runs once per study run (Table 5.1: ~7 800 times), on 8 x 8 matrices where numpy's per-call overhead is the
cost. predict_tail (numpy: the reference, and RK4's tail): the time grid of the input check is made once per
horizon, the eigenbasis's condition number is decided by a bound from its inverse (exact: the SVD only where the
bound cannot decide), and the inverse then gives the modal coordinates. NativeTail (the adaptive engine's): the
same steps in one C call (native/tail.c), the GIL released. Issue 24, Table 5.1's 7 842 tails replayed on one
thread: 0.39 ms a tail before, 0.28 ms numpy, 0.08 ms C; every decision the same (BENCHMARKS_STUDIES.md)."""
from __future__ import annotations

import ctypes
import math
import threading

import numpy as np

from tuvgen import defaults
from tuvgen.loop.vectors import CONTROLLER_DATA
from tuvgen.model.state import state_size

NS_MAX = 32  # tail.c's fixed arrays (its NS_MAX): loop states and inputs
COND_MAX = 1e8  # an eigenbasis at least this ill-conditioned (2-norm) is near-defective: simulate on
_U_LIMIT = CONTROLLER_DATA.slice("u_limit").start
_GRIDS: dict = {}  # horizon h [s] -> the input check's time grid (a study's tails share a few horizons)
_GRIDS_LOCK = threading.Lock()


def time_grid(h: float) -> np.ndarray:
    """The input check's grid over the remaining horizon h [s]: 0, then 60 points geometric from min(10 ms, h/2)
    to h (ends at h exactly); cached by h (read-only)."""
    g = _GRIDS.get(h)
    if g is None:
        g = np.concatenate([[0.0], np.geomspace(min(0.01, h / 2), h, 60)])
        g.flags.writeable = False
        with _GRIDS_LOCK:
            if len(_GRIDS) >= 4096:  # a study's horizons are a few; anything else is bounded
                _GRIDS.clear()
            _GRIDS[h] = g
    return g


def near_defective(V: np.ndarray, Vi: np.ndarray) -> bool:
    """cond_2(V) >= COND_MAX, decided from V and its inverse Vi (both (m, m)): cond_1 = |V|_1 |Vi|_1 bounds
    cond_2 within a factor m either way (|A|_2 <= sqrt(m) |A|_1 and |A|_1 <= sqrt(m) |A|_2), so the SVD
    (np.linalg.cond) is needed only when cond_1 is within that factor of COND_MAX."""
    m = V.shape[0]
    c1 = float(np.abs(V).sum(axis=0).max()) * float(np.abs(Vi).sum(axis=0).max())
    if not math.isfinite(c1):
        return True
    if c1 * m < COND_MAX:
        return False
    if c1 >= COND_MAX * m:
        return True
    return bool(np.linalg.cond(V) >= COND_MAX)


def predict_tail(jac, du, n: int, s, t, args, T):
    """The loop state at T from s at t by the loop's exact linearisation about its equilibrium:
    s(T) = s_eq + expm(J (T - t)) (s - s_eq), with s_eq found by Newton from s and J the Jacobian
    of the compiled loop there: jac(s, t, *args) -> (J, sdot) and du(s, t, *args) -> (du/ds, u) the loop's
    compiled functions (tuvgen.loop.engine.Simulator's), n the plant order, args = (pp, pc, c, e) the run's
    parameters, controller data and environment, T [s] the horizon. The neglected terms are O(|s - s_eq|^2);
    tests compare this with the full simulation. None when Newton fails, J is not Hurwitz or its eigenbasis is near-defective
    (cond >= 1e8; then we simulate on)."""
    se = np.array(s, float)
    solve = np.linalg.solve
    for _ in range(10):
        J, f = (np.asarray(v) for v in jac(se, t, *args))  # J (ns, ns); a CFunction's arrays, the VM's DMs (RK4)
        f = f.ravel()
        # 1e-9: the residual stalls at ~1e-10 (rounding through the saturation and arccos clips);
        # its effect on x(T) is below 1e-9 / |slowest pole| ~ 1e-7, far under the 1e-4 criterion
        if np.abs(f).max() < 1e-9:
            break
        try:
            se = se - solve(J, f)
        except np.linalg.LinAlgError:
            return None
    else:
        return None
    nx = state_size(n)  # the equilibrium Newton found must be the plant's nearby one
    if np.abs(se[:nx] - s[:nx]).max() > 10 * defaults.PREDICT_RADIUS:
        return None
    lam, V = np.linalg.eig(J)  # s(tau) - s_eq = V exp(lam tau) V^-1 (s - s_eq)
    if lam.real.max() >= 0:  # unstable: simulate on
        return None
    try:
        Vi = np.linalg.inv(V)
    except np.linalg.LinAlgError:  # a singular basis: defective
        return None
    if near_defective(V, Vi):  # a near-defective basis: simulate on
        return None
    # the prediction is linear only if the wings stay off their limit along it: check the applied
    # input u(s) ~ u(s_eq) + Du (s - s_eq) on a time grid of the remaining horizon (90 % of the limit)
    Du, u_eq = (np.asarray(v) for v in du(se, t, *args))
    lim = 0.9 * float(np.asarray(args[2])[_U_LIMIT])
    taus = time_grid(max(T - t, 1e-9))
    a = Vi @ (s - se)  # the modal coordinates, on the whole grid at once
    ds = (np.exp(np.outer(taus, lam)) * a) @ V.T
    if np.abs(u_eq.ravel() + ds.real @ Du.T).max() > lim:
        return None
    # x(T) on the same eigenbasis: the grid's last point is T - t (scipy's expm of J (T - t) cost ~10 ms here)
    return {"t": float(t), "s_T": se + ds[-1].real, "s_eq": se}


class _TailModel(ctypes.Structure):  # tuv_tail_model in native/tail.c
    _fields_ = [("jac", ctypes.c_void_p), ("jac_sz", ctypes.c_longlong * 4), ("du", ctypes.c_void_p),
                ("du_sz", ctypes.c_longlong * 4), ("dgesv", ctypes.c_void_p), ("dgeev", ctypes.c_void_p),
                ("zgesv", ctypes.c_void_p), ("ns", ctypes.c_int), ("nx", ctypes.c_int), ("nu", ctypes.c_int)]


OUTCOMES = {1: "Newton failed", 2: "equilibrium too far", 3: "not Hurwitz", 4: "near-defective eigenbasis",
            5: "input limit on the way"}  # tail.c's refusals (0: predicted, 6: numpy decides, -1: error)
_LIB = None
_LIB_LOCK = threading.Lock()


_LAPACK: dict = {}


def _lapack() -> dict:
    """The addresses of LAPACK's dgesv, dgeev and zgesv as scipy.linalg.cython_lapack exports them (the LAPACK
    scipy loads), on first use: importing scipy.linalg is ~0.2-0.5 s, which a run that predicts no tail (and
    a cached design) never pays."""
    with _LIB_LOCK:
        if not _LAPACK:
            from scipy.linalg import cython_lapack
            get_name, get_ptr = ctypes.pythonapi.PyCapsule_GetName, ctypes.pythonapi.PyCapsule_GetPointer
            get_name.restype, get_name.argtypes = ctypes.c_char_p, [ctypes.py_object]
            get_ptr.restype, get_ptr.argtypes = ctypes.c_void_p, [ctypes.py_object, ctypes.c_char_p]
            for name in ("dgesv", "dgeev", "zgesv"):
                cap = cython_lapack.__pyx_capi__[name]
                _LAPACK[name] = get_ptr(cap, get_name(cap))
    return _LAPACK


def _library():
    """The compiled tail (native/tail.c; one library per source content, in the compiled-code cache)."""
    global _LIB
    with _LIB_LOCK:
        if _LIB is None:
            from importlib import resources

            from tuvgen.model.ccache import cache_source, compile_library, open_library
            text = resources.files("tuvgen.loop.native").joinpath("tail.c").read_text()
            lib = open_library(compile_library(cache_source("tuv_tail", text), "-O2"))
            vp, d = ctypes.c_void_p, ctypes.c_double
            lib.tuv_tail.restype = ctypes.c_int
            lib.tuv_tail.argtypes = [ctypes.POINTER(_TailModel), vp, d, vp, vp, vp, vp, vp, d, d, d, vp, ctypes.c_int,
                                     vp, vp]
            _LIB = lib
    return _LIB


class NativeTail:
    """predict_tail in one C call (native/tail.c: the same steps; LAPACK's dgesv, dgeev and zgesv as numpy calls
    them; ctypes releases the GIL), for the adaptive engine, whose compiled loop it shares.

    jac, du: the loop's compiled tuvgen.loop.cfunc.CFunctions, jac(s, t, pp, pc, c, e, de) -> (J, df/dt, sdot) and
    du(s, t, pp, pc, c, e) -> (du/ds, u); n the plant order; fallback: the numpy predict_tail's (jac, du) callables,
    which decide where tail.c hands back (a condition number the 1-norm bound cannot decide; non-finite values).
    tail.c is built (compiled-code cache) and LAPACK's pointers taken on the first tail; OSError there when there
    is no C compiler (the engine's own library needed one already)."""

    def __init__(self, jac, du, n: int, fallback):
        addr = lambda cf: ctypes.cast(cf._f, ctypes.c_void_p).value
        ns = jac.in_sizes[0]
        nu = du.out_shapes[1][0]
        self._m = _TailModel(addr(jac), (ctypes.c_longlong * 4)(*jac._sz), addr(du), (ctypes.c_longlong * 4)(*du._sz),
                             None, None, None, ns, state_size(n), nu)  # LAPACK's on the first call
        if not self.fits(jac, du):
            raise ValueError(f"the tail's functions do not fit tail.c (ns = {ns}, nu = {nu}, at most {NS_MAX})")
        self._keep = (jac, du)  # their libraries stay loaded while the pointers are used
        self._sizes = jac.in_sizes[:6]
        self._de = np.zeros(jac.in_sizes[6])  # a steady environment (the tail's): no signal rates
        self._fn, self.n = None, n  # tail.c's library on the first tail (a run that predicts none never builds it)
        self._fallback = fallback
        self.outcomes = None  # tests: a dict outcome -> count when set

    @staticmethod
    def fits(jac, du) -> bool:
        """Whether the loop of jac, du (CFunctions) fits tail.c's arrays (NS_MAX: 32 states and inputs)."""
        ns, nu = jac.in_sizes[0], du.out_shapes[1][0]
        return ns <= NS_MAX and nu <= NS_MAX and du.out_shapes[0] == (nu, ns) and jac.out_shapes[0] == (ns, ns)

    def __call__(self, s, t, pp, pc, c, e, T):
        """predict_tail(jac, du, n, s, t, (pp, pc, c, e), T), in C."""
        if self._fn is None:
            try:
                la = _lapack()
                self._m.dgesv, self._m.dgeev, self._m.zgesv = la["dgesv"], la["dgeev"], la["zgesv"]
                self._fn = _library().tuv_tail
            except (OSError, RuntimeError, KeyError, AttributeError) as exc:  # e.g. a compiler without C99 complex
                import warnings
                warnings.warn(f"the linear tail in C is unavailable ({exc}); numpy's is used (the same decisions, "
                              "slower)", stacklevel=2)
                self._fn = False
        if self._fn is False:
            return predict_tail(*self._fallback, self.n, s, t, (pp, pc, c, e), T)
        ins = [np.ascontiguousarray(v, float) for v in (s, pp, pc, c, e)]
        if [v.size for v in ins] != [self._sizes[i] for i in (0, 2, 3, 4, 5)]:
            raise ValueError(f"tail: input sizes {[v.size for v in ins]}, expected {self._sizes}")
        s_T, s_eq = np.empty(ins[0].size), np.empty(ins[0].size)
        lim = 0.9 * float(ins[3][_U_LIMIT])
        taus = time_grid(max(T - t, 1e-9))
        r = self._fn(ctypes.byref(self._m), ins[0].ctypes.data, float(t), ins[1].ctypes.data, ins[2].ctypes.data,
                     ins[3].ctypes.data, ins[4].ctypes.data, self._de.ctypes.data, 10 * defaults.PREDICT_RADIUS, lim,
                     COND_MAX, taus.ctypes.data, taus.size, s_T.ctypes.data, s_eq.ctypes.data)
        if self.outcomes is not None:
            self.outcomes[r] = self.outcomes.get(r, 0) + 1
        if r == 0:
            return {"t": float(t), "s_T": s_T, "s_eq": s_eq}
        if r in OUTCOMES:
            return None
        if r == 6:
            return predict_tail(*self._fallback, self.n, ins[0], t, (pp, pc, c, e), T)
        raise RuntimeError("tail.c: a loop function failed or the sizes do not fit")

