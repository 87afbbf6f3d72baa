"""A CasADi function called through a buffer in the right-hand side of a SciPy reference (issue 24).

A plain call f(x, ...) converts every numpy argument to a DM and every result back (~60 us at n = 1, more than
the function itself); a DOP853 reference at rtol 1e-10 calls its right-hand side tens of thousands of times.
Function.buffer() binds numpy arrays to the function's inputs and outputs once: the same function (compiled or
CasADi's virtual machine) evaluated on the same numbers, ~1 us of overhead a call.
"""
from __future__ import annotations

import numpy as np


def buffered(f, *args, out: int = 0):
    """g(*vary) -> f(*args with each None replaced by the next of vary)[out], a new 1-D array. The arrays bound
    to the buffer (the fixed arguments copied, as float64) live as long as g."""
    buf, trigger = f.buffer()
    bound = [np.zeros(f.nnz_in(i)) if a is None else np.array(a, float).ravel(order="F") for i, a in enumerate(args)]
    vary = [b for a, b in zip(args, bound) if a is None]
    res = np.zeros(f.nnz_out(out))
    for i, b in enumerate(bound):
        buf.set_arg(i, memoryview(b))
    buf.set_res(out, memoryview(res))

    def g(*values):
        for b, v in zip(vary, values):
            b[:] = v
        trigger()
        return res.copy()
    g.bound = (buf, bound, res)
    return g
