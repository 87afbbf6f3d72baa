"""The cable model at one order and its convergence in n (the static balance; tuvgen.studies.cable's first part).

For each plant order n of a cable option (tuvgen.model.loader.parse_cable; the study's default is the
cross-flow, distributed cable) at the vehicle's design depth: the equilibrium inputs u*, every segment angle,
the link tensions, the tow-point and vehicle-end forces; the depth the cable comes to with the inputs held
fixed; and the observed order of convergence of each quantity from three consecutive orders. The orders come
from the generated code's static balance (``statics``), derived on demand into the cache for the orders not
committed (a source checkout with SymPy), and evaluated on the CasADi virtual machine (STATICS_BACKEND).

Units: SI and radians inside; keys in other units say so (``*_deg``). Positions (x, z) in the towing frame
X0 Z0 (x towards the towing direction, z down, origin at the tow point).
"""
from __future__ import annotations

import math
import time

import numpy as np

from tuvgen.errors import ModelError, ParameterError
from tuvgen.model.equilibrium import STATICS, design_depth, equilibrium_at_inputs, find_equilibrium
from tuvgen.model.loader import generate_on_demand, load_model, on_demand_dir, parse_cable
from tuvgen.model.params import Params
from tuvgen.studies.cable.moordyn_peer import MOORDYN, moordyn_available, moordyn_steady_state

DEFAULT_NS = (1, 2, 3, 5, 10, 20, 40)
STUDY_CABLE = "crossflow,distributed"
CHORD = 20.0  # [m] the cable is compared with MoorDyn chord by chord, 20 m at a time
STATICS_BACKEND = "vm"  # the static balance uncompiled (tuvgen.model.loader.load_model's backend)

# ---------------------------------------------------------------- tuvgen's cable at one order


def shape(params: Params, x, n: int) -> np.ndarray:
    """Cable nodes (n+1, 2) [m] from the tow point to the vehicle's hinge, (x, z) in X0 Z0, for state x."""
    ell = params["L"] / n
    a = np.asarray(x, float)[:n]
    steps = ell * np.column_stack([np.sin(a), np.cos(a)])
    return np.vstack([np.zeros(2), np.cumsum(steps, axis=0)])


def chord_angles(nodes: np.ndarray, length: float, chord: float = CHORD) -> np.ndarray:
    """Angle [rad] of each chord of `chord` metres of cable (from the downward vertical, positive towards
    the towing direction, as x_i), for nodes evenly spaced along a cable of `length` metres."""
    k = (len(nodes) - 1) * chord / length
    if abs(k - round(k)) > 1e-9 or round(k) < 1:
        raise ParameterError(f"{len(nodes) - 1} segments of a {length:g} m cable have no nodes every {chord:g} m")
    idx = np.arange(0, len(nodes), round(k))
    d = np.diff(nodes[idx], axis=0)
    return np.arctan2(d[:, 0], d[:, 1])


def _statics(params, n, cable, x, u, backend=STATICS_BACKEND):
    m = load_model(n, backend, cable=cable, functions=STATICS, generate=True)
    return [np.array(v).ravel() for v in m.f["statics"](x, u, params.vector())]


def solve_order(params: Params, n: int, cable: str = STUDY_CABLE, *, depth: float | None = None,
                inputs=None, backend: str | None = STATICS_BACKEND) -> dict:
    """One order of the study: the equilibrium at `depth` (default: the design depth) and the rest state at
    fixed `inputs` [rad] (default: the dissertation's design inputs). JSON-able dict (SI, rad; *_deg keys).
    backend: of the static balance (load_model's; timing_s "compile" is its loading, a compilation only
    with "c")."""
    cable = parse_cable(cable)
    d = design_depth(params) if depth is None else float(depth)
    if inputs is None:
        inputs = find_equilibrium(params, 1, d).u
    inputs = np.asarray(inputs, float)
    t0 = time.perf_counter()
    generate_on_demand(n, cable, STATICS)
    t1 = time.perf_counter()
    load_model(n, backend, cable=cable, functions=STATICS, generate=True)
    t2 = time.perf_counter()
    eq = find_equilibrium(params, n, d, cable=cable, generate=True, solver="statics", backend=backend)
    t3 = time.perf_counter()
    out = {"n": n, "cable": cable, "success": bool(eq.success), "message": eq.message,
           "timing_s": {"derive": t1 - t0, "compile": t2 - t1, "equilibrium": t3 - t2}}
    if not eq.success:
        return out
    _, _, y, T, F_tow, F_veh = _statics(params, n, cable, eq.x, eq.u, backend)
    nodes = shape(params, eq.x, n)
    fixed = equilibrium_at_inputs(params, n, inputs, cable=cable, x0=eq.x, generate=True, backend=backend)
    out.update({
        "depth": float(y[0]), "u": eq.u.tolist(), "u_deg": np.degrees(eq.u).tolist(),
        "angles_deg": np.degrees(eq.x[:n]).tolist(), "attitude_deg": float(np.degrees(eq.x[n])),
        "tension": T.tolist(), "F_tow": F_tow.tolist(), "F_vehicle": F_veh.tolist(),
        "tow_tension": float(np.linalg.norm(F_tow)), "vehicle_tension": float(np.linalg.norm(F_veh)),
        "nodes": nodes.tolist(), "end_depth": float(nodes[-1, 1]),
        "fixed_inputs": {"inputs_deg": np.degrees(inputs).tolist(), "success": bool(fixed.success),
                         "message": fixed.message, "depth": float(fixed.depth),
                         "angles_deg": np.degrees(fixed.x[:n]).tolist(),
                         "attitude_deg": float(np.degrees(fixed.x[n]))},
    })
    return out


# ---------------------------------------------------------------- convergence


def observed_order(ns, values) -> float | None:
    """Order p of f(n) = f* + C n^-p through three orders n_a < n_b < n_c: the p with
    (f_a - f_b) / (f_b - f_c) = (n_a^-p - n_b^-p) / (n_b^-p - n_c^-p); None where the differences change sign
    or shrink more slowly than any positive order."""
    (na, nb, nc), (fa, fb, fc) = ns, values
    if None in (fa, fb, fc) or fb == fc or fa == fb:
        return None
    R = (fa - fb) / (fb - fc)
    if not math.isfinite(R) or R <= 0:
        return None
    g = lambda p: (na ** -p - nb ** -p) / (nb ** -p - nc ** -p)
    lo, hi = 1e-6, 12.0
    if not g(lo) < R < g(hi):
        return None
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if g(mid) < R else (lo, mid)
    return 0.5 * (lo + hi)


QUANTITIES = {  # what the observed orders are computed for: key -> (label, value of an entry)
    "u1": ("u1* [deg]", lambda e: e["u_deg"][0]),
    "u2": ("u2* [deg]", lambda e: e["u_deg"][1]),
    "tow_tension": ("tow-point tension [N]", lambda e: e["tow_tension"]),
    "vehicle_tension": ("vehicle-end tension [N]", lambda e: e["vehicle_tension"]),
    "depth_fixed": ("depth at fixed inputs [m]", lambda e: e["fixed_inputs"]["depth"] if e["fixed_inputs"]["success"] else None),
}


def _orders(entries):
    ok = [e for e in entries if e["success"]]
    for i, e in enumerate(ok):
        e["order"] = {}
        for k, (_, f) in QUANTITIES.items():
            e["order"][k] = (observed_order([x["n"] for x in ok[i - 2:i + 1]], [f(x) for x in ok[i - 2:i + 1]])
                             if i >= 2 else None)


def _extrapolated(entries) -> dict:
    """Richardson's estimate of each quantity's n -> infinity limit from the three finest orders."""
    ok = [e for e in entries if e["success"]][-3:]
    out = {}
    if len(ok) < 3:
        return out
    for k, (_, f) in QUANTITIES.items():
        ns, v = [e["n"] for e in ok], [f(e) for e in ok]
        p = observed_order(ns, v)
        out[k] = None if p is None else v[2] + (v[2] - v[1]) / ((ns[2] / ns[1]) ** p - 1)
    return out


def _model_key() -> str:
    """The model definition the orders are derived from (derive/ changes without a runtime change)."""
    try:
        return on_demand_dir().name
    except ModelError:
        return "installed"


def _store_key(spec):
    from tuvgen.studies.spec import run_key
    return run_key(spec)


def _cached(store, spec, compute):
    """compute() through the results store (keyed by the spec's content and the code signature)."""
    if store is None:
        return compute()
    key = _store_key(spec)
    have = store.get_many([key])
    if key in have:
        return {**have[key], "reused": True}
    res = compute()
    store.put_many([(key, spec, res)])
    return res


def convergence(params: Params, ns=DEFAULT_NS, cable: str = STUDY_CABLE, *, depth: float | None = None,
                inputs=None, moordyn: bool | None = None, reference_n: int | None = None, store=None,
                progress=None) -> dict:
    """The convergence study of one vehicle and cable option over the orders ns (a JSON-able dict).

    inputs : the fixed wing angles [rad] of the depth at fixed inputs (default: the dissertation's design
    inputs, find_equilibrium(params, 1)); moordyn : run MoorDyn with the vehicle-end force of order
    reference_n (default 20 if studied, else the finest order with nodes every 20 m) and compare (None: if
    moordyn is installed); store : a results store (tuvgen.studies.store.Store) the orders and the MoorDyn
    run go through, so a repeated study is instant; progress : None or a callable told each stage as it starts
    ("n = 10", "MoorDyn"; the tool's progress bar).
    """
    step = progress or (lambda name: None)
    cable = parse_cable(cable)
    ns = sorted({int(n) for n in ns})
    if not ns or ns[0] < 1:
        raise ParameterError(f"orders must be integers >= 1, got {ns}")
    d = design_depth(params) if depth is None else float(depth)
    eq1 = find_equilibrium(params, 1, d)
    if inputs is None:
        if not eq1.success:
            raise ParameterError(f"no design inputs: {eq1.message}; give the fixed inputs explicitly")
        inputs = eq1.u
    inputs = np.asarray(inputs, float)
    entries = []
    model = _model_key()
    for n in ns:
        step(f"n = {n}")
        spec = {"study": "cable", "params": params.to_spec(), "n": n, "cable": cable, "depth": d,
                "inputs": inputs.tolist(), "model": model}
        entries.append(_cached(store, spec, lambda n=n: solve_order(params, n, cable, depth=d, inputs=inputs)))
    _orders(entries)
    out = {"params": params.label, "params_digest": params.digest(), "case": params.case, "cable": cable, "ns": ns,
           "depth": d, "inputs_deg": np.degrees(inputs).tolist(),
           "inputs_from": "the dissertation's design inputs (n = 1, its own cable)" if np.allclose(inputs, eq1.u)
           else "given", "entries": entries, "extrapolated": _extrapolated(entries), "moordyn": None}
    if moordyn is None:
        moordyn = moordyn_available()
    if moordyn:
        ok = [e for e in entries if e["success"]]
        ref = reference_n or (20 if any(e["n"] == 20 for e in ok) else
                              max((e["n"] for e in ok if e["n"] % 5 == 0), default=ok[-1]["n"] if ok else None))
        e = next((x for x in ok if x["n"] == ref), None)
        if e is None:
            raise ParameterError(f"the MoorDyn comparison needs order {ref}, which is not among the solved orders")
        spec = {"study": "cable-moordyn", "params": params.to_spec(), "F_vehicle": e["F_vehicle"],
                "end": e["nodes"][-1], "options": MOORDYN}
        step("MoorDyn")
        md = _cached(store, spec, lambda: moordyn_steady_state(params, e["F_vehicle"], e["nodes"][-1]))
        out["moordyn"] = {**md, "comparison": compare(e, md, params)}
    return out


def compare(entry: dict, md: dict, params: Params) -> dict:
    """tuvgen's order-n cable against MoorDyn's: each 20 m chord angle, the end depth, the tensions."""
    nodes = np.asarray(entry["nodes"])
    out = {"n": entry["n"], "cable": entry["cable"]}
    try:
        a_t = chord_angles(nodes, params["L"])
        a_m = chord_angles(np.asarray(md["nodes"]), params["L"])
        out["chord_angles_deg"] = np.degrees(a_t).tolist()
        out["moordyn_chord_angles_deg"] = np.degrees(a_m).tolist()
        out["chord_angle_diff_deg"] = np.degrees(a_t - a_m).tolist()
    except ParameterError:
        out["chord_angle_diff_deg"] = None
    out["end_depth"] = float(nodes[-1, 1])
    out["moordyn_end_depth"] = float(md["nodes"][-1][1])
    out["end_depth_diff"] = out["end_depth"] - out["moordyn_end_depth"]
    out["tow_tension"] = entry["tow_tension"]
    out["moordyn_tow_tension"] = md["tow_tension"]
    out["tow_tension_rel_diff"] = entry["tow_tension"] / md["tow_tension"] - 1
    out["vehicle_tension"] = entry["vehicle_tension"]
    out["moordyn_end_segment_tension"] = md["end_segment_tension"]
    return out

