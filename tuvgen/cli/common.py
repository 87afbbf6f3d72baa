"""Shared command-line plumbing: one parser class, common options, validation, errors, output formats.

Every tool is ``python -m tuvgen.<tool>`` (or ``tuvgen <tool>``) with ``main(argv) -> int``:
  exit 0  the command did what was asked (a run whose outcome is FAILURE is a result, not an error)
  exit 2  bad input: one line on stderr naming the value and the fix
  exit 1  an internal error: one line on stderr (TUVGEN_DEBUG=1 shows the traceback)
JSON output (--format json) follows the schema of README "JSON output".
"""
from __future__ import annotations

import argparse
import dataclasses
import json
import math
import os
import sys
import warnings
from pathlib import Path

from tuvgen.datafile import check_output_dir  # noqa: F401  (the tools' import place)
from tuvgen.errors import ParameterError, TuvgenError


def limit_blas_threads() -> None:
    """Every matrix tuvgen factors is at most 16 x 16, where a multi-threaded BLAS only costs: its
    threads compete with ours (batches of runs on both cores) and made Table 5.1 take 77 s instead of
    42 s. The command-line tools therefore default to single-threaded BLAS (unless the user chose);
    this must run before numpy is imported, so the tool entry points call it first."""
    for v in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ.setdefault(v, "1")


class DefaultsFormatter(argparse.ArgumentDefaultsHelpFormatter):
    """Shows each option's default, unless its help already says it ("(default: ...)" in the text)."""

    def _get_help_string(self, action):
        text = action.help or ""
        if "(default" in text or action.default is None or action.nargs == 0:  # said, nothing to say, or a flag
            return text
        return super()._get_help_string(action)


class RawParserFormatter(argparse.RawDescriptionHelpFormatter, DefaultsFormatter):
    """Keeps an epilog's line breaks (examples) and shows defaults."""


class Parser(argparse.ArgumentParser):
    """argparse with one-line errors (exit 2) and defaults shown in --help."""

    def __init__(self, *a, **kw):
        kw.setdefault("formatter_class", DefaultsFormatter)
        super().__init__(*a, **kw)

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message} (see --help)\n")

    def parse_known_args(self, args=None, namespace=None):
        # `--w0 -1,1,1,1`: argparse takes a value that starts with '-' (and is not a plain negative number)
        # for an option; a value-taking option followed by '-<digit>' or '-.' gets its value attached
        import re
        import sys as _sys
        args = list(_sys.argv[1:] if args is None else args)
        takes_value = {o for a in self._actions if a.option_strings and a.nargs is None and a.const is None
                       for o in a.option_strings}
        out, i = [], 0
        while i < len(args):
            if args[i] in takes_value and i + 1 < len(args) and re.match(r"^-[\d.]", args[i + 1]):
                out.append(f"{args[i]}={args[i + 1]}")
                i += 2
            else:
                out.append(args[i])
                i += 1
        return super().parse_known_args(out, namespace)


def finite(text: str) -> float:
    """argparse type: a finite float."""
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not math.isfinite(v):
        raise argparse.ArgumentTypeError(f"expected a finite number, got {text!r}")
    return v


def integer(text: str) -> int:
    """argparse type: an integer."""
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected an integer, got {text!r}") from None


def _colon_numbers(text: str, counts, usage: str) -> tuple:
    """Finite numbers separated by ':' (as many as one of counts), or a ParameterError: usage, got text."""
    try:
        vals = tuple(float(v) for v in text.split(":"))
    except ValueError:
        vals = ()
    if len(vals) not in counts or not all(math.isfinite(v) for v in vals):
        raise ParameterError(f"{usage}, got {text!r}")
    return vals


def sea_state(a):
    """The sea conditions of a tool's options (--conditions FILE, or --current / --heave / --sea with --seed
    and --build-up): a tuvgen.sea.SeaState (calm when none is given)."""
    from tuvgen.sea import Current, SeaState, load_sea_state
    given = [o for o, v in (("--current", a.current), ("--heave", getattr(a, "heave", None)),
                            ("--sea", getattr(a, "sea", None)), ("--gusts", getattr(a, "gusts", None)))
             if v is not None]
    build_up = getattr(a, "build_up", None)
    if getattr(a, "conditions", None):
        if given:
            raise ParameterError(f"--conditions FILE replaces {', '.join(given)}: give one or the other")
        st = load_sea_state(a.conditions)
        seed = getattr(a, "seed", None)  # --seed given: it replaces the file's
        return dataclasses.replace(st, build_up=build_up, kinematics=bool(getattr(a, "wave_kinematics", False)),
                                   **({} if seed is None else {"seed": int(seed)}))
    current = Current()
    if a.current is not None:
        c = numbers(a.current, None, "--current C0[,C1] ([m/s], [1/s])")
        if len(c) not in (1, 2):
            raise ParameterError(f"--current takes C0 [m/s] or C0,C1 ([m/s], [1/s]), got {a.current!r}")
        current = Current(c[0], c[1] if len(c) > 1 else 0.0)
    regular = irregular = record = None
    if getattr(a, "heave", None) is not None and a.heave.lower().endswith(".csv"):
        from tuvgen.sea.waves import read_heave_record, record_samples
        record = record_samples(read_heave_record(a.heave))
    elif getattr(a, "heave", None) is not None:
        regular = _colon_numbers(a.heave, (2,), "--heave takes A:T, amplitude [m] and period [s], e.g. --heave 1.5:8, "
                                                "or a record FILE.csv (columns t_s, z0_m)")
    if getattr(a, "sea", None) is not None:
        irregular = _colon_numbers(a.sea, (2, 3), "--sea takes HS:TP[:GAMMA] ([m], [s], [-]), e.g. --sea 2.0:8")
        if len(irregular) == 2:
            irregular = (*irregular, 3.3)  # JONSWAP's standard peak enhancement
    gusts = None
    if getattr(a, "gusts", None) is not None:
        gusts = _colon_numbers(a.gusts, (1, 2), "--gusts takes RMS[:PERIOD] ([m/s], [s]), e.g. --gusts 0.05:190")
        if len(gusts) == 1:
            from tuvgen.sea.gusts import DEFAULT_PERIOD
            gusts = (gusts[0], DEFAULT_PERIOD)
    source = " ".join(f"{o} {v}" for o, v in (("--current", a.current), ("--heave", getattr(a, "heave", None)),
                                              ("--sea", getattr(a, "sea", None)), ("--gusts", getattr(a, "gusts", None)))
                      if v is not None) or "calm"
    return SeaState(current, regular, irregular, int(getattr(a, "seed", None) or 0), build_up, source, record=record,
                    gusts=gusts, kinematics=bool(getattr(a, "wave_kinematics", False)))


def study_sea(a, vehicles=(), v0_min=None, horizon=None):
    """The sea state a study's every run is in (tuvgen.studies.spec.at_sea), or None when calm. A steady
    current is checked against each vehicle's equilibrium first (a current reaching the towing speed, or
    one no equilibrium holds: a one-line refusal before any run); so are gusts that could reach the towing
    speed, the slowest of the study (v0_min [m/s]: a towing-speed profile's) where given, within the study's
    horizon [s] (default GUST_HORIZON)."""
    st = sea_state(a)
    if not st.moving and st.spec_current() is None:
        return None
    if st.spec_current() is not None:
        from tuvgen.model.equilibrium import find_equilibrium
        for p in vehicles:
            kw = {k: getattr(a, k, d) for k, d in (("hydro_scale", 1.0), ("payload_scale", 1.0), ("v0", None))}
            eq = find_equilibrium(p.perturbed(**kw, current=st.current), 1)
            if not eq.success:
                raise ParameterError(f"no equilibrium of {p.label} holds its design depth in the current "
                                     f"{st.current.c0:g} m/s ({eq.message}); use a weaker --current")
    check_flow(a, st, vehicles, GUST_HORIZON if horizon is None else horizon, v0_min)
    return st


GUST_HORIZON = 1200.0  # [s] a study's gusts are checked against the towing speed over this (runs are shorter)


def check_flow(a, st, vehicles, T: float, v0_min=None) -> None:
    """The steady current, and on it the gusts within T [s], anywhere along the cable (depths 0 .. L) reaching a
    vehicle's towing speed (or v0_min [m/s], the slowest phase of a towing-speed profile, where lower):
    reversed flow; a one-line refusal naming the current or the gust RMS that would not."""
    g = st.gust()
    for p in vehicles:
        v0 = a.v0 if getattr(a, "v0", None) is not None else float(p["v0"])
        v0 = v0 if v0_min is None else min(v0, float(v0_min))
        depths = (0.0, float(p["L"]))
        st.current.check_against_tow(v0, depths)
        if g is not None:
            g.check_against_tow(v0, T, st.current, depths=depths)


def numbers(text: str, count: int | None = None, what: str = "values") -> list[float]:
    """Comma-separated finite numbers (exactly `count` when given), or ParameterError naming them."""
    try:
        vals = [float(v) for v in text.split(",")]
    except ValueError:
        raise ParameterError(f"{what} must be comma-separated numbers, got {text!r}") from None
    if count is not None and len(vals) != count:
        raise ParameterError(f"{what} needs {count} comma-separated numbers, got {len(vals)} in {text!r}")
    bad = [v for v in vals if not math.isfinite(v)]
    if bad:
        raise ParameterError(f"{what} must be finite numbers, got {text!r}")
    return vals


def parse_n(text: str) -> int:
    try:
        n = int(text)
    except (TypeError, ValueError):
        raise ParameterError(f"--n must be an integer >= 1, got {text!r}") from None
    if n < 1:
        raise ParameterError(f"--n must be an integer >= 1, got {n}")
    return n


def parse_ns(text: str) -> list[int]:
    return [parse_n(v.strip()) for v in str(text).split(",")]


def nominal_params(a):
    """The vehicle the controller is designed for: the user's file, else the built-in case."""
    from tuvgen.model.params import case, load_params_file
    return load_params_file(a.params) if a.params else case(a.case)


def plant_params(a, nominal, current=None):
    """The plant: the nominal vehicle with the perturbation options applied, and a steady current
    (tuvgen.sea.Current) in its water."""
    if a.hydro_scale != 1.0 or a.payload_scale != 1.0 or a.v0 is not None or current is not None:
        return nominal.perturbed(hydro_scale=a.hydro_scale, payload_scale=a.payload_scale, v0=a.v0, current=current)
    return nominal


def resolve_params(a):
    """Nominal parameters with the perturbations applied (tools that design and analyse one parameter set),
    a steady --current among them when the tool takes it."""
    current = None
    if getattr(a, "current", None) is not None:
        current = sea_state(a).current
    return plant_params(a, nominal_params(a), current)


def vehicles(a) -> list:
    """The nominal vehicles of a study: --params FILE, or --case (a comma list, or all)."""
    from tuvgen.model.params import CASES, case
    if a.params:
        return [nominal_params(a)]
    names = CASES if a.case == "all" else [c.strip() for c in a.case.split(",")]
    return [case(c) for c in names]


def saved_design(a):
    """The design file of --design (a tuvgen.control.design_file.SavedDesign), or None."""
    if not getattr(a, "design", None):
        return None
    from tuvgen.control.design_file import SavedDesign
    return SavedDesign.load(a.design)


def design_kw(a) -> dict:
    """tuvgen.setup()'s design options from a tool's --design, --eps and --u-limit: the design file (whose eps and
    wing limit decide; a different --eps or --u-limit given beside it is refused by setup), else the options."""
    import math as _m

    from tuvgen.cli.options import given
    saved = saved_design(a)
    eps = getattr(a, "eps", None)
    lim = getattr(a, "u_limit", None)
    if eps is not None:  # validated before anything heavy (the model's compile, the equilibrium)
        from tuvgen.control.hgo import hgo_gain
        hgo_gain(eps)
    if lim is not None:
        from tuvgen.loop.setup import check_u_limit
        check_u_limit(_m.radians(lim))
    if saved is None:
        return {"eps": eps, "u_limit": None if lim is None else _m.radians(lim)}
    return {"design": saved, "eps": eps if given(a, "eps") else None,
            "u_limit": _m.radians(lim) if given(a, "u_limit") else None}


def check_output_path(path, option: str) -> Path | None:
    """Refuse before any work an output file whose folder does not exist or cannot be written."""
    if path is None:
        return None
    p = Path(path)
    parent = p.parent if str(p.parent) else Path(".")
    if p.is_dir():
        raise ParameterError(f"{option} {p} is a directory; give a file name")
    if not parent.is_dir():
        raise ParameterError(f"{option} {p}: the directory {parent} does not exist; create it or choose another path")
    if not os.access(parent, os.W_OK):
        raise ParameterError(f"{option} {p}: cannot write in {parent}; choose another path")
    return p


def save_figure(draw, path, dpi=90) -> None:
    """draw() -> a matplotlib Figure, drawn off-screen (Agg) and written to path (PNG)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig = draw()
    fig.savefig(path, dpi=dpi)
    plt.close(fig)


def to_jsonable(obj):
    """numpy to JSON: arrays as (nested) lists, complex numbers as [re, im] pairs, enums by value."""
    import enum

    import numpy as np
    if isinstance(obj, np.ndarray):
        if np.iscomplexobj(obj):
            return [[float(v.real), float(v.imag)] for v in obj.ravel()]
        return obj.tolist()
    if isinstance(obj, complex):
        return [obj.real, obj.imag]
    if isinstance(obj, enum.Enum):
        return obj.value
    if isinstance(obj, (np.floating, np.integer, np.bool_)):
        return obj.item()
    if isinstance(obj, dict):
        return {str(k): to_jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [to_jsonable(v) for v in obj]
    return obj


_TOOL: dict = {}  # the running tool (set by tool()): its output carries provenance


def with_provenance(obj):
    """A tool's JSON output with `provenance` (tuvgen.provenance) in it: a result's, or each entry's of a study's
    list, with the parameter and design digests the entry names."""
    from tuvgen.provenance import provenance

    def one(d):
        if not isinstance(d, dict) or "provenance" in d:
            return d
        src = d.get("inputs") if isinstance(d.get("inputs"), dict) else d
        return {**d, "provenance": provenance(params_digest=src.get("params_digest"),
                                              design_digest=src.get("design_digest") or d.get("design_digest"))}
    return [one(d) for d in obj] if isinstance(obj, list) else one(obj)


def dump_json(obj) -> None:
    """JSON to stdout; a study's result is always a list (README, "JSON output"); from a tool, with provenance."""
    if _TOOL:
        obj = with_provenance(obj)
    json.dump(to_jsonable(obj), sys.stdout, indent=1, allow_nan=True)
    sys.stdout.write("\n")
    sys.stdout.flush()


def one_line_warnings(prog: str) -> None:
    """Warnings of the library (a rebuilt cache entry, a model left outside its validity) as one line on
    stderr, `prog: warning: message`: Python's default adds the file, line and source of the warn() call,
    which tells a user nothing."""
    def show(message, category, filename, lineno, file=None, line=None):
        print(f"{prog}: warning: {message}", file=file or sys.stderr)
    warnings.showwarning = show


# a library field whose option is named otherwise (the field -> the option's dest); every other field is the
# option of its own name (T -> --T, on_slack -> --on-slack, build_up -> --build-up)
FIELD_OPTIONS = {"kind": "patterns", "amplitude": "design_amplitude",
                 # a SeaState's fields: the irregular sea, the regular swell, the waves' water motion
                 "irregular": "sea", "regular": "heave", "kinematics": "wave_kinematics",
                 "w0_range_deg": "w0_range"}


def option_for(ap, field: str) -> str | None:
    """The option of parser ap (as the user types it, e.g. --on-slack) that sets the library field `field`."""
    dest = FIELD_OPTIONS.get(field, field)
    for act in getattr(ap, "_actions", ()):
        if act.option_strings and act.dest == dest:
            return act.option_strings[0]
    return None


def error_line(exc: Exception, ap=None) -> str:
    """The message of an expected error as a tool prints it: each library field it names (exc.fields, e.g. T,
    build_up) written as the tool's option (--T, --build-up), so that the line names what the user typed. Its
    first mention, as a whole word: a message names the field first where it speaks of the option."""
    import re
    msg = str(exc)
    for field in getattr(exc, "fields", ()):
        flag = option_for(ap, field)
        if flag:
            msg = re.sub(rf"(?<![\w.-]){re.escape(field)}(?![\w-])", flag, msg, count=1)
    return msg


def run(main_body, prog: str, ap=None) -> int:
    """Run a command body: expected errors become one line on stderr and exit code 2 (a library field the message
    names as the option of parser ap: error_line), an internal error one line and exit code 1, a closed output
    pipe a quiet exit."""
    one_line_warnings(prog)
    try:
        rc = main_body()
        sys.stdout.flush()
        return rc
    except TuvgenError as exc:
        print(f"{prog}: error: {error_line(exc, ap)}", file=sys.stderr)
        return 2
    except BrokenPipeError:
        # the reader (e.g. `| head`) has what it wanted; silence the flush at exit
        try:
            devnull = os.open(os.devnull, os.O_WRONLY)
            os.dup2(devnull, sys.stdout.fileno())
        except OSError:
            pass
        return 0
    except KeyboardInterrupt:
        print(f"{prog}: interrupted (finished runs are kept in the results store)", file=sys.stderr)
        return 130
    except Exception as exc:  # noqa: BLE001 - the last line of defence of a command-line tool
        if os.environ.get("TUVGEN_DEBUG"):
            raise
        msg = str(exc).splitlines()[0] if str(exc) else ""
        print(f"{prog}: internal error: {type(exc).__name__}: {msg[:300]} (rerun with TUVGEN_DEBUG=1 for the "
              f"traceback and report it)", file=sys.stderr)
        return 1


def tool(prog: str, build_parser, body):
    """A tool's main(argv=None, prog=prog) -> exit code, from build_parser(prog) and body(args) -> int."""
    def main(argv=None, prog: str = prog) -> int:
        ap = build_parser(prog)
        a = ap.parse_args(argv)

        def go():
            from tuvgen.cli.config import apply_config, save_config
            if getattr(a, "config", None):
                apply_config(ap, prog, a)
            if getattr(a, "save_config", None):
                save_config(prog, a)
            _TOOL["prog"] = prog
            try:
                return body(a, prog)
            finally:
                _TOOL.clear()
        return run(go, prog, ap)
    return main


def executor_from_args(a):
    from tuvgen.studies.executor import Executor
    return Executor(a.store, a.scheduler, progress=not a.no_progress)


__all__ = ["Parser", "tool", "run", "dump_json", "to_jsonable", "parse_n", "finite", "numbers"]
