"""Parametric STL candidates: systematic enumeration over the predicted literals and
operators, pruning by task order, and a prior from what the connectives say.

A candidate uses every literal exactly once. Literals have roles:

- *goals*, combined by the predicted binary operators in the paper's templates: a
  temporal operator wraps the whole, the right side of ``->`` and either side of ``&``;
  the left side of ``->`` and the right of ``U`` take literals, the left of ``U`` a
  conjunction of them. Widened for what people ask beyond the
  paper's tasks: a top-level ``&`` may split into parts each with its own ``F`` ("A and
  B, in any order": ``F a & F b``), a top-level ``U`` needs no ``F`` ("keep A until B":
  ``a U b``), and a goal to be kept a while once reached is ``G[0,k]`` of it ("sit down
  and stay seated": ``F(G[0,k] sitting)``);
- *constraints*, to hold throughout ("never touch the water", "always ..."): one ``G``
  over all of them beside the goals, ``F(goals) & G(!water & !wall)``; a constraint with a
  condition ("never A while B") is ``G(b -> !a)``. A negated task beside goals with no
  "never" may be read either way; as a constraint first.

Time bounds are parameters ``tau1, tau2, ...`` in pre-order, filled later. More than
MAX_ENUMERATED goals are not enumerated: their readings come from the connectives
directly (a chain of "then", a choice, both in any order).
"""

from __future__ import annotations

import itertools
from collections.abc import Iterator, Sequence
from dataclasses import dataclass

from dialoguestl.stl import (
    Always, And, Atom, Eventually, Formula, Implies, Interval, Not, Or, Param, Until, canonical, flattened,
)
from dialoguestl.stl.ast import map_children
from dialoguestl.stl.relations import RelationKind, Shape

COMMUTATIVE = {"&", "|"}
MAX_ENUMERATED = 4  # goals; past this the trees are too many and the connectives decide
# "never A while B", "if B, never A": B, the clause the connective opens, guards the
# constraint. The subordinate clause is the relation's first for these kinds, its second for
# "while" (see the language layer's roles). "A while avoiding B" has no guard: B itself is
# the constraint.
GUARDS = {RelationKind.IF: "first", RelationKind.ONCE: "first", RelationKind.AFTER: "first",
          RelationKind.WHILE: "second"}


@dataclass(frozen=True)
class Relation:
    """What a connective says about two literals (by index), in its own roles."""

    kind: RelationKind
    first: int
    second: int
    denied: bool = False  # "do not B until/before A" (kind before): also `!B U A`


@dataclass(frozen=True)
class Problem:
    literals: tuple[Formula, ...]
    operators: tuple[str, ...]  # binary operators, one fewer than literals
    relations: tuple[Relation, ...]
    allow_always: bool
    adverbs: int = 0
    negations: int = 0
    conditions: frozenset[int] = frozenset()  # literals that only stand left of '->'
    constraints: frozenset[int] = frozenset()  # literals to hold throughout ("never", "always")
    optional_constraints: frozenset[int] = frozenset()  # negated tasks beside goals: either role
    stays: frozenset[int] = frozenset()  # goals to keep a while once reached ("for 5 seconds")
    any_order: bool = False  # "in any order", "whichever first"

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
                        if op == "->" and lt[0] != "lit" or op == "U" and not _literals_and(lt):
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


def _literals_and(tree: tuple) -> bool:
    """A literal, or literals joined by ``&``: what may be kept until something ("leave the
    box shut and stay off the rug until you sit": ``(a & b) U c``)."""
    return tree[0] == "lit" or tree[0] == "&" and _literals_and(tree[1]) and _literals_and(tree[2])


class _Grammar:
    """The formulas of one tree skeleton over placeholders, with the wrappers each place
    allows."""

    def __init__(self, slots: Sequence[Formula], stays: frozenset[int], allow_always: bool) -> None:
        self.slots = slots
        self.stays = stays
        self.allow_always = allow_always

    def root(self, tree: tuple) -> Iterator[Formula]:
        for body in self.bodies(tree):
            yield Eventually(Interval(), body)
            if self.allow_always:
                yield Always(Interval(), body)
            if isinstance(body, Until):
                yield body  # "keep A until B": from the start, no F
        if tree[0] == "&":  # "A and B, in any order": each part its own F
            for left in self.parts(tree[1]):
                for right in self.parts(tree[2]):
                    yield And((left, right))

    def parts(self, tree: tuple) -> Iterator[Formula]:
        """A part of a split conjunction: an F of its own, or split further."""
        for body in self.bodies(tree):
            yield Eventually(Interval(), body)
        if tree[0] == "&":
            for left in self.parts(tree[1]):
                for right in self.parts(tree[2]):
                    yield And((left, right))

    def wrapped(self, tree: tuple, free: bool) -> Iterator[Formula]:
        for body in self.bodies(tree):
            yield body
            if free and not isinstance(body, Eventually):
                yield Eventually(Interval(), body)

    def bodies(self, tree: tuple) -> Iterator[Formula]:
        if tree[0] == "lit":
            if tree[1] in self.stays:
                yield Always(Interval(), self.slots[tree[1]])  # reached, then kept a while
            yield self.slots[tree[1]]
            return
        op, left, right = tree
        if op == "&":
            for a in self.wrapped(left, True):
                for b in self.wrapped(right, True):
                    yield And((a, b))
        elif op == "|":
            for a in self.wrapped(left, False):
                for b in self.wrapped(right, False):
                    yield Or((a, b))
        elif op == "->":
            for b in self.wrapped(right, True):
                yield Implies(self.slots[left[1]], b)
        elif op == "U":
            yield Until(Interval(), self._conjunction(left), self.slots[right[1]])

    def _conjunction(self, tree: tuple) -> Formula:
        if tree[0] == "lit":
            return self.slots[tree[1]]
        return And((self._conjunction(tree[1]), self._conjunction(tree[2])))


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
    found: dict[Formula, Candidate] = {}
    roles = [(problem.constraints, 0.0)]
    if problem.optional_constraints:  # "get the key without touching the stove": a constraint first
        roles.insert(0, (problem.constraints | problem.optional_constraints, CONSTRAINT_READING))
    for constraints, bonus in roles:
        for formula, n, score in _readings(problem, constraints):
            key = canonical(formula)
            if key not in found or found[key].prior < score + bonus:
                found[key] = Candidate(_parametrise(formula, [0]), n, score + bonus)
    return sorted(found.values(), key=lambda c: (-c.prior, c.size, str(c.formula)))


CONSTRAINT_READING = 1.0  # the prior a negated task gains as a constraint rather than a goal


def _readings(problem: Problem, constraints: frozenset[int]) -> Iterator[tuple[Formula, int, float]]:
    """(formula, size, prior) with the given literals as constraints, the rest goals."""
    slots = [placeholder(i) for i in range(len(problem.literals))]
    guards: dict[int, int] = {}  # constraint -> the literal that guards it ("never A while B")
    expressed = 0.0  # the relations between goals and constraints, said by putting them side by side
    for r in problem.relations:
        if (r.first in constraints) == (r.second in constraints):
            continue
        guard = r.first if GUARDS.get(r.kind) == "first" else r.second if GUARDS.get(r.kind) == "second" else None
        if guard is not None and guard not in constraints:
            guards.setdefault(r.second if guard == r.first else r.first, guard)
        else:
            expressed += max(_PRIORS.get(r.kind, {}).values(), default=0.0)
    shared = True  # "while you hold the key, never touch the stove or the sink": one guard for both
    while shared:
        shared = False
        for r in problem.relations:
            if r.kind in (RelationKind.OR, RelationKind.AND) and r.first in constraints and r.second in constraints:
                for a, b in ((r.first, r.second), (r.second, r.first)):
                    if a in guards and b not in guards:
                        guards[b], shared = guards[a], True
    goals = tuple(i for i in range(len(problem.literals)) if i not in constraints and i not in guards.values())
    bodies, guarded = [], {}
    for c in sorted(constraints):
        if c not in guards:
            bodies.append(slots[c])
        elif guards[c] not in guarded:
            guarded[guards[c]] = len(bodies)
            bodies.append([slots[c]])
        else:
            bodies[guarded[guards[c]]].append(slots[c])
    for guard, position in guarded.items():
        kept = bodies[position]
        bodies[position] = Implies(slots[guard], kept[0] if len(kept) == 1 else And(tuple(kept)))
    constraint = Always(Interval(), bodies[0] if len(bodies) == 1 else And(tuple(bodies))) if bodies else None
    if not goals:
        if constraint is not None:
            yield constraint, size(constraint) + problem.negations, 1.0
        return
    for formula, n in _goal_formulas(problem, goals, slots):
        score = prior(formula, problem) + expressed
        if constraint is None:
            yield formula, n, score
        else:
            yield And((formula, constraint)), n + size(constraint), score


def _goal_formulas(problem: Problem, goals: tuple[int, ...], slots: list[Formula]) -> Iterator[tuple[Formula, int]]:
    """The goals' formulas within the size bounds (the paper's, widened for kept goals and
    split conjunctions): enumerated trees, or for many goals the connectives' readings."""
    relations = [r for r in problem.relations if r.first in goals and r.second in goals]
    operators = _operators_among(problem, set(goals))
    negations = sum(isinstance(problem.literals[i], Not) for i in goals)
    n = len(goals)
    low = 2 * n - 1
    high = 2 * n + len(relations) + problem.adverbs + negations + 1 + len(problem.stays & set(goals)) + 1
    grammar = _Grammar(slots, problem.stays, problem.allow_always)
    if n > MAX_ENUMERATED:
        for formula in _connective_readings(problem, goals, slots):
            yield formula, size(formula) + negations
        return
    conditions = problem.conditions & set(goals)
    for variant in _operator_variants(operators, relations):
        for tree in _trees(goals, variant, conditions):
            for formula in grammar.root(tree):
                m = size(formula) + negations
                if not low <= m <= high:
                    continue
                if conditions and not _conditions_lead(formula, conditions):
                    continue
                yield formula, m
    for r in relations:  # "do not B until A": B kept off until A, from the start (beside the other goals)
        if r.denied and {r.first, r.second} <= set(goals):
            kept = Until(Interval(), Not(slots[r.second]), slots[r.first])
            others = tuple(Eventually(Interval(), slots[g]) for g in goals if g not in (r.first, r.second))
            formula = And((kept, *others)) if others else kept
            yield formula, size(formula) + negations


def _operator_variants(operators: list[str], relations: list[Relation]) -> Iterator[tuple[str, ...]]:
    """The operators as predicted, then with each ``U`` a "before" gave read as ``&`` too:
    "before you open the box, go to (6,3)" may keep the first until the second (the paper's
    reading) or only put it first (a sequence)."""
    yield tuple(operators)
    if not any(r.kind == RelationKind.BEFORE for r in relations):
        return
    untils = [i for i, op in enumerate(operators) if op == "U"]
    for count in range(1, len(untils) + 1):
        for chosen in itertools.combinations(untils, count):
            yield tuple("&" if i in chosen else op for i, op in enumerate(operators))


def _operators_among(problem: Problem, goals: set[int]) -> list[str]:
    """The binary operators of the relations between goals (an "else" brings two), padded
    with ``&`` to one fewer than the goals."""
    operators, position = [], 0
    for r in problem.relations:
        count = 2 if r.kind == RelationKind.ELSE else 1
        if r.first in goals and r.second in goals:
            operators += problem.operators[position: position + count]
        position += count
    if len(goals) == len(problem.literals):
        operators = list(problem.operators)
    operators = (operators + ["&"] * len(goals))[: max(len(goals) - 1, 0)]
    return operators


def _connective_readings(problem: Problem, goals: tuple[int, ...], slots: list[Formula]) -> Iterator[Formula]:
    """For many goals: the chain of them in the sentence's order (each later than the one
    before), the choice of one, and all of them in any order."""
    chain = slots[goals[-1]]
    for i in reversed(goals[:-1]):
        chain = And((slots[i], Eventually(Interval(), chain)))
    kinds = {r.kind for r in problem.relations}
    if kinds <= {RelationKind.OR, RelationKind.UNLESS} and kinds:
        yield Eventually(Interval(), Or(tuple(slots[i] for i in goals)))
    if problem.any_order:
        yield And(tuple(Eventually(Interval(), slots[i]) for i in goals))
    yield Eventually(Interval(), chain)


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
    for node in _nodes(formula):  # "not B until A": A comes first, B (if at all) after it
        if isinstance(node, Until) and node.left == Not(second) and node.right == first:
            return True
        if isinstance(node, Until) and node.left == Not(first) and node.right == second:
            return False
    # a literal said twice ("if the box is not open, ...; if it is open, close it"): any of
    # its places may be the one the order is about
    views = {_before(a, b) for a in temporal_depths(formula, first) for b in temporal_depths(formula, second)}
    return True if True in views else False if False in views else None


def _before(a: list[tuple[int, int]], b: list[tuple[int, int]]) -> bool | None:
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
    """Every (earlier, later) pair is forced by the formula, or has a constraint in it: a
    literal only under a top-level "always" holds throughout, before and after anything
    ("lamp on. stay off (2,2)": no order between the two)."""
    return unrespected(formula, order) is None


def unrespected(formula: Formula, order: Sequence[tuple[Formula, Formula]]) -> tuple[Formula, Formula] | None:
    """The first (earlier, later) pair the formula does not respect (see :func:`respects`)."""
    held = _held_throughout(formula)
    return next(((a, b) for a, b in order if precedes(formula, a, b) is not True and a not in held and b not in held),
                None)


def _held_throughout(formula: Formula) -> set[Formula]:
    """The literals that occur only in top-level "always" conjuncts."""
    parts = formula.args if isinstance(formula, And) else (formula,)
    inside = {n for part in parts if isinstance(part, Always) for n in _nodes(part)}
    outside = {n for part in parts if not isinstance(part, Always) for n in _nodes(part)}
    return inside - outside


def prior(formula: Formula, problem: Problem) -> float:
    """How well the formula's shape (over placeholders) fits what the connectives say."""
    formula = flattened(formula)  # "A, B and C in any order": F a & (F b & F c) is three parts side by side
    score = 0.0
    for relation in problem.relations:
        a, b = placeholder(relation.first), placeholder(relation.second)
        shape = _shape(formula, a, b)
        kind = RelationKind.ANY_ORDER if relation.kind == RelationKind.AND and problem.any_order else relation.kind
        score += _PRIORS.get(kind, {}).get(shape, 0.0)
    if problem.any_order:  # "in any order": a shape that puts any two of them in an order says more than was said
        present = [placeholder(i) for i in range(len(problem.literals))]
        score -= UNSAID_ORDER * sum(precedes(formula, a, b) is not None
                                    for n, a in enumerate(present) for b in present[n + 1:])
    kept = {node.arg for node in _nodes(formula) if isinstance(node, Always)}
    score += STAY * len(kept & {placeholder(i) for i in problem.stays})
    if problem.allow_always:
        score += 1.0 if isinstance(formula, Always) else 0.0
    elif isinstance(formula, (Eventually, Until)) or (
            isinstance(formula, And) and all(isinstance(a, Eventually) for a in formula.args)):
        score += 0.5  # a task to be done: an eventually, a top-level until, or parts each eventually
    return score


STAY = 0.8  # a goal the sentence says to keep ("for 5 seconds"), kept
UNSAID_ORDER = 0.5  # "in any order", and yet two of them ordered
# relation kind -> the shape the words mean -> score
_PRIORS = {
    RelationKind.THEN: {Shape.A_THEN_B: 2, Shape.A_THEN_KEEP_B: 2.2, Shape.AT_ONCE: 1},
    RelationKind.AFTER: {Shape.A_THEN_B: 2, Shape.A_THEN_KEEP_B: 2.2, Shape.AT_ONCE: 1},
    RelationKind.ONCE: {Shape.A_THEN_B: 2, Shape.A_THEN_KEEP_B: 2.2, Shape.IF_A_THEN_LATER_B: 1, Shape.AT_ONCE: 1},
    RelationKind.ANY_ORDER: {Shape.BOTH: 3, Shape.A_THEN_B: 1, Shape.B_THEN_A: 1, Shape.AT_ONCE: 1},
    RelationKind.AND: {Shape.A_THEN_B: 1.5, Shape.B_THEN_A: 1.5, Shape.AT_ONCE: 1.2, Shape.BOTH: 1.0},
    RelationKind.WHILE: {Shape.AT_ONCE: 2},
    RelationKind.BEFORE: {Shape.A_UNTIL_B: 2, Shape.A_UNTIL_B_FROM_START: 1.9, Shape.A_THEN_B: 1,
                          Shape.NOT_B_UNTIL_A: 2},  # (an eventual until is read first)
    RelationKind.UNTIL: {Shape.A_UNTIL_B: 2, Shape.A_UNTIL_B_FROM_START: 2.2, Shape.A_THEN_B: 1},
    RelationKind.IF: {Shape.IF_A_THEN_LATER_B: 2, Shape.IF_A_THEN_B: 1},
    RelationKind.ELSE: {Shape.IF_A_THEN_LATER_B: 2, Shape.IF_A_THEN_B: 1},
    RelationKind.OR: {Shape.EITHER: 2},
    RelationKind.UNLESS: {Shape.EITHER: 2},
}


def _kept_parts(formula: Formula) -> tuple[Formula, ...]:
    """What the left of an until keeps: itself, or each part of its conjunction."""
    return formula.args if isinstance(formula, And) else (formula,)


def _shape(formula: Formula, a: Formula, b: Formula) -> Shape | None:
    """How ``a`` and ``b`` are combined where they meet."""
    if isinstance(formula, Until) and a in _kept_parts(formula.left) and formula.right == b:
        return Shape.A_UNTIL_B_FROM_START  # from the start
    for node in _nodes(formula):
        match node:
            case Until(_, left, right) if a in _kept_parts(left) and right == b:
                return Shape.A_UNTIL_B
            case Until(_, left, right) if Not(b) in _kept_parts(left) and right == a:
                return Shape.NOT_B_UNTIL_A  # b kept off until a (from the start, or beside other goals)
            case Implies(left, right) if left == a and (right == b or right == Eventually(right.interval, b)
                                                           if isinstance(right, Eventually) else right == b):
                return Shape.IF_A_THEN_LATER_B if isinstance(right, Eventually) else "a->b"
            case Or(args) if a in args and b in args:
                return Shape.EITHER
            case And(args):
                if a in args and b in args:
                    return Shape.AT_ONCE
                if a in args and any(isinstance(x, Always) and x.arg == b for x in args):
                    return Shape.A_THEN_KEEP_B
                if a in args and any(isinstance(x, Eventually) and _contains(x, b) for x in args):
                    return Shape.A_THEN_B
                if b in args and any(isinstance(x, Eventually) and _contains(x, a) for x in args):
                    return Shape.B_THEN_A
                # (an until brings about what it waits for: "not B until A, and C" reaches A and C apart)
                if any(isinstance(x, (Eventually, Until)) and _contains(x, a) and not _contains(x, b) for x in args) \
                        and any(isinstance(y, (Eventually, Until)) and _contains(y, b) and not _contains(y, a)
                                for y in args):
                    return Shape.BOTH
                if any(isinstance(x, Implies) and _contains(x, a) and not _contains(x, b) for x in args) and any(
                        isinstance(y, Implies) and _contains(y, b) and not _contains(y, a) for y in args):
                    return Shape.AT_ONCE  # "do A when B, and C when D": the two conditionals side by side
    return None


def _nodes(formula: Formula) -> Iterator[Formula]:
    from dialoguestl.stl.ast import children

    yield formula
    for child in children(formula):
        yield from _nodes(child)


def _contains(formula: Formula, target: Formula) -> bool:
    return any(node == target for node in _nodes(formula))
