import os
from pathlib import Path

import pytest

# A large C source (1 MB or more: the NMPC's step, the scheduled Kalman loops, n = 20) is built at -O0 for its
# first run and, by default, at its optimised level in a niced background process for the next runs
# (tuvgen.model.ccache.compile_library). No test runs long enough to repay that compile (20-40 s of CPU for
# each of the three NMPC steps, minutes for n = 20), and it would take the cores from the tests: the suite keeps
# the quick build only. The numbers are the same at every level (tests/test_quick_build.py, which turns it back on).
os.environ.setdefault("TUVGEN_BUILD_BEHIND", "0")

import tuvgen.studies.executor as _executor
from tuvgen.studies.published import published

# An unreachable scheduler address is an error after CONNECT_TIMEOUT (10 s: dask retries a refused connection
# until then). Three tests ask for one (test_studies twice, bad_inputs.toml's scheduler-unreachable): 1 s here is
# the same code path and error, without ~30 s of a worker idle.
_executor.CONNECT_TIMEOUT = "1s"

# The cases marked `slow` (deselect them with -m "not slow" for a quick check; make test runs every one): those
# over 45 s in a full run of issue 24 (python -m pytest -q -n 2 --durations=80, empty cache, a loaded 2-core
# machine: ~7x a quiet one's times), by file::function (every parametrisation).
SLOW = {
    "test_cable.py::test_depth_range_uses_the_plants_cable_model",
    "test_cable.py::test_distributed_cable_converges_at_second_order",
    "test_derivation.py::test_lagrange_equals_closed_forms_numerically",
    "test_generated.py::test_energy_conserved_without_hydrodynamics",
    "test_gusts.py::test_a_gusty_run_agrees_with_dop853_on_the_exact_signal",
    "test_hardware.py::test_sampled_loop_converges_to_the_continuous_loop",
    "test_hardware.py::test_zoh_is_the_kalman_filters_exact_discretisation_and_rk4_is_fourth_order",
    "test_montecarlo.py::test_a_killed_study_resumes_without_recomputing",
    "test_montecarlo.py::test_cli_on_a_local_dask_cluster",
    "test_moordyn.py::test_moordyn_input_is_the_same_cable",
    "test_moordyn.py::test_shape_and_tensions_in_a_sheared_current_match_moordyn",
    "test_own_vehicle.py::test_idmax_honours_the_params_file_and_labels_by_its_name",
    "test_roa.py::test_the_region_in_a_uniform_current_is_the_region_at_the_relative_speed",
    "test_sea_loop.py::test_heave_run_agrees_with_dop853_on_the_exact_signal",
    "test_simulate.py::test_cli_json_and_errors",
    "test_simulate.py::test_compiled_agrees_with_solve_ivp",
    "test_simulate.py::test_default_two_rate_observer_run_agrees_with_solve_ivp",
    "test_studies.py::test_c2_lqi_n1_id_max_and_ramp_tracking",
    "test_studies.py::test_dask_local_cluster_equals_serial_and_survives_a_killed_worker",
    "test_studies.py::test_study_cli_json_and_errors",
    "test_validity.py::test_the_loop_runs_on_the_improved_cable",
}


# Modules whose module- or session-scoped fixtures are costly (MoorDyn's peer runs, the cable study's derivations
# of n = 10, 20): make test (--dist loadgroup) keeps them on one pytest-xdist worker, so each fixture is computed
# once per run instead of once per worker. One group for both: both derive and compile the same n = 20
# cross-flow, distributed cable (its model, statics and closed loop), and as two groups they started together
# (xdist sends the largest groups first) and one worker sat on the other's build lock; in one group the second
# module finds it built while the other worker runs other tests (and test_moordyn's timing of its fixture is
# not spent waiting for another worker's compile).
ONE_WORKER = ("test_moordyn.py", "test_cable.py")
ONE_WORKER_GROUP = "n20_cable"

# The order the workers take the rest in: the costliest modules first (by their summed --durations=0 in an
# empty-cache run, python -m pytest -q -n auto --dist loadgroup, issue 24), then the others as collected, the
# 200 quick cases of test_bad_input last. Workers take the next test when theirs is nearly done, so a long test
# taken last keeps one core busy while the other has nothing left: with the long ones first the two end
# together. A module's tests stay together (its module-scoped fixtures are set up once on each worker).
FIRST = ("test_examples.py", "test_hardware.py", "test_generated.py", "test_current_heave.py", "test_nmpc.py",
         "test_identify.py", "test_gusts.py", "test_derivation.py", "test_controllers_2dof.py", "test_export.py",
         "test_nmpc_tail.py", "test_studies.py", "test_simulate.py", "test_montecarlo.py")
LAST = ("test_bad_input.py",)


def _rank(item) -> int:
    name = item.path.name
    if name in FIRST:
        return FIRST.index(name)
    return len(FIRST) + 1 if name in LAST else len(FIRST)


def pytest_collection_modifyitems(config, items):
    items.sort(key=_rank)  # stable: the collected order within each module and among the others
    seen = set()
    for item in items:
        if item.path.name in ONE_WORKER:
            item.add_marker(pytest.mark.xdist_group(ONE_WORKER_GROUP))
        key = f"{item.path.name}::{getattr(item, 'originalname', item.name)}"
        if key in SLOW:
            item.add_marker(pytest.mark.slow)
            seen.add(key)
    files = {item.path for item in items}
    here = Path(__file__).parent
    if files and files >= set(here.glob("test_*.py")) and SLOW - seen and not config.getoption("-k"):
        raise pytest.UsageError(f"tests/conftest.py SLOW names no collected test: {sorted(SLOW - seen)}")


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
