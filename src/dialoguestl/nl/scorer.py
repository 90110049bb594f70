"""The learned scorer of readings (:mod:`dialoguestl.nl.reading`): two multinomial
logistic regressions over the same kind of features as the atom predictor (word 1-3-gram
TF-IDF of the words around a mention beside the MiniLM embedding of the whole lifted
sentence), one for each mention's role and one for each link between two steps said one
after the other. A beam over their joint assignments gives readings, each a formula with
a probability; readings that make the same formula are one.

Trained on ``data/readings.json``: the roles and links of the development sentences
whose formulas are known (``python benchmarks/readings.py`` writes it from the bench
files, with each example's provenance, and measures the scorer by cross-validation). The
fitted model is cached on disk, keyed by a hash of those examples, as the atom
predictor's is; training takes seconds.
"""

from __future__ import annotations

import hashlib
import heapq
import itertools
import json
import math
import os
import pickle
from collections.abc import Sequence
from dataclasses import dataclass
from importlib import resources

import numpy as np
import scipy.sparse as sparse
import sklearn
from sklearn.feature_extraction.text import TfidfVectorizer
from sklearn.linear_model import LogisticRegression

from dialoguestl.domain import Domain
from dialoguestl.nl.atoms import cache_dir
from dialoguestl.nl.embedding import Embedder
from dialoguestl.nl.reading import Lifted, Link, Role, compose, step_mentions
from dialoguestl.stl import Formula, canonical

MODEL_VERSION = "readings-1"
SEED = 0
C = 10.0
EMBEDDING_WEIGHT = 1.0
BEAM = 16  # role assignments kept while the beam moves along the mentions
ROLES_EACH = 3  # roles tried for each mention, the likeliest first
LINKS_EACH = 3
FLOOR = 1e-6  # no reading is impossible outright: the demonstrations may want it


@dataclass(frozen=True)
class Reading:
    formula: Formula
    probability: float
    roles: tuple[Role, ...]
    links: tuple[Link, ...]
    odds: tuple[float, ...] = ()  # each mention's role, how likely the role head finds it alone


@dataclass(frozen=True)
class Example:
    """One labelled text: a mention's role, or a link between two steps."""

    text: str  # the whole lifted sentence, its mentions marked
    near: str  # the words around the mention, or between the two steps
    label: str


class _Head:
    """One classifier: TF-IDF of the near words, the embedding of the whole text."""

    def __init__(self, examples: Sequence[Example], embedder: Embedder) -> None:
        self.words = TfidfVectorizer(analyzer="word", ngram_range=(1, 3), sublinear_tf=True, token_pattern=r"[^ ]+")
        self.words.fit([e.near for e in examples])
        self.model = LogisticRegression(C=C, max_iter=5000, random_state=SEED)
        self.model.fit(self._features([e.near for e in examples], [e.text for e in examples], embedder),
                       [e.label for e in examples])
        self.labels = [str(label) for label in self.model.classes_]

    def _features(self, near: Sequence[str], texts: Sequence[str], embedder: Embedder):
        dense = sparse.csr_matrix(np.asarray(embedder.embed(list(texts)), dtype=np.float64) * EMBEDDING_WEIGHT)
        return sparse.hstack([self.words.transform(near), dense], format="csr")

    def probabilities(self, near: Sequence[str], texts: Sequence[str], embedder: Embedder) -> list[dict[str, float]]:
        if not near:
            return []
        rows = self.model.predict_proba(self._features(near, texts, embedder))
        return [{label: float(p) for label, p in zip(self.labels, row)} for row in rows]


class ReadingScorer:
    def __init__(self, roles: _Head, links: _Head) -> None:
        self.roles = roles
        self.links = links

    @classmethod
    def fit(cls, roles: Sequence[Example], links: Sequence[Example], embedder: Embedder) -> ReadingScorer:
        return cls(_Head(roles, embedder), _Head(links, embedder))

    @classmethod
    def shipped(cls, embedder: Embedder) -> ReadingScorer:
        """The scorer trained on ``data/readings.json``, from the disk cache if it is there."""
        data = json.loads(resources.files("dialoguestl.nl").joinpath("data/readings.json").read_text())
        roles = [Example(e["text"], e["near"], e["label"]) for e in data["roles"]]
        links = [Example(e["text"], e["near"], e["label"]) for e in data["links"]]
        key = hashlib.sha256(json.dumps([MODEL_VERSION, sklearn.__version__, C, EMBEDDING_WEIGHT,
                                         data["roles"], data["links"]], sort_keys=True).encode()).hexdigest()[:20]
        path = cache_dir() / f"readings-{key}.pickle"
        if path.exists():
            try:
                with path.open("rb") as file:
                    return pickle.load(file)
            except (OSError, pickle.UnpicklingError, EOFError, AttributeError):
                pass  # a stale or broken cache entry: train again
        scorer = cls.fit(roles, links, embedder)
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            temporary = path.with_suffix(f".{os.getpid()}.tmp")
            with temporary.open("wb") as file:
                pickle.dump(scorer, file)
            temporary.replace(path)
        except OSError:
            pass  # a read-only home: run without the cache
        return scorer

    def readings(self, lifted: Lifted, domain: Domain, embedder: Embedder, most: int = 8) -> list[Reading]:
        """The likeliest readings, best first, their probabilities summing to 1 over those found."""
        role_rows = self._role_rows(lifted, embedder)
        # the role assignments, by beam search along the mentions
        beam: list[tuple[float, tuple[Role, ...]]] = [(0.0, ())]
        for row in role_rows:
            ranked = sorted(row.items(), key=lambda item: -item[1])[:ROLES_EACH]
            beam = heapq.nlargest(BEAM, ((score + math.log(max(p, FLOOR)), (*roles, Role(label)))
                                         for score, roles in beam for label, p in ranked), key=lambda item: item[0])
        return self._composed(lifted, beam, role_rows, domain, embedder, most)

    def alternatives(self, lifted: Lifted, reading: Reading, mentions: Sequence[int], domain: Domain,
                     embedder: Embedder, most: int = 8) -> list[Reading]:
        """Readings that give each of ``mentions`` a part in the task, every other role as in
        ``reading``: each role of the task, however unlikely the role head finds it (the
        paper's beam: the next atom or operator when the first fails), best first."""
        role_rows = self._role_rows(lifted, embedder)
        parts = [role for role in Role if role not in (Role.NONE, Role.START, Role.PLACE)]
        beam = []
        for choice in itertools.product(parts, repeat=len(mentions)):
            roles = list(reading.roles)
            for m, role in zip(mentions, choice):
                roles[m] = role
            beam.append((sum(math.log(max(role_rows[m].get(role.value, 0.0), FLOOR)) for m, role in enumerate(roles)),
                         tuple(roles)))
        return self._composed(lifted, heapq.nlargest(BEAM, beam, key=lambda item: item[0]), role_rows, domain,
                              embedder, most)

    def _role_rows(self, lifted: Lifted, embedder: Embedder) -> list[dict[str, float]]:
        mentions = range(len(lifted.mentions))
        return self.roles.probabilities([lifted.window(m) for m in mentions], [lifted.focused(m) for m in mentions],
                                        embedder)

    def _composed(self, lifted: Lifted, beam: list[tuple[float, tuple[Role, ...]]], role_rows: list[dict[str, float]],
                  domain: Domain, embedder: Embedder, most: int) -> list[Reading]:
        """The formulas the role assignments make with the likeliest links between their
        steps, one reading for each formula, best first."""
        found: dict[Formula, list] = {}
        link_cache: dict[tuple[int, int], dict[str, float]] = {}
        for score, roles in beam:
            steps = step_mentions(roles)
            pairs = list(zip(steps, steps[1:]))
            wanted = [pair for pair in pairs if pair not in link_cache]
            for pair, row in zip(wanted, self.links.probabilities([lifted.between(*p) for p in wanted],
                                                                  [lifted.linked(*p) for p in wanted], embedder)):
                link_cache[pair] = row
            # a thing taken to a place and held there: both at once ("take the keg to the bay and hold it there")
            options = [[(Link.WITH.value, 1.0)] if pair in lifted.carried and roles[pair[0]] == roles[pair[1]] == Role.STEP
                       else sorted(link_cache[pair].items(), key=lambda item: -item[1])[:LINKS_EACH] for pair in pairs]
            for choice in itertools.product(*options):
                links = tuple(Link(label) for label, _ in choice)
                total = score + sum(math.log(max(p, FLOOR)) for _, p in choice)
                formula = compose(lifted, roles, links, domain)
                if formula is None:
                    continue
                key = canonical(formula)
                entry = found.setdefault(key, [0.0, formula, roles, links, -math.inf])
                entry[0] += math.exp(total)
                if total > entry[4]:  # the reading shown: the likeliest way to this formula
                    entry[1:] = [formula, roles, links, total]
        if not found:
            return []
        mass = sum(entry[0] for entry in found.values())
        ranked = sorted(found.values(), key=lambda entry: -entry[0])[:most]
        return [Reading(formula, probability / mass, roles, links,
                        tuple(row.get(role.value, 0.0) for row, role in zip(role_rows, roles)))
                for probability, formula, roles, links, _ in ranked]


def examples(lifted: Lifted, roles: Sequence[Role], links: Sequence[Link]) -> tuple[list[Example], list[Example]]:
    """The training examples one labelled sentence gives: a role for each mention, a link
    for each two steps said one after the other."""
    role_examples = [Example(lifted.focused(m), lifted.window(m), role.value) for m, role in enumerate(roles)]
    steps = step_mentions(roles)
    link_examples = [Example(lifted.linked(a, b), lifted.between(a, b), link.value)
                     for (a, b), link in zip(zip(steps, steps[1:]), links)]
    return role_examples, link_examples
