"""Benchmark of compile time against optimisation level (issue 24, item 2): one generated C file (default: the
n = 20 cross-flow, distributed cable's statics, derived on demand; --file loop: the closed loop of lqi-hgo on that
plant, the adaptive engine's f, out and exact Jacobian) compiled at each level side by side (all at once, so a
loaded machine slows each alike), the ratio to -O2.

Usage: python bench/bench_compile.py [--n 20] [--cable crossflow,distributed] [--file statics|model|jac|loop]
       [--out BENCHMARKS_COMPILE.md]
"""
from __future__ import annotations

import argparse
import os
import platform
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from tuvgen.model.loader import cable_dirname, generate_on_demand  # noqa: E402

LEVELS = ("-O0", "-O1", "-O2")


def compile_seconds(src: Path, opt: str, out: Path) -> float:
    t = time.perf_counter()
    subprocess.run([os.environ.get("CC", "cc"), opt, "-fPIC", "-shared", "-o", str(out), str(src), "-lm"], check=True)
    return time.perf_counter() - t


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--n", type=int, default=20)
    ap.add_argument("--cable", default="crossflow,distributed")
    ap.add_argument("--file", default="statics", choices=["model", "jac", "statics", "loop"])
    ap.add_argument("--out", default=str(ROOT / "BENCHMARKS_COMPILE.md"))
    a = ap.parse_args(argv)
    if a.file == "loop":
        import casadi as ca

        from tuvgen.loop.adaptive import loop_functions
        from tuvgen.loop.closedloop import build
        from tuvgen.model.ccache import cache_source
        rhs = build(a.n, "lqi-hgo", a.cable)
        cg = ca.CodeGenerator(f"ad_{rhs.name()}.c", {"with_header": False})
        for f in loop_functions(rhs):
            cg.add(f)
        src = cache_source(f"ad_{rhs.name()}", cg.dump())
    else:
        base = generate_on_demand(a.n, a.cable, None if a.file != "statics" else ("statics",))
        src = base / cable_dirname(a.n, a.cable) / f"tuv_n{a.n}{'' if a.file == 'model' else '_' + a.file}.c"
    with tempfile.TemporaryDirectory() as d, ThreadPoolExecutor(len(LEVELS)) as pool:
        secs = dict(zip(LEVELS, pool.map(lambda o: compile_seconds(src, o, Path(d) / f"x{o}.so"), LEVELS)))
    lines = ["# Compile time against optimisation level", "",
             f"`python bench/bench_compile.py --n {a.n} --cable {a.cable} --file {a.file}` "
             f"({platform.processor() or platform.machine()}): {src.name} ({src.stat().st_size / 1e6:.1f} MB of C), "
             f"compiled at every level at once.", "", "| level | compile [s] | / -O2 |", "|---|---|---|"]
    lines += [f"| {o} | {s:.1f} | {s / secs['-O2']:.2f} |" for o, s in secs.items()]
    out = Path(a.out)
    old = out.read_text() if out.is_file() else ""
    head = f"`python bench/bench_compile.py --n {a.n} --cable {a.cable} --file {a.file}`"
    kept = [blk for blk in old.split("\n\n## ")[1:] if not blk.split("\n", 1)[-1].lstrip().startswith(head)]
    body = "\n".join(lines[2:])  # each file's table in a section of its own; a rerun replaces its section
    sections = [f"## {a.file}, n = {a.n}\n\n{body}"] + [f"## {blk}" for blk in kept]
    out.write_text("# Compile time against optimisation level\n\n" + "\n\n".join(s.strip() for s in sections) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
