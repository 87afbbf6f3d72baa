"""python -m tuvgen.idmax (the tool lives in tuvgen/cli/idmax.py)."""
from tuvgen.cli.entry import entry_point

entry_point(__name__)
