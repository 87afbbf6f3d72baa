"""python -m tuvgen.montecarlo (the tool lives in tuvgen/cli/montecarlo.py)."""
from tuvgen.cli.entry import entry_point

entry_point(__name__)
