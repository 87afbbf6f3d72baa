"""Sea conditions as one validated data file (--conditions FILE.toml), with units:

    [current]
    c0 = { value = 0.3, unit = "m/s" }        # at the surface
    c1 = { value = -0.002, unit = "1/s" }     # shear (c(z) = c0 + c1 z, z down)
    [sea]                                     # or [heave] amplitude/period for a regular swell
    Hs = { value = 2.0, unit = "m" }
    Tp = { value = 8.0, unit = "s" }
    gamma = { value = 3.3, unit = "-" }
    seed = 1
"""
from __future__ import annotations

import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from tuvgen.errors import ParameterError
from tuvgen.sea.current import Current
from tuvgen.sea.waves import Heave, realise_sea, regular_heave

_UNITS = {"current": {"c0": "m/s", "c1": "1/s"}, "sea": {"Hs": "m", "Tp": "s", "gamma": "-"},
          "heave": {"amplitude": "m", "period": "s"}}


@dataclass(frozen=True)
class Conditions:
    """The current and the tow-point heave of one run (None: still water, a steady ship)."""

    current: Current = field(default_factory=Current)
    heave: Heave | None = None
    source: str = "calm"


def load_conditions_file(path) -> Conditions:
    """Read and validate a conditions file; every unknown key, missing unit or bad value is a one-line error."""
    path = Path(path)
    if not path.is_file():
        raise ParameterError(f"conditions file {path} not found")
    try:
        data = tomllib.loads(path.read_text())
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise ParameterError(f"conditions file {path} is malformed: {exc}") from None
    unknown = set(data) - set(_UNITS)
    if unknown:
        raise ParameterError(f"{path}: unknown section(s) {sorted(unknown)}; known: {', '.join(_UNITS)}")
    if "sea" in data and "heave" in data:
        raise ParameterError(f"{path}: give either [sea] (irregular) or [heave] (regular), not both")
    vals = {}
    for sec, table in data.items():
        for k, entry in table.items():
            if sec == "sea" and k == "seed":
                if not isinstance(entry, int):
                    raise ParameterError(f"{path}: [sea] seed must be an integer, got {entry!r}")
                vals[(sec, k)] = entry
                continue
            if k not in _UNITS[sec]:
                raise ParameterError(f"{path}: [{sec}] unknown key {k!r}; known: {', '.join(_UNITS[sec])}")
            if not isinstance(entry, dict) or "value" not in entry or "unit" not in entry:
                raise ParameterError(f"{path}: [{sec}] {k} must be {{ value = <number>, unit = \"{_UNITS[sec][k]}\" }}")
            if str(entry["unit"]).replace(" ", "") != _UNITS[sec][k]:
                raise ParameterError(f"{path}: [{sec}] {k} has unit {entry['unit']!r}, expected {_UNITS[sec][k]!r}")
            if not isinstance(entry["value"], (int, float)) or isinstance(entry["value"], bool):
                raise ParameterError(f"{path}: [{sec}] {k} must be a number, got {entry['value']!r}")
            vals[(sec, k)] = float(entry["value"])
    current = Current(vals.get(("current", "c0"), 0.0), vals.get(("current", "c1"), 0.0))
    heave = None
    if "sea" in data:
        for k in ("Hs", "Tp"):
            if ("sea", k) not in vals:
                raise ParameterError(f"{path}: [sea] needs {k} [{_UNITS['sea'][k]}]")
        heave = realise_sea(vals[("sea", "Hs")], vals[("sea", "Tp")], vals.get(("sea", "gamma"), 3.3),
                            seed=vals.get(("sea", "seed"), 0))
    elif "heave" in data:
        for k in ("amplitude", "period"):
            if ("heave", k) not in vals:
                raise ParameterError(f"{path}: [heave] needs {k} [{_UNITS['heave'][k]}]")
        heave = regular_heave(vals[("heave", "amplitude")], vals[("heave", "period")])
    return Conditions(current, heave, path.name)
