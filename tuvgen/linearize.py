"""python -m tuvgen.linearize (the tool lives in tuvgen/cli/linearize.py); imported, also the API function
tuvgen.linearize (tuvgen.control.linearization.linearize): see tuvgen/cli/entry.py."""
from tuvgen.cli.entry import entry_point

entry_point(__name__, "tuvgen.control.linearization:linearize")
