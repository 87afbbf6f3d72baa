"""python -m tuvgen.simulate (the tool lives in tuvgen/cli/simulate.py); imported, also the API function
tuvgen.simulate (tuvgen.loop.simulate.simulate): see tuvgen/cli/entry.py."""
from tuvgen.cli.entry import entry_point

entry_point(__name__, "tuvgen.loop.simulate:simulate")
