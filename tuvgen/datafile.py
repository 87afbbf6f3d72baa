"""The user's files, one reader per kind (TOML, JSON, CSV; the results store is tuvgen.studies.store) and the
check of output folders: every OS, decode, overflow and shape error is a one-line ParameterError naming the
file, the entry and the fix, and sizes are bounded before anything is allocated."""
from __future__ import annotations

import math
import os
import tomllib
from pathlib import Path

from tuvgen.errors import ParameterError


MAX_FILE_BYTES = 256 * 2 ** 20  # [bytes] an input file larger than this is refused before it is read
MAX_CSV_LINES = 2_000_000       # lines of a CSV input (a heave record of 55 h at 10 Hz); --w0-file has its own
ENTRY_FIELDS = ("value", "unit")


def _label(what: str) -> str:
    return what if what.startswith("--") else f"{what} file"


def read_bytes(path, what: str, fix: str = "") -> tuple[Path, bytes]:
    """(path, bytes) of the `what` file: a missing file, a directory, one too large (MAX_FILE_BYTES) or one that
    cannot be read (permissions, an I/O error) is a ParameterError naming it (and `fix`, how to make one)."""
    path = Path(path)
    tail = f" ({fix})" if fix else ""
    try:
        if path.is_dir():
            raise ParameterError(f"{_label(what)} {path} is a directory; give a file{tail}")
        if not path.exists():
            raise ParameterError(f"{_label(what)} {path} not found: no such file{tail}")
        size = path.stat().st_size
        if size > MAX_FILE_BYTES:
            raise ParameterError(f"{_label(what)} {path} has {size / 2 ** 20:.0f} MiB, more than the "
                                 f"{MAX_FILE_BYTES // 2 ** 20} MiB an input file may have")
        with open(path, "rb") as fh:
            data = fh.read(MAX_FILE_BYTES + 1)
    except OSError as exc:
        raise ParameterError(f"{_label(what)} {path}: cannot read it ({exc.strerror or exc}); check that it is a "
                             f"readable file") from None
    if len(data) > MAX_FILE_BYTES:
        raise ParameterError(f"{_label(what)} {path} has more than the {MAX_FILE_BYTES // 2 ** 20} MiB an input file "
                             f"may have")
    return path, data


def read_text(path, what: str, fix: str = "") -> tuple[Path, str]:
    """(path, text) of a UTF-8 text file (read_bytes; binary content is a ParameterError naming the byte)."""
    path, data = read_bytes(path, what, fix)
    try:
        return path, data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ParameterError(f"{_label(what)} {path} is not UTF-8 text (byte {exc.start}: {data[exc.start:exc.start + 1]!r}); "
                             f"give a text file{(' (' + fix + ')') if fix else ''}") from None


def read_toml(path, what: str, fix: str = "") -> tuple[Path, dict]:
    """(path, data) of a TOML file (read_text; malformed TOML is a ParameterError with the parser's line)."""
    path, text = read_text(path, what, fix)
    try:
        return path, tomllib.loads(text)
    except (tomllib.TOMLDecodeError, RecursionError, ValueError) as exc:
        raise ParameterError(f"{_label(what)} {path} is malformed: {str(exc).splitlines()[0][:200]}") from None


def read_json(path, what: str, fix: str = ""):
    """(path, data) of a JSON file (read_text; malformed or too deeply nested JSON is a ParameterError)."""
    import json
    path, text = read_text(path, what, fix)
    try:
        return path, json.loads(text)
    except (json.JSONDecodeError, RecursionError, ValueError) as exc:
        raise ParameterError(f"{_label(what)} {path} is malformed JSON: {str(exc).splitlines()[0][:200]}") from None


def read_csv_rows(path, what: str, max_lines: int = MAX_CSV_LINES, fix: str = "") -> tuple[Path, list]:
    """(path, [(line number, [cells])]) of a comma-separated text file, blank lines and '#' comments skipped;
    more than max_lines lines is a ParameterError with the bound (checked before any row is converted)."""
    path, text = read_text(path, what, fix)
    lines = text.splitlines()
    if len(lines) > max_lines:
        raise ParameterError(f"{_label(what)} {path} has {len(lines)} lines, more than the {max_lines} it may have")
    rows = []
    for k, line in enumerate(lines, 1):
        line = line.split("#", 1)[0].strip()
        if line:
            rows.append((k, [c.strip() for c in line.split(",")]))
    return path, rows


def finite(v) -> float | None:
    """float(v) for a finite int or float (not a bool), else None (an integer too large for a float too)."""
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        return None
    try:
        f = float(v)
    except OverflowError:
        return None
    return f if math.isfinite(f) else None


def entry_value(path, where: str, entry, unit: str, *, table: bool = False):
    """The value of a `{ value = ..., unit = "..." }` entry at `where` ("[sea] Hs"): a dict with exactly those
    fields, the unit as expected, the value a finite number (a non-empty list of them if table); a float or a
    list of floats. Anything else is a ParameterError naming the file, the entry and the form it must have."""
    form = f'{{ value = <{"list of numbers" if table else "number"}>, unit = "{unit}" }}'
    if not isinstance(entry, dict) or "value" not in entry or "unit" not in entry:
        raise ParameterError(f"{path}: {where} must be {form}, got {entry!r}"[:300])
    extra = [k for k in entry if k not in ENTRY_FIELDS]
    if extra:
        raise ParameterError(f"{path}: {where} has unknown field(s) {', '.join(map(repr, extra))}; an entry is {form}")
    if not isinstance(entry["unit"], str) or entry["unit"].replace(" ", "") != unit.replace(" ", ""):
        raise ParameterError(f"{path}: {where} has unit {entry['unit']!r}, expected {unit!r}")
    v = entry["value"]
    if table:
        vals = [finite(x) for x in v] if isinstance(v, list) else []
        if not vals or any(x is None for x in vals):
            raise ParameterError(f"{path}: {where} must be a list of finite numbers [{unit}], got {v!r}"[:300])
        return vals
    f = finite(v)
    if f is None:
        raise ParameterError(f"{path}: {where} must be a finite number [{unit}], got {v!r}"[:300])
    return f


def read_sections(path, what: str, sections) -> tuple[Path, dict]:
    """(path, data) of the TOML file `path` whose top-level entries must be tables among `sections`; a missing
    or unreadable file, malformed TOML, an unknown section or one that is not a table is a ParameterError
    naming the `what` file."""
    path, data = read_toml(path, what)
    unknown = set(data) - set(sections)
    if unknown:
        raise ParameterError(f"{path}: unknown section(s) {sorted(unknown)}; known: {', '.join(sections)}")
    for sec, table in data.items():
        if not isinstance(table, dict):
            raise ParameterError(f"{path}: {sec} must be a table [{sec}] of entries, got {type(table).__name__} "
                                 f"{table!r}"[:300])
    return path, data


def check_output_dir(path, option: str) -> Path:
    """An output folder: created later if its parent exists, refused now otherwise (a file in its place, a
    missing parent, no write permission), naming the field `option` (a tool's own option text, e.g. "--out",
    is named as it is)."""
    p = Path(path)
    field = None if option.startswith("-") else option
    if p.exists() and not p.is_dir():
        raise ParameterError(f"{option} {p} exists and is not a directory", field=field)
    parent = p.parent if str(p.parent) else Path(".")
    if not p.exists() and not parent.is_dir():
        raise ParameterError(f"{option} {p}: the directory {parent} does not exist; create it or choose another path",
                             field=field)
    if not os.access(p if p.exists() else parent, os.W_OK):
        raise ParameterError(f"{option} {p}: cannot write there; choose another path", field=field)
    return p


def write_text_atomic(path, text: str) -> Path:
    """Write text to path through a temporary file in its folder and an atomic rename (a reader never sees a
    half-written file; an interrupted write leaves the old one). OS errors are ParameterErrors naming path."""
    import tempfile
    path = Path(path)
    parent = path.parent if str(path.parent) else Path(".")
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=parent)
        try:
            with os.fdopen(fd, "w", encoding="utf-8") as fh:
                fh.write(text)
            os.replace(tmp, path)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise
    except OSError as exc:
        raise ParameterError(f"cannot write {path}: {exc.strerror}; choose another path") from None
    return path


def file_sha256(path) -> str:
    """sha256 of a file's bytes (hex), or a ParameterError naming it."""
    import hashlib
    try:
        return hashlib.sha256(Path(path).read_bytes()).hexdigest()
    except OSError as exc:
        raise ParameterError(f"cannot read {path}: {exc.strerror}") from None
