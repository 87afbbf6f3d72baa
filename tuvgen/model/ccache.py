"""The compiled-code cache, trusted only by content: every C source and shared library tuvgen builds.

Every compile of the runtime goes through here (the generated model, the closed loops, the native
integrator, the sampled-data loop): a C source is written as ``{name}-{sha256 of its text}.c``, a library
as ``{stem}-{key}.so`` beside the SHA-256 of its bytes (``.so.sha256``), recorded when it was built.

Why each rule (issue 22):
  * The folder ($TUVGEN_CACHE, default ~/.cache/tuvgen) is created 0700; one that is not the user's or
    that others can write is refused (whoever can write it can plant a library that runs in our process).
  * Sources, libraries and records are written to an ``mkstemp`` file and renamed over the name: never
    through a symlink at the name, never half-written (a reader sees the old file or the whole new one).
  * A library is loaded only when its bytes match the recorded SHA-256, and through the file descriptor that was
    hashed (``/proc/self/fd/N``, kept open, by a link in a private folder), so what is loaded is what was checked. A
    library without a record (planted at the expected name), with another digest (damaged, truncated, empty) or that
    does not load is rebuilt, once, with a warning saying so; a damaged cached source is rewritten.
  * Building is under a lock per library (``flock``), so two processes build a library once.
  * Paths given to the compiler are absolute: none can be taken as an option.
"""
from __future__ import annotations

import ctypes
import hashlib
import os
import shutil
import stat
import subprocess
import tempfile
import threading
import warnings
from pathlib import Path

from tuvgen.errors import TuvgenError

try:
    import fcntl
except ImportError:  # pragma: no cover - not POSIX
    fcntl = None

_NOFOLLOW = getattr(os, "O_NOFOLLOW", 0)
_PROC_FD = Path("/proc/self/fd")


class CacheError(TuvgenError):
    """The compiled-code cache cannot be used safely (another owner, writable by others, not writable)."""


class CacheWarning(UserWarning):
    """A damaged or untrusted cache entry was rebuilt."""


_checked: dict[str, Path] = {}
_pinned: dict[str, tuple[int, str]] = {}  # real path of a verified library -> (open fd, sha256)
_lock = threading.Lock()


def _fix(d: Path) -> str:
    return f"set TUVGEN_CACHE to a folder of your own (e.g. mkdir -m 700 ~/.cache/tuvgen-own), or fix {d}"


def cache_dir() -> Path:
    """The cache folder ($TUVGEN_CACHE, default ~/.cache/tuvgen) as an absolute path, created 0700, after
    checking it is a directory of this user that no one else can write (CacheError naming it otherwise)."""
    raw = os.environ.get("TUVGEN_CACHE") or str(Path.home() / ".cache" / "tuvgen")
    d = Path(raw).expanduser().absolute()
    key = str(d)
    if key in _checked and os.path.isdir(d):  # checked once per process (again if it was removed since)
        return _checked[key]
    try:
        if not d.exists():
            os.makedirs(d, mode=0o700, exist_ok=True)
        st = os.stat(d)
    except OSError as exc:
        raise CacheError(f"cannot create the compiled-code cache {d} ({exc.strerror}): {_fix(d)}") from None
    if not stat.S_ISDIR(st.st_mode):
        raise CacheError(f"the compiled-code cache {d} is not a directory: {_fix(d)}")
    uid = os.geteuid() if hasattr(os, "geteuid") else st.st_uid
    if st.st_uid != uid:
        raise CacheError(f"the compiled-code cache {d} belongs to uid {st.st_uid}, not to you (uid {uid}): a "
                         f"library planted there would run in your process; {_fix(d)}")
    if st.st_mode & (stat.S_IWGRP | stat.S_IWOTH):
        raise CacheError(f"the compiled-code cache {d} is writable by others (mode {stat.S_IMODE(st.st_mode):o}): "
                         f"a library planted there would run in your process; chmod 700 {d}, or set TUVGEN_CACHE "
                         f"to a folder of your own")
    if not os.access(d, os.W_OK | os.X_OK):
        raise CacheError(f"the compiled-code cache {d} is not writable: chmod u+rwx {d}, or set TUVGEN_CACHE to a "
                         f"writable folder of your own")
    _checked[key] = d
    return d


def _say(msg: str) -> None:
    warnings.warn(msg, CacheWarning, stacklevel=3)


def _read_nofollow(path: Path) -> tuple[int, bytes] | None:
    """(open fd, bytes) of a regular file at path, never through a symlink; None if absent or not one."""
    try:
        fd = os.open(path, os.O_RDONLY | _NOFOLLOW | getattr(os, "O_CLOEXEC", 0))
    except OSError:
        return None
    try:
        if not stat.S_ISREG(os.fstat(fd).st_mode):
            os.close(fd)
            return None
        chunks = []
        while True:
            b = os.read(fd, 1 << 20)
            if not b:
                break
            chunks.append(b)
        return fd, b"".join(chunks)
    except OSError:
        os.close(fd)
        return None


def atomic_write(path: Path, data: bytes) -> None:
    """Write data to path through an mkstemp file in its folder and an atomic rename (never follows a
    symlink at path: the rename replaces the link itself)."""
    try:
        fd, tmp = tempfile.mkstemp(prefix=".tmp-", suffix=path.suffix, dir=path.parent)
    except OSError as exc:
        raise CacheError(f"cannot write into the compiled-code cache {path.parent} ({exc.strerror}): "
                         f"{_fix(path.parent)}") from None
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.replace(tmp, path)
    except OSError as exc:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise CacheError(f"cannot write {path} ({exc.strerror}): free space or {_fix(path.parent)}") from None


def cache_source(name: str, text: str) -> Path:
    """The cache's {name}-{content hash}.c holding text (written atomically; rewritten, with a warning, when
    the file there does not hold exactly that text)."""
    data = text.encode()
    digest = hashlib.sha256(data).hexdigest()
    src = cache_dir() / f"{name}-{digest[:16]}.c"
    got = _read_nofollow(src)
    if got is not None:
        os.close(got[0])
        if hashlib.sha256(got[1]).hexdigest() == digest:
            return src
    if got is not None or src.is_symlink() or src.exists():
        _say(f"cached source {src} does not hold the text its name is the hash of (damaged or replaced): rewriting it")
    atomic_write(src, data)
    return src


def compiler() -> str | None:
    """The C compiler ($CC, default cc) as an absolute path, or None."""
    return shutil.which(os.environ.get("CC", "cc"))


def _record(lib: Path) -> Path:
    return lib.with_name(lib.name + ".sha256")


_pin_dir: list[str] = []


def _fd_path(lib: Path, fd: int) -> str:
    """A name that dlopen resolves to the open file fd: {private dir}/{lib's name} -> /proc/self/fd/N (CasADi
    wants a name ending in .so; the folder is this process's own, mkdtemp 0700, removed at exit)."""
    if not _PROC_FD.is_dir():
        return str(lib)  # no /proc (macOS): the path, checked just before, in a folder only we can write
    if not _pin_dir:
        import atexit
        _pin_dir.append(tempfile.mkdtemp(prefix="tuvgen-lib-"))
        atexit.register(shutil.rmtree, _pin_dir[0], True)
    link = Path(_pin_dir[0]) / f"{fd}-{lib.name}"
    if not link.is_symlink():
        os.symlink(_PROC_FD / str(fd), link)
    return str(link)


def _pin(lib: Path, fd: int, digest: str) -> None:
    """Load the verified library through its fd (dlopen runs its constructors: only after the check) and keep
    the fd open for the process, so later loads by path name this very file (load_path)."""
    try:
        ctypes.CDLL(_fd_path(lib, fd))
    except OSError:
        os.close(fd)
        raise
    _pinned[str(lib)] = (fd, digest)


def _verify(lib: Path) -> tuple[int, str] | str:
    """(fd, digest) if lib matches its record, else the reason it does not (a sentence), '' if absent."""
    rec = _read_nofollow(_record(lib))
    got = _read_nofollow(lib)
    if got is None:
        if rec is not None:
            os.close(rec[0])
        return "" if not (lib.is_symlink() or lib.exists()) else "is not a regular file"
    fd, data = got
    if rec is None:
        os.close(fd)
        return "has no recorded SHA-256 (planted, or built by another tuvgen)"
    os.close(rec[0])
    want = rec[1].decode("ascii", "replace").strip()
    digest = hashlib.sha256(data).hexdigest()
    if not data or digest != want:
        os.close(fd)
        return ("is empty" if not data else f"has {len(data)} bytes that do not match its recorded SHA-256 "
                                            f"(truncated, damaged or replaced)")
    return fd, digest


def _build(cc: str, src: Path, opt: str, lib: Path, link=()) -> tuple[int, str]:
    """Compile src into lib (mkstemp + rename) and record its SHA-256; (fd of what was built, digest)."""
    try:
        fd, tmp = tempfile.mkstemp(prefix=".tmp-", suffix=".so", dir=lib.parent)
    except OSError as exc:
        raise CacheError(f"cannot write into the compiled-code cache {lib.parent} ({exc.strerror}): "
                         f"{_fix(lib.parent)}") from None
    os.close(fd)
    cmd = [cc, opt, "-fPIC", "-shared", "-o", tmp, str(src.absolute()), *link, "-lm"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        os.unlink(tmp)
        first = r.stderr.strip().splitlines()[0][:200] if r.stderr.strip() else f"exit code {r.returncode}"
        raise OSError(f"C compiler {cc} failed on {src.name}: {first}")
    got = _read_nofollow(Path(tmp))
    if got is None or not got[1]:
        os.unlink(tmp)
        raise OSError(f"C compiler {cc} wrote no library for {src.name}")
    fd, data = got
    digest = hashlib.sha256(data).hexdigest()
    atomic_write(_record(lib), (digest + "\n").encode())
    os.replace(tmp, lib)  # atomic: a concurrent process sees the old library or the whole new one
    return fd, digest


def library_path(src: Path, opt: str, cc: str | None = None, link=()) -> Path:
    """Where the library of C file src built with flags opt is cached: {stem}-{key}.so, key the hash of the
    source's bytes, the compiler's path, the flags, the link arguments and CasADi's version."""
    import casadi as ca
    cc = compiler() if cc is None else cc
    data = Path(src).read_bytes()
    extra = "".join("|" + x for x in link)  # none: the key every library has had so far
    key = hashlib.sha256(data + f"|{cc}|{opt}|{ca.__version__}{extra}".encode()).hexdigest()[:20]
    return cache_dir() / f"{Path(src).stem}-{key}.so"


QUICK_BYTES = 1_000_000  # a C source this large is built at -O0 first (below) when its optimised build is not cached
QUICK_LEVEL = "-O0"


def _quick(src: Path, opt: str) -> bool:
    """Whether src's first build is the quick one: a large source (the closed loop of n >= 10, the statics and
    model of n >= 20) asked at another level than QUICK_LEVEL, unless TUVGEN_QUICK_BUILD=0."""
    if opt == QUICK_LEVEL or os.environ.get("TUVGEN_QUICK_BUILD", "1") == "0":
        return False
    try:
        return src.stat().st_size >= QUICK_BYTES
    except OSError:
        return False


def compile_library(src: Path, opt: str, link=()) -> Path:
    """The cached shared library of one C file (keyed by its content, the compiler, the flags and CasADi's
    version), built once and verified against its recorded SHA-256 and loaded before it is returned; a
    library that fails the check or does not load is rebuilt once (CacheWarning). OSError: no compiler, or
    the compiler failed.

    A large source (QUICK_BYTES) whose library at `opt` is not built yet is first built at QUICK_LEVEL and that
    library returned, while the `opt` build runs in a background process (niced; it outlives this one and
    installs the library atomically under the build lock) for the next runs. Why (issue 24): gcc's -O1 spends
    ~80 % of its time allocating registers in the generated straight-line code, ~10x its -O0 time (the n = 20
    closed loop: minutes against seconds), while a first run needs a few hundred steps, for which the -O0 code
    (~5x slower a call) costs a fraction of a second. The arithmetic is the same IEEE operations in the same
    order at every level (no -ffast-math), so the results are the same (tests/test_quick_build.py);
    BENCHMARKS_COMPILE.md has the figures. TUVGEN_QUICK_BUILD=0 builds at `opt` in the foreground. link: compiler
    arguments after the source (absolute: a static library, an include folder)."""
    cc = compiler()
    if cc is None:
        raise OSError(f"no C compiler found (looked for {os.environ.get('CC', 'cc')!r}; install gcc or set CC)")
    src = Path(src).absolute()
    lib = library_path(src, opt, cc, tuple(link))
    with _lock:
        if str(lib) in _pinned:
            return lib
    if _quick(src, opt) and _verify_absent(lib):
        quick = _compile(cc, src, QUICK_LEVEL, library_path(src, QUICK_LEVEL, cc, tuple(link)), tuple(link))
        _build_behind(src, opt, lib, tuple(link))
        with _lock:
            _upgrades[str(quick)] = lib
        return quick
    return _compile(cc, src, opt, lib, tuple(link))


_upgrades: dict[str, Path] = {}  # a quick library of this process -> the optimised library being built behind it


def _verify_absent(lib: Path) -> bool:
    """True when lib is not built (no file at its name); a library there (good or damaged) takes the normal path."""
    ok = _verify(lib)
    if isinstance(ok, tuple):
        os.close(ok[0])
        return False
    return ok == ""


def _compile(cc: str, src: Path, opt: str, lib: Path, link=()) -> Path:
    """compile_library's build at one level: under the library's lock, verified, pinned."""
    with _lock:
        if str(lib) in _pinned:
            return lib
    with _build_lock(lib):
        with _lock:
            if str(lib) in _pinned:
                return lib
        ok = _verify(lib)
        if isinstance(ok, tuple):
            try:
                _pin(lib, *ok)
                return lib
            except OSError as exc:
                ok = f"does not load ({str(exc).splitlines()[0][:160]})"
        if ok:
            _say(f"cached library {lib} {ok}: rebuilding it")
        big = src.stat().st_size >= QUICK_BYTES
        if big:  # a large build takes seconds to minutes: say so on a terminal (the seconds it has taken)
            from tuvgen.progress import ticking
            with ticking(f"compiling {src.name[:40]} ({src.stat().st_size / 1e6:.1f} MB of C, {opt})"):
                fd, digest = _build(cc, src, opt, lib, link)
        else:
            fd, digest = _build(cc, src, opt, lib, link)
        _pin(lib, fd, digest)  # a library we just built that does not load is an OSError (no second rebuild)
    return lib


def _build_behind(src: Path, opt: str, lib: Path, link=()) -> None:
    """Start the build of lib (src at opt) in a background process, unless one holds its lock (building it now)
    or TUVGEN_BUILD_BEHIND=0 (the test suite, tests/conftest.py: no run there repays the compile)."""
    if os.environ.get("TUVGEN_BUILD_BEHIND", "1") == "0":
        return
    if fcntl is not None:
        with _build_lock(lib, block=False) as held:
            if not held.locked:
                return
    import sys
    root = str(Path(__file__).resolve().parents[2])  # the folder holding the tuvgen package
    env = dict(os.environ, TUVGEN_QUICK_BUILD="0", TUVGEN_CACHE=str(cache_dir()),
               PYTHONPATH=os.pathsep.join([root, *filter(None, [os.environ.get("PYTHONPATH")])]))
    code = "import sys; from tuvgen.model.ccache import build_behind_main as m; m(*sys.argv[1:])"
    try:
        subprocess.Popen([sys.executable, "-c", code, str(src), opt, *link], env=env, stdin=subprocess.DEVNULL,
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, close_fds=True)
    except OSError:
        pass  # no background build: the next run builds it (in the foreground or behind again)


def build_behind_main(src: str, opt: str, *link: str) -> None:
    """The background process of _build_behind: build src at opt into the cache (niced: the run in front has
    the other core), under the library's lock, unless it is there by then."""
    try:
        os.nice(10)
    except OSError:
        pass
    cc = compiler()
    lib = library_path(Path(src), opt, cc, link)
    with _build_lock(lib):
        if isinstance(ok := _verify(lib), tuple):
            os.close(ok[0])
            return
        fd, _ = _build(cc, Path(src), opt, lib, link)
        os.close(fd)


def upgraded(lib) -> Path | None:
    """The optimised library of a quick one (compile_library) once its background build is done and verified
    (pinned, ready to load), else None (not a quick library, or still building)."""
    with _lock:
        best = _upgrades.get(str(Path(lib).absolute()))
    if best is None or not best.exists():  # still building (it is renamed into place when done): no read, no hash
        return None
    ok = _verify(best)
    if not isinstance(ok, tuple):
        return None
    with _lock:
        if str(best) in _pinned:
            os.close(ok[0])
            return best
    try:
        _pin(best, *ok)
    except OSError:
        return None
    return best


class _build_lock:
    """An exclusive flock on {lib}.lock while one library is checked and built (threads and processes)."""

    def __init__(self, lib: Path, block: bool = True):
        self.path = lib.with_name(lib.name + ".lock")
        self.fd = None
        self.block = block
        self.locked = False

    def __enter__(self):
        try:
            self.fd = os.open(self.path, os.O_RDWR | os.O_CREAT | _NOFOLLOW | getattr(os, "O_CLOEXEC", 0), 0o600)
        except OSError as exc:
            raise CacheError(f"cannot lock {self.path} in the compiled-code cache ({exc.strerror}): "
                             f"{_fix(self.path.parent)}") from None
        if fcntl is not None:
            try:
                fcntl.flock(self.fd, fcntl.LOCK_EX | (0 if self.block else fcntl.LOCK_NB))
                self.locked = True
            except BlockingIOError:  # block=False and another holds it: locked stays False
                pass
        else:
            self.locked = True
        return self

    def __exit__(self, *exc):
        if fcntl is not None and self.locked:
            fcntl.flock(self.fd, fcntl.LOCK_UN)
        os.close(self.fd)


def load_path(lib) -> str:
    """The path to dlopen a library of this cache by (ctypes.CDLL, casadi.external): the descriptor it was
    verified through (/proc/self/fd/N), so a file swapped in at its name since is never what is loaded.
    A library not from compile_library (another folder) is returned as it is."""
    lib = Path(lib).absolute()
    with _lock:
        pinned = _pinned.get(str(lib))
    return str(lib) if pinned is None else _fd_path(lib, pinned[0])


def open_library(lib) -> ctypes.CDLL:
    """ctypes.CDLL of a library (through load_path)."""
    return ctypes.CDLL(load_path(lib))


def compile_functions(name: str, fns, opt: str) -> Path:
    """Generate C for the CasADi functions fns in one file, compile it once into the cache (keyed by the
    source's content) and return the shared library's path (load it through load_path / open_library)."""
    from tuvgen.model.recipes import function_source
    return compile_library(function_source(name, fns), opt)
