"""Beyond the dissertation: how the cable model converges in n, and MoorDyn as a peer (python -m tuvgen.cable).

For each plant order n of a cable option (tuvgen.model.loader.parse_cable; the study's default is the
cross-flow, distributed cable) at the vehicle's design depth: the equilibrium inputs u*, every segment angle,
the link tensions, the tow-point and vehicle-end forces; the depth the cable comes to with the inputs held
fixed (by default the dissertation's C2 design inputs, the n = 1 equilibrium of its own model, which its
controllers are designed around); and the observed order of convergence of each quantity from three
consecutive orders. The orders come from the generated code's static balance (``statics``), derived on demand
into the cache for the orders not committed (a source checkout with SymPy), and evaluated on the CasADi
virtual machine (STATICS_BACKEND): a Newton solve needs a few dozen evaluations, far less time than compiling
the static balance (about 35 s at n = 20); neither the dynamics nor their Jacobians are derived.

MoorDyn (``pip install moordyn``, the lumped-mass cable code of OpenFAST) builds the same cable (mass, displaced
volume, cross-flow drag coefficients of parameters.toml, nearly inextensible), towed as tuvgen tows it (the
tow point fixed, the water flowing past at v0: a uniform current), with tuvgen's vehicle-end force applied at its
free end, and is time-stepped to steady state; its shape and tensions are compared with tuvgen's.

Under a tow-point heave the two cables are driven kinematically at both ends: tuvgen's plant (vehicle and
cable) from its equilibrium with the tow point heaving (a tuvgen.sea.Heave), the vehicle under the registered
LQ state feedback, run as every closed loop is (tuvgen_heave_response), and MoorDyn's cable with both ends
coupled, its tow point on the same heave and its lower end moved by tuvgen's hinge displacement from MoorDyn's
own steady end position (moordyn_heave_response); compare_heave compares their tow tensions.

The modules, by concern: orders (one order's statics, the convergence study), moordyn_peer (MoorDyn's input
file, steady state and driven run), heave (the heave runs and their comparison), report (figure, tables and the
report's section). Their public names are this package's.

Units: SI and radians inside; keys in other units say so (``*_deg``). Positions (x, z) in the towing frame
X0 Z0 (x towards the towing direction, z down, origin at the tow point).
"""
from tuvgen.model.equilibrium import STATICS
from tuvgen.studies.cable.heave import (
    CONTROLLER,
    HEAVE,
    compare_heave,
    fundamental,
    heave_comparison,
    heave_lines,
    heave_of,
    heave_setup,
    tuvgen_heave_response,
)
from tuvgen.studies.cable.moordyn_peer import (
    MOORDYN,
    _current_profile,
    moordyn_available,
    moordyn_heave_response,
    moordyn_input,
    moordyn_steady_state,
)
from tuvgen.studies.cable.orders import (
    CHORD,
    DEFAULT_NS,
    QUANTITIES,
    STATICS_BACKEND,
    STUDY_CABLE,
    chord_angles,
    compare,
    convergence,
    observed_order,
    shape,
    solve_order,
)
from tuvgen.studies.cable.report import cable_section, comparison_lines, plot, table_lines

__all__ = ["CHORD", "CONTROLLER", "DEFAULT_NS", "HEAVE", "MOORDYN", "QUANTITIES", "STATICS", "STATICS_BACKEND",
           "STUDY_CABLE", "_current_profile", "cable_section", "chord_angles", "compare", "compare_heave",
           "comparison_lines", "convergence", "fundamental", "heave_comparison", "heave_lines", "heave_of",
           "heave_setup", "moordyn_available", "moordyn_heave_response", "moordyn_input", "moordyn_steady_state",
           "observed_order", "plot", "shape", "solve_order", "table_lines", "tuvgen_heave_response"]
