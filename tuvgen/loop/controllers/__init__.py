"""The registered controllers (one file each); tuvgen.loop.controllers.get(name) finds one."""
# registration order is the order tools list them in
from tuvgen.loop.controllers import lq_state  # noqa: F401,I001
from tuvgen.loop.controllers import lq_hgo  # noqa: F401
from tuvgen.loop.controllers import lqi_hgo  # noqa: F401
from tuvgen.loop.controllers import lqi_kalman  # noqa: F401
from tuvgen.loop.controllers import feedback_linearisation  # noqa: F401
from tuvgen.loop.controllers import gain_scheduled  # noqa: F401
from tuvgen.loop.controllers import prefiltered  # noqa: F401
from tuvgen.loop.controllers import nmpc  # noqa: F401
from tuvgen.loop.controllers.registry import LQ, LQI, REGISTRY, Controller, FeedbackLaw, get, names, register

__all__ = ["Controller", "FeedbackLaw", "LQ", "LQI", "REGISTRY", "get", "names", "register"]
