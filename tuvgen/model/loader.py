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
import subprocess
import tempfile
import warnings
from concurrent.futures import ThreadPoolExecutor
from functools import lru_cache
from pathlib import Path

import casadi as ca
import numpy as np

from tuvgen.errors import ModelError
from tuvgen.model import params as _params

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
    from importlib import resources
    return Path(str(resources.files("tuvgen.generated")))


def cache_dir() -> Path:
    return Path(os.environ.get("TUVGEN_CACHE", Path.home() / ".cache" / "tuvgen"))


def model_hash(root: Path, sources: list[str], aoa: str, generator_version: str = GENERATOR_VERSION) -> str:
    """sha256 over the model-definition sources and derive options (shared with derive/emit.py)."""
    h = hashlib.sha256()
    for rel in sources:
        h.update(rel.encode())
        h.update((root / rel).read_bytes().replace(b"\r\n", b"\n"))
    h.update(f"aoa={aoa};generator={generator_version}".encode())
    return h.hexdigest()


def available_orders() -> list[int]:
    d = generated_dir()
    out = []
    for sub in d.glob("n*/manifest.json"):
        try:
            out.append(int(sub.parent.name[1:]))
        except ValueError:
            pass
    return sorted(out)


def check_generated(n: int) -> dict:
    """Return the manifest of order n after checking it is present, intact and current."""
    if not isinstance(n, (int, np.integer)) or isinstance(n, bool) or n < 1:
        raise ModelError(f"n must be an integer >= 1, got {n!r}")
    d = generated_dir() / f"n{n}"
    man_path = d / "manifest.json"
    if not man_path.is_file():
        have = ", ".join(map(str, available_orders())) or "none"
        raise ModelError(f"no generated model for n = {n} in {d.parent} (have: {have}): run make derive N={n}")
    try:
        man = json.loads(man_path.read_text())
    except json.JSONDecodeError as exc:
        raise ModelError(f"{man_path} is corrupt ({exc}): run make derive N={n}") from None
    for rel, digest in man["files"].items():
        path = d / rel
        if not path.is_file():
            raise ModelError(f"generated file {path} is missing: run make derive N={n}")
        if hashlib.sha256(path.read_bytes()).hexdigest() != digest:
            raise ModelError(f"generated file {path} differs from its manifest (edited by hand?): run make derive N={n}")
    if man["parameters"] != _params.NAMES:
        raise ModelError(f"generated model n = {n} was built for another parameter order "
                         f"(tuvgen/data/parameters.toml changed): run make derive N={n}")
    # In a source checkout the model definition is beside us: refuse stale code.
    if (REPO / "derive").is_dir() and all((REPO / s).is_file() for s in man["model_sources"]):
        now = model_hash(REPO, man["model_sources"], man["aoa"], man.get("generator_version", GENERATOR_VERSION))
        if now != man["model_hash"]:
            raise ModelError(f"generated model n = {n} is stale (the model definition in "
                             f"{', '.join(man['model_sources'])} changed since it was derived): run make derive N={n}")
    return man


def _compiler() -> str | None:
    cc = os.environ.get("CC", "cc")
    return shutil.which(cc)


def compile_library(src: Path, opt: str) -> Path:
    """Compile one generated C file to a shared library in the cache, keyed by its content hash."""
    cc = _compiler()
    if cc is None:
        raise OSError(f"no C compiler found (looked for {os.environ.get('CC', 'cc')!r}; install gcc or set CC)")
    data = src.read_bytes()
    key = hashlib.sha256(data + f"|{cc}|{opt}|{ca.__version__}".encode()).hexdigest()[:20]
    out = cache_dir() / f"{src.stem}-{key}.so"
    if out.is_file():
        return out
    out.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(suffix=".so", dir=out.parent)
    os.close(fd)
    cmd = [cc, opt, "-fPIC", "-shared", "-o", tmp, str(src), "-lm"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        os.unlink(tmp)
        raise OSError(f"C compiler failed on {src.name}: {r.stderr.strip().splitlines()[0][:200] if r.stderr.strip() else r.returncode}")
    os.replace(tmp, out)  # atomic: a concurrent process sees either nothing or the whole library
    return out


class Model:
    """The generated functions of one order n, ready to call.

    Attributes
    ----------
    n : number of cable segments; nx = 2(n+1) states, nu = 2 inputs.
    backend : "c" (compiled, cached shared library) or "vm" (CasADi virtual machine).
    f : dict name -> casadi.Function (names without the tuv_n{n}_ prefix: ode, ode_jac, eom, ...).
    manifest : the generated manifest (model hash, versions, functions).
    """

    def __init__(self, n: int, backend: str | None = None):
        self.n = int(n)
        self.nx = 2 * (self.n + 1)
        self.manifest = check_generated(self.n)
        d = generated_dir() / f"n{self.n}"
        want = backend or os.environ.get("TUVGEN_BACKEND", "c")
        if want not in ("c", "vm"):
            raise ModelError(f"unknown backend {want!r}: use 'c' or 'vm'")
        self.f: dict[str, ca.Function] = {}
        self.backend = "vm"
        self.libraries: list[Path] = []
        if want == "c":
            try:
                srcs = list(self.manifest["c_sources"].items())
                # compile the model and its Jacobians side by side (2 cores); -O1 for large
                # Jacobians, whose -O2 compile time explodes with n
                with ThreadPoolExecutor(max_workers=2) as pool:
                    libs = list(pool.map(
                        lambda s: compile_library(d / s, "-O1" if s.endswith("_jac.c") and self.n >= 10 else "-O2"),
                        [s for s, _ in srcs]))
                for (src, names), lib in zip(srcs, libs):
                    self.libraries.append(lib)
                    for name in names:
                        self.f[name.split("_", 2)[2]] = ca.external(name, str(lib))
                self.backend = "c"
            except (OSError, RuntimeError) as exc:
                warnings.warn(f"{exc}; falling back to the CasADi virtual machine (about 5-10x slower)",
                              CompilerWarning, stacklevel=2)
                self.f = {}
        if not self.f:
            for name in self.manifest["functions"]:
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
def _load(n: int, backend: str | None) -> Model:
    return Model(n, backend)


def load_model(n: int, backend: str | None = None) -> Model:
    """The generated model of order n (cached per process)."""
    if not isinstance(n, (int, np.integer)) or isinstance(n, bool) or n < 1:
        raise ModelError(f"n must be an integer >= 1, got {n!r}")
    return _load(int(n), backend)
