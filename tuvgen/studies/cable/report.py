"""The cable study on paper: the figure of the shapes, the convergence and MoorDyn tables, and the report's
section "Beyond the dissertation: the cable model" (cable_section)."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from tuvgen.model.loader import DEFAULT_CABLE
from tuvgen.model.params import Params
from tuvgen.studies.cable.heave import heave_comparison, heave_lines
from tuvgen.studies.cable.orders import CHORD, DEFAULT_NS, STUDY_CABLE, convergence


def plot(result: dict, fig=None):
    """The cable shapes (x, z) of every order over MoorDyn's, the whole cable and its lowest 30 m. Returns
    the Figure."""
    import matplotlib.pyplot as plt
    if fig is None:
        fig = plt.figure(figsize=(11, 4.8))
    ax1, ax2 = fig.subplots(1, 2)
    entries = [e for e in result["entries"] if e["success"]]
    cmap = plt.get_cmap("viridis")
    md = result.get("moordyn")
    for ax in (ax1, ax2):
        for i, e in enumerate(entries):
            p = np.asarray(e["nodes"])
            ax.plot(p[:, 0], p[:, 1], "-o", ms=2.5 if e["n"] <= 10 else 0, lw=1.1,
                    color=cmap(i / max(1, len(entries) - 1)), label=f"tuvgen n = {e['n']}")
        if md:
            p = np.asarray(md["nodes"])
            ax.plot(p[:, 0], p[:, 1], "k--", lw=1.4,
                    label=f"MoorDyn {md.get('moordyn', '')} ({md['segments']} segments, end force of n = "
                          f"{md['comparison']['n']})")
        ax.set(xlabel="x (towing direction) [m]", ylabel="depth z [m]")
        ax.grid(alpha=0.3)
    ax1.set_aspect("equal", adjustable="datalim")
    ax1.invert_yaxis()
    if entries:
        end = np.asarray(entries[-1]["nodes"])[-1]
        ax2.set_xlim(end[0] - 8, end[0] + 24)
        ax2.set_ylim(end[1] + 3, end[1] - 27)
        ax2.set_aspect("equal", adjustable="box")
    ax1.set_title(f"{result['params']}: cable {result['cable']}, shapes at depth {result['depth']:.3f} m")
    ax2.set_title("the lowest 30 m, near the vehicle")
    ax1.legend(fontsize=7)
    fig.tight_layout()
    return fig


def table_lines(result: dict) -> list[str]:
    """The convergence table (Markdown): one row per order."""
    o = lambda v: "-" if v is None else f"{v:.2f}"
    lines = [("| n | u1* [deg] | u2* [deg] | tow-point tension [N] | vehicle-end tension [N] | depth at fixed inputs [m] "
              "| top / bottom segment [deg] | order: u1*, tow tension, depth |"), "|---|---|---|---|---|---|---|---|"]
    for e in result["entries"]:
        if not e["success"]:
            lines.append(f"| {e['n']} | no equilibrium: {e['message']} | | | | | | |")
            continue
        fx = e["fixed_inputs"]
        r = e.get("order", {})
        lines.append(f"| {e['n']} | {e['u_deg'][0]:.4f} | {e['u_deg'][1]:.4f} | {e['tow_tension']:.1f} | "
                     f"{e['vehicle_tension']:.1f} | {fx['depth']:.3f}{'' if fx['success'] else ' (not converged)'} | "
                     f"{e['angles_deg'][0]:.2f} / {e['angles_deg'][-1]:.2f} | "
                     f"{o(r.get('u1'))}, {o(r.get('tow_tension'))}, {o(r.get('depth_fixed'))} |")
    x = result.get("extrapolated") or {}
    if x:
        f = lambda k, fmt: "-" if x.get(k) is None else format(x[k], fmt)
        lines.append(f"| extrapolated | {f('u1', '.4f')} | {f('u2', '.4f')} | {f('tow_tension', '.1f')} | "
                     f"{f('vehicle_tension', '.1f')} | {f('depth_fixed', '.3f')} | | |")
    return lines


def comparison_lines(result: dict) -> list[str]:
    md = result.get("moordyn")
    if not md:
        return ["MoorDyn was not run (pip install moordyn)."]
    c = md["comparison"]
    lines = [(f"MoorDyn {md.get('moordyn', '')}: {md['segments']} segments, EA = {md['EA']:.3g} N, time step "
              f"{md['dt']:.3g} s, steady after {md['t_sim']:.0f} s of simulated time "
              f"({'converged' if md['converged'] else 'NOT converged'}; {md['wall_s']:.1f} s), the vehicle-end force of "
              f"tuvgen's n = {c['n']} ({np.linalg.norm(md['end_force']):.1f} N) applied at the free end."), "",
             "| quantity | tuvgen | MoorDyn | difference |", "|---|---|---|---|"]
    if c.get("chord_angle_diff_deg") is not None:
        for k, (a, b, dd) in enumerate(zip(c["chord_angles_deg"], c["moordyn_chord_angles_deg"], c["chord_angle_diff_deg"])):
            lines.append(f"| chord {k * CHORD:g}-{(k + 1) * CHORD:g} m [deg] | {a:.2f} | {b:.2f} | {dd:+.2f} |")
    lines.append(f"| end depth [m] | {c['end_depth']:.3f} | {c['moordyn_end_depth']:.3f} | {c['end_depth_diff']:+.3f} |")
    lines.append(f"| tow-point tension [N] | {c['tow_tension']:.1f} | {c['moordyn_tow_tension']:.1f} | "
                 f"{100 * c['tow_tension_rel_diff']:+.2f} % |")
    lines.append(f"| vehicle-end tension [N] | {c['vehicle_tension']:.1f} | {c['moordyn_end_segment_tension']:.1f} "
                 f"(last segment) | |")
    return lines


def _summary(res: dict, ref: dict) -> str:
    """What the two tables say, in numbers."""
    def at(r, n):
        return next((e for e in r["entries"] if e["n"] == n and e["success"]), None)
    parts = []
    lim_d, lim_c = ref.get("extrapolated") or {}, res.get("extrapolated") or {}
    d5, c5 = at(ref, 5), at(res, 5)
    if d5 and lim_d.get("u1") is not None:
        parts.append(f"The dissertation's cable at n = 5 needs u1* = {d5['u_deg'][0]:.3f} deg, {lim_d['u1'] - d5['u_deg'][0]:+.3f} "
                     f"deg from its own n -> infinity limit ({lim_d['u1']:.3f} deg), and pulls the ship with "
                     f"{d5['tow_tension']:.0f} N (limit {lim_d['tow_tension']:.0f} N): first-order convergence.")
    fine = [e for e in res["entries"] if e["success"]]
    if fine and lim_c.get("u1") is not None:
        e = fine[-1]
        parts.append(f"The {res['cable']} cable converges at second order: at n = {e['n']} u1* = {e['u_deg'][0]:.3f} deg "
                     f"({e['u_deg'][0] - lim_c['u1']:+.4f} deg from its limit {lim_c['u1']:.3f} deg)"
                     + (f", at n = 5 {c5['u_deg'][0]:.3f} deg" if c5 else "") +
                     f"; its tow-point tension is {e['tow_tension']:.0f} N"
                     + (f", {d5['tow_tension'] / e['tow_tension']:.2f} times less than the dissertation's n = 5 model"
                        if d5 else "")
                     + f", and with the dissertation's design inputs held it settles at {e['fixed_inputs']['depth']:.2f} m "
                       f"instead of {res['depth']:.3f} m.")
    return " ".join(parts)


def cable_section(ex, out_dir, lines, *, params: Params | None = None, ns=DEFAULT_NS, cable: str = STUDY_CABLE) -> dict:
    """Append the Markdown section "Beyond the dissertation: the cable model" (the convergence table of `cable`
    and of the dissertation's cable, the figure cable_shapes.png in out_dir, the MoorDyn comparison) to
    `lines`; return its data (the two convergence studies, JSON-able). ex: an Executor whose results store
    the studies go through (or None). Orders not generated are derived on demand (a source checkout)."""
    import matplotlib.pyplot as plt

    from tuvgen.model.params import case
    p = params or case("C2")
    store = getattr(ex, "store", None)
    res = convergence(p, ns, cable, store=store)
    ref = convergence(p, ns, DEFAULT_CABLE, store=store, moordyn=False)
    out_dir = Path(out_dir)
    fig = plot(res)
    fig.savefig(out_dir / "cable_shapes.png", dpi=90)
    plt.close(fig)
    cmd = f"python -m tuvgen.cable --case {p.case or 'C2'} --n {','.join(map(str, ns))} --cable {cable}"
    lines += ["## Beyond the dissertation: the cable model", "",
              ("The dissertation lumps each segment's weight, drag and inertia at its lower node and applies the full "
               "drag (CD_c1 alpha^2 + CD_c2) V^2 along the flow. The cable options of `derive/` (`make derive N=... "
               "CABLE=crossflow,distributed`) replace them by the cross-flow (Morison) drag of MoorDyn and OrcaFlex "
               "and by loads integrated over each segment (two-point Gauss). Parameters (tuvgen/data/parameters.toml): "
               f"d_c = {p['d_c']:g} m (displaces B_c / g), Cd_n = {p['Cd_n']:g} (normal drag = CD_c2), Cd_t = "
               f"{p['Cd_t']:g} (axial drag = the dissertation's at alpha = 90 deg)."), "",
              (f"### Convergence in n ({p.label}, depth {res['depth']:.3f} m; depth at the fixed inputs "
               f"({res['inputs_deg'][0]:.4f}, {res['inputs_deg'][1]:.4f}) deg, the dissertation's design inputs)"), "",
              f"Cable {cable}:", "", *table_lines(res), "",
              f"The dissertation's cable ({DEFAULT_CABLE}):", "", *table_lines(ref), "",
              _summary(res, ref), "",
              "![cable shapes](cable_shapes.png)", "",
              "### MoorDyn as a peer", "", *comparison_lines(res), "",
              (f"`{cmd}` gives these numbers; tests/test_moordyn.py checks the comparison (every 20 m chord within "
               "1 deg, the end depth within 0.5 m, the tow tension within 5 %)."), ""]
    heave = heave_comparison(p, 20, cable, store=store)
    lines += ["### The tension response to a tow-point heave, against MoorDyn", "", *heave_lines(heave), "",
              "tests/test_moordyn.py checks it: mean and peak-to-peak within 5 %, phase within 10 deg.", ""]
    return {"cable": res, "dissertation": ref, "heave": heave}
