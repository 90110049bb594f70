"""A deliberately naive evaluator, written straight from the definitions: the oracle."""

from __future__ import annotations

import math

from dialoguestl.stl.ast import Always, And, Atom, Bottom, Eventually, Implies, Not, Or, Top, Until


def robustness_at(formula, signals: dict[str, list[float]], t: int, n: int) -> float:
    def rho(f, t):
        match f:
            case Top():
                return math.inf
            case Bottom():
                return -math.inf
            case Atom():
                return float(signals[str(f)][t])
            case Not(arg):
                return -rho(arg, t)
            case And(args):
                return min(rho(a, t) for a in args)
            case Or(args):
                return max(rho(a, t) for a in args)
            case Implies(left, right):
                return max(-rho(left, t), rho(right, t))
            case Eventually(iv, arg):
                return max((rho(arg, s) for s in _window(t, iv, n)), default=-math.inf)
            case Always(iv, arg):
                return min((rho(arg, s) for s in _window(t, iv, n)), default=math.inf)
            case Until(iv, left, right):
                best = -math.inf
                for s in _window(t, iv, n):
                    before = min((rho(left, u) for u in range(t, s)), default=math.inf)
                    best = max(best, min(rho(right, s), before))
                return best
        raise TypeError(f)

    return rho(formula, t)


def holds_at(formula, signals: dict[str, list[float]], t: int, n: int) -> bool:
    def sat(f, t):
        match f:
            case Top():
                return True
            case Bottom():
                return False
            case Atom():
                return signals[str(f)][t] >= 0
            case Not(arg):
                return not sat(arg, t)
            case And(args):
                return all(sat(a, t) for a in args)
            case Or(args):
                return any(sat(a, t) for a in args)
            case Implies(left, right):
                return not sat(left, t) or sat(right, t)
            case Eventually(iv, arg):
                return any(sat(arg, s) for s in _window(t, iv, n))
            case Always(iv, arg):
                return all(sat(arg, s) for s in _window(t, iv, n))
            case Until(iv, left, right):
                return any(sat(right, s) and all(sat(left, u) for u in range(t, s)) for s in _window(t, iv, n))
        raise TypeError(f)

    return sat(formula, t)


def _window(t: int, interval, n: int) -> range:
    hi = n - 1 if interval.hi == math.inf else min(t + interval.hi, n - 1)
    return range(t + interval.lo, hi + 1)
