"""A compiled library found by what its functions are built from, before they are built (issue 24).

compile_functions (tuvgen.model.ccache) keys a library by its C source, so every use builds the CasADi
expressions and generates their C first, even when the library is in the cache: the RK4 engine's chunk of 1000
samples (tuvgen.hardware.measure's references) spends ~1 s in mapaccum, the adaptive engine's loop functions at
n = 20 ~1 s each in the common-subexpression pass. compile_recipe records, beside the source, which source a
recipe gave: a file {name}-{recipe key}.recipe holding the source's file name. The key is the sha256 of the
recipe's parts (the text of what the functions are made from: the loop's serialised CasADi function, the
numbers the builder takes, the package's sources and data (package_text), CasADi's version), so
it is content-based like the source's; a recipe seen before gives the same source, verified against the hash
in its name, and the same library (compile_library: keyed, built and checked by the source's content as
always). Anything else (no record, a source gone or changed, a record naming something else) builds the
functions and records again: a record can cost a rebuild, never another library.
"""
from __future__ import annotations

import hashlib
import re
from pathlib import Path

_SOURCES: dict[str, bytes] = {}


def package_text() -> bytes:
    """Every source and data file of the tuvgen package (.py, .toml, .json, .c, .h: paths and bytes, read once per
    process): the recipe part of a builder whose expressions come from many modules (a change anywhere is a
    miss, never a stale record)."""
    root = Path(__file__).resolve().parents[1]
    key = f"package:{root}"
    if key not in _SOURCES:
        files = sorted(p for p in root.rglob("*") if p.suffix in (".py", ".toml", ".json", ".c", ".h")
                       and p.is_file() and "__pycache__" not in p.parts)
        _SOURCES[key] = b"\0".join(p.relative_to(root).as_posix().encode() + b"\0" + p.read_bytes() for p in files)
    return _SOURCES[key]


def _own_text() -> bytes:
    if __file__ not in _SOURCES:
        _SOURCES[__file__] = Path(__file__).read_bytes()
    return _SOURCES[__file__]


def recipe_key(name: str, parts) -> str:
    """sha256 (hex) of name, parts (str or bytes each), this module's source and CasADi's version."""
    import casadi as ca
    h = hashlib.sha256(f"{name}|casadi {ca.__version__}|".encode())
    for p in (*parts, _own_text()):
        b = p.encode() if isinstance(p, str) else bytes(p)
        h.update(len(b).to_bytes(8, "little") + b)
    return h.hexdigest()


def _recorded_source(name: str, record: Path) -> Path | None:
    """The cached source a record names, when it is {name}-{16 hex}.c in the cache and holds the text its name
    is the hash of; else None."""
    from tuvgen.model.ccache import _read_nofollow
    got = _read_nofollow(record)
    if got is None:
        return None
    import os
    os.close(got[0])
    text = got[1].decode(errors="replace").strip()
    m = re.fullmatch(re.escape(name) + r"-([0-9a-f]{16})\.c", text)
    if m is None:
        return None
    src = record.parent / text
    got = _read_nofollow(src)
    if got is None:
        return None
    os.close(got[0])
    return src if hashlib.sha256(got[1]).hexdigest()[:16] == m.group(1) else None


def function_source(name: str, fns) -> Path:
    """The cache's C source ({name}-{hash}.c, ccache.cache_source) of the CasADi functions fns in one file: what
    ccache.compile_functions compiles."""
    import casadi as ca

    from tuvgen.model.ccache import cache_source
    cg = ca.CodeGenerator(f"{name}.c", {"with_header": False})
    for f in fns:
        cg.add(f)
    return cache_source(name, cg.dump())


def compile_recipe(name: str, parts, make, opt: str, build=None):
    """(library path, functions or None): the library compile_functions(name, make(), opt) gives, without
    calling make when this recipe (parts: what make builds from, recipe_key) was compiled before (then None).
    build: source path -> library (default compile_library(src, opt); e.g. the loop's, with its flags).
    OSError / RuntimeError as compile_functions (no compiler, a failed build)."""
    from tuvgen.model.ccache import atomic_write, cache_dir, compile_library
    build = build or (lambda src: compile_library(src, opt))
    record = cache_dir() / f"{name}-{recipe_key(name, parts)[:20]}.recipe"
    src = _recorded_source(name, record)
    if src is not None:
        return build(src), None
    fns = make()
    src = function_source(name, fns)
    lib = build(src)
    atomic_write(record, src.name.encode())  # after a good build: a record always names a source that compiled
    return lib, fns


__all__ = ["compile_recipe", "function_source", "package_text", "recipe_key"]
