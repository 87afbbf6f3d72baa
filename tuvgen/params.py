"""python -m tuvgen.params (the tool lives in tuvgen/cli/params.py)."""
from tuvgen.cli.entry import entry_point

entry_point(__name__)
