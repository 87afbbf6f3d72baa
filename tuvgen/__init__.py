"""tuvgen: dynamics and control of towed underwater vehicles, from a symbolic model to compiled code.

Every matrix tuvgen factors is at most 16 x 16, where a multi-threaded BLAS only costs: its threads
compete with ours (batches of runs on both cores) and made Table 5.1 take 77 s instead of 42 s.
So single-threaded BLAS is the default, unless the user has chosen otherwise; this takes effect when
tuvgen is imported before numpy (as in every `python -m tuvgen.*` command).
"""
import os as _os

for _v in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    _os.environ.setdefault(_v, "1")
