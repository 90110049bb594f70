"""Language: sentence -> phrases, ranked atoms, operators, parameters."""

from dialoguestl.nl.normalize import InputError, normalize
from dialoguestl.nl.understand import (
    Adverb,
    AtomChoice,
    Clause,
    Connective,
    DomainLanguage,
    Slot,
    Understanding,
    language_for,
    understand,
)

__all__ = [
    "Adverb", "AtomChoice", "Clause", "Connective", "DomainLanguage", "InputError", "Slot", "Understanding",
    "language_for", "normalize", "understand",
]
