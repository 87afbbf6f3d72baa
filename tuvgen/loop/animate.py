"""A run as a picture of the motion: the cable and the vehicle in the vertical plane (simulate --animate)."""
from __future__ import annotations

import math
import shutil
from pathlib import Path

import numpy as np

from tuvgen.errors import ParameterError
from tuvgen.loop.geometry import cable_points, vehicle_outline

FORMATS = (".gif", ".mp4")
FRAMES = 150     # frames of a whole run: the animation shows the run in FRAMES / FPS seconds
FPS = 15
ZOOM = 4.0       # [m] half-width of the close-up of the vehicle


def ffmpeg() -> str | None:
    """An ffmpeg executable for mp4: on the PATH, or the one the imageio-ffmpeg package ships (None: neither)."""
    found = shutil.which("ffmpeg")
    if found:
        return found
    try:
        import imageio_ffmpeg
    except ImportError:
        return None
    return imageio_ffmpeg.get_ffmpeg_exe()


def check_animation_path(path) -> Path:
    """path as a Path, or a ParameterError naming what is wrong with it (format, or mp4 without ffmpeg)."""
    p = Path(path)
    if p.suffix.lower() not in FORMATS:
        raise ParameterError(f"animate {path}: the animation is written as .gif or .mp4, by its suffix",
                             field="animate")
    if p.suffix.lower() == ".mp4" and ffmpeg() is None:
        raise ParameterError(f"animate {path}: mp4 needs ffmpeg (on the PATH, or pip install imageio-ffmpeg); "
                             "or write a .gif", field="animate")
    return p


def animate_run(res, ls, path, *, heave=None, frames: int = FRAMES, fps: int = FPS, dpi: int = 72) -> Path:
    """Write the run res (a SimResult of setup ls) as an animation (GIF or MP4 by the suffix of path): the
    whole cable from the tow point (the ship's heave included) beside a close-up that follows the vehicle
    (its body from the tail wing to the point of its body lift, the cable's last link), with the time,
    depth and attitude. frames are spread evenly over the run (the speed-up is written on it). Returns path."""
    import matplotlib.pyplot as plt
    from matplotlib import animation
    path = check_animation_path(path)
    t = res.t
    if t.size < 2:
        raise ParameterError("an animation needs a run of at least two samples")
    idx = np.unique(np.linspace(0, t.size - 1, min(frames, t.size)).round().astype(int))
    z0 = heave.z0(t[idx]) if heave is not None else np.zeros(idx.size)
    pts = cable_points(ls.plant_params, res.x[idx], ls.n, z0)          # (F, n + 2, 2)
    body = vehicle_outline(ls.plant_params, res.x[idx], ls.n, z0)      # (F, 2, 2)
    speedup = (t[idx[-1]] - t[idx[0]]) / max(idx.size / fps, 1e-9)
    fig, (aw, az) = plt.subplots(1, 2, figsize=(10, 4.6), dpi=dpi, gridspec_kw={"width_ratios": [1.6, 1]})
    allx, allz = pts[..., 0], pts[..., 1]
    pad = 0.05 * max(np.ptp(allx), np.ptp(allz), 1.0)
    aw.set(xlim=(allx.min() - pad, allx.max() + pad), ylim=(allz.max() + pad, allz.min() - pad),
           xlabel="X along the tow [m]", ylabel="Z down [m]", title="cable and vehicle (tow point at the origin)",
           aspect="equal")
    az.set(xlabel="X [m]", ylabel="Z down [m]", title="close-up of the vehicle", aspect="equal")
    for a in (aw, az):
        a.grid(True, alpha=0.4)
    cable_w, = aw.plot([], [], "-o", color="C0", ms=3, lw=1.5)
    veh_w, = aw.plot([], [], "-", color="C3", lw=3)
    cable_z, = az.plot([], [], "-o", color="C0", ms=4, lw=1.5)
    veh_z, = az.plot([], [], "-", color="C3", lw=5)
    ship, = aw.plot([], [], "v", color="k", ms=8)
    label = aw.text(0.02, 0.03, "", transform=aw.transAxes, fontsize=8, family="monospace")
    fig.suptitle(f"{ls.design_params.label}, n = {ls.n}, {ls.controller.name}: {res.status.value} "
                 f"(x{speedup:.3g} real time)")
    fig.tight_layout()

    def draw(k):
        p, b = pts[k], body[k]
        cable_w.set_data(p[:-1, 0], p[:-1, 1])
        veh_w.set_data(b[:, 0], b[:, 1])
        ship.set_data([p[0, 0]], [p[0, 1]])
        cable_z.set_data(p[-3:-1, 0], p[-3:-1, 1])
        veh_z.set_data(b[:, 0], b[:, 1])
        c = p[-1]
        az.set_xlim(c[0] - ZOOM, c[0] + ZOOM)
        az.set_ylim(c[1] + ZOOM * 0.6, c[1] - ZOOM * 0.6)
        j = idx[k]
        label.set_text(f"t = {t[j]:7.2f} s  depth {res.y[j, 0]:7.3f} m  attitude {math.degrees(res.y[j, 1]):6.2f} deg")
        return cable_w, veh_w, ship, cable_z, veh_z, label

    # one draw per frame (FuncAnimation's save draws each frame three times): the canvas's pixels go to Pillow
    # for a GIF, to ffmpeg's pipe for an MP4
    if path.suffix.lower() == ".gif":
        from PIL import Image
        images = []
        for k in range(idx.size):
            draw(k)
            fig.canvas.draw()
            images.append(Image.fromarray(np.asarray(fig.canvas.buffer_rgba())[..., :3]).quantize(colors=64))
        images[0].save(path, save_all=True, append_images=images[1:], duration=round(1000 / fps), loop=0)
    else:
        plt.rcParams["animation.ffmpeg_path"] = ffmpeg()
        writer = animation.FFMpegWriter(fps=fps)
        with writer.saving(fig, str(path), dpi):
            for k in range(idx.size):
                draw(k)
                writer.grab_frame()
    plt.close(fig)
    return path
