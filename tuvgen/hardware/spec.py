"""The hardware the controller runs on, as one validated data file (--hardware FILE.toml) and options.

    # my_hardware.toml: every value with its unit (degrees at this edge, radians inside)
    [computer]
    rate = { value = 50.0, unit = "Hz" }           # the controller's sample rate f_c
    observer = "zoh"                               # observer discretisation: zoh[:M], rk4[:M] or euler[:M]
    [sensors]
    sigma_depth = { value = 0.05, unit = "m" }     # white noise, standard deviation per sample
    sigma_attitude = { value = 0.2, unit = "deg" }
    bias_depth = { value = 0.0, unit = "m" }
    bias_attitude = { value = 0.0, unit = "deg" }
    quantum_depth = { value = 0.01, unit = "m" }   # quantisation step (0: none)
    quantum_attitude = { value = 0.0, unit = "deg" }
    delay = { value = 1, unit = "samples" }        # measurement delay
    seed = 1                                       # of the noise (numpy), for reproducible runs
    [servo]                                        # a first-order lag per wing (absent: ideal wings)
    tau = { value = 0.1, unit = "s" }
    rate_limit = { value = 60.0, unit = "deg/s" }
    limit = { value = 30.0, unit = "deg" }         # position limit (default: the controller's --u-limit)

Every key must be known and carry its unit (tuvgen's parameter-file style, tuvgen.model.params); a
missing section means ideal sensors (no noise, bias, quantisation or delay) or ideal wings (the command
itself, held). Options override the file: --rate 50, --noise 0.05,0.2 (sigma_depth [m],
sigma_attitude [deg]), --servo 0.1:60 (tau [s]:rate limit [deg/s]), --discretisation rk4:2.
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from tuvgen.errors import ParameterError

DISCRETISATIONS = {
    "zoh": "zoh[:M], exact ZOH discretisation of the observer's linearisation at the design point over M "
           "sub-steps per sample, the nonlinear remainder held over each (for the Kalman filter, whose model is "
           "linear, exact with M = 1)",
    "rk4": "rk4[:M], M classical Runge-Kutta sub-steps of the observer's ODE per sample",
    "euler": "euler[:M], M forward-Euler sub-steps per sample (the naive method, for comparison)",
}
OBSERVER_SUBSTEP = 5e-3  # [s] without :M, a peaking (high-gain) observer takes sub-steps of at most this
DEFAULT_DISCRETISATION = "zoh"
PLANT_STEP_MAX = 1e-3  # [s] the plant's RK4 step between samples is at most this (checked against 0.25 ms)

# section -> key -> unit as written in the file; the conversion to SI happens in load_hardware_file
_UNITS = {
    "computer": {"rate": "Hz", "observer": None},
    "sensors": {"sigma_depth": "m", "sigma_attitude": "deg", "bias_depth": "m", "bias_attitude": "deg",
                "quantum_depth": "m", "quantum_attitude": "deg", "delay": "samples", "seed": None},
    "servo": {"tau": "s", "rate_limit": "deg/s", "limit": "deg"},
}


@dataclass(frozen=True)
class Discretisation:
    """How the observer's ODE becomes a sample-to-sample map: method (zoh, rk4, euler) and its sub-steps
    per sample (0: chosen from the rate, tuvgen.hardware.discrete.resolve: sub-steps of at most
    OBSERVER_SUBSTEP for a peaking observer, else 1). y and u are held over the sample."""

    method: str = DEFAULT_DISCRETISATION
    substeps: int = 0

    @property
    def text(self) -> str:
        return self.method if self.substeps == 0 else f"{self.method}:{self.substeps}"


def parse_discretisation(text: str) -> Discretisation:
    """'zoh[:M]', 'rk4[:M]' or 'euler[:M]' (M sub-steps per sample, an integer >= 1; without it, chosen from
    the rate)."""
    if isinstance(text, Discretisation):
        return text
    parts = str(text).strip().lower().split(":")
    method = parts[0]
    if method not in DISCRETISATIONS or len(parts) > 2:
        raise ParameterError(f"discretisation must be zoh[:M], rk4[:M] or euler[:M] (M sub-steps per sample), "
                             f"got {text!r}", field="discretisation")
    m = 0
    if len(parts) == 2:
        try:
            m = int(parts[1])
        except ValueError:
            m = 0
        if not 1 <= m <= 1000:
            raise ParameterError(f"discretisation {text!r}: the number of sub-steps M must be an integer in "
                                 f"[1, 1000]", field="discretisation")
    return Discretisation(method, m)


@dataclass(frozen=True)
class Servo:
    """A wing servo: delta' = clip((clip(u_cmd, +-limit) - delta) / tau, +-rate_limit); tau [s] > 0,
    rate_limit [rad/s] > 0 (inf: none), limit [rad] (None: the controller's u_limit)."""

    tau: float
    rate_limit: float = math.inf
    limit: float | None = None


@dataclass(frozen=True)
class Hardware:
    """The controller's computer, sensors and actuators (SI and radians).

    rate [Hz] the sample rate f_c; discretisation of the observer; sigma (2,) white-noise standard
    deviations (depth [m], attitude [rad]); bias (2,) [m, rad]; quantum (2,) quantisation steps [m, rad]
    (0: none); delay [samples] of the measurement; seed of the noise; servo None (ideal wings: the
    command, held) or a Servo; source: where it came from (a file name or 'options')."""

    rate: float = 50.0
    discretisation: Discretisation = field(default_factory=Discretisation)
    sigma: tuple = (0.0, 0.0)
    bias: tuple = (0.0, 0.0)
    quantum: tuple = (0.0, 0.0)
    delay: int = 0
    seed: int = 0
    servo: Servo | None = None
    source: str = "options"

    @property
    def h(self) -> float:
        """The sample period 1/f_c [s]."""
        return 1.0 / self.rate

    @property
    def noisy(self) -> bool:
        return any(s > 0 for s in self.sigma)

    def replace(self, **kw) -> Hardware:
        out = dataclasses.replace(self, **kw)
        validate(out)
        return out

    def to_dict(self) -> dict:
        """The JSON form: SI / rad, *_deg where degrees (README 'JSON output')."""
        s = self.servo
        return {"rate_hz": self.rate, "discretisation": self.discretisation.text,
                "sigma": list(self.sigma), "sigma_attitude_deg": math.degrees(self.sigma[1]),
                "bias": list(self.bias), "quantum": list(self.quantum), "delay_samples": self.delay,
                "seed": self.seed, "source": self.source,
                "servo": None if s is None else {"tau": s.tau, "rate_limit_deg_s": math.degrees(s.rate_limit),
                                                 "limit_deg": None if s.limit is None else math.degrees(s.limit)}}

    def text(self) -> str:
        """One line for people (degrees at the edge)."""
        sens = (f"noise sigma {self.sigma[0]:g} m, {math.degrees(self.sigma[1]):g} deg" if self.noisy else "no noise")
        if any(self.bias):
            sens += f", bias {self.bias[0]:g} m, {math.degrees(self.bias[1]):g} deg"
        if any(self.quantum):
            sens += f", quantum {self.quantum[0]:g} m, {math.degrees(self.quantum[1]):g} deg"
        if self.delay:
            sens += f", delay {self.delay} samples"
        s = self.servo
        act = ("ideal wings" if s is None else
               f"servo tau {s.tau:g} s, rate limit {math.degrees(s.rate_limit):g} deg/s"
               + ("" if s.limit is None else f", limit {math.degrees(s.limit):g} deg"))
        return f"f_c = {self.rate:g} Hz ({self.discretisation.text} observer); {sens}; {act}"


def validate(hw: Hardware) -> Hardware:
    """Raise ParameterError naming the first bad value (with its unit and the field that holds it)."""
    if not (math.isfinite(hw.rate) and 0 < hw.rate <= 1e5):
        raise ParameterError(f"rate must be a sample rate in (0, 1e5] Hz, got {hw.rate:g} Hz", field="rate")
    for name, vals, unit in (("noise sigma", hw.sigma, "m, deg"), ("bias", hw.bias, "m, deg"),
                             ("quantum", hw.quantum, "m, deg")):
        if len(vals) != 2 or not all(isinstance(v, (int, float)) and math.isfinite(v) for v in vals):
            raise ParameterError(f"sensor {name} needs two finite numbers ({unit}), got {vals!r}")
    if min(hw.sigma) < 0:
        raise ParameterError(f"sensor noise sigma must be >= 0, got {hw.sigma[0]:g} m, {math.degrees(hw.sigma[1]):g} deg")
    if min(hw.quantum) < 0:
        raise ParameterError(f"sensor quantum must be >= 0 (0: none), got {hw.quantum[0]:g} m, "
                             f"{math.degrees(hw.quantum[1]):g} deg")
    if not (isinstance(hw.delay, int) and 0 <= hw.delay <= 1000):
        raise ParameterError(f"sensor delay must be an integer number of samples in [0, 1000], got {hw.delay!r}")
    if not isinstance(hw.seed, (int, np.integer)) or hw.seed < 0:
        raise ParameterError(f"the sensor noise's seed (noise_seed) must be an integer >= 0, got {hw.seed!r}",
                             field="noise_seed")
    s = hw.servo
    if s is not None:
        if not (math.isfinite(s.tau) and s.tau > 0):
            raise ParameterError(f"servo time constant tau must be > 0 s, got {s.tau:g} s")
        if s.tau < PLANT_STEP_MAX:  # the plant's RK4 sub-step: a faster lag is unresolved (and unstable in RK4)
            raise ParameterError(f"the servos' time constant tau = {s.tau:g} s is shorter than the plant's "
                                 f"{PLANT_STEP_MAX:g} s step: give tau >= {PLANT_STEP_MAX:g} s, or servo none for ideal "
                                 f"wings", field="servo")
        if not (s.rate_limit > 0):
            raise ParameterError(f"servo rate limit must be > 0 deg/s, got {math.degrees(s.rate_limit):g} deg/s")
        if s.limit is not None and not (math.isfinite(s.limit) and 0 < s.limit < math.pi / 2):
            raise ParameterError(f"servo limit must be a wing angle in (0, 90) deg, got {math.degrees(s.limit):g} deg")
    return hw


def _number(path, sec, key, entry):
    unit = _UNITS[sec][key]
    if not isinstance(entry, dict) or "value" not in entry or "unit" not in entry:
        raise ParameterError(f"{path}: [{sec}] {key} must be {{ value = <number>, unit = \"{unit}\" }}")
    unknown = set(entry) - {"value", "unit"}
    if unknown:
        raise ParameterError(f"{path}: [{sec}] {key} has unknown field(s) {sorted(unknown)}; give value and unit")
    if str(entry["unit"]).replace(" ", "") != unit:
        raise ParameterError(f"{path}: [{sec}] {key} has unit {entry['unit']!r}, expected {unit!r}")
    v = entry["value"]
    no_limit = key == "rate_limit" and isinstance(v, float) and v == math.inf  # inf: no rate limit
    from tuvgen.datafile import finite
    if finite(v) is None and not no_limit:  # finite(): an integer too large for a float too
        raise ParameterError(f"{path}: [{sec}] {key} must be a finite number in {unit}, got {str(v)[:40]!r}")
    return float(v)


def load_hardware_file(path) -> Hardware:
    """Read and validate a hardware file (the module docstring's form); every unknown key, missing unit
    or bad value is a ParameterError naming the file, the section and the key."""
    from tuvgen.datafile import read_sections
    path, data = read_sections(path, "hardware", _UNITS)
    v: dict = {}
    for sec, table in data.items():
        if not isinstance(table, dict):
            raise ParameterError(f"{path}: {sec} must be a [{sec}] table")
        for key, entry in table.items():
            if key not in _UNITS[sec]:
                raise ParameterError(f"{path}: [{sec}] unknown key {key!r}; known: {', '.join(_UNITS[sec])}")
            if key == "seed":
                if not isinstance(entry, int) or isinstance(entry, bool) or entry < 0:
                    raise ParameterError(f"{path}: [sensors] seed must be an integer >= 0, got {entry!r}")
                v[key] = entry
            elif key == "observer":
                if not isinstance(entry, str):
                    raise ParameterError(f"{path}: [computer] observer must be a string: zoh[:M], rk4[:M] or "
                                         f"euler[:M]")
                try:
                    v[key] = parse_discretisation(entry)
                except ParameterError as exc:
                    raise ParameterError(f"{path}: [computer] observer: {exc}") from None
            else:
                v[key] = _number(path, sec, key, entry)
    if "delay" in v and v["delay"] != int(v["delay"]):
        raise ParameterError(f"{path}: [sensors] delay must be a whole number of samples, got {v['delay']:g}")
    servo = None
    if "servo" in data:
        if "tau" not in v:
            raise ParameterError(f"{path}: [servo] needs tau [s] (the wing servo's time constant)")
        servo = Servo(v["tau"], math.radians(v.get("rate_limit", math.inf)),
                      math.radians(v["limit"]) if "limit" in v else None)
    hw = Hardware(rate=v.get("rate", Hardware.rate), discretisation=v.get("observer", Discretisation()),
                  sigma=(v.get("sigma_depth", 0.0), math.radians(v.get("sigma_attitude", 0.0))),
                  bias=(v.get("bias_depth", 0.0), math.radians(v.get("bias_attitude", 0.0))),
                  quantum=(v.get("quantum_depth", 0.0), math.radians(v.get("quantum_attitude", 0.0))),
                  delay=int(v.get("delay", 0)), seed=int(v.get("seed", 0)), servo=servo, source=path.name)
    try:
        return validate(hw)
    except ParameterError as exc:
        raise ParameterError(f"{path}: {exc}") from None


def parse_noise(text: str) -> tuple[float, float]:
    """--noise SIGMA_DEPTH,SIGMA_ATTITUDE ([m], [deg]) -> (sigma_depth [m], sigma_attitude [rad])."""
    try:
        vals = [float(s) for s in str(text).split(",")]
    except ValueError:
        vals = []
    if len(vals) != 2 or not all(math.isfinite(s) for s in vals):
        raise ParameterError(f"noise must be SIGMA_DEPTH,SIGMA_ATTITUDE ([m], [deg]), e.g. 0.05,0.2; got {text!r}",
                             field="noise")
    if min(vals) < 0:
        raise ParameterError(f"noise: each sigma must be >= 0, got {text!r} (m, deg)", field="noise")
    return vals[0], math.radians(vals[1])


def parse_servo(text: str) -> Servo | None:
    """--servo TAU[:RATE_LIMIT] ([s], [deg/s]), or none (ideal wings)."""
    if str(text).strip().lower() in ("none", "ideal"):
        return None
    parts = str(text).split(":")
    try:
        vals = [float(s) for s in parts]
    except ValueError:
        vals = []
    if len(vals) not in (1, 2) or not math.isfinite(vals[0]):
        raise ParameterError(f"servo must be TAU[:RATE_LIMIT] ([s], [deg/s]), e.g. 0.1:60, or none; got {text!r}",
                             field="servo")
    if vals[0] <= 0:
        raise ParameterError(f"servo {text}: the time constant must be > 0 s, got {vals[0]:g} s", field="servo")
    rate = vals[1] if len(vals) == 2 else math.inf
    if not rate > 0:
        raise ParameterError(f"servo {text}: the rate limit must be > 0 deg/s, got {rate:g} deg/s", field="servo")
    return Servo(vals[0], math.radians(rate))


def _count(v, name: str) -> int:
    """An integer >= 0 from an int or an option's text (name: the field's)."""
    try:
        n = int(v) if not isinstance(v, float) or v == int(v) else None
    except (TypeError, ValueError):
        n = None
    if n is None or n < 0 or isinstance(v, bool):
        raise ParameterError(f"{name} must be an integer >= 0, got {v!r}", field=name)
    return n


def hardware(base: Hardware | str | Path | None = None, *, rate=None, noise=None, servo="keep",
             discretisation=None, delay=None, seed=None) -> Hardware:
    """The hardware of a run: a file (or a Hardware, or None: ideal) with the options' overrides.

    rate [Hz]; noise: (sigma_depth [m], sigma_attitude [rad]) or the --noise text; servo: a Servo, None
    (ideal) or the --servo text ("keep": the file's); discretisation: text or Discretisation; delay
    [samples] and seed (the noise's): integers >= 0 (or their option text). Every value is validated
    (ParameterError, naming the field)."""
    hw = (load_hardware_file(base) if isinstance(base, (str, Path)) else base) or Hardware()
    kw: dict = {}
    if rate is not None:
        kw["rate"] = float(rate)
    if noise is not None:
        kw["sigma"] = parse_noise(noise) if isinstance(noise, str) else tuple(float(s) for s in noise)
    if not (isinstance(servo, str) and servo == "keep"):
        kw["servo"] = parse_servo(servo) if isinstance(servo, str) else servo
    if discretisation is not None:
        kw["discretisation"] = parse_discretisation(discretisation)
    if delay is not None:
        kw["delay"] = _count(delay, "delay")
    if seed is not None:
        kw["seed"] = _count(seed, "noise_seed")
    return validate(dataclasses.replace(hw, **kw))


__all__ = [
    "DISCRETISATIONS",
    "PLANT_STEP_MAX",
    "Discretisation",
    "Hardware",
    "Servo",
    "hardware",
    "load_hardware_file",
    "parse_discretisation",
    "parse_noise",
    "parse_servo",
    "validate",
]
