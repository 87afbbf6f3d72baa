"""python -m tuvgen.params: write a complete parameter file (TOML, SI units) to start your own vehicle from.

Print a complete parameter file (TOML; SI units [m], [kg], [N], [rad] ...; each entry with its description and
unit) for a built-in case, to edit for your own vehicle and cable and use with --params FILE.
"""
from __future__ import annotations

import sys

from tuvgen.cli.common import check_output_path, tool
from tuvgen.cli.options import parser

DESCRIPTION = __doc__.split("\n\n", 1)[1]
PROG = "python -m tuvgen.params"


def build_parser(prog: str = PROG):
    return parser(prog, DESCRIPTION, ["case", "out-file"])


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
