"""Candidates: PSTL enumeration, pruning, selection against demonstrations."""

from dialoguestl.synth.candidates import Candidate, Problem, Relation, enumerate_candidates, fill, precedes, respects
from dialoguestl.synth.select import Example, Examples, simplify

__all__ = [
    "Candidate", "Example", "Examples", "Problem", "Relation", "enumerate_candidates", "fill",
    "precedes", "respects", "simplify",
]
