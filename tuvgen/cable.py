"""python -m tuvgen.cable (the tool lives in tuvgen/cli/cable.py)."""
from tuvgen.cli.entry import entry_point

entry_point(__name__)
