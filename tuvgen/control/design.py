"""Everything the linear design gives at one equilibrium: tuvgen.design(eq, ...); saved and loaded as a design
file (tuvgen.control.design_file): ``d.save(path)``, ``Design.load(path)``."""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from tuvgen import defaults
from tuvgen.control.hgo import BRUNOVSKY_A, BRUNOVSKY_C, hgo_gain
from tuvgen.control.kalman import kalman
from tuvgen.control.linearization import Linearization, linearize
from tuvgen.control.lq import lq, lqi, lqi_augment, lyapunov_P
from tuvgen.model.equilibrium import Equilibrium


@dataclass
class Design:
    """The designs at one equilibrium (n = 1 is the controller model); SI / rad throughout.

    K (2, nx) LQ gain; S its Riccati solution; P (nx, nx) Lyapunov matrix of A - BK; K_I (2, nx + 2)
    LQI gain; L (nx, 2) Kalman gain; Gamma (4, 2) high-gain-observer gain; eig_* sorted eigenvalues
    [1/s]; weights: the weights and observer constants it was made with (Q, R, Q_I, R_I, Q_l, R_l,
    eps, a1, a2)."""

    lin: Linearization
    K: np.ndarray
    S: np.ndarray
    P: np.ndarray
    K_I: np.ndarray
    L: np.ndarray
    Gamma: np.ndarray
    eig_A_BK: np.ndarray
    eig_A_LC: np.ndarray
    eig_AI_BKI: np.ndarray
    eig_hgo: np.ndarray
    weights: dict = field(default_factory=dict)
    u_limit_deg: float = defaults.WING_LIMIT_DEG
    requested_depth: float | None = None
    controllers: tuple = ("lq-state", "lq-hgo", "lqi-hgo", "lqi-kalman")

    @property
    def eq(self) -> Equilibrium:
        return self.lin.eq

    def inputs(self):
        """Its design inputs (tuvgen.control.design_file.DesignInputs)."""
        from tuvgen.control.design_file import DesignInputs
        w = {k: np.asarray(v).tolist() if np.ndim(v) else v for k, v in self.weights.items()}
        return DesignInputs.from_dict({**w, "u_limit_deg": self.u_limit_deg, "depth": self.requested_depth})

    @cached_property
    def digest(self) -> str:
        """16 hex digits identifying this design's content (vehicle, order, inputs, equilibrium, gains)."""
        from tuvgen.control.design_file import design_digest
        gains = {"A": self.lin.A, "B": self.lin.B, "C": self.lin.C, "K": self.K, "S": self.S, "P": self.P,
                 "K_I": self.K_I, "L": self.L, "Gamma": self.Gamma}
        return design_digest(self.eq.params.digest(), self.eq.n, self.inputs(), self.eq.depth, self.eq.x, self.eq.u,
                             gains, self.controllers)

    def saved(self):
        """This design as a tuvgen.control.design_file.SavedDesign (with provenance)."""
        from tuvgen.control.design_file import SavedDesign
        return SavedDesign.of(self, self.controllers)

    def save(self, path):
        """Write this design as a design file (JSON); returns its path."""
        return self.saved().save(path)

    @staticmethod
    def load(path):
        """Read a design file: a tuvgen.control.design_file.SavedDesign (pass it as design= to tuvgen.setup)."""
        from tuvgen.control.design_file import SavedDesign
        return SavedDesign.load(path)


def sorted_eigs(ev):
    """Eigenvalues of a matrix (or given ones) sorted by real, then imaginary part."""
    ev = np.asarray(ev)
    if ev.ndim == 2:
        ev = np.linalg.eigvals(ev)
    return ev[np.lexsort((ev.imag, ev.real))]


DESIGN_OPTIONS = ("Q", "R", "Q_I", "R_I", "Q_l", "R_l", "eps", "a1", "a2", "u_limit_deg", "requested_depth")


def design(eq: Equilibrium, *, controllers=None, cache: bool = True, **options) -> Design:
    """LQ, Lyapunov P, LQI, Kalman and high-gain-observer designs at eq (with eq.params).

    options (keywords, each optional): the weights Q (nx, nx), R (2, 2), Q_I (nx + 2, nx + 2), R_I (2, 2), Q_l,
    R_l (2, 2) (None: tuvgen.defaults'), the high-gain observer's eps, a1, a2 (defaults.HGO_*), and what is
    carried along: u_limit_deg (the loop's wing limit [deg], default defaults.WING_LIMIT_DEG), requested_depth
    (the depth asked for [m], None: the CEP); an unknown name is refused. controllers: the controllers it serves
    (default all four of the dissertation). cache: the Riccati and Lyapunov solutions (K, S, P, K_I, L) are kept
    in the cache folder keyed by their inputs' content (A, B, C, the weights) and the solver code (design_cache),
    so that a cached run neither solves them again nor imports SciPy; the gains read back are bit for bit the
    ones solved."""
    from tuvgen.control.design_file import SERVES_ALL
    from tuvgen.errors import ParameterError
    unknown = sorted(set(options) - set(DESIGN_OPTIONS))
    if unknown:
        raise ParameterError(f"design: unknown option(s) {', '.join(unknown)}; known: {', '.join(DESIGN_OPTIONS)}")
    opt = lambda k: options.get(k)
    eps = defaults.HGO_EPS if opt("eps") is None else opt("eps")
    a1 = defaults.HGO_ALPHA1 if opt("a1") is None else opt("a1")
    a2 = defaults.HGO_ALPHA2 if opt("a2") is None else opt("a2")
    u_limit_deg = defaults.WING_LIMIT_DEG if opt("u_limit_deg") is None else opt("u_limit_deg")
    requested_depth = opt("requested_depth")
    lin = linearize(eq)
    A, B, C = lin.A, lin.B, lin.C
    nx = A.shape[0]
    W = {"Q": defaults.Q(nx), "R": defaults.R(), "Q_I": defaults.Q_I(nx), "R_I": defaults.R_I(), "Q_l": defaults.Q_L(),
         "R_l": defaults.R_L()}
    W = {k: (v if opt(k) is None else np.asarray(opt(k), float)) for k, v in W.items()}
    G = hgo_gain(eps, a1, a2)
    from tuvgen.control import design_cache
    key = design_cache.key(A, B, C, W) if cache else None
    got = design_cache.read(key, nx) if key else None
    if got is None:
        got = _solve(A, B, C, W)
        if key:
            design_cache.write(key, got)
    K, S, P, K_I, L = got
    Acl = A - B @ K
    A_I, B_I = lqi_augment(A, B, C)
    return Design(
        lin=lin, K=K, S=S, P=P, K_I=K_I, L=L, Gamma=G,
        eig_A_BK=sorted_eigs(np.linalg.eigvals(Acl)),
        eig_A_LC=sorted_eigs(np.linalg.eigvals(A - L @ C)),
        eig_AI_BKI=sorted_eigs(np.linalg.eigvals(A_I - B_I @ K_I)),
        eig_hgo=sorted_eigs(np.linalg.eigvals(BRUNOVSKY_A - G @ BRUNOVSKY_C)),
        weights={**W, "eps": eps, "a1": a1, "a2": a2},
        u_limit_deg=float(u_limit_deg), requested_depth=None if requested_depth is None else float(requested_depth),
        controllers=tuple(controllers) if controllers else SERVES_ALL,
    )


def _solve(A, B, C, W) -> tuple:
    """(K, S, P, K_I, L): the LQ gain and its Riccati solution, the Lyapunov matrix of A - B K, the LQI gain and
    the Kalman gain (SciPy's solvers, imported here on first use)."""
    K, S = lq(A, B, W["Q"], W["R"])
    P = lyapunov_P(A - B @ K)
    K_I, _, _ = lqi(A, B, C, W["Q_I"], W["R_I"])
    L, _ = kalman(A, B, C, W["Q_l"], W["R_l"])
    return K, S, P, K_I, L
