"""python -m tuvgen: list the tools (python -m tuvgen TOOL ... runs one)."""
import sys

from tuvgen.cli import main

sys.exit(main())
