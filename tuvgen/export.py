"""python -m tuvgen.export (the tool lives in tuvgen/cli/export.py)."""
from tuvgen.cli.entry import entry_point

entry_point(__name__)
