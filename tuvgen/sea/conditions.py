"""Sea conditions as one validated data file (--conditions FILE.toml), with units:

    [current]
    c0 = { value = 0.3, unit = "m/s" }        # at the surface
    c1 = { value = -0.002, unit = "1/s" }     # shear (c(z) = c0 + c1 z, z down)
    # or a measured profile, fitted by least squares (tuvgen.sea.fit_current):
    # depths = { value = [0, 25, 50, 100], unit = "m" }
    # speeds = { value = [0.35, 0.30, 0.24, 0.12], unit = "m/s" }
    gust_rms = { value = 0.05, unit = "m/s" }   # optional slow gusts of c0 (tuvgen.sea.Gusts)
    gust_period = { value = 190, unit = "s" }  # their characteristic period (default 190 s: 60-600 s)
    [sea]                                     # an irregular sea
    Hs = { value = 2.0, unit = "m" }
    Tp = { value = 8.0, unit = "s" }
    gamma = { value = 3.3, unit = "-" }
    seed = 1
    depth = { value = 200, unit = "m" }      # optional: the water depth of --wave-kinematics (default deep)
    heading = "head"                          # optional: the waves against the tow (head) or with it (following)
    [ship]                                    # the ship's heave RAO at the tow point (default: |RAO| 1, phase 0)
    omega = { value = [0.2, 0.6, 1.0, 1.5], unit = "rad/s" }
    rao = { value = [1.0, 0.9, 0.4, 0.1], unit = "-" }
    phase = { value = [0, -10, -60, -120], unit = "deg" }
    surge_rao = { value = [0.9, 0.7, 0.3, 0.05], unit = "m/m" }   # optional: the ship's surge at the tow point
    surge_phase = { value = [90, 80, 40, 0], unit = "deg" }       # (per m of surface elevation): a towing-speed signal
    # or [heave]: amplitude = {..., unit = "m"} and period = {..., unit = "s"} (a regular swell), or
    # file = "heave.csv" (a measured tow-point heave: columns t_s, z0_m; relative to this file)
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from tuvgen.errors import ParameterError
from tuvgen.sea.current import Current, fit_current
from tuvgen.sea.gusts import DEFAULT_PERIOD, Gusts
from tuvgen.sea.waves import Heave, HeaveRecord, read_heave_record, realise_sea, record_samples, regular_heave

_UNITS = {"current": {"c0": "m/s", "c1": "1/s", "depths": "m", "speeds": "m/s", "gust_rms": "m/s",
                     "gust_period": "s"},
          "sea": {"Hs": "m", "Tp": "s", "gamma": "-", "depth": "m"}, "heave": {"amplitude": "m", "period": "s"},
          "ship": {"omega": "rad/s", "rao": "-", "phase": "deg", "surge_rao": "m/m", "surge_phase": "deg"}}
_TABLES = {("current", "depths"), ("current", "speeds"), ("ship", "omega"), ("ship", "rao"), ("ship", "phase"),
           ("ship", "surge_rao"), ("ship", "surge_phase")}


@dataclass(frozen=True)
class Conditions:
    """The current and the tow-point heave of one run (None: still water, a steady ship)."""

    current: Current = field(default_factory=Current)
    heave: Heave | None = None
    source: str = "calm"
    gusts: Gusts | None = None


@dataclass(frozen=True)
class SeaState:
    """Sea conditions as asked (not yet realised): a current, and a regular swell (amplitude [m], period [s])
    or an irregular JONSWAP sea (Hs [m], Tp [s], gamma [-]) with its seed, or a measured heave record
    ((t [s], z0 [m] down, name)); build_up [s] over which the ship's motion grows from rest (None: two
    periods, a record's mean zero-up-crossing period); rao: the ship's heave response to the irregular sea,
    (omega [rad/s], |RAO| [-], phase [rad]) tuples (None: the tow point follows the surface); gusts: slow
    fluctuations of the surface current (RMS [m/s], characteristic period [s]; tuvgen.sea.Gusts), realised from
    the same seed (their own random stream); surge_rao: the ship's surge at the tow point per metre of surface
    elevation, (omega [rad/s], |RAO| [m/m], phase [rad]) tuples (None: no surge), realised with the heave (its
    surge, a towing-speed signal). heave(seed) and gust(seed) realise one run's."""

    current: Current = field(default_factory=Current)
    regular: tuple | None = None
    irregular: tuple | None = None
    seed: int = 0
    build_up: float | None = None
    source: str = "calm"
    rao: tuple | None = None
    record: tuple | None = None
    gusts: tuple | None = None
    surge_rao: tuple | None = None
    # the waves' own water motion (--wave-kinematics, tuvgen.sea.kinematics): on or off, and the water depth [m]
    # (inf: deep water; a conditions file's [sea] depth) and the waves' heading ([sea] heading: head | following)
    kinematics: bool = False
    waves: tuple = (math.inf, "head")

    def __post_init__(self):
        given = [k for k, v in (("a regular swell (--heave A:T)", self.regular),
                                ("an irregular sea (--sea)", self.irregular),
                                ("a heave record (--heave FILE.csv)", self.record)) if v is not None]
        if len(given) > 1:
            raise ParameterError(f"give one tow-point motion, not both {' and '.join(given)}")
        if not isinstance(self.seed, int) or isinstance(self.seed, bool) or not 0 <= self.seed < 2 ** 63:
            raise ParameterError(f"seed must be an integer in 0 .. 2^63 - 1 (numpy's generator takes no negative "
                                 f"seed), got {self.seed!r}", field="seed")
        if self.regular is not None:
            regular_heave(*self.regular)  # validates
        if self.irregular is not None:
            realise_sea(*self.irregular, n=8, rao=self.rao, surge_rao=self.surge_rao)
        if (self.rao is not None or self.surge_rao is not None) and self.irregular is None:
            raise ParameterError("a ship RAO ([ship]) shapes an irregular sea's surface into the tow point's heave "
                                 "and surge: it needs [sea] (a regular [heave] or a record is the ship's motion already)")
        if self.record is not None:
            self._record()  # validates (and caches the spline)
        if self.build_up is not None and not (math.isfinite(self.build_up) and self.build_up >= 0):
            raise ParameterError(f"build_up must be >= 0 s, got {self.build_up!r}", field="build_up")
        if self.kinematics and self.regular is None and self.irregular is None:
            raise ParameterError("kinematics moves the water with the sea's harmonics: give irregular HS:TP, "
                                 "regular A:T or a conditions file with [sea] or [heave] amplitude, period",
                                 field=("kinematics", "irregular", "regular"))
        from tuvgen.sea.kinematics import WaveField
        WaveField(np.zeros(1), np.ones(1), np.zeros(1), float(self.waves[0]), self.waves[1])  # validates
        if self.gusts is not None:
            if len(self.gusts) != 2:
                raise ParameterError(f"gusts need (RMS [m/s], period [s]), got {self.gusts!r}")
            Gusts(*self.gusts)  # validates

    @property
    def period(self) -> float | None:
        if self.record is not None:
            return self._record().mean_period
        return self.regular[1] if self.regular else (self.irregular[1] if self.irregular else None)

    @property
    def tow_moving(self) -> bool:
        """The tow point moves (a swell, a sea or a record)."""
        return self.regular is not None or self.irregular is not None or self.record is not None

    @property
    def moving(self) -> bool:
        """The environment moves along a run (the tow point, or gusts of the current): it never settles."""
        return self.tow_moving or self.gusts is not None

    def _build_up(self) -> float:
        """The build-up [s]: given, else two periods of the ship's motion, else (gusts alone) the shortest period
        of the gusts' band (60 s at the default 190 s)."""
        if self.build_up is not None:
            return self.build_up
        if self.tow_moving:
            return 2 * self.period
        return Gusts(*self.gusts).band[0] if self.gusts is not None else 0.0

    def gust(self, seed: int | None = None) -> Gusts | None:
        """The gusts of one run (seed: the run's, default the state's), with the build-up; None without."""
        if self.gusts is None:
            return None
        return Gusts(*self.gusts, seed=int(self.seed if seed is None else seed), build_up=self._build_up())

    def _record(self, build_up: float = 0.0) -> HeaveRecord:
        return _heave_record(self.record, float(build_up))

    def heave(self, seed: int | None = None) -> Heave | HeaveRecord | None:
        """The tow-point heave of one run (seed: the run's, default the state's), with its build-up."""
        if not self.tow_moving:
            return None
        B = self._build_up()
        if self.record is not None:
            return self._record(B)
        if self.regular is not None:
            h = regular_heave(*self.regular).with_build_up(B)
        else:
            h = realise_sea(*self.irregular, seed=self.seed if seed is None else seed, rao=self.rao,
                            surge_rao=self.surge_rao).with_build_up(B)
        return h.with_kinematics(*self.waves) if self.kinematics else h

    def spec_sea(self, seed: int | None = None) -> dict | None:
        """The run spec's "sea" entry (tuvgen.studies.spec.run_spec) realised from seed (None: the state's):
        None for a steady tow point."""
        if not self.moving:
            return None
        out = {"regular": list(self.regular) if self.regular else None,
               "irregular": list(self.irregular) if self.irregular else None, "build_up": self.build_up,
               "seed": int(self.seed if seed is None else seed)}
        if self.rao is not None:  # content, not a file name: the store key follows the table's values
            out["rao"] = [list(map(float, v)) for v in self.rao]
        if self.record is not None:
            out["record"] = {"t": self.record[0], "z0": self.record[1],  # shared, not copied per run
                             "name": str(self.record[2])}
        if self.gusts is not None:  # only where given: a spec without gusts keeps its content (and key)
            out["gusts"] = [float(v) for v in self.gusts]
        if self.surge_rao is not None:  # likewise
            out["surge_rao"] = [list(map(float, v)) for v in self.surge_rao]
        if self.kinematics:  # likewise: the water's own motion
            out["kinematics"] = {"depth": None if math.isinf(self.waves[0]) else float(self.waves[0]),
                                 "heading": self.waves[1]}
        return out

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
                "record": None if self.record is None else {k: v for k, v in self._record().describe().items()
                                                             if k != "build_up_s"},
                "ship_rao": None if self.rao is None else {"omega_rad_s": list(self.rao[0]), "rao": list(self.rao[1]),
                                                           "phase_deg": [math.degrees(v) for v in self.rao[2]]},
                "gusts": None if self.gusts is None else {"rms_m_s": self.gusts[0], "period_s": self.gusts[1]},
                "ship_surge_rao": None if self.surge_rao is None else {
                    "omega_rad_s": list(self.surge_rao[0]), "rao_m_m": list(self.surge_rao[1]),
                    "phase_deg": [math.degrees(v) for v in self.surge_rao[2]]},
                "wave_kinematics": None if not self.kinematics else {
                    "water_depth_m": None if math.isinf(self.waves[0]) else self.waves[0], "heading": self.waves[1]},
                "seed": self.seed, "build_up_s": self._build_up() if self.moving else self.build_up,
                "source": self.source}

    def text(self) -> str:
        parts = []
        if self.current.c0 or self.current.c1:
            parts.append(f"current {self.current.c0:.4g} m/s" + (f" {self.current.c1:+.4g} 1/s x z" if self.current.c1 else ""))
        if self.regular:
            parts.append(f"regular heave {self.regular[0]:g} m at {self.regular[1]:g} s")
        if self.irregular:
            parts.append(f"JONSWAP sea Hs {self.irregular[0]:g} m, Tp {self.irregular[1]:g} s, gamma "
                         f"{self.irregular[2]:g} (seed {self.seed})"
                         + (f" through the ship's RAO ({len(self.rao[0])} points)" if self.rao else "")
                         + (", with the ship's surge" if self.surge_rao else ""))
        if self.kinematics:
            parts.append("with the waves' water motion (" + ("deep water" if math.isinf(self.waves[0]) else
                                                           f"water {self.waves[0]:g} m deep") + f", {self.waves[1]} seas)")
        if self.gusts:
            parts.append(f"gusts of the current RMS {self.gusts[0]:g} m/s, period {self.gusts[1]:g} s")
        if self.record:
            r = self._record()
            parts.append(f"heave record {r.source} ({r.t.size} samples, {r.duration:g} s, Hs {r.significant_height:.3g} m)")
        return ", ".join(parts) or "calm (still water, steady tow point)"


@lru_cache(maxsize=8)
def _heave_record(record: tuple, build_up: float) -> HeaveRecord:
    """A record's spline, built once per (samples, build-up): a study realises the same record for every run."""
    return HeaveRecord(record[0], record[1], build_up, record[2])


def load_conditions_file(path) -> Conditions:
    """Read and validate a conditions file and realise its sea (its seed); see load_sea_state."""
    st = load_sea_state(path)
    return Conditions(st.current, st.heave(), st.source, st.gust())


def load_sea_state(path) -> SeaState:
    """Read and validate a conditions file; every unknown key, missing unit or bad value is a one-line error."""
    from tuvgen.datafile import entry_value, read_sections
    path, data = read_sections(path, "conditions", _UNITS)
    if not data:
        raise ParameterError(f"conditions file {path} is empty: give at least one of [current], [sea], [heave], "
                             f"[ship] (still water and a steady tow point need no conditions file)")
    if "sea" in data and "heave" in data:
        raise ParameterError(f"{path}: give either [sea] (irregular) or [heave] (regular or a record), not both")
    vals = {}
    for sec, table in data.items():
        for k, entry in table.items():
            if sec == "sea" and k == "seed":
                if not isinstance(entry, int) or isinstance(entry, bool) or not 0 <= entry < 2 ** 63:
                    raise ParameterError(f"{path}: [sea] seed must be an integer in 0 .. 2^63 - 1, got {entry!r}"[:300])
                vals[(sec, k)] = entry
                continue
            if sec == "sea" and k == "heading":
                from tuvgen.sea.kinematics import HEADINGS
                if entry not in HEADINGS:
                    raise ParameterError(f"{path}: [sea] heading must be one of {', '.join(HEADINGS)} (the waves "
                                         f"against or with the tow), got {entry!r}"[:300])
                vals[(sec, k)] = entry
                continue
            if sec == "heave" and k == "file":
                if not isinstance(entry, str):
                    raise ParameterError(f"{path}: [heave] file must be a CSV path (columns t_s, z0_m), got {entry!r}")
                vals[(sec, k)] = entry
                continue
            if k not in _UNITS[sec]:
                extra = ", file" if sec == "heave" else (", seed" if sec == "sea" else "")
                raise ParameterError(f"{path}: [{sec}] unknown key {k!r}; known: {', '.join(_UNITS[sec])}{extra}")
            vals[(sec, k)] = entry_value(path, f"[{sec}] {k}", entry, _UNITS[sec][k], table=(sec, k) in _TABLES)
    source = path.name
    has = lambda *keys: [k for k in keys if k in vals]
    if has(("current", "depths"), ("current", "speeds")):
        if has(("current", "c0"), ("current", "c1")):
            raise ParameterError(f"{path}: [current] takes c0, c1 or a profile (depths, speeds), not both")
        if len(has(("current", "depths"), ("current", "speeds"))) < 2:
            raise ParameterError(f"{path}: [current] a profile needs both depths [m] and speeds [m/s]")
        if min(vals[("current", "depths")]) < 0:
            raise ParameterError(f"{path}: [current] depths must be >= 0 m (below the surface, z down), got "
                                 f"{vals[('current', 'depths')]}"[:300])
        try:
            current, rms = fit_current(vals[("current", "depths")], vals[("current", "speeds")])
        except ParameterError as exc:
            raise ParameterError(f"{path}: [current] depths, speeds: {exc}") from None
        source += f" (current fitted to {len(vals[('current', 'depths')])} depths, RMS residual {rms:.3g} m/s)"
    else:
        current = Current(vals.get(("current", "c0"), 0.0), vals.get(("current", "c1"), 0.0))
    regular = irregular = record = rao = None
    if "sea" in data:
        for k in ("Hs", "Tp"):
            if ("sea", k) not in vals:
                raise ParameterError(f"{path}: [sea] needs {k} [{_UNITS['sea'][k]}]")
        irregular = (vals[("sea", "Hs")], vals[("sea", "Tp")], vals.get(("sea", "gamma"), 3.3))
    elif "heave" in data:
        if ("heave", "file") in vals:
            if has(("heave", "amplitude"), ("heave", "period")):
                raise ParameterError(f"{path}: [heave] takes amplitude and period (a regular swell) or a file, not both")
            f = path.parent / vals[("heave", "file")]
            try:
                record = record_samples(read_heave_record(f))
            except ParameterError as exc:
                raise ParameterError(f"{path}: [heave] file: {exc}") from None
        else:
            for k in ("amplitude", "period"):
                if ("heave", k) not in vals:
                    raise ParameterError(f"{path}: [heave] needs {k} [{_UNITS['heave'][k]}] (or file = a CSV record)")
            regular = (vals[("heave", "amplitude")], vals[("heave", "period")])
    surge_rao = None
    if "ship" in data:
        surge = has(("ship", "surge_rao"), ("ship", "surge_phase"))
        heave_keys = ("omega", "rao", "phase") if not surge or has(("ship", "rao"), ("ship", "phase")) else ("omega",)
        missing = [k for k in heave_keys if ("ship", k) not in vals]
        if missing:
            raise ParameterError(f"{path}: [ship] needs omega [rad/s], rao [-] and phase [deg]; missing {', '.join(missing)}")
        if len(surge) == 1:
            raise ParameterError(f"{path}: [ship] the surge needs both surge_rao [m/m] and surge_phase [deg]")
        w = vals[("ship", "omega")]
        if any(b <= a for a, b in zip(w, w[1:])) or min(w) < 0:
            raise ParameterError(f"{path}: [ship] omega must increase (>= 0 rad/s), got omega {w}"[:300])
        for a, b in (("rao", "phase"), ("surge_rao", "surge_phase")):
            if ("ship", a) not in vals:
                continue
            amp, ph = vals[("ship", a)], vals[("ship", b)]
            if not (len(w) == len(amp) == len(ph) >= 2):
                raise ParameterError(f"{path}: [ship] omega, {a} and {b} need the same length >= 2, got "
                                     f"{len(w)}, {len(amp)}, {len(ph)}")
            if min(amp) < 0:
                raise ParameterError(f"{path}: [ship] {a} must be >= 0, got {amp}"[:300])
            table = (tuple(w), tuple(amp), tuple(math.radians(v) for v in ph))
            rao, surge_rao = (table, surge_rao) if a == "rao" else (rao, table)
    gusts = None
    if has(("current", "gust_rms")):
        gusts = (vals[("current", "gust_rms")], vals.get(("current", "gust_period"), DEFAULT_PERIOD))
    elif has(("current", "gust_period")):
        raise ParameterError(f"{path}: [current] gust_period needs gust_rms [m/s]")
    try:
        depth = vals.get(("sea", "depth"), math.inf)
        if not depth > 0:
            raise ParameterError(f"[sea] depth (the water's, for the wave kinematics) must be > 0 m, got {depth!r}")
        return SeaState(current, regular, irregular, int(vals.get(("sea", "seed"), 0)), None, source, rao, record,
                        gusts, surge_rao, waves=(depth, vals.get(("sea", "heading"), "head")))
    except ParameterError as exc:  # the SeaState's fields as the file's sections (irregular: -> [sea])
        msg = str(exc)
        for field, section in (("irregular", "[sea]"), ("regular", "[heave]")):
            if field in getattr(exc, "fields", ()) and msg.startswith(f"{field}: "):
                msg = f"{section} {msg[len(field) + 2:]}"
        raise ParameterError(f"{path}: {msg}") from None
