"""The user's files: reading TOML data files (conditions, hardware) and checking output folders, one place each."""
from __future__ import annotations

import os
import tomllib
from pathlib import Path

from tuvgen.errors import ParameterError


def read_sections(path, what: str, sections) -> tuple[Path, dict]:
    """(path, data) of the TOML file `path` whose top-level tables must be among `sections`; a missing file,
    a directory, malformed TOML or an unknown section is a ParameterError naming the `what` file."""
    path = Path(path)
    if path.is_dir():
        raise ParameterError(f"{what} file {path} is a directory; give a TOML file")
    if not path.is_file():
        raise ParameterError(f"{what} file {path} not found")
    try:
        data = tomllib.loads(path.read_text())
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise ParameterError(f"{what} file {path} is malformed: {str(exc).splitlines()[0]}") from None
    unknown = set(data) - set(sections)
    if unknown:
        raise ParameterError(f"{path}: unknown section(s) {sorted(unknown)}; known: {', '.join(sections)}")
    return path, data


def check_output_dir(path, option: str) -> Path:
    """An output folder: created later if its parent exists, refused now otherwise (a file in its place, a
    missing parent, no write permission), naming the option."""
    p = Path(path)
    if p.exists() and not p.is_dir():
        raise ParameterError(f"{option} {p} exists and is not a directory")
    parent = p.parent if str(p.parent) else Path(".")
    if not p.exists() and not parent.is_dir():
        raise ParameterError(f"{option} {p}: the directory {parent} does not exist; create it or choose another path")
    if not os.access(p if p.exists() else parent, os.W_OK):
        raise ParameterError(f"{option} {p}: cannot write there; choose another path")
    return p
