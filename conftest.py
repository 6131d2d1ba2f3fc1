"""Test-session settings: the tests and doctests never read or write the developer's cache (.cache/); the paper's rig
as a shared fixture; every figure a test opens is closed after it."""

from __future__ import annotations

import sys

import pytest

from rotorlib import paths


@pytest.fixture(autouse=True, scope="session")
def _session_cache(tmp_path_factory):
    # one throw-away cache for the whole session: tests stay independent of earlier runs (CI starts empty anyway)
    old = paths.CACHE
    paths.CACHE = tmp_path_factory.mktemp("rotorlib-cache")
    yield
    paths.CACHE = old


@pytest.fixture(scope="session")
def rig():
    """The paper's rig (``data/rig.toml``), loaded once: a Rotor is frozen, so every test can share it."""
    from rotorlib import load_rotor

    return load_rotor("data/rig.toml")


@pytest.fixture(autouse=True)
def _close_figures():
    # pyplot keeps every figure a test opens until closed; only where pyplot is loaded at all
    yield
    if "matplotlib.pyplot" in sys.modules:
        sys.modules["matplotlib.pyplot"].close("all")
