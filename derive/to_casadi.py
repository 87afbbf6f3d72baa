"""Translate SymPy expression trees into CasADi SX graphs.

A memoised walk over the SymPy tree: every distinct SymPy sub-expression becomes one SX node,
so the sharing SymPy already has (the same angle-of-attack or velocity sub-tree used by every
generalised force) survives as common sub-expressions in the generated C. This is cheaper and
more faithful than printing SymPy to code and parsing it back.
"""
from __future__ import annotations

import casadi as ca
import sympy as sp

_UNARY = {
    sp.sin: ca.sin, sp.cos: ca.cos, sp.tan: ca.tan, sp.atan: ca.atan, sp.asin: ca.asin,
    sp.acos: ca.acos, sp.exp: ca.exp, sp.log: ca.log, sp.sqrt: ca.sqrt, sp.Abs: ca.fabs,
    sp.tanh: ca.tanh, sp.sign: ca.sign,
}


class SympyToCasadi:
    """Convert SymPy expressions to CasADi SX given a symbol map {sympy.Symbol: SX scalar}."""

    def __init__(self, symbols: dict):
        self.cache = dict(symbols)

    def bind(self, symbols: dict) -> None:
        """Give more symbols their CasADi values (e.g. the accelerations once E qdd = rhs is solved),
        keeping every sub-expression already translated."""
        self.cache.update(symbols)

    def __call__(self, expr):
        return self.convert(sp.sympify(expr))

    def matrix(self, M) -> ca.SX:
        M = sp.Matrix(M)
        out = ca.SX(M.rows, M.cols)
        for i in range(M.rows):
            for j in range(M.cols):
                out[i, j] = self.convert(M[i, j])
        return out

    def convert(self, e):
        # iterative post-order walk (recursion depth would overflow on n = 20 trees)
        cache = self.cache
        if e in cache:
            return cache[e]
        stack = [(e, False)]
        while stack:
            node, ready = stack.pop()
            if node in cache:
                continue
            if node.is_Number or node is sp.pi or node is sp.E:
                cache[node] = ca.SX(float(node))
                continue
            if node.is_Symbol:
                raise KeyError(f"free symbol {node} has no CasADi counterpart")
            if not ready:
                stack.append((node, True))
                stack.extend((a, False) for a in node.args if a not in cache)
                continue
            args = [cache[a] for a in node.args]
            cache[node] = self._apply(node, args)
        return cache[e]

    @staticmethod
    def _apply(node, args):
        if node.is_Add:
            acc = args[0]
            for a in args[1:]:
                acc = acc + a
            return acc
        if node.is_Mul:
            acc = args[0]
            for a in args[1:]:
                acc = acc * a
            return acc
        if node.is_Pow:
            base, ex = args
            e = node.args[1]
            if e.is_Integer:
                k = int(e)
                if k == 2:
                    return base * base
                if k == -1:
                    return 1 / base
                if k == -2:
                    return 1 / (base * base)
                return ca.power(base, float(k))  # casadi prints integer powers as casadi_sq / pow
            if e == sp.Rational(1, 2):
                return ca.sqrt(base)
            if e == sp.Rational(-1, 2):
                return 1 / ca.sqrt(base)
            return ca.power(base, ex)
        f = type(node)
        if f is sp.Min or f is sp.Max:
            op = ca.fmin if f is sp.Min else ca.fmax
            acc = args[0]
            for a in args[1:]:
                acc = op(acc, a)
            return acc
        if f in _UNARY:
            return _UNARY[f](args[0])
        if f is sp.atan2:
            return ca.atan2(args[0], args[1])
        raise TypeError(f"no CasADi translation for {f.__name__}: {node}")
