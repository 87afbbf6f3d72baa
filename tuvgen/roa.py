"""python -m tuvgen.roa (the tool lives in tuvgen/cli/roa.py)."""
from tuvgen.cli.entry import entry_point

entry_point(__name__)
