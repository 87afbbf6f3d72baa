"""python -m tuvgen.reproduce (the tool lives in tuvgen/cli/reproduce.py)."""
from tuvgen.cli.entry import entry_point

entry_point(__name__)
