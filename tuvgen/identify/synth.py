"""Synthetic records: a closed-loop tow simulated by tuvgen's own engine (its default Rosenbrock method, the compiled loop), as a
sea trial would record it. The fit replays the recorded wing angles through its own RK4 windows, so a record
made here checks the fit against an independent integrator of the same (or of a richer) model."""
from __future__ import annotations

import numpy as np

from tuvgen.identify.record import Record


def closed_loop_record(params, plant, n: int = 1, controller: str = "lqi-kalman", *, references=(), T: float = 30.0,
                       cable=None, name: str = "simulated", w0=(0.0, 0.0, 0.0, 0.0), heave=None) -> Record:
    """A record of the order-n `plant` (tuvgen.Params) under the nominal n = 1 `controller` designed for
    `params`, with LQI reference steps `references` [(t [s], depth [m], ramp [s])] exciting the wings, for T [s]
    (20 ms samples). w0: the initial deviation (rad, rad/s). heave: a tuvgen.sea heave of the tow point (the
    record then carries its z0 [m], as a ship's motion sensor would)."""
    from tuvgen.loop.engine import Simulator
    from tuvgen.loop.setup import build_schedule, setup
    from tuvgen.loop.simulate import simulate
    ls = setup(params, n, controller, plant=plant, cable=cable)
    sched = build_schedule(ls, (), references)
    sim = Simulator(n, controller, **({} if cable is None else {"cable": cable}))
    res = simulate(sim, ls, np.asarray(w0, float), T, schedule=sched, on_slack="continue", heave=heave)
    t = np.asarray(res.t, float)
    z0 = None if heave is None else np.asarray(heave.z0(t), float)
    return Record(t, np.asarray(res.u, float), np.asarray(res.y, float), z0=z0, name=name,
                  tension=np.asarray(res.tension, float)[:, 0])


def steps_around(depth: float, times, offsets) -> list:
    """Reference steps [(t, depth + offset, 0)] for closed_loop_record."""
    return [(float(t), float(depth + d), 0.0) for t, d in zip(times, offsets)]
