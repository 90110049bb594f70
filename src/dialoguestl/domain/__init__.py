"""Domains: state, actions, demonstrations -> traces -> atom signals."""

from dialoguestl.domain.base import AtomSpec, DemoError, Domain, DomainError, ParamSpec, Place, Switch, Value
from dialoguestl.domain.benchmark import (
    Benchmark,
    BenchmarkError,
    Task,
    TaskCheck,
    check_task,
    load_benchmark,
    read_benchmark,
)
from dialoguestl.domain.demos import delayed_variants, load_demo
from dialoguestl.domain.registry import load_domain

__all__ = [
    "AtomSpec", "Benchmark", "BenchmarkError", "DemoError", "Domain", "DomainError", "ParamSpec", "Place", "Switch", "Task",
    "TaskCheck", "Value", "check_task", "delayed_variants", "load_benchmark", "load_demo", "load_domain", "read_benchmark",
]
