"""python -m tuvgen.params (the tool lives in tuvgen/cli/params.py)."""
import sys

from tuvgen.cli.common import limit_blas_threads

if __name__ == "__main__":
    limit_blas_threads()  # before numpy is imported
    from tuvgen.cli.params import main
    sys.exit(main())
else:
    from tuvgen.cli.params import main  # noqa: F401
