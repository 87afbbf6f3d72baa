# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
# ---

# %% [markdown]
# # Run a study on Dask
#
# The same id_max search on a Dask LocalCluster (2 worker processes) and on threads in this process:
# the results are identical, and every run is stored in the results store as it finishes, so an
# interrupted study resumes where it stopped. Pass `scheduler="tcp://HOST:PORT"` for a cluster.
# (Dask starts its workers as new processes that re-import this script: as a script, the work
# sits under `if __name__ == "__main__"`.)

# %%
import tempfile
from pathlib import Path

import tuvgen


def compare(work: Path):
    with tuvgen.Executor(work / "dask.sqlite", scheduler="local", progress=False) as ex:
        on_dask = tuvgen.id_max(ex, "C2", 1, "lq-hgo", step=0.5)
        print(f"Dask: id_max {on_dask['id_max_deg']} (deg, deg/s), {ex.computed} runs computed")
    with tuvgen.Executor(work / "threads.sqlite", progress=False) as ex:
        on_threads = tuvgen.id_max(ex, "C2", 1, "lq-hgo", step=0.5)
    print("identical on Dask and on threads:", on_dask == on_threads)


# %% [markdown]
# A repeated study is instant: everything comes from the store.

# %%
def repeat(work: Path):
    with tuvgen.Executor(work / "dask.sqlite", progress=False) as ex:
        tuvgen.id_max(ex, "C2", 1, "lq-hgo", step=0.5)
        print(f"again: {ex.computed} runs computed, {ex.reused} reused")


# %%
if __name__ == "__main__":
    work = Path(tempfile.mkdtemp(prefix="tuvgen-dask-"))
    compare(work)
    repeat(work)
