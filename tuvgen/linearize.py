"""python -m tuvgen.linearize (the tool lives in tuvgen/cli/linearize.py), and the API function tuvgen.linearize.

The tool's entry point must be the module tuvgen.linearize, whose import would otherwise replace the API
function of the same name on the package (import sets the attribute): so this module is callable and
calls tuvgen.control.linearization.linearize.
"""
import sys
import types

from tuvgen.cli.common import limit_blas_threads


class _ToolAndFunction(types.ModuleType):
    def __call__(self, *args, **kwargs):
        from tuvgen.control.linearization import linearize
        return linearize(*args, **kwargs)


if __name__ == "__main__":
    limit_blas_threads()  # before numpy is imported
    from tuvgen.cli.linearize import main
    sys.exit(main())
else:
    from tuvgen.cli.linearize import main  # noqa: F401
    sys.modules[__name__].__class__ = _ToolAndFunction
