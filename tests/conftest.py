"""Test configuration: a derandomised Hypothesis profile under CI, a repo-root fixture."""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings

settings.register_profile(
    "ci", derandomize=True, deadline=None, max_examples=200, print_blob=True,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.register_profile("dev", deadline=None, max_examples=100)
settings.load_profile("ci" if os.environ.get("CI") else os.environ.get("HYPOTHESIS_PROFILE", "dev"))

REPO = Path(__file__).resolve().parent.parent


def pytest_configure(config: pytest.Config) -> None:
    """Byte-compile robolang once, before any test starts a ``robolang`` process.

    With ``PYTHONDONTWRITEBYTECODE`` set (some shells and CI runners set it) no process
    writes ``__pycache__``, so on a fresh clone every CLI test's subprocess compiled all of
    robolang's modules again: seconds per process. ``compileall`` writes the caches whatever
    that variable says; later processes only read them. (Under xdist only the controller.)
    """
    if hasattr(config, "workerinput"):
        return
    import compileall

    compileall.compile_dir(str(REPO / "robolang"), quiet=2, workers=1)


@pytest.fixture
def repo() -> Path:
    return REPO
