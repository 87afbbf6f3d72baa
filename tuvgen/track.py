"""python -m tuvgen.track (the tool lives in tuvgen/cli/track.py)."""
from tuvgen.cli.entry import entry_point

entry_point(__name__)
