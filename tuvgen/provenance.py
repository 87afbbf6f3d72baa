"""Where a result came from: tuvgen's version, the git commit of a checkout, the numerical packages' versions,
the parameter and design digests and the date, in every output (JSON ``provenance``, a CSV's comment header,
a line of report.md, a saved design or configuration)."""
from __future__ import annotations

import datetime as _dt
import subprocess
from functools import lru_cache
from pathlib import Path


@lru_cache(maxsize=1)
def git_commit() -> str | None:
    """The commit of the checkout tuvgen runs from (with '+dirty' when its tracked files differ), or None for an
    installed package."""
    root = Path(__file__).resolve().parents[1]
    if not (root / ".git").exists() or not (root / "derive").is_dir():
        return None
    try:
        head = subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"], capture_output=True, text=True,
                              timeout=5, check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", str(root), "status", "--porcelain", "--untracked-files=no", "--",
                                "tuvgen", "derive", "generated"], capture_output=True, text=True, timeout=5).stdout
    except (OSError, subprocess.SubprocessError):
        return None
    return head + ("+dirty" if dirty.strip() else "")


@lru_cache(maxsize=1)
def versions() -> dict:
    """Versions of tuvgen and the packages its numbers depend on (_version: without importing a package that a
    run did not need, and without importlib.metadata's scan of every installed distribution, ~0.06 s)."""
    from tuvgen import __version__
    out = {"tuvgen": __version__}
    for name in ("casadi", "numpy", "scipy", "control"):
        out[name] = _version(name)
    return out


def _version(name: str) -> str | None:
    """The installed version of the distribution `name` (None when it is not installed): an imported module's
    __version__, else the name-version.dist-info folder beside the package, else importlib.metadata."""
    import sys
    mod = sys.modules.get(name)
    if isinstance(getattr(mod, "__version__", None), str):
        return mod.__version__
    from importlib.util import find_spec
    try:
        spec = find_spec(name)
    except (ImportError, ValueError):
        spec = None
    if spec is None:
        return None
    if spec.origin:
        found = sorted(Path(spec.origin).parent.parent.glob(f"{name}-*.dist-info"))
        if len(found) == 1:
            return found[0].name[len(name) + 1:-len(".dist-info")]
    from importlib.metadata import PackageNotFoundError, version
    try:
        return version(name)
    except PackageNotFoundError:
        return None


def provenance(**digests) -> dict:
    """{tuvgen, commit, packages, date, and the given digests (params_digest, design_digest, ...)}; None values
    are left out. The date is UTC, to the second."""
    v = dict(versions())
    out = {"tuvgen": v.pop("tuvgen"), "commit": git_commit(), "packages": v,
           "date": _dt.datetime.now(_dt.timezone.utc).replace(microsecond=0).isoformat()}
    out.update({k: val for k, val in digests.items() if val is not None})
    return out


def text(prov: dict) -> str:
    """One line for people: 'tuvgen 0.2.0 (commit abc1234), casadi 3.8.2, numpy ..., 2026-12-19T20:00:00+00:00'."""
    commit = f" (commit {prov['commit'][:12]})" if prov.get("commit") else ""
    pk = ", ".join(f"{k} {v}" for k, v in (prov.get("packages") or {}).items() if v)
    dg = "".join(f", {k.replace('_', ' ')} {prov[k]}" for k in ("params_digest", "design_digest") if prov.get(k))
    return f"tuvgen {prov.get('tuvgen')}{commit}, {pk}{dg}, {prov.get('date')}"
