"""Every registered controller through the same tests: python -m tuvgen.compare.

For each controller, on one vehicle and plant order n:
- id_max_deg: the dissertation's maximum allowable initial deviation (tuvgen.studies.idmax, its linear
  two-step search in 0.1 deg steps);
- ramp_ascending_dd_max, ramp_descending_dd_max [m]: LQI-style reference ramping (tuvgen.studies.track,
  5 m steps shallower, 2 m deeper, every 20 s); None for a law without an integrator (no reference input);
- robustness_failures: failed cells of the robustness matrix on this n (towing profiles none, a, b x
  coefficients x0.8, x1.2 x payload x1, x1.5: 12 cells, chapter 7.2), with the cells named;
- mc_*: Monte Carlo at sea (tuvgen.studies.montecarlo; default Hs 2 m, Tp 8 s, a 0.3 m/s current): the
  success probability and the medians of the depth error RMS [m], attitude RMS [deg], main-wing rate RMS [deg/s];
- min_stable_rate_hz: the smallest stable sample rate of the sampled controller with the default (ideal)
  sensors and wings (tuvgen.hardware.discrete.smallest_stable_rate); None for a state-feedback law (no sensor
  measures the state);
- step_time_s: one controller step of the exported C (tuvgen.hardware.export at 50 Hz, cc -O2, best of 3); for an
  NMPC (its own rate) the mean solve time in a measured run, with rate_hz and step_time_p99_s (nmpc_timing).

Every simulated run is a spec of the results store, so a repeated comparison only recomputes the rate and the
step timing (seconds). quick: a small subset of every test for tests and a first look (id_max to 1 deg in
0.5 deg steps, ramps to 10 m / 4 m, 2 of the 12 robustness cells, 2 sea runs of 60 s).
"""
from __future__ import annotations

import math
import tempfile
from itertools import product
from pathlib import Path

from tuvgen.loop import controllers as _controllers
from tuvgen.studies.idmax import id_max
from tuvgen.studies.spec import as_params, run_spec
from tuvgen.studies.track import ramp_tracking

ROBUSTNESS_CELLS = list(product(("none", "a", "b"), (0.8, 1.2), (1.0, 1.5)))
QUICK_CELLS = [("none", 0.8, 1.0), ("a", 1.2, 1.5)]
KEYS = ("id_max_deg", "ramp_ascending_dd_max", "ramp_descending_dd_max", "robustness_failures",
        "mc_success_probability", "mc_depth_rms_m", "min_stable_rate_hz", "step_time_s")


def default_sea():
    """The comparison's sea: JONSWAP Hs 2 m, Tp 8 s (gamma 3.3), seed 1, in a 0.3 m/s surface current."""
    from tuvgen.sea import Current, SeaState
    return SeaState(current=Current(0.3), irregular=(2.0, 8.0, 3.3), seed=1, source="compare default")


def robustness(ex, params, n, controller, cells) -> tuple[int, list]:
    """(failures, the failed cells by name) of `controller` over cells [(profile, coef scale, payload scale)]."""
    specs = [run_spec(params, n, controller, hydro_scale=h, payload_scale=m, profile=None if p == "none" else p)
             for p, h, m in cells]
    res = ex.run(specs, desc=f"{controller} robustness")
    failed = [f"towing {p} coef x{h:g} payload x{m:g}" for (p, h, m), r in zip(cells, res) if not r["success"]]
    return len(failed), failed


def sampled_rate_and_step(params, n, controller) -> tuple[float | None, float | None]:
    """(smallest stable rate [Hz], one exported C step [s]) with the default hardware; (None, None) for a law
    that reads the plant's state."""
    from tuvgen.hardware.discrete import smallest_stable_rate
    from tuvgen.hardware.export import export_controller, time_step
    from tuvgen.hardware.spec import Hardware
    from tuvgen.loop.setup import setup
    if _controllers.get(controller).observer.size == 0:
        return None, None
    ls = setup(params, 1, controller)
    hw = Hardware()
    f_min = smallest_stable_rate(ls, hw)
    step = None
    try:
        with tempfile.TemporaryDirectory() as tmp:
            out = Path(tmp) / "ctrl"
            export_controller(ls, hw, out, check=False)
            step = time_step(out, Path(tmp), float(ls.data["y_star"][0]), calls=200_000) * 1e-9
    except (RuntimeError, OSError):
        step = None  # no C compiler: the step is not timed (None, not a guess)
    return (float(f_min) if math.isfinite(f_min) else math.inf), step


def compare_one(ex, params, n, controller, *, quick=False, sea=None, runs=None) -> dict:
    """One controller's entry (KEYS, the module docstring's, plus details)."""
    from tuvgen.studies.montecarlo import montecarlo
    params = as_params(params)
    ctrl = _controllers.get(controller)
    out = {"controller": ctrl.name, "label": ctrl.label, "params": params.label, "case": params.case, "n": int(n),
           "quick": bool(quick)}
    # the dissertation's linear search: bisection gives B (0.5, 0.6) on C2 where Table 7.1 has (0.5, 0.5), and
    # returns its ceiling untested once its doubling passes max_level (which the quick ceiling reaches)
    idm = id_max(ex, params, n, ctrl.name, search="linear", step=0.5 if quick else 0.1,
                 max_level=1.0 if quick else 20.0)
    out["id_max_deg"] = idm["id_max_deg"]
    if ctrl.law.integral:
        tr = ramp_tracking(ex, params, (ctrl.name,), ns=(n,), refinements=False,
                           asc_max=10 if quick else 45, desc_max=4 if quick else 38)
        row = tr["rows"][0]
        out["ramp_ascending_dd_max"], out["ramp_descending_dd_max"] = row["ascending_dd_max"], row["descending_dd_max"]
        out["ramp_failures"] = {"ascending": row["ascending_failure"], "descending": row["descending_failure"]}
    else:
        out["ramp_ascending_dd_max"] = out["ramp_descending_dd_max"] = None  # no reference input to ramp
    k, cells = robustness(ex, params, n, ctrl.name, QUICK_CELLS if quick else ROBUSTNESS_CELLS)
    out["robustness_failures"], out["robustness_failed_cells"] = k, cells
    out["robustness_cells"] = len(QUICK_CELLS if quick else ROBUSTNESS_CELLS)
    sea = sea or default_sea()
    mc = montecarlo(ex, params, n, (ctrl.name,), sea=sea, runs=runs or (2 if quick else 100),
                    T=60.0 if quick else None)[0]
    med = lambda k: mc["metrics"][k]["median"]
    out.update({"mc_success_probability": mc["success_probability"], "mc_ci95": mc["ci95"], "mc_runs": mc["runs"],
                "mc_depth_rms_m": med("depth_error_rms_m"), "mc_attitude_rms_deg": med("attitude_rms_deg"),
                "mc_wing_rate_rms_deg_s": med("wing1_rate_rms_deg_s"), "mc_sea": sea.text()})
    if getattr(ctrl.law, "sampled_only", False):  # the NMPC: its own rate, its solve time measured in a run
        out.update(nmpc_timing(params, n, ctrl.name))
    else:
        out["min_stable_rate_hz"], out["step_time_s"] = sampled_rate_and_step(params, n, ctrl.name)
    return out


def nmpc_timing(params, n, controller, T: float = 40.0) -> dict:
    """An NMPC's rate_hz and its measured solve times [s] (step_time_s the mean, step_time_p99_s, max, overruns) in
    a run of T [s] with a 5 m reference step shallower (the solves work hardest on a step), in this process; its
    min_stable_rate_hz is None (its rate is a design choice: the horizon's interval is the sample period)."""
    from tuvgen.hardware.nmpc_loop import run_nmpc
    from tuvgen.loop.setup import setup, with_reference
    ls = setup(as_params(params), n, controller)
    res = run_nmpc(with_reference(ls, ls.depth - 5.0), None, (0.0, 0.0, 0.0, 0.0), T)
    m = res.nmpc
    return {"min_stable_rate_hz": None, "rate_hz": m["rate_hz"], "step_time_s": m["solve_time_mean_s"],
            "step_time_p99_s": m["solve_time_p99_s"], "step_time_max_s": m["solve_time_max_s"],
            "nmpc_overruns": m["overruns"], "nmpc_horizon": m["horizon"], "nmpc_timing_run": res.status.value}


def compare(ex, params="C2", n=1, controllers=None, *, quick=False, sea=None, runs=None) -> list[dict]:
    """compare_one for each controller (default: every registered one), in the registry's order."""
    names = [_controllers.get(c).name for c in (controllers or _controllers.names())]
    return [compare_one(ex, params, n, c, quick=quick, sea=sea, runs=runs) for c in names]


def _fmt(v, unit="", digits=3):
    if v is None:
        return "-"
    if isinstance(v, (list, tuple)):
        return ", ".join(_fmt(x, "", digits) for x in v) + (f" {unit}" if unit else "")
    if isinstance(v, float) and math.isinf(v):
        return "unstable"
    return f"{v:.{digits}g}{' ' + unit if unit else ''}"


def _rate(e) -> str:
    """The rate column: the smallest stable rate [Hz], or an NMPC's own rate (its horizon's interval)."""
    if e.get("rate_hz") is not None:
        return f"{e['rate_hz']:g} (its own)"
    return _fmt(e["min_stable_rate_hz"])


def _step(e) -> str:
    """The step column: one exported C step [s], or an NMPC's mean solve and its p99 [s]."""
    if e.get("step_time_p99_s") is not None:
        return f"{_fmt(e['step_time_s'])} (p99 {_fmt(e['step_time_p99_s'])})"
    return _fmt(e["step_time_s"])


def table(entries: list[dict]) -> list[str]:
    """The comparison as Markdown lines, one row per controller (units in the header)."""
    head = ("| controller | id_max [deg, deg/s] | ramp up [m] | ramp down [m] | robustness failures | MC success "
            "| MC depth RMS [m] | MC attitude RMS [deg] | MC wing rate RMS [deg/s] | min rate [Hz] | step [s] |")
    lines = [head, "|" + "---|" * 11]
    for e in entries:
        lines.append(f"| {e['controller']} | {_fmt(e['id_max_deg'])} | {_fmt(e['ramp_ascending_dd_max'])} | "
                     f"{_fmt(e['ramp_descending_dd_max'])} | {e['robustness_failures']}/{e['robustness_cells']} | "
                     f"{_fmt(e['mc_success_probability'])} | {_fmt(e['mc_depth_rms_m'])} | "
                     f"{_fmt(e['mc_attitude_rms_deg'])} | {_fmt(e['mc_wing_rate_rms_deg_s'])} | "
                     f"{_rate(e)} | {_step(e)} |")
    return lines


# (key, what it measures with its unit, True when more is better) for which_where
TESTS = [("id_max_deg", "id_max [deg]", True), ("ramp_ascending_dd_max", "ascending ramp reach [m]", True),
         ("ramp_descending_dd_max", "descending ramp reach [m]", True),
         ("robustness_failures", "robustness failures [of the cells]", False),
         ("mc_success_probability", "Monte-Carlo success [-]", True), ("mc_depth_rms_m", "at-sea depth RMS [m]", False),
         ("min_stable_rate_hz", "smallest stable rate [Hz]", False)]
REFERENCE = "lqi-hgo"  # controller A: what "where it wins / loses" is measured against


def _value(e, key):
    v = e.get(key)
    if key == "id_max_deg" and v is not None:
        v = v[0]  # the angle's level (the rate's follows it in the linear search)
    return None if v is None or (isinstance(v, float) and math.isnan(v)) else v


def _same(a, b) -> bool:
    """Equal as the table shows them (_fmt's 3 significant digits): gs-hgo's sea RMS 0.0072589 m is A's to 1e-9 m,
    and is neither a win nor a loss."""
    return _fmt(a) == _fmt(b)


def which_where(entries: list[dict]) -> list[str]:
    """The section "Which controller where" as Markdown lines, from the entries alone: per test the best
    controller(s) and value; per controller, the tests it wins and loses against A (REFERENCE), when A is among them
    (a state-feedback law has no rate; a law without an integrator no ramp: those are left out, not counted; values
    equal to the digits the table shows are ties)."""
    lines = ["## Which controller where", ""]
    for key, what, more in TESTS:
        vals = [(e["controller"], _value(e, key)) for e in entries if _value(e, key) is not None]
        if not vals:
            continue
        best = (max if more else min)(v for _, v in vals)
        who = [c for c, v in vals if _same(v, best)]
        lines.append(f"- {what}: best {_fmt(best)} ({', '.join(who)})")
    ref = next((e for e in entries if e["controller"] == REFERENCE), None)
    if ref is not None:
        lines += ["", f"Against A ({REFERENCE}):"]
        for e in entries:
            if e is ref:
                continue
            wins, loses = [], []
            for key, what, more in TESTS:
                a, b = _value(ref, key), _value(e, key)
                if a is None or b is None or _same(a, b):
                    continue
                (wins if (b > a) == more else loses).append(f"{what.split(' [')[0]} {_fmt(b)} vs {_fmt(a)}")
            lines.append(f"- {e['controller']}: wins on {'; '.join(wins) or 'nothing'}; loses on "
                         f"{'; '.join(loses) or 'nothing'}")
    return lines


def figure(entries: list[dict]):
    """Bars per controller: id_max, descending ramp reach, MC depth RMS, smallest stable rate."""
    import matplotlib.pyplot as plt
    names = [e["controller"] for e in entries]
    panels = [("id_max [deg]", [e["id_max_deg"][0] for e in entries]),
              ("descending ramp dd_max [m]", [e["ramp_descending_dd_max"] or 0 for e in entries]),
              ("MC depth error RMS (median) [m]", [e["mc_depth_rms_m"] or 0 for e in entries]),
              ("smallest stable rate [Hz]", [e["min_stable_rate_hz"] if e["min_stable_rate_hz"] not in (None, math.inf)
                                             else 0 for e in entries])]
    fig, axes = plt.subplots(1, len(panels), figsize=(4 * len(panels), 3.6))
    for ax, (title, vals) in zip(axes, panels):
        ax.bar(range(len(names)), vals)
        ax.set_xticks(range(len(names)), names, rotation=45, ha="right")
        ax.set_title(title, fontsize=9)
    fig.suptitle(f"{entries[0]['params']}, n = {entries[0]['n']}: every controller, the same tests" if entries else "")
    fig.tight_layout()
    return fig
