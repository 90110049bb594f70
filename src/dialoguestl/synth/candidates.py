"""Parametric STL candidates: systematic enumeration over the predicted literals and
operators, pruning by task order, and a prior from what the connectives say.

A candidate uses every literal exactly once and the predicted binary operators; ``F``
is always available, ``G`` where an adverb or a lone negated task asks for it. Its time
bounds are parameters ``tau1, tau2, ...`` in pre-order, filled later. The grammar
follows the paper's templates: a temporal operator wraps the whole formula, the right
side of ``->`` and either side of ``&``; ``U`` and the left side of ``->`` take literals.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterator, Sequence
from dataclasses import dataclass

from dialoguestl.stl import Always, And, Atom, Eventually, Formula, Implies, Interval, Not, Or, Param, Until, canonical
from dialoguestl.stl.ast import map_children

COMMUTATIVE = {"&", "|"}


@dataclass(frozen=True)
class Relation:
    """What a connective says about two literals (by index), in its own roles."""

    kind: str  # and, then, before, after, once, if, else, or, until, unless, while
    first: int
    second: int


@dataclass(frozen=True)
class Problem:
    literals: tuple[Formula, ...]
    operators: tuple[str, ...]  # binary operators, one fewer than literals
    relations: tuple[Relation, ...]
    allow_always: bool
    adverbs: int = 0
    negations: int = 0
    conditions: frozenset[int] = frozenset()  # literals that only stand left of '->'

    @property
    def size_bounds(self) -> tuple[int, int]:
        """The paper's bounds: l = 2n-1, u = 2n + #connectives + #adverbs (+ negations)."""
        n = len(self.literals)
        return 2 * n - 1, 2 * n + len(self.relations) + self.adverbs + self.negations + 1


@dataclass(frozen=True)
class Candidate:
    formula: Formula  # parametric: bounds are Params
    size: int
    prior: float


def size(formula: Formula) -> int:
    from dialoguestl.stl.ast import children

    return 1 + sum(size(child) for child in children(formula))


# Tree skeletons: ("lit", i) or (op, left, right).
def _trees(indices: tuple[int, ...], operators: tuple[str, ...], conditions: frozenset[int]) -> Iterator[tuple]:
    if len(indices) == 1:
        yield ("lit", indices[0])
        return
    seen = set()
    for op_position, op in enumerate(operators):
        rest = operators[:op_position] + operators[op_position + 1 :]
        for k in range(1, len(indices)):
            for left in itertools.combinations(indices, k):
                right = tuple(i for i in indices if i not in left)
                if op in COMMUTATIVE and left > right:
                    continue
                for left_ops in set(itertools.combinations(sorted(rest), k - 1)):
                    right_ops = list(sorted(rest))
                    for o in left_ops:
                        right_ops.remove(o)
                    for lt in _trees(left, left_ops, conditions):
                        if op in ("->", "U") and lt[0] != "lit":
                            continue
                        if op == "->" and conditions and lt[1] not in conditions:
                            continue
                        for rt in _trees(right, tuple(right_ops), conditions):
                            if op == "U" and rt[0] != "lit":
                                continue
                            key = (op, lt, rt)
                            if key not in seen:
                                seen.add(key)
                                yield key


def _wrapped(tree: tuple, literals: Sequence[Formula], slot: str) -> Iterator[Formula]:
    """Formulas for a skeleton; ``slot`` says which temporal wrappers this place allows."""
    for body in _bodies(tree, literals):
        if slot == "root":
            yield Eventually(Interval(), body)
            yield Always(Interval(), body)
        elif slot == "free":
            yield body
            if not isinstance(body, Eventually):
                yield Eventually(Interval(), body)
        else:
            yield body


def _bodies(tree: tuple, literals: Sequence[Formula]) -> Iterator[Formula]:
    if tree[0] == "lit":
        yield literals[tree[1]]
        return
    op, left, right = tree
    if op == "&":
        for a in _wrapped(left, literals, "free"):
            for b in _wrapped(right, literals, "free"):
                yield And((a, b))
    elif op == "|":
        for a in _wrapped(left, literals, "none"):
            for b in _wrapped(right, literals, "none"):
                yield Or((a, b))
    elif op == "->":
        for b in _wrapped(right, literals, "free"):
            yield Implies(literals[left[1]], b)
    elif op == "U":
        yield Until(Interval(), literals[left[1]], literals[right[1]])


def _parametrise(formula: Formula, counter: list[int]) -> Formula:
    def bound() -> Interval:
        counter[0] += 1
        return Interval(0, Param(f"tau{counter[0]}"))

    match formula:
        case Eventually(_, arg):
            interval = bound()
            return Eventually(interval, _parametrise(arg, counter))
        case Always(_, arg):
            interval = bound()
            return Always(interval, _parametrise(arg, counter))
        case Until(_, left, right):
            interval = bound()
            return Until(interval, _parametrise(left, counter), _parametrise(right, counter))
        case And(args):
            return And(tuple(_parametrise(a, counter) for a in args))
        case Or(args):
            return Or(tuple(_parametrise(a, counter) for a in args))
        case Implies(left, right):
            return Implies(_parametrise(left, counter), _parametrise(right, counter))
    return formula


def placeholder(index: int) -> Atom:
    """Literal ``index`` while enumerating: literals may coincide, placeholders never do."""
    return Atom(f"L{index}")


def enumerate_candidates(problem: Problem) -> list[Candidate]:
    """Every candidate within the size bounds, best prior first, then smallest, one per
    canonical form. Candidates are over placeholders ``L0, L1, ...``: see :func:`fill`."""
    low, high = problem.size_bounds
    indices = tuple(range(len(problem.literals)))
    slots = [placeholder(i) for i in indices]
    found: dict[Formula, Candidate] = {}
    for tree in _trees(indices, tuple(problem.operators), problem.conditions):
        for formula in _wrapped(tree, slots, "root"):
            if isinstance(formula, Always) and not problem.allow_always:
                continue
            n = size(formula) + problem.negations
            if not low <= n <= high:
                continue
            if problem.conditions and not _conditions_lead(formula, problem.conditions):
                continue
            key = canonical(formula)
            if key in found:
                continue
            found[key] = Candidate(_parametrise(formula, [0]), n, prior(formula, problem))
    return sorted(found.values(), key=lambda c: (-c.prior, c.size, str(c.formula)))


def fill(formula: Formula, literals: Sequence[Formula]) -> Formula:
    """Put the real literals in place of the placeholders."""
    if isinstance(formula, Atom) and not formula.args and formula.name[:1] == "L" and formula.name[1:].isdigit():
        return literals[int(formula.name[1:])]
    return map_children(formula, lambda child: fill(child, literals))


def _conditions_lead(formula: Formula, conditions: frozenset[int]) -> bool:
    """Each condition literal stands left of an implication."""
    lefts = {node.left for node in _nodes(formula) if isinstance(node, Implies)}
    return all(placeholder(i) in lefts for i in conditions)


def temporal_depths(formula: Formula, target: Formula) -> list[list[tuple[int, int]]]:
    """For each occurrence of ``target``: the path as (node id, temporal depth) pairs."""
    paths: list[list[tuple[int, int]]] = []

    def walk(node: Formula, path: list[tuple[int, int]], depth: int) -> None:
        here = path + [(id(node), depth)]
        if node == target:
            paths.append(here)
            return
        match node:
            case Eventually(_, arg) | Always(_, arg):
                walk(arg, here, depth + 1)
            case Until(_, left, right):
                walk(left, here, depth)
                walk(right, here, depth + 1)
            case Not(arg):
                walk(arg, here, depth)
            case And(args) | Or(args):
                for arg in args:
                    walk(arg, here, depth)
            case Implies(left, right):
                walk(left, here, depth)
                walk(right, here, depth)

    walk(formula, [], 0)
    return paths


def precedes(formula: Formula, first: Formula, second: Formula) -> bool | None:
    """True if ``formula`` forces ``first`` before ``second`` (``second`` sits deeper in
    time below their common ancestor), False if the other way, None if neither."""
    a_paths, b_paths = temporal_depths(formula, first), temporal_depths(formula, second)
    if not a_paths or not b_paths:
        return None
    a, b = a_paths[0], b_paths[0]
    common = 0
    while common < min(len(a), len(b)) and a[common][0] == b[common][0]:
        common += 1
    base = a[common - 1][1] if common else 0
    da, db = a[-1][1] - base, b[-1][1] - base
    if da < db:
        return True
    if db < da:
        return False
    return None


def respects(formula: Formula, order: Sequence[tuple[Formula, Formula]]) -> bool:
    """Every (earlier, later) pair is forced by the formula."""
    return all(precedes(formula, a, b) is True for a, b in order)


def prior(formula: Formula, problem: Problem) -> float:
    """How well the formula's shape (over placeholders) fits what the connectives say."""
    score = 0.0
    for relation in problem.relations:
        a, b = placeholder(relation.first), placeholder(relation.second)
        shape = _shape(formula, a, b)
        score += _PRIORS.get(relation.kind, {}).get(shape, 0.0)
    if problem.allow_always:
        score += 1.0 if isinstance(formula, Always) else 0.0
    elif isinstance(formula, Eventually):
        score += 0.5
    return score


# relation kind -> the shape the words mean -> score
_PRIORS = {
    "then": {"a&Fb": 2, "a&b": 1},
    "after": {"a&Fb": 2, "a&b": 1},
    "once": {"a&Fb": 2, "a->Fb": 1, "a&b": 1},
    "and": {"a&Fb": 1.5, "b&Fa": 1.5, "a&b": 1.2},
    "while": {"a&b": 2},
    "before": {"aUb": 2, "a&Fb": 1},
    "until": {"aUb": 2, "a&Fb": 1},
    "if": {"a->Fb": 2, "a->b": 1},
    "else": {"a->Fb": 2, "a->b": 1},
    "or": {"a|b": 2},
    "unless": {"a|b": 2},
}


def _shape(formula: Formula, a: Formula, b: Formula) -> str | None:
    """How ``a`` and ``b`` are combined where they meet."""
    for node in _nodes(formula):
        match node:
            case Until(_, left, right) if left == a and right == b:
                return "aUb"
            case Implies(left, right) if left == a and (right == b or right == Eventually(right.interval, b)
                                                           if isinstance(right, Eventually) else right == b):
                return "a->Fb" if isinstance(right, Eventually) else "a->b"
            case Or(args) if a in args and b in args:
                return "a|b"
            case And(args):
                if a in args and b in args:
                    return "a&b"
                if a in args and any(isinstance(x, Eventually) and _contains(x, b) for x in args):
                    return "a&Fb"
                if b in args and any(isinstance(x, Eventually) and _contains(x, a) for x in args):
                    return "b&Fa"
    return None


def _nodes(formula: Formula) -> Iterator[Formula]:
    from dialoguestl.stl.ast import children

    yield formula
    for child in children(formula):
        yield from _nodes(child)


def _contains(formula: Formula, target: Formula) -> bool:
    return any(node == target for node in _nodes(formula))
