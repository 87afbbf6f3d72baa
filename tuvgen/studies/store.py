"""The results store: every run of a study, stored as it finishes, keyed by its content.

SQLite, one row per run: results(key PRIMARY KEY, spec JSON, result JSON, signature, created). The
key is studies.spec.run_key (parameter values, options and the code signature), so an interrupted
study resumes without recomputing and a repeated one is instant, and a changed parameter file or a
changed code base never reuses an old result.
"""
from __future__ import annotations

import json
import os
import sqlite3
import threading
import time
from pathlib import Path

from tuvgen.errors import StoreError
from tuvgen.studies.spec import code_signature, compact

STORE_FORMAT = "tuvgen-results-2"  # 2: specs hold parameter values, results the status taxonomy


class Store:
    """SQLite results store: results(key PRIMARY KEY, spec JSON, result JSON, signature, created).

    Opening a file that is not such a store (corrupt, or another program's) raises StoreError; it
    is never overwritten or silently reused."""

    def __init__(self, path):
        self.path = Path(path)
        self.lock = threading.RLock()
        if self.path.is_dir():
            raise StoreError(f"results store {self.path} is a directory; give a file path to --store, e.g. "
                             f"{self.path / 'results.sqlite'}")
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise StoreError(f"cannot write the results store {self.path} ({exc.strerror or exc}); choose a "
                             f"writable --store") from None
        existed = self.path.exists() and self.path.stat().st_size > 0
        if not os.access(self.path if existed else self.path.parent, os.W_OK):
            raise StoreError(f"cannot write the results store {self.path} (permission denied); choose a writable --store")
        try:
            # one connection shared by the study's threads, serialised by self.lock
            self.db = sqlite3.connect(str(self.path), timeout=30, check_same_thread=False)
            self.db.execute("PRAGMA journal_mode=WAL")
            if existed:
                tables = {r[0] for r in self.db.execute("SELECT name FROM sqlite_master WHERE type='table'")}
                if "meta" not in tables or "results" not in tables:
                    raise StoreError(f"{self.path} is not a tuvgen results store (tables: {sorted(tables) or 'none'}); "
                                     f"choose another --store or move the file away")
                fmt = dict(self.db.execute("SELECT k, v FROM meta").fetchall()).get("format")
                if fmt != STORE_FORMAT:
                    raise StoreError(f"{self.path} is a results store of format {fmt!r}, this tuvgen writes "
                                     f"{STORE_FORMAT!r}; choose another --store")
                self.db.execute("PRAGMA quick_check").fetchall()
            else:
                with self.db:
                    self.db.execute("CREATE TABLE meta (k TEXT PRIMARY KEY, v TEXT)")
                    self.db.execute("CREATE TABLE results (key TEXT PRIMARY KEY, spec TEXT, result TEXT, "
                                    "signature TEXT, created REAL)")
                    self.db.execute("INSERT INTO meta VALUES ('format', ?)", (STORE_FORMAT,))
        except sqlite3.OperationalError as exc:
            if "readonly" in str(exc) or "unable to open" in str(exc) or "disk I/O" in str(exc):
                raise StoreError(f"cannot write the results store {self.path} ({exc}); choose a writable --store") from None
            raise StoreError(f"{self.path} is not a usable results store ({exc}); choose another --store") from None
        except sqlite3.DatabaseError as exc:
            raise StoreError(f"{self.path} is not a tuvgen results store (corrupt or another kind of file: {exc}); "
                             f"choose another --store or move the file away") from None

    def get_many(self, keys) -> dict:
        with self.lock:
            return self._get_many(keys)

    def _get_many(self, keys) -> dict:
        out = {}
        keys = list(keys)
        for i in range(0, len(keys), 500):
            part = keys[i:i + 500]
            q = f"SELECT key, result FROM results WHERE key IN ({','.join('?' * len(part))})"
            for k, r in self.db.execute(q, part):
                out[k] = json.loads(r)
        return out

    def put_many(self, items) -> None:
        """items: [(key, spec, result)]; one transaction (all or nothing)."""
        with self.lock, self.db:
            self.db.executemany("INSERT OR REPLACE INTO results VALUES (?, ?, ?, ?, ?)",
                                [(k, json.dumps(compact(s), sort_keys=True), json.dumps(r), code_signature(), time.time())
                                 for k, s, r in items])

    def count(self) -> int:
        with self.lock:
            return self.db.execute("SELECT COUNT(*) FROM results").fetchone()[0]

    def close(self):
        self.db.close()


def default_store() -> Path:
    return Path(os.environ.get("TUVGEN_STORE", Path.home() / ".cache" / "tuvgen" / "results.sqlite"))


