"""The (sample rate x sensor noise) map: which computer and which sensors a controller needs.

sweep(params, controllers, rates, noises) runs, for every controller, rate f_c [Hz] and noise level (sigma_depth
[m], sigma_attitude [rad]), the sampled-data loop from the four sign patterns of a small initial deviation and a
few noise seeds, on the hardware given (servos, bias, quantisation, delay), and records per cell:

  stable       the sampled loop's linearisation is stable at that rate (else no runs: f_min names the rate
               it needs, tuvgen.hardware.discrete.smallest_stable_rate); None for an NMPC (an optimisation, not a
               compiled law: it is built for each rate and its runs decide), whose cells also give its overruns,
               failed solves and p99 solve time [s];
  success      the fraction of runs that hold: attitude within +-45 deg and a finite state throughout, and an
               RMS depth error below rms_tol over the second half of the run (noise never lets the state
               settle, so the continuous loop's max|x(T) - x_eq| < 1e-4 cannot be the criterion here);
  rms_depth    [m] and rms_attitude [rad]: the RMS of the true depth error and attitude over the second half,
               averaged over the runs that held (NaN when none did).
"""
from __future__ import annotations

import math
import os
from concurrent.futures import ThreadPoolExecutor
from itertools import chain

import numpy as np

from tuvgen import defaults
from tuvgen.errors import ParameterError
from tuvgen.hardware.discrete import RATE_SCAN, check_output_feedback, smallest_stable_rate, spectral_radius
from tuvgen.hardware.measure import PATTERNS
from tuvgen.hardware.spec import Hardware

ATTITUDE_NOISE_PER_DEPTH = math.radians(4.0)  # [rad/m] sigma_attitude for a noise level given as sigma_depth alone
RMS_TOL = 0.5  # [m] a run holds the depth if its RMS depth error over the second half is below this


def parse_noise_levels(text: str) -> list[tuple[float, float]]:
    """'0,0.02,0.05:0.2' -> [(sigma_depth [m], sigma_attitude [rad])]: each level SIGMA_DEPTH[:SIGMA_ATTITUDE]
    ([m], [deg]); without the attitude, 4 deg per m of depth noise (the ratio of 0.05 m to 0.2 deg)."""
    out = []
    for item in filter(None, (s.strip() for s in str(text).split(","))):
        parts = item.split(":")
        try:
            vals = [float(v) for v in parts]
        except ValueError:
            vals = []
        if len(vals) not in (1, 2) or not all(math.isfinite(v) for v in vals):
            raise ParameterError(f"noise levels are SIGMA_DEPTH[:SIGMA_ATTITUDE] ([m], [deg]) separated by commas, "
                                 f"got {item!r}", field="noise")
        if min(vals) < 0:
            raise ParameterError(f"noise: each sigma must be >= 0, got {item!r} (m, deg)", field="noise")
        out.append((vals[0], math.radians(vals[1]) if len(vals) == 2 else vals[0] * ATTITUDE_NOISE_PER_DEPTH))
    if not out:
        raise ParameterError(f"noise needs at least one level, got {text!r}", field="noise")
    return out


def parse_rates(text: str) -> list[float]:
    """'20,50,100' -> sample rates [Hz], each > 0."""
    try:
        rates = [float(v) for v in str(text).split(",") if v.strip()]
    except ValueError:
        raise ParameterError(f"rates must be comma-separated sample rates [Hz], got {text!r}", field="rates") from None
    bad = [r for r in rates if not (math.isfinite(r) and RATE_SCAN[0] <= r <= 1e4)]
    if bad or not rates:  # below RATE_SCAN[0] a sample outlasts the loop's response (and expm(A h) overflows)
        raise ParameterError(f"rates must be sample rates in [{RATE_SCAN[0]:g}, 1e4] Hz, got {text!r}", field="rates")
    return rates


def _rms_tail(res, target: float) -> tuple[float, float]:
    half = res.t >= 0.5 * res.T - 1e-9
    if not np.any(half):
        return math.inf, math.inf
    return (float(np.sqrt(np.mean((res.y[half, 0] - target) ** 2))),
            float(np.sqrt(np.mean(res.y[half, 1] ** 2))))


def sweep(params, controllers, rates, noises, *, hardware: Hardware | None = None, n: int = 1,
          w0_level: float = math.radians(0.25), seeds=(0,), T: float = 120.0, sea=None, design=None,
          progress=None) -> list[dict]:
    """The map: one entry per (controller, rate [Hz], noise (sigma_depth [m], sigma_attitude [rad])) with
    stable, f_min [Hz], success (fraction), runs, rms_depth [m], rms_attitude [rad] (module docstring).
    hardware: the rest of the hardware (servos, bias, quantisation, delay, discretisation; default ideal);
    w0_level [rad, rad/s] of the four sign patterns; seeds of the noise; T [s] per run; sea: None or a
    tuvgen.sea.SeaState: its steady current in the plant's water (the controller's design sees still water), and
    the tow point's heave and the current's gusts it realises from its seed, which every run sees (one
    realisation: the cells differ by rate and noise only); design: a design file's SavedDesign (None: the
    default weights); progress: None or a callable(done, total) of the runs. A run holds the depth when its RMS
    depth error over the second half is below RMS_TOL; the runs go to a thread pool on every core."""
    from tuvgen.hardware.sampled import run_sampled, simulator_for
    from tuvgen.loop.setup import setup
    base = hardware or Hardware()
    current = None if sea is None else sea.current
    heave, gusts = (None, None) if sea is None else (sea.heave(), sea.gust())
    jobs, cells = [], []
    nmpc_jobs = []
    for name in controllers:
        ctrl = check_output_feedback(name)
        ls = setup(params, n, ctrl, plant=None if current is None else params.perturbed(current=current),
                   design=design)
        if getattr(ctrl.law, "sampled_only", False):
            cells += _nmpc_cells(ls, base, rates, noises, seeds, w0_level, nmpc_jobs)
            continue
        f_min = smallest_stable_rate(ls, base)  # scans the rates itself: one per controller, not per rate
        for f in rates:
            hw_rate = base.replace(rate=float(f))
            stable = spectral_radius(ls, hw_rate) < 1.0
            ssim = simulator_for(ls, hw_rate) if stable else None
            for sd, sa in noises:
                cell = _cell(ctrl.name, f, (sd, sa), stable, f_min)
                cells.append(cell)
                if not stable:
                    continue
                hw = hw_rate.replace(sigma=(sd, sa))
                for seed in seeds:
                    for p in PATTERNS:
                        jobs.append((cell, ssim, ls, hw, w0_level * np.array(p, float), seed))

    def work(job):
        cell, ssim, ls, hw, w0, seed = job
        if ssim is None:  # an NMPC: its own loop, its measured solve times in it (tuvgen.hardware.nmpc_loop)
            from tuvgen.hardware.nmpc_loop import run_nmpc
            res = run_nmpc(ls, hw.replace(seed=seed), w0, T, heave=heave, gusts=gusts, on_slack="continue",
                           stop_on_failure=True)
            cell["nmpc_overruns"] += res.nmpc["overruns"]
            cell["nmpc_failed_solves"] += res.nmpc["failed_solves"]
            p99 = res.nmpc["solve_time_p99_s"]
            cell["nmpc_solve_time_p99_s"] = max(cell["nmpc_solve_time_p99_s"] or 0.0, p99 or 0.0)
        else:
            res = run_sampled(ssim, ls, hw.replace(seed=seed), w0, T, on_slack="continue", stop_on_failure=True,
                              check=False, heave=heave, gusts=gusts)
        held = res.peak_attitude <= defaults.ATTITUDE_LIMIT and math.isfinite(res.final_error) and res.t_end >= T - 1e-6
        rd, ra = _rms_tail(res, ls.depth) if held else (math.inf, math.inf)
        return cell, held and rd < RMS_TOL, rd, ra

    workers = os.cpu_count() or 1
    done = 0
    # the NMPC's runs one after the other, after the others (its solve times are measured: runs beside it would
    # slow it), the compiled sampled loops on every core
    with ThreadPoolExecutor(workers) as ex:  # the compiled chunks release the GIL
        for cell, ok, rd, ra in chain(ex.map(work, jobs), (work(j) for j in nmpc_jobs)):
            cell["runs"] += 1
            cell["held"] += int(ok)
            if ok:
                cell["_rms"].append((rd, ra))
            done += 1
            if progress:
                progress(done, len(jobs) + len(nmpc_jobs))
    for cell in cells:
        rms = cell.pop("_rms")
        if cell["runs"]:
            cell["success"] = cell["held"] / cell["runs"]
        if rms:
            cell["rms_depth"], cell["rms_attitude"] = (float(v) for v in np.mean(np.array(rms), axis=0))
        cell["rms_attitude_deg"] = math.degrees(cell["rms_attitude"]) if math.isfinite(cell["rms_attitude"]) else math.nan
    return cells


def _cell(name: str, rate: float, sigma, stable, f_min) -> dict:
    """A map cell before its runs: controller, rate [Hz], sigma (depth [m], attitude [rad]), stable (None: the runs
    decide), f_min [Hz]; an unstable one has success 0 and no runs."""
    return {"controller": name, "rate_hz": float(rate), "sigma": list(sigma),
            "sigma_attitude_deg": math.degrees(sigma[1]), "stable": stable, "f_min_hz": f_min, "runs": 0, "held": 0, "success": 0.0 if stable is False else None,
            "rms_depth": math.nan, "rms_attitude": math.nan, "_rms": []}


def _nmpc_cells(ls, base, rates, noises, seeds, w0_level, jobs) -> list[dict]:
    """The map's cells of an NMPC (runs appended to jobs): built for each rate (its horizon's interval is the
    sample period), so there is no linear stability check before the runs (stable None, f_min None: the runs
    decide); each cell also carries the overruns and failed solves of its runs and their largest p99 solve time [s]."""
    cells = []
    for f in rates:
        for sd, sa in noises:
            cell = dict(_cell(ls.controller.name, f, (sd, sa), None, None), nmpc_overruns=0, nmpc_failed_solves=0,
                        nmpc_solve_time_p99_s=None)
            cells.append(cell)
            hw = base.replace(rate=float(f), sigma=(sd, sa))
            jobs += [(cell, None, ls, hw, w0_level * np.array(p, float), seed) for seed in seeds for p in PATTERNS]
    return cells


def a_beats_b(cells, a: str, b: str) -> list[dict]:
    """Per (rate, noise): whether controller a does at least as well as b (success fraction) and, where both
    hold the depth, with the smaller RMS depth error."""
    key = lambda c: (c["rate_hz"], tuple(c["sigma"]))
    A = {key(c): c for c in cells if c["controller"] == a}
    B = {key(c): c for c in cells if c["controller"] == b}
    out = []
    for k in A.keys() & B.keys():
        ca_, cb = A[k], B[k]
        sa, sb = ca_["success"] or 0.0, cb["success"] or 0.0
        better = sa > sb or (sa == sb and sa > 0 and ca_["rms_depth"] < cb["rms_depth"])
        out.append({"rate_hz": k[0], "sigma": list(k[1]), "beats": bool(better)})
    return sorted(out, key=lambda r: (r["rate_hz"], r["sigma"][0]))


def plot_map(cells, fig=None):
    """One panel per controller: the success fraction over (rate, noise), each cell annotated with the RMS depth
    error [cm] of the runs that held ('unstable' where the sampled loop is)."""
    import matplotlib.pyplot as plt
    ctrls = list(dict.fromkeys(c["controller"] for c in cells))
    rates = sorted({c["rate_hz"] for c in cells})
    noises = sorted({tuple(c["sigma"]) for c in cells})
    fig = fig or plt.figure(figsize=(4.2 * len(ctrls) + 1.5, 4.2), layout="constrained")
    axes = fig.subplots(1, len(ctrls), squeeze=False)[0]
    for ax, name in zip(axes, ctrls):
        M = np.full((len(noises), len(rates)), np.nan)
        for c in cells:
            if c["controller"] == name:
                M[noises.index(tuple(c["sigma"])), rates.index(c["rate_hz"])] = (c["success"] if c["stable"] is not False
                                                                                   else np.nan)
        # cividis: perceptually uniform and readable with every colour-vision deficiency (red/green was not)
        im = ax.imshow(M, origin="lower", vmin=0, vmax=1, cmap="cividis", aspect="auto")
        from matplotlib.patches import Rectangle
        for c in cells:
            if c["controller"] != name:
                continue
            i, j = noises.index(tuple(c["sigma"])), rates.index(c["rate_hz"])
            if c["stable"] is False:
                ax.add_patch(Rectangle((j - 0.5, i - 0.5), 1, 1, facecolor="0.85", hatch="//", edgecolor="0.6", lw=0))
            text = ("unstable" if c["stable"] is False else
                    f"{c['success']:.0%}\n" + (f"{100 * c['rms_depth']:.1f} cm" if math.isfinite(c["rms_depth"]) else "-"))
            dark = c["stable"] is not False and c["success"] < 0.6
            ax.text(j, i, text, ha="center", va="center", fontsize=7, color="white" if dark else "black")
        ax.set_xticks(range(len(rates)), [f"{r:g}" for r in rates])
        ax.set_yticks(range(len(noises)), [f"{s[0]:g} m\n{math.degrees(s[1]):.2g} deg" for s in noises], fontsize=7)
        ax.set_xlabel("sample rate f_c [Hz]")
        if ax is axes[0]:
            ax.set_ylabel("sensor noise sigma (depth, attitude)")
        from tuvgen.loop.controllers import get
        ax.set_title(get(name).label, fontsize=9)
    fig.colorbar(im, ax=list(axes), label="runs that hold [-]")
    return fig


__all__ = ["RMS_TOL", "a_beats_b", "parse_noise_levels", "parse_rates", "plot_map", "sweep"]
