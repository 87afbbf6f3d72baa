"""The house rules that a reader meets first (README "Readable", issue 21 section 7): no module of tuvgen/ over
MAX_LINES lines and no function with more than MAX_PARAMETERS parameters (self / cls not counted; *args and
**kwargs count one each); library errors name fields, not command-line flags (the tools print the flag:
tuvgen.cli.common.error_line). Read from the source (ast), nothing imported but the error line's own check:
well under a second.

ALLOWED and FLAGS_ALLOWED list the exceptions by name, each with its reason; an entry that no longer needs its
exemption fails too, so the lists only shrink."""
from __future__ import annotations

import ast
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1] / "tuvgen"
MAX_LINES = 450
MAX_PARAMETERS = 12

# module (relative to tuvgen/) or "module:function" -> why it may exceed the limit
ALLOWED: dict = {}


def _parameters(fn: ast.FunctionDef | ast.AsyncFunctionDef) -> int:
    a = fn.args
    names = [*a.posonlyargs, *a.args, *a.kwonlyargs]
    k = len(names) + (a.vararg is not None) + (a.kwarg is not None)
    return k - 1 if names and names[0].arg in ("self", "cls") else k


def _scan():
    long_modules, wide_functions = {}, {}
    for path in sorted(ROOT.rglob("*.py")):
        rel = path.relative_to(ROOT).as_posix()
        text = path.read_text(encoding="utf-8")
        lines = text.count("\n") + (not text.endswith("\n") and bool(text))
        if lines > MAX_LINES:
            long_modules[rel] = lines
        for node in ast.walk(ast.parse(text, filename=rel)):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) and _parameters(node) > MAX_PARAMETERS:
                wide_functions[f"{rel}:{node.name}"] = _parameters(node)
    return long_modules, wide_functions


def test_modules_and_functions_are_small():
    long_modules, wide_functions = _scan()
    bad_m = {k: v for k, v in long_modules.items() if k not in ALLOWED}
    bad_f = {k: v for k, v in wide_functions.items() if k not in ALLOWED}
    assert not bad_m, f"modules over {MAX_LINES} lines (split them by concern): {bad_m}"
    assert not bad_f, (f"functions with more than {MAX_PARAMETERS} parameters (pass the typed config objects, "
                       f"tuvgen.config / tuvgen.hardware.spec.Hardware): {bad_f}")


def test_the_allow_list_only_shrinks():
    """An exemption that is no longer needed (the module shrank, the function went) is removed from ALLOWED."""
    long_modules, wide_functions = _scan()
    stale = [k for k in ALLOWED if k not in long_modules and k not in wide_functions]
    assert not stale, f"ALLOWED entries no longer needed: {stale}"


def test_the_scan_sees_what_it_counts():
    """The counter itself, on known code: self is not a parameter, *args and **kwargs are one each."""
    fn = ast.parse("class A:\n    def f(self, a, b=1, *c, d, e=2, **f): pass\n").body[0].body[0]
    assert _parameters(fn) == 6
    fn = ast.parse("def g(a, /, b, *, c): pass\n").body[0]
    assert _parameters(fn) == 3


# library modules whose errors still name a flag: owned by another branch this round; lead removes after merge
FLAGS_ALLOWED: set = set()
FLAG = re.compile(r"(?<![\w-])--[a-z]")


def _flag_errors() -> dict:
    """{module: [line, ...]} of raise statements outside tuvgen/cli/ whose message text names a --flag (a fix that
    is a whole command line, "python -m tuvgen.linearize ... --save-design FILE", is a command, not a flag)."""
    out: dict = {}
    for path in sorted(ROOT.rglob("*.py")):
        rel = path.relative_to(ROOT).as_posix()
        if rel.startswith("cli/"):
            continue
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), filename=rel)):
            if isinstance(node, ast.Raise) and node.exc is not None:
                text = "".join(n.value for n in ast.walk(node.exc) if isinstance(n, ast.Constant)
                               and isinstance(n.value, str))
                if FLAG.search(text) and "python -m" not in text:
                    out.setdefault(rel, []).append(node.lineno)
    return out


def test_library_errors_name_fields_not_flags():
    found = _flag_errors()
    bad = {k: v for k, v in found.items() if k not in FLAGS_ALLOWED}
    assert not bad, (f"library errors naming a command-line flag (name the field, e.g. ParameterError('T must ...', "
                     f"field='T'); the tool prints it as its flag): {bad}")
    stale = sorted(k for k in FLAGS_ALLOWED if k not in found and (ROOT / k).exists())
    assert not stale, f"FLAGS_ALLOWED entries no longer needed: {stale}"


def test_a_tool_prints_the_field_as_the_flag_the_user_typed():
    """The field a library error names becomes the tool's option in the printed line (its first mention only;
    fields the tool has no option for stay as they are), and the library's own message keeps the field."""
    from tuvgen.cli.common import error_line
    from tuvgen.cli.simulate import build_parser
    from tuvgen.errors import ParameterError
    from tuvgen.loop.engine import Simulator
    try:
        Simulator(1, "lq-state", method="euler")
    except ParameterError as exc:
        err = exc
    assert str(err).startswith("method must be one of") and err.fields == ("method",)
    assert error_line(err, build_parser()) == "--" + str(err)
    e = ParameterError("h = 0.001 s is the step of method rk4; set rtol, not Integration.h, nor the method h_start",
                       field=("h", "method", "rtol", "no_such_option"))
    assert error_line(e, build_parser()) == ("--h = 0.001 s is the step of --method rk4; set --rtol, not "
                                             "Integration.h, nor the method h_start")
    assert error_line(e) == str(e)  # no parser: the library's message
