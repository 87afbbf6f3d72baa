"""Run specifications: one closed-loop run as a plain JSON-able dict, and its content key.

A spec holds the parameter VALUES of the nominal design and of the plant (never a file path), the
plant order, the controller, the deviation, schedules and design options. Its key is a hash of all
that (parameter sets by their digest) and of the code signature, so a result is reused only by the
same question asked of the same code.
"""
from __future__ import annotations

import hashlib
import json
import math
import os
from pathlib import Path

import numpy as np

from tuvgen import defaults
from tuvgen.errors import ParameterError
from tuvgen.model.params import Params
from tuvgen.model.params import case as _case


def as_params(params) -> Params:
    """A Params, or a built-in case name."""
    return params if isinstance(params, Params) else _case(params)


# run_spec's options (keywords) and their defaults: the fields of the tuvgen.config parts (spec_dict says each)
RUN_OPTIONS = {"T": None, "hydro_scale": 1.0, "payload_scale": 1.0, "v0": None, "profile": None, "switches": (),
               "references": (), "u_limit_deg": None, "eps": None, "design_depth": None, "finish": "predict",
               "initial": "equilibrium", "on_slack": "continue", "cable": None, "current": None, "sea": None,
               "method": None, "rtol": None, "atol": None, "design": None}


def run_spec(params, n=1, controller="lq-state", w0_deg=(0, 0, 0, 0), **options) -> dict:
    """One closed-loop run, declaratively: the run spec of a tuvgen.config.RunConfig of these values (a thin
    wrapper: the configuration objects validate each part and RunConfig.to_spec builds the dict). options: the
    keywords of RUN_OPTIONS (spec_dict documents each), an unknown one refused."""
    from tuvgen.config import Environment, Integration, Plant, RunConfig, Schedule
    unknown = sorted(set(options) - set(RUN_OPTIONS))
    if unknown:
        raise ParameterError(f"run_spec: unknown option(s) {', '.join(unknown)}; known: {', '.join(RUN_OPTIONS)}")
    o = {**RUN_OPTIONS, **options}
    current = o["current"]
    return RunConfig(
        Plant(as_params(params), int(n), o["cable"], o["hydro_scale"], o["payload_scale"], o["v0"], o["initial"],
              tuple(w0_deg)), controller,
        design=o["design"], environment=Environment(o["profile"], None if current is None else tuple(current), o["sea"]),
        schedule=Schedule(tuple(o["switches"]), tuple(o["references"])),
        integration=Integration(o["T"], o["method"], o["rtol"], o["atol"], on_slack=o["on_slack"], finish=o["finish"]),
        u_limit_deg=o["u_limit_deg"], eps=o["eps"], design_depth=o["design_depth"]).to_spec()


def spec_dict(cfg) -> dict:
    """The run spec dict of a tuvgen.config.RunConfig (RunConfig.to_spec; the parts validated their fields), from
    the fields below. params: the nominal vehicle; the
    plant is params perturbed by hydro_scale, payload_scale and v0 [m/s]. Units at the edge: w0 in
    (deg, deg, deg/s, deg/s), depths in m, times in s. switches: [(t, depth, reset)], gain switching to
    the design at `depth`; references: [(t, depth, ramp_s)], LQI reference changes; profile: None,
    "a", "b" or (v0a, v0b, t1, t2); design_depth: the depth of the first controller (default: the
    CEP); finish: "predict" (default for studies: once near the end equilibrium after the last event,
    the state at T comes from the loop's linearisation, equal to the full integration within 1e-9 in
    tests/test_simulate.py) or "simulate" (integrate to T); initial: the plant's starting state before
    w0, "equilibrium" or "cep" (tuvgen.loop.setup.INITIAL_STATES); on_slack: "continue" (studies'
    default: the dissertation's rigid-link criterion decides success, and every result says whether
    the cable stayed in tension) or "stop" (a slack link ends the run as invalid); cable: the plant's cable
    model (default the dissertation's; tuvgen.model.loader.parse_cable).

    At sea (issue 15; every one None by default, and then absent from the spec, so that a still-water spec
    is exactly what it was before): current (c0 [m/s], c1 [1/s]), the plant's steady current
    (Params.perturbed(current=...)); sea, the tow point's heave as data: {"regular": [A [m], T [s]]} or
    {"irregular": [Hs [m], Tp [s], gamma [-]]} or {"record": {"t", "z0", "name"}}, optionally "rao" (the ship's
    table) and "gusts" ([RMS [m/s], period [s]]), with "seed" (the realisation's, an int) and "build_up" [s]
    (None: two periods), realised per run by sea_state(spec).heave() and .gust(); a moving sea needs finish
    "simulate"; method, rtol, atol: the engine of this run (tuvgen.loop.engine.Simulator; None: its
    defaults), e.g. a study's own accuracy.

    design: a design file's SavedDesign (tuvgen.Design.load) or its dict: the run uses its gains as given
    (tuvgen.setup(design=...)); it sets u_limit_deg, eps and the design depth (None: the design's; another
    value is refused), and keys the run by its digest. Absent from the spec without one."""
    pl, env, it = cfg.plant, cfg.environment, cfg.integration
    params, n, controller, w0_deg = pl.params, pl.n, cfg.controller, pl.w0_deg
    initial, cable = pl.initial, pl.cable
    profile, current, sea = env.profile, env.current, env.sea
    switches, references = cfg.schedule.switches, cfg.schedule.references
    T, method, rtol, atol, on_slack, finish = it.T, it.method, it.rtol, it.atol, it.on_slack, it.finish
    u_limit_deg, eps, design_depth, design = cfg.u_limit_deg, cfg.eps, cfg.design_depth, cfg.design
    nominal, plant = params, pl.plant_params(current)  # (Plant and Environment validated every field)
    w0 = list(w0_deg)
    extra = {}  # the sea's fields only where given: a still-water spec keeps its content (and key) exactly
    if design is not None:
        from tuvgen.control.design_file import SavedDesign
        saved = design if isinstance(design, SavedDesign) else SavedDesign.from_dict(design)
        saved.check_for(nominal, controller)
        for name, v, mine in (("u_limit_deg", u_limit_deg, saved.inputs.u_limit_deg), ("eps", eps, saved.inputs.eps),
                              ("design_depth", design_depth, saved.depth)):
            if v is not None and abs(float(v) - mine) > 1e-12 * max(1.0, abs(mine)):
                raise ParameterError(f"{name} is part of the design {saved.digest} ({mine:g}); leave it out")
        u_limit_deg, eps = saved.inputs.u_limit_deg, saved.inputs.eps
        design_depth = None  # the design's own depth (tuvgen.setup(design=...))
        extra["design"] = {k: v for k, v in saved.to_dict().items() if k != "provenance"}
    u_limit_deg = defaults.WING_LIMIT_DEG if u_limit_deg is None else u_limit_deg
    eps = defaults.HGO_EPS if eps is None else eps
    if current is not None:
        extra["current"] = [current[0], current[1]]
    if sea is not None:
        extra["sea"] = sea  # (Environment made it the validated field: _sea_field)
        if sea.get("kinematics"):  # the waves' water motion needs the plant's code of it (water=moving)
            from tuvgen.model.options import combine
            cable = combine(cable, water="moving")
    if method is not None or rtol is not None or atol is not None:
        if sea is not None and env.moving and method == "rk4":
            raise ParameterError("a heaving tow point needs an error-controlled method (rodasp, rodas4, dp5, tsit5), not rk4")
        extra.update({k: v for k, v in (("method", method), ("rtol", None if rtol is None else float(rtol)),
                                         ("atol", None if atol is None else float(atol))) if v is not None})
    return {"params": nominal.to_spec(), "plant": plant.to_spec(), "n": int(n), "controller": controller,
            "w0_deg": w0, "T": None if T is None else float(T),
            "profile": None if profile in (None, "none") else (profile if isinstance(profile, str) else list(profile)),
            "switches": [[float(t), float(d), bool(r)] for t, d, r in switches],
            "references": [[float(t), float(d), float(rp)] for t, d, rp in references],
            "u_limit_deg": float(u_limit_deg), "eps": float(eps),
            "design_depth": None if design_depth is None else float(design_depth), "finish": finish,
            "initial": initial, "on_slack": on_slack, "cable": cable, **extra}


_SEA_KEYS = {"regular": 2, "irregular": 3}


def _sea_field(sea: dict) -> dict:
    """The spec's "sea" entry, validated: {"regular" | "irregular": [...], "seed": int, "build_up": s | None}."""
    if not isinstance(sea, dict):
        raise ParameterError(f"sea must be a dict like {{'irregular': [Hs, Tp, gamma], 'seed': 1}}, got {sea!r}")
    unknown = set(sea) - {*_SEA_KEYS, "seed", "build_up", "rao", "record", "gusts", "surge_rao", "kinematics"}
    if unknown:
        raise ParameterError(f"sea: unknown key(s) {sorted(unknown)}; known: regular, irregular, seed, build_up, rao, "
                             "record, gusts, surge_rao, kinematics")
    out = {}
    for k, size in _SEA_KEYS.items():
        if sea.get(k) is not None:
            v = [float(x) for x in sea[k]]
            if len(v) != size:
                raise ParameterError(f"sea {k} needs {size} numbers, got {list(sea[k])}")
            out[k] = v
    seed = sea.get("seed", 0)
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)):
        raise ParameterError(f"sea seed must be an integer, got {seed!r}")
    out["seed"] = int(seed)
    out["build_up"] = None if sea.get("build_up") is None else float(sea["build_up"])
    if sea.get("rao") is not None:  # (omega [rad/s], |RAO| [-], phase [rad]) lists
        if len(sea["rao"]) != 3:
            raise ParameterError("sea rao needs three lists: omega [rad/s], |RAO| [-], phase [rad]")
        out["rao"] = [[float(x) for x in v] for v in sea["rao"]]
    if sea.get("surge_rao") is not None:  # the ship's surge: (omega [rad/s], |RAO| [m/m], phase [rad]) lists
        if len(sea["surge_rao"]) != 3:
            raise ParameterError("sea surge_rao needs three lists: omega [rad/s], |RAO| [m/m], phase [rad]")
        out["surge_rao"] = [[float(x) for x in v] for v in sea["surge_rao"]]
    if sea.get("record") is not None:  # {"t": [s], "z0": [m], "name": str}
        r = sea["record"]
        if not isinstance(r, dict) or not {"t", "z0"} <= set(r):
            raise ParameterError("sea record needs {'t': [s], 'z0': [m] (down), 'name': str}")
        floats = lambda v: v if isinstance(v, tuple) else tuple(float(x) for x in v)  # a SeaState's: shared as is
        out["record"] = {"t": floats(r["t"]), "z0": floats(r["z0"]), "name": str(r.get("name", "record"))}
    if sea.get("gusts") is not None:  # [RMS [m/s], period [s]]
        if len(sea["gusts"]) != 2:
            raise ParameterError("sea gusts needs [RMS [m/s], period [s]]")
        out["gusts"] = [float(v) for v in sea["gusts"]]
    if sea.get("kinematics") is not None:  # the waves' water motion: {"depth": m | None (deep), "heading": str}
        k = sea["kinematics"]
        if not isinstance(k, dict) or set(k) - {"depth", "heading"}:
            raise ParameterError(f"sea kinematics must be {{'depth': m or None (deep water), 'heading': 'head' | "
                                 f"'following'}}, got {k!r}")
        out["kinematics"] = {"depth": None if k.get("depth") is None else float(k["depth"]),
                             "heading": str(k.get("heading", "head"))}
    sea_state({"sea": out})  # validates the values (Hs > 0, Tp in 2-30 s, ...)
    return out


def sea_state(spec: dict):
    """The tuvgen.sea.SeaState of a spec's "sea" and "current" entries (calm and still without them); its
    heave() is the run's tow-point motion, realised from the spec's seed."""
    from tuvgen.sea import Current, SeaState
    sea = spec.get("sea") or {}
    cur = spec.get("current")
    rec = sea.get("record")
    return SeaState(Current(*cur) if cur else Current(), tuple(sea["regular"]) if sea.get("regular") else None,
                    tuple(sea["irregular"]) if sea.get("irregular") else None, int(sea.get("seed", 0)),
                    sea.get("build_up"), "spec", tuple(tuple(v) for v in sea["rao"]) if sea.get("rao") else None,
                    (tuple(rec["t"]), tuple(rec["z0"]), rec["name"]) if rec else None,
                    tuple(sea["gusts"]) if sea.get("gusts") else None,
                    tuple(tuple(v) for v in sea["surge_rao"]) if sea.get("surge_rao") else None,
                    **_kinematics(sea.get("kinematics")))


def _kinematics(k) -> dict:
    """SeaState's kinematics fields of a spec's sea "kinematics" entry (none: the water at rest)."""
    if not k:
        return {}
    return {"kinematics": True, "waves": (math.inf if k.get("depth") is None else float(k["depth"]),
                                          k.get("heading", "head"))}


def at_sea(state) -> dict:
    """run_spec keyword arguments that put every run of a study in the sea state `state` (a tuvgen.sea.SeaState,
    or None: calm): its steady current and, for a moving tow point, its sea (every run the same realisation,
    the state's seed, so that the study's runs differ by what the study varies only), integration to T, and
    the at-sea study accuracy of the Monte-Carlo study (defaults.MC_METHOD, MC_RTOL, MC_ATOL: every metric
    within 1 % of a tight run, tests/test_montecarlo.py). {} when calm: a still-water study is unchanged."""
    if state is None:
        return {}
    kw = {}
    if state.spec_current() is not None:
        kw["current"] = state.spec_current()
    if state.moving:
        kw.update(sea=state.spec_sea(), finish="simulate", method=defaults.MC_METHOD, rtol=defaults.MC_RTOL,
                  atol=defaults.MC_ATOL)
    return kw


def sea_text(state) -> str | None:
    """How a study's sea reads in its table (None when calm)."""
    if state is None or not (state.moving or state.spec_current() is not None):
        return None
    acc = (f"; every run integrated to T at the at-sea study accuracy ({defaults.MC_METHOD}, rtol "
           f"{defaults.MC_RTOL:g}, atol {defaults.MC_ATOL:g})" if state.moving else "")
    return f"at sea: {state.text()}{acc}"


def design_digest(params, design=None) -> str:
    """The digest of the n = 1 design a study's runs use at the vehicle's design depth: the design file's, else the
    default weights' (tuvgen.control.design.Design.digest)."""
    if design is not None:
        from tuvgen.control.design_file import SavedDesign
        return (design if isinstance(design, SavedDesign) else SavedDesign.from_dict(design)).digest
    from tuvgen.control.design import design as _design
    from tuvgen.model.equilibrium import find_equilibrium
    return _design(find_equilibrium(as_params(params), 1)).digest


def spec_design(spec):
    """The SavedDesign of a spec's "design" entry (None without one)."""
    if not spec.get("design"):
        return None
    from tuvgen.control.design_file import SavedDesign
    return SavedDesign.from_dict(spec["design"], "the run's design")


def spec_params(spec) -> tuple[Params, Params]:
    """(nominal, plant) Params of a spec."""
    return Params.from_spec(spec["params"]), Params.from_spec(spec["plant"])


def loop_key(spec: dict) -> str:
    """Identity of the loop a spec runs (everything but w0 and the sea's per-run seed): runs that share it
    share one design and go to the engine as one batch (at sea: one realisation of the heave each)."""
    d = {k: v for k, v in spec.items() if k != "w0_deg"}
    if isinstance(d.get("sea"), dict):
        d["sea"] = {k: v for k, v in d["sea"].items() if k != "seed"}
    return _canonical(d)


def compact(spec: dict) -> dict:
    """The spec with a heave record's samples replaced by their digest, sample count and name: what keys it
    (_canonical) and what the store keeps beside its result (a record of an hour at 10 Hz is 72 000 numbers;
    the run itself reads the samples from the spec it was given)."""
    rec = (spec.get("sea") or {}).get("record")
    if not rec or "t" not in rec:
        return spec
    t, z = np.asarray(rec["t"], float), np.asarray(rec["z0"], float)
    digest = hashlib.sha256(t.tobytes() + b"|" + z.tobytes()).hexdigest()[:16]
    return {**spec, "sea": {**spec["sea"], "record": {"name": rec.get("name"), "samples": int(t.size),
                                                      "digest": digest}}}


def _canonical(spec: dict) -> str:
    """The spec's content as text, parameter sets by their digest (labels and notes do not decide), a heave
    record by its samples' digest (compact)."""
    d = dict(compact(spec))
    for k in ("params", "plant"):
        if isinstance(d.get(k), dict):
            d[k] = _params_digest(d[k])
    if isinstance(d.get("design"), dict):  # a design by its digest (checked against its content when read)
        d["design"] = d["design"]["design_digest"]
    return json.dumps(d, sort_keys=True, separators=(",", ":"))


_DIGESTS: dict = {}


def _params_digest(d: dict) -> str:
    """Params.from_spec(d).digest() (which validates the values), remembered by the values' content: a study keys
    every run by its spec, whose two parameter sets are validated and hashed once instead of ~0.15 ms a run."""
    values = d["values"]
    if not all(type(v) is float for v in values.values()):  # (exactly floats: what Params.to_spec writes)
        return Params.from_spec(d).digest()
    key = tuple(values.items())
    got = _DIGESTS.get(key)
    if got is None:
        if len(_DIGESTS) > 4096:  # a sweep of many vehicles: forget the old ones
            _DIGESTS.clear()
        got = _DIGESTS[key] = Params.from_spec(d).digest()
    return got


_SIGNATURE: dict = {}


def code_signature() -> str:
    """Hash of everything that shapes a result: the tuvgen version, every runtime source file and data
    table of the package, and the model hash of every generated order in use (TUVGEN_GENERATED
    included). Any change to the code makes every stored result stale."""
    env = ("env", os.environ.get("TUVGEN_GENERATED"))  # the folder generated_dir() resolves from (a run's hot path)
    if env in _SIGNATURE:
        return _SIGNATURE[env]
    from tuvgen import __version__
    from tuvgen.model.loader import generated_dir
    gen = generated_dir()
    key = str(gen)
    if key not in _SIGNATURE:
        root = Path(__file__).resolve().parents[1]
        h = hashlib.sha256(f"tuvgen {__version__}".encode())
        for path in sorted(p for p in root.rglob("*") if p.suffix in (".py", ".toml", ".json", ".c", ".h") and p.is_file()
                           and "__pycache__" not in p.parts and "generated" not in p.relative_to(root).parts):
            h.update(path.relative_to(root).as_posix().encode())
            h.update(path.read_bytes())
        for man in sorted(gen.glob("n*/manifest.json")):
            h.update(json.loads(man.read_text())["model_hash"].encode())
        h.update(os.environ.get("TUVGEN_BACKEND", "c").encode())
        _SIGNATURE[key] = h.hexdigest()[:16]
    _SIGNATURE[env] = _SIGNATURE[key]
    return _SIGNATURE[key]


def run_key(spec: dict) -> str:
    return hashlib.sha256((_canonical(spec) + "|" + code_signature()).encode()).hexdigest()[:32]


# An id_max level's 16 specs are one spec and its copies with their w0 (the same value objects but w0_deg):
# their canonical text, and the store's text of them, are made once with a stand-in for w0 and the w0 of each
# spliced in (~40 us of the GIL a run before, for the same text). The stand-in holds NUL characters, which no
# spec's value holds; a text in which it is not found exactly once is made whole instead.
_W0 = "\x00w0_deg\x00"
_W0_TEXT = json.dumps(_W0)


def _group(spec) -> tuple | None:
    """The identity of everything in spec but w0_deg (the objects themselves: valid while the specs are held): its
    keys in order and its values' ids, w0_deg's as 0 (~5x cheaper than a tuple of (key, id) pairs)."""
    if "w0_deg" not in spec:
        return None
    keys, ids = tuple(spec), list(map(id, spec.values()))
    ids[keys.index("w0_deg")] = 0
    return keys, tuple(ids)


def _w0_text(w, sep: str) -> str:
    """json.dumps(w, separators=(sep, ...), sort_keys=True) of a w0 (a list of 4 floats): its floats' reprs joined
    (JSON's for finite floats), ~10x cheaper than json.dumps with options; anything else by json.dumps."""
    if type(w) is list and all(type(v) is float and math.isfinite(v) for v in w):
        return "[" + sep.join(map(float.__repr__, w)) + "]"
    return json.dumps(w, separators=(sep, ": " if sep == ", " else ":"), sort_keys=True)


def per_w0(specs, encode, w0_text=None) -> list:
    """[encode(s) for s in specs], the same values made once per group of specs that differ in w0_deg only
    (_group). encode: a spec's text (keys sorted); w0_text: the text encode makes of a w0 inside it (None: the
    text does not depend on w0, e.g. loop_key)."""
    out, made = [], {}
    for s in specs:
        g = _group(s)
        if g is None:
            out.append(encode(s))
            continue
        if g not in made:
            if w0_text is None:
                made[g] = encode(s)
            else:
                text = encode({**s, "w0_deg": _W0})
                made[g] = text if text.count(_W0_TEXT) == 1 else None
        t = made[g]
        if t is None:
            out.append(encode(s))
        else:
            out.append(t if w0_text is None else t.replace(_W0_TEXT, w0_text(s["w0_deg"]), 1))
    return out


def run_keys(specs) -> list[str]:
    """[run_key(s) for s in specs], each level's shared part keyed once (per_w0)."""
    sig = "|" + code_signature()
    texts = per_w0(specs, _canonical, lambda w: _w0_text(w, ","))
    return [hashlib.sha256((t + sig).encode()).hexdigest()[:32] for t in texts]


def loop_keys(specs) -> list[str]:
    """[loop_key(s) for s in specs], once per group of specs that differ in w0 only (per_w0)."""
    return per_w0(specs, loop_key)


def stored_texts(specs) -> list[str]:
    """The store's text of each spec (compact, keys sorted: json.dumps(compact(s), sort_keys=True)), per_w0."""
    return per_w0(specs, lambda s: json.dumps(compact(s), sort_keys=True), lambda w: _w0_text(w, ", "))
