"""sympy.lambdify to mpmath, printed in each expression's own term order (issue 24: the warm suite's time).

lambdify's printer sorts the arguments of every sum and product before printing them (as_ordered_terms,
as_ordered_factors: canonical, for reading); for the hydrodynamic terms of n = 5 (~76 000 operations) that sort is
half of lambdify's ~4 s. Printed in the order SymPy holds them (order "none") the function is the same
expression, its sums added in another order (a rounding difference, 1e-15 relative at mpmath's 15 digits
against the tests' 1e-12).
"""
from __future__ import annotations

import sympy as sp
from sympy.printing.pycode import MpmathPrinter


def mp_lambdify(args, expr):
    """sp.lambdify(args, expr, "mpmath") with the printer's settings lambdify uses, terms in SymPy's order."""
    printer = MpmathPrinter({"fully_qualified_modules": False, "inline": True, "allow_unknown_functions": True,
                             "user_functions": {}, "order": "none"})
    return sp.lambdify(args, expr, "mpmath", printer=printer)
