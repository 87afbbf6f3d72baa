"""python -m tuvgen.hardware: the (rate x noise) map (the tool lives in tuvgen/cli/hardware.py)."""
import sys

from tuvgen.cli.common import limit_blas_threads

limit_blas_threads()  # before numpy is imported

from tuvgen.cli.hardware import main

sys.exit(main())
