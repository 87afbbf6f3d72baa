"""Executors: run a study's specs in batches, in-process on threads or on Dask, storing as they finish.

Results go to the store (tuvgen.studies.store) in the worker's order of completion, one transaction
per batch: an interrupted study loses at most the batches in flight and resumes without recomputing
anything stored.

  scheduler=None      in-process: batches of runs on a thread pool over both cores (the compiled call
                      releases the GIL)
  scheduler="local"   a dask.distributed LocalCluster (2 worker processes, 1 thread each)
  scheduler="tcp://H:P"  an existing Dask scheduler; batches are tasks, results come back to this
                      process, which alone writes the store (a lost worker's task is re-run by Dask;
                      nothing it had finished is lost because nothing is stored there)
"""
from __future__ import annotations

import os
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from concurrent.futures import as_completed as as_completed_threads

import numpy as np

from tuvgen import defaults
from tuvgen.errors import SchedulerError, TuvgenError
from tuvgen.loop.result import Status
from tuvgen.studies.spec import loop_key, loop_keys, run_keys, spec_design, spec_params
from tuvgen.studies.store import POLL, Store, default_store

BATCH = 16  # one id_max level: the 16 sign patterns
CONNECT_TIMEOUT = "10s"  # how long a scheduler address is tried before SchedulerError (the suite: 1 s, conftest.py)

_SIMS: dict = {}
_CABLES: dict = {}
_SETUPS: dict = {}
_BUILD_LOCK = threading.RLock()


SETUP_CACHE = 256  # LoopSetups kept per process: a study with a random current per run has one per run


def _setup_for(spec, key: str | None = None):
    """LoopSetup and schedule for a spec (cached per process by the spec's content, key its loop_key if the caller
    has it: one design serves many w0)."""
    return _loop_for(spec, key)[:2]


def _loop_for(spec, key: str | None = None):
    """(LoopSetup, schedule, {(simulator, T, rules): its simulate.Plan}) for a spec, by its loop_key (key)."""
    from tuvgen.loop.setup import build_schedule, setup
    key = loop_key(spec) if key is None else key
    with _BUILD_LOCK:  # CasADi's symbolic layer is not thread-safe; designs and compiles once
        if key not in _SETUPS:
            while len(_SETUPS) >= SETUP_CACHE:  # the oldest first (dicts keep insertion order)
                _SETUPS.pop(next(iter(_SETUPS)))
            nominal, plant = spec_params(spec)
            prof = spec["profile"]
            prof = defaults.V0_PROFILES[prof] if isinstance(prof, str) else (tuple(prof) if prof else None)
            kw = dict(profile=prof, u_limit=np.radians(spec["u_limit_deg"]), eps=spec["eps"],
                      design=spec_design(spec))
            ls = setup(nominal, spec["n"], spec["controller"], plant=plant, depth=spec["design_depth"],
                       initial=spec.get("initial", "equilibrium"), cable=spec.get("cable"), **kw)
            events = build_schedule(ls, spec["switches"], spec["references"], **kw)
            _SETUPS[key] = (ls, events, {})
        return _SETUPS[key]


def _simulator(n, controller, cable=None, method=None, rtol=None, atol=None):
    """The compiled loop for (n, controller, cable) with an engine's accuracy (None: the engine's defaults),
    one per process."""
    from tuvgen.loop.engine import Simulator
    from tuvgen.model.loader import parse_cable
    parsed = _CABLES.get(cable)  # (the canonical cable text, once per text given: a batch's look-up)
    if parsed is None:
        parsed = _CABLES[cable] = parse_cable(cable)
    key = (n, controller, parsed, method, rtol, atol)
    with _BUILD_LOCK:
        if key not in _SIMS:
            _SIMS[key] = Simulator(n, controller, cable=key[2], method=method, rtol=rtol, atol=atol)
        return _SIMS[key]


def _summarise(res, ls) -> dict:
    out = res.to_dict()
    out.pop("inputs", None)  # the spec beside it in the store is the input
    y = res.y[:, 0]  # (np.maximum.reduce: np.max's arithmetic without its Python wrappers, ~3 us a run)
    out["peak_depth_dev"] = float(np.maximum.reduce(np.abs(y - y[0]))) if res.y.size else float("nan")
    out["initial_state_dev"] = (res.x[0] - ls.plant_eq).tolist()
    out["initial"] = ls.initial
    out["design_digest"] = ls.design_digest
    return out


def run_batch(specs: list[dict], workers: int | None = None) -> list[dict]:
    """Execute runs that share one loop (same everything but w0 and the sea's seed: loop_key) in one
    threaded batch, each at sea with the heave realised from its own spec. Never raises for a run that
    fails physically; a run that cannot be set up (e.g. an unreachable depth) is a result with status
    "setup failed" and the reason. specs may carry their loop_key (a _Batch of _batches)."""
    try:
        ls, res = simulate_specs(specs, workers, key=getattr(specs, "loop_key", None))
    except TuvgenError as exc:
        return [{"status": Status.SETUP_FAILED.value, "success": False, "reason": f"setup failed: {exc}"}
                for _ in specs]
    return [_summarise(r, ls) for r in res]


def simulate_specs(specs: list[dict], workers: int | None = None, stop_on_failure: bool = True, key=None):
    """(LoopSetup, [SimResult]) of runs that share one loop (loop_key; key: it, if the caller has it): the one path
    from a run spec (a study's, or tuvgen.config.RunConfig's) to the engine. Raises TuvgenError for a run that
    cannot be set up."""
    from tuvgen.loop.simulate import plan, run_plan
    from tuvgen.studies.spec import sea_state
    spec0 = specs[0]
    ls, events, plans = _loop_for(spec0, key)
    W0 = np.radians([s["w0_deg"] for s in specs])
    T = spec0["T"]
    if T is None and events:
        T = max(e.t for e in events) + events[-1].ls.T_default  # the final design's settling horizon
    # a still-water spec has no "sea": heave None, exactly the call it always was. The batch shares its sea
    # state but for the seed (loop_key), so it is validated once and realised per run from each run's seed
    heave = gusts = None
    if spec0.get("sea"):
        st = sea_state(spec0)
        if st.record is not None:  # a measured record: the same motion whatever the seed, and it must last T
            rec = st.heave()
            rec.nodes(ls.T_default if T is None else T)  # a record shorter than T: a setup failure
            heave = [rec] * len(specs)
        elif st.tow_moving:
            heave = [st.heave(s["sea"]["seed"]) for s in specs]
        if st.gusts is not None:
            gusts = [st.gust(s["sea"]["seed"]) for s in specs]
    if getattr(ls.controller.law, "sampled_only", False):
        # the NMPC: its own sampled loop, with the study's finish (its linear tail: tuvgen.hardware.nmpc_tail) and
        # every solve taken as on time, so a stored run is reproducible and the runs go side by side on the
        # cores (tuvgen.hardware.nmpc_pool); its solve times are measured where they matter: simulate, the
        # hardware map, compare's timing run
        from tuvgen.hardware.nmpc_loop import run_nmpc_batch
        return ls, run_nmpc_batch(ls, W0, T, schedule=events, heave=heave, gusts=gusts, stop_on_failure=stop_on_failure,
                                  on_slack=spec0.get("on_slack", "continue"), finish=spec0["finish"], timing="ideal",
                                  workers=workers)  # 1 on the executor's threads and on Dask: in this process
    sim = _simulator(spec0["n"], spec0["controller"], spec0.get("cable"), spec0.get("method"), spec0.get("rtol"),
                     spec0.get("atol"))
    rules = {"finish": spec0["finish"], "stop_on_failure": stop_on_failure,
             "on_slack": spec0.get("on_slack", "continue")}
    pk = (id(sim), T, *rules.values())  # one Plan of this loop per simulator, horizon and rules: checked and made once
    p = plans.get(pk)
    if p is None or p.sim is not sim:
        p = plans[pk] = plan(sim, ls, T, schedule=events, **rules)
    return ls, run_plan(p, W0, workers=workers, heave=heave, gusts=gusts)


class _Batch(list):
    """Specs of one loop, with its loop_key (made once by _batches, read by run_batch)."""

    loop_key: str | None = None


def _batches(specs: list[dict], size: int = BATCH):
    groups: dict = {}
    for k, s in zip(loop_keys(specs), specs):  # a level's copies keyed once (spec.per_w0)
        groups.setdefault(k, []).append(s)
    for k, g in groups.items():
        for i in range(0, len(g), size):
            b = _Batch(g[i:i + size])
            b.loop_key = k
            yield b


class Executor:
    """Runs specs against a store. scheduler None (in-process threads), "local" (LocalCluster) or an
    address. Use as a context manager so a started cluster is shut down."""

    def __init__(self, store: Store | str | os.PathLike | None = None, scheduler: str | None = None,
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
            raise SchedulerError("scheduler needs Dask, which is not installed: pip install 'tuvgen[dask]' "
                                 "(or run without a scheduler, on threads in this process)", field="scheduler") from None
        if scheduler == "local":
            self.cluster = LocalCluster(n_workers=n_workers, threads_per_worker=1, processes=True,
                                        dashboard_address=None)
            self.client = Client(self.cluster)
        else:
            if not scheduler.startswith(("tcp://", "tls://", "inproc://", "ws://", "wss://", "ucx://")):
                raise SchedulerError(f"scheduler must be 'local' or an address like tcp://HOST:PORT, got {scheduler!r}",
                                     field="scheduler")
            try:
                self.client = Client(scheduler, timeout=CONNECT_TIMEOUT)
            except (OSError, TimeoutError, ValueError) as exc:
                raise SchedulerError(f"scheduler {scheduler!r}: cannot reach the Dask scheduler there "
                                     f"({type(exc).__name__}); check the address, or use scheduler local for a cluster "
                                     f"on this machine", field="scheduler") from None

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
        """Results for specs (in order), computing only what the store lacks. Processes sharing the store
        share the work: a batch is claimed (Store.claim) just before it starts, a run another live process
        has claimed is waited for (and taken over if that process dies)."""
        keys = run_keys(specs)  # a level's shared part keyed once, each run's w0 spliced in (spec.per_w0)
        have = self.store.get_many(set(keys))
        todo, key_of, spec_of = [], {}, {}
        for k, s in zip(keys, specs):
            if k not in have and k not in spec_of:
                todo.append(k)
                spec_of[k] = s
                key_of[id(s)] = k  # hashing a spec costs ~0.3 ms: once per spec, not again at storing
        with self._count_lock:  # run() may be called from several threads (searches side by side)
            self.reused += len(set(keys) & set(have))
        bar = _progress(len(todo), desc) if self.progress and todo else None
        try:
            while todo:
                waiting: list = []
                self._compute([spec_of[k] for k in todo], key_of, have, waiting, bar)
                waiting = [k for k in waiting if k not in have]
                if waiting:  # another process computes them: take what it has stored, claim again what it left
                    time.sleep(POLL)
                    got = self.store.get_many(waiting)
                    have.update(got)
                    with self._count_lock:
                        self.reused += len(got)
                    if bar:
                        bar.update(len(got))
                todo = [k for k in todo if k not in have]
        finally:
            if bar:
                bar.close()
        return [have[k] for k in keys]

    def _compute(self, specs, key_of, have, waiting, bar) -> None:
        """Compute the batches of specs that this store can claim, storing each as it finishes; the keys
        claimed by others go to `waiting`."""
        claimed: list = []

        def batches():
            for b in _batches(specs, self.batch_size):
                mine, theirs = self.store.claim([key_of[id(s)] for s in b])
                waiting.extend(theirs)
                claimed.extend(mine)
                mine = set(mine)
                b[:] = [s for s in b if key_of[id(s)] in mine]  # (in place: b keeps its loop_key)
                if b:
                    yield b
        try:
            for batch, results in self._execute(batches()):
                items = [(key_of[id(s)], s, r) for s, r in zip(batch, results)]
                self.store.put_many(items)
                have.update({k: r for k, _, r in items})
                with self._count_lock:
                    self.computed += len(batch)
                if bar:
                    bar.update(len(batch))
        finally:
            self.store.release([k for k in claimed if k not in have])

    def _execute(self, batches):
        """(batch, results) as batches finish; batches is an iterator, drawn from as work is started (a batch
        is claimed when drawn), at most a few batches per worker ahead."""
        first = next(batches, None)
        if first is None:
            return
        second = next(batches, None)
        if self.client is None:
            if second is None:  # one batch: its runs share the threads
                yield first, run_batch(first)
                return
            # many batches (e.g. one run per schedule): the batches share the threads
            ahead = 2 * (os.cpu_count() or 1)
            with ThreadPoolExecutor(os.cpu_count() or 1) as pool:
                queue = iter([first, second])
                futs = {}

                def top_up():
                    while len(futs) < ahead:
                        b = next(queue, None) or next(batches, None)
                        if b is None:
                            return
                        futs[pool.submit(run_batch, b, 1)] = b
                top_up()
                while futs:
                    done = next(as_completed_threads(list(futs)))
                    b = futs.pop(done)
                    yield b, done.result()
                    top_up()
            return
        from dask.distributed import as_completed
        nw = max(1, len(self.client.scheduler_info().get("workers", {})))
        ac, futs = as_completed(), {}

        def submit(b):
            fut = self.client.submit(run_batch, b, 1, pure=False, retries=2)
            futs[fut] = b
            ac.add(fut)
        for b in (first, second):
            if b is not None:
                submit(b)
        for b in batches:
            if len(futs) >= 4 * nw:
                break
            submit(b)
        for fut in ac:
            yield futs.pop(fut), fut.result()
            b = next(batches, None)
            if b is not None:
                submit(b)


def _progress(total, desc):
    # the one progress mechanism (tuvgen.progress): kept on screen when done, TUVGEN_PROGRESS honoured
    from tuvgen.progress import bar
    return bar(total, desc, "run")