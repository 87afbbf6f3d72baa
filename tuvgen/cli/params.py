"""python -m tuvgen.params: write a complete parameter file (TOML, SI units) to start your own vehicle from."""
from __future__ import annotations

import sys

from tuvgen.cli.common import Parser, check_output_path, tool

PROG = "python -m tuvgen.params"


def build_parser(prog: str = PROG):
    from tuvgen.model.params import CASES
    ap = Parser(prog=prog, description=(
        "Print a complete parameter file (TOML; SI units [m], [kg], [N], [rad] ...; each entry with its description "
        "and unit) for a built-in case, to edit for your own vehicle and cable and use with --params FILE."))
    ap.add_argument("--case", default="C2", help=f"one of {', '.join(CASES)}")
    ap.add_argument("--out", default=None, help="write to this file instead of standard output")
    return ap


def body(a, prog: str = PROG) -> int:
    from tuvgen.model.params import case, params_file_text
    text = params_file_text(case(a.case))
    out = check_output_path(a.out, "--out")
    if out:
        out.write_text(text)
        print(f"wrote {out}", file=sys.stderr)
    else:
        sys.stdout.write(text)
    return 0


main = tool(PROG, build_parser, body)
