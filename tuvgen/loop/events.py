"""The adaptive engine's events of a run (Simulator.events), and the few batches' events a Simulator keeps.

The events are the segments of a run's schedule and the kinks of the loop's time dependence: the ends of the
towing-speed ramp (environment e) and of each segment's reference ramp (its controller data c). The integrator
restarts there, so that its error control does not step blindly across a jump in a derivative.
"""
from __future__ import annotations

import threading

import numpy as np

from tuvgen.loop.adaptive import Events
from tuvgen.loop.vectors import CONTROLLER_DATA, ENVIRONMENT


def loop_events(segments, e, T: float) -> tuple:
    """(times (k,) [s], controller data (k, nc), reset (k,)) of segments [(start time [s], c, reset?)] to T [s]
    under environment e: each segment's start and the kinks within it, in time order (a start before a kink)."""
    t1, t2 = (float(ENVIRONMENT.get(np.asarray(e, float), k)) for k in ("t1", "t2"))
    ramp = [t1, t2] if t2 > t1 else []
    out = [(float(t), np.asarray(c, float), bool(r), 0) for t, c, r in segments]
    for i, (t0, c, _) in enumerate(segments):
        t_next = segments[i + 1][0] if i + 1 < len(segments) else T
        t_r0, t_r1 = (float(CONTROLLER_DATA.get(np.asarray(c, float), k)) for k in ("t_r0", "t_r1"))
        kinks = ramp + ([t_r0, t_r1] if t_r1 > t_r0 else [])
        out += [(tk, np.asarray(c, float), False, 1) for tk in kinks if t0 + 1e-9 < tk < min(t_next, T) - 1e-9]
    out.sort(key=lambda v: (v[0], v[3]))
    return (np.array([v[0] for v in out]), np.array([v[1] for v in out]), np.array([v[2] for v in out]))


class KeptEvents:
    """A Simulator's events of its last KEPT batches: (adaptive.Events, their start times as a list for bisect)
    of (segments, e, T), derived once per batch (its runs share one segments list, e and T). More than one kept:
    two searches side by side interleave their batches' runs on one Simulator (with one kept, Table 5.1 derived
    them again at almost every run, ~60 us each)."""

    KEPT = 8

    def __init__(self, reset_range: tuple):
        self.reset_range = reset_range  # the states a segment's reset zeroes (Events.reset_range)
        self._kept: dict = {}  # id(segments) -> (segments, e's bytes, T, (Events, starts)); segments kept alive
        self._lock = threading.Lock()  # one thread at a time adds a batch's

    def get(self, segments, e, T: float) -> tuple:
        e_bytes = np.asarray(e, float).tobytes()  # the same bits: the same events (~4x cheaper than array_equal)
        got = self._kept.get(id(segments))
        if got is None or got[0] is not segments or got[1] != e_bytes or got[2] != T:
            ev = Events(*loop_events(segments, e, T), self.reset_range)
            with self._lock:
                while len(self._kept) >= self.KEPT:
                    self._kept.pop(next(iter(self._kept)))  # the oldest first
                got = self._kept[id(segments)] = (segments, e_bytes, T, (ev, ev.t.tolist()))
        return got[3]
