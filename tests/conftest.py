"""Shared test set-up: every test module builds its vessels in a cache of its own (a temporary
``SEAKEEP_CACHE``), so no test reads or writes the user's ~/.cache/seakeep."""

import pytest


@pytest.fixture(scope="module", autouse=True)
def _cache(tmp_path_factory):
    mp = pytest.MonkeyPatch()
    mp.setenv("SEAKEEP_CACHE", str(tmp_path_factory.mktemp("seakeep-cache")))
    yield
    mp.undo()
