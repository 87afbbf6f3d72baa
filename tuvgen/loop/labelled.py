"""Results as labelled N-D data (xarray), written as NetCDF (--netcdf FILE.nc): a batch of runs as
runs x time x signals, a Monte-Carlo study as controllers x runs x metrics. SI units in the names and in each
variable's "units" attribute. NetCDF 3 through SciPy (no netCDF library needed); xarray is the `xarray` extra."""
from __future__ import annotations

import math

import numpy as np

from tuvgen.errors import ParameterError


def _xarray():
    try:
        import xarray as xr
    except ImportError:
        raise ParameterError("netcdf needs xarray: pip install 'tuvgen[xarray]' (or pip install xarray)",
                             field="netcdf") from None
    return xr


def runs_dataset(results, *, params=None):
    """The SimResults of a batch (or one) as an xarray Dataset with dimensions run, time [s] (the union of the
    runs' samples; NaN where a run had ended), state, estimate and link: depth_m, attitude_rad, u1_rad, u2_rad,
    W, x (plant state [rad, rad/s]), x_hat, tension_N; per run its status, success, peak attitude [deg],
    final error and w0 [deg, deg/s]; given the plant's params, the vehicle centre's position (X, Z) [m]."""
    xr = _xarray()
    results = list(results)
    if not results:
        raise ParameterError("no runs to write")
    t = np.unique(np.concatenate([r.t for r in results]))
    R, K = len(results), t.size
    nx, nl = results[0].x.shape[1], results[0].tension.shape[1]

    def grid(get, shape=()):
        a = np.full((R, K, *shape), np.nan)
        for i, r in enumerate(results):
            a[i, np.searchsorted(t, r.t)] = get(r)
        return a

    n1 = nx // 2
    state = [f"x{i + 1}" for i in range(n1)] + [f"xd{i + 1}" for i in range(n1)]
    data = {
        "depth_m": (("run", "time"), grid(lambda r: r.y[:, 0]), {"units": "m", "long_name": "depth of the vehicle centre"}),
        "attitude_rad": (("run", "time"), grid(lambda r: r.y[:, 1]), {"units": "rad"}),
        "u1_rad": (("run", "time"), grid(lambda r: r.u[:, 0]), {"units": "rad", "long_name": "main wing"}),
        "u2_rad": (("run", "time"), grid(lambda r: r.u[:, 1]), {"units": "rad", "long_name": "tail wing"}),
        "W": (("run", "time"), grid(lambda r: r.W), {"units": "1", "long_name": "Lyapunov function w'Pw"}),
        "x": (("run", "time", "state"), grid(lambda r: r.x, (nx,)), {"units": "rad, rad/s"}),
        "x_hat": (("run", "time", "estimate"), grid(lambda r: r.x_hat, (4,)), {"units": "rad, rad/s"}),
        "tension_N": (("run", "time", "link"), grid(lambda r: r.tension, (nl,)), {"units": "N"}),
        "status": (("run",), np.array([r.status.value for r in results], dtype=object)),
        "success": (("run",), np.array([int(r.success) for r in results], dtype=np.int8), {"units": "1 = success"}),
        "peak_attitude_deg": (("run",), np.array([r.peak_attitude_deg for r in results]), {"units": "deg"}),
        "final_error": (("run",), np.array([r.final_error for r in results]), {"units": "rad, rad/s"}),
        "w0_deg": (("run", "deviation"), np.array([r.inputs.get("w0_deg", [math.nan] * 4) for r in results], float),
                   {"units": "deg, deg, deg/s, deg/s"}),
    }
    if params is not None:
        from tuvgen.loop.geometry import cable_points
        n = n1 - 1
        data["vehicle_position_m"] = (("run", "time", "plane"),
                                      grid(lambda r: cable_points(params, r.x, n)[:, -1], (2,)),
                                      {"units": "m", "long_name": "vehicle centre (X along the tow, Z down)"})
    coords = {"run": np.arange(R), "time": ("time", t, {"units": "s"}), "state": state,
              "estimate": ["x1", "x2", "xd1", "xd2"], "link": np.arange(1, nl + 1), "deviation": ["x1", "x2", "xd1", "xd2"]}
    if params is not None:
        coords["plane"] = ["X", "Z"]
    first = results[0].inputs
    attrs = {k: str(first[k]) for k in ("params", "params_digest", "n", "controller") if k in first}
    attrs["source"] = "tuvgen"
    return xr.Dataset(data, coords=coords, attrs=attrs)


def montecarlo_dataset(entries):
    """A Monte-Carlo study (tuvgen.studies.montecarlo.montecarlo's entries) as an xarray Dataset: controller x run,
    one variable per metric with its unit, success and the run's sea seed."""
    xr = _xarray()
    from tuvgen.studies.montecarlo import METRICS
    ctrls = [e["controller"] for e in entries]
    runs = max(len(e["per_run"]["success"]) for e in entries)

    def table(name, dtype=float, fill=np.nan):
        a = np.full((len(entries), runs), fill, dtype=dtype)
        for i, e in enumerate(entries):
            v = [fill if x is None else x for x in e["per_run"][name]]
            a[i, :len(v)] = v
        return a

    data = {name: (("controller", "run"), table(name), {"units": unit, "long_name": what})
            for name, _, _, what, unit in METRICS}
    data["success"] = (("controller", "run"), table("success", np.int8, 0), {"units": "1 = held"})
    data["seed"] = (("controller", "run"), table("seed", np.int64, -1), {"long_name": "the run's sea seed (-1: none)"})
    data["success_probability"] = (("controller",), np.array([e["success_probability"] for e in entries]))
    data["ci95"] = (("controller", "bound"), np.array([e["ci95"] for e in entries], float),
                    {"long_name": "95 % Wilson score interval"})
    e0 = entries[0]
    attrs = {"params": str(e0.get("params")), "n": str(e0.get("n")), "sea": str(e0.get("sea", {}).get("text", "")),
             "source": "tuvgen montecarlo"}
    return xr.Dataset(data, coords={"controller": ctrls, "run": np.arange(runs), "bound": ["low", "high"]}, attrs=attrs)


def write_netcdf(ds, path) -> None:
    """Write the Dataset as NetCDF (version 3, through SciPy: no netCDF library needed)."""
    ds.to_netcdf(path, engine="scipy")
