"""Test-session settings: the tests and doctests never read or write the developer's cache (.cache/)."""

from __future__ import annotations

import pytest

from rotorlib import paths


@pytest.fixture(autouse=True, scope="session")
def _session_cache(tmp_path_factory):
    # one throw-away cache for the whole session: tests stay independent of earlier runs (CI starts empty anyway)
    old = paths.CACHE
    paths.CACHE = tmp_path_factory.mktemp("rotorlib-cache")
    yield
    paths.CACHE = old
