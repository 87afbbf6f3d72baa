"""python -m tuvgen.idmax (the tool lives in tuvgen/cli/idmax.py)."""
import sys

from tuvgen.cli.common import limit_blas_threads

if __name__ == "__main__":
    limit_blas_threads()  # before numpy is imported
    from tuvgen.cli.idmax import main
    sys.exit(main())
else:
    from tuvgen.cli.idmax import main  # noqa: F401
