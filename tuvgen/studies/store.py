"""The results store: every run of a study, stored as it finishes, keyed by its content, trusted by content.

SQLite, one row per run: results(key PRIMARY KEY, spec JSON, result JSON, signature, created, checksum).
The key is studies.spec.run_key (parameter values, options and the code signature), so an interrupted
study resumes without recomputing and a repeated one is instant, and a changed parameter file or a
changed code base never reuses an old result.

Trusted by content (issue 22):
  * every row carries the SHA-256 of its key, spec and result; a row that does not match (one changed digit
    passes SQLite's integrity check) is not returned, so it is recomputed, and that is said once per read;
  * claims(key, owner, host, pid, t): a process claims the runs it computes, so two processes running the
    same study on one store compute each run once (the other waits for it); a claim whose process is gone
    (same host, pid not alive) or whose owner has not stored anything for STALE_CLAIM seconds is taken over;
  * a write that fails (a full disk, a file size limit, a lost file) is a StoreError naming the store; a
    write is one transaction, so nothing stored before it is lost;
  * a file whose tables have other columns than these is refused, never written into.
"""
from __future__ import annotations

import hashlib
import json
import os
import sqlite3
import threading
import time
import warnings
from pathlib import Path

from tuvgen.errors import StoreError
from tuvgen.studies.spec import code_signature, stored_texts

STORE_FORMAT = "tuvgen-results-3"  # 2: specs hold parameter values, results the status taxonomy; 3: checksums, claims
OLD_FORMATS = ("tuvgen-results-2",)  # opened and upgraded in place (their rows are checksummed as they are)
RESULT_COLUMNS = ["key", "spec", "result", "signature", "created", "checksum"]
CLAIM_COLUMNS = ["key", "owner", "host", "pid", "t"]
META_COLUMNS = ["k", "v"]
STALE_CLAIM = 600.0  # [s] a claim of another host is taken over when its owner has stored nothing for this long
POLL = 0.25  # [s] how often a process waiting for another's runs looks again


class StoreWarning(UserWarning):
    """Stored results that failed their checksum and are recomputed."""


def checksum(key: str, spec: str, result: str) -> str:
    return hashlib.sha256(f"{key}\n{spec}\n{result}".encode()).hexdigest()


def _dumps(obj) -> str:
    """json.dumps(obj), by the C encoder json.dumps makes per call, made once (~15 % of a result's text: its
    ~35 floats' reprs are the rest); without a circular-reference check (a result is a tree of dicts and lists)."""
    global _ENCODE
    if _ENCODE is None:
        enc, d = json.encoder, json.JSONEncoder()
        c = None if enc.c_make_encoder is None else enc.c_make_encoder(
            None, d.default, enc.encode_basestring_ascii, None, d.key_separator, d.item_separator, False, False, True)
        _ENCODE = json.dumps if c is None else (lambda o: "".join(c(o, 0)))
    return _ENCODE(obj)


_ENCODE = None


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except (PermissionError, OSError):
        return True
    return True


class Store:
    """SQLite results store (see the module's docstring).

    Opening a file that is not such a store (corrupt, another program's, or a table with other columns)
    raises StoreError; it is never overwritten or silently reused."""

    def __init__(self, path):
        self.path = Path(path)
        self.lock = threading.RLock()
        import socket  # here, not at import: every tool imports this module for its --store default (~9 ms)
        import uuid
        self.owner = uuid.uuid4().hex
        self.host = socket.gethostname()
        self.pid = os.getpid()
        self._warned = False
        if self.path.is_dir():
            raise StoreError(f"results store {self.path} is a directory; give a file path for the results store, e.g. "
                             f"{self.path / 'results.sqlite'}")
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise StoreError(f"cannot write the results store {self.path} ({exc.strerror or exc}); choose a "
                             f"writable results store") from None
        existed = self.path.exists() and self.path.stat().st_size > 0
        if not os.access(self.path if existed else self.path.parent, os.W_OK):
            raise StoreError(f"cannot write the results store {self.path} (permission denied); choose a writable results store")
        try:
            self._open(existed)
        except sqlite3.OperationalError as exc:
            raise self._write_error(exc) if _is_write_error(exc) else StoreError(
                f"{self.path} is not a usable results store ({exc}); choose another results store") from None
        except sqlite3.DatabaseError as exc:
            raise StoreError(f"{self.path} is not a tuvgen results store (corrupt or another kind of file: {exc}); "
                             f"choose another results store or move the file away") from None

    def _open(self, existed: bool) -> None:
        """Connect and make or check the tables. Two connections opening one new store at once can get "database
        is locked" at once, without SQLite's busy wait (switching a fresh file to WAL while the other one creates
        its tables: measured, about 1 open in 60 of two threads): retried for up to ~8 s, then refused."""
        for attempt in range(40):
            try:
                return self._open_once(existed or (self.path.exists() and self.path.stat().st_size > 0))
            except sqlite3.OperationalError as exc:
                if "locked" not in str(exc) or attempt == 39:
                    raise
                self.db.close()
                time.sleep(0.01 * (attempt + 1))

    def _open_once(self, existed: bool) -> None:
        # one connection shared by the study's threads, serialised by self.lock
        self.db = sqlite3.connect(str(self.path), timeout=30, check_same_thread=False, isolation_level=None)
        self.db.execute("PRAGMA journal_mode=WAL")
        # WAL's commits without an fsync each (it syncs at checkpoints): a killed process loses nothing
        # committed and the file stays consistent; a power cut may lose the last batches, which a resumed
        # study recomputes (~1.5 ms a transaction saved, two a level of an id_max search)
        self.db.execute("PRAGMA synchronous=NORMAL")
        # an existing file without any table is an empty database (another process creating the store has
        # opened it but not yet made its tables): made a store here too, never refused as a foreign file
        if existed and self._tables():
            self._check_existing()
        else:
            self._create()

    # ---- opening
    def _tables(self) -> set:
        return {r[0] for r in self.db.execute("SELECT name FROM sqlite_master WHERE type='table'")}

    def _create(self):
        with self._tx():
            self.db.execute("CREATE TABLE IF NOT EXISTS meta (k TEXT PRIMARY KEY, v TEXT)")
            self.db.execute("CREATE TABLE IF NOT EXISTS results (key TEXT PRIMARY KEY, spec TEXT, "
                            "result TEXT, signature TEXT, created REAL, checksum TEXT)")
            self._create_claims()
            self.db.execute("INSERT OR IGNORE INTO meta VALUES ('format', ?)", (STORE_FORMAT,))

    def _columns(self, table: str) -> list[str]:
        return [r[1] for r in self.db.execute(f"PRAGMA table_info({table})")]

    def _create_claims(self):
        self.db.execute("CREATE TABLE IF NOT EXISTS claims (key TEXT PRIMARY KEY, owner TEXT, host TEXT, "
                        "pid INTEGER, t REAL)")

    def _check_existing(self):
        tables = {r[0] for r in self.db.execute("SELECT name FROM sqlite_master WHERE type='table'")}
        if "meta" not in tables or "results" not in tables:
            raise StoreError(f"{self.path} is not a tuvgen results store (tables: {sorted(tables) or 'none'}); "
                             f"choose another results store or move the file away")
        if self._columns("meta") != META_COLUMNS:
            raise StoreError(f"{self.path}: its table meta has columns {self._columns('meta')}, a tuvgen results "
                             f"store's has {META_COLUMNS}; choose another results store or move the file away")
        fmt = dict(self.db.execute("SELECT k, v FROM meta").fetchall()).get("format")
        if fmt not in (STORE_FORMAT, *OLD_FORMATS):
            raise StoreError(f"{self.path} is a results store of format {fmt!r}, this tuvgen writes "
                             f"{STORE_FORMAT!r}; choose another results store")
        cols = self._columns("results")
        want = RESULT_COLUMNS if fmt == STORE_FORMAT else RESULT_COLUMNS[:-1]
        if cols != want:
            raise StoreError(f"{self.path}: its table results has columns {cols}, a tuvgen results store "
                             f"({fmt}) has {want}; choose another results store or move the file away")
        if "claims" in tables and self._columns("claims") != CLAIM_COLUMNS:
            raise StoreError(f"{self.path}: its table claims has columns {self._columns('claims')}, a tuvgen "
                             f"results store's has {CLAIM_COLUMNS}; choose another results store or move the file away")
        self.db.execute("PRAGMA quick_check").fetchall()
        if fmt != STORE_FORMAT:  # upgrade: checksum the rows as they are, in one transaction
            with self._tx():
                self.db.execute("ALTER TABLE results ADD COLUMN checksum TEXT")
                rows = self.db.execute("SELECT key, spec, result FROM results").fetchall()
                self.db.executemany("UPDATE results SET checksum = ? WHERE key = ?",
                                    [(checksum(k, s, r), k) for k, s, r in rows])
                self._create_claims()
                self.db.execute("UPDATE meta SET v = ? WHERE k = 'format'", (STORE_FORMAT,))
        elif "claims" not in tables:
            with self._tx():
                self._create_claims()

    # ---- transactions and errors
    def _tx(self):
        return _Transaction(self)

    def _write_error(self, exc) -> StoreError:
        return StoreError(f"cannot write the results store {self.path} ({exc}): free disk space or choose a "
                          f"writable results store; every result stored before is kept")

    # ---- reading
    def get_many(self, keys) -> dict:
        """{key: result} of the keys stored with a matching checksum (a damaged row is left out, so it is
        recomputed, with a StoreWarning once per store)."""
        with self.lock:
            try:
                return self._get_many(keys)
            except sqlite3.DatabaseError as exc:
                raise StoreError(f"cannot read the results store {self.path} ({exc}); move it away or choose "
                                 f"another results store") from None

    def _get_many(self, keys) -> dict:
        out, bad = {}, []
        keys = list(keys)
        for i in range(0, len(keys), 500):
            part = keys[i:i + 500]
            q = f"SELECT key, spec, result, checksum FROM results WHERE key IN ({','.join('?' * len(part))})"
            for k, s, r, c in self.db.execute(q, part):
                try:
                    if not isinstance(s, str) or not isinstance(r, str) or checksum(k, s, r) != c:
                        raise ValueError
                    out[k] = json.loads(r)
                except ValueError:
                    bad.append(k)
        if bad and not self._warned:
            self._warned = True
            warnings.warn(f"results store {self.path}: {len(bad)} stored result(s) do not match their checksum "
                          f"(damaged): recomputing them", StoreWarning, stacklevel=3)
        return out

    # ---- writing
    def put_many(self, items) -> None:
        """items: [(key, spec, result)]; one transaction (all or nothing), which also ends this store's claims
        of those keys and refreshes its other claims (they are alive)."""
        items = list(items)
        rows, sig, now = [], code_signature(), time.time()
        # a level's specs made text once with each run's w0 spliced in: json.dumps(compact(s), sort_keys=True) each
        for (k, _, r), sj in zip(items, stored_texts([s for _, s, _ in items])):
            rj = _dumps(r)
            rows.append((k, sj, rj, sig, now, checksum(k, sj, rj)))
        with self.lock:
            try:
                with self._tx():
                    self.db.executemany("INSERT OR REPLACE INTO results VALUES (?, ?, ?, ?, ?, ?)", rows)
                    self.db.executemany("DELETE FROM claims WHERE key = ? AND owner = ?",
                                        [(r[0], self.owner) for r in rows])
                    self.db.execute("UPDATE claims SET t = ? WHERE owner = ?", (time.time(), self.owner))
            except sqlite3.DatabaseError as exc:
                raise self._write_error(exc) from None

    # ---- claims: each run computed once by the processes sharing a store
    def claim(self, keys) -> tuple[list, list]:
        """Claim the runs of keys not claimed by a live owner and not stored yet: (claimed now by us, claimed by
        another live owner or another thread of ours or stored already, to be waited for / read). A run another
        process stored after this one listed its work has no claim left (storing ends it): without the look at
        the results it would be claimed and computed twice."""
        keys = list(dict.fromkeys(keys))
        now = time.time()
        mine, theirs = [], []
        with self.lock:
            try:
                with self._tx():
                    held, stored = {}, set()
                    for i in range(0, len(keys), 500):
                        part = keys[i:i + 500]
                        q = f"SELECT key, owner, host, pid, t FROM claims WHERE key IN ({','.join('?' * len(part))})"
                        held.update({r[0]: r[1:] for r in self.db.execute(q, part)})
                        q = f"SELECT key, spec, result, checksum FROM results WHERE key IN ({','.join('?' * len(part))})"
                        stored.update(k for k, sp, r, c in self.db.execute(q, part)  # a damaged row is recomputed
                                      if isinstance(sp, str) and isinstance(r, str) and checksum(k, sp, r) == c)
                    for k in keys:
                        if k in stored:  # computed meanwhile by another process: read, not computed again
                            theirs.append(k)
                            continue
                        h = held.get(k)  # held by us: another thread of this process computes it
                        (mine if h is None or (h[0] != self.owner and self._stale(h, now)) else theirs).append(k)
                    self.db.executemany("INSERT OR REPLACE INTO claims VALUES (?, ?, ?, ?, ?)",
                                        [(k, self.owner, self.host, self.pid, now) for k in mine])
            except sqlite3.DatabaseError as exc:
                raise self._write_error(exc) from None
        return mine, theirs

    def _stale(self, held, now) -> bool:
        owner, host, pid, t = held
        if host == self.host:
            return not _pid_alive(int(pid))
        return now - float(t) > STALE_CLAIM

    def release(self, keys) -> None:
        """End this store's claims of keys (a study interrupted or failed: another process may take them)."""
        keys = list(keys)
        if not keys:
            return
        with self.lock:
            try:
                with self._tx():
                    self.db.executemany("DELETE FROM claims WHERE key = ? AND owner = ?",
                                        [(k, self.owner) for k in keys])
            except sqlite3.DatabaseError:
                pass  # a claim left behind is taken over once this process is gone

    def count(self) -> int:
        with self.lock:
            return self.db.execute("SELECT COUNT(*) FROM results").fetchone()[0]

    def close(self):
        self.db.close()


class _Transaction:
    """BEGIN IMMEDIATE ... COMMIT (ROLLBACK on an exception): the write lock is taken at the start, so two
    processes claiming the same runs are serialised."""

    def __init__(self, store: Store):
        self.db = store.db

    def __enter__(self):
        self.db.execute("BEGIN IMMEDIATE")
        return self.db

    def __exit__(self, exc_type, exc, tb):
        if exc_type is None:
            try:
                self.db.execute("COMMIT")
                return False
            except sqlite3.DatabaseError:
                self._rollback()
                raise
        self._rollback()
        return False

    def _rollback(self):
        try:
            self.db.execute("ROLLBACK")
        except sqlite3.DatabaseError:
            pass


def _is_write_error(exc) -> bool:
    text = str(exc)
    return any(s in text for s in ("readonly", "unable to open", "disk I/O", "full", "locked"))


def default_store() -> Path:
    return Path(os.environ.get("TUVGEN_STORE", Path.home() / ".cache" / "tuvgen" / "results.sqlite"))
