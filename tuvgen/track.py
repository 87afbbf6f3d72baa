"""python -m tuvgen.track (the tool lives in tuvgen/cli/track.py)."""
import sys

from tuvgen.cli.common import limit_blas_threads

if __name__ == "__main__":
    limit_blas_threads()  # before numpy is imported
    from tuvgen.cli.track import main
    sys.exit(main())
else:
    from tuvgen.cli.track import main  # noqa: F401
