"""Write tests/data/zero_sea_reference.json: the generated model functions of the commit before the water
current and the tow-point heave entered the derivation (issue 15), evaluated at random states, so that
tests/test_current_heave.py can check the new code reproduces them with still water and a steady tow point.

Run at that commit (it reads that commit's generated code; the cross-flow distributed orders derived with
``python -m derive.emit --n 1 --n 2 --cable crossflow,distributed --out DIR``):

    PYTHONPATH=. python tests/data/zero_sea_reference.py --derived DIR

Values are stored as JSON floats (repr: read back exactly). p is the parameter vector of that commit
(the new entries are appended after it, so the old p is a prefix of the new one).
"""
from __future__ import annotations

import argparse
import json
import subprocess
from pathlib import Path

import casadi as ca
import numpy as np

from tuvgen.model import params

ROOT = Path(__file__).resolve().parents[2]
# function: (its arguments, its outputs kept)
FUNCTIONS = {"ode": ("xup", ["xdot"]), "output": ("xp", ["y"]), "tension": ("xup", ["T", "F_tow", "F_vehicle"]),
             "energy": ("xp", ["kinetic", "potential"]), "flow": ("xp", ["vx"]), "lie": ("xup", ["H", "G"]),
             "statics": ("xup", ["r", "T", "F_tow"])}
CASES = [(1, "dissertation,lumped"), (2, "dissertation,lumped"), (1, "crossflow,distributed"),
         (2, "crossflow,distributed")]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--derived", required=True, help="folder holding n{1,2}_crossflow_distributed/ of this commit")
    ap.add_argument("--out", default=str(Path(__file__).with_suffix(".json")))
    a = ap.parse_args()
    commit = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "HEAD"], capture_output=True, text=True,
                            check=True).stdout.strip()
    rng = np.random.default_rng(1515)
    p_c2 = params.case("C2").vector()
    out = {"about": ("the generated model functions of the commit below (before the water current and the tow-point "
                      "heave entered the derivation) at random states; written by tests/data/zero_sea_reference.py"),
           "commit": commit, "parameters": list(params.NAMES), "cases": []}
    for n, cable in CASES:
        d = (ROOT / "generated" / f"n{n}") if cable == "dissertation,lumped" else \
            Path(a.derived) / f"n{n}_{cable.replace(',', '_')}"
        f = {k: ca.Function.deserialize((d / "casadi" / f"tuv_n{n}_{k}.casadi").read_text()) for k in FUNCTIONS}
        points = []
        for _ in range(4):
            N = n + 1
            x = np.concatenate([rng.uniform(-1.3, -0.25, n), rng.uniform(-0.4, 0.4, 1), rng.uniform(-0.3, 0.3, N)])
            u = rng.uniform(-0.5, 0.5, 2)
            p = p_c2.copy()
            p[params.INDEX["v0dot"]] = rng.uniform(-0.5, 0.5)
            vals = {}
            for k, (args, outs) in FUNCTIONS.items():
                res = f[k](*((x, u, p) if args == "xup" else (x, p)))
                res = res if isinstance(res, (list, tuple)) else [res]
                for name, r in zip([f[k].name_out(i) for i in range(f[k].n_out())], res):
                    if name in outs:
                        vals[f"{k}.{name}"] = np.array(r).ravel().tolist()
            points.append({"x": x.tolist(), "u": u.tolist(), "p": p.tolist(), "values": vals})
        out["cases"].append({"n": n, "cable": cable, "points": points})
    Path(a.out).write_text(json.dumps(out, indent=1) + "\n")


if __name__ == "__main__":
    main()
