"""Bit-for-bit check of this tree's whole engine (Python, the integrator's C, the loop functions it generates)
against an earlier commit's (--old, its files by `git archive`), each in its own process on the same runs:
check_bits.py's still-water groups (C1 lq-hgo, C2 lqi-hgo, C5 lq-state at n = 1, C2 lqi-hgo at n = 2 and 3, at
the engine's default accuracy and at the study's; --runs each, from the same random deviations) and --sea runs
each of C2 lqi-hgo and lqi-kalman in the Monte-Carlo study's sea. check_bits.py swaps only the integrator's
library under this tree's loop functions; this one also covers a change in what is generated (e.g. the loop's
Jacobian gaining an output). Prints one SHA-256 of every array and scalar of every result per group and tree;
exit 1 when a group differs.

Usage: python bench/check_tree.py [--old rodasp] [--runs 20] [--sea 8] [--src-dir /tmp/tuvgen-check-tree]
"""
from __future__ import annotations

import argparse
import hashlib
import os
import subprocess
import sys
from pathlib import Path

from git_tree import export_tree

ROOT = Path(__file__).resolve().parent.parent


def fingerprints(runs: int, sea: int) -> list[str]:
    """'group hash' lines of this process's tree (sys.path: its bench/ and package)."""
    import numpy as np
    from check_bits import SEA, STILL, fingerprint

    from tuvgen import defaults
    from tuvgen.loop.engine import Simulator
    from tuvgen.loop.setup import setup
    from tuvgen.loop.simulate import simulate_batch
    from tuvgen.model.params import case
    rng, out = np.random.default_rng(24), []  # check_bits.py's deviations
    digest = lambda res: hashlib.sha256(fingerprint(res)).hexdigest()[:16]
    for cname, n, ctrl in STILL:
        ls = setup(case(cname), n, ctrl)
        signs, amp = rng.choice([-1.0, 1.0], (runs, 4)), rng.uniform(0.5, 8.0, (runs, 2))
        W0 = np.radians(signs * amp[:, [0, 0, 1, 1]])
        for label, kw in (("default", {}), ("study", {"rtol": defaults.MC_RTOL, "atol": defaults.MC_ATOL})):
            res = simulate_batch(Simulator(n, ctrl, **kw), ls, W0, ls.T_default, workers=1, on_slack="continue")
            out.append(f"still water {cname} {ctrl} n = {n}, {label} accuracy, {runs} runs: {digest(res)}")
    nom = case("C2")
    heaves = [SEA.heave(k) for k in range(1, sea + 1)]
    for ctrl in ("lqi-hgo", "lqi-kalman") if sea else ():
        ls = setup(nom, 1, ctrl, plant=nom.perturbed(current=SEA.current))
        sim = Simulator(1, ctrl, method=defaults.MC_METHOD, rtol=defaults.MC_RTOL, atol=defaults.MC_ATOL)
        res = simulate_batch(sim, ls, np.zeros((sea, 4)), 431.0, heave=heaves, workers=1)
        out.append(f"sea C2 {ctrl} n = 1, study accuracy, {sea} runs of 431 s: {digest(res)}")
    return out


def run_tree(root: Path, runs: int, sea: int) -> list[str]:
    """fingerprints() of the tree at root, in a process of its own (its package first on the path)."""
    env = dict(os.environ, PYTHONPATH=str(root))
    code = (f"import sys; sys.path[:0] = [{str(root)!r}, {str(root / 'bench')!r}, {str(ROOT / 'bench')!r}]\n"
            f"from check_tree import fingerprints\nprint('\\n'.join(fingerprints({runs}, {sea})))")
    done = subprocess.run([sys.executable, "-c", code], cwd=root, env=env, capture_output=True, text=True, check=False)
    if done.returncode:
        raise SystemExit(f"the tree at {root} failed:\n{done.stderr[-2000:]}")
    return done.stdout.strip().splitlines()


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--old", default="rodasp", help="the commit whose whole tree is the reference (default rodasp)")
    ap.add_argument("--runs", type=int, default=20, help="still-water runs per group (default 20)")
    ap.add_argument("--sea", type=int, default=8, help="sea runs per controller, 431 s each (default 8; 0: none)")
    ap.add_argument("--src-dir", default="/tmp/tuvgen-check-tree", help="where the earlier tree's files go")
    a = ap.parse_args(argv)
    old = export_tree(a.old, Path(a.src_dir))
    ref, mine = run_tree(old, a.runs, a.sea), run_tree(ROOT, a.runs, a.sea)
    print(f"`python bench/check_tree.py --old {a.old} --runs {a.runs} --sea {a.sea}`")
    bad = len(ref) != len(mine)
    for r, m in zip(ref, mine):
        same = r == m
        bad |= not same
        print(f"{m.rsplit(': ', 1)[0]}: {'bit for bit' if same else 'DIFFERENT'} ({r.rsplit(': ', 1)[1]} / "
              f"{m.rsplit(': ', 1)[1]})")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
