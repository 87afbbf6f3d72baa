"""The controller as it runs on the vehicle (issue 16): sampled-data observers and controllers, sensor and
actuator models, and the deployable C export.

  spec.py      the hardware as data: rate, observer discretisation, sensors, servos (--hardware FILE.toml)
  discrete.py  one sample of observer + feedback law as a CasADi function; the sampled loop's stability
  sensors.py   noise (numpy, seeded), bias, quantisation, delay
  servo.py     the wing servos: first-order lag, rate limit, position limit
  sampled_loop.py  the sampled-data closed loop, compiled (SampledSimulator)
  sampled.py   its runs (run_sampled, simulate_sampled)
  export.py    the controller as one C99 file and header, and its verification against the simulation
  measure.py   the observer discretisations measured (python -m tuvgen.hardware.measure)
  sweep.py     the (rate x noise) map (python -m tuvgen.hardware)

    from tuvgen.hardware import hardware, simulate_sampled
    res = simulate_sampled(tuvgen.case("C2"), 1, "lqi-hgo", w0, hardware=hardware(rate=50, noise="0.05,0.2"), T=60)
"""
from __future__ import annotations

from importlib import import_module

_API = {"Hardware": "spec", "Servo": "spec", "hardware": "spec", "load_hardware_file": "spec",
        "simulate_sampled": "sampled", "run_sampled": "sampled", "SampledResult": "sampled",
        "SampledSimulator": "sampled", "export_controller": "export", "verify": "export"}

__all__ = list(_API)


def __getattr__(name):
    # loaded on first use, as tuvgen's own API: importing the package compiles nothing
    if name == "main":  # the tool python -m tuvgen.hardware (tuvgen/cli/hardware.py), as every tuvgen.<tool> has
        from tuvgen.cli.hardware import main
        return main
    if name in _API:
        value = getattr(import_module(f"tuvgen.hardware.{_API[name]}"), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'tuvgen.hardware' has no attribute {name!r}")


def __dir__():
    # the lazy names are the package's API: dir() and tab completion list them before their first use
    return sorted({*globals(), *__all__, "main"})
