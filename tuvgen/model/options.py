"""The model options: which physics the derivation writes (derive/lagrange.py implements them).

One option string names a generated model. Its canonical form is ``drag,placement`` (the cable) followed by
the non-default physics options as ``key=value``, in a fixed order::

    dissertation,lumped                                  the dissertation's model (the default, generated/n{n}/)
    crossflow,distributed                                the improved cable
    dissertation,lumped,aoa=atan-dir,added-mass=local    the dissertation's cable, drag against the true flow,
                                                         the vehicle's added mass in the local water
    dissertation,lumped,water=moving                     the dissertation's model with the water's motion as
                                                         inputs (the waves' kinematics, --wave-kinematics)

Every option is default-off: the default string is the dissertation's model and its generated code. Another
option's code lives in generated/n{n}_{words}/ (or is derived on first use into the cache) and is keyed by the
whole string (model hash, manifest, results store), so two readings never share a cached number.
The string travels through the runtime under the name ``cable`` (the first option it held), so every tool's
``--cable`` and every study spec carries the physics options too.
"""
from __future__ import annotations

CABLE_DRAG_LAWS = {
    "dissertation": "the dissertation's law: (CD_c1 alpha^2 + CD_c2) V^2 along the flow, alpha the angle of "
                    "attack of the link",
    "crossflow": "Morison cross-flow drag (MoorDyn, OrcaFlex): 1/2 rho d (Cd_n |v_n| v_n + pi Cd_t |v_t| v_t) "
                 "from the normal and tangential velocity relative to the water",
}
CABLE_PLACEMENTS = {
    "lumped": "each segment's mass, weight, buoyancy and drag at its lower node (the dissertation's; first "
              "order in 1/n)",
    "distributed": "each segment's mass, added mass, weight, buoyancy and drag integrated over it by two-point "
                   "Gauss quadrature (second order in 1/n)",
}
DEFAULT_CABLE = "dissertation,lumped"

# the physics options beyond the cable: {key: {value: meaning}}, the first value the default (issue 26)
MODEL_OPTIONS = {
    "aoa": {
        "atan": "the printed angle of attack atan(v_z / v_x) for every force (the default; it turns the drag to "
                "push with the flow when v_x < 0)",
        "atan2": "atan2(v_z, v_x): forces follow the true flow direction (the coefficient polynomials see angles "
                 "up to pi)",
        "atan-dir": "each drag opposes its true relative velocity, with the printed coefficient on the acute "
                    "angle atan(v_z / v_x) (bounded, continuous); the lift as printed",
    },
    "added-mass": {
        "depth0": "the vehicle's added-mass (Munk) terms see its velocity relative to the water at depth 0 (the "
                  "default; exact in a uniform current)",
        "local": "the vehicle's added-mass terms see its velocity relative to the local water at its centre, as "
                 "in a uniform stream of the current there (frozen: a steady stream)",
    },
    "wing": {
        "linear": "lift linear in the angle of attack, drag quadratic (the dissertation's, up to the wing limit)",
        "stall": "a smooth static stall curve per foil: lift and drag blend to the flat plate's beyond "
                 "alpha_stall (parameters CL_max and alpha_stall of each wing, tuvgen/data/parameters.toml)",
    },
    "water": {
        "still": "the water at rest apart from the current (the default)",
        "moving": "every force point's water velocity and acceleration (the waves' orbital motion, X0 Z0) are "
                  "inputs w of extra functions ode_w, tension_w, flow_w, eom_w (tuvgen.sea.kinematics fills them "
                  "in the closed loop: --wave-kinematics); the standard functions are the still water's",
    },
}
# the make variable of each option (make derive N=1 AOA=atan-dir ADDED_MASS=local WING=stall)
MAKE_VARIABLES = {"aoa": "AOA", "added-mass": "ADDED_MASS", "wing": "WING", "water": "WATER"}
# the physics of the sea rather than of the vehicle: not shared by the controller's design model (design_option)
SEA_OPTIONS = ("water",)


def defaults() -> dict:
    """{key: default value} of the physics options."""
    return {k: next(iter(v)) for k, v in MODEL_OPTIONS.items()}


def cable_choices(default: bool = True) -> str:
    text = (f"a drag law ({', '.join(CABLE_DRAG_LAWS)}) and a force placement ({', '.join(CABLE_PLACEMENTS)}), "
            "comma-separated, e.g. crossflow,distributed, optionally with the physics options "
            + ", ".join(f"{k}={'|'.join(v)}" for k, v in MODEL_OPTIONS.items()))
    return text + (f" (default {DEFAULT_CABLE})" if default else "")


def option_choices(key: str) -> str:
    """'a | b | c' with each value's meaning, for a help text."""
    return "; ".join(f"{v}: {text}" for v, text in MODEL_OPTIONS[key].items())


def _value_key(word: str):
    """The option key a bare value belongs to (None if it is no option's value or more than one's)."""
    keys = [k for k, vals in MODEL_OPTIONS.items() if word in vals]
    return keys[0] if len(keys) == 1 else None


def parse_cable(cable: str | None) -> str:
    """The canonical form of a model option string ('crossflow' alone means crossflow,lumped; the order of the
    words does not matter; a physics option is key=value or its bare value, e.g. atan-dir). Raises
    ParameterError listing the choices."""
    from tuvgen.errors import ParameterError
    if cable is None:
        return DEFAULT_CABLE
    if not isinstance(cable, str):
        raise ParameterError(f"cable option must be a string, got {cable!r}: choose {cable_choices()}")
    words = [w.strip().lower() for w in cable.split(",") if w.strip()]
    if not words:
        raise ParameterError(f"empty cable option in {cable!r}: choose {cable_choices()}")
    drag, place, opts = [], [], {}
    for w in words:
        if w in CABLE_DRAG_LAWS:
            drag.append(w)
            continue
        if w in CABLE_PLACEMENTS:
            place.append(w)
            continue
        key, eq, val = w.partition("=")
        if not eq:
            key, val = _value_key(w), w
        key = None if key is None else key.replace("_", "-")
        if key not in MODEL_OPTIONS or val not in MODEL_OPTIONS[key]:
            what = (f"unknown value {val!r} of {key}: choose {' | '.join(MODEL_OPTIONS[key])}" if key in MODEL_OPTIONS
                    else f"unknown cable option {w!r}")
            raise ParameterError(f"{what} in {cable!r}: choose {cable_choices()}")
        if key in opts and opts[key] != val:
            raise ParameterError(f"model option {cable!r} names {key} twice ({opts[key]}, {val})")
        opts[key] = val
    if len(drag) > 1 or len(place) > 1:
        raise ParameterError(f"cable option {cable!r} names more than one drag law or placement: choose "
                             f"{cable_choices()}")
    d0, p0 = DEFAULT_CABLE.split(",")
    out = [drag[0] if drag else d0, place[0] if place else p0]
    base = defaults()
    out += [f"{k}={opts[k]}" for k in MODEL_OPTIONS if opts.get(k, base[k]) != base[k]]
    return ",".join(out)


def split(cable: str | None) -> tuple[str, dict]:
    """('drag,placement', {key: value} of every physics option, defaults included) of an option string."""
    words = parse_cable(cable).split(",")
    opts = defaults()
    opts.update(w.split("=", 1) for w in words[2:])
    return ",".join(words[:2]), opts


def combine(cable: str | None = None, **options) -> str:
    """The canonical string of a cable option with physics options given apart (aoa=..., added_mass=...,
    wing=...; None leaves the string's own). Raises ParameterError for a bad value or a conflict."""
    from tuvgen.errors import ParameterError
    cab, have = split(cable)
    given = parse_cable(cable).split(",")[2:]
    words = [cab] + given
    for key, val in options.items():
        if val is None:
            continue
        key = key.replace("_", "-")
        if key not in MODEL_OPTIONS:
            raise ParameterError(f"unknown model option {key!r}: choose {', '.join(MODEL_OPTIONS)}")
        val = str(val).strip().lower()
        if val not in MODEL_OPTIONS[key]:
            raise ParameterError(f"unknown {key} {val!r}: choose {option_choices(key)}")
        if any(w.startswith(key + "=") for w in given) and have[key] != val:
            raise ParameterError(f"{key} is {have[key]} in the cable option {cable!r} and {val} apart: give it once")
        words.append(f"{key}={val}")
    return parse_cable(",".join(words))


def cable_dirname(n: int, cable: str = DEFAULT_CABLE) -> str:
    """Folder of the generated code of order n and a model option: n{n} (the default), else n{n}_{words},
    e.g. n2_crossflow_distributed, n1_dissertation_lumped_aoa-atan-dir."""
    cable = parse_cable(cable)
    return f"n{n}" if cable == DEFAULT_CABLE else f"n{n}_" + cable.replace(",", "_").replace("=", "-")


def derive_command(n: int, cable: str = DEFAULT_CABLE) -> str:
    """The command that (re)generates the code of order n with this model option."""
    cab, opts = split(cable)
    base = defaults()
    return (f"make derive N={n}" + ("" if cab == DEFAULT_CABLE else f" CABLE={cab}")
            + "".join(f" {MAKE_VARIABLES[k]}={v}" for k, v in opts.items() if v != base[k]))


def derive_on_first_use(cable: str) -> bool:
    """Whether the runtime derives a missing order on first use: for every option but the committed default
    (whose orders 1, 2, 3, 5 ship; another order of it is refused with its make derive command)."""
    return parse_cable(cable) != DEFAULT_CABLE


def option_tag(cable: str | None) -> str:
    """'' for the default model, else '_' + the option string as a C identifier's tail (the names of the compiled
    closed loops, e.g. _crossflow_distributed, _dissertation_lumped_aoa_atan_dir)."""
    import re
    cable = parse_cable(cable)
    return "" if cable == DEFAULT_CABLE else "_" + re.sub(r"[^0-9A-Za-z_]", "_", cable.replace(",", "_"))


def design_option(cable: str | None) -> str:
    """The model option of the controllers' n = 1 design and observer model for a plant of option `cable`: the
    dissertation's cable with the plant's physics options (a reading of the angle of attack, the added mass's
    flow, the wing law are the one vehicle's physics, which its designer's model shares; the cable's
    discretisation is the plant's alone)."""
    _, opts = split(cable)
    return combine(DEFAULT_CABLE, **{k.replace("-", "_"): v for k, v in opts.items() if k not in SEA_OPTIONS})


def has_water_inputs(cable: str | None) -> bool:
    """Whether the model option's generated code takes the water's motion as inputs (water=moving)."""
    return split(cable)[1]["water"] == "moving"
