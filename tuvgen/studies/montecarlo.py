"""Monte-Carlo at sea (issue 15 item 5): python -m tuvgen.montecarlo.

Each controller runs `runs` times on the same plant in the same sea state; run k (k = 0 .. runs - 1) sees
the sea realised from seed + k (tuvgen.sea.SeaState.heave), optionally a random initial deviation uniform
in +-w0_range_deg on each of its 4 components and a random surface current c0 uniform in current_range,
both drawn from numpy's Generator seeded by (seed, k) (w0 first, then c0, always in that order, so that
either option leaves the other's draws unchanged). Every run integrates to T (finish "simulate": at sea
nothing settles, so there is no linear tail) and succeeds when it holds on: |attitude| <= 45 deg and a
finite state to T (Status.HELD). The rigid-link equations are integrated on through a slack link, as in
the other studies; the fraction of runs whose cable stayed in tension is reported beside the success
probability, with the probability of success with the cable in tension.

Every run is one spec of the results store (its sea, seed, current and w0 are content), so a study that
is interrupted resumes without recomputing and a repeated one is instant; a run's outcome depends on its
spec alone, so the study is identical serially and on Dask. Runs of one controller share one design and
go to the engine 16 at a time (loop_key ignores the seed and w0); a random current gives each run its own
plant and so its own equilibrium (about 15 ms more a run for n = 1).

The probability of success is k of N with a 95 % Wilson score interval; each metric (SimResult.metrics,
over all runs: a failed run's metrics cover it up to its failure) is summarised by its median, 5th and
95th percentiles, mean, min and max.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from tuvgen import defaults
from tuvgen.errors import ParameterError
from tuvgen.loop import controllers as _controllers
from tuvgen.loop.result import Status
from tuvgen.studies.spec import as_params, run_spec

Z95 = 1.959963984540054  # the standard normal's 97.5 % quantile: a two-sided 95 % interval

# (name in the summary, key in SimResult.metrics, index into a per-wing pair or None, what, unit)
METRICS = [
    ("depth_error_rms_m", "depth_error_rms_m", None, "depth error RMS", "m"),
    ("depth_error_max_m", "depth_error_max_m", None, "depth error max", "m"),
    ("attitude_rms_deg", "attitude_rms_deg", None, "attitude RMS", "deg"),
    ("attitude_max_deg", "attitude_max_deg", None, "attitude max", "deg"),
    ("wing1_rate_rms_deg_s", "wing_rate_rms_deg_s", 0, "wing 1 rate RMS", "deg/s"),
    ("wing2_rate_rms_deg_s", "wing_rate_rms_deg_s", 1, "wing 2 rate RMS", "deg/s"),
    ("wing1_saturated_fraction", "wing_saturated_fraction", 0, "wing 1 time saturated", "-"),
    ("wing2_saturated_fraction", "wing_saturated_fraction", 1, "wing 2 time saturated", "-"),
    ("tow_tension_max_N", "tow_tension_max_N", None, "tow-point tension max", "N"),
    ("tow_tension_min_N", "tow_tension_min_N", None, "tow-point tension min", "N"),
    ("vehicle_tension_min_N", "vehicle_tension_min_N", None, "vehicle-end tension min", "N"),
]
FAILURES_LISTED = 5  # failed runs named in a summary (with their seed, to rerun one by python -m tuvgen.simulate)


def wilson(k: int, n: int, z: float = Z95) -> tuple[float, float]:
    """The Wilson score interval (low, high) of a binomial proportion: k successes of n trials, z the normal
    quantile (default: 95 %), from SciPy (scipy.stats.binomtest(k, n).proportion_ci(method="wilson")). At the ends
    the closed forms are taken as they are (k = 0 gives low 0, k = n gives [n / (n + z^2), 1]), where rounding
    would otherwise differ from them in the last digit."""
    from scipy.stats import binomtest, norm
    if not (isinstance(n, (int, np.integer)) and n > 0):
        raise ParameterError(f"a proportion needs n >= 1 trials, got {n!r}")
    if not (isinstance(k, (int, np.integer)) and 0 <= k <= n):
        raise ParameterError(f"successes must be an integer within 0..{n}, got {k!r}")
    level = 0.95 if z == Z95 else float(2 * norm.cdf(z) - 1)
    ci = binomtest(int(k), int(n)).proportion_ci(confidence_level=level, method="wilson")
    low, high = float(ci.low), float(ci.high)
    if k == 0:
        low = 0.0
    if k == n:
        low, high = n / (n + z * z), 1.0
    return low, high


def draws(seed: int, k: int, w0_range_deg: float = 0.0, current_range=None) -> tuple[list, float | None]:
    """Run k's random initial deviation w0 (4,) [deg, deg, deg/s, deg/s], uniform in +-w0_range_deg, and
    surface current c0 [m/s] uniform in current_range = (lo, hi) (None: no draw used), from
    numpy.random.default_rng((seed, k)): w0's four numbers first, then c0's."""
    rng = np.random.default_rng((int(seed), int(k)))
    u = rng.uniform(-1.0, 1.0, 4)
    c = rng.uniform(0.0, 1.0)
    w0 = [0.0] * 4 if w0_range_deg == 0 else [float(v) for v in u * w0_range_deg]
    c0 = None if current_range is None else float(current_range[0] + c * (current_range[1] - current_range[0]))
    return w0, c0


MAX_RUNS = 100_000  # runs per controller of one study


def check_inputs(runs, seed, w0_range_deg, current_range, sea) -> None:
    """One-line errors for a study that cannot run: runs < 1, a negative seed, a bad range, nothing random."""
    if isinstance(runs, bool) or not isinstance(runs, (int, np.integer)) or runs < 1:
        raise ParameterError(f"runs must be an integer >= 1, got {runs!r}", field="runs")
    if runs > MAX_RUNS:  # checked before a spec is made: each is a dict in memory and a row in the store
        raise ParameterError(f"runs {runs} is more than the {MAX_RUNS} runs a study may have per controller (about "
                             f"{MAX_RUNS * 0.03 / 3600:.0f} h of CPU each at 30 ms a run); split it by seed",
                             field=("runs", "seed"))
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ParameterError(f"seed must be an integer >= 0 (numpy's seeds are), got {seed!r}", field="seed")
    if not (math.isfinite(w0_range_deg) and 0 <= w0_range_deg < defaults.ATTITUDE_LIMIT_DEG):
        raise ParameterError(f"w0_range_deg must be >= 0 and below the {defaults.ATTITUDE_LIMIT_DEG:g} deg attitude "
                             f"limit [deg, deg/s], got {w0_range_deg:g}", field="w0_range_deg")
    if current_range is not None:
        lo, hi = current_range
        if not (math.isfinite(lo) and math.isfinite(hi)) or lo > hi:
            raise ParameterError(f"current_range LO:HI needs finite LO <= HI [m/s], got {lo:g}:{hi:g}", field="current_range")
    random_current = current_range is not None and current_range[1] > current_range[0]
    if runs > 1 and not (sea.irregular is not None or sea.gusts is not None or w0_range_deg > 0 or random_current):
        raise ParameterError("nothing is random: every run would be the same; give an irregular sea (irregular HS:TP, "
                             "a new realisation per run), w0_range_deg DEG or current_range LO:HI",
                             field=("irregular", "w0_range_deg", "current_range"))


def specs_for(plant, controller, sea, runs, seed, *, w0_range_deg=0.0, current_range=None, integration=None,
              design=None) -> list[dict]:
    """The study's run specs for one controller (run k at index k). plant: a tuvgen.config.Plant (the vehicle,
    order, cable, perturbations, towing speed, initial state; its w0_deg is the draws'); sea: a tuvgen.sea.SeaState
    (its current's c1 kept under a current range); integration: a tuvgen.config.Integration whose T [s] (None: the
    design's), method, rtol and atol are taken (None: the engine's); every run integrates to T, on through a slack
    link; design: a SavedDesign or None."""
    plant, integration = as_plant(plant), integration or _config().Integration()
    out = []
    for k in range(runs):
        w0, c0 = draws(seed, k, w0_range_deg, current_range)
        out.append(_spec(plant, controller, sea, int(seed) + k, w0, c0, integration, design))
    return out


def _config():
    import tuvgen.config
    return tuvgen.config


def as_plant(plant):
    """A tuvgen.config.Plant from a Plant, a Params or a case name (n = 1, the dissertation's cable)."""
    Plant = _config().Plant
    return plant if isinstance(plant, Plant) else Plant(as_params(plant))


def _spec(plant, controller, sea, sea_seed, w0, c0, integration, design) -> dict:
    """One run: the sea realised from sea_seed, the surface current c0 [m/s] (None: the sea state's)."""
    i = integration
    return run_spec(plant.params, plant.n, controller, w0, T=i.T, finish="simulate", on_slack="continue",
                    current=sea.spec_current(c0), sea=sea.spec_sea(sea_seed), method=i.method, rtol=i.rtol,
                    atol=i.atol, hydro_scale=plant.hydro_scale, payload_scale=plant.payload_scale, v0=plant.v0,
                    initial=plant.initial, cable=plant.cable, design=design)


def _check_signals(sea, runs, seed, T, plant, current_range) -> None:
    """Before any run: a heave record that does not last T [s], or gusts of some run (seed + k) that on the
    strongest current of the study reach the plant's towing speed (reversed flow), are one-line refusals."""
    if sea.record is not None:
        sea.heave().nodes(T)  # a record shorter than T: its refusal
    if sea.gusts is not None:
        from tuvgen.sea import Current
        c0 = max(current_range) if current_range else sea.current.c0  # a range replaces the state's c0
        cur = Current(c0, sea.current.c1)
        for k in range(runs):  # each run's own realisation (~1 ms each)
            sea.gust(int(seed) + k).check_against_tow(float(plant["v0"]), T, cur, depths=(0.0, float(plant["L"])))


@dataclass
class Plan:
    """A validated study, ready to run: its specs per controller (run k at index k) and each summary's
    description (meta)."""

    controllers: list
    specs: dict
    meta: dict

    @property
    def runs(self) -> int:
        return sum(len(v) for v in self.specs.values())


def plan(plant="C2", controllers=("lqi-hgo", "lqi-kalman"), *, sea, runs=100, seed=None, w0_range_deg=0.0,
         current_range=None, integration=None, design=None) -> Plan:
    """Validate a study and build its specs (see montecarlo); every design, and the plant at the ends of
    the current range, is set up here, before any run or cluster: a current that reaches the towing
    speed or a depth out of reach is a one-line error, not a study of "setup failed" results (in-process
    the setups are cached for the runs: run 0's loop_key under a fixed current).

    plant: a tuvgen.config.Plant (or a Params / case name: n = 1); integration: a tuvgen.config.Integration (its
    T, method, rtol, atol; None each: the design's horizon and the study's engine, defaults.MC_*)."""
    from tuvgen.studies.executor import _setup_for
    plant = as_plant(plant)
    i = integration or _config().Integration()
    method = defaults.MC_METHOD if i.method is None else i.method
    if method != "rk4":
        i = _config().Integration(i.T, method, defaults.MC_RTOL if i.rtol is None else i.rtol,
                                  defaults.MC_ATOL if i.atol is None else i.atol)
    params, n, T = plant.params, plant.n, i.T
    seed = sea.seed if seed is None else seed
    check_inputs(runs, seed, w0_range_deg, current_range, sea)
    ctrls = [_controllers.get(c).name for c in controllers]
    if not ctrls or len(set(ctrls)) != len(ctrls):
        raise ParameterError(f"controller needs distinct controllers, got {', '.join(ctrls) or 'none'}", field="controller")
    if sea.moving and method == "rk4":
        raise ParameterError("a heaving tow point needs an error-controlled method (rodasp, rodas4, dp5, tsit5), not rk4",
                             field="method")
    ends = [None] if current_range is None else sorted(set(current_range))
    specs, meta = {}, {}
    horizons = []
    for c in ctrls:
        for c0 in ends:
            ls, _ = _setup_for(_spec(plant, c, sea, seed, [0.0] * 4, c0, i, design))
        horizons.append(float(ls.T_default if T is None else T))
        specs[c] = specs_for(plant, c, sea, runs, seed, w0_range_deg=w0_range_deg, current_range=current_range,
                             integration=i, design=design)
        meta[c] = {"params": params.label, "params_digest": params.digest(), "case": params.case, "n": int(n),
                   "design_digest": ls.design_digest,
                   "T": float(ls.T_default if T is None else T), "seed": int(seed),
                   "seeds": [int(seed), int(seed) + runs - 1], "w0_range_deg": float(w0_range_deg),
                   "current_range": None if current_range is None else [float(v) for v in current_range],
                   "method": method, "rtol": i.rtol, "atol": i.atol, "initial": plant.initial,
                   "cable": specs[c][0]["cable"], "plant_notes": specs[c][0]["plant"]["notes"],
                   "sea": {**sea.describe(), "seed": int(seed), "run_seeds": "run k uses seed + k",
                           "text": sea.text().replace(f" (seed {sea.seed})", "")}}
    # a build-up that reaches a horizon: every run would be "held at sea" in a sea that never arrived
    from tuvgen.loop.simulate import check_build_up
    check_build_up(min(horizons), [sea.heave()], [sea.gust()])
    # the realisations are the controllers' common sea: checked once, over the longest horizon
    _check_signals(sea, runs, seed, max(horizons), ls.plant_params, current_range)
    return Plan(ctrls, specs, meta)


def montecarlo(ex, params="C2", n=1, controllers=("lqi-hgo", "lqi-kalman"), *, sea, runs=100, seed=None,
               desc="Monte-Carlo at sea", **kw) -> list[dict]:
    """The study on executor `ex`: one JSON-able summary per controller (summarise), the runs' metrics
    beside it under "per_run" (lists in run order, for figures). sea: a tuvgen.sea.SeaState (the current
    and the regular or irregular sea); seed: the first run's (default sea.seed); kw: w0_range_deg [deg, deg/s],
    current_range (lo, hi) [m/s], design (plan's); T [s] (default the design's horizon, LoopSetup.T_default),
    method / rtol / atol (default the study's, defaults.MC_*) (a tuvgen.config.Integration); hydro_scale,
    payload_scale, v0, initial, cable (a tuvgen.config.Plant)."""
    cfg = _config()
    part = lambda names: {k: kw.pop(k) for k in names if k in kw}
    plant = cfg.Plant(as_params(params), int(n), **part(("cable", "hydro_scale", "payload_scale", "v0", "initial")))
    integration = cfg.Integration(**part(("T", "method", "rtol", "atol")))
    return run_plan(ex, plan(plant, controllers, sea=sea, runs=runs, seed=seed, integration=integration, **kw), desc)


def run_plan(ex, p: Plan, desc: str = "Monte-Carlo at sea") -> list[dict]:
    """Run a Plan's specs on `ex` in one call (the controllers' batches share the cores) and summarise."""
    flat = [s for c in p.controllers for s in p.specs[c]]
    res = ex.run(flat, desc=desc)
    out, i = [], 0
    for c in p.controllers:
        r = res[i:i + len(p.specs[c])]
        i += len(r)
        bad = next((x for x in r if x.get("status") == Status.SETUP_FAILED.value), None)
        if bad is not None:
            raise ParameterError(bad["reason"])
        out.append(summarise(c, r, p.specs[c], p.meta[c]))
    return out


def summarise(controller: str, results: list[dict], specs: list[dict], meta: dict | None = None) -> dict:
    """One controller's study: success probability with its 95 % Wilson interval (and with the cable in
    tension too), the fraction of runs that stayed valid (no slack link) and that saw reversed flow, the
    status counts, each metric's distribution and the first failed runs (with their seeds)."""
    N = len(results)
    ok = [bool(r.get("success")) for r in results]
    valid = [bool(r.get("valid", True)) for r in results]
    k, kv = sum(ok), sum(o and v for o, v in zip(ok, valid))
    statuses: dict = {}
    for r in results:
        statuses[r.get("status")] = statuses.get(r.get("status"), 0) + 1
    per_run = {name: [_metric(r, key, idx) for r in results] for name, key, idx, _, _ in METRICS}
    per_run["success"] = ok
    per_run["seed"] = [s["sea"]["seed"] if s.get("sea") else None for s in specs]
    failures = []
    for i, (r, s) in enumerate(zip(results, specs)):
        if not r.get("success") and len(failures) < FAILURES_LISTED:
            failures.append({"run": i, "seed": per_run["seed"][i], "w0_deg": s["w0_deg"],
                             "current": s.get("current"), "status": r.get("status"), "reason": r.get("reason"),
                             "t_fail": r.get("t_fail")})
    lo, hi = wilson(k, N)
    lov, hiv = wilson(kv, N)
    crit = next((r.get("criterion") for r in results if r.get("criterion")), None)
    return {"controller": controller, "label": _controllers.get(controller).label, **(meta or {}),
            "runs": N, "successes": k, "success_probability": k / N, "ci95": [lo, hi],
            "success_valid_probability": kv / N, "ci95_valid": [lov, hiv],
            "valid_fraction": sum(valid) / N,
            "reversed_flow_fraction": sum(bool(r.get("reversed_flow")) for r in results) / N,
            "status_counts": statuses,
            "metrics": {name: {"what": what, "unit": unit, **distribution(per_run[name])}
                        for name, _, _, what, unit in METRICS},
            "failures": failures, "failures_total": N - k, "criterion": crit, "per_run": per_run}


def _metric(r: dict, key: str, idx) -> float:
    v = (r.get("metrics") or {}).get(key)
    if v is None:
        return float("nan")
    return float(v[idx] if idx is not None else v)


def distribution(values) -> dict:
    """median, p5, p95, mean, min, max over the finite values (count: how many there were; a diverged run's
    metric may be inf or nan) [the values' unit]."""
    v = np.asarray(values, float)
    v = v[np.isfinite(v)]
    if v.size == 0:
        return {"count": 0, **{k: float("nan") for k in ("median", "p5", "p95", "mean", "min", "max")}}
    p5, med, p95 = np.percentile(v, [5, 50, 95])
    return {"count": int(v.size), "median": float(med), "p5": float(p5), "p95": float(p95), "mean": float(np.mean(v)),
            "min": float(np.min(v)), "max": float(np.max(v))}


# ------------------------------------------------------------------------------------------ text and figure
def percent_text(p: float, ci) -> str:
    """'99.8 % (95 % Wilson interval 99.3 .. 100 %)'."""
    f = lambda x: f"{100 * x:.3g}" if 0 < x < 1 else f"{100 * x:.0f}"
    return f"{f(p)} % (95 % Wilson interval {f(ci[0])} .. {f(ci[1])} %)"


def _value_text(v: float, unit: str) -> str:
    if not math.isfinite(v):
        return f"{v} {unit}" if unit != "-" else f"{v}"
    if unit == "-":
        return f"{100 * v:.3g} %"
    if unit == "N":
        return f"{v / 1e3:.3f} kN"
    return f"{v:.4g} {unit}"


def table(entries: list[dict]) -> list[str]:
    """One block per controller, every number with its unit."""
    lines = []
    e0 = entries[0]
    random = [f"{' and '.join(k for k in ('sea', 'gusts') if e0['sea'][k])} seed {e0['seeds'][0]} + k"] \
        if (e0["sea"]["sea"] or e0["sea"]["gusts"]) else []
    if e0["w0_range_deg"]:
        random.append(f"w0 uniform in +-{e0['w0_range_deg']:g} (deg, deg, deg/s, deg/s)")
    if e0["current_range"]:
        random.append(f"surface current uniform in {e0['current_range'][0]:g} .. {e0['current_range'][1]:g} m/s")
    lines.append(f"{e0['params']}, n = {e0['n']}: {e0['sea']['text']}; {e0['runs']} runs per controller (run k: "
                 f"{', '.join(random)}); T = {e0['T']:g} s; {e0['method']} rtol {e0['rtol']:g}, atol {e0['atol']:g}"
                 + ("; the NMPC in its own sampled loop (RK4 plant steps of at most 1 ms)"
                    if any(e["controller"].startswith("nmpc") for e in entries) else ""))
    for e in entries:
        lines += ["", f"{e['controller']} ({e['label']}): {e['runs']} runs",
                  f"  success (held at sea to T)       {e['successes']} of {e['runs']}: "
                  f"{percent_text(e['success_probability'], e['ci95'])}",
                  "  success with the cable in tension: "
                  f"{percent_text(e['success_valid_probability'], e['ci95_valid'])}",
                  f"  runs valid (no slack link, within the model) {100 * e['valid_fraction']:.3g} %; with reversed flow "
                  f"{100 * e['reversed_flow_fraction']:.3g} %; status: "
                  + ", ".join(f"{k} {v}" for k, v in e["status_counts"].items()),
                  f"  {'metric':24} {'median':>14} {'95th pct':>14} {'5th pct':>14} {'max':>14}"]
        for m in e["metrics"].values():
            lines.append(f"  {m['what']:24} " + " ".join(f"{_value_text(m[k], m['unit']):>14}"
                                                         for k in ("median", "p95", "p5", "max")))
        for f in e["failures"]:
            lines.append(f"  failed: run {f['run']} (sea seed {f['seed']}): {f['status']} ({f['reason']})")
        if e["failures_total"] > len(e["failures"]):
            lines.append(f"  ... and {e['failures_total'] - len(e['failures'])} more failed runs")
    if e0.get("criterion"):
        lines += ["", f"criterion: {e0['criterion']}; metrics over every run (a failed run's up to its failure)"]
    return lines


PLOTTED = ["depth_error_rms_m", "depth_error_max_m", "attitude_max_deg", "wing1_rate_rms_deg_s", "wing2_rate_rms_deg_s",
           "tow_tension_max_N", "tow_tension_min_N", "vehicle_tension_min_N"]  # both wings: the tail wing's rate is larger
BOXED = ["depth_error_rms_m", "attitude_max_deg", "wing1_rate_rms_deg_s", "wing2_rate_rms_deg_s"]


def figure(entries: list[dict]):
    """Histograms of the main metrics (one colour per controller) and, below, box plots with one box per
    controller: a matplotlib Figure."""
    import matplotlib.pyplot as plt
    info = {name: (what, unit) for name, _, _, what, unit in METRICS}
    import textwrap
    fig, axes = plt.subplots(3, 4, figsize=(15, 10))
    scale = lambda name: 1e-3 if info[name][1] == "N" else 1.0
    unit = lambda name: "kN" if info[name][1] == "N" else info[name][1]
    for ax, name in zip(axes[:2].ravel(), PLOTTED):
        vals = [np.asarray(e["per_run"][name], float) * scale(name) for e in entries]
        fin = np.concatenate([v[np.isfinite(v)] for v in vals]) if vals else np.array([])
        bins = np.histogram_bin_edges(fin, bins=30) if fin.size else 10
        for e, v in zip(entries, vals):
            ax.hist(v[np.isfinite(v)], bins=bins, alpha=0.55, label=e["controller"])
        ax.set(xlabel=f"{info[name][0]} [{unit(name)}]", ylabel="runs")
        ax.grid(True, alpha=0.4)
    axes[0, 0].legend()
    for ax, name in zip(axes[2], BOXED):
        vals = [np.asarray(e["per_run"][name], float) * scale(name) for e in entries]
        ax.boxplot([v[np.isfinite(v)] for v in vals], whis=(5, 95))
        ax.set_xticks(range(1, len(entries) + 1), [e["controller"] for e in entries])
        ax.set(ylabel=f"{info[name][0]} [{unit(name)}]", title="box: quartiles, whiskers: 5-95 %")
        ax.grid(True, axis="y", alpha=0.4)
    e0 = entries[0]
    title = (f"{e0['params']}, n = {e0['n']}, {e0['sea']['text']}: {e0['runs']} runs per controller; success "
             + ", ".join(f"{e['controller']} {100 * e['success_probability']:.3g} %" for e in entries))
    fig.suptitle(textwrap.fill(title, 150), fontsize=10)  # a long sea description wraps instead of being cut
    fig.tight_layout()
    return fig


__all__ = ["METRICS", "Z95", "Plan", "distribution", "draws", "figure", "montecarlo", "plan", "run_plan", "summarise",
           "table", "wilson"]
