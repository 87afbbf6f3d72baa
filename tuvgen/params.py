"""Parameters and cases as data: loading, validation, overrides, and the vector p.

The parameter table (order of p, units, nominal values) is tuvgen/data/parameters.toml and the
cases C1..C6 are tuvgen/data/cases.toml. A user's own vehicle/cable file has the same form as
parameters.toml's entries, as a flat table of ``name = {value = ..., unit = "..."}``::

    # my_vehicle.toml
    [parameters]
    L = { value = 150.0, unit = "m" }
    m_v = { value = 200.0, unit = "kg" }
    ...

Every parameter must be present (no silent defaults); ``tuvgen.params.write_params_file``
writes a complete file for a case, to start from.
"""
from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, field
from importlib import resources

import numpy as np


class ParameterError(ValueError):
    """A parameter file, case name or override is invalid; the message names the key and the fix."""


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
_CASES = _data("cases.toml")
CASES: list[str] = sorted(_CASES)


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


@dataclass(frozen=True)
class Params:
    """A complete, validated parameter set (SI). ``vector()`` gives p in generated-code order."""

    values: dict
    label: str = "custom"
    notes: tuple = field(default_factory=tuple)

    def __getitem__(self, k):
        return self.values[k]

    def vector(self) -> np.ndarray:
        """p, shape (len(NAMES),), in the order of parameters.toml."""
        return np.array([self.values[k] for k in NAMES], dtype=float)

    def replace(self, **kw) -> "Params":
        unknown = [k for k in kw if k not in INDEX]
        if unknown:
            raise ParameterError(f"unknown parameter(s) {', '.join(unknown)}; known: {', '.join(NAMES)}")
        v = dict(self.values)
        v.update({k: float(x) for k, x in kw.items()})
        out = Params(v, self.label, self.notes)
        validate(out.values)
        return out

    def perturbed(self, *, hydro_scale: float = 1.0, payload_scale: float = 1.0, v0: float | None = None) -> "Params":
        """Sweep overrides without editing files.

        hydro_scale multiplies every hydrodynamic force coefficient (CD_*, CL_*1, CL_v1);
        payload_scale multiplies the vehicle mass m_v; v0 sets the towing speed [m/s].
        """
        for name, val in (("hydro_scale", hydro_scale), ("payload_scale", payload_scale)):
            if not (math.isfinite(val) and val > 0):
                raise ParameterError(f"{name} must be a positive number, got {val!r}")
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
        validate(v)
        return Params(v, self.label, tuple(notes))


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
    for e in SPEC:
        k = e["name"]
        val = values[k]
        if not isinstance(val, (int, float)) or isinstance(val, bool) or not math.isfinite(val):
            raise ParameterError(f"parameter {k} must be a finite number in {e['unit']}, got {val!r}")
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
    return Params(v, key)


def load_params_file(path) -> Params:
    """Read and validate a user's parameter file (TOML, or JSON with the same structure)."""
    import json
    from pathlib import Path

    path = Path(path)
    if not path.is_file():
        raise ParameterError(f"parameter file {path} not found (write one with: python -m tuvgen.params --case C2 > {path.name})")
    try:
        raw = path.read_bytes()
        data = json.loads(raw) if path.suffix == ".json" else tomllib.loads(raw.decode())
    except (tomllib.TOMLDecodeError, json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise ParameterError(f"parameter file {path} is malformed: {exc}") from None
    table = data.get("parameters")
    if not isinstance(table, dict):
        raise ParameterError(f"parameter file {path} has no [parameters] table")
    values = {}
    for k, entry in table.items():
        if k not in INDEX:
            raise ParameterError(f"{path}: unknown parameter {k!r}; known: {', '.join(NAMES)}")
        if not isinstance(entry, dict) or "value" not in entry or "unit" not in entry:
            raise ParameterError(f"{path}: parameter {k} must be {{ value = <number>, unit = \"{UNITS[k]}\" }}")
        if entry["unit"].replace(" ", "") != UNITS[k].replace(" ", ""):
            raise ParameterError(f"{path}: parameter {k} has unit {entry['unit']!r}, expected {UNITS[k]!r} (SI)")
        values[k] = entry["value"]
    try:
        validate(values)
    except ParameterError as exc:
        raise ParameterError(f"{path}: {exc}") from None
    return Params({k: float(values[k]) for k in NAMES}, label=str(data.get("label", path.stem)))


def params_file_text(p: Params) -> str:
    """A complete TOML parameter file for p (reads back to the same values exactly)."""
    lines = [f'label = "{p.label}"', "", "[parameters]"]
    for k in NAMES:
        lines.append(f'{k} = {{ value = {p.values[k]!r}, unit = "{UNITS[k]}" }}')
    return "\n".join(lines) + "\n"


def resolve(case_name: str | None = "C2", params_file=None) -> Params:
    """Parameters for a command: a user file if given, else the built-in case."""
    return load_params_file(params_file) if params_file else case(case_name or "C2")


def main(argv=None) -> int:
    import argparse
    import sys

    ap = argparse.ArgumentParser(prog="python -m tuvgen.params",
                                 description="Print a complete parameter file (TOML, SI units) for a built-in case.")
    ap.add_argument("--case", default="C2", help=f"one of {', '.join(CASES)} (default C2)")
    a = ap.parse_args(argv)
    try:
        sys.stdout.write(params_file_text(case(a.case)))
    except ParameterError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    import sys

    sys.exit(main())
