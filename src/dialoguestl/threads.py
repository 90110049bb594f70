"""How many CPU threads PyTorch may use in this process: one measured default, set from
the environment or the command line, never fixed in a layer.

PyTorch's thread count is one number per process, shared by everything in it (the
sentence embedder, DQN training, the web server's training jobs), so it is decided once
here. ``DIALOGUESTL_THREADS`` (``dialoguestl --threads N`` sets it) decides it; else
``OMP_NUM_THREADS``, PyTorch's own setting, if set; else ``DEFAULT``.

``DEFAULT`` is 1, measured by ``benchmarks/threads.py`` on this project's 2-core machine:
with one thread a sentence and a training run both take less wall time than with two as
soon as anything else competes for the cores (a second process, or the web server's other
job), and training keeps its results per seed (floating-point order depends on the count).
"""

from __future__ import annotations

import os

DEFAULT = 1
VARIABLE = "DIALOGUESTL_THREADS"


class ThreadsError(ValueError):
    """A thread count that is not a whole number from 1 to the machine's cores, named."""


def torch_threads() -> int:
    """The thread count this process should give PyTorch."""
    for name in (VARIABLE, "OMP_NUM_THREADS"):
        text = os.environ.get(name, "").strip()
        if text:
            if not text.isascii() or not text.isdigit() or not 1 <= int(text) <= 4 * (os.cpu_count() or 1):
                raise ThreadsError(f"{name}={text!r}: expected a whole number of threads from 1 to "
                                   f"{4 * (os.cpu_count() or 1)}")
            return int(text)
    return DEFAULT


def use_torch_threads() -> int:
    """Give PyTorch its thread count (imports it); returns the count."""
    import torch

    count = torch_threads()
    if torch.get_num_threads() != count:
        torch.set_num_threads(count)
    return count


def parallel_jobs() -> int:
    """How many PyTorch jobs (trainings) may run side by side: one per share of the cores."""
    return max(1, (os.cpu_count() or 1) // torch_threads())
