"""python -m tuvgen.simulate (the tool lives in tuvgen/cli/simulate.py)."""
import sys

from tuvgen.cli.common import limit_blas_threads

if __name__ == "__main__":
    limit_blas_threads()  # before numpy is imported
    from tuvgen.cli.simulate import main
    sys.exit(main())
else:
    from tuvgen.cli.simulate import main  # noqa: F401
