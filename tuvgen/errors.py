"""One exception family: every error a user can cause is a TuvgenError (a ValueError).

The command-line tools turn a TuvgenError into one line on stderr and exit code 2; anything else
is an internal error (exit code 1). Messages name the offending value and the fix.
"""
from __future__ import annotations


class TuvgenError(ValueError):
    """Base of every expected tuvgen error (bad input, missing generated code, no equilibrium ...).

    field: the name (or names) of the Python API's fields the message speaks of, as it spells them (a keyword
    parameter or a configuration field: ``T``, ``build_up``, ``on_slack``); a command-line tool prints the
    message with each of them as the option the user typed (tuvgen.cli.common.error_line)."""

    def __init__(self, *args, field: str | tuple[str, ...] | None = None):
        super().__init__(*args)
        self.fields: tuple[str, ...] = (field,) if isinstance(field, str) else tuple(field or ())


class ParameterError(TuvgenError):
    """A parameter file, case name, option or override is invalid; the message names the key and the fix."""


class ModelError(TuvgenError):
    """Missing, stale or corrupt generated code; the message says which command fixes it."""


class EquilibriumError(TuvgenError):
    """No equilibrium at the requested depth (unreachable, or beyond the wing limit)."""


class DesignError(TuvgenError):
    """Weights that are not positive (semi)definite, or a plant that cannot be stabilised."""


class StoreError(TuvgenError):
    """A results store that is corrupt, foreign or cannot be written; the message names the file and the fix."""


class SchedulerError(TuvgenError):
    """The Dask scheduler cannot be reached or started, or Dask is not installed."""


__all__ = ["TuvgenError", "ParameterError", "ModelError", "EquilibriumError", "DesignError", "StoreError",
           "SchedulerError"]
