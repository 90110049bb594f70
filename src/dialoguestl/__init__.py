"""DialogueSTL: from a sentence and a few demonstrations to a Signal Temporal Logic task."""

__version__ = "0.1.0"
