"""Load the generated model of order n (no SymPy): compiled C, cached, or the CasADi VM.

>>> from tuvgen.model import load_model
>>> m = load_model(1)               # compiles generated/n1/*.c once, then reuses the cache
>>> xdot = m.ode(x, u, p)           # numpy in, numpy out; x (2n+2,), u (2,), p (len(NAMES),)

The functions are named CasADi Functions ``tuv_n{n}_<name>`` with one argument order
(x, u, p) / (x, p) / (z, p); ``m.f[name]`` gives the CasADi Function itself (call it with SX/MX
to embed it in a larger graph, e.g. a closed loop or an integrator).

Environment: TUVGEN_GENERATED (folder of generated code, default <repo>/generated),
TUVGEN_CACHE (compiled-library cache, default ~/.cache/tuvgen), TUVGEN_BACKEND (c | vm),
CC (the C compiler, default cc).
"""
from __future__ import annotations

import hashlib
import json
import os
import shutil
import tempfile
import warnings
from concurrent.futures import ThreadPoolExecutor
from contextlib import contextmanager
from functools import lru_cache
from pathlib import Path

import casadi as ca
import numpy as np

from tuvgen.errors import ModelError, ParameterError
from tuvgen.model import params as _params
# every compile goes through the one compiled-code cache (trusted by content); re-exported for callers
from tuvgen.model.ccache import cache_dir, cache_source, compile_functions, compile_library, load_path  # noqa: F401
from tuvgen.model.options import (  # noqa: F401
    CABLE_DRAG_LAWS,
    CABLE_PLACEMENTS,
    DEFAULT_CABLE,
    MODEL_OPTIONS,
    cable_choices,
    cable_dirname,
    combine,
    derive_command,
    derive_on_first_use,
    parse_cable,
)

# a source checkout (editable install) has derive/ and generated/ beside the package
REPO = Path(__file__).resolve().parents[2]
GENERATOR_VERSION = "1"


class CompilerWarning(UserWarning):
    """No working C compiler: the slower CasADi virtual machine is used instead."""


def generated_dir() -> Path:
    """Folder of the generated code: $TUVGEN_GENERATED, else the package data tuvgen.generated (the
    repository's generated/ in a checkout, a copy of it in an installed wheel)."""
    env = os.environ.get("TUVGEN_GENERATED")
    if env:
        return Path(env)
    if (REPO / "derive").is_dir() and (REPO / "generated" / "__init__.py").is_file():
        # a source checkout uses its own generated/: an editable install of another checkout (a git worktree
        # beside it) maps tuvgen.generated to that one's, whose code is stale against this model definition
        return REPO / "generated"
    from importlib import resources
    return Path(str(resources.files("tuvgen.generated")))


def model_hash(root: Path, sources: list[str], aoa: str, generator_version: str = GENERATOR_VERSION,
               cable: str = DEFAULT_CABLE) -> str:
    """sha256 over the model-definition sources and derive options (shared with derive/emit.py)."""
    h = hashlib.sha256()
    for rel in sources:
        h.update(rel.encode())
        h.update((root / rel).read_bytes().replace(b"\r\n", b"\n"))
    h.update(f"aoa={aoa};cable={parse_cable(cable)};generator={generator_version}".encode())
    return h.hexdigest()


def available_orders(cable: str = DEFAULT_CABLE, directory: Path | None = None) -> list[int]:
    """The orders n generated (in `directory`, default generated_dir()) for a cable option."""
    d = generated_dir() if directory is None else Path(directory)
    cable = parse_cable(cable)
    out = []
    for sub in d.glob("n*/manifest.json"):
        try:
            n = int(sub.parent.name.partition("_")[0][1:])
        except ValueError:
            continue
        if sub.parent.name == cable_dirname(n, cable):
            out.append(n)
    return sorted(out)


def _cable_text(cable: str) -> str:
    return "" if cable == DEFAULT_CABLE else f" with cable {cable}"


def check_generated(n: int, cable: str = DEFAULT_CABLE, directory: Path | None = None) -> dict:
    """Return the manifest of order n (and cable option) after checking it is present, of that cable
    option, intact and current. `directory`: the folder holding n{n}[_drag_placement]/ (default
    generated_dir())."""
    if not isinstance(n, (int, np.integer)) or isinstance(n, bool) or n < 1:
        raise ModelError(f"n must be an integer >= 1, got {n!r}")
    cable = parse_cable(cable)
    fix = derive_command(n, cable)
    base = generated_dir() if directory is None else Path(directory)
    d = base / cable_dirname(n, cable)
    man_path = d / "manifest.json"
    if not man_path.is_file():
        have = ", ".join(map(str, available_orders(cable, base))) or "none"
        raise ModelError(f"no generated model for n = {n}{_cable_text(cable)} in {d.parent} (have: {have}): run {fix}")
    try:
        man = json.loads(man_path.read_text())
    except json.JSONDecodeError as exc:
        raise ModelError(f"{man_path} is corrupt ({exc}): run {fix}") from None
    built = man.get("cable", DEFAULT_CABLE)
    try:  # code of an older generator kept the angle of attack apart from the cable option
        built_option = combine(built, aoa=man.get("aoa", "atan"))
    except ParameterError:
        built_option = built
    if built_option != cable or man.get("n") not in (None, n):
        raise ModelError(f"generated code in {d} is of the model n = {man.get('n')} with cable {built_option}, not "
                         f"n = {n} with cable {cable}: run {fix}")
    for rel, digest in man["files"].items():
        path = d / rel
        if not path.is_file():
            raise ModelError(f"generated file {path} is missing: run {fix}")
        if hashlib.sha256(path.read_bytes()).hexdigest() != digest:
            raise ModelError(f"generated file {path} differs from its manifest (edited by hand?): run {fix}")
    if man["parameters"] != _params.NAMES:
        raise ModelError(f"generated model n = {n}{_cable_text(cable)} was built for another parameter order "
                         f"(tuvgen/data/parameters.toml changed): run {fix}")
    # In a source checkout the model definition is beside us: refuse stale code.
    if (REPO / "derive").is_dir() and all((REPO / s).is_file() for s in man["model_sources"]):
        now = model_hash(REPO, man["model_sources"], man["aoa"], man.get("generator_version", GENERATOR_VERSION),
                         built)
        if now != man["model_hash"]:
            raise ModelError(f"generated model n = {n}{_cable_text(cable)} is stale (the model definition in "
                             f"{', '.join(man['model_sources'])} changed since it was derived): run {fix}")
    return man


# ---- code derived on demand (the cable study's higher orders) ----
# the generated C files of an order and the functions in each (derive/emit.py writes them)
FUNCTION_GROUPS = {
    "model": ("ode", "eom", "output", "lie", "T", "energy", "flow", "tension", "Tinv"),
    "jacobians": ("ode_jac", "output_jac", "lie_jac", "T_jac", "Tinv_jac"),
    "statics": ("statics", "statics_jac"),
}
# the model group's functions of the water's motion, in the code of a water=moving option only (derive/emit.py)
WATER_FUNCTIONS = ("ode_w", "eom_w", "flow_w", "tension_w", "water_points")


def groups_for(functions) -> tuple:
    """The groups (C files) holding the named functions (every group for None)."""
    if functions is None:
        return tuple(FUNCTION_GROUPS)
    out = []
    for f in functions:
        g = [k for k, names in FUNCTION_GROUPS.items() if f in names] or (["model"] if f in WATER_FUNCTIONS else [])
        if not g:
            raise ModelError(f"no generated function {f!r}; known: "
                             + ", ".join(n for names in FUNCTION_GROUPS.values() for n in names))
        out += g
    return tuple(k for k in FUNCTION_GROUPS if k in out)


def _derive_emit():
    """derive.emit of the source checkout beside the package (ModelError if there is none or SymPy is missing)."""
    import sys
    if not (REPO / "derive" / "emit.py").is_file():
        raise ModelError(f"no derive/ beside the package in {REPO}: deriving on demand needs a source checkout")
    if str(REPO) not in sys.path:
        sys.path.insert(0, str(REPO))
    try:
        from derive import emit
    except ImportError as exc:
        raise ModelError(f"cannot derive on demand ({exc}): install the derive extra (pip install -e '.[derive]')") from None
    return emit


def on_demand_dir() -> Path:
    """Folder of code derived on demand: cache_dir()/generated/<hash of the model definition>/, so two
    checkouts sharing a cache do not overwrite each other's code (stale code is refused as ever)."""
    h = hashlib.sha256()
    for rel in _derive_emit().MODEL_SOURCES:
        h.update(rel.encode())
        h.update((REPO / rel).read_bytes().replace(b"\r\n", b"\n"))
    return cache_dir() / "generated" / h.hexdigest()[:16]


MAX_DERIVE_N = {"dynamics": 40, "statics": 100}  # the largest order derived on first use (a run, or the cable study)


def derive_seconds(n: int, groups=tuple(FUNCTION_GROUPS)) -> float:
    """A rough estimate of the time [s] to derive and emit order n (BENCHMARKS.md: 12 s at n = 20, as n^2.4;
    the statics alone about a third)."""
    full = 12.0 * (n / 20) ** 2.4
    return full if set(groups) - {"statics"} else full / 3


def _check_derive_size(n: int, cable: str, groups) -> float:
    """The estimated derivation time [s] of groups of order n, after refusing an order above MAX_DERIVE_N."""
    est = derive_seconds(n, groups)
    kind = "dynamics" if set(groups) - {"statics"} else "statics"
    if n > MAX_DERIVE_N[kind]:
        raise ModelError(f"n = {n}{_cable_text(cable)} is not generated, and deriving it on first use is refused "
                         f"above n = {MAX_DERIVE_N[kind]} for the {kind} (about {est:.0f} s here, growing as n^2.4): "
                         f"derive it ahead with {derive_command(n, cable)} and point TUVGEN_GENERATED at it, or "
                         f"choose fewer segments")
    return est


def check_derivable(n: int, cable: str = DEFAULT_CABLE, functions=None) -> None:
    """Refuse up front (ModelError with the bound) an order whose code is not there and is too large to derive
    on first use (MAX_DERIVE_N): before any other derivation or design starts."""
    cable = parse_cable(cable)
    want = set(groups_for(functions))
    for base in (generated_dir(), None):
        try:
            d = base if base is not None else on_demand_dir()
            man = check_generated(n, cable, d)
        except ModelError:
            continue
        if want <= set(man.get("groups", FUNCTION_GROUPS)):
            return
    _check_derive_size(int(n), cable, tuple(want))


def generate_on_demand(n: int, cable: str = DEFAULT_CABLE, functions=None, quiet: bool = True) -> Path:
    """The folder holding current code of order n (and cable option) with `functions` (default: all):
    generated_dir() if it has it, else on_demand_dir(), where it is derived (the C files those
    functions need, and always the model's and its statics') the first time. Code in generated_dir() that is
    stale or edited is refused, as by load_model. Needs a source checkout with SymPy (derive/ beside the package)."""
    cable = parse_cable(cable)
    want = set(groups_for(functions))
    if (generated_dir() / cable_dirname(n, cable) / "manifest.json").is_file():
        man = check_generated(n, cable)
        if want <= set(man.get("groups", FUNCTION_GROUPS)):
            return generated_dir()
    try:
        emit = _derive_emit()
    except ModelError as exc:
        raise ModelError(f"no generated model for n = {n}{_cable_text(cable)} in {generated_dir()} and {exc}; or "
                         f"run {derive_command(n, cable)} in a source checkout") from None
    base = on_demand_dir()
    with cache_lock(f"derive-{base.name}-{cable_dirname(n, cable)}"):  # one derivation at a time (others wait, reuse)
        _derive_into(emit, base, n, cable, want, quiet)
    return base


def _derive_into(emit, base: Path, n: int, cable: str, want: set, quiet: bool) -> None:
    """Derive order n (cable option) into base/ unless it already holds current code with the groups `want`."""
    have: set = set()
    try:
        have = set(check_generated(n, cable, base).get("groups", ()))
        if want <= have:
            return
    except ModelError:
        have = set()  # absent, or stale (another derivation): derive afresh
    # the model and its statics together: a first run asks for the statics (its equilibrium) and then for the
    # model (its loop), and each derivation repeats the symbolic work (minutes at n = 20); beyond n = 20 only what
    # is asked (the cable study's long cables need the statics alone, whose derivation is far cheaper)
    both = {"model", "statics"} if n <= 20 else set()
    groups = tuple(g for g in FUNCTION_GROUPS if g in want | have | both)
    est = _check_derive_size(n, cable, groups)
    import sys
    print(f"deriving the model n = {n}{_cable_text(cable)} ({', '.join(groups)}) on first use: about {est:.0f} s, "
          f"then cached in {base}", file=sys.stderr, flush=True)
    base.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=".derive-", dir=base))
    try:
        from tuvgen.progress import ticking  # SymPy reports nothing: the seconds it has taken, on a terminal
        with ticking(f"deriving n = {n}{_cable_text(cable)}"):
            emit.emit(int(n), tmp, cable=cable, groups=groups, quiet=quiet)
        final = base / cable_dirname(n, cable)
        if final.exists():  # replace as a whole (a reader sees the old or the new folder)
            os.replace(final, tmp / "old")
        os.replace(tmp / cable_dirname(n, cable), final)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


@contextmanager
def cache_lock(name: str):
    """Hold an exclusive lock on cache_dir()/.{name}.lock while building `name` into the cache: a second process
    (a pytest-xdist worker, a Dask worker) that wants the same file waits, then finds it built, instead of
    building it again beside the first. The builds stay atomic (os.replace); without fcntl there is no lock."""
    try:
        import fcntl
    except ImportError:  # not POSIX: concurrent builds only duplicate work
        yield
        return
    cache_dir().mkdir(parents=True, exist_ok=True)
    with open(cache_dir() / f".{name}.lock", "a") as fh:
        fcntl.flock(fh, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(fh, fcntl.LOCK_UN)


class Model:
    """The generated functions of one order n (and cable option), ready to call.

    Attributes
    ----------
    n : number of cable segments; nx = 2(n+1) states, nu = 2 inputs.
    cable : the cable option "drag,placement" of the generated code (DEFAULT_CABLE: the dissertation's).
    backend : "c" (compiled, cached shared library) or "vm" (CasADi virtual machine).
    f : dict name -> casadi.Function (names without the tuv_n{n}_ prefix: ode, ode_jac, eom, ...); only the
        `functions` asked for (and the others of their C files) when given.
    manifest : the generated manifest (model hash, versions, functions).
    directory : the folder holding n{n}[_drag_placement]/ (default generated_dir()).
    """

    def __init__(self, n: int, backend: str | None = None, *, cable: str = DEFAULT_CABLE, functions=None,
                 directory: Path | None = None):
        self.n = int(n)
        self.nx = 2 * (self.n + 1)
        self.cable = parse_cable(cable)
        self.manifest = check_generated(self.n, self.cable, directory)
        d = (generated_dir() if directory is None else Path(directory)) / cable_dirname(self.n, self.cable)
        want = backend or os.environ.get("TUVGEN_BACKEND", "c")
        if want not in ("c", "vm"):
            raise ModelError(f"unknown backend {want!r}: use 'c' or 'vm'")
        prefix = f"tuv_n{self.n}_"
        have = {name[len(prefix):] for name in self.manifest["functions"]}
        if functions is not None:
            missing = [f for f in functions if f not in have]
            if missing:
                raise ModelError(f"generated code in {d} has no function {', '.join(missing)}: run "
                                 f"{derive_command(self.n, self.cable)}")
        needed = None if functions is None else set(functions)
        self.f: dict[str, ca.Function] = {}
        self.backend = "vm"
        self.libraries: list[Path] = []
        if want == "c":
            try:
                srcs = [(s, names) for s, names in self.manifest["c_sources"].items()
                        if needed is None or any(nm[len(prefix):] in needed for nm in names)]
                # compile the model and its Jacobians side by side (2 cores); -O1 for large
                # Jacobians (the statics hold one too), whose -O2 compile time explodes with n (n = 20 statics:
                # -O1 1.8x faster to build, BENCHMARKS_COMPILE.md; they run a few Newton steps)
                with ThreadPoolExecutor(max_workers=2) as pool:
                    libs = list(pool.map(
                        lambda s: compile_library((d / s).absolute(), "-O1" if s.endswith(("_jac.c", "_statics.c"))
                                                  and self.n >= 10 else "-O2"),
                        [s for s, _ in srcs]))
                for (src, names), lib in zip(srcs, libs):
                    self.libraries.append(lib)
                    for name in names:
                        self.f[name.split("_", 2)[2]] = ca.external(name, load_path(lib))
                self.backend = "c"
            except (OSError, RuntimeError) as exc:
                warnings.warn(f"{exc}; falling back to the CasADi virtual machine (about 5-10x slower)",
                              CompilerWarning, stacklevel=2)
                self.f = {}
        if not self.f:
            for name in self.manifest["functions"]:
                if needed is not None and name[len(prefix):] not in needed:
                    continue
                text = (d / "casadi" / f"{name}.casadi").read_text()
                self.f[name.split("_", 2)[2]] = ca.Function.deserialize(text)

    # ---- numpy conveniences (not for inner loops: each call converts its arguments) ----
    def _p(self, p):
        p = np.asarray(p, dtype=float).ravel()
        if p.shape != (len(_params.NAMES),):
            raise ModelError(f"parameter vector has length {p.size}, expected {len(_params.NAMES)} "
                             f"(order of tuvgen/data/parameters.toml; build it with tuvgen.params.case('C2').vector())")
        return p

    def _x(self, x):
        x = np.asarray(x, dtype=float).ravel()
        if x.shape != (self.nx,):
            raise ModelError(f"state has length {x.size}, expected {self.nx} for n = {self.n}")
        return x

    def call(self, name: str, *args):
        """Evaluate function `name` on numpy arguments; returns a tuple of numpy arrays."""
        if name not in self.f:
            raise ModelError(f"function {name!r} of n = {self.n} (cable {self.cable}) is not loaded (loaded: "
                             f"{', '.join(sorted(self.f))}): load_model(..., functions=None) loads every function")
        res = self.f[name](*args)
        if isinstance(res, (list, tuple)):
            return tuple(np.array(r) for r in res)
        return (np.array(res),)

    def ode(self, x, u, p) -> np.ndarray:
        """xdot, shape (2n+2,), [rad/s, rad/s^2]."""
        return self.call("ode", self._x(x), np.asarray(u, float), self._p(p))[0].ravel()

    def ode_jac(self, x, u, p) -> tuple[np.ndarray, np.ndarray]:
        """(df/dx (2n+2, 2n+2), df/du (2n+2, 2))."""
        return self.call("ode_jac", self._x(x), np.asarray(u, float), self._p(p))

    def output(self, x, p) -> np.ndarray:
        """y = (depth of O_{n+1} [m], attitude [rad])."""
        return self.call("output", self._x(x), self._p(p))[0].ravel()

    def output_jac(self, x, p) -> np.ndarray:
        return self.call("output_jac", self._x(x), self._p(p))[0]


@lru_cache(maxsize=None)
def _load(n: int, backend: str | None, cable: str, functions: tuple | None, directory: str | None) -> Model:
    return Model(n, backend, cable=cable, functions=functions, directory=None if directory is None else Path(directory))


def load_model(n: int, backend: str | None = None, *, cable: str = DEFAULT_CABLE, functions=None,
               generate: bool = False) -> Model:
    """The generated model of order n (cached per process).

    cable : the cable option "drag,placement" (DEFAULT_CABLE, the dissertation's; parse_cable); its code is
        generated/n{n}_{drag}_{placement}/ (make derive N=n CABLE=drag,placement).
    functions : only these functions (and the others of their C files) are compiled and loaded (default: all);
        the cable study asks for ("statics", "statics_jac") and never compiles the dynamics' Jacobians.
    generate : derive an order that is not generated on demand into the cache (generate_on_demand; a
        source checkout with SymPy), instead of refusing it with the make derive command.
    """
    if not isinstance(n, (int, np.integer)) or isinstance(n, bool) or n < 1:
        raise ModelError(f"n must be an integer >= 1, got {n!r}")
    cable = parse_cable(cable)
    functions = None if functions is None else tuple(sorted(set(functions)))
    # the folder is part of the cache key: TUVGEN_GENERATED may point elsewhere later in the process
    base = generate_on_demand(int(n), cable, functions) if generate else generated_dir()
    return _load(int(n), backend, cable, functions, str(base))
