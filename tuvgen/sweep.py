"""Sweep engine: a study is a list of run specifications, executed in batches, stored as they finish.

A run spec is a plain JSON-able dict (see `run_spec`); its key is a hash of the spec and of the code
signature (generated model hashes and the closed-loop sources), so a result is reused only by the
same question asked of the same code. Results go to an SQLite store (`Store`) in the worker's
order of completion, one transaction per batch: an interrupted study loses at most the batches in
flight and resumes without recomputing anything stored.

Executors:
  default (scheduler=None)  in-process: batches of runs on a thread pool over both cores
                            (tuvgen.simulate.simulate_batch; the compiled call releases the GIL)
  scheduler="local"         a dask.distributed LocalCluster (2 worker processes, 1 thread each)
  scheduler="tcp://H:P"     an existing Dask scheduler; batches are tasks, results come back to this
                            process, which alone writes the store (a lost worker's task is re-run
                            by Dask; nothing it had finished is lost because nothing is stored there)
"""
from __future__ import annotations

import hashlib
import json
import os
import sqlite3
import sys
import threading
import time
from pathlib import Path

import numpy as np
from concurrent.futures import ThreadPoolExecutor
from concurrent.futures import as_completed as as_completed_threads

from tuvgen.params import ParameterError

STORE_FORMAT = "tuvgen-results-1"
BATCH = 16  # one id_max level: the 16 sign patterns


class StoreError(ValueError):
    """A results store that is corrupt, foreign or unusable; the message names the file and the fix."""


class SchedulerError(ValueError):
    """The Dask scheduler cannot be reached or started."""


# ------------------------------------------------------------------------------------------ specs
def run_spec(case="C2", n=1, controller="lq-state", w0_deg=(0, 0, 0, 0), *, T=None, hydro_scale=1.0,
             payload_scale=1.0, v0=None, profile=None, switches=(), references=(), u_limit_deg=30.0,
             eps=0.01, design_depth=None, params_file=None, finish="predict") -> dict:
    """One closed-loop run, declaratively. Units at the edge: w0 in (deg, deg, deg/s, deg/s), depths
    in m, times in s. switches: [(t, depth, reset)], gain switching to the design at `depth`;
    references: [(t, depth, ramp_s)], LQI reference changes; profile: None, "a", "b" or
    (v0a, v0b, t1, t2); design_depth: the depth of the first controller (default: the CEP);
    finish: "predict" (default for studies: once near the end equilibrium after the last event, the
    state at T comes from the loop's linearisation, 2-6x faster, equal to the full integration within
    1e-9 in tests/test_simulate.py) or "simulate" (integrate to T)."""
    return {"case": case, "params_file": params_file, "n": int(n), "controller": controller,
            "w0_deg": [float(v) for v in w0_deg], "T": None if T is None else float(T),
            "hydro_scale": float(hydro_scale), "payload_scale": float(payload_scale),
            "v0": None if v0 is None else float(v0), "profile": profile,
            "switches": [[float(t), float(d), bool(r)] for t, d, r in switches],
            "references": [[float(t), float(d), float(rp)] for t, d, rp in references],
            "u_limit_deg": float(u_limit_deg), "eps": float(eps),
            "design_depth": None if design_depth is None else float(design_depth), "finish": finish}


_SIGNATURE = None


def code_signature() -> str:
    """Hash of what decides a result: the generated models' hashes and the loop/simulation sources."""
    global _SIGNATURE
    if _SIGNATURE is None:
        root = Path(__file__).resolve().parent
        h = hashlib.sha256()
        for rel in ("closedloop.py", "simulate.py", "design.py", "equilibrium.py", "params.py",
                    "data/parameters.toml", "data/cases.toml"):
            h.update((root / rel).read_bytes())
        gen = root.parent / "generated"
        for man in sorted(gen.glob("n*/manifest.json")):
            h.update(json.loads(man.read_text())["model_hash"].encode())
        _SIGNATURE = h.hexdigest()[:16]
    return _SIGNATURE


def run_key(spec: dict) -> str:
    text = json.dumps(spec, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256((text + "|" + code_signature()).encode()).hexdigest()[:32]


# ------------------------------------------------------------------------------------------ store
class Store:
    """SQLite results store: results(key PRIMARY KEY, spec JSON, result JSON, signature, created).

    Opening a file that is not such a store (corrupt, or another program's) raises StoreError; it
    is never overwritten or silently reused."""

    def __init__(self, path):
        self.path = Path(path)
        self.lock = threading.RLock()
        self.path.parent.mkdir(parents=True, exist_ok=True)
        existed = self.path.exists() and self.path.stat().st_size > 0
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
        except sqlite3.DatabaseError as exc:
            raise StoreError(f"{self.path} is corrupt or not an SQLite results store ({exc}); "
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
                                [(k, json.dumps(s, sort_keys=True), json.dumps(r), code_signature(), time.time())
                                 for k, s, r in items])

    def count(self) -> int:
        with self.lock:
            return self.db.execute("SELECT COUNT(*) FROM results").fetchone()[0]

    def close(self):
        self.db.close()


def default_store() -> Path:
    return Path(os.environ.get("TUVGEN_STORE", Path.home() / ".cache" / "tuvgen" / "results.sqlite"))


# ------------------------------------------------------------------------------------------ running
_SIMS: dict = {}
_SETUPS: dict = {}
_BUILD_LOCK = threading.RLock()


def _loop_key(spec):
    return json.dumps({k: v for k, v in spec.items() if k != "w0_deg"}, sort_keys=True)


def _setup_for(spec):
    """LoopSetup and schedule for a spec (cached per process: one design serves many w0)."""
    from tuvgen import simulate as sim_mod
    from tuvgen.params import case, load_params_file

    key = _loop_key(spec)
    with _BUILD_LOCK:  # CasADi's symbolic layer is not thread-safe; designs and compiles once
        return _setup_locked(spec, key, sim_mod, case, load_params_file)


def _setup_locked(spec, key, sim_mod, case, load_params_file):
    if key not in _SETUPS:
        nominal = load_params_file(spec["params_file"]) if spec["params_file"] else case(spec["case"])
        plant = nominal
        if spec["hydro_scale"] != 1 or spec["payload_scale"] != 1 or spec["v0"] is not None:
            plant = nominal.perturbed(hydro_scale=spec["hydro_scale"], payload_scale=spec["payload_scale"], v0=spec["v0"])
        prof = spec["profile"]
        prof = sim_mod.PROFILES[prof] if isinstance(prof, str) else (tuple(prof) if prof else None)
        kw = dict(profile=prof, u_limit_deg=spec["u_limit_deg"], eps=spec["eps"])
        ls = sim_mod.setup(spec["controller"], nominal, plant, spec["n"], depth=spec["design_depth"], **kw)
        events = sim_mod.build_schedule(ls, nominal, plant, spec["switches"], spec["references"], **kw)
        _SETUPS[key] = (ls, events)
    return _SETUPS[key]


def _simulator(n, controller):
    from tuvgen.simulate import Simulator
    with _BUILD_LOCK:
        if (n, controller) not in _SIMS:
            _SIMS[(n, controller)] = Simulator(n, controller)
        return _SIMS[(n, controller)]


def _summarise(res, ls) -> dict:
    out = res.summary()
    dev = res.x[0] - ls.plant_eq
    out["peak_depth_dev_m"] = float(np.max(np.abs(res.y[:, 0] - res.y[0, 0]))) if res.y.size else float("nan")
    out["t_end"] = float(res.t[-1])
    out["initial_state_dev"] = [float(v) for v in dev]
    return out


def run_batch(specs: list[dict], workers: int | None = None) -> list[dict]:
    """Execute runs that share one loop (same everything but w0) in one threaded batch. Never raises
    for a run that fails physically; a run that cannot be set up (e.g. an unreachable depth) is a
    result with success False and the reason."""
    from tuvgen.equilibrium import EquilibriumError
    from tuvgen.simulate import simulate_batch

    spec0 = specs[0]
    try:
        ls, events = _setup_for(spec0)
    except (EquilibriumError, ParameterError) as exc:
        return [{"success": False, "reason": f"setup failed: {exc}", "setup_error": True} for _ in specs]
    sim = _simulator(spec0["n"], spec0["controller"])
    W0 = np.radians([s["w0_deg"] for s in specs])
    T = spec0["T"]
    if T is None and events:
        T = max(e.t for e in events) + events[-1].ls.T_default  # the final design's settling horizon
    res = simulate_batch(sim, ls, W0, T, schedule=events, workers=workers, finish=spec0["finish"])
    return [_summarise(r, ls) for r in res]


def _batches(specs: list[dict], size: int = BATCH):
    groups: dict = {}
    for s in specs:
        groups.setdefault(_loop_key(s), []).append(s)
    for g in groups.values():
        for i in range(0, len(g), size):
            yield g[i:i + size]


class Executor:
    """Runs specs against a store. scheduler None (in-process threads), "local" (LocalCluster) or an
    address. Use as a context manager so a started cluster is shut down."""

    def __init__(self, store: Store | str | Path | None = None, scheduler: str | None = None,
                 progress: bool = True, n_workers: int = 2):
        self.store = store if isinstance(store, Store) else Store(store or default_store())
        self.scheduler = scheduler
        self.progress = progress
        self.client = None
        self.cluster = None
        self.computed = 0
        self.reused = 0
        self._count_lock = threading.Lock()
        if scheduler:
            self._connect(scheduler, n_workers)

    def _connect(self, scheduler, n_workers):
        try:
            from dask.distributed import Client, LocalCluster
        except ImportError:
            raise SchedulerError("dask.distributed is not installed: pip install 'dask[distributed]'") from None
        if scheduler == "local":
            self.cluster = LocalCluster(n_workers=n_workers, threads_per_worker=1, processes=True,
                                        dashboard_address=None)
            self.client = Client(self.cluster)
        else:
            try:
                self.client = Client(scheduler, timeout="10s")
            except (OSError, TimeoutError) as exc:
                raise SchedulerError(f"cannot reach the Dask scheduler at {scheduler!r} ({exc}); check the "
                                     f"address, or use --scheduler local for a cluster on this machine") from None

    @property
    def batch_size(self) -> int:
        """Runs per task: a whole id_max level in-process (threads share it), split across Dask workers."""
        if self.client is None:
            return BATCH
        nw = max(1, len(self.client.scheduler_info().get("workers", {})))
        return max(1, -(-BATCH // nw))

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def close(self):
        if self.client is not None:
            self.client.close()
        if self.cluster is not None:
            self.cluster.close()
        self.client = self.cluster = None

    def run(self, specs: list[dict], desc: str = "runs") -> list[dict]:
        """Results for specs (in order), computing only what the store lacks."""
        keys = [run_key(s) for s in specs]
        have = self.store.get_many(set(keys))
        todo, seen = [], set()
        for k, s in zip(keys, specs):
            if k not in have and k not in seen:
                todo.append(s)
                seen.add(k)
        with self._count_lock:  # run() may be called from several threads (searches side by side)
            self.reused += len(set(keys) & set(have))
        if todo:
            bar = _progress(len(todo), desc) if self.progress else None
            for batch, results in self._execute(list(_batches(todo, self.batch_size))):
                items = [(run_key(s), s, r) for s, r in zip(batch, results)]
                self.store.put_many(items)
                have.update({k: r for k, _, r in items})
                with self._count_lock:
                    self.computed += len(batch)
                if bar:
                    bar.update(len(batch))
            if bar:
                bar.close()
        return [have[k] for k in keys]

    def _execute(self, batches):
        if self.client is None:
            if len(batches) == 1:  # one batch: its runs share the threads
                yield batches[0], run_batch(batches[0])
                return
            # many batches (e.g. one run per schedule): the batches share the threads
            with ThreadPoolExecutor(os.cpu_count() or 1) as pool:
                futs = {pool.submit(run_batch, b, 1): i for i, b in enumerate(batches)}
                for fut in as_completed_threads(futs):
                    yield batches[futs[fut]], fut.result()
            return
        from dask.distributed import as_completed
        futs = {self.client.submit(run_batch, b, 1, pure=False, retries=2): b for b in batches}
        for fut in as_completed(futs):
            yield futs[fut], fut.result()


def _progress(total, desc):
    try:
        from tqdm import tqdm
        return tqdm(total=total, desc=desc, unit="run", file=sys.stderr, leave=False,
                    disable=not sys.stderr.isatty() and os.environ.get("TUVGEN_PROGRESS") != "1")
    except ImportError:
        return None


# ------------------------------------------------------------------------------------------ CLI helpers
def add_sweep_options(ap) -> None:
    ap.add_argument("--store", default=None,
                    help=f"results store (SQLite) that makes a study resumable and a re-run instant "
                         f"(default: $TUVGEN_STORE or {default_store()})")
    ap.add_argument("--scheduler", default=None,
                    help="run on Dask: 'local' starts a LocalCluster of 2 workers, or a scheduler address "
                         "tcp://HOST:PORT (default: threads in this process)")
    ap.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")


def executor_from_args(a) -> Executor:
    return Executor(a.store, a.scheduler, progress=not a.no_progress)


__all__ = ["run_spec", "run_key", "Store", "StoreError", "SchedulerError", "Executor", "run_batch",
           "add_sweep_options", "executor_from_args"]
