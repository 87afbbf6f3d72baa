import pytest

from tuvgen.studies.published import published


@pytest.fixture(scope="session")
def calibration():
    """Published C2 values of Minowa (2018), as printed, from tuvgen/data/published.json (each with its
    table or chapter under "sources")."""
    return published()


def kill_once_stored(tool_args, store, at_least: int = 32, poll: float = 0.5, limit: float = 120.0) -> int:
    """Start `python -m tuvgen.<tool> ...` (tool_args: [module, *argv]), SIGKILL it once its results store holds
    at least `at_least` runs (or it ends, or `limit` s pass) and return how many runs the store holds then:
    the set-up of every "a killed study resumes" test."""
    import signal
    import sqlite3
    import subprocess
    import sys
    import time

    from tuvgen.errors import StoreError
    from tuvgen.studies.store import Store
    p = subprocess.Popen([sys.executable, "-m", *tool_args], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    t0 = time.time()
    while time.time() - t0 < limit and p.poll() is None:
        time.sleep(poll)
        if store.exists():
            try:
                if Store(store).count() >= at_least:
                    break
            except (StoreError, sqlite3.Error):
                continue
    p.send_signal(signal.SIGKILL)
    p.wait()
    return Store(store).count() if store.exists() else 0
