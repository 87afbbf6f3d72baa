"""MoorDyn as a peer (``pip install moordyn``, the lumped-mass cable code of OpenFAST): the same cable as tuvgen's
(mass, displaced volume, cross-flow drag coefficients of parameters.toml, nearly inextensible), towed as tuvgen
tows it (the tow point fixed, the water flowing past at v0: a uniform current), with tuvgen's vehicle-end force
applied at its free end and time-stepped to steady state (moordyn_steady_state); or with both ends coupled and
driven, its tow point on a heave and its lower end moved by tuvgen's hinge displacement from its own steady end
position (moordyn_heave_response).

Units: SI; positions (x, z) in the towing frame X0 Z0 (z down); MoorDyn's own axes have z up.
"""
from __future__ import annotations

import math
import os
import tempfile
import time
from contextlib import contextmanager
from pathlib import Path

import numpy as np

from tuvgen.errors import ModelError, ParameterError
from tuvgen.model.params import Params

MOORDYN = {"segments": 50, "EA": 1.0e7, "cfl": 0.1, "t_max": 900.0, "tol_end": 1e-4, "tol_tension": 1e-5}


def moordyn_available() -> bool:
    try:
        import moordyn  # noqa: F401
    except ImportError:
        return False
    return True


def moordyn_input(params: Params, F_end, end_guess, *, segments: int = MOORDYN["segments"], EA: float = MOORDYN["EA"],
                  cfl: float = MOORDYN["cfl"], tow_point: str = "Fixed", vehicle_end: str = "Free",
                  depth_of_water: float | None = None) -> str:
    """The MoorDyn v2 input file of tuvgen's cable (text). Towing frame: MoorDyn's x is X0, its z is up (-Z0);
    the tow point (point 1, `tow_point`: "Fixed" or "Coupled") at the origin, the vehicle end (point 2) at
    end_guess (x, z down) [m]: "Free" with the constant force F_end [N] (X0, Z0) applied, or "Coupled" (moved by
    the caller; F_end unused, None allowed); line type: diameter d_c, mass m_c, drag Cd_n (on d_c) and Cd_t
    (on pi d_c), added mass a_c as the coefficient a_c / (rho pi d_c^2/4) across and along the line, EA [N]
    (nearly inextensible), critical internal damping. The water flows past at -v0 (the uniform current of
    current_profile.txt beside the input file)."""
    if tow_point not in ("Fixed", "Coupled") or vehicle_end not in ("Free", "Coupled"):
        raise ParameterError(f"MoorDyn's tow point is Fixed or Coupled and its vehicle end Free or Coupled, got "
                             f"{tow_point!r} and {vehicle_end!r}")
    d, rho = params["d_c"], params["rho"]
    Ca = params["a_c"] / (rho * math.pi * d * d / 4)
    displaced = rho * math.pi * d * d / 4
    wd = depth_of_water or 10 * params["L"]
    xe, ze = float(end_guess[0]), -float(end_guess[1])
    fx, fz = (0.0, 0.0) if vehicle_end == "Coupled" else (float(F_end[0]), -float(F_end[1]))
    return f"""--------------------- MoorDyn Input File ------------------------------------
tuvgen cable ({params.label}): {params['L']:g} m, {params['m_c']:g} kg/m, displaced {displaced:.4g} kg/m, towed at {params['v0']:g} m/s
---------------------- LINE TYPES ----------------------------------------------------------------------
TypeName   Diam    Mass/m     EA     BA/-zeta    EI    Cd     Ca     CdAx    CaAx
(name)     (m)     (kg/m)     (N)    (N-s/-)     (N-m^2)  (-)    (-)    (-)     (-)
cable  {d!r}  {params['m_c']!r}  {EA!r}  -1.0  0  {params['Cd_n']!r}  {Ca!r}  {params['Cd_t']!r}  {Ca!r}
---------------------- POINTS ---------------------------------------
ID   Attachment  X       Y     Z      Mass   Volume  FX  FY  FZ  CdA    Ca
(#)   (word/ID) (m)     (m)   (m)    (kg)   (m^3)   (N) (N) (N) (m^2)  (-)
1     {tow_point}   0.0   0.0   0.0   0   0   0 0 0  0   0
2     {vehicle_end}  {xe!r}  0.0  {ze!r}  0   0  {fx!r} 0 {fz!r}  0   0
---------------------- LINES ----------------------------------------
ID   LineType   AttachA  AttachB  UnstrLen  NumSegs  LineOutputs
(#)   (name)     (ID)     (ID)      (m)       (-)      (-)
1     cable       1        2        {params['L']!r}        {segments}       -
---------------------- OPTIONS -----------------------------------------
0             writeLog
{params['g']!r}    g
{rho!r}    rho
{wd!r}    WtrDpth
1             Currents
1             ICgenDynamic
0.001         TmaxIC
1.0           CdScaleIC
{cfl!r}    CFL
---------------------- OUTPUTS -----------------------------------------
------------------------- need this line -------------------------------------
"""


def _current_profile(params: Params, wd: float) -> str:
    """MoorDyn's current profile: the water flowing past the towed cable at v0 - c(z) (the towing speed less
    the plant's steady current c(z) = c0 + c1 z, z down; MoorDyn's z is up), at the surface and at depth wd [m]
    (linear in z, so MoorDyn's linear interpolation between the two is exact)."""
    v0 = float(params["v0"])
    c = lambda z: float(params.values.get("c0", 0.0)) + float(params.values.get("c1", 0.0)) * z
    return ("--------------------- MoorDyn steady currents File ----------------------------------\n"
            "the water flows past the towed cable at the towing speed less the current\n"
            "z (m), ux (m/s), uy (m/s), uz (m/s)\n"
            f"{-wd!r} {-(v0 - c(wd))!r} 0 0\n0.0 {-(v0 - c(0.0))!r} 0 0\n")


@contextmanager
def _quiet_stdout():
    """MoorDyn writes its banner and progress to the process's stdout; keep them off ours (JSON)."""
    import sys
    sys.stdout.flush()
    try:
        fd = sys.stdout.fileno()
    except (AttributeError, ValueError, OSError):
        yield
        return
    saved = os.dup(fd)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, fd)
        yield
    finally:
        os.dup2(saved, fd)
        os.close(saved)
        os.close(devnull)


class _MoorDyn:
    """A MoorDyn system of tuvgen's cable (moordyn_input) in a temporary folder."""

    def __init__(self, params, F_end, end_guess, **kw):
        import moordyn
        self.md = moordyn
        self.tmp = tempfile.TemporaryDirectory(prefix="tuvgen-moordyn-")
        self.text = moordyn_input(params, F_end, end_guess, **kw)
        path = Path(self.tmp.name) / "cable.dat"
        path.write_text(self.text)
        (Path(self.tmp.name) / "current_profile.txt").write_text(_current_profile(params, kw.get("depth_of_water") or 10 * params["L"]))
        # the coupled points' positions (MoorDyn's axes, z up) in the order of their points: what step() moves
        self.x0 = ([0.0, 0.0, 0.0] if kw.get("tow_point", "Fixed") == "Coupled" else []) + (
            [float(end_guess[0]), 0.0, -float(end_guess[1])] if kw.get("vehicle_end", "Free") == "Coupled" else [])
        with _quiet_stdout():
            self.sys = moordyn.Create(str(path))
            moordyn.SetVerbosity(self.sys, moordyn.LEVEL_ERR)
            moordyn.Init(self.sys, self.x0, [0.0] * len(self.x0))
        self.line = moordyn.GetLine(self.sys, 1)
        self.N = moordyn.GetLineN(self.line)
        self.dt = _moordyn_dt(self.sys)
        self.t = 0.0

    def step(self, dt, x=None, v=None, quiet=True):
        """Advance dt [s]. x, v: the coupled points' positions at the start of the step and their velocities
        over it (MoorDyn's axes, z up; 3 entries a coupled point), which MoorDyn moves them by linearly.
        quiet=False: the caller keeps MoorDyn off stdout (_quiet_stdout around many steps)."""
        x = list(x) if x is not None else []
        v = list(v) if v is not None else []
        if quiet:
            with _quiet_stdout():
                self.md.Step(self.sys, x, v, self.t, dt)
        else:
            self.md.Step(self.sys, x, v, self.t, dt)
        self.t += dt

    def nodes(self) -> np.ndarray:
        """Node positions (N+1, 2), (x, z down) in X0 Z0."""
        r = np.array([self.md.GetLineNodePos(self.line, i) for i in range(self.N + 1)])
        return np.column_stack([r[:, 0], -r[:, 2]])

    def tow_force(self) -> np.ndarray:
        """The cable's pull on the tow point (X0, Z0) [N]: the net force on the line's node there (tension,
        its half segment's drag and weight), which the tow point holds."""
        f = np.array(self.md.GetLineNodeForce(self.line, 0))
        return np.array([f[0], -f[2]])

    def segment_tensions(self) -> np.ndarray:
        return np.array([np.linalg.norm(self.md.GetLineNodeTen(self.line, i)) for i in (0, self.N)])

    def close(self):
        with _quiet_stdout():
            self.md.Close(self.sys)
        self.tmp.cleanup()


def moordyn_steady_state(params: Params, F_vehicle, end_guess, *, segments: int = MOORDYN["segments"],
                         EA: float = MOORDYN["EA"], cfl: float = MOORDYN["cfl"], t_max: float = MOORDYN["t_max"],
                         tol_end: float = MOORDYN["tol_end"], tol_tension: float = MOORDYN["tol_tension"]) -> dict:
    """MoorDyn's steady state of tuvgen's cable with the vehicle-end force -F_vehicle (F_vehicle: the cable's
    force on the vehicle at the hinge, X0 Z0 [N], as the generated tension function gives it), by
    time-stepping (1 s at a time) until the end moves less than tol_end [m] and the tow-point force changes
    by less than tol_tension (relative) in 5 s. JSON-able dict: nodes, tow_tension, tow_force,
    end_segment_tension, t_sim, wall_s, converged, input (the input file's text)."""
    if not moordyn_available():
        raise ModelError("MoorDyn is not installed: pip install moordyn (it is in the test extra)")
    t0 = time.perf_counter()
    F_end = -np.asarray(F_vehicle, float)
    sim = _MoorDyn(params, F_end, end_guess, segments=segments, EA=EA, cfl=cfl)
    try:
        hist = []
        converged = False
        while sim.t < t_max:
            sim.step(1.0)
            hist.append((sim.nodes()[-1], sim.tow_force()))
            if len(hist) > 25:
                (e0, f0), (e1, f1) = hist[-6], hist[-1]
                if (np.linalg.norm(e1 - e0) < tol_end
                        and np.linalg.norm(f1 - f0) < tol_tension * np.linalg.norm(f1)):
                    converged = True
                    break
        nodes = sim.nodes()
        F_tow = sim.tow_force()
        T_ends = sim.segment_tensions()
        return {"nodes": nodes.tolist(), "tow_force": F_tow.tolist(), "tow_tension": float(np.linalg.norm(F_tow)),
                "tow_segment_tension": float(T_ends[0]), "end_segment_tension": float(T_ends[1]),
                "end_force": F_end.tolist(), "segments": segments, "EA": EA, "dt": sim.dt, "t_sim": sim.t,
                "wall_s": time.perf_counter() - t0, "converged": converged, "input": sim.text,
                "moordyn": _moordyn_version()}
    finally:
        sim.close()


def moordyn_heave_response(params: Params, steady: dict, motion: dict, *, settle_max: float = 300.0,
                           tol_end: float = MOORDYN["tol_end"], tol_tension: float = MOORDYN["tol_tension"]) -> dict:
    """MoorDyn's cable driven at both ends by `motion` (tuvgen_heave_response's: t (M,) [s], tow (M, 2) and
    hinge (M, 2) [m], X0 Z0, z down, t_sample (K,) [s]): its tow point (Coupled) follows motion's tow point;
    its vehicle end (Coupled) starts at its own steady position under tuvgen's end force (`steady`,
    moordyn_steady_state's result: the same segments and EA are used) and moves by the hinge's displacement
    from motion's first sample. Both ends held, the cable first settles (1 s steps, at most settle_max s, until
    the nodes move less than tol_end [m] and the tow force changes by less than tol_tension, relative, in
    5 s); then each interval of motion's t is one MoorDyn coupling step, over which MoorDyn moves the coupled
    points linearly (start position, mean velocity: the path is motion's, piecewise linear). MoorDyn's segment
    damping sees that mean velocity, so a tension read at the end of a step is off by about the damping
    times the end's acceleration times half the step: a phase error of the tension's fundamental of
    ~0.5 deg at 10 ms and < 0.1 deg at 2 ms (measured, C2 under a 1 m, 8 s heave).

    Returns: t (K,) [s] (motion's t_sample), tow_tension (K,) [N] (the net force of the line's tow node, as
    moordyn_steady_state's), tow_force (K, 2) [N] X0 Z0, end_start (2,) [m], settle_s, settled,
    coupling_step [s], wall_s."""
    if not moordyn_available():
        raise ModelError("MoorDyn is not installed: pip install moordyn (it is in the test extra)")
    t0 = time.perf_counter()
    tg = np.asarray(motion["t"], float)
    tow = np.asarray(motion["tow"], float)
    hinge = np.asarray(motion["hinge"], float)
    want = np.searchsorted(tg, np.asarray(motion["t_sample"], float))
    if np.any(want >= tg.size) or not np.allclose(tg[np.minimum(want, tg.size - 1)], motion["t_sample"]):
        raise ParameterError("motion's t_sample must be among its t")
    end = np.asarray(steady["nodes"][-1], float)
    # both coupled points along motion's t, MoorDyn's axes (z up), and their mean velocities between samples
    e = end + hinge - hinge[0]
    zero = np.zeros(tg.size)
    X = np.column_stack([tow[:, 0], zero, -tow[:, 1], e[:, 0], zero, -e[:, 1]])
    h = np.diff(tg)
    V = np.diff(X, axis=0) / h[:, None]
    if np.any(h <= 0):
        raise ParameterError("motion's t must increase")
    sim = _MoorDyn(params, None, end, segments=steady["segments"], EA=steady["EA"], cfl=MOORDYN["cfl"],
                   tow_point="Coupled", vehicle_end="Coupled")
    held = sim.x0
    if not np.allclose(X[0], held):
        sim.close()
        raise ParameterError("motion's tow point must start at the origin")
    try:
        hist, settled = [], False
        while sim.t < settle_max:
            sim.step(1.0, held, [0.0] * len(held))
            hist.append((sim.nodes(), sim.tow_force()))
            if len(hist) > 5:
                (n0, f0), (n1, f1) = hist[-6], hist[-1]
                if np.abs(n1 - n0).max() < tol_end and np.linalg.norm(f1 - f0) < tol_tension * np.linalg.norm(f1):
                    settled = True
                    break
        settle_s = sim.t
        F = np.empty((want.size, 2))
        j = 0
        if want[0] == 0:
            F[0], j = sim.tow_force(), 1
        Xl, Vl = X.tolist(), V.tolist()
        with _quiet_stdout():
            for k in range(1, tg.size):
                sim.step(h[k - 1], Xl[k - 1], Vl[k - 1], quiet=False)
                if j < want.size and want[j] == k:
                    F[j], j = sim.tow_force(), j + 1
        return {"t": tg[want], "tow_tension": np.linalg.norm(F, axis=1), "tow_force": F, "end_start": end,
                "settle_s": settle_s, "settled": settled, "coupling_step": float(h.max()),
                "wall_s": time.perf_counter() - t0}
    finally:
        sim.close()



def _moordyn_dt(system) -> float:
    """MoorDyn's time step [s] (moordyn.GetDt of 2.7.2 drops its value: ask the extension module)."""
    try:
        import cmoordyn
        return float(cmoordyn.get_dt(system))
    except (ImportError, AttributeError, TypeError):
        return float("nan")


def _moordyn_version() -> str:
    try:
        from importlib.metadata import version
        return version("moordyn")
    except Exception:  # noqa: BLE001 - a version string is informative only
        return "unknown"

