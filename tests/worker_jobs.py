"""Jobs for the worker tests, in a module that imports nothing heavy: every worker process
the tests start imports it."""

import os


def scaled(factor, unit):
    """A unit's job: raises on 3, kills its worker on 5, else ``unit`` times the shared factor."""
    if unit == 3:
        raise ValueError("three is not allowed")
    if unit == 5:
        os._exit(4)
    return unit * factor
