"""Call a CasADi-generated C function directly through ctypes (no CasADi in the call path).

Why: a call through ``casadi.external`` converts every argument to a DM and back (~200 us per call
measured on the simulation chunk, as much as 200 RK4 steps), and CasADi's "thread" map of an
external ran slower than serial here. ctypes releases the GIL for the duration of the foreign
call, so a thread pool of such calls runs the batch on both cores with numpy buffers passed by
pointer and no copies beyond the output arrays.

Only dense inputs and outputs are supported (all closed-loop functions are dense); the CasADi
calling convention is ``int f(const double** arg, double** res, casadi_int* iw, double* w, int mem)``
with work sizes from ``f_work``.
"""
from __future__ import annotations

import ctypes
import threading

import casadi as ca
import numpy as np

_int = ctypes.c_longlong  # casadi_int is long long in CasADi >= 3.5 generated code
_dp = ctypes.POINTER(ctypes.c_double)


def _signature(dll, name: str):
    """[(rows, cols, dense)] of the inputs and of the outputs of the generated function `name` in dll, read from
    its sparsity patterns (CasADi's compressed form: nrow, ncol, then 1 for a dense pattern, else colind...)."""
    out = []
    for side in ("in", "out"):
        count = getattr(dll, f"{name}_n_{side}")
        count.restype = _int
        pattern = getattr(dll, f"{name}_sparsity_{side}")
        pattern.restype, pattern.argtypes = ctypes.POINTER(_int), [_int]
        out.append([(int(sp[0]), int(sp[1]), int(sp[2]) == 1) for sp in (pattern(i) for i in range(count()))])
    return out


class CFunction:
    """A compiled CasADi function `name` in shared library `lib`, shapes taken from `fn` (the
    casadi.Function it was generated from) or, without it, from the library's own sparsity patterns (a library
    found by its recipe, tuvgen.model.recipes, without building fn). Thread-safe: each thread gets its own work
    arrays."""

    def __init__(self, lib: str, name: str, fn: ca.Function | None = None):
        from tuvgen.model.ccache import open_library
        self._dll = open_library(lib)  # the verified file of the compiled-code cache
        self.name = name
        self._f = getattr(self._dll, name)
        self._f.restype = ctypes.c_int
        # arg and res as arrays of addresses (void*: the same layout as double*, and an int address is assigned
        # ~10x faster than a ctypes pointer object: this call is on the studies' per-run path, predict_tail)
        self._f.argtypes = [ctypes.POINTER(ctypes.c_void_p), ctypes.POINTER(ctypes.c_void_p), ctypes.POINTER(_int), _dp,
                            ctypes.c_int]
        work = getattr(self._dll, f"{name}_work")
        work.restype = ctypes.c_int
        work.argtypes = [ctypes.POINTER(_int)] * 4
        sz = [_int() for _ in range(4)]
        if work(*[ctypes.byref(s) for s in sz]) != 0:
            raise RuntimeError(f"{name}_work failed")
        self._sz = [max(1, int(s.value)) for s in sz]
        if fn is None:
            ins, outs = _signature(self._dll, name)
        else:
            ins, outs = ([(f(i).size1(), f(i).size2(), f(i).is_dense()) for i in range(k)]
                         for f, k in ((fn.sparsity_in, fn.n_in()), (fn.sparsity_out, fn.n_out())))
        for side, sigs in (("input", ins), ("output", outs)):
            for i, (_, _, dense) in enumerate(sigs):
                if not dense:
                    raise ValueError(f"{name}: {side} {i} is sparse; CFunction needs dense inputs and outputs")
        self.in_sizes = [r * c for r, c, _ in ins]
        self.out_shapes = [(r, c) for r, c, _ in outs]
        self._local = threading.local()

    def _buffers(self):
        """This thread's work arrays, and its input and output arrays, whose addresses are set in arg and res
        once (taking an array's address, .ctypes.data, costs ~2 us: ten of them were most of a small call)."""
        b = getattr(self._local, "b", None)
        if b is None:
            n_arg, n_res, n_iw, n_w = self._sz
            arg, res = (ctypes.c_void_p * n_arg)(), (ctypes.c_void_p * n_res)()
            ins = [np.empty(k) for k in self.in_sizes]
            outs = [np.empty((c, r)) for r, c in self.out_shapes]  # column-major storage = transposed C order
            for i, a in enumerate(ins):
                arg[i] = a.ctypes.data
            for j, o in enumerate(outs):
                res[j] = o.ctypes.data
            b = (arg, res, (_int * n_iw)(), (ctypes.c_double * n_w)(), ins, outs)
            self._local.b = b
        return b

    def __call__(self, *args):
        """Dense float arrays in (each of nnz_in(i) elements, any shape, taken in column-major
        order as CasADi stores them); list of (size1, size2) arrays out (new arrays: the caller keeps them)."""
        arg, res, iw, w, ins, outs = self._buffers()
        for i, (a, k) in enumerate(zip(args, self.in_sizes)):
            buf = ins[i]
            if type(a) is float and k == 1:
                buf[0] = a
                continue
            if not (type(a) is np.ndarray and a.dtype == np.float64 and a.ndim == 1):
                a = np.asarray(a, dtype=np.float64)
                a = np.ascontiguousarray(a.T).ravel() if a.ndim == 2 else np.ascontiguousarray(a).ravel()
            if a.size != k:
                raise ValueError(f"{self.name}: input {i} has {a.size} elements, expected {k}")
            buf[:] = a
        if self._f(arg, res, iw, w, 0) != 0:
            raise RuntimeError(f"{self.name} returned an error")
        return [o.copy().T for o in outs]
