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

import math
from dataclasses import dataclass, field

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


@dataclass(frozen=True)
class SeaState:
    """Sea conditions as asked (not yet realised): a current, and a regular swell (amplitude [m], period [s])
    or an irregular JONSWAP sea (Hs [m], Tp [s], gamma [-]) with its seed; build_up [s] over which the ship's
    motion grows from rest (None: two periods). heave(seed) realises one run's tow-point motion."""

    current: Current = field(default_factory=Current)
    regular: tuple | None = None
    irregular: tuple | None = None
    seed: int = 0
    build_up: float | None = None
    source: str = "calm"

    def __post_init__(self):
        if self.regular is not None and self.irregular is not None:
            raise ParameterError("give either a regular swell (--heave) or an irregular sea (--sea), not both")
        if self.regular is not None:
            regular_heave(*self.regular)  # validates
        if self.irregular is not None:
            realise_sea(*self.irregular, n=8)
        if self.build_up is not None and not (math.isfinite(self.build_up) and self.build_up >= 0):
            raise ParameterError(f"--build-up must be >= 0 s, got {self.build_up!r}")

    @property
    def period(self) -> float | None:
        return self.regular[1] if self.regular else (self.irregular[1] if self.irregular else None)

    @property
    def moving(self) -> bool:
        return self.regular is not None or self.irregular is not None

    def heave(self, seed: int | None = None) -> Heave | None:
        """The tow-point heave of one run (seed: the run's, default the state's), with its build-up."""
        if not self.moving:
            return None
        B = 2 * self.period if self.build_up is None else self.build_up
        if self.regular is not None:
            return regular_heave(*self.regular).with_build_up(B)
        return realise_sea(*self.irregular, seed=self.seed if seed is None else seed).with_build_up(B)

    def spec_sea(self, seed: int | None = None) -> dict | None:
        """The run spec's "sea" entry (tuvgen.studies.spec.run_spec) realised from seed (None: the state's):
        None for a steady tow point."""
        if not self.moving:
            return None
        return {"regular": list(self.regular) if self.regular else None,
                "irregular": list(self.irregular) if self.irregular else None, "build_up": self.build_up,
                "seed": int(self.seed if seed is None else seed)}

    def spec_current(self, c0: float | None = None):
        """The run spec's "current" entry (c0 [m/s], c1 [1/s]) with an optional surface current c0 in place of
        the state's; None in still water (a still-water spec stays what it always was)."""
        c0 = self.current.c0 if c0 is None else c0
        return (c0, self.current.c1) if (c0 or self.current.c1) else None

    def describe(self) -> dict:
        return {"current": {"c0": self.current.c0, "c1": self.current.c1},
                "heave": None if self.regular is None else {"amplitude_m": self.regular[0], "period_s": self.regular[1]},
                "sea": None if self.irregular is None else {"Hs_m": self.irregular[0], "Tp_s": self.irregular[1],
                                                             "gamma": self.irregular[2]},
                "seed": self.seed, "build_up_s": (2 * self.period if self.build_up is None and self.moving
                                                  else self.build_up), "source": self.source}

    def text(self) -> str:
        parts = []
        if self.current.c0 or self.current.c1:
            parts.append(f"current {self.current.c0:g} m/s" + (f" + {self.current.c1:g} 1/s z" if self.current.c1 else ""))
        if self.regular:
            parts.append(f"regular heave {self.regular[0]:g} m at {self.regular[1]:g} s")
        if self.irregular:
            parts.append(f"JONSWAP sea Hs {self.irregular[0]:g} m, Tp {self.irregular[1]:g} s, gamma "
                         f"{self.irregular[2]:g} (seed {self.seed})")
        return ", ".join(parts) or "calm (still water, steady tow point)"


def load_conditions_file(path) -> Conditions:
    """Read and validate a conditions file and realise its sea (its seed); see load_sea_state."""
    st = load_sea_state(path)
    return Conditions(st.current, st.heave(), st.source)


def load_sea_state(path) -> SeaState:
    """Read and validate a conditions file; every unknown key, missing unit or bad value is a one-line error."""
    from tuvgen.datafile import read_sections
    path, data = read_sections(path, "conditions", _UNITS)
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
    regular = irregular = None
    if "sea" in data:
        for k in ("Hs", "Tp"):
            if ("sea", k) not in vals:
                raise ParameterError(f"{path}: [sea] needs {k} [{_UNITS['sea'][k]}]")
        irregular = (vals[("sea", "Hs")], vals[("sea", "Tp")], vals.get(("sea", "gamma"), 3.3))
    elif "heave" in data:
        for k in ("amplitude", "period"):
            if ("heave", k) not in vals:
                raise ParameterError(f"{path}: [heave] needs {k} [{_UNITS['heave'][k]}]")
        regular = (vals[("heave", "amplitude")], vals[("heave", "period")])
    return SeaState(current, regular, irregular, int(vals.get(("sea", "seed"), 0)), None, path.name)
