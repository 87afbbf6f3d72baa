"""Shared command-line plumbing: common options, one-line errors, JSON encoding."""
from __future__ import annotations

import argparse
import json
import sys

import numpy as np

from tuvgen import params as _params


def add_model_options(ap: argparse.ArgumentParser) -> None:
    ap.add_argument("--case", default="C2", help=f"built-in case, one of {', '.join(_params.CASES)} (default: C2)")
    ap.add_argument("--params", metavar="FILE", default=None,
                    help="your own vehicle/cable parameter file (TOML, SI units; overrides --case; "
                         "write a template with: python -m tuvgen.params --case C2)")
    ap.add_argument("--n", type=str, default="1", help="cable segments of the model, integer >= 1 (default: 1)")
    ap.add_argument("--hydro-scale", type=float, default=1.0,
                    help="multiply every hydrodynamic force coefficient (CD_*, CL_*1, CL_v1) by this (default: 1)")
    ap.add_argument("--payload-scale", type=float, default=1.0, help="multiply the vehicle mass m_v by this (default: 1)")
    ap.add_argument("--v0", type=float, default=None, help="towing speed [m/s] (default: the case's)")
    ap.add_argument("--format", choices=["table", "json"], default="table",
                    help="table for people (degrees, units), json for programs (SI / rad) (default: table)")


def parse_n(text: str) -> int:
    try:
        n = int(text)
    except (TypeError, ValueError):
        raise _params.ParameterError(f"--n must be an integer >= 1, got {text!r}") from None
    if n < 1:
        raise _params.ParameterError(f"--n must be an integer >= 1, got {n}")
    return n


def resolve_params(a) -> _params.Params:
    p = _params.resolve(a.case, a.params)
    if a.hydro_scale != 1.0 or a.payload_scale != 1.0 or a.v0 is not None:
        p = p.perturbed(hydro_scale=a.hydro_scale, payload_scale=a.payload_scale, v0=a.v0)
    return p


def to_jsonable(obj):
    if isinstance(obj, np.ndarray):
        if np.iscomplexobj(obj):
            return [[float(v.real), float(v.imag)] for v in obj.ravel()]
        return obj.tolist()
    if isinstance(obj, (np.floating, np.integer)):
        return obj.item()
    if isinstance(obj, dict):
        return {k: to_jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [to_jsonable(v) for v in obj]
    return obj


def dump_json(obj) -> None:
    json.dump(to_jsonable(obj), sys.stdout, indent=1)
    sys.stdout.write("\n")


def run(main_body, prog: str) -> int:
    """Run a command body; expected errors become one line on stderr and exit code 2."""
    from tuvgen.design import DesignError
    from tuvgen.equilibrium import EquilibriumError
    from tuvgen.model import ModelError

    try:
        return main_body()
    except (ModelError, _params.ParameterError, EquilibriumError, DesignError) as exc:
        print(f"{prog}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"{prog}: interrupted", file=sys.stderr)
        return 130
