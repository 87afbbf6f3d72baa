"""python -m tuvgen.cable (the tool lives in tuvgen/cli/cable.py)."""
import sys

from tuvgen.cli.common import limit_blas_threads

if __name__ == "__main__":
    limit_blas_threads()  # before numpy is imported
    from tuvgen.cli.cable import main
    sys.exit(main())
else:
    from tuvgen.cli.cable import main  # noqa: F401
