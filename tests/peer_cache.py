"""MoorDyn's results for tests/test_moordyn.py, kept in the compiled-code cache by the content of what they are
computed from (issue 24: the warm suite's time).

Why: the peer's time-stepping (tuvgen.studies.cable.moordyn_peer: ~600 s of cable time in 1 s steps to its steady
state, then the heave run) is ~24 s of CPU, three quarters of test_moordyn's, and it gives the same numbers every
run for the same input: MoorDyn is deterministic, pinned (moordyn>=2.7,<2.8) and not the code under test. So a
warm run compares tuvgen against MoorDyn's result for exactly the input it would give MoorDyn, read back; a
first run (CI's fresh clone: an empty cache) computes it. The key is the sha256 of everything the result depends
on: the wrapped function's name, its arguments (the parameter set's values and label, the forces, the end
position, the tuvgen motion the heave run follows, the options), the source of moordyn_peer.py (the procedure
and its tolerances), MoorDyn's version and the bytes of its compiled libraries, and numpy's version. Any change
is a miss, and a miss computes. TUVGEN_PEER_CACHE=0 always computes (and stores nothing).

Stored as JSON (arrays marked and restored as float64 arrays: exact, repr round-trips), written atomically
(tuvgen.model.ccache.atomic_write) in $TUVGEN_CACHE/peer/, an entry used only when it records the key it is
named by.
"""
from __future__ import annotations

import functools
import hashlib
import json
import os
from pathlib import Path

import numpy as np

from tuvgen.studies import cable as study


def _plain(v):
    """v as JSON-able data, arrays marked (exact: floats print by repr)."""
    if isinstance(v, np.ndarray):
        return {"__ndarray__": v.tolist(), "dtype": str(v.dtype)}
    if isinstance(v, dict):
        return {str(k): _plain(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_plain(x) for x in v]
    if isinstance(v, np.generic):
        return v.item()
    return v


def _restore(v):
    if isinstance(v, dict):
        if "__ndarray__" in v:
            return np.array(v["__ndarray__"], dtype=v["dtype"])
        return {k: _restore(x) for k, x in v.items()}
    if isinstance(v, list):
        return [_restore(x) for x in v]
    return v


@functools.lru_cache(maxsize=1)
def _peer_identity() -> str:
    """MoorDyn's version and the sha256 of its compiled libraries, the peer module's source, numpy's version."""
    import cmoordyn
    import moordyn

    from tuvgen.studies.cable import moordyn_peer
    h = hashlib.sha256()
    libs = [Path(cmoordyn.__file__)] + sorted((Path(moordyn.__file__).parents[1] / "moordyn.libs").glob("*"))
    for p in libs:
        h.update(p.name.encode() + b"\0" + p.read_bytes())
    h.update(Path(moordyn_peer.__file__).read_bytes())
    h.update(f"|{moordyn_peer._moordyn_version()}|numpy {np.__version__}".encode())
    return h.hexdigest()


def _cached(fn, args: dict):
    """fn's result for the arguments whose content `args` holds (the call itself is made by the caller's lambda
    on a miss)."""
    from tuvgen.model.ccache import atomic_write, cache_dir
    name = fn.__name__
    text = json.dumps({"fn": name, "args": _plain(args), "peer": _peer_identity()}, sort_keys=True)
    key = hashlib.sha256(text.encode()).hexdigest()
    use = os.environ.get("TUVGEN_PEER_CACHE", "1") != "0"
    folder = cache_dir() / "peer"
    path = folder / f"{name}-{key[:24]}.json"
    if use and path.is_file():
        try:
            entry = json.loads(path.read_text())
            if entry.get("key") == key:
                return _restore(entry["value"])
        except (OSError, ValueError):
            pass  # damaged: computed again and rewritten
    value = fn()
    if use:
        folder.mkdir(mode=0o700, exist_ok=True)
        atomic_write(path, json.dumps({"key": key, "value": _plain(value)}).encode())
    return value


def moordyn_steady_state(params, F_vehicle, end_guess, **kw) -> dict:
    """study.moordyn_steady_state(params, F_vehicle, end_guess, **kw), cached (module docstring)."""
    def moordyn_steady_state():
        return study.moordyn_steady_state(params, F_vehicle, end_guess, **kw)
    return _cached(moordyn_steady_state, {"params": params.to_spec(), "F_vehicle": np.asarray(F_vehicle, float),
                                          "end_guess": np.asarray(end_guess, float), "kw": kw})


def moordyn_heave_response(params, steady: dict, motion: dict, **kw) -> dict:
    """study.moordyn_heave_response(params, steady, motion, **kw), cached: keyed by what it reads of steady (the
    end node, segments, EA) and of motion (t, tow, hinge, t_sample)."""
    def moordyn_heave_response():
        return study.moordyn_heave_response(params, steady, motion, **kw)
    return _cached(moordyn_heave_response, {
        "params": params.to_spec(), "end": np.asarray(steady["nodes"][-1], float), "segments": steady["segments"],
        "EA": steady["EA"], "motion": {k: np.asarray(motion[k], float) for k in ("t", "tow", "hinge", "t_sample")},
        "kw": kw})
