"""python -m tuvgen.reproduce (the tool lives in tuvgen/cli/reproduce.py)."""
import sys

from tuvgen.cli.common import limit_blas_threads

if __name__ == "__main__":
    limit_blas_threads()  # before numpy is imported
    from tuvgen.cli.reproduce import main
    sys.exit(main())
else:
    from tuvgen.cli.reproduce import main  # noqa: F401
