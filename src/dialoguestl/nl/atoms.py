"""The atom predictor: a phrase -> ranked atoms (plus ``none`` for filler) with
calibrated probabilities.

Features: the phrase's sentence embedding beside sparse word 1-2-gram and character
2-5-gram TF-IDF features (the n-grams keep "turn the light on" apart from "turn the light
off", which embeddings barely separate), into a multinomial logistic regression. The
fitted model is cached on disk, keyed by a hash of the training data and this code's
version, so later runs start fast.
"""

from __future__ import annotations

import hashlib
import json
import os
import pickle
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import scipy.sparse as sparse
import sklearn
from sklearn.feature_extraction.text import TfidfVectorizer
from sklearn.linear_model import LogisticRegression

from dialoguestl.nl.embedding import Embedder

NONE = "none"
MODEL_VERSION = "atoms-3"
EMBEDDING_WEIGHT = 2.0
C = 20.0
SEED = 0


def cache_dir() -> Path:
    return Path(os.environ.get("DIALOGUESTL_CACHE", Path.home() / ".cache" / "dialoguestl"))


@dataclass(frozen=True)
class Ranked:
    label: str
    probability: float


class AtomPredictor:
    def __init__(self, words: TfidfVectorizer, chars: TfidfVectorizer, model: LogisticRegression) -> None:
        self.words = words
        self.chars = chars
        self.model = model
        self.labels = [str(label) for label in model.classes_]
        self.extras: dict = {}  # facts derived from the same training data, cached with it

    @classmethod
    def fit(cls, examples: Mapping[str, Sequence[str]], embedder: Embedder) -> AtomPredictor:
        texts = [text for label in examples for text in examples[label]]
        labels = [label for label in examples for _ in examples[label]]
        words = TfidfVectorizer(analyzer="word", ngram_range=(1, 2), sublinear_tf=True, token_pattern=r"[^ ]+")
        chars = TfidfVectorizer(analyzer="char_wb", ngram_range=(2, 5), sublinear_tf=True)
        words.fit(texts)
        chars.fit(texts)
        model = LogisticRegression(C=C, max_iter=5000, random_state=SEED)
        model.fit(_features(words, chars, texts, embedder.embed(texts)), labels)
        return cls(words, chars, model)

    @classmethod
    def cached(
        cls, examples: Mapping[str, Sequence[str]], embedder: Embedder, extras: Callable[[], dict] = dict
    ) -> AtomPredictor:
        """The model for these examples from the disk cache, trained and stored if absent;
        ``extras()`` is computed once with it and cached beside it."""
        key = hashlib.sha256(
            json.dumps([MODEL_VERSION, sklearn.__version__, EMBEDDING_WEIGHT, C, examples], sort_keys=True).encode()
        ).hexdigest()[:20]
        path = cache_dir() / f"atoms-{key}.pickle"
        if path.exists():
            try:
                with path.open("rb") as file:
                    return pickle.load(file)
            except (OSError, pickle.UnpicklingError, EOFError, AttributeError):
                pass  # a stale or broken cache entry: train again
        predictor = cls.fit(examples, embedder)
        predictor.extras = extras()
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            temporary = path.with_suffix(f".{os.getpid()}.tmp")
            with temporary.open("wb") as file:
                pickle.dump(predictor, file)
            temporary.replace(path)
        except OSError:
            pass  # a read-only home: run without the cache
        return predictor

    def rank(self, texts: Sequence[str], embeddings: np.ndarray) -> list[list[Ranked]]:
        """For each text, every label from most to least probable."""
        if not texts:
            return []
        probabilities = self.model.predict_proba(_features(self.words, self.chars, texts, embeddings))
        out = []
        for row in probabilities:
            order = np.argsort(-row, kind="stable")
            out.append([Ranked(self.labels[k], float(row[k])) for k in order])
        return out


def _features(words: TfidfVectorizer, chars: TfidfVectorizer, texts: Sequence[str], embeddings: np.ndarray):
    dense = sparse.csr_matrix(np.asarray(embeddings, dtype=np.float64) * EMBEDDING_WEIGHT)
    return sparse.hstack([words.transform(texts), chars.transform(texts), dense], format="csr")
