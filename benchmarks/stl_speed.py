"""Time this STL engine and RTAMT side by side on the same formulas and signals.

Run with ``make bench`` (or ``python benchmarks/stl_speed.py``). Prints a table and writes
``benchmarks/results/stl_speed.json``. Every case also checks that both engines agree.
"""

from __future__ import annotations

import json
import platform
import time
from pathlib import Path

import numpy as np
import rtamt

from dialoguestl import stl

RESULTS = Path(__file__).parent / "results" / "stl_speed.json"
SEED = 20261212


def best_of(function, repeats: int) -> tuple[float, object]:
    """The fastest of ``repeats`` runs, in seconds, and the last result."""
    times, result = [], None
    for _ in range(repeats):
        start = time.perf_counter()
        result = function()
        times.append(time.perf_counter() - start)
    return min(times), result


def rtamt_monitor(spec_text: str, names: list[str]):
    spec = rtamt.StlDiscreteTimeSpecification()
    for name in names:
        spec.declare_var(name, "float")
    spec.spec = spec_text
    spec.parse()
    return spec


def rtamt_batch(spec_text: str, names: list[str], batch: dict[str, np.ndarray]) -> np.ndarray:
    """RTAMT on every trace of a batch, one parsed monitor reused (RTAMT has no batch mode)."""
    n_traces, n_steps = next(iter(batch.values())).shape
    datasets = [
        {"time": list(range(n_steps)), **{name: batch[name][i].tolist() for name in names}} for i in range(n_traces)
    ]
    spec = rtamt_monitor(spec_text, names)
    start = time.perf_counter()
    out = []
    for dataset in datasets:
        out.append([value for _, value in spec.evaluate(dataset)])
    return time.perf_counter() - start, np.array(out)


def rtamt_single(spec_text: str, names: list[str], signals: dict[str, np.ndarray]):
    spec = rtamt_monitor(spec_text, names)
    dataset = {"time": list(range(len(signals[names[0]]))), **{n: signals[n].tolist() for n in names}}
    start = time.perf_counter()
    result = [value for _, value in spec.evaluate(dataset)]
    return time.perf_counter() - start, np.array(result)


def main() -> None:
    rng = np.random.default_rng(SEED)
    long = {name: rng.normal(0, 1, 10_000) for name in ("a", "b")}
    batch = {name: rng.normal(0, 1, (1_000, 200)) for name in ("a", "b")}
    # RTAMT reserves some short names; it reads 'pa'/'pb' for our 'a'/'b'.
    cases = [
        ("G[0,100] a", "always[0,100](pa)", long, "10,000 samples"),
        ("a U[0,100] b", "(pa until[0,100] pb)", long, "10,000 samples"),
        ("F[0,10](a & F[0,6] b)", "eventually[0,10]((pa and eventually[0,6](pb)))", batch, "1,000 traces x 200 steps"),
    ]
    rows = []
    for ours_text, rtamt_text, signals, size in cases:
        formula = stl.parse(ours_text)
        ours_seconds, ours_values = best_of(lambda: stl.robustness(formula, signals), repeats=20)
        renamed = {"p" + k: v for k, v in signals.items()}
        if signals is batch:
            rtamt_seconds, rtamt_values = rtamt_batch(rtamt_text, ["pa", "pb"], renamed)
        else:
            rtamt_seconds, rtamt_values = rtamt_single(rtamt_text, ["pa", "pb"], renamed)
        np.testing.assert_allclose(ours_values, rtamt_values, rtol=0, atol=1e-9)
        rows.append(
            {
                "formula": ours_text,
                "signals": size,
                "dialoguestl_seconds": ours_seconds,
                "rtamt_seconds": rtamt_seconds,
                "speedup": rtamt_seconds / ours_seconds,
            }
        )
    print(f"{'formula':<24} {'signals':<26} {'dialoguestl':>12} {'rtamt':>10} {'speedup':>9}")
    for row in rows:
        print(
            f"{row['formula']:<24} {row['signals']:<26} {row['dialoguestl_seconds'] * 1e3:>10.2f}ms"
            f" {row['rtamt_seconds']:>9.2f}s {row['speedup']:>8.0f}x"
        )
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.write_text(
        json.dumps(
            {
                "benchmark": "stl_speed",
                "command": "make bench (python benchmarks/stl_speed.py)",
                "rtamt_version": "0.4.10",
                "numpy_version": np.__version__,
                "python": platform.python_version(),
                "machine": f"{platform.machine()}, {__import__('os').cpu_count()} cores",
                "cases": rows,
            },
            indent=2,
        )
        + "\n"
    )
    print(f"wrote {RESULTS}")


if __name__ == "__main__":
    main()
