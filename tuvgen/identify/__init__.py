"""Parameter identification: fit the model to a measured tow (issue 27).

    res = tuvgen.identify(params, n, records, fit)     # tuvgen.identify.estimate.identify
    res.estimates, res.ci95, res.unidentifiable, res.to_params()

``python -m tuvgen.identify`` is the tool (tuvgen/cli/identify.py). The package is callable as the API
function, because importing a submodule (tuvgen.identify.fit) sets the attribute tuvgen.identify to this
package and would otherwise hide the function of that name.
"""
import sys as _sys
import types as _types

from tuvgen.identify.estimate import GROUPS, Shooting, identify, parse_fit, validation  # noqa: F401
from tuvgen.identify.record import Record, read_record, record_from_result, write_record  # noqa: F401
from tuvgen.identify.result import IdentResult, Validation  # noqa: F401


class _CallablePackage(_types.ModuleType):
    def __call__(self, *args, **kwargs):
        return identify(*args, **kwargs)


_sys.modules[__name__].__class__ = _CallablePackage
package = _sys.modules[__name__]  # what tuvgen.identify resolves to (tuvgen/__init__.py): this callable package


def __getattr__(name):
    if name == "main":  # the tool's main, as every tuvgen.<tool> entry module offers it (tuvgen/cli/entry.py)
        from tuvgen.cli.identify import main
        return main
    raise AttributeError(f"module 'tuvgen.identify' has no attribute {name!r}")
