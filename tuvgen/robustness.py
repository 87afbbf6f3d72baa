"""python -m tuvgen.robustness (the tool lives in tuvgen/cli/robustness.py)."""
from tuvgen.cli.entry import entry_point

entry_point(__name__)
