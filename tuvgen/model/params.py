"""Parameters and cases as data: loading, validation, overrides, and the vector p.

The parameter table (order of p, units, nominal values) is tuvgen/data/parameters.toml and the
cases C1..C6 are tuvgen/data/cases.toml. A user's own vehicle/cable file has the same form as
parameters.toml's entries, as a flat table of ``name = {value = ..., unit = "..."}``::

    # my_vehicle.toml
    [parameters]
    L = { value = 150.0, unit = "m" }
    m_v = { value = 200.0, unit = "kg" }
    ...

Every parameter must be present (no silent defaults), unless the file starts from a case: ``base = "C2"``
before its ``[parameters]`` table takes every value from that case, and the table lists only what it
changes. The run-time quantities (``RUNTIME_OPTIONS``: the towing acceleration, the current and the tow
point's heave, conditions of a run rather than properties of the vehicle) are refused in a file, naming
the option that sets them; ``python -m tuvgen.params --case C2`` (or ``params_file_text``) writes a
complete file for a case, with each entry's description and unit, to start from. A parameter set is
identified by its values (``Params.digest``), never by a path.
"""
from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, field
from importlib import resources

import numpy as np

from tuvgen.errors import ParameterError


def _data(name: str) -> dict:
    with resources.files("tuvgen.data").joinpath(name).open("rb") as fh:
        return tomllib.load(fh)


_TABLE = _data("parameters.toml")
CONSTANTS = {k: v["value"] for k, v in _TABLE["constants"].items()}
SPEC = [dict(e) for e in _TABLE["parameter"]]
NAMES: list[str] = [e["name"] for e in SPEC]
UNITS: dict[str, str] = {e["name"]: e["unit"] for e in SPEC}
INDEX: dict[str, int] = {k: i for i, k in enumerate(NAMES)}
HYDRO_FORCE = [e["name"] for e in SPEC if e["kind"] == "hydro_force"]
WING_SCALED = [e["name"] for e in SPEC if e.get("wing")]
DOCS: dict[str, str] = {e["name"]: e.get("doc", "") for e in SPEC}
_CASES = _data("cases.toml")
CASES: list[str] = sorted(_CASES)
# the cross-flow cable's coefficients and the water density (cable option crossflow)
CROSSFLOW = ["Cd_n", "Cd_t", "d_c", "rho"]
# the sea at run time: current c0 [m/s], shear c1 [1/s], tow-point heave z0 [m], z0dot [m/s], z0ddot [m/s^2]
SEA = [e["name"] for e in SPEC if e["kind"] == "sea"]
# environment signals fed at run time (not vehicle properties): excluded from the vehicle's identity
RUNTIME = [e["name"] for e in SPEC if e["kind"] in ("towing", "sea")]
# run-time entries of p that a parameter file may not hold, with the option that sets each
RUNTIME_OPTIONS = {"v0dot": "--v0-profile (a towing-speed profile)", "c0": "--current C0[,C1]",
                   "c1": "--current C0,C1", "z0": "--heave / --sea (the tow point's motion)",
                   "z0dot": "--heave / --sea", "z0ddot": "--heave / --sea"}


def _nominal(e: dict) -> float:
    rho, g = CONSTANTS["rho"], CONSTANTS["g"]
    if "value" in e:
        return float(e["value"])
    if "per_rho" in e:
        return e["per_rho"] * rho
    if "per_g" in e:
        return e["per_g"] * g
    if "per_rho_g" in e:
        return e["per_rho_g"] * rho * g
    raise ParameterError(f"parameters.toml entry {e['name']} has no value")


NOMINAL = {e["name"]: _nominal(e) for e in SPEC}
MAGNITUDE = 1e6  # a parameter more than this factor from its nominal value (or from 1 SI unit if 0) is refused


@dataclass(frozen=True)
class Params:
    """A complete, validated parameter set (SI). ``vector()`` gives p in generated-code order."""

    values: dict
    label: str = "custom"
    notes: tuple = field(default_factory=tuple)
    case: str | None = None  # the built-in case these values come from (None: a user's file)

    def __post_init__(self):
        # from Python too (tuvgen.Params({...})): a set of values that is not physical never exists
        if not isinstance(self.values, dict):
            raise ParameterError(f"Params needs a dict of parameter values, got {type(self.values).__name__}")
        validate(self.values)

    def __getitem__(self, k):
        return self.values[k]

    def digest(self) -> str:
        """16 hex digits of sha256 over every value (repr, in parameter order): the identity of this
        parameter set in results, the store and every cache (never the file's path or label)."""
        import hashlib
        text = ";".join(f"{k}={self.values[k]!r}" for k in NAMES)
        return hashlib.sha256(text.encode()).hexdigest()[:16]

    def to_spec(self) -> dict:
        """JSON-able form for run specifications (values decide, label and case are carried along)."""
        return {"label": self.label, "case": self.case, "notes": list(self.notes),
                "values": {k: self.values[k] for k in NAMES}}

    @staticmethod
    def from_spec(d: dict) -> "Params":
        out = Params({k: float(v) for k, v in d["values"].items()}, d["label"], tuple(d.get("notes", ())),
                     d.get("case"))
        validate(out.values)
        return out

    def case_data(self, key: str, default=None):
        """A per-case study default from cases.toml (e.g. roa_D1_deg), or default for a user's file."""
        return _CASES.get(self.case or "", {}).get(key, default)

    def vector(self) -> np.ndarray:
        """p, shape (len(NAMES),), in the order of parameters.toml."""
        return np.array([self.values[k] for k in NAMES], dtype=float)

    def replace(self, **kw) -> "Params":
        unknown = [k for k in kw if k not in INDEX]
        if unknown:
            raise ParameterError(f"unknown parameter(s) {', '.join(unknown)}; known: {', '.join(NAMES)}")
        v = dict(self.values)
        v.update({k: float(x) for k, x in kw.items()})
        out = Params(v, self.label, self.notes, self.case)
        validate(out.values)
        return out

    def perturbed(self, *, hydro_scale: float = 1.0, payload_scale: float = 1.0, v0: float | None = None,
                  current=None) -> "Params":
        """Sweep overrides without editing files.

        hydro_scale multiplies every hydrodynamic force coefficient (CD_*, CL_*1, CL_v1);
        payload_scale multiplies the vehicle mass m_v; v0 sets the towing speed [m/s]; current (a
        tuvgen.sea.Current, or None) sets the steady current c0 [m/s], c1 [1/s] of the water.
        """
        for name, val in (("hydro_scale", hydro_scale), ("payload_scale", payload_scale)):
            if not (math.isfinite(val) and val > 0):
                raise ParameterError(f"{name} must be a positive finite number, got {val!r}", field=name)
        if v0 is not None and not (math.isfinite(v0) and v0 > 0):
            raise ParameterError(f"v0 must be a positive towing speed [m/s], got {v0!r}", field="v0")
        v = dict(self.values)
        for k in HYDRO_FORCE:
            v[k] *= hydro_scale
        v["m_v"] *= payload_scale
        if v0 is not None:
            v["v0"] = float(v0)
        notes = list(self.notes)
        if hydro_scale != 1.0:
            notes.append(f"hydrodynamic force coefficients x{hydro_scale:g}")
        if payload_scale != 1.0:
            notes.append(f"payload m_v x{payload_scale:g}")
        if v0 is not None:
            notes.append(f"v0 = {v0:g} m/s")
        if current is not None and (current.c0 or current.c1):
            v["c0"], v["c1"] = float(current.c0), float(current.c1)
            notes.append(f"current c0 = {current.c0:g} m/s, c1 = {current.c1:g} 1/s")
        validate(v)
        return Params(v, self.label, tuple(notes), self.case)


def validate(values: dict) -> None:
    """Raise ParameterError naming the first missing, unknown or non-physical key."""
    missing = [k for k in NAMES if k not in values]
    if missing:
        raise ParameterError(
            f"missing parameter(s): {', '.join(missing)} (units: "
            + ", ".join(f"{k} [{UNITS[k]}]" for k in missing) + ")")
    unknown = [k for k in values if k not in INDEX]
    if unknown:
        raise ParameterError(f"unknown parameter(s): {', '.join(unknown)}; known: {', '.join(NAMES)}")
    for k in CROSSFLOW:  # named with their meaning: the cross-flow cable has no drag or size at <= 0
        val = values[k]
        if isinstance(val, (int, float)) and not isinstance(val, bool) and math.isfinite(val) and val <= 0:
            unit = "" if UNITS[k] == "1" else f" {UNITS[k]}"
            raise ParameterError(f"parameter {k} = {val!r}{unit} must be positive: {DOCS[k]}")
    for e in SPEC:
        k = e["name"]
        val = values[k]
        try:  # an integer too large for a float (a 400-digit TOML integer) is not finite either
            ok = isinstance(val, (int, float)) and not isinstance(val, bool) and math.isfinite(float(val))
        except OverflowError:
            ok = False
        if not ok:
            raise ParameterError(f"parameter {k} must be a finite number in {e['unit']}, got {str(val)[:40]!r}")
        nom = abs(NOMINAL[k])  # far outside any physical range: named here, not as a failed equilibrium later
        if (nom > 0 and val != 0 and not 1 / MAGNITUDE <= abs(val) / nom <= MAGNITUDE) or (nom == 0 and abs(val) > MAGNITUDE):
            raise ParameterError(f"parameter {k} = {val:g} {e['unit']} is far outside any physical range (more than "
                                 f"{MAGNITUDE:g} times {'from its nominal ' + format(NOMINAL[k], 'g') if nom else 'its unit'}"
                                 f" {e['unit']}): check its value and unit (SI)")
        if val < 0 and not e.get("allow_negative"):
            raise ParameterError(f"parameter {k} = {val} {e['unit']} must not be negative")
        if val == 0 and not e.get("allow_zero") and not e.get("allow_negative"):
            raise ParameterError(f"parameter {k} = {val} {e['unit']} must be positive")
    if values["L"] <= 0 or values["m_v"] <= 0:
        raise ParameterError("cable length L [m] and vehicle mass m_v [kg] must be positive")
    if values["J_v"] + values["a_v33"] <= 0:
        raise ParameterError("J_v + a_v33 [kg m^2] must be positive")


def case(name: str) -> Params:
    """The built-in case C1..C6 (cases.toml applied to the nominal table)."""
    key = str(name).upper()
    if key not in _CASES:
        raise ParameterError(f"unknown case {name!r}; known cases: {', '.join(CASES)}")
    c = _CASES[key]
    v = dict(NOMINAL)
    v["L"] = float(c["L"]["value"])
    v["v0"] = float(c["v0"]["value"])
    w = float(c.get("wings", 1))
    for k in WING_SCALED:
        v[k] *= w
    validate(v)
    return Params(v, key, case=key)


def load_params_file(path) -> Params:
    """Read and validate a user's parameter file (TOML, or JSON with the same structure)."""
    from pathlib import Path

    from tuvgen.datafile import read_json, read_toml
    path = Path(path)
    fix = f"write one with: python -m tuvgen.params --case C2 > {path.name}"
    path, data = (read_json if path.suffix == ".json" else read_toml)(path, "parameter", fix)
    if not isinstance(data, dict):
        raise ParameterError(f"parameter file {path} must hold a table with [parameters], got a {type(data).__name__}")
    extra = sorted(set(data) - {"parameters", "base"})
    if extra:
        raise ParameterError(f"parameter file {path}: unknown top-level key(s) {extra}; a file holds base = \"CASE\" "
                             f"(optional) and a [parameters] table")
    table = data.get("parameters", {} if "base" in data else None)
    if not isinstance(table, dict):
        raise ParameterError(f"parameter file {path} has no [parameters] table ({fix})")
    base = data.get("base")
    if base is not None and (not isinstance(base, str) or base.upper() not in _CASES):
        raise ParameterError(f"parameter file {path}: base = {base!r} is not a case; known: {', '.join(CASES)}")
    values = {}
    for k, entry in table.items():
        if k in RUNTIME_OPTIONS:
            raise ParameterError(f"{path}: {k} is a quantity of the run, not of the vehicle; remove it from the file "
                                 f"and set it with {RUNTIME_OPTIONS[k]}")
        if k not in INDEX:
            raise ParameterError(f"{path}: unknown parameter {k!r}; known: {', '.join(NAMES)}")
        if not isinstance(entry, dict) or "value" not in entry or "unit" not in entry or not isinstance(entry["unit"], str):
            raise ParameterError(f"{path}: parameter {k} must be {{ value = <number>, unit = \"{UNITS[k]}\" }}")
        if entry["unit"].replace(" ", "") != UNITS[k].replace(" ", ""):
            raise ParameterError(f"{path}: parameter {k} has unit {entry['unit']!r}, expected {UNITS[k]!r} (SI)")
        if set(entry) - {"value", "unit"}:
            raise ParameterError(f"{path}: parameter {k} has unknown field(s) {sorted(set(entry) - {'value', 'unit'})}; "
                                 f"an entry is {{ value = <number>, unit = \"{UNITS[k]}\" }}")
        values[k] = entry["value"]
    start = case(base).values if base is not None else NOMINAL
    if base is not None:  # a file from a case: its entries change the case's values
        values = {**{k: start[k] for k in NAMES}, **values}
    for k in RUNTIME_OPTIONS:  # the run's, not the vehicle's: still water, a steady tow point, a constant speed
        values[k] = NOMINAL[k]
    try:
        validate(values)
    except ParameterError as exc:
        raise ParameterError(f"{path}: {exc}") from None
    # labelled by the file's name, never by a case it may have been written from
    return Params({k: float(values[k]) for k in NAMES}, label=path.name)


def params_file_text(p: Params) -> str:
    """A complete TOML parameter file for p (reads back to the same values exactly), each entry with
    its description and unit as a comment."""
    lines = [f"# tuvgen parameter file (SI units), written from {('case ' + p.case) if p.case else p.label}.",
             "# Edit the values for your own vehicle and cable; every entry must stay present.",
             "# Use it with --params FILE in every tool; results are keyed by the values, not the file name.",
             "", "[parameters]"]
    lines.insert(3, "# The run's conditions (towing acceleration, current, heave) are options of the tools, not entries.")
    for k in NAMES:
        if k in RUNTIME_OPTIONS:
            continue
        lines.append(f"# {DOCS[k]} [{UNITS[k]}]")
        lines.append(f'{k} = {{ value = {p.values[k]!r}, unit = "{UNITS[k]}" }}')
    return "\n".join(lines) + "\n"


def resolve(case_name: str | None = "C2", params_file=None) -> Params:
    """Parameters for a command: a user file if given, else the built-in case."""
    return load_params_file(params_file) if params_file else case(case_name or "C2")
