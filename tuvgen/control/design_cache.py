"""The design's solutions kept on disk: a cached run reads its gains instead of solving the Riccati and Lyapunov
equations again (and so never imports SciPy, ~0.2 s of a process's start).

One file per content: its key is a hash of the inputs of the solves (A, B, C of the n = 1 linearisation, which the
vehicle's parameters and the design depth determine, and the six weight matrices, every value's bytes), of the
solver code (tuvgen/control/lq.py, kalman.py, design.py, this file) and of the NumPy and SciPy versions; the file
holds K, S, P, K_I and L as float64 bytes, read back bit for bit, and the SHA-256 of its key and values. A file
that is missing, unreadable, of the wrong size or checksum is solved again and rewritten; the cache folder is tuvgen's ($TUVGEN_CACHE, tuvgen.model.ccache).
"""
from __future__ import annotations

import hashlib
from importlib import util
from pathlib import Path

import numpy as np

_CODE: list = []


def _code() -> bytes:
    """The solver code and the library versions that decide the solutions' bits (read once a process)."""
    if not _CODE:
        here = Path(__file__).resolve().parent
        h = hashlib.sha256()
        for name in ("lq.py", "kalman.py", "design.py", "design_cache.py"):
            h.update((here / name).read_bytes())
        h.update(np.__version__.encode())
        spec = util.find_spec("scipy")  # SciPy's version without importing it: its version file's text
        for loc in (spec.submodule_search_locations or []) if spec else []:
            f = Path(loc) / "version.py"
            if f.is_file():
                h.update(f.read_bytes())
        _CODE.append(h.digest())
    return _CODE[0]


def key(A, B, C, weights: dict) -> str:
    """The content key of one design's solves: A (nx, nx), B (nx, 2), C (2, nx) and the weights {Q, R, Q_I, R_I,
    Q_l, R_l}."""
    h = hashlib.sha256(_code())
    for M in (A, B, C, *(weights[k] for k in ("Q", "R", "Q_I", "R_I", "Q_l", "R_l"))):
        M = np.ascontiguousarray(M, float)
        h.update(repr(M.shape).encode())
        h.update(M.tobytes())
    return h.hexdigest()[:32]


def _shapes(nx: int) -> list:
    return [(2, nx), (nx, nx), (nx, nx), (2, nx + 2), (nx, 2)]  # K, S, P, K_I, L


def _path(k: str) -> Path:
    from tuvgen.model.ccache import cache_dir
    return cache_dir() / f"design-{k}.bin"


def _check(k: str, data: bytes) -> bytes:
    """The SHA-256 of a file's key and values, stored after them (a truncated or damaged file is not read)."""
    return hashlib.sha256(k.encode() + b"|" + data).digest()


def read(k: str, nx: int):
    """(K, S, P, K_I, L) of key k, or None (not cached, unreadable, or a file of the wrong size or checksum)."""
    from tuvgen.errors import TuvgenError
    try:
        raw = _path(k).read_bytes()
    except (OSError, TuvgenError):
        return None
    shapes = _shapes(nx)
    size = 8 * sum(a * b for a, b in shapes)
    data = raw[:size]
    if len(raw) != size + 32 or raw[size:] != _check(k, data):
        return None
    flat, out, i = np.frombuffer(data, dtype="<f8"), [], 0
    for a, b in shapes:
        out.append(flat[i:i + a * b].reshape(a, b).copy())
        i += a * b
    return tuple(out)


def write(k: str, solved) -> None:
    """Keep (K, S, P, K_I, L) under key k (atomically; a cache that cannot be written is not an error: the next
    run solves again)."""
    from tuvgen.errors import TuvgenError
    from tuvgen.model.ccache import atomic_write
    data = b"".join(np.ascontiguousarray(M, "<f8").tobytes() for M in solved)
    try:
        atomic_write(_path(k), data + _check(k, data))
    except (OSError, TuvgenError):
        pass
