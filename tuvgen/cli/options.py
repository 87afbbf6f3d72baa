"""The tools' options from one table (tuvgen/cli/options.toml): a tool names the options it takes.

    ap = parser(prog, description, ["case", "params", "n", "format"], n={"default": "1,2,3,5"})

Placeholders in the table ({cases}, {controllers}, {WING_LIMIT_DEG} ...) are filled from the package,
so help texts and defaults follow the data and tuvgen/defaults.py.
"""
from __future__ import annotations

import argparse
import tomllib
from functools import lru_cache
from importlib import resources


class DefaultFloat(float):
    """An option's default (not given by the user): a float that says so (given() below)."""


class DefaultInt(int):
    """An option's default integer (not given)."""


class DefaultStr(str):
    """An option's default text (not given)."""


_DEFAULT_TYPES = {float: DefaultFloat, int: DefaultInt, str: DefaultStr}


def as_default(value):
    """value marked as a default (bool and None stay as they are: a flag's False and None mean 'not given')."""
    kind = _DEFAULT_TYPES.get(type(value))
    return kind(value) if kind is not None else value


def given(a, dest: str) -> bool:
    """Whether the user gave the option `dest` (on the command line or in a --config file), not its default."""
    v = getattr(a, dest, None)
    return not (v is None or v is False or isinstance(v, (DefaultFloat, DefaultInt, DefaultStr)))


@lru_cache(maxsize=None)
def table() -> dict:
    with resources.files("tuvgen.cli").joinpath("options.toml").open("rb") as fh:
        return tomllib.load(fh)


def _context() -> dict:
    """The values the placeholders name (computed when a parser is built, not at import)."""
    from tuvgen import defaults
    from tuvgen.loop.controllers import REGISTRY
    from tuvgen.loop.setup import INITIAL_STATES
    from tuvgen.loop.simulate import ON_SLACK
    from tuvgen.model.loader import cable_choices
    from tuvgen.model.options import MODEL_OPTIONS, option_choices
    from tuvgen.model.params import CASES
    from tuvgen.studies.store import default_store
    from tuvgen.studies.track import PERTURBATIONS
    return {
        "cases": ", ".join(CASES), "controllers": ", ".join(REGISTRY),
        "controller_help": "; ".join(f"{k}: {c.label}" for k, c in REGISTRY.items()),
        "initial_states": list(INITIAL_STATES), "initial_help": "; ".join(f"{k}: {v}" for k, v in INITIAL_STATES.items()),
        "on_slack_choices": list(ON_SLACK), "on_slack_help": "; ".join(f"{k}: {v}" for k, v in ON_SLACK.items()),
        "perturbations": "; ".join(PERTURBATIONS), "default_store": str(default_store()),
        "cable_choices": cable_choices(default=False),
        **{f"{k.replace('-', '_')}_values": list(v) for k, v in MODEL_OPTIONS.items()},
        **{f"{k.replace('-', '_')}_help": option_choices(k) for k in MODEL_OPTIONS},
        **{k: getattr(defaults, k) for k in ("HGO_EPS", "HGO_ALPHA1", "HGO_ALPHA2", "WING_LIMIT_DEG", "RTOL", "ATOL",
                                             "MC_METHOD", "MC_RTOL", "MC_ATOL")},
    }


def _fill(value, ctx):
    if isinstance(value, str) and value.startswith("{") and value.endswith("}") and value[1:-1] in ctx:
        return ctx[value[1:-1]]  # a whole placeholder keeps its type (a list of choices, a number)
    return value.format(**ctx) if isinstance(value, str) else value


def add(ap: argparse.ArgumentParser, name: str, ctx: dict | None = None, **override) -> None:
    """Add the option `name` of the table to ap (override: default, help, ... for this tool)."""
    from tuvgen.cli.common import finite, integer
    ctx = ctx if ctx is not None else _context()
    spec = {**table()[name], **override}
    kind = spec.pop("type", "str")
    flags = spec.pop("flags")
    kw = {k: _fill(v, ctx) for k, v in spec.items()}
    # argparse %-formats help texts: a literal % (the perturbation names) must be doubled
    kw["help"] = kw.get("help", "").replace("%", "%%")
    if kind == "finite":
        kw["type"] = finite
        if "default" in kw:
            kw["default"] = float(kw["default"])
    elif kind == "int":
        kw["type"] = integer
        if "default" in kw:
            kw["default"] = int(kw["default"])
    elif kind == "flag":
        kw["action"] = "store_true"
    elif kind != "choice" and kind != "str":
        raise ValueError(f"options.toml: option {name} has unknown type {kind!r}")
    kw.setdefault("default", None)
    kw["default"] = as_default(kw["default"])
    ap.add_argument(*flags, dest=flags[0].lstrip("-").replace("-", "_"), **kw)


@lru_cache(maxsize=None)
def groups() -> dict:
    """{option name: its --help section} from tuvgen/cli/groups.toml."""
    with resources.files("tuvgen.cli").joinpath("groups.toml").open("rb") as fh:
        return {name: title for title, names in tomllib.load(fh)["groups"].items() for name in names}


def parser(prog: str, description: str, names, *, epilog: str | None = None, raw: bool = False, **overrides):
    """A Parser for prog with the named options, in --help sections (groups.toml) in the order of the sections'
    first options, each section's options in the order given; overrides: {name: {key: value}}."""
    from tuvgen.cli.common import Parser, RawParserFormatter
    kw = {"formatter_class": RawParserFormatter} if raw else {}
    ap = Parser(prog=prog, description=description, epilog=epilog, **kw)
    ctx = _context()
    names = list(names)
    if "cable" in names:  # the physics options of the model travel with the cable option (one string)
        at = names.index("cable") + 1
        names[at:at] = [k for k in MODEL_FLAGS if k not in names]
    names += [k for k in ("save-config", "config") if k not in names]  # every tool's run saved and rerun
    sections = {}
    for name in names:
        title = groups().get(name, "other options")
        if title not in sections:
            sections[title] = ap.add_argument_group(title)
    for name in names:
        add(sections[groups().get(name, "other options")], name, ctx, **overrides.get(name.replace("-", "_"), {}))
    if "cable" in names:
        _fold_model_options(ap)
    return ap


MODEL_FLAGS = ("aoa", "added-mass", "wing")


def _fold_model_options(ap) -> None:
    """After parsing, --aoa, --added-mass and --wing join --cable in the one model option string
    (tuvgen/model/options.py), so every tool and study passes them where it passes the cable; a conflict
    (--cable atan2 --aoa atan-dir) is refused in one line."""
    parse = ap.parse_known_args

    def parse_known_args(args=None, namespace=None):
        from tuvgen.errors import ParameterError
        from tuvgen.model.options import combine
        ns, rest = parse(args, namespace)
        try:
            ns.cable = combine(ns.cable, **{k.replace("-", "_"): getattr(ns, k.replace("-", "_"), None)
                                            for k in MODEL_FLAGS},
                               # the waves' water motion needs the plant's code of it
                               water="moving" if getattr(ns, "wave_kinematics", False) else None)
        except ParameterError as exc:
            ap.error(f"--cable/--aoa/--added-mass/--wing: {exc}")
        return ns, rest

    ap.parse_known_args = parse_known_args
