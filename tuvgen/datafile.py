"""Reading the user's TOML data files (conditions, hardware): one place for the file-level checks."""
from __future__ import annotations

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
