"""python -m tuvgen.robustness (the tool lives in tuvgen/cli/robustness.py)."""
import sys

from tuvgen.cli.common import limit_blas_threads

if __name__ == "__main__":
    limit_blas_threads()  # before numpy is imported
    from tuvgen.cli.robustness import main
    sys.exit(main())
else:
    from tuvgen.cli.robustness import main  # noqa: F401
