"""Pictures of learning: the learning curve, and the policy's path on the world."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def learning_curve(points: list[tuple[int, float, float]], path: str | Path, title: str) -> None:
    """Greedy success rate and robustness against training episodes."""
    figure, left = plt.subplots(figsize=(7, 3.6), dpi=100)
    if points:
        episodes, success, rho = zip(*points)
        left.plot(episodes, success, color="tab:green", label="greedy success")
        left.set_ylim(-0.05, 1.05)
        right = left.twinx()
        right.plot(episodes, rho, color="tab:blue", alpha=0.7, label="robustness")
        right.set_ylabel("robustness", color="tab:blue")
    left.set_xlabel("training episodes")
    left.set_ylabel("success rate", color="tab:green")
    left.set_title(title, fontsize=9)
    figure.tight_layout()
    figure.savefig(path)
    plt.close(figure)
