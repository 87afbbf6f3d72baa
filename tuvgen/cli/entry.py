"""The `python -m tuvgen.<tool>` entry points: each tuvgen/<tool>.py calls entry_point().

Running the module runs the tool (BLAS threads limited before numpy loads). Imported, the module
offers the tool's main(); where the tool shares its name with an API function (tuvgen.simulate,
tuvgen.linearize), the module is made callable as that function, because importing tuvgen.<tool>
sets the package attribute of that name to the module and would otherwise hide the function.
"""
from __future__ import annotations

import importlib
import sys
import types


def tool_process() -> None:
    """The settings of a tool's own process, made before numpy is imported: single-threaded BLAS
    (common.limit_blas_threads) and freed heap memory kept for the next run's record (threads.keep_freed_memory).
    Process-wide, so a tool's process only: tuvgen imported as a library (a script, a notebook, a Dask worker)
    leaves the user's allocator and BLAS as they are."""
    from tuvgen.cli.common import limit_blas_threads
    limit_blas_threads()
    from tuvgen.loop.threads import keep_freed_memory
    keep_freed_memory()


def entry_point(module_name: str, api: str | None = None) -> None:
    """For the entry-point module `module_name` (its __name__): run the tool when it is __main__, else
    give it the tool's main and, with api = "package.module:function", make it callable as that."""
    if module_name == "__mp_main__":
        # a process that multiprocessing spawns (a Dask LocalCluster's worker, --scheduler local) re-imports the
        # main module under this name: it must neither run the tool nor look for a tool called __mp_main__
        return
    tool = module_name.rsplit(".", 1)[-1] if module_name != "__main__" else None
    if module_name == "__main__":
        from tuvgen._shadow import unshadow
        unshadow()  # beside a clone named tuvgen, its root would hide the package
        tool_process()
        tool = sys.modules["__main__"].__spec__.name.rsplit(".", 1)[-1]
        sys.exit(importlib.import_module(f"tuvgen.cli.{tool}").main())
    mod = sys.modules[module_name]
    mod.main = importlib.import_module(f"tuvgen.cli.{tool}").main
    if api:
        target_mod, target = api.split(":")

        class _ToolAndFunction(types.ModuleType):
            def __call__(self, *args, **kwargs):
                return getattr(importlib.import_module(target_mod), target)(*args, **kwargs)

        mod.__class__ = _ToolAndFunction
